#include "depict/palette/mean_shift.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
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

constexpr int kLanes = 4;

std::atomic<int> g_simd{-1};  // see set_simd_path
bool use_avx2() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
    static const bool has = __builtin_cpu_supports("avx2");
    const int forced = g_simd.load(std::memory_order_relaxed);
    return forced < 0 ? has : (forced == 1 && has);
#else
    return false;
#endif
}
// Four floats as one value (GCC/Clang vector extensions; one SSE register on the x86-64
// baseline). Lane arithmetic in a fixed order: the same bytes on every machine.
typedef float V8 __attribute__((vector_size(16)));
typedef std::int32_t V8i __attribute__((vector_size(16)));
inline V8 splat(float v) { return V8{v, v, v, v}; }
inline V8 load8(const float* p) {
    V8 v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
// mask ? v : 0, lane by lane (mask lanes are all ones or all zeros).
inline V8 select(V8i mask, V8 v) {
    V8i bits;
    std::memcpy(&bits, &v, sizeof v);
    bits &= mask;
    V8 out;
    std::memcpy(&out, &bits, sizeof out);
    return out;
}

// Row pointers into the colour planes.
struct Planes {
    const float *c0, *c1, *c2;
    int width, height;
    std::size_t at(int x, int y) const {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
               static_cast<std::size_t>(x);
    }
};

// Sum of the kernel-weighted neighbours of (x, y, c) in the joint domain: a block of
// `chunks` × 4 columns and as many rows around (x, y), the spatial disc tested per pixel.
// Lane accumulators (no reduction across the loop) let the compiler vectorise the inner loop
// without reassociating floating-point sums, so the result is the same on every machine.
template <Kernel K>
Sum window_sum_interior(const Planes& p, int bx, int by, int reach, int chunks, float x, float y,
                        const glm::vec3& c, float hs2, float hr2) {
    const int rows = 2 * reach + 2;
    const float inv_hs2 = 1.0f / hs2, inv_hr2 = 1.0f / hr2;
    alignas(32) float dx2[64];
    const int cols = chunks * kLanes;
    for (int j = 0; j < cols; ++j) {
        const float dx = static_cast<float>(bx + j) - x;
        dx2[j] = dx * dx;
    }
    const V8 one = splat(1.0f), cx = splat(c.x), cy = splat(c.y), cz = splat(c.z);
    const V8 vhr2 = splat(hr2), vhs2 = splat(hs2), vinv_hs2 = splat(inv_hs2),
             vinv_hr2 = splat(inv_hr2), zero = splat(0.0f);
    V8 w = zero, sx = zero, sy = zero, s0 = zero, s1 = zero, s2 = zero;
    V8 lane;
    for (int j = 0; j < kLanes; ++j) lane[j] = static_cast<float>(j);
    for (int r = 0; r < rows; ++r) {
        const int qy = by + r;
        const float dy = static_cast<float>(qy) - y;
        const float dy2 = dy * dy;
        if (dy2 > hs2) continue;
        const float* p0 = p.c0 + p.at(bx, qy);
        const float* p1 = p.c1 + p.at(bx, qy);
        const float* p2 = p.c2 + p.at(bx, qy);
        const V8 fr = splat(static_cast<float>(r)), vdy2 = splat(dy2);
        for (int ch = 0; ch < chunks; ++ch) {
            const int o = ch * kLanes;
            const V8 a0 = load8(p0 + o), a1 = load8(p1 + o), a2 = load8(p2 + o);
            const V8 d0 = a0 - cx, d1 = a1 - cy, d2 = a2 - cz;
            const V8 dr2 = d0 * d0 + d1 * d1 + d2 * d2;
            const V8 ds2 = load8(dx2 + o) + vdy2;
            V8 m;
            if constexpr (K == Kernel::Flat) {
                m = select((dr2 <= vhr2) & (ds2 <= vhs2), one);
            } else {
                const V8 ws = one - ds2 * vinv_hs2, wr = one - dr2 * vinv_hr2;
                m = select((ws >= zero) & (wr >= zero), ws * wr);
            }
            const V8 col = lane + splat(static_cast<float>(o));
            w += m;
            sx += m * col;
            sy += m * fr;
            s0 += m * a0;
            s1 += m * a1;
            s2 += m * a2;
        }
    }
    Sum s;
    for (int j = 0; j < kLanes; ++j) {
        s.w += w[j];
        s.x += sx[j];
        s.y += sy[j];
        s.c0 += s0[j];
        s.c1 += s1[j];
        s.c2 += s2[j];
    }
    // Back from block-relative to image coordinates.
    s.x += s.w * static_cast<float>(bx);
    s.y += s.w * static_cast<float>(by);
    return s;
}

// The interior sum for blocks of two chunks (σd in (1, 3]: the default), with one accumulator
// set per chunk and a fixed final order, so that the SSE and the AVX2 versions below give the
// same bits: lane j of chunk k holds column 4k + j, reduced as columns 0, 1, …, 7.
#define DEPICT_WINDOW_TWO_CHUNKS(VEC, LANES, LOADS, SPLAT)                                 \
    const int rows = 2 * reach + 2;                                                        \
    alignas(32) float dx2[8];                                                              \
    for (int j = 0; j < 8; ++j) {                                                          \
        const float dx = static_cast<float>(bx + j) - x;                                   \
        dx2[j] = dx * dx;                                                                  \
    }                                                                                      \
    const float inv_hs2 = 1.0f / hs2, inv_hr2 = 1.0f / hr2;                                \
    alignas(32) float acc[6][8] = {};                                                      \
    for (int part = 0; part < 8 / LANES; ++part) {                                         \
        const int o = part * LANES;                                                        \
        const VEC one = SPLAT(1.0f), zero = SPLAT(0.0f), cx = SPLAT(c.x), cy = SPLAT(c.y), \
                  cz = SPLAT(c.z), vhr2 = SPLAT(hr2), vhs2 = SPLAT(hs2),                   \
                  vinv_hs2 = SPLAT(inv_hs2), vinv_hr2 = SPLAT(inv_hr2);                    \
        VEC col, ddx2;                                                                     \
        for (int j = 0; j < LANES; ++j) col[j] = static_cast<float>(o + j);                \
        __builtin_memcpy(&ddx2, dx2 + o, sizeof ddx2);                                     \
        VEC w = zero, sx = zero, sy = zero, s0 = zero, s1 = zero, s2 = zero;               \
        for (int r = 0; r < rows; ++r) {                                                   \
            const int qy = by + r;                                                         \
            const float dy = static_cast<float>(qy) - y;                                   \
            const float dy2 = dy * dy;                                                     \
            if (dy2 > hs2) continue;                                                       \
            const std::size_t at = p.at(bx, qy) + static_cast<std::size_t>(o);             \
            VEC a0, a1, a2;                                                                \
            LOADS                                                                          \
            const VEC d0 = a0 - cx, d1 = a1 - cy, d2 = a2 - cz;                            \
            const VEC dr2 = d0 * d0 + d1 * d1 + d2 * d2;                                   \
            const VEC ds2 = ddx2 + SPLAT(dy2);                                             \
            VEC m, val;                                                                    \
            if constexpr (K == Kernel::Flat) {                                             \
                mask = (dr2 <= vhr2) & (ds2 <= vhs2);                                      \
                val = one;                                                                 \
            } else {                                                                       \
                const VEC ws = one - ds2 * vinv_hs2, wr = one - dr2 * vinv_hr2;            \
                mask = (ws >= zero) & (wr >= zero);                                        \
                val = ws * wr;                                                             \
            }                                                                              \
            __builtin_memcpy(&bits, &val, sizeof bits);                                    \
            bits &= mask;                                                                  \
            __builtin_memcpy(&m, &bits, sizeof m);                                         \
            w += m;                                                                        \
            sx += m * col;                                                                 \
            sy += m * SPLAT(static_cast<float>(r));                                        \
            s0 += m * a0;                                                                  \
            s1 += m * a1;                                                                  \
            s2 += m * a2;                                                                  \
        }                                                                                  \
        __builtin_memcpy(acc[0] + o, &w, sizeof w);                                        \
        __builtin_memcpy(acc[1] + o, &sx, sizeof sx);                                      \
        __builtin_memcpy(acc[2] + o, &sy, sizeof sy);                                      \
        __builtin_memcpy(acc[3] + o, &s0, sizeof s0);                                      \
        __builtin_memcpy(acc[4] + o, &s1, sizeof s1);                                      \
        __builtin_memcpy(acc[5] + o, &s2, sizeof s2);                                      \
    }                                                                                      \
    Sum s;                                                                                 \
    for (int j = 0; j < 8; ++j) {                                                          \
        s.w += acc[0][j];                                                                  \
        s.x += acc[1][j];                                                                  \
        s.y += acc[2][j];                                                                  \
        s.c0 += acc[3][j];                                                                 \
        s.c1 += acc[4][j];                                                                 \
        s.c2 += acc[5][j];                                                                 \
    }                                                                                      \
    s.x += s.w * static_cast<float>(bx);                                                   \
    s.y += s.w * static_cast<float>(by);                                                   \
    return s;

template <Kernel K>
Sum window_two_chunks_sse(const Planes& p, int bx, int by, int reach, float x, float y,
                          const glm::vec3& c, float hs2, float hr2) {
    V8i mask, bits;
#define DEPICT_SPLAT4(v) (V8{(v), (v), (v), (v)})
#define DEPICT_LOAD4                             \
    __builtin_memcpy(&a0, p.c0 + at, sizeof a0); \
    __builtin_memcpy(&a1, p.c1 + at, sizeof a1); \
    __builtin_memcpy(&a2, p.c2 + at, sizeof a2);
    DEPICT_WINDOW_TWO_CHUNKS(V8, 4, DEPICT_LOAD4, DEPICT_SPLAT4)
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define DEPICT_MEAN_SHIFT_AVX2 1
typedef float V8x __attribute__((vector_size(32)));
typedef std::int32_t V8xi __attribute__((vector_size(32)));
template <Kernel K>
__attribute__((target("avx2"))) Sum window_two_chunks_avx2(const Planes& p, int bx, int by,
                                                           int reach, float x, float y,
                                                           const glm::vec3& c, float hs2,
                                                           float hr2) {
    V8xi mask, bits;
#define DEPICT_SPLAT8(v) (V8x{(v), (v), (v), (v), (v), (v), (v), (v)})
    DEPICT_WINDOW_TWO_CHUNKS(V8x, 8, DEPICT_LOAD4, DEPICT_SPLAT8)
}
#endif

// The same sum near the picture's border, with bounds checks (pixels outside do not count).
template <Kernel K>
Sum window_sum_border(const Planes& p, int bx, int by, int reach, float x, float y,
                      const glm::vec3& c, float hs2, float hr2) {
    const float inv_hs2 = 1.0f / hs2, inv_hr2 = 1.0f / hr2;
    Sum s;
    for (int qy = std::max(0, by); qy <= std::min(p.height - 1, by + 2 * reach + 1); ++qy) {
        const float dy = static_cast<float>(qy) - y;
        for (int qx = std::max(0, bx); qx <= std::min(p.width - 1, bx + 2 * reach + 1); ++qx) {
            const std::size_t k = p.at(qx, qy);
            const float d0 = p.c0[k] - c.x, d1 = p.c1[k] - c.y, d2 = p.c2[k] - c.z;
            const float dr2 = d0 * d0 + d1 * d1 + d2 * d2;
            const float dx = static_cast<float>(qx) - x;
            const float ds2 = dx * dx + dy * dy;
            float m;
            if constexpr (K == Kernel::Flat) {
                m = (dr2 <= hr2 && ds2 <= hs2) ? 1.0f : 0.0f;
            } else {
                const float ws = 1.0f - ds2 * inv_hs2, wr = 1.0f - dr2 * inv_hr2;
                m = (ws >= 0.0f && wr >= 0.0f) ? ws * wr : 0.0f;
            }
            s.w += m;
            s.x += m * static_cast<float>(qx);
            s.y += m * static_cast<float>(qy);
            s.c0 += m * p.c0[k];
            s.c1 += m * p.c1[k];
            s.c2 += m * p.c2[k];
        }
    }
    return s;
}

template <Kernel K>
Sum window_sum(const Planes& p, int reach, int chunks, float x, float y, const glm::vec3& c,
               float hs2, float hr2) {
    const int bx = static_cast<int>(std::floor(x)) - reach;
    const int by = static_cast<int>(std::floor(y)) - reach;
    if (bx >= 0 && by >= 0 && bx + chunks * kLanes <= p.width && by + 2 * reach + 2 <= p.height) {
        if (chunks == 2) {
#ifdef DEPICT_MEAN_SHIFT_AVX2
            if (use_avx2()) return window_two_chunks_avx2<K>(p, bx, by, reach, x, y, c, hs2, hr2);
#endif
            return window_two_chunks_sse<K>(p, bx, by, reach, x, y, c, hs2, hr2);
        }
        return window_sum_interior<K>(p, bx, by, reach, chunks, x, y, c, hs2, hr2);
    }
    return window_sum_border<K>(p, bx, by, reach, x, y, c, hs2, hr2);
}

template <Kernel K>
long long shift_band(const FeatureImage& f, const Planes& pl, const MeanShiftOptions& o,
                     int band_y0, int band_y1, LargeVector<glm::vec3>& mode,
                     std::vector<std::uint8_t>& done) {
    long long total_iterations = 0;
    const float hs = static_cast<float>(o.sigma_d);
    const float hr = static_cast<float>(o.sigma_r);
    const float hr2 = hr * hr, hs2 = hs * hs;
    const int reach = static_cast<int>(std::ceil(hs));
    const int chunks = (2 * reach + 2 + kLanes - 1) / kLanes;
    const float eps2 = static_cast<float>(o.convergence * o.convergence);
    const float inv_hs2 = 1.0f / hs2, inv_hr2 = 1.0f / hr2;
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
            while (it < o.max_iterations) {
                ++it;
                const Sum s = window_sum<K>(pl, reach, chunks, x, y, c, hs2, hr2);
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
                                break;
                            }
                        }
                    }
                }
            }
            mode[i] = c;
            if (trajectory) done[i] = 1;
            total_iterations += it;
        }
    return total_iterations;
}

}  // namespace

