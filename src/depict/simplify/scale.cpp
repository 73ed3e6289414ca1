#include "depict/simplify/scale.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <limits>
#include <numeric>
#include <vector>

#include "depict/core/error.h"
#include "depict/simplify/epsilon_line.h"

namespace depict::simplify {

namespace {

double cross(glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// The largest distance between two of the points: their convex hull (monotone chain), then
// rotating calipers over its antipodal pairs.
float diameter(std::vector<glm::dvec2> p) {
    std::sort(p.begin(), p.end(),
              [](glm::dvec2 a, glm::dvec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    p.erase(std::unique(p.begin(), p.end()), p.end());
    if (p.size() < 2) return 0.0f;
    std::vector<glm::dvec2> h(2 * p.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {  // lower hull
        while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
        h[k++] = p[i];
    }
    for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {  // upper hull
        while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
        h[k++] = p[i];
    }
    h.resize(k - 1);  // counter-clockwise, the first point not repeated
    const std::size_t n = h.size();
    if (n < 3) return static_cast<float>(glm::distance(h.front(), h.back()));
    double best = 0.0;
    for (std::size_t i = 0, j = 1; i < n; ++i) {
        const std::size_t ni = (i + 1) % n;
        while (std::abs(cross(h[i], h[ni], h[(j + 1) % n])) > std::abs(cross(h[i], h[ni], h[j])))
            j = (j + 1) % n;
        best = std::max({best, glm::distance(h[i], h[j]), glm::distance(h[ni], h[j])});
    }
    return static_cast<float>(best);
}

}  // namespace

AutoScale auto_scale(const drawing::Drawing& d) {
    AutoScale s;
    std::vector<glm::dvec2> all;
    double length = 0.0;
    std::vector<double> stroke_lengths;
    for (const auto& st : d.strokes) {
        double own = 0.0;
        for (std::size_t i = 0; i < st.samples.size(); ++i) {
            if (!std::isfinite(st.samples[i].position.x) ||
                !std::isfinite(st.samples[i].position.y))
                throw InputError(
                    "cannot choose ε automatically: a stroke has a point that is not finite");
            all.push_back(glm::dvec2(st.samples[i].position));
            if (i) own += glm::distance(st.samples[i - 1].position, st.samples[i].position);
        }
        length += own;
        stroke_lengths.push_back(own);
    }
    s.diameter = diameter(std::move(all));
    if (!(s.diameter > 0.0f) || !std::isfinite(s.diameter))
        throw InputError("cannot choose ε automatically: the drawing has no finite extent");
    s.step = std::max(s.diameter / 1000.0f, static_cast<float>(length / 100000.0));

    // Regular samples (linear between the input's), their unit direction and stroke.
    std::vector<glm::vec2> p, dir;
    std::vector<int> owner;
    for (std::size_t si = 0; si < d.strokes.size(); ++si) {
        const auto& in = d.strokes[si].samples;
        const std::size_t first = p.size();
        float carry = 0.0f;  // arc length from the last sample placed to the current vertex
        for (std::size_t i = 0; i + 1 < in.size(); ++i) {
            const glm::vec2 a = in[i].position, b = in[i + 1].position;
            const float seg = glm::distance(a, b);
            if (!(seg > 0.0f)) continue;
            float t = p.size() == first ? 0.0f : s.step - carry;
            for (; t < seg; t += s.step) p.push_back(a + (b - a) * (t / seg));
            carry = seg - (t - s.step);
        }
        const std::size_t n = p.size() - first;
        if (n < 3) {  // too short to have a direction
            p.resize(first);
            continue;
        }
        for (std::size_t k = 0; k < n; ++k) {
            const glm::vec2 t = p[first + std::min(k + 1, n - 1)] - p[first + (k ? k - 1 : 0)];
            const float l = glm::length(t);
            dir.push_back(l > 0.0f ? t / l : glm::vec2(0.0f));
            owner.push_back(static_cast<int>(si));
        }
    }
    s.samples = p.size();
    const float reach = kAutoScaleReach * s.diameter;
    std::vector<float> dist;
    if (!p.empty()) {
        // Nearest search by growing rings of cells: stop once the ring is beyond the best.
        const float cell = std::max(reach / 8.0f, s.step);
        const SampleGrid grid(p, cell);
        const int rings = static_cast<int>(std::ceil(reach / cell));
        // The samples are measured in a strided order under a budget of candidate visits, so
        // a drawing piled into a few cells is measured on a spread of its samples in bounded
        // time (and the same samples every time).
        const std::size_t n = p.size();
        std::size_t stride = 7919;  // coprime with n: the order visits every sample once
        while (std::gcd(n, stride) != 1) ++stride;
        long long budget = 50'000'000;
        for (std::size_t q = 0, i = 0; q < n && budget > 0; ++q, i = (i + stride) % n) {
            float best = reach * reach;
            bool found = false;
            for (int r = 1; r <= rings; ++r) {  // r = 1 holds the sample's own cell
                grid.near(p[i], r, [&](int j) {
                    --budget;
                    const auto jj = static_cast<std::size_t>(j);
                    if (owner[jj] == owner[i] || std::abs(glm::dot(dir[i], dir[jj])) <= 0.9f)
                        return;
                    const glm::vec2 v = p[jj] - p[i];
                    const float d2 = glm::dot(v, v);
                    if (d2 < best || (d2 == best && !found)) best = d2, found = true;
                });
                // Every sample within r · cell has been seen.
                if (found && best <= (r * cell) * (r * cell)) break;
            }
            if (found) dist.push_back(std::sqrt(best));
        }
    }
    s.paired = dist.size();
    if (dist.empty()) {
        s.spacing = s.step;
    } else {
        auto mid = dist.begin() + static_cast<long>(dist.size() / 2);
        std::nth_element(dist.begin(), mid, dist.end());
        s.spacing = std::max(*mid, s.step);  // finer than the measure's step: the step
    }
    // The median stroke (the mean of the middle two of an even count).
    std::sort(stroke_lengths.begin(), stroke_lengths.end());
    const std::size_t half = stroke_lengths.size() / 2;
    s.stroke_length = static_cast<float>(
        stroke_lengths.size() % 2 ? stroke_lengths[half]
                                  : 0.5 * (stroke_lengths[half - 1] + stroke_lengths[half]));
    const float stroke_weight = 1.0f - kAutoScaleSizeWeight - kAutoScaleSpacingWeight;
    const float e = kAutoScaleFactor * std::pow(s.diameter, kAutoScaleSizeWeight) *
                    std::pow(s.spacing, kAutoScaleSpacingWeight) *
                    std::pow(std::max(s.stroke_length, s.step), stroke_weight);
    s.epsilon = std::clamp(e, s.diameter / 400.0f, s.diameter / 10.0f);
    return s;
}

nlohmann::json auto_scale_json(const AutoScale& s) {
    return {{"spacing", s.spacing},
            {"factor", kAutoScaleFactor},
            {"size_weight", kAutoScaleSizeWeight},
            {"spacing_weight", kAutoScaleSpacingWeight},
            {"diameter", s.diameter},
            {"stroke_length", s.stroke_length},
            {"step", s.step},
            {"samples", s.samples},
            {"paired_samples", s.paired}};
}

}  // namespace depict::simplify
