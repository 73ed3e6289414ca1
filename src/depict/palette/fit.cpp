// A palette of a given size that stands for the picture (--max-colors N, docs/palette.md): the
// prototypes at the tolerance that leaves at most N, completed to N and refined by weighted
// k-means in the palette space over the picture's colours, kept only when that lowers the mean
// CIEDE2000 from the pixels to their nearest colour.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <utility>

#include "depict/color/difference.h"
#include "depict/core/parallel.h"
#include "depict/palette/palette.h"

namespace depict::palette {
namespace {

// The picture's colours: a 3D histogram in the palette space with bins of 1 unit (a third of
// the just-noticeable difference) over the visible pixels, or over about 2^18 of them at a
// regular stride in larger pictures: each bin's mean colour and count.
struct Samples {
    std::vector<glm::dvec3> color, lab;
    std::vector<double> weight;
};

Samples histogram(const FeatureImage& f) {
    const std::size_t n = f.size();
    const std::size_t stride = std::max<std::size_t>(1, n >> 18);
    std::vector<std::pair<std::uint64_t, std::size_t>> keyed;
    keyed.reserve(n / stride + 1);
    for (std::size_t i = 0; i < n; i += stride) {
        if (!f.valid[i]) continue;
        const glm::vec3 c = f.color(i);
        auto bin = [](float v) {
            return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v)) +
                                              (1 << 20)) &
                   0x1fffff;
        };
        keyed.emplace_back((bin(c.x) << 42) | (bin(c.y) << 21) | bin(c.z), i);
    }
    std::sort(keyed.begin(), keyed.end());
    Samples s;
    for (std::size_t k = 0; k < keyed.size();) {
        std::size_t e = k;
        glm::dvec3 sum(0);
        for (; e < keyed.size() && keyed[e].first == keyed[k].first; ++e)
            sum += glm::dvec3(f.color(keyed[e].second));
        s.color.push_back(sum / static_cast<double>(e - k));
        s.weight.push_back(static_cast<double>(e - k));
        k = e;
    }
    return s;
}

void add_lab(Samples& s, color::Space space) {
    s.lab.resize(s.color.size());
    parallel_for(
        0, s.color.size(), [&](std::size_t i) { s.lab[i] = space_to_lab(s.color[i], space); },
        1024);
}

// Index of the nearest centre (Euclidean in the space; ties to the lower index).
int nearest(const std::vector<glm::dvec3>& centres, const glm::dvec3& c) {
    int best = 0;
    double bd = 1e300;
    for (std::size_t k = 0; k < centres.size(); ++k) {
        const glm::dvec3 d = centres[k] - c;
        const double dd = glm::dot(d, d);
        if (dd < bd) bd = dd, best = static_cast<int>(k);
    }
    return best;
}

// Mean CIEDE2000 from the samples to their nearest colour, the colours as they are written
// (the prototype's sRGB, clamped to the gamut).
double mean_de2000(const Samples& s, const std::vector<glm::dvec3>& centres, color::Space space) {
    std::vector<glm::dvec3> labs;
    for (const auto& c : centres)
        labs.push_back(color::srgb_to_lab(
            glm::clamp(color::lab_to_srgb(space_to_lab(c, space)), glm::dvec3(0), glm::dvec3(1))));
    std::vector<double> part(s.color.size());
    parallel_for(
        0, s.color.size(),
        [&](std::size_t i) {
            double best = 1e300;
            for (const auto& q : labs) best = std::min(best, color::delta_e2000(s.lab[i], q));
            part[i] = best * s.weight[i];
        },
        256);
    const double w = std::accumulate(s.weight.begin(), s.weight.end(), 0.0);
    return w > 0 ? std::accumulate(part.begin(), part.end(), 0.0) / w : 0.0;
}

// The sample farthest from the colour `own(i)` stands for it (squared distance × weight; ties
// to the lower index): {its index, that distance}, or {0, −1} without samples.
template <class Own>
std::pair<std::size_t, double> farthest(const Samples& s, Own own) {
    std::pair<std::size_t, double> best{0, -1.0};
    for (std::size_t i = 0; i < s.color.size(); ++i) {
        const glm::dvec3 d = s.color[i] - own(i);
        const double dd = glm::dot(d, d) * s.weight[i];
        if (dd > best.second) best = {i, dd};
    }
    return best;
}

// Weighted k-means (Lloyd) from `centres`; an empty cluster restarts at the sample farthest
// from its centre. Deterministic: fixed sample order, ties to the lower index.
void lloyd(const Samples& s, std::vector<glm::dvec3>& centres) {
    std::vector<int> assign(s.color.size(), -1);
    for (int iter = 0; iter < 50; ++iter) {
        std::vector<int> next(s.color.size());
        parallel_for(
            0, s.color.size(), [&](std::size_t i) { next[i] = nearest(centres, s.color[i]); },
            1024);
        const bool same = next == assign;
        assign = std::move(next);
        if (same) break;
        std::vector<glm::dvec3> sum(centres.size(), glm::dvec3(0));
        std::vector<double> w(centres.size(), 0.0);
        for (std::size_t i = 0; i < s.color.size(); ++i) {
            sum[static_cast<std::size_t>(assign[i])] += s.weight[i] * s.color[i];
            w[static_cast<std::size_t>(assign[i])] += s.weight[i];
        }
        for (std::size_t k = 0; k < centres.size(); ++k) {
            if (w[k] > 0) {
                centres[k] = sum[k] / w[k];
                continue;
            }
            const auto [pick, far] = farthest(
                s, [&](std::size_t i) { return centres[static_cast<std::size_t>(assign[i])]; });
            if (far >= 0) centres[k] = s.color[pick];
        }
    }
}

}  // namespace