void set_simd_path(int path) { g_simd.store(path); }

Segmentation mean_shift_segment(const FeatureImage& f, const MeanShiftOptions& o,
                                Progress* progress) {
    DEPICT_CHECK(f.width > 0 && f.height > 0 && f.c0.size() == f.size());
    DEPICT_CHECK(o.sigma_d > 0 && o.sigma_r > 0);
    Segmentation s;
    s.width = f.width;
    s.height = f.height;
    const std::size_t n = f.size();
    s.pixel_mode.resize(n);
    std::vector<std::uint8_t> done(o.speedup == Speedup::Trajectory ? n : 0, 0);
    const int reach = static_cast<int>(std::ceil(o.sigma_d));
    const int chunks = (2 * reach + 2 + kLanes - 1) / kLanes;
    DEPICT_CHECK(chunks * kLanes <= 64);
    const Planes pl{f.c0.data(), f.c1.data(), f.c2.data(), f.width, f.height};
    const int bands = (f.height + kBand - 1) / kBand;
    std::vector<long long> band_iterations(static_cast<std::size_t>(bands), 0);
    parallel_for(0, static_cast<std::size_t>(bands), [&](std::size_t b) {
        const int y0 = static_cast<int>(b) * kBand;
        const int y1 = std::min(f.height, y0 + kBand);
        band_iterations[b] =
            o.kernel == Kernel::Flat
                ? shift_band<Kernel::Flat>(f, pl, o, y0, y1, s.pixel_mode, done)
                : shift_band<Kernel::Epanechnikov>(f, pl, o, y0, y1, s.pixel_mode, done);
        if (progress) progress->advance(static_cast<std::size_t>(y1 - y0));
    });

    // Regions: flood fill over the 8-neighbourhood, comparing with the seed's mode (not the
    // neighbour's), so a slow gradient cannot chain into one region.
    s.label.assign(n, -1);
    const float join = static_cast<float>(o.merge_fraction * o.sigma_r);
    const float join2 = join * join;
    struct At {
        int x, y;
    };
    std::vector<At> stack;
    long long valid = 0;
    const long long total_it = std::accumulate(band_iterations.begin(), band_iterations.end(), 0LL);
    const int W = f.width, H = f.height;
    for (std::size_t i = 0; i < n; ++i) {
        if (!f.valid[i]) continue;
        ++valid;
        if (s.label[i] >= 0) continue;
        const int r = static_cast<int>(s.region_mode.size());
        const glm::vec3 seed = s.pixel_mode[i];
        glm::dvec3 sum(0);
        int count = 0;
        s.label[i] = r;
        stack.clear();
        stack.push_back({static_cast<int>(i % static_cast<std::size_t>(W)),
                         static_cast<int>(i / static_cast<std::size_t>(W))});
        while (!stack.empty()) {
            const At a = stack.back();
            stack.pop_back();
            const std::size_t p = static_cast<std::size_t>(a.y) * static_cast<std::size_t>(W) +
                                  static_cast<std::size_t>(a.x);
            sum += glm::dvec3(s.pixel_mode[p]);
            ++count;
            const int y0 = std::max(0, a.y - 1), y1 = std::min(H - 1, a.y + 1);
            const int x0 = std::max(0, a.x - 1), x1 = std::min(W - 1, a.x + 1);
            for (int qy = y0; qy <= y1; ++qy) {
                const std::size_t row = static_cast<std::size_t>(qy) * static_cast<std::size_t>(W);
                for (int qx = x0; qx <= x1; ++qx) {
                    const std::size_t q = row + static_cast<std::size_t>(qx);
                    if (s.label[q] >= 0 || !f.valid[q]) continue;  // the pixel itself is labelled
                    const glm::vec3 d = s.pixel_mode[q] - seed;
                    if (d.x * d.x + d.y * d.y + d.z * d.z > join2) continue;
                    s.label[q] = r;
                    stack.push_back({qx, qy});
                }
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
            const int l =
                s.label[static_cast<std::size_t>(py) * static_cast<std::size_t>(s.width) + px];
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
        for (std::size_t i = 0; i < pts.size(); ++i)
            cells_[key(cell(pts[i]))].push_back(static_cast<int>(i));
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
        return glm::ivec3(static_cast<int>(std::floor(p.x / h_)),
                          static_cast<int>(std::floor(p.y / h_)),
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
                               const TermConstraint* terms, Progress* progress) {
    DEPICT_CHECK(points.size() == weights.size() && bandwidth > 0);
    ColorClusters out;
    const std::size_t n = points.size();
    out.converged.resize(n);
    out.group.assign(n, -1);
    if (n == 0) return out;
    DEPICT_CHECK(!terms || terms->memberships.size() == n);
    // Identical points (same colour, so same memberships) are one point with their weights
    // added: exact, and it spares the work for pictures with repeated content.
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    auto key_less = [&](std::size_t a, std::size_t b) {
        if (points[a].x != points[b].x) return points[a].x < points[b].x;
        if (points[a].y != points[b].y) return points[a].y < points[b].y;
        if (points[a].z != points[b].z) return points[a].z < points[b].z;
        return a < b;
    };
    std::sort(order.begin(), order.end(), key_less);
    std::vector<glm::dvec3> up;              // unique points
    std::vector<double> uw;                  // their summed weights
    std::vector<color::TermMemberships> um;  // their memberships, when terms constrain
    std::vector<std::size_t> unique_of(n);
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = order[k];
        if (k == 0 || points[i] != up.back()) {
            up.push_back(points[i]);
            uw.push_back(0.0);
            if (terms) um.push_back(terms->memberships[i]);
        }
        uw.back() += weights[i];
        unique_of[i] = up.size() - 1;
    }
    const std::size_t m = up.size();
    // Two points may share a kernel or a group only when their term similarity S (Seaborn et
    // al.'s fuzzy intersection) reaches the threshold: pairs, not classes, so two colours on
    // either side of a term boundary (S near 1) still merge.
    auto alike = [&](std::size_t a, std::size_t b) {
        return !terms || color::term_similarity(um[a], um[b]) >= terms->min_similarity;
    };
    const double h2 = bandwidth * bandwidth;
    const ColorGrid grid(up, bandwidth);
    std::vector<glm::dvec3> uconv(m);
    parallel_for(
        0, m,
        [&](std::size_t i) {
            if (progress) progress->advance(0);
            glm::dvec3 x = up[i];
            for (int it = 0; it < 200; ++it) {
                glm::dvec3 sum(0);
                double w = 0;
                grid.near(x, [&](int j) {
                    const glm::dvec3 d = up[static_cast<std::size_t>(j)] - x;
                    if (glm::dot(d, d) <= h2 && alike(static_cast<std::size_t>(j), i)) {
                        sum += uw[static_cast<std::size_t>(j)] * up[static_cast<std::size_t>(j)];
                        w += uw[static_cast<std::size_t>(j)];
                    }
                });
                if (w <= 0) break;
                const glm::dvec3 nx = sum / w;
                const glm::dvec3 d = nx - x;
                x = nx;
                if (glm::dot(d, d) < 1e-6 * h2) break;  // converged within t/1000
            }
            uconv[i] = x;
        },
        16);
    for (std::size_t i = 0; i < n; ++i) out.converged[i] = uconv[unique_of[i]];

    // Grouping, seeds in decreasing weight (summed over identical points).
    std::vector<std::size_t> seeds(m);
    std::iota(seeds.begin(), seeds.end(), 0);
    std::stable_sort(seeds.begin(), seeds.end(),
                     [&](std::size_t a, std::size_t b) { return uw[a] > uw[b]; });
    std::vector<int> ugroup(m, -1);
    const ColorGrid cgrid(uconv, 0.5 * bandwidth);
    const double g2 = 0.25 * h2;
    for (std::size_t s : seeds) {
        if (ugroup[s] >= 0) continue;
        const int g = static_cast<int>(out.centre.size());
        out.centre.push_back(uconv[s]);
        ugroup[s] = g;
        cgrid.near(uconv[s], [&](int j) {
            const std::size_t u = static_cast<std::size_t>(j);
            if (ugroup[u] >= 0 || !alike(u, s)) return;
            const glm::dvec3 d = uconv[u] - uconv[s];
            if (glm::dot(d, d) <= g2) ugroup[u] = g;
        });
    }
    for (std::size_t i = 0; i < n; ++i) out.group[i] = ugroup[unique_of[i]];
    return out;
}

}  // namespace depict::palette
