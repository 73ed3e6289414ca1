#include "depict/synth/analysis.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <glm/geometric.hpp>
#include <numeric>

#include "depict/color/spaces.h"
#include "depict/core/error.h"
#include "depict/drawing/svg.h"
#include "depict/geom/delaunay.h"

namespace depict::synth {
namespace {

// Continuation of `b` along an axis (point `o`, unit direction `u`) of `a`: every corner of b
// within ε/2 of the axis line, and a gap < ε between the projections of a and b on it.
bool continues(const geom::Box& a, const geom::Box& b, glm::dvec2 u, double eps) {
    const glm::dvec2 n(-u.y, u.x);
    double lo_b = 1e300, hi_b = -1e300;
    for (const auto& c : b.corners()) {
        if (std::abs(glm::dot(c - a.centre, n)) >= 0.5 * eps) return false;
        const double t = glm::dot(c - a.centre, u);
        lo_b = std::min(lo_b, t);
        hi_b = std::max(hi_b, t);
    }
    double lo_a = 1e300, hi_a = -1e300;
    for (const auto& c : a.corners()) {
        const double t = glm::dot(c - a.centre, u);
        lo_a = std::min(lo_a, t);
        hi_a = std::max(hi_a, t);
    }
    const double gap = std::max({0.0, lo_b - hi_a, lo_a - hi_b});
    return gap < eps;
}

bool should_merge(const geom::Box& a, const geom::Box& b, double eps) {
    const double prox = std::min(geom::directed_hausdorff(a, b), geom::directed_hausdorff(b, a));
    if (prox < eps) return true;
    return continues(a, b, a.axis, eps) || continues(a, b, a.normal(), eps) ||
           continues(b, a, b.axis, eps) || continues(b, a, b.normal(), eps);
}

geom::Box fit_strokes(const drawing::Drawing& d, const std::vector<int>& strokes, Fit fit) {
    std::vector<glm::dvec2> pts;
    for (int s : strokes) {
        auto p = fit_points(d.strokes[static_cast<std::size_t>(s)], fit);
        pts.insert(pts.end(), p.begin(), p.end());
    }
    return geom::fit_box(pts);
}

glm::vec3 mean_color(const drawing::Drawing& d, const std::vector<int>& strokes) {
    glm::dvec3 sum(0.0);
    double n = 0;
    for (int s : strokes)
        for (const auto& p : d.strokes[static_cast<std::size_t>(s)].samples) {
            sum += color::linear_to_srgb(glm::dvec3(glm::vec3(p.color)));
            n += 1;
        }
    return n > 0 ? glm::vec3(sum / n) : glm::vec3(0.0f);
}

// Area of the convex hull of points (Andrew's monotone chain) and its perimeter.
std::pair<double, double> hull_area_perimeter(std::vector<glm::dvec2> p) {
    std::sort(p.begin(), p.end(), [](const glm::dvec2& a, const glm::dvec2& b) {
        return a.x < b.x || (a.x == b.x && a.y < b.y);
    });
    p.erase(std::unique(p.begin(), p.end()), p.end());
    if (p.size() < 3) {
        double per = 0;
        for (std::size_t i = 1; i < p.size(); ++i) per += 2 * glm::length(p[i] - p[i - 1]);
        return {0.0, per};
    }
    auto cross = [](glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) {
        return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
    };
    std::vector<glm::dvec2> h(2 * p.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
        h[k++] = p[i];
    }
    for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
        h[k++] = p[i - 1];
    }
    h.resize(k - 1);
    double area = 0, per = 0;
    for (std::size_t i = 0; i < h.size(); ++i) {
        const glm::dvec2 a = h[i], b = h[(i + 1) % h.size()];
        area += a.x * b.y - a.y * b.x;
        per += glm::length(b - a);
    }
    return {0.5 * std::abs(area), per};
}

}  // namespace

