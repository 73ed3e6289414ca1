#include "depict/palette/mean_shift.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <numeric>
#include <unordered_map>

#include "depict/core/check.h"
#include "depict/core/parallel.h"
#include "depict/core/progress.h"

namespace depict::palette {
namespace {

constexpr int kBand = 16;  // rows per task: fixed, so results never depend on the thread count

struct Sum {
    float w = 0, x = 0, y = 0, c0 = 0, c1 = 0, c2 = 0;
};

// Sum of the kernel-weighted neighbours of (x, y, c) in the joint domain.
template <Kernel K>
Sum window_sum(const FeatureImage& f, float x, float y, const glm::vec3& c, float hs, float hr2) {
    Sum s;
    const float hs2 = hs * hs;
    const int y0 = std::max(0, static_cast<int>(std::ceil(y - hs)));
    const int y1 = std::min(f.height - 1, static_cast<int>(std::floor(y + hs)));
    const float inv_hs2 = 1.0f / hs2, inv_hr2 = 1.0f / hr2;
    for (int qy = y0; qy <= y1; ++qy) {
        const float dy = static_cast<float>(qy) - y;
        const float rem = hs2 - dy * dy;
        if (rem < 0) continue;
        const float dxm = std::sqrt(rem);
        const int x0 = std::max(0, static_cast<int>(std::ceil(x - dxm)));
        const int x1 = std::min(f.width - 1, static_cast<int>(std::floor(x + dxm)));
        const std::size_t row = static_cast<std::size_t>(qy) * static_cast<std::size_t>(f.width);
        const float* p0 = f.c0.data() + row;
        const float* p1 = f.c1.data() + row;
        const float* p2 = f.c2.data() + row;
        float w = 0, sx = 0, s0 = 0, s1 = 0, s2 = 0;
        for (int qx = x0; qx <= x1; ++qx) {
            const float d0 = p0[qx] - c.x, d1 = p1[qx] - c.y, d2 = p2[qx] - c.z;
            const float dr2 = d0 * d0 + d1 * d1 + d2 * d2;
            float m;
            if constexpr (K == Kernel::Flat) {
                m = dr2 <= hr2 ? 1.0f : 0.0f;
            } else {
                const float dx = static_cast<float>(qx) - x;
                const float ws = 1.0f - (dx * dx + dy * dy) * inv_hs2;
                const float wr = 1.0f - dr2 * inv_hr2;
                m = (ws > 0 && wr > 0) ? ws * wr : 0.0f;
            }
            w += m;
            sx += m * static_cast<float>(qx);
            s0 += m * p0[qx];
            s1 += m * p1[qx];
            s2 += m * p2[qx];
        }
        s.w += w;
        s.x += sx;
        s.y += w * static_cast<float>(qy);
        s.c0 += s0;
        s.c1 += s1;
        s.c2 += s2;
    }
    return s;
}

template <Kernel K>
void shift_band(const FeatureImage& f, const MeanShiftOptions& o, int band_y0, int band_y1,
                std::vector<glm::vec3>& mode, std::vector<std::uint8_t>& done,
                std::vector<int>& iterations) {
    const float hs = static_cast<float>(o.sigma_d);
    const float hr = static_cast<float>(o.sigma_r);
    const float hr2 = hr * hr;
    const float eps2 = static_cast<float>(o.convergence * o.convergence);
    const float inv_hs2 = 1.0f / (hs * hs), inv_hr2 = 1.0f / hr2;
    const float adopt2 = 0.25f * hr2;
    const bool trajectory = o.speedup == Speedup::Trajectory;
    for (int py = band_y0; py < band_y1; ++py)
        for (int px = 0; px < f.width; ++px) {
            const std::size_t i =
                static_cast<std::size_t>(py) * static_cast<std::size_t>(f.width) + px;
            if (!f.valid[i]) continue;
            float x = static_cast<float>(px), y = static_cast<float>(py);
            glm::vec3 c = f.color(i);
            int it = 0;
            bool adopted = false;
            while (it < o.max_iterations) {
                ++it;
                const Sum s = window_sum<K>(f, x, y, c, hs, hr2);
                if (s.w <= 0) break;
                const float inv = 1.0f / s.w;
                const float nx = s.x * inv, ny = s.y * inv;
                const glm::vec3 nc(s.c0 * inv, s.c1 * inv, s.c2 * inv);
                const glm::vec3 dc = nc - c;
                const float shift = ((nx - x) * (nx - x) + (ny - y) * (ny - y)) * inv_hs2 +
                                    (dc.x * dc.x + dc.y * dc.y + dc.z * dc.z) * inv_hr2;
                x = nx;
                y = ny;
                c = nc;
                if (shift < eps2) break;
                if (trajectory) {
                    const int kx = static_cast<int>(std::lround(x));
                    const int ky = static_cast<int>(std::lround(y));
                    if (ky >= band_y0 && ky < band_y1 && kx >= 0 && kx < f.width) {
                        const std::size_t k =
                            static_cast<std::size_t>(ky) * static_cast<std::size_t>(f.width) + kx;
                        if (done[k]) {
                            const glm::vec3 d = mode[k] - c;
                            if (d.x * d.x + d.y * d.y + d.z * d.z < adopt2) {
                                c = mode[k];
                                adopted = true;
                                break;
                            }
                        }
                    }
                }
            }
            (void)adopted;
            mode[i] = c;
            done[i] = 1;
            iterations[i] = it;
        }
}

}  // namespace

Segmentation mean_shift_segment(const FeatureImage& f, const MeanShiftOptions& o,
                                Progress* progress) {
    DEPICT_CHECK(f.width > 0 && f.height > 0 && f.c0.size() == f.size());
    DEPICT_CHECK(o.sigma_d > 0 && o.sigma_r > 0);
    Segmentation s;
    s.width = f.width;
    s.height = f.height;
    const std::size_t n = f.size();
    s.pixel_mode.assign(n, glm::vec3(0));
    std::vector<std::uint8_t> done(n, 0);
    std::vector<int> iterations(n, 0);
    const int bands = (f.height + kBand - 1) / kBand;
    parallel_for(0, static_cast<std::size_t>(bands), [&](std::size_t b) {
        const int y0 = static_cast<int>(b) * kBand;
        const int y1 = std::min(f.height, y0 + kBand);
        if (o.kernel == Kernel::Flat)
            shift_band<Kernel::Flat>(f, o, y0, y1, s.pixel_mode, done, iterations);
        else
            shift_band<Kernel::Epanechnikov>(f, o, y0, y1, s.pixel_mode, done, iterations);
        if (progress) progress->advance(static_cast<std::size_t>(y1 - y0));
    });

    // Regions: flood fill over the 8-neighbourhood, comparing with the seed's mode (not the
    // neighbour's), so a slow gradient cannot chain into one region.
    s.label.assign(n, -1);
    const float join = static_cast<float>(o.merge_fraction * o.sigma_r);
    const float join2 = join * join;
    std::vector<std::size_t> stack;
    long long valid = 0, total_it = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!f.valid[i]) continue;
        ++valid;
        total_it += iterations[i];
        if (s.label[i] >= 0) continue;
        const int r = static_cast<int>(s.region_mode.size());
        const glm::vec3 seed = s.pixel_mode[i];
        glm::dvec3 sum(0);
        int count = 0;
        s.label[i] = r;
        stack.assign(1, i);
        while (!stack.empty()) {
            const std::size_t p = stack.back();
            stack.pop_back();
            sum += glm::dvec3(s.pixel_mode[p]);
            ++count;
            const int px = static_cast<int>(p % static_cast<std::size_t>(f.width));
            const int py = static_cast<int>(p / static_cast<std::size_t>(f.width));
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int qx = px + dx, qy = py + dy;
                    if ((dx == 0 && dy == 0) || qx < 0 || qy < 0 || qx >= f.width ||
                        qy >= f.height)
                        continue;
                    const std::size_t q =
                        static_cast<std::size_t>(qy) * static_cast<std::size_t>(f.width) + qx;
                    if (!f.valid[q] || s.label[q] >= 0) continue;
                    const glm::vec3 d = s.pixel_mode[q] - seed;
                    if (d.x * d.x + d.y * d.y + d.z * d.z > join2) continue;
                    s.label[q] = r;
                    stack.push_back(q);
                }
        }
        s.region_mode.push_back(sum / static_cast<double>(count));
        s.region_size.push_back(count);
    }
    s.region_kept.assign(s.region_mode.size(), 1);
    s.mean_iterations = valid > 0 ? static_cast<double>(total_it) / static_cast<double>(valid) : 0;
    return s;
}

