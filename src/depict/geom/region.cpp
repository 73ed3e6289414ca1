#include "depict/geom/region.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "depict/core/check.h"
#include "depict/core/parallel.h"

namespace depict::geom {

Region Region::rectangle(double x, double y, double w, double h) {
    Region r;
    r.rings.push_back({{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}});
    return r;
}

bool Region::empty() const {
    for (const auto& ring : rings)
        if (ring.size() >= 3) return false;
    return true;
}

std::pair<glm::dvec2, glm::dvec2> Region::bounds() const {
    glm::dvec2 lo(1e300), hi(-1e300);
    for (const auto& ring : rings)
        for (const auto& p : ring) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    return {lo, hi};
}

bool Region::contains(glm::dvec2 p) const {
    bool inside = false;
    for (const auto& ring : rings) {
        const std::size_t n = ring.size();
        if (n < 3) continue;
        for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
            const glm::dvec2 a = ring[i], b = ring[j];
            if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
                inside = !inside;
        }
    }
    return inside;
}

namespace {

// The x where the edges cross the line at height y, sorted (even-odd intervals between pairs).
void crossings(const Region& r, double y, std::vector<double>& xs) {
    xs.clear();
    for (const auto& ring : r.rings) {
        const std::size_t n = ring.size();
        if (n < 3) continue;
        for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
            const glm::dvec2 a = ring[i], b = ring[j];
            if ((a.y > y) != (b.y > y)) xs.push_back((b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x);
        }
    }
    std::sort(xs.begin(), xs.end());
}

double covered(const std::vector<double>& xs) {
    double len = 0;
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) len += xs[k + 1] - xs[k];
    return len;
}

}  // namespace

double Region::area() const {
    // Between two consecutive vertex heights every edge is straight and the order of the
    // crossings is fixed unless edges cross, so the covered length is linear in y when no edges
    // cross there; the midpoint rule on each slab is then exact. Where edges cross inside a
    // slab, the slab is subdivided (a self-intersecting ring).
    std::vector<double> ys;
    for (const auto& ring : rings)
        if (ring.size() >= 3)
            for (const auto& p : ring) ys.push_back(p.y);
    std::sort(ys.begin(), ys.end());
    ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
    double total = 0;
    std::vector<double> xs;
    for (std::size_t k = 0; k + 1 < ys.size(); ++k) {
        const double y0 = ys[k], y1 = ys[k + 1];
        // Sixteen sub-slabs: exact for simple polygons, close where edges cross mid-slab.
        constexpr int kSub = 16;
        for (int s = 0; s < kSub; ++s) {
            const double ya = y0 + (y1 - y0) * s / kSub, yb = y0 + (y1 - y0) * (s + 1) / kSub;
            crossings(*this, 0.5 * (ya + yb), xs);
            total += covered(xs) * (yb - ya);
        }
    }
    return total;
}