std::vector<glm::dvec2> fit_points(const drawing::Stroke& s, Fit fit) {
    std::vector<glm::dvec2> out;
    if (fit == Fit::Outline && !s.samples.empty()) {
        for (const auto& ring : drawing::stroke_outline(s))
            for (const auto& p : ring) out.emplace_back(p);
        if (!out.empty()) return out;
    }
    for (const auto& p : s.samples) out.emplace_back(p.position);
    return out;
}

std::vector<Element> cluster_elements(const drawing::Drawing& d, const AnalysisOptions& o) {
    // The queue of ch. 8.1.2: pop E*, merge every element of the queue that clusters with it;
    // if anything merged, push E* back, otherwise it is final.
    std::deque<Element> queue;
    for (std::size_t i = 0; i < d.strokes.size(); ++i) {
        if (d.strokes[i].samples.empty()) continue;
        Element e;
        e.strokes = {static_cast<int>(i)};
        e.box = fit_strokes(d, e.strokes, o.fit);
        queue.push_back(std::move(e));
    }
    std::vector<Element> out;
    while (!queue.empty()) {
        Element e = std::move(queue.front());
        queue.pop_front();
        bool merged = false;
        for (auto it = queue.begin(); it != queue.end();) {
            if (should_merge(e.box, it->box, o.scale)) {
                e.strokes.insert(e.strokes.end(), it->strokes.begin(), it->strokes.end());
                std::sort(e.strokes.begin(), e.strokes.end());
                e.box = fit_strokes(d, e.strokes, o.fit);
                it = queue.erase(it);
                merged = true;
            } else {
                ++it;
            }
        }
        if (merged)
            queue.push_back(std::move(e));
        else
            out.push_back(std::move(e));
    }
    // Drawing order of each element's first stroke.
    std::sort(out.begin(), out.end(),
              [](const Element& a, const Element& b) { return a.strokes[0] < b.strokes[0]; });
    for (auto& e : out) e.color = mean_color(d, e.strokes);
    return out;
}

std::vector<int> ring_neighbourhood(const std::vector<std::vector<int>>& graph, int e, int rings) {
    // Rings hold tens of elements: a small sorted visited list beats a graph-sized array.
    std::vector<int> out, seen = {e}, frontier = {e}, next;
    for (int r = 0; r < rings && !frontier.empty(); ++r) {
        next.clear();
        for (int f : frontier)
            for (int g : graph[static_cast<std::size_t>(f)]) {
                auto it = std::lower_bound(seen.begin(), seen.end(), g);
                if (it != seen.end() && *it == g) continue;
                seen.insert(it, g);
                next.push_back(g);
            }
        std::sort(next.begin(), next.end());
        out.insert(out.end(), next.begin(), next.end());
        frontier.swap(next);
    }
    return out;
}