int denoise(Segmentation& s, double sigma_d) {
    const double r = 0.5 * sigma_d;
    const double r2 = r * r;
    const int reach = static_cast<int>(std::ceil(r)) + 1;
    // Offsets of the pixels whose unit squares meet the open disc, for a disc centred on a
    // pixel centre (cx = 0) and on the pixel's lower-right corner (cx = 0.5).
    auto offsets = [&](double cx) {
        std::vector<std::pair<int, int>> out;
        for (int dy = -reach; dy <= reach; ++dy)
            for (int dx = -reach; dx <= reach; ++dx) {
                const double ex = std::max(0.0, std::abs(dx - cx) - 0.5);
                const double ey = std::max(0.0, std::abs(dy - cx) - 0.5);
                if (ex * ex + ey * ey < r2) out.emplace_back(dx, dy);
            }
        return out;
    };
    const auto centred = offsets(0.0), cornered = offsets(0.5);
    const std::size_t need = std::min(centred.size(), cornered.size());
    std::fill(s.region_kept.begin(), s.region_kept.end(), 0);
    auto fits = [&](int px, int py, int label, const std::vector<std::pair<int, int>>& off) {
        for (const auto& [dx, dy] : off) {
            const int qx = px + dx, qy = py + dy;
            if (qx < 0 || qy < 0 || qx >= s.width || qy >= s.height) return false;
            if (s.label[static_cast<std::size_t>(qy) * static_cast<std::size_t>(s.width) + qx] !=
                label)
                return false;
        }
        return true;
    };
    for (int py = 0; py < s.height; ++py)
        for (int px = 0; px < s.width; ++px) {
            const int l = s.label[static_cast<std::size_t>(py) * static_cast<std::size_t>(s.width) +
                                  px];
            if (l < 0 || s.region_kept[l]) continue;
            if (static_cast<std::size_t>(s.region_size[l]) < need) continue;
            if (fits(px, py, l, centred) || fits(px, py, l, cornered)) s.region_kept[l] = 1;
        }
    return static_cast<int>(std::count(s.region_kept.begin(), s.region_kept.end(), 1));
}

