#include "depict/geom/polyline.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>

#include "depict/core/error.h"

namespace depict::geom {

std::vector<float> cumulative_length(const Polyline& p) {
    std::vector<float> s(p.size(), 0.0f);
    for (std::size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + glm::distance(p[i - 1], p[i]);
    return s;
}

Polyline resample(const Polyline& p, float step) {
    if (!(step > 0.0f) || !std::isfinite(step)) throw InputError("resampling step must be > 0");
    if (p.size() < 2) return p;
    const std::vector<float> s = cumulative_length(p);
    const float total = s.back();
    Polyline out;
    out.reserve(static_cast<std::size_t>(total / step) + 2);
    std::size_t seg = 0;
    for (std::size_t k = 0;; ++k) {
        float t = static_cast<float>(k) * step;
        if (t >= total) break;
        while (seg + 2 < p.size() && s[seg + 1] < t) ++seg;
        float len = s[seg + 1] - s[seg];
        float u = len > 0.0f ? (t - s[seg]) / len : 0.0f;
        out.push_back(glm::mix(p[seg], p[seg + 1], u));
    }
    out.push_back(p.back());
    return out;
}

Polyline catmull_rom(const Polyline& p, int per_segment) {
    if (p.size() < 3 || per_segment < 1) return p;
    Polyline out;
    auto knot = [](glm::vec2 a, glm::vec2 b, float t) {
        return t + std::max(std::sqrt(glm::distance(a, b)), 1e-6f);  // centripetal: alpha = 1/2
    };
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
        // Ends: reflect the neighbour so the curve starts and ends at the endpoints.
        glm::vec2 p0 = i == 0 ? 2.0f * p[0] - p[1] : p[i - 1], p1 = p[i], p2 = p[i + 1];
        glm::vec2 p3 = i + 2 < p.size() ? p[i + 2] : 2.0f * p[i + 1] - p[i];
        float t0 = 0, t1 = knot(p0, p1, t0), t2 = knot(p1, p2, t1), t3 = knot(p2, p3, t2);
        for (int k = 0; k < per_segment; ++k) {
            float t = t1 + (t2 - t1) * static_cast<float>(k) / static_cast<float>(per_segment);
            // Barry and Goldman's pyramidal formulation.
            glm::vec2 a1 = ((t1 - t) * p0 + (t - t0) * p1) / (t1 - t0);
            glm::vec2 a2 = ((t2 - t) * p1 + (t - t1) * p2) / (t2 - t1);
            glm::vec2 a3 = ((t3 - t) * p2 + (t - t2) * p3) / (t3 - t2);
            glm::vec2 b1 = ((t2 - t) * a1 + (t - t0) * a2) / (t2 - t0);
            glm::vec2 b2 = ((t3 - t) * a2 + (t - t1) * a3) / (t3 - t1);
            out.push_back(((t2 - t) * b1 + (t - t1) * b2) / (t2 - t1));
        }
    }
    out.push_back(p.back());
    return out;
}

UniformGrid::UniformGrid(const std::vector<glm::vec2>& points, float cell)
    : points_(points), cell_(cell) {
    if (!(cell > 0.0f)) throw InputError("grid cell size must be > 0");
    if (points.empty()) {
        start_.assign(2, 0);
        return;
    }
    glm::vec2 lo = points[0], hi = points[0];
    for (const auto& q : points) lo = glm::min(lo, q), hi = glm::max(hi, q);
    origin_ = lo;
    // At most ~4 million cells: coarser cells for huge extents.
    glm::vec2 ext = hi - lo;
    while ((ext.x / cell_ + 1) * (ext.y / cell_ + 1) > 4e6f) cell_ *= 2.0f;
    nx_ = static_cast<int>(ext.x / cell_) + 1;
    ny_ = static_cast<int>(ext.y / cell_) + 1;
    start_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) + 1, 0);
    for (const auto& q : points) {
        glm::ivec2 c = cell_of(q);
        ++start_[static_cast<std::size_t>(key(c.x, c.y)) + 1];
    }
    for (std::size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];
    items_.resize(points.size());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < points.size(); ++i) {
        glm::ivec2 c = cell_of(points[i]);
        items_[fill[static_cast<std::size_t>(key(c.x, c.y))]++] = static_cast<std::uint32_t>(i);
    }
}

std::int64_t UniformGrid::key(int cx, int cy) const {
    return static_cast<std::int64_t>(cy) * nx_ + cx;
}

glm::ivec2 UniformGrid::cell_of(glm::vec2 p) const {
    glm::vec2 c = (p - origin_) / cell_;
    return {std::clamp(static_cast<int>(std::floor(c.x)), 0, nx_ - 1),
            std::clamp(static_cast<int>(std::floor(c.y)), 0, ny_ - 1)};
}

std::pair<int, float> UniformGrid::nearest(glm::vec2 q) const {
    if (points_.empty()) return {-1, std::numeric_limits<float>::infinity()};
    glm::ivec2 c = cell_of(q);
    int best = -1;
    float best_d = std::numeric_limits<float>::infinity();
    // Grow rings of cells until the ring is farther than the best distance found.
    for (int r = 0;; ++r) {
        bool any_cell = false;
        for (int y = c.y - r; y <= c.y + r; ++y)
            for (int x = c.x - r; x <= c.x + r; ++x) {
                if (std::max(std::abs(x - c.x), std::abs(y - c.y)) != r) continue;
                if (x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
                any_cell = true;
                auto k = static_cast<std::size_t>(key(x, y));
                for (std::uint32_t i = start_[k]; i < start_[k + 1]; ++i) {
                    float d = glm::distance(points_[items_[i]], q);
                    if (d < best_d || (d == best_d && static_cast<int>(items_[i]) < best))
                        best_d = d, best = static_cast<int>(items_[i]);
                }
            }
        // Points in ring r+1 or beyond are at least r·cell away from q's cell.
        if (best >= 0 && static_cast<float>(r) * cell_ > best_d) break;
        if (!any_cell && r > std::max(nx_, ny_)) break;
    }
    return {best, best_d};
}

std::vector<int> UniformGrid::within(glm::vec2 q, float radius) const {
    std::vector<int> out;
    if (points_.empty() || !(radius >= 0.0f)) return out;
    glm::ivec2 lo = cell_of(q - glm::vec2(radius)), hi = cell_of(q + glm::vec2(radius));
    for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x) {
            auto k = static_cast<std::size_t>(key(x, y));
            for (std::uint32_t i = start_[k]; i < start_[k + 1]; ++i)
                if (glm::distance(points_[items_[i]], q) <= radius)
                    out.push_back(static_cast<int>(items_[i]));
        }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace depict::geom