bool fit_palette_size(Extraction& ex, int n, const PaletteOptions& o) {
    if (n <= 0 || ex.palette.prototypes.empty()) return false;
    Samples s = histogram(ex.features);
    if (s.color.empty()) return false;
    add_lab(s, o.space);
    std::vector<glm::dvec3> start;
    for (const auto& p : ex.palette.prototypes) start.push_back(p.mean);
    // Completed to N: each time the sample farthest (weighted) from its nearest colour.
    while (static_cast<int>(start.size()) < n && start.size() < s.color.size()) {
        const auto [pick, far] = farthest(s, [&](std::size_t i) {
            return start[static_cast<std::size_t>(nearest(start, s.color[i]))];
        });
        if (far <= 0) break;
        start.push_back(s.color[pick]);
    }
    std::vector<glm::dvec3> fitted = start;
    lloyd(s, fitted);
    const double before = mean_de2000(s, start, o.space);
    const double after = mean_de2000(s, fitted, o.space);
    if (!(after < before) && start.size() == ex.palette.prototypes.size()) return false;
    const std::vector<glm::dvec3>& centres = after < before ? fitted : start;

    // The new prototypes: statistics over the visible pixels nearest to each colour.
    const FeatureImage& f = ex.features;
    const std::size_t groups = centres.size();
    LargeVector<int> pixel(f.size(), -1);
    parallel_for(
        0, f.size(),
        [&](std::size_t i) {
            if (f.valid[i]) pixel[i] = nearest(centres, glm::dvec3(f.color(i)));
        },
        4096);
    std::vector<glm::dvec3> sum(groups, glm::dvec3(0)), pos_sum(groups, glm::dvec3(0));
    std::vector<glm::dmat3> outer(groups, glm::dmat3(0));
    std::vector<long long> count(groups, 0);
    long long total = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
        const int g = pixel[i];
        if (g < 0) continue;
        const glm::dvec3 c(f.color(i));
        sum[static_cast<std::size_t>(g)] += c;
        outer[static_cast<std::size_t>(g)] += glm::dmat3(c * c.x, c * c.y, c * c.z);
        pos_sum[static_cast<std::size_t>(g)] +=
            glm::dvec3(static_cast<double>(i % static_cast<std::size_t>(f.width)),
                       static_cast<double>(i / static_cast<std::size_t>(f.width)), 0.0);
        ++count[static_cast<std::size_t>(g)];
        ++total;
    }
    std::vector<Prototype> protos;
    std::vector<int> group_of;  // per prototype, its centre
    for (std::size_t g = 0; g < groups; ++g) {
        if (count[g] == 0) continue;
        group_of.push_back(static_cast<int>(g));
        Prototype p = make_prototype(sum[g], outer[g], count[g], o.space);
        p.mode = centres[g];
        p.share = static_cast<double>(count[g]) / static_cast<double>(total);
        p.centroid = glm::dvec2(pos_sum[g]) / static_cast<double>(count[g]);
        protos.push_back(p);
    }
    // Order as extract_palette does: most pixels first, then lighter first.
    std::vector<int> order(protos.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        if (protos[a].pixels != protos[b].pixels) return protos[a].pixels > protos[b].pixels;
        return protos[a].lab.x > protos[b].lab.x;
    });
    ex.palette.prototypes.clear();
    std::vector<int> rank(groups, -1);  // centre → prototype
    for (std::size_t k = 0; k < order.size(); ++k) {
        const auto q = static_cast<std::size_t>(order[k]);
        ex.palette.prototypes.push_back(protos[q]);
        rank[static_cast<std::size_t>(group_of[q])] = static_cast<int>(k);
    }
    const auto& pp = ex.palette.prototypes;
    // Each pixel is painted with the prototype of its nearest colour; each region of interest
    // with its mode's.
    parallel_for(
        0, f.size(),
        [&](std::size_t i) {
            ex.pixel_prototype[i] = pixel[i] >= 0 ? rank[static_cast<std::size_t>(pixel[i])] : -1;
        },
        4096);
    std::vector<glm::dvec3> modes;
    for (const auto& p : pp) modes.push_back(p.mode);
    for (std::size_t r = 0; r < ex.region_prototype.size(); ++r)
        if (ex.region_prototype[r] >= 0)
            ex.region_prototype[r] = nearest(modes, ex.segmentation.region_mode[r]);
    ex.kept_pixels = total;
    double de = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
        if (ex.pixel_prototype[i] >= 0)
            de += glm::length(glm::dvec3(f.color(i)) -
                              pp[static_cast<std::size_t>(ex.pixel_prototype[i])].mean);
    ex.mean_delta_e = total > 0 ? de / static_cast<double>(total) : 0.0;
    ex.mean_delta_e2000 = centres == fitted ? after : before;
    return true;
}

}  // namespace depict::palette