Analysis analyze(const drawing::Drawing& d, const AnalysisOptions& o) {
    if (!(o.scale > 0 && std::isfinite(o.scale)))
        throw InputError("--scale must be > 0, got " + std::to_string(o.scale));
    if (o.dimension != 1 && o.dimension != 2) throw InputError("the dimension must be 1 or 2");
    Analysis a;
    a.drawing = d;
    a.options = o;
    a.elements = cluster_elements(d, o);
    if (a.elements.empty()) throw InputError("the reference pattern has no stroke");
    if (a.elements.size() < 2)
        throw InputError("the reference pattern is one element at --scale " +
                         std::to_string(o.scale) +
                         ": there is no distribution to learn (draw more elements, or use a "
                         "smaller scale)");
    const std::size_t n = a.elements.size();
    std::vector<glm::dvec2> c(n);
    for (std::size_t i = 0; i < n; ++i) c[i] = a.elements[i].box.centre;
    a.neighbours.assign(n, {});
    if (o.dimension == 1) {
        // The chain: order along the principal axis of the centres.
        const geom::Box spread = geom::fit_box(c);
        a.chain_direction = spread.axis;
        std::vector<int> order(n);
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
            return glm::dot(c[static_cast<std::size_t>(x)], spread.axis) <
                   glm::dot(c[static_cast<std::size_t>(y)], spread.axis);
        });
        for (std::size_t k = 0; k + 1 < n; ++k) {
            a.neighbours[static_cast<std::size_t>(order[k])].push_back(order[k + 1]);
            a.neighbours[static_cast<std::size_t>(order[k + 1])].push_back(order[k]);
        }
    } else {
        const auto tri = geom::delaunay(c);
        auto edges = geom::unskewed_edges(c, tri, 2.0 * M_PI / 3.0);
        if (edges.empty()) edges = tri.edges;  // collinear centres: keep what there is
        for (const auto& [i, j] : edges) {
            a.neighbours[static_cast<std::size_t>(i)].push_back(j);
            a.neighbours[static_cast<std::size_t>(j)].push_back(i);
        }
    }
    for (auto& nb : a.neighbours) std::sort(nb.begin(), nb.end());
    a.shift.assign(n, glm::dvec2(0.0));
    a.neighbourhood_area.assign(n, 0.0);
    double spacing = 0, links = 0, len = 0;
    for (std::size_t i = 0; i < n; ++i) {
        len += a.elements[i].box.length();
        const auto& nb = a.neighbours[i];
        if (nb.empty()) continue;
        glm::dvec2 bary(0.0);
        double dist = 0;
        for (int j : nb) {
            bary += c[static_cast<std::size_t>(j)];
            dist += glm::length(c[static_cast<std::size_t>(j)] - c[i]);
        }
        bary /= static_cast<double>(nb.size());
        dist /= static_cast<double>(nb.size());
        a.shift[i] = c[i] - bary;
        a.neighbourhood_area[i] = o.dimension == 1 ? dist : M_PI * dist * dist;
        spacing += dist;
        links += 1;
    }
    a.mean_length = len / static_cast<double>(n);
    a.mean_spacing = links > 0 ? spacing / links : a.mean_length;
    if (o.dimension == 1) {
        double chain = 0;
        for (std::size_t i = 0; i < n; ++i)
            for (int j : a.neighbours[i])
                if (static_cast<std::size_t>(j) > i)
                    chain += glm::length(c[static_cast<std::size_t>(j)] - c[i]);
        a.area = chain + a.mean_spacing;  // n elements span n − 1 gaps: one spacing more
    } else {
        // The hull of the centres grown by half a spacing on every side (Steiner's formula).
        const auto [hull, perimeter] = hull_area_perimeter(c);
        const double r = 0.5 * a.mean_spacing;
        a.area = hull + perimeter * r + M_PI * r * r;
    }
    return a;
}

drawing::Drawing analysis_drawing(const Analysis& a) {
    drawing::Drawing out;
    out.width = a.drawing.width;
    out.height = a.drawing.height;
    const glm::vec4 grey(0.45f, 0.45f, 0.45f, 1.0f);
    for (auto s : a.drawing.strokes) {
        for (auto& p : s.samples) p.color = grey;
        s.category = "reference";
        out.strokes.push_back(std::move(s));
    }
    for (std::size_t i = 0; i < a.elements.size(); ++i) {
        drawing::Stroke box;
        box.closed = true;
        box.category = "elements";
        box.id = static_cast<int>(i);
        const glm::vec4 col = drawing::id_color(static_cast<int>(i));
        for (const auto& p : a.elements[i].box.corners())
            box.samples.push_back({glm::vec2(p), 1.0f, 0.0f, col});
        out.strokes.push_back(std::move(box));
    }
    for (std::size_t i = 0; i < a.neighbours.size(); ++i)
        for (int j : a.neighbours[i]) {
            if (static_cast<std::size_t>(j) < i) continue;
            drawing::Stroke e;
            e.category = "neighbourhoods";
            const glm::vec4 black(0.0f, 0.0f, 0.0f, 1.0f);
            e.samples.push_back({glm::vec2(a.elements[i].box.centre), 0.75f, 0.0f, black});
            e.samples.push_back({glm::vec2(a.elements[static_cast<std::size_t>(j)].box.centre),
                                 0.75f, 0.0f, black});
            out.strokes.push_back(std::move(e));
        }
    return out;
}

}  // namespace depict::synth
