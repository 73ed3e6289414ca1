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

// 1D: the order of a chain through the centres, following the drawing's own curve (a
// semicircle, a loop, a spiral) rather than one axis: the longest path of their Euclidean
// minimum spanning tree, then each centre off it inserted where it lengthens the chain least
// (cheapest insertion, nearest centres first). Oriented so that it runs along the principal
// axis of the centres (first to last), so a straight chain runs as the axis does.
std::vector<int> chain_order(const std::vector<glm::dvec2>& c) {
    const std::size_t n = c.size();
    auto dist = [&](std::size_t i, std::size_t j) { return glm::length(c[i] - c[j]); };
    // Prim's algorithm, O(n²): a reference has tens to thousands of elements.
    std::vector<int> parent(n, -1);
    std::vector<double> best(n, 1e300);
    std::vector<char> in(n, 0);
    std::vector<std::vector<int>> tree(n);
    best[0] = 0;
    for (std::size_t step = 0; step < n; ++step) {
        std::size_t u = n;
        for (std::size_t i = 0; i < n; ++i)
            if (!in[i] && (u == n || best[i] < best[u])) u = i;
        in[u] = 1;
        if (parent[u] >= 0) {
            tree[u].push_back(parent[u]);
            tree[static_cast<std::size_t>(parent[u])].push_back(static_cast<int>(u));
        }
        for (std::size_t i = 0; i < n; ++i)
            if (!in[i] && dist(u, i) < best[i]) {
                best[i] = dist(u, i);
                parent[i] = static_cast<int>(u);
            }
    }
    // The tree's longest path: the farthest node from any, then the farthest from that.
    auto farthest = [&](int from, std::vector<int>& via) {
        std::vector<double> d(n, -1.0);
        via.assign(n, -1);
        std::vector<int> stack = {from};
        d[static_cast<std::size_t>(from)] = 0;
        int far = from;
        while (!stack.empty()) {
            const int u = stack.back();
            stack.pop_back();
            const auto uu = static_cast<std::size_t>(u);
            if (d[uu] > d[static_cast<std::size_t>(far)] ||
                (d[uu] == d[static_cast<std::size_t>(far)] && u < far))
                far = u;
            for (int v : tree[uu])
                if (d[static_cast<std::size_t>(v)] < 0) {
                    d[static_cast<std::size_t>(v)] = d[uu] + dist(uu, static_cast<std::size_t>(v));
                    via[static_cast<std::size_t>(v)] = u;
                    stack.push_back(v);
                }
        }
        return far;
    };
    std::vector<int> via;
    const int end0 = farthest(0, via);
    const int end1 = farthest(end0, via);
    std::vector<int> chain;
    for (int v = end1; v >= 0; v = via[static_cast<std::size_t>(v)]) chain.push_back(v);
    // The rest, nearest to the chain first, each where it adds the least length.
    std::vector<char> on(n, 0);
    for (int v : chain) on[static_cast<std::size_t>(v)] = 1;
    std::vector<std::pair<double, int>> rest;
    for (std::size_t i = 0; i < n; ++i)
        if (!on[i]) {
            double d = 1e300;
            for (int v : chain) d = std::min(d, dist(i, static_cast<std::size_t>(v)));
            rest.emplace_back(d, static_cast<int>(i));
        }
    std::sort(rest.begin(), rest.end());
    for (const auto& [d0, x] : rest) {
        const auto xx = static_cast<std::size_t>(x);
        std::size_t at = 0;
        double cost = dist(xx, static_cast<std::size_t>(chain.front()));
        for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
            const auto p = static_cast<std::size_t>(chain[k]),
                       q = static_cast<std::size_t>(chain[k + 1]);
            const double cst = dist(p, xx) + dist(xx, q) - dist(p, q);
            if (cst < cost) {
                cost = cst;
                at = k + 1;
            }
        }
        if (dist(xx, static_cast<std::size_t>(chain.back())) < cost) at = chain.size();
        chain.insert(chain.begin() + static_cast<std::ptrdiff_t>(at), x);
    }
    const glm::dvec2 axis = geom::fit_box(c).axis;
    const glm::dvec2 run =
        c[static_cast<std::size_t>(chain.back())] - c[static_cast<std::size_t>(chain.front())];
    if (glm::dot(run, axis) < 0) std::reverse(chain.begin(), chain.end());
    return chain;
}