namespace {

// A uniform grid over points in colour space, cell size h.
class ColorGrid {
  public:
    ColorGrid(const std::vector<glm::dvec3>& pts, double h) : h_(h) {
        for (std::size_t i = 0; i < pts.size(); ++i) cells_[key(cell(pts[i]))].push_back(static_cast<int>(i));
    }
    template <typename Fn>
    void near(const glm::dvec3& p, Fn&& fn) const {
        const glm::ivec3 c = cell(p);
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    auto it = cells_.find(key(c + glm::ivec3(dx, dy, dz)));
                    if (it == cells_.end()) continue;
                    for (int j : it->second) fn(j);
                }
    }

  private:
    glm::ivec3 cell(const glm::dvec3& p) const {
        return glm::ivec3(static_cast<int>(std::floor(p.x / h_)), static_cast<int>(std::floor(p.y / h_)),
                          static_cast<int>(std::floor(p.z / h_)));
    }
    static std::int64_t key(const glm::ivec3& c) {
        return ((static_cast<std::int64_t>(c.x) + (1 << 20)) << 42) |
               ((static_cast<std::int64_t>(c.y) + (1 << 20)) << 21) |
               (static_cast<std::int64_t>(c.z) + (1 << 20));
    }
    double h_;
    std::unordered_map<std::int64_t, std::vector<int>> cells_;
};

}  // namespace

ColorClusters color_mean_shift(const std::vector<glm::dvec3>& points,
                               const std::vector<double>& weights, double bandwidth,
                               const std::vector<int>* classes) {
    DEPICT_CHECK(points.size() == weights.size() && bandwidth > 0);
    ColorClusters out;
    const std::size_t n = points.size();
    out.converged.resize(n);
    out.group.assign(n, -1);
    if (n == 0) return out;
    const double h2 = bandwidth * bandwidth;
    const ColorGrid grid(points, bandwidth);
    auto same = [&](std::size_t i, std::size_t j) {
        return classes == nullptr || (*classes)[i] == (*classes)[j];
    };
    parallel_for(0, n, [&](std::size_t i) {
        glm::dvec3 x = points[i];
        for (int it = 0; it < 200; ++it) {
            glm::dvec3 sum(0);
            double w = 0;
            grid.near(x, [&](int j) {
                const glm::dvec3 d = points[j] - x;
                if (glm::dot(d, d) <= h2 && same(i, static_cast<std::size_t>(j))) {
                    sum += weights[j] * points[j];
                    w += weights[j];
                }
            });
            if (w <= 0) break;
            const glm::dvec3 nx = sum / w;
            const glm::dvec3 d = nx - x;
            x = nx;
            if (glm::dot(d, d) < 1e-6 * h2) break;
        }
        out.converged[i] = x;
    }, 16);

    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return weights[a] > weights[b]; });
    const ColorGrid cgrid(out.converged, 0.5 * bandwidth);
    const double g2 = 0.25 * h2;
    for (std::size_t s : order) {
        if (out.group[s] >= 0) continue;
        const int g = static_cast<int>(out.centre.size());
        out.centre.push_back(out.converged[s]);
        out.group[s] = g;
        cgrid.near(out.converged[s], [&](int j) {
            if (out.group[j] >= 0 || !same(s, static_cast<std::size_t>(j))) return;
            const glm::dvec3 d = out.converged[j] - out.converged[s];
            if (glm::dot(d, d) <= g2) out.group[j] = g;
        });
    }
    return out;
}

}  // namespace depict::palette
