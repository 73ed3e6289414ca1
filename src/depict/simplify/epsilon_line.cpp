#include "depict/simplify/epsilon_line.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <unordered_map>

#include "depict/color/spaces.h"
#include "depict/geom/polyline.h"

namespace depict::simplify {
namespace {

std::int64_t cell_key(glm::vec2 p, float cell) {
    const auto cx = static_cast<std::int64_t>(std::floor(p.x / cell));
    const auto cy = static_cast<std::int64_t>(std::floor(p.y / cell));
    return cx * 73856093LL ^ cy * 19349663LL;
}

// A small spatial hash of samples with cell size ε (ch. 7.3.1: "an acceleration grid of cell
// size ε").
class Hash {
  public:
    explicit Hash(float cell) : cell_(cell) {}
    void add(glm::vec2 p, int i) { cells_[cell_key(p, cell_)].push_back({p, i}); }
    template <class F>
    void near(glm::vec2 p, F f) const {
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                auto it = cells_.find(cell_key(p + cell_ * glm::vec2(dx, dy), cell_));
                if (it == cells_.end()) continue;
                for (const auto& e : it->second) f(e.first, e.second);
            }
    }

  private:
    float cell_;
    std::unordered_map<std::int64_t, std::vector<std::pair<glm::vec2, int>>> cells_;
};

std::vector<float> arc(const std::vector<glm::vec2>& p) {
    std::vector<float> a(p.size(), 0.0f);
    for (std::size_t i = 1; i < p.size(); ++i) a[i] = a[i - 1] + glm::distance(p[i - 1], p[i]);
    return a;
}

}  // namespace

float EpsLine::length() const {
    float l = 0.0f;
    for (std::size_t i = 1; i < p.size(); ++i) l += glm::distance(p[i - 1], p[i]);
    if (closed && p.size() > 2) l += glm::distance(p.back(), p.front());
    return l;
}

void EpsLine::update_bounds() {
    lo = glm::vec2(1e30f), hi = glm::vec2(-1e30f);
    for (std::size_t i = 0; i < p.size(); ++i) {
        lo = glm::min(lo, glm::min(hull_pos[i], hull_neg[i]));
        hi = glm::max(hi, glm::max(hull_pos[i], hull_neg[i]));
        lo = glm::min(lo, p[i]), hi = glm::max(hi, p[i]);
    }
}

bool folds(const std::vector<glm::vec2>& p, bool closed, float eps) {
    if (p.size() < 3) return false;
    const std::vector<float> a = arc(p);
    const float total = a.back() + (closed ? glm::distance(p.back(), p.front()) : 0.0f);
    Hash h(eps);
    for (std::size_t i = 0; i < p.size(); ++i) h.add(p[i], static_cast<int>(i));
    for (std::size_t i = 0; i < p.size(); ++i) {
        bool bad = false;
        h.near(p[i], [&](glm::vec2 q, int j) {
            if (bad || glm::distance(q, p[i]) >= eps) return;
            float d = std::abs(a[i] - a[static_cast<std::size_t>(j)]);
            if (closed) d = std::min(d, total - d);
            bad = d > 1.5f * eps;
        });
        if (bad) return true;
    }
    return false;
}

std::vector<EpsLine> to_epsilon_lines(const drawing::Drawing& d, const std::vector<int>& which,
                                      float eps) {
    const float step = eps / 5.0f;
    std::vector<EpsLine> out;
    for (int si : which) {
        const drawing::Stroke& s = d.strokes[static_cast<std::size_t>(si)];
        // Distinct points, then a centripetal Catmull-Rom through them, then a regular step.
        std::vector<glm::vec2> pts;
        std::vector<float> src_w;
        std::vector<glm::vec4> src_c;
        for (const auto& q : s.samples)
            if (pts.empty() || glm::distance(pts.back(), q.position) > 1e-6f * (1.0f + eps))
                pts.push_back(q.position), src_w.push_back(q.width), src_c.push_back(q.color);
        if (pts.empty()) continue;
        bool closed = s.closed && pts.size() > 2;
        if (closed) pts.push_back(pts.front()), src_w.push_back(src_w.front()),
                    src_c.push_back(src_c.front());
        std::vector<glm::vec2> dense = pts;
        if (pts.size() >= 3) {
            float longest = 0.0f;
            for (std::size_t i = 1; i < pts.size(); ++i)
                longest = std::max(longest, glm::distance(pts[i - 1], pts[i]));
            const int per = std::clamp(static_cast<int>(std::ceil(longest / step)), 1, 64);
            dense = geom::catmull_rom(pts, per);
        }
        std::vector<glm::vec2> p = pts.size() >= 2 ? geom::resample(dense, step) : pts;
        if (closed && p.size() > 2 && glm::distance(p.back(), p.front()) < 0.5f * step)
            p.pop_back();  // the closing point is the first one
        if (!closed && p.size() > 2 && glm::distance(p.front(), p.back()) < eps &&
            !folds(p, true, eps))
            closed = true;  // closed at the scale ε (ch. 7.2.4)
        // Attributes: from the nearest input sample (by arc fraction).
        const std::vector<float> pa = arc(pts), qa = arc(p);
        auto attr_at = [&](std::size_t k, float& w, glm::vec4& c) {
            const float t = qa.back() > 0.0f ? qa[k] / qa.back() * pa.back() : 0.0f;
            const std::size_t j = static_cast<std::size_t>(
                std::lower_bound(pa.begin(), pa.end(), t) - pa.begin());
            const std::size_t jj = std::min(j, pts.size() - 1);
            w = src_w[jj], c = src_c[jj];
        };
        // Split where the line comes back within ε of its own past (the fold test, walked).
        std::vector<std::pair<std::size_t, std::size_t>> pieces;  // [begin, end)
        if (closed) {
            if (folds(p, true, eps)) closed = false;  // a folded loop is cut like an open line
            else
                pieces.push_back({0, p.size()});
        }
        if (!closed) {
            Hash h(eps);
            std::size_t begin = 0;
            for (std::size_t i = 0; i < p.size(); ++i) {
                bool bad = false;
                h.near(p[i], [&](glm::vec2 q, int j) {
                    if (!bad && static_cast<std::size_t>(j) >= begin &&
                        glm::distance(q, p[i]) < eps &&
                        qa[i] - qa[static_cast<std::size_t>(j)] > 1.5f * eps)
                        bad = true;
                });
                if (bad) {
                    pieces.push_back({begin, i});
                    begin = i;
                }
                h.add(p[i], static_cast<int>(i));
            }
            pieces.push_back({begin, p.size()});
        }
        for (auto [b, e] : pieces) {
            EpsLine l;
            l.closed = closed;
            l.stroke = si;
            for (std::size_t k = b; k < e; ++k) {
                float w;
                glm::vec4 c;
                attr_at(k, w, c);
                l.p.push_back(p[k]);
                l.width.push_back(w);
                l.lab.push_back(glm::vec3(color::srgb_to_lab(color::linear_to_srgb(color::dvec3(glm::vec3(c))))));
                if (k == b) l.alpha = c.a;
            }
            l.hull_pos = l.p, l.hull_neg = l.p;
            l.members = {static_cast<int>(out.size())};
            l.update_bounds();
            out.push_back(std::move(l));
        }
    }
    return out;
}

}  // namespace depict::simplify