// 1D: per element, the unit tangent of its chain there, from its chain neighbours (the chord
// from the previous to the next: on evenly spaced points of a circle, the tangent itself; on a
// zigzag, its two ends at the same swing). At either end the turn of the tangents inside the
// chain is carried on — t₀ = 2·dir(c₂ − c₀) − t₂ as angles, both chords over two steps, so a
// swing does not tilt it — and with fewer than four elements the chord of the whole chain.
std::vector<glm::dvec2> chain_tangents(const std::vector<glm::dvec2>& c,
                                       const std::vector<int>& chain) {
    std::vector<glm::dvec2> t(c.size(), glm::dvec2(1.0, 0.0));
    const std::size_t n = chain.size();
    auto at = [&](std::size_t k) { return c[static_cast<std::size_t>(chain[k])]; };
    auto unit = [](glm::dvec2 d, glm::dvec2 fallback) {
        const double l = glm::length(d);
        return l > 0 ? d / l : fallback;
    };
    const glm::dvec2 whole = unit(at(n - 1) - at(0), glm::dvec2(1.0, 0.0));
    for (std::size_t k = 0; k < n; ++k)
        t[static_cast<std::size_t>(chain[k])] =
            n < 4 || k == 0 || k + 1 == n ? whole : unit(at(k + 1) - at(k - 1), whole);
    if (n >= 4) {
        auto angle = [](glm::dvec2 u) { return std::atan2(u.y, u.x); };
        auto extrapolate = [&](glm::dvec2 chord, glm::dvec2 inner) {
            double turn = angle(inner) - angle(chord);
            turn = std::remainder(turn, 2.0 * M_PI);
            const double a = angle(chord) - turn;
            return glm::dvec2(std::cos(a), std::sin(a));
        };
        t[static_cast<std::size_t>(chain[0])] =
            extrapolate(unit(at(2) - at(0), whole), t[static_cast<std::size_t>(chain[2])]);
        t[static_cast<std::size_t>(chain[n - 1])] = extrapolate(
            unit(at(n - 1) - at(n - 3), whole), t[static_cast<std::size_t>(chain[n - 3])]);
    }
    return t;
}

// 1D: each element's shift S in its chain frame (along, across), without the chain's own bend:
// on a curve, every S leans toward the outside by about κ·d²/2, which is the curve, not the
// pattern. That lean is the local mean of the across parts, weighted 1/8, 1/4, 1/4, 1/4, 1/8
// over the element and two neighbours each way (zero for an alternation, so a zigzag keeps
// its swing), taken out. The chain's two ends have none: their "barycentre" is their one
// neighbour, so S would be a whole spacing, not a variation, and would move the seeds that copy
// them by half a spacing along the path.
std::vector<glm::dvec2> chain_shifts(const Analysis& a) {
    const std::size_t n = a.chain.size();
    std::vector<glm::dvec2> local(n, glm::dvec2(0.0));
    std::vector<char> interior(n, 0);
    for (std::size_t k = 0; k < n; ++k) {
        const auto e = static_cast<std::size_t>(a.chain[k]);
        const glm::dvec2 t = a.chain_tangent[e], nrm(-t.y, t.x);
        local[k] = {glm::dot(a.shift[e], t), glm::dot(a.shift[e], nrm)};
        interior[k] = a.neighbours[e].size() == 2;
    }
    static constexpr double kWeights[5] = {0.125, 0.25, 0.25, 0.25, 0.125};
    std::vector<glm::dvec2> out(a.elements.size(), glm::dvec2(0.0));
    for (std::size_t k = 0; k < n; ++k) {
        glm::dvec2 v(0.0);
        if (interior[k]) {
            v = local[k];
            double sum = 0, w = 0;
            for (int d = -2; d <= 2; ++d) {
                const std::ptrdiff_t j = static_cast<std::ptrdiff_t>(k) + d;
                if (j < 0 || j >= static_cast<std::ptrdiff_t>(n)) continue;
                if (!interior[static_cast<std::size_t>(j)]) continue;
                sum += kWeights[d + 2] * local[static_cast<std::size_t>(j)].y;
                w += kWeights[d + 2];
            }
            if (w > 0) v.y -= sum / w;
        }
        out[static_cast<std::size_t>(a.chain[k])] = v;
    }
    return out;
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
        a.chain = chain_order(c);
        for (std::size_t k = 0; k + 1 < n; ++k) {
            a.neighbours[static_cast<std::size_t>(a.chain[k])].push_back(a.chain[k + 1]);
            a.neighbours[static_cast<std::size_t>(a.chain[k + 1])].push_back(a.chain[k]);
        }
        a.chain_tangent = chain_tangents(c, a.chain);
        const geom::Box spread = geom::fit_box(c);
        a.chain_direction = spread.axis;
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
    if (o.dimension == 1) a.chain_shift = chain_shifts(a);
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
