#include "depict/simplify/epsilon_line.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>

#include "depict/color/spaces.h"
#include "depict/core/parallel.h"
#include "depict/geom/polyline.h"

namespace depict::simplify {
namespace {

// Samples i and j of line p, closer than ε and `apart` of arc from each other: a fold unless
// they are within 1.5 ε of arc (neighbours on the line) or the line crosses itself there (more
// than kCrossingArc ε apart, its directions crossing: crosses_cos()). The directions are only
// looked at for samples that far apart.
bool returns_as_fold(float apart, float eps, const std::vector<glm::vec2>& p, bool closed,
                     std::size_t i, std::size_t j, float cross_cos) {
    return apart > 1.5f * eps &&
           (apart <= kCrossingArc * eps ||
            !crosses_cos(tangent_at(p, closed, i), tangent_at(p, closed, j), cross_cos));
}

std::vector<float> arc(const std::vector<glm::vec2>& p) {
    std::vector<float> a(p.size(), 0.0f);
    for (std::size_t i = 1; i < p.size(); ++i) a[i] = a[i - 1] + glm::distance(p[i - 1], p[i]);
    return a;
}

}  // namespace

SampleGrid::SampleGrid(const std::vector<glm::vec2>& points, float cell) : cell_(cell) {
    if (points.empty()) return;
    glm::vec2 lo(points[0]), hi(points[0]);
    for (const auto& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
    origin_ = lo;
    const double nx = std::floor((hi.x - lo.x) / cell) + 1.0,
                 ny = std::floor((hi.y - lo.y) / cell) + 1.0;
    if (nx * ny <= 16.0 * static_cast<double>(points.size()) + 4096.0) {
        dense_ = true;
        nx_ = static_cast<long long>(nx), ny_ = static_cast<long long>(ny);
        start_.assign(static_cast<std::size_t>(nx_ * ny_ + 1), 0);
        std::vector<std::uint32_t> cell_of(points.size());
        for (std::size_t i = 0; i < points.size(); ++i) {
            const long long x = std::min(cell_coord(points[i].x - lo.x), nx_ - 1);
            const long long y = std::min(cell_coord(points[i].y - lo.y), ny_ - 1);
            cell_of[i] = static_cast<std::uint32_t>(y * nx_ + x);
            ++start_[cell_of[i] + 1];
        }
        for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
        items_.resize(points.size());
        std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
        for (std::size_t i = 0; i < points.size(); ++i)
            items_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
        return;
    }
    entries_.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
        entries_.push_back({key(cell_coord(points[i].x - lo.x), cell_coord(points[i].y - lo.y)),
                            static_cast<int>(i)});
    std::sort(entries_.begin(), entries_.end());
}

const SampleGrid& grid_of(const EpsLine& l, float cell) {
    if (!l.grid_cache || l.grid_cache->cell() != cell)
        l.grid_cache = std::make_shared<const SampleGrid>(l.p, cell);
    return *l.grid_cache;
}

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

glm::vec2 tangent_at(const std::vector<glm::vec2>& p, bool closed, std::size_t i) {
    const long n = static_cast<long>(p.size()), k = static_cast<long>(i);
    if (n < 2) return glm::vec2(0.0f);
    auto at = [&](long j) {
        if (closed) return p[static_cast<std::size_t>(((j % n) + n) % n)];
        return p[static_cast<std::size_t>(std::clamp(j, 0L, n - 1))];
    };
    return at(k + 2) - at(k - 2);
}

bool folds(const std::vector<glm::vec2>& p, bool closed, float eps, const std::vector<int>* part,
           const std::vector<char>* verbatim, float crossing_angle) {
    if (p.size() < 3) return false;
    const std::vector<float> a = arc(p);
    const float total = a.back() + (closed ? glm::distance(p.back(), p.front()) : 0.0f);
    // Only a line longer than 1.5 ε can come back within ε of itself.
    if (total <= 1.5f * eps) return false;
    const float eps2 = eps * eps, cross_cos = crossing_cos(crossing_angle);
    // The verbatim part with the most samples is not walked: its pairs with itself never
    // count, and its pairs with the other samples are found from their side.
    int skip = -1;
    if (part) {
        std::vector<std::size_t> count(verbatim->size(), 0);
        for (int q : *part) ++count[static_cast<std::size_t>(q)];
        std::size_t most = 0;
        for (std::size_t q = 0; q < count.size(); ++q)
            if ((*verbatim)[q] && count[q] > most) most = count[q], skip = static_cast<int>(q);
    }
    auto skipped = [&](std::size_t i) { return part && (*part)[i] == skip; };
    // The grid holds only the samples that can be within ε of a walked one: those inside the
    // walked samples' box grown by ε (all of them when nothing is skipped).
    std::vector<std::size_t> index;
    std::vector<glm::vec2> kept;
    if (skip >= 0) {
        glm::vec2 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
        for (std::size_t i = 0; i < p.size(); ++i)
            if (!skipped(i)) lo = glm::min(lo, p[i]), hi = glm::max(hi, p[i]);
        lo -= glm::vec2(1.01f * eps), hi += glm::vec2(1.01f * eps);
        for (std::size_t i = 0; i < p.size(); ++i)
            if (p[i].x >= lo.x && p[i].y >= lo.y && p[i].x <= hi.x && p[i].y <= hi.y)
                index.push_back(i), kept.push_back(p[i]);
    }
    const SampleGrid g(skip >= 0 ? kept : p, eps);
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (skipped(i)) continue;
        bool bad = false;
        g.near(p[i], 1, [&](int j) {
            const auto jj =
                skip >= 0 ? index[static_cast<std::size_t>(j)] : static_cast<std::size_t>(j);
            // Each pair once: from the lower index, or from this side of a skipped sample.
            if (bad || jj == i || (jj < i && !skipped(jj))) return;
            if (part && (*part)[i] == (*part)[jj] &&
                (*verbatim)[static_cast<std::size_t>((*part)[i])])
                return;
            const glm::vec2 d = p[jj] - p[i];
            if (glm::dot(d, d) >= eps2) return;
            float s = std::abs(a[jj] - a[i]);
            if (closed) s = std::min(s, total - s);
            bad = returns_as_fold(s, eps, p, closed, i, jj, cross_cos);
        });
        if (bad) return true;
    }
    return false;
}

namespace {

// The cosine of the turn between the chords of 1.2 ε (k = 4 samples of kStep · ε) ending one
// sample before i and starting one after it, for every sample where both exist (1, no turn,
// elsewhere): a corner lies within a step of its nearest sample, so each chord stays on its
// own side and a square corner measures 90° wherever the samples fall. `stop_below`: return as
// soon as one is below it (the rest left at 1). Empty when the line is too short to measure.
std::vector<float> chord_turns(const std::vector<glm::vec2>& p, bool closed, float stop_below) {
    const auto k = static_cast<long>(std::ceil(1.0f / kStep));
    const long nn = static_cast<long>(p.size());
    if (nn < 2 * k + 3 || (closed && nn < 4 * k + 4)) return {};
    auto at = [&](long i) { return p[static_cast<std::size_t>(((i % nn) + nn) % nn)]; };
    std::vector<float> cosine(p.size(), 1.0f);
    for (long i = closed ? 0 : k + 1; i < (closed ? nn : nn - k - 1); ++i) {
        const glm::vec2 a = at(i - 1) - at(i - 1 - k), b = at(i + 1 + k) - at(i + 1);
        const float la = glm::length(a), lb = glm::length(b);
        if (la <= 0.0f || lb <= 0.0f) continue;
        const float c = std::clamp(glm::dot(a, b) / (la * lb), -1.0f, 1.0f);
        cosine[static_cast<std::size_t>(i)] = c;
        if (c < stop_below) break;
    }
    return cosine;
}

}  // namespace

bool has_corner(const std::vector<glm::vec2>& p, bool closed, float angle_deg) {
    if (!(angle_deg < 180.0f)) return false;
    const float limit = std::cos(angle_deg * 3.14159265358979f / 180.0f);
    for (float c : chord_turns(p, closed, limit))
        if (c < limit) return true;
    return false;
}

std::vector<char> corners(const std::vector<glm::vec2>& p, bool closed, float angle_deg) {
    const std::size_t n = p.size();
    std::vector<char> out(n, 0);
    if (!(angle_deg < 180.0f)) return out;
    const float limit = angle_deg * 3.14159265358979f / 180.0f;
    const std::vector<float> cosine = chord_turns(p, closed, -2.0f);
    if (cosine.empty()) return out;
    std::vector<float> turn(n, 0.0f);
    for (std::size_t i = 0; i < n; ++i) turn[i] = cosine[i] < 1.0f ? std::acos(cosine[i]) : 0.0f;
    const auto k = static_cast<long>(std::ceil(1.0f / kStep));
    // The sharpest turn within k samples (the first of equals) is the corner.
    for (std::size_t i = 0; i < n; ++i) {
        if (!(turn[i] > limit)) continue;
        bool peak = true;
        for (long off = -k; off <= k && peak; ++off) {
            if (off == 0) continue;
            const long j = static_cast<long>(i) + off;
            if (!closed && (j < 0 || j >= static_cast<long>(n))) continue;
            const auto jj =
                static_cast<std::size_t>((j + static_cast<long>(n)) % static_cast<long>(n));
            peak = turn[jj] < turn[i] || (turn[jj] == turn[i] && off > 0);
        }
        out[i] = peak ? 1 : 0;
    }
    return out;
}

std::vector<EpsLine> to_epsilon_lines(const drawing::Drawing& d, const std::vector<int>& which,
                                      float eps, float corner_angle, float crossing_angle) {
    const float step = eps * kStep;
    // Each stroke on its own (in parallel), its ε-lines then put in the strokes' order.
    std::vector<std::vector<EpsLine>> per_stroke(which.size());
    const float cross_cos = crossing_cos(crossing_angle);
    parallel_for(0, which.size(), [&](std::size_t n) {
        const int si = which[n];
        std::vector<EpsLine>& out = per_stroke[n];
        const drawing::Stroke& s = d.strokes[static_cast<std::size_t>(si)];
        // Distinct points, then a centripetal Catmull-Rom through them, then a regular step.
        std::vector<glm::vec2> pts;
        std::vector<float> src_w;
        std::vector<glm::vec4> src_c;
        for (const auto& q : s.samples)
            if (pts.empty() || glm::distance(pts.back(), q.position) > 1e-6f * (1.0f + eps))
                pts.push_back(q.position), src_w.push_back(q.width), src_c.push_back(q.color);
        if (pts.empty()) return;
        bool closed = s.closed && pts.size() > 2;
        if (closed)
            pts.push_back(pts.front()), src_w.push_back(src_w.front()),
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
            !folds(p, true, eps, nullptr, nullptr, crossing_angle))
            closed = true;  // closed at the scale ε (ch. 7.2.4)
        // Attributes: from the nearest input sample (by arc fraction).
        const std::vector<float> pa = arc(pts), qa = arc(p);
        auto attr_at = [&](std::size_t k, float& w, glm::vec4& c) {
            const float t = qa.back() > 0.0f ? qa[k] / qa.back() * pa.back() : 0.0f;
            const std::size_t j =
                static_cast<std::size_t>(std::lower_bound(pa.begin(), pa.end(), t) - pa.begin());
            const std::size_t jj = std::min(j, pts.size() - 1);
            w = src_w[jj], c = src_c[jj];
        };
        // Corners: where the line turns by more than corner_angle between chords of 1.2 ε of
        // arc on each side, the sharpest turn of its neighbourhood (an L, a square's corner; an
        // arc of radius r turns 1.2 ε / r there: at 60°, only bends tighter than r = 1.15 ε).
        if (closed && folds(p, true, eps, nullptr, nullptr, crossing_angle))
            closed = false;  // a folded loop is cut like an open line
        const std::vector<char> corner = corners(p, closed, corner_angle);
        // Pieces as runs of sample indices; a corner sample ends one piece and starts the next.
        std::vector<std::vector<std::size_t>> pieces;
        std::vector<std::size_t> order(p.size());
        for (std::size_t k = 0; k < p.size(); ++k) order[k] = k;
        if (closed) {
            const auto first = std::find(corner.begin(), corner.end(), 1);
            if (first == corner.end()) {
                pieces.push_back(order);
            } else {
                // Opened at its first corner, all the way round to it again.
                const std::size_t c0 = static_cast<std::size_t>(first - corner.begin());
                std::rotate(order.begin(), order.begin() + static_cast<long>(c0), order.end());
                order.push_back(c0);
                closed = false;
                std::vector<std::size_t> cur;
                for (std::size_t k = 0; k < order.size(); ++k) {
                    cur.push_back(order[k]);
                    if (k > 0 && corner[order[k]]) pieces.push_back(cur), cur = {order[k]};
                }
            }
        } else {
            // Walk the line; cut at the first sample that comes back within ε of an earlier
            // sample of the current piece more than 1.5 ε of arc behind it, and at corners.
            SampleGrid g(p, eps);
            std::size_t begin = 0;
            std::vector<std::size_t> cur;
            for (std::size_t i = 0; i < p.size(); ++i) {
                bool bad = false;
                g.near(p[i], 1, [&](int j) {
                    const auto jj = static_cast<std::size_t>(j);
                    if (!bad && jj >= begin && jj < i && glm::distance(p[jj], p[i]) < eps &&
                        returns_as_fold(qa[i] - qa[jj], eps, p, false, i, jj, cross_cos))
                        bad = true;
                });
                if (bad) pieces.push_back(cur), cur.clear(), begin = i;
                cur.push_back(i);
                if (corner[i] && i > begin && i + 1 < p.size())
                    pieces.push_back(cur), cur = {i}, begin = i;
            }
            pieces.push_back(cur);
        }
        // A stroke's samples mostly share one colour: its CIELAB is computed once per change.
        glm::vec4 last_c(-1.0f);
        glm::vec3 last_lab(0.0f);
        for (const auto& piece : pieces) {
            EpsLine l;
            l.closed = closed;
            l.stroke = si;
            for (std::size_t k : piece) {
                float w;
                glm::vec4 c;
                attr_at(k, w, c);
                l.p.push_back(p[k]);
                l.width.push_back(w);
                l.weight.push_back(1.0f);
                if (glm::vec3(c) != glm::vec3(last_c)) {
                    last_lab = glm::vec3(
                        color::srgb_to_lab(color::linear_to_srgb(color::dvec3(glm::vec3(c)))));
                    last_c = c;
                }
                l.lab.push_back(last_lab);
                if (k == piece.front()) l.alpha = c.a;
            }
            l.hull_pos = l.p, l.hull_neg = l.p;
            l.update_bounds();
            out.push_back(std::move(l));
        }
    });
    std::vector<EpsLine> out;
    for (auto& lines : per_stroke)
        for (auto& l : lines) {
            l.members = {static_cast<int>(out.size())};
            out.push_back(std::move(l));
        }
    return out;
}

}  // namespace depict::simplify
