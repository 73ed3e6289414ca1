#include "depict/palette/palette.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <glm/geometric.hpp>
#include <numeric>

#include "depict/color/difference.h"
#include "depict/core/check.h"
#include "depict/core/error.h"
#include "depict/core/log.h"
#include "depict/core/parallel.h"
#include "depict/core/progress.h"
#include "depict/image/filter.h"

namespace depict::palette {
namespace {

constexpr float kInvalid = 1e6f;  // colour of background pixels: never inside any window

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

glm::dvec3 clamp01(const glm::dvec3& v) { return glm::clamp(v, glm::dvec3(0), glm::dvec3(1)); }

}  // namespace

void validate_options(const PaletteOptions& o) {
    auto bad = [](const std::string& what) { throw InputError(what); };
    if (!(o.tolerance > 0 && o.tolerance <= 1000))
        bad(fmt::format("--tolerance must be in (0, 1000], got {}", o.tolerance));
    if (!(o.mean_shift.sigma_d > 0 && o.mean_shift.sigma_d <= 30))
        bad(fmt::format("--sigma-d must be in (0, 30] pixels, got {}", o.mean_shift.sigma_d));
    if (!(o.mean_shift.sigma_r > 0 && o.mean_shift.sigma_r <= 1000))
        bad(fmt::format("--sigma-r must be in (0, 1000], got {}", o.mean_shift.sigma_r));
    if (!(o.mean_shift.convergence > 0 && o.mean_shift.convergence < 1))
        bad("the mean-shift convergence threshold must be in (0, 1)");
    if (o.mean_shift.max_iterations < 1 || o.mean_shift.max_iterations > 10000)
        bad("the mean-shift iteration limit must be in [1, 10000]");
    if (!(o.mean_shift.merge_fraction > 0 && o.mean_shift.merge_fraction <= 1))
        bad("--merge-fraction must be in (0, 1]");
    if (o.max_colors < 0 || o.max_colors > 10000) bad("--max-colors must be in [1, 10000]");
    if (!(o.alpha_threshold >= 0 && o.alpha_threshold <= 1))
        bad("the alpha threshold must be in [0, 1]");
    if (!(o.background_tolerance >= 0 && o.background_tolerance <= 1000))
        bad("--background-tolerance must be in [0, 1000]");
    if (o.max_pixels < 1) bad("--max-pixels must be at least 1");
    if (!(o.term_similarity >= 0 && o.term_similarity <= 1))
        bad(fmt::format("--term-similarity must be in [0, 1], got {}", o.term_similarity));
}

color::Space parse_palette_space(const std::string& name) {
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (lower == "lab" || lower == "cie76") return color::Space::Lab;
    if (lower == "din99") return color::Space::Din99;
    if (lower == "din99b") return color::Space::Din99b;
    if (lower == "din99c") return color::Space::Din99c;
    if (lower == "din99d") return color::Space::Din99d;
    if (lower == "din99o") return color::Space::Din99o;
    throw InputError(
        "--metric must be lab, din99, din99b, din99c, din99d or din99o (a Euclidean "
        "distance in a colour space), got '" +
        name + "'");
}

std::string palette_space_name(color::Space s) { return color::space_name(s); }

glm::dvec3 linear_to_space(const glm::dvec3& linear, color::Space s) {
    return color::convert(linear, color::Space::Linear, s);
}
glm::dvec3 space_to_lab(const glm::dvec3& v, color::Space s) {
    return s == color::Space::Lab ? v : color::convert(v, s, color::Space::Lab);
}
glm::dvec3 lab_to_space(const glm::dvec3& lab, color::Space s) {
    return s == color::Space::Lab ? lab : color::convert(lab, color::Space::Lab, s);
}
glm::dvec3 space_to_linear(const glm::dvec3& v, color::Space s) {
    return clamp01(color::convert(v, s, color::Space::Linear));
}

void refresh_prototype(Prototype& p, color::Space space) {
    p.lab = space_to_lab(p.mean, space);
    p.srgb = clamp01(color::lab_to_srgb(p.lab));
    p.memberships = color::term_memberships(p.lab);
    p.term = color::dominant_term(p.memberships);
    p.membership = p.memberships[static_cast<int>(p.term)];
    Eigen::Matrix3d c;
    for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) c(r, k) = p.covariance[k][r];
    c = 0.5 * (c + c.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(c);
    for (int k = 0; k < 3; ++k) {
        const int src = 2 - k;  // decreasing
        p.variances[k] = std::max(0.0, es.eigenvalues()(src));
        Eigen::Vector3d v = es.eigenvectors().col(src);
        int big = 0;  // sign convention: the largest component positive (deterministic)
        for (int j = 1; j < 3; ++j)
            if (std::abs(v(j)) > std::abs(v(big)) + 1e-12) big = j;
        if (v(big) < 0) v = -v;
        p.axes[k] = glm::dvec3(v(0), v(1), v(2));
    }
}

Prototype make_prototype(const glm::dvec3& sum, const glm::dmat3& sum_outer, long long count,
                         color::Space space) {
    DEPICT_CHECK(count > 0);
    Prototype p;
    p.pixels = count;
    const double n = static_cast<double>(count);
    p.mean = sum / n;
    for (int k = 0; k < 3; ++k)
        for (int r = 0; r < 3; ++r)
            p.covariance[k][r] = sum_outer[k][r] / n - p.mean[k] * p.mean[r];
    refresh_prototype(p, space);
    return p;
}

std::pair<int, int> analysed_size(int width, int height, long long max_pixels) {
    const long long area = static_cast<long long>(width) * height;
    if (area <= max_pixels) return {width, height};
    const double f = std::sqrt(static_cast<double>(max_pixels) / static_cast<double>(area));
    return {std::max(1, static_cast<int>(std::floor(width * f))),
            std::max(1, static_cast<int>(std::floor(height * f)))};
}

FeatureImage to_features(const image::Image& img, const PaletteOptions& o) {
    FeatureImage f;
    f.width = img.width();
    f.height = img.height();
    const std::size_t n = f.size();
    f.c0.resize(n);
    f.c1.resize(n);
    f.c2.resize(n);
    f.valid.assign(n, 0);
    std::optional<glm::dvec3> bg;
    if (o.background) bg = linear_to_space(color::srgb_to_linear(*o.background), o.space);
    const double bg2 = o.background_tolerance * o.background_tolerance;
    // Pictures repeat colours (8-bit sources have at most 2^24): a small direct-mapped cache
    // per band of rows spares most conversions; hits return the same bits as a conversion.
    constexpr int kBandRows = 32;
    constexpr std::size_t kCache = 4096;
    const std::size_t bands = (static_cast<std::size_t>(f.height) + kBandRows - 1) / kBandRows;
    parallel_for(0, bands, [&](std::size_t b) {
        struct Entry {
            glm::vec3 key{-1.0f};
            glm::dvec3 value{0.0};
        };
        std::vector<Entry> cache(kCache);
        const std::size_t y1 = std::min(static_cast<std::size_t>(f.height), (b + 1) * kBandRows);
        for (std::size_t y = b * kBandRows; y < y1; ++y)
            for (std::size_t x = 0; x < static_cast<std::size_t>(f.width); ++x) {
                const std::size_t i = y * static_cast<std::size_t>(f.width) + x;
                const glm::vec4 px = img.pixels()[i];
                bool ok = px.a >= o.alpha_threshold && px.a > 0.0f;
                glm::dvec3 c(kInvalid);
                if (ok) {
                    const glm::vec3 rgb =
                        glm::clamp(glm::vec3(px), glm::vec3(0.0f), glm::vec3(1.0f));
                    std::uint32_t h[3];
                    std::memcpy(h, &rgb, sizeof h);
                    const std::size_t slot =
                        ((h[0] * 73856093u) ^ (h[1] * 19349663u) ^ (h[2] * 83492791u)) % kCache;
                    Entry& e = cache[slot];
                    if (e.key != rgb) {
                        e.key = rgb;
                        e.value = linear_to_space(glm::dvec3(rgb), o.space);
                    }
                    c = e.value;
                    if (bg) {
                        const glm::dvec3 d = c - *bg;
                        if (glm::dot(d, d) <= bg2) ok = false;
                    }
                }
                if (!ok) c = glm::dvec3(kInvalid);
                f.c0[i] = static_cast<float>(c.x);
                f.c1[i] = static_cast<float>(c.y);
                f.c2[i] = static_cast<float>(c.z);
                f.valid[i] = ok ? 1 : 0;
            }
    });
    if (std::find(f.valid.begin(), f.valid.end(), 1) == f.valid.end())
        throw InputError(
            o.background ? "no visible pixel: the picture is transparent or all background colour"
                         : "no visible pixel: the picture is fully transparent");
    return f;
}

Extraction extract_palette(const image::Image& input, const PaletteOptions& o, Progress* progress) {
    validate_options(o);
    if (input.empty()) throw InputError("empty picture");
    Extraction ex;
    ex.options = o;
    ex.input_width = input.width();
    ex.input_height = input.height();
    image::Image resized;
    const image::Image* img = &input;
    const auto [w, h] = analysed_size(input.width(), input.height(), o.max_pixels);
    if (w != input.width() || h != input.height()) {
        log::info("palette: {}x{} is over --max-pixels {}; analysing it at {}x{}", input.width(),
                  input.height(), o.max_pixels, w, h);
        resized = image::resize(input, w, h, image::ResampleFilter::Box);
        img = &resized;
    }
    auto t0 = std::chrono::steady_clock::now();
    ex.features = to_features(*img, o);
    const FeatureImage& f = ex.features;
    ex.seconds_features = seconds_since(t0);

    // Stage 1
    t0 = std::chrono::steady_clock::now();
    ex.segmentation = mean_shift_segment(f, o.mean_shift, progress);
    ex.seconds_segment = seconds_since(t0);
    Segmentation& seg = ex.segmentation;
    ex.regions = static_cast<int>(seg.region_mode.size());
    ex.valid_pixels = std::count(f.valid.begin(), f.valid.end(), 1);

    // Stage 2
    t0 = std::chrono::steady_clock::now();
    ex.kept_regions = denoise(seg, o.mean_shift.sigma_d);
    ex.seconds_denoise = seconds_since(t0);
    if (ex.kept_regions == 0)
        throw InputError(fmt::format(
            "no region of interest: no region of the {}x{} picture holds a disc of diameter "
            "--sigma-d {} (try a smaller --sigma-d or a larger --sigma-r)",
            f.width, f.height, o.mean_shift.sigma_d));

    // Stage 3: mean shift on the kept modes, weighted by region size.
    t0 = std::chrono::steady_clock::now();
    std::vector<int> kept;
    for (int r = 0; r < ex.regions; ++r)
        if (seg.region_kept[r]) kept.push_back(r);
    std::vector<glm::dvec3> modes(kept.size());
    std::vector<double> weights(kept.size());
    TermConstraint terms;  // the modes' term memberships, only when terms are kept apart
    terms.min_similarity = o.term_similarity;
    for (std::size_t k = 0; k < kept.size(); ++k) {
        modes[k] = seg.region_mode[kept[k]];
        weights[k] = seg.region_size[kept[k]];
        if (o.keep_terms_apart)
            terms.memberships.push_back(color::term_memberships(space_to_lab(modes[k], o.space)));
    }
    // --max-colors: grow t by 10 % until at most N prototypes remain, then bisect between the
    // last t with too many and the first with few enough, so the count comes as close to N as
    // the picture allows (a count can be skipped: merging is not one prototype at a time).
    double t = o.tolerance;
    auto run = [&](double tol) {
        return color_mean_shift(modes, weights, tol, o.keep_terms_apart ? &terms : nullptr,
                                progress);
    };
    ColorClusters clusters = run(t);
    const auto count_of = [](const ColorClusters& c) { return static_cast<int>(c.centre.size()); };
    if (o.max_colors > 0 && count_of(clusters) > o.max_colors) {
        double lo = t;
        for (int round = 0; count_of(clusters) > o.max_colors; ++round) {
            if (t >= 400 || round >= 80) {
                ex.max_colors_reached = false;
                log::warn(
                    "palette: {} prototypes remain at tolerance {:.3g}; --max-colors {} is "
                    "not reached{}",
                    clusters.centre.size(), t, o.max_colors,
                    o.keep_terms_apart ? " (basic colour terms are kept apart)" : "");
                break;
            }
            lo = t;
            t *= 1.1;
            clusters = run(t);
        }
        if (ex.max_colors_reached)
            for (int k = 0; k < 8; ++k) {
                const double mid = 0.5 * (lo + t);
                ColorClusters c = run(mid);
                if (count_of(c) <= o.max_colors) {
                    t = mid;
                    clusters = std::move(c);
                } else {
                    lo = mid;
                }
            }
    }
    ex.tolerance_used = t;
    ex.seconds_cluster = seconds_since(t0);

    // Stage 4: PCA over each prototype's pixels (their own colours, not their modes).
    t0 = std::chrono::steady_clock::now();
    const std::size_t groups = clusters.centre.size();
    std::vector<int> region_group(ex.regions, -1);
    for (std::size_t k = 0; k < kept.size(); ++k) region_group[kept[k]] = clusters.group[k];
    // Sums per prototype, over fixed bands of rows in parallel, added in band order (the same
    // bits whatever the thread count).
    struct Acc {
        glm::dvec3 sum{0};
        glm::dmat3 outer{0};
        glm::dvec2 pos{0};
        long long count = 0;
    };
    const std::size_t n = f.size();
    const std::size_t parts = groups <= 4096 ? 16 : 1;
    std::vector<std::vector<Acc>> part_acc(parts, std::vector<Acc>(groups));
    parallel_for(0, parts, [&](std::size_t b) {
        auto& acc = part_acc[b];
        const std::size_t y0 = b * static_cast<std::size_t>(f.height) / parts;
        const std::size_t y1 = (b + 1) * static_cast<std::size_t>(f.height) / parts;
        for (std::size_t y = y0; y < y1; ++y)
            for (std::size_t x = 0; x < static_cast<std::size_t>(f.width); ++x) {
                const std::size_t i = y * static_cast<std::size_t>(f.width) + x;
                const int l = seg.label[i];
                if (l < 0) continue;
                const int g = region_group[static_cast<std::size_t>(l)];
                if (g < 0) continue;
                Acc& a = acc[static_cast<std::size_t>(g)];
                const glm::dvec3 c(f.color(i));
                a.sum += c;
                a.outer += glm::dmat3(c * c.x, c * c.y, c * c.z);
                a.pos += glm::dvec2(static_cast<double>(x), static_cast<double>(y));
                ++a.count;
            }
    });
    std::vector<glm::dvec3> sum(groups, glm::dvec3(0));
    std::vector<glm::dmat3> outer(groups, glm::dmat3(0));
    std::vector<glm::dvec2> pos(groups, glm::dvec2(0));
    std::vector<long long> count(groups, 0);
    for (std::size_t b = 0; b < parts; ++b)
        for (std::size_t g = 0; g < groups; ++g) {
            const Acc& a = part_acc[b][g];
            sum[g] += a.sum;
            outer[g] += a.outer;
            pos[g] += a.pos;
            count[g] += a.count;
            ex.kept_pixels += a.count;
        }
    std::vector<Prototype> protos(groups);
    for (std::size_t g = 0; g < groups; ++g) {
        protos[g] = make_prototype(sum[g], outer[g], count[g], o.space);
        protos[g].mode = clusters.centre[g];
        protos[g].share = static_cast<double>(count[g]) / static_cast<double>(ex.kept_pixels);
        protos[g].centroid = pos[g] / static_cast<double>(count[g]);
    }
    // Order: largest share first, then lighter first; remap the groups.
    std::vector<int> order(groups);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        if (protos[a].pixels != protos[b].pixels) return protos[a].pixels > protos[b].pixels;
        return protos[a].lab.x > protos[b].lab.x;
    });
    std::vector<int> rank(groups);
    ex.palette.space = o.space;
    for (std::size_t k = 0; k < groups; ++k) {
        rank[order[k]] = static_cast<int>(k);
        ex.palette.prototypes.push_back(protos[order[k]]);
    }
    ex.region_prototype.assign(ex.regions, -1);
    for (int r = 0; r < ex.regions; ++r)
        if (region_group[r] >= 0) ex.region_prototype[r] = rank[region_group[r]];

    // Every visible pixel gets a prototype: its region's, or for a region too thin to be a
    // region of interest, the prototype nearest to that region's mode.
    const auto& pp = ex.palette.prototypes;
    std::vector<int> region_nearest(ex.regions, -1);
    // Exact nearest prototype: candidates by increasing lightness difference from the query,
    // stopping once that difference alone exceeds the best distance.
    std::vector<int> by_l(pp.size());
    std::iota(by_l.begin(), by_l.end(), 0);
    std::stable_sort(by_l.begin(), by_l.end(), [&](int a, int b) {
        return pp[static_cast<std::size_t>(a)].mean.x < pp[static_cast<std::size_t>(b)].mean.x;
    });
    std::vector<double> sorted_l(pp.size());
    for (std::size_t k = 0; k < pp.size(); ++k)
        sorted_l[k] = pp[static_cast<std::size_t>(by_l[k])].mean.x;
    parallel_for(
        0, static_cast<std::size_t>(ex.regions),
        [&](std::size_t r) {
            if (ex.region_prototype[r] >= 0) {
                region_nearest[r] = ex.region_prototype[r];
                return;
            }
            const glm::dvec3 q = seg.region_mode[r];
            double best = 1e300;
            int pick = -1;
            auto consider = [&](std::size_t k) {
                const int idx = by_l[k];
                const glm::dvec3 d = pp[static_cast<std::size_t>(idx)].mean - q;
                const double d2 = glm::dot(d, d);
                if (d2 < best || (d2 == best && idx < pick)) {
                    best = d2;
                    pick = idx;
                }
            };
            const std::size_t mid = static_cast<std::size_t>(
                std::lower_bound(sorted_l.begin(), sorted_l.end(), q.x) - sorted_l.begin());
            std::size_t lo = mid, hi = mid;  // [lo, hi) visited
            while (lo > 0 || hi < sorted_l.size()) {
                const double dl = lo > 0 ? q.x - sorted_l[lo - 1] : 1e300;
                const double dh = hi < sorted_l.size() ? sorted_l[hi] - q.x : 1e300;
                if (std::min(dl, dh) * std::min(dl, dh) > best) break;
                if (dl <= dh)
                    consider(--lo);
                else
                    consider(hi++);
            }
            region_nearest[r] = pick;
        },
        256);
    ex.pixel_prototype.resize(n);
    parallel_for(
        0, n,
        [&](std::size_t i) {
            ex.pixel_prototype[i] =
                seg.label[i] >= 0 ? region_nearest[static_cast<std::size_t>(seg.label[i])] : -1;
        },
        4096);
    // Mean colour differences of the kept pixels to their prototype: ΔE in the space over all
    // of them, CIEDE2000 over about 2^16 of them at a regular stride (it is costly).
    const std::size_t stride =
        std::max<std::size_t>(1, static_cast<std::size_t>(ex.kept_pixels) >> 16);
    const std::size_t rows = static_cast<std::size_t>(f.height);
    std::vector<double> row_de(rows, 0.0), row_de00(rows, 0.0);
    std::vector<long long> row_n00(rows, 0);
    parallel_for(0, rows, [&](std::size_t y) {
        for (std::size_t x = 0; x < static_cast<std::size_t>(f.width); ++x) {
            const std::size_t i = y * static_cast<std::size_t>(f.width) + x;
            const int l = seg.label[i];
            if (l < 0 || ex.region_prototype[static_cast<std::size_t>(l)] < 0) continue;
            const Prototype& q = pp[static_cast<std::size_t>(ex.pixel_prototype[i])];
            const glm::dvec3 c(f.color(i));
            row_de[y] += glm::length(c - q.mean);
            if (i % stride == 0) {
                row_de00[y] += color::delta_e2000(space_to_lab(c, o.space), q.lab);
                ++row_n00[y];
            }
        }
    });
    if (ex.kept_pixels > 0) {
        ex.mean_delta_e = std::accumulate(row_de.begin(), row_de.end(), 0.0) /
                          static_cast<double>(ex.kept_pixels);
        const long long n00 = std::accumulate(row_n00.begin(), row_n00.end(), 0LL);
        ex.mean_delta_e2000 = n00 > 0 ? std::accumulate(row_de00.begin(), row_de00.end(), 0.0) /
                                            static_cast<double>(n00)
                                      : 0.0;
    }
    ex.seconds_pca = seconds_since(t0);
    if (o.max_colors > 0 && o.fit_max_colors) {
        t0 = std::chrono::steady_clock::now();
        fit_palette_size(ex, o.max_colors, o);
        ex.seconds_fit = seconds_since(t0);
    }
    return ex;
}

}  // namespace depict::palette