std::vector<glm::dvec2> lloyd_points(const Region& r, int n, Rng& rng, int iterations,
                                     int samples_per_point) {
    DEPICT_CHECK(n >= 0);
    std::vector<glm::dvec2> seeds;
    if (n == 0 || r.empty()) return seeds;
    const double area = r.area();
    if (!(area > 0)) return seeds;
    // Uniform samples on a square grid by scanlines (even-odd rule).
    const double h = std::sqrt(area / (static_cast<double>(n) * samples_per_point));
    const auto box = r.bounds();
    const glm::dvec2 lo = box.first, hi = box.second;
    std::vector<glm::dvec2> samples;
    std::vector<double> xs;
    for (double y = lo.y + 0.5 * h; y < hi.y; y += h) {
        crossings(r, y, xs);
        for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
            const double x0 = lo.x + std::ceil((xs[k] - lo.x) / h - 0.5) * h + 0.5 * h;
            for (double x = x0; x < xs[k + 1]; x += h) samples.emplace_back(x, y);
        }
    }
    if (samples.empty()) return seeds;
    // Start: n distinct random samples (a partial Fisher–Yates shuffle).
    const std::size_t m = samples.size();
    const std::size_t count = std::min<std::size_t>(static_cast<std::size_t>(n), m);
    std::vector<std::size_t> idx(m);
    for (std::size_t i = 0; i < m; ++i) idx[i] = i;
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t j =
            i + static_cast<std::size_t>(rng.uniform() * static_cast<double>(m - i));
        std::swap(idx[i], idx[std::min(j, m - 1)]);
        seeds.push_back(samples[idx[i]]);
    }
    // k-means iterations. Nearest seeds through a dense uniform grid (cell ≈ seed spacing),
    // searched ring by ring until no unsearched cell can hold a nearer seed (exact); samples in
    // fixed chunks in parallel, their sums added in chunk order (the same bits every run).
    const double cell = std::sqrt(area / static_cast<double>(count));
    const int gw = std::max(1, static_cast<int>(std::ceil((hi.x - lo.x) / cell)) + 1);
    const int gh = std::max(1, static_cast<int>(std::ceil((hi.y - lo.y) / cell)) + 1);
    auto cell_of = [&](glm::dvec2 p) {
        const int gx = std::clamp(static_cast<int>(std::floor((p.x - lo.x) / cell)), 0, gw - 1);
        const int gy = std::clamp(static_cast<int>(std::floor((p.y - lo.y) / cell)), 0, gh - 1);
        return std::pair<int, int>(gx, gy);
    };
    std::vector<int> start(static_cast<std::size_t>(gw) * gh + 1), items(count);
    constexpr std::size_t kChunks = 32;
    std::vector<std::vector<glm::dvec2>> part_sum(kChunks, std::vector<glm::dvec2>(count));
    std::vector<std::vector<long long>> part_num(kChunks, std::vector<long long>(count));
    std::vector<int> owner(m);
    std::vector<glm::dvec2> cell_pos(count);
    for (int it = 0; it < iterations; ++it) {
        // Counting sort of the seeds into cells.
        std::fill(start.begin(), start.end(), 0);
        std::vector<int> cell_idx(count);
        for (std::size_t s = 0; s < count; ++s) {
            const auto [gx, gy] = cell_of(seeds[s]);
            cell_idx[s] = gy * gw + gx;
            ++start[static_cast<std::size_t>(cell_idx[s]) + 1];
        }
        for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
        std::vector<int> fill(start.begin(), start.end() - 1);
        for (std::size_t s = 0; s < count; ++s)
            items[static_cast<std::size_t>(fill[static_cast<std::size_t>(cell_idx[s])]++)] =
                static_cast<int>(s);
        // The seeds' positions in cell order too: the search reads them in a row.
        for (std::size_t k = 0; k < count; ++k)
            cell_pos[k] = seeds[static_cast<std::size_t>(items[k])];
        parallel_for(
            0, m,
            [&](std::size_t i) {
                const glm::dvec2 p = samples[i];
                const auto [gx, gy] = cell_of(p);
                int best = -1;
                double bd = 1e300;
                for (int ring = 0; ring <= std::max(gw, gh); ++ring) {
                    for (int dy = -ring; dy <= ring; ++dy)
                        for (int dx = -ring; dx <= ring; ++dx) {
                            if (std::max(std::abs(dx), std::abs(dy)) != ring) continue;
                            const int cx = gx + dx, cy = gy + dy;
                            if (cx < 0 || cy < 0 || cx >= gw || cy >= gh) continue;
                            const std::size_t c =
                                static_cast<std::size_t>(cy) * static_cast<std::size_t>(gw) +
                                static_cast<std::size_t>(cx);
                            for (int k = start[c]; k < start[c + 1]; ++k) {
                                const int s = items[static_cast<std::size_t>(k)];
                                const glm::dvec2 d = cell_pos[static_cast<std::size_t>(k)] - p;
                                const double d2 = glm::dot(d, d);
                                if (d2 < bd || (d2 == bd && s < best)) {
                                    bd = d2;
                                    best = s;
                                }
                            }
                        }
                    // Cells beyond this ring are at least `reach` away from p.
                    const double reach = std::min(
                        {p.x - (lo.x + (gx - ring) * cell), lo.x + (gx + ring + 1) * cell - p.x,
                         p.y - (lo.y + (gy - ring) * cell), lo.y + (gy + ring + 1) * cell - p.y});
                    if (best >= 0 && bd <= reach * reach) break;
                }
                owner[i] = best;
            },
            1024);
        parallel_for(0, kChunks, [&](std::size_t c) {
            auto& ps = part_sum[c];
            auto& pn = part_num[c];
            std::fill(ps.begin(), ps.end(), glm::dvec2(0.0));
            std::fill(pn.begin(), pn.end(), 0);
            for (std::size_t i = c * m / kChunks; i < (c + 1) * m / kChunks; ++i) {
                if (owner[i] < 0) continue;
                ps[static_cast<std::size_t>(owner[i])] += samples[i];
                ++pn[static_cast<std::size_t>(owner[i])];
            }
        });
        for (std::size_t s = 0; s < count; ++s) {
            glm::dvec2 sum(0.0);
            long long num = 0;
            for (std::size_t c = 0; c < kChunks; ++c) {
                sum += part_sum[c][s];
                num += part_num[c][s];
            }
            if (num > 0) seeds[s] = sum / static_cast<double>(num);
        }
    }
    // A centroid can fall outside a non-convex region: put it on its nearest sample.
    for (auto& s : seeds)
        if (!r.contains(s)) {
            double bd = 1e300;
            glm::dvec2 best = s;
            for (const auto& p : samples) {
                const double d2 = glm::dot(p - s, p - s);
                if (d2 < bd) {
                    bd = d2;
                    best = p;
                }
            }
            s = best;
        }
    return seeds;
}

double path_length(const std::vector<glm::dvec2>& path) {
    double l = 0;
    for (std::size_t i = 1; i < path.size(); ++i) l += glm::length(path[i] - path[i - 1]);
    return l;
}

std::vector<glm::dvec2> points_along(const std::vector<glm::dvec2>& path, int n,
                                     std::vector<glm::dvec2>* tangents) {
    std::vector<glm::dvec2> out;
    if (tangents) tangents->clear();
    if (n <= 0 || path.size() < 2) return out;
    const double total = path_length(path);
    if (!(total > 0)) return out;
    std::size_t seg = 1;
    double at = 0;  // arc length at path[seg - 1]
    for (int i = 0; i < n; ++i) {
        const double s = (i + 0.5) * total / n;
        while (seg + 1 < path.size() && at + glm::length(path[seg] - path[seg - 1]) < s) {
            at += glm::length(path[seg] - path[seg - 1]);
            ++seg;
        }
        const glm::dvec2 a = path[seg - 1], b = path[seg];
        const double len = glm::length(b - a);
        const double t = len > 0 ? std::clamp((s - at) / len, 0.0, 1.0) : 0.0;
        out.push_back(a + t * (b - a));
        if (tangents) tangents->push_back(len > 0 ? (b - a) / len : glm::dvec2(1.0, 0.0));
    }
    return out;
}

}  // namespace depict::geom
