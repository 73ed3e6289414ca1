#include "depict/synth/statistics.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numeric>

namespace depict::synth {
namespace {

double mean_of(const std::vector<double>& v) {
    return v.empty() ? 0.0
                     : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

std::vector<double> ranks(const std::vector<double>& v) {
    std::vector<std::size_t> idx(v.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(),
                     [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
    std::vector<double> r(v.size());
    for (std::size_t i = 0; i < idx.size();) {
        std::size_t j = i;
        while (j + 1 < idx.size() && v[idx[j + 1]] == v[idx[i]]) ++j;
        const double mean_rank = 0.5 * static_cast<double>(i + j);
        for (std::size_t k = i; k <= j; ++k) r[idx[k]] = mean_rank;
        i = j + 1;
    }
    return r;
}

// Axial angles in [0, π) → [−π/2, π/2) around the axis `mean`.
double centred(double a, double mean) {
    double d = a - mean;
    while (d >= M_PI / 2) d -= M_PI;
    while (d < -M_PI / 2) d += M_PI;
    return d;
}

double mean_axial(const std::vector<double>& a) {
    double c = 0, s = 0;
    for (double x : a) {
        c += std::cos(2 * x);
        s += std::sin(2 * x);
    }
    double m = 0.5 * std::atan2(s, c);
    if (m < 0) m += M_PI;
    return m;
}

PatternStatistics common(const std::vector<geom::Box>& boxes, const std::vector<glm::vec3>& colors,
                         const std::vector<std::vector<int>>& graph, double area, double axis,
                         const std::vector<double>& along, double sigma_col) {
    PatternStatistics s;
    const std::size_t n = boxes.size();
    s.elements = n;
    s.density = area > 0 ? static_cast<double>(n) / area : 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        double best = 1e300;
        for (std::size_t j = 0; j < n; ++j)
            if (j != i) best = std::min(best, glm::length(boxes[j].centre - boxes[i].centre));
        if (n > 1) s.nearest.push_back(best);
        s.angle.push_back(centred(boxes[i].angle(), axis));
        s.length.push_back(boxes[i].length());
        s.thickness.push_back(boxes[i].thickness());
    }
    double links = 0, differ = 0;
    for (std::size_t i = 0; i < graph.size(); ++i)
        for (int j : graph[i]) {
            if (static_cast<std::size_t>(j) <= i) continue;
            links += 1;
            if (d_rgb(colors[i], colors[static_cast<std::size_t>(j)]) >= sigma_col) differ += 1;
        }
    s.alternation = links > 0 ? differ / links : 0.0;
    if (!along.empty()) {
        s.trend_angle = spearman(along, s.angle);
        s.trend_length = spearman(along, s.length);
        s.trend_thickness = spearman(along, s.thickness);
    }
    return s;
}

double reference_axis(const Analysis& a) {
    std::vector<double> ang;
    for (const auto& e : a.elements) ang.push_back(e.box.angle());
    return mean_axial(ang);
}

}  // namespace

double ks_distance(std::vector<double> a, std::vector<double> b) {
    if (a.empty() || b.empty()) return 0.0;
    // Values equal to within 1e-3 of their mean magnitude are equal: copies of one element
    // refitted after a translation differ by rounding only.
    double scale = 0;
    for (double v : a) scale += std::abs(v);
    for (double v : b) scale += std::abs(v);
    const double q = 1e-3 * scale / static_cast<double>(a.size() + b.size());
    if (q > 0) {
        for (double& v : a) v = std::round(v / q) * q;
        for (double& v : b) v = std::round(v / q) * q;
    }
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    std::size_t i = 0, j = 0;
    double d = 0;
    while (i < a.size() && j < b.size()) {
        const double x = std::min(a[i], b[j]);
        while (i < a.size() && a[i] <= x) ++i;
        while (j < b.size() && b[j] <= x) ++j;
        d = std::max(d, std::abs(static_cast<double>(i) / static_cast<double>(a.size()) -
                                 static_cast<double>(j) / static_cast<double>(b.size())));
    }
    return d;
}

double spearman(const std::vector<double>& x, const std::vector<double>& y) {
    const std::size_t n = std::min(x.size(), y.size());
    if (n < 3) return 0.0;
    const auto rx =
        ranks(std::vector<double>(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n)));
    const auto ry =
        ranks(std::vector<double>(y.begin(), y.begin() + static_cast<std::ptrdiff_t>(n)));
    const double mx = std::accumulate(rx.begin(), rx.end(), 0.0) / static_cast<double>(n);
    const double my = std::accumulate(ry.begin(), ry.end(), 0.0) / static_cast<double>(n);
    double sxy = 0, sxx = 0, syy = 0;
    for (std::size_t i = 0; i < n; ++i) {
        sxy += (rx[i] - mx) * (ry[i] - my);
        sxx += (rx[i] - mx) * (rx[i] - mx);
        syy += (ry[i] - my) * (ry[i] - my);
    }
    return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
}

PatternStatistics reference_statistics(const Analysis& a, double sigma_col) {
    std::vector<geom::Box> boxes;
    std::vector<glm::vec3> colors;
    std::vector<double> along;
    for (const auto& e : a.elements) {
        boxes.push_back(e.box);
        colors.push_back(e.color);
    }
    if (a.options.dimension == 1) {  // the rank along the chain (its own curve)
        along.assign(a.elements.size(), 0.0);
        for (std::size_t k = 0; k < a.chain.size(); ++k)
            along[static_cast<std::size_t>(a.chain[k])] = static_cast<double>(k);
    }
    return common(boxes, colors, a.neighbours, a.area, reference_axis(a), along, sigma_col);
}

PatternStatistics result_statistics(const Analysis& ref, const Synthesis& s, double sigma_col) {
    std::vector<geom::Box> boxes;
    std::vector<glm::vec3> colors = s.colors;
    for (std::size_t i = 0; i < s.element_strokes.size(); ++i) {
        std::vector<glm::dvec2> pts;
        for (int k : s.element_strokes[i]) {
            auto p = fit_points(s.drawing.strokes[static_cast<std::size_t>(k)], ref.options.fit);
            pts.insert(pts.end(), p.begin(), p.end());
        }
        geom::Box b = geom::fit_box(pts);
        // Oriented 1D elements are measured in the path's frame, as they were copied.
        if (i < s.turn.size() && s.turn[i] != 0.0) {
            const double c = std::cos(-s.turn[i]), sn = std::sin(-s.turn[i]);
            b.axis = glm::dvec2(c * b.axis.x - sn * b.axis.y, sn * b.axis.x + c * b.axis.y);
        }
        boxes.push_back(b);
    }
    std::vector<double> along;
    if (ref.options.dimension == 1)
        for (std::size_t i = 0; i < boxes.size(); ++i) along.push_back(static_cast<double>(i));
    return common(boxes, colors, s.neighbours, s.target_area, reference_axis(ref), along,
                  sigma_col);
}

nlohmann::json compare_statistics(const PatternStatistics& ref, const PatternStatistics& out,
                                  int dimension) {
    auto summary = [&](const PatternStatistics& s) {
        nlohmann::json j = {{"elements", s.elements},
                            {"density", s.density},
                            {"mean_nearest", mean_of(s.nearest)},
                            {"mean_length", mean_of(s.length)},
                            {"mean_thickness", mean_of(s.thickness)},
                            {"alternation", s.alternation}};
        if (dimension == 1)
            j["trend"] = {{"angle", s.trend_angle},
                          {"length", s.trend_length},
                          {"thickness", s.trend_thickness}};
        return j;
    };
    const double rn = mean_of(ref.nearest);
    nlohmann::json d = {{"density_ratio", ref.density > 0 ? out.density / ref.density : 0.0},
                        {"nearest_mean_ratio", rn > 0 ? mean_of(out.nearest) / rn : 0.0},
                        {"ks_nearest", ks_distance(ref.nearest, out.nearest)},
                        {"ks_angle", ks_distance(ref.angle, out.angle)},
                        {"ks_length", ks_distance(ref.length, out.length)},
                        {"ks_thickness", ks_distance(ref.thickness, out.thickness)},
                        {"alternation_difference", std::abs(ref.alternation - out.alternation)}};
    if (dimension == 1)
        d["trend_difference"] = {
            {"angle", std::abs(ref.trend_angle - out.trend_angle)},
            {"length", std::abs(ref.trend_length - out.trend_length)},
            {"thickness", std::abs(ref.trend_thickness - out.trend_thickness)}};
    return {{"reference", summary(ref)}, {"result", summary(out)}, {"distances", d}};
}

nlohmann::json analysis_report(const Analysis& a) {
    nlohmann::json els = nlohmann::json::array();
    for (const auto& e : a.elements)
        els.push_back({{"strokes", e.strokes},
                       {"centre", {e.box.centre.x, e.box.centre.y}},
                       {"angle", e.box.angle()},
                       {"length", e.box.length()},
                       {"thickness", e.box.thickness()}});
    return {{"elements", els},
            {"mean_length", a.mean_length},
            {"mean_spacing", a.mean_spacing},
            {"area", a.area},
            {"alternation", reference_statistics(a).alternation}};
}

}  // namespace depict::synth
