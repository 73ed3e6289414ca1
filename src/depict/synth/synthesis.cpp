#include "depict/synth/synthesis.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numeric>

#include "depict/color/spaces.h"
#include "depict/core/error.h"
#include "depict/core/parallel.h"
#include "depict/core/rng.h"
#include "depict/geom/delaunay.h"

namespace depict::synth {
namespace {

glm::dvec2 rotate(glm::dvec2 v, double a) {
    const double c = std::cos(a), s = std::sin(a);
    return {c * v.x - s * v.y, s * v.x + c * v.y};
}

// Per-pair measures between reference elements, computed once (the target's elements are
// copies of reference elements, so every comparison is a look-up).
struct Measures {
    std::size_t n = 0;
    std::vector<float> shape, par, ov, sup, col;
    std::size_t at(int a, int b) const {
        return static_cast<std::size_t>(a) * n + static_cast<std::size_t>(b);
    }
};

// `boxes`: the reference's, each in the frame its comparisons use.
Measures measures_of(const Analysis& a, const std::vector<geom::Box>& boxes) {
    Measures m;
    m.n = a.elements.size();
    const std::size_t nn = m.n * m.n;
    for (auto* v : {&m.shape, &m.par, &m.ov, &m.sup, &m.col}) v->assign(nn, 0.0f);
    parallel_for(0, m.n, [&](std::size_t i) {
        const geom::Box& x = boxes[i];
        for (std::size_t j = 0; j < m.n; ++j) {
            const geom::Box& y = boxes[j];
            const std::size_t k = i * m.n + j;
            m.shape[k] = static_cast<float>(geom::centred_hausdorff(x, y));
            m.par[k] = static_cast<float>(geom::axis_angle(x, y));
            const double la = std::max(x.length(), 1e-9), lb = std::max(y.length(), 1e-9);
            m.ov[k] = static_cast<float>(std::max(la / lb, lb / la));
            m.sup[k] = static_cast<float>(std::abs(x.thickness() - y.thickness()));
            m.col[k] = d_rgb(a.elements[i].color, a.elements[j].color);
        }
    });
    return m;
}

// Index of the offset nearest to `p` (the first on ties).
std::size_t nearest(const std::vector<glm::dvec2>& offsets, glm::dvec2 p) {
    std::size_t best = 0;
    double bd = 1e300;
    for (std::size_t k = 0; k < offsets.size(); ++k) {
        const glm::dvec2 d = offsets[k] - p;
        const double d2 = glm::dot(d, d);
        if (d2 < bd) {
            bd = d2;
            best = k;
        }
    }
    return best;
}

struct Frame {
    glm::dvec2 along{1.0, 0.0};
    glm::dvec2 local(glm::dvec2 v) const {
        return {glm::dot(v, along), glm::dot(v, glm::dvec2(-along.y, along.x))};
    }
};

// Links between seeds, as in the analysis.
std::vector<std::vector<int>> link(const std::vector<glm::dvec2>& p, int dimension) {
    std::vector<std::vector<int>> g(p.size());
    if (dimension == 1) {
        for (std::size_t k = 0; k + 1 < p.size(); ++k) {
            g[k].push_back(static_cast<int>(k + 1));
            g[k + 1].push_back(static_cast<int>(k));
        }
        return g;
    }
    const auto tri = geom::delaunay(p);
    auto edges = geom::unskewed_edges(p, tri, 2.0 * M_PI / 3.0);
    if (edges.empty()) edges = tri.edges;
    for (const auto& [i, j] : edges) {
        g[static_cast<std::size_t>(i)].push_back(j);
        g[static_cast<std::size_t>(j)].push_back(i);
    }
    for (auto& v : g) std::sort(v.begin(), v.end());
    return g;
}

}  // namespace

Synthesis synthesize(const Analysis& ref, const Target& target, const SynthesisOptions& o) {
    if (o.rings < 1 || o.rings > 5)
        throw InputError("--rings must be in 1..5, got " + std::to_string(o.rings));
    if (!(o.variation >= 0 && o.variation <= 1)) throw InputError("--variation must be in [0, 1]");
    if (target.dimension != ref.options.dimension)
        throw InputError("the reference was analysed as a " +
                         std::to_string(ref.options.dimension) + "D pattern, the target is " +
                         std::to_string(target.dimension) + "D");
    Synthesis out;
    out.drawing.width = target.width;
    out.drawing.height = target.height;
    const std::size_t nref = ref.elements.size();
    std::vector<glm::dvec2> tangents;
    if (target.dimension == 1) {
        out.target_area = geom::path_length(target.path);
        if (!(out.target_area > 0)) throw InputError("the target path is empty or has no length");
    } else {
        if (target.region.empty()) throw InputError("the target region is empty");
        out.target_area = target.region.area();
        if (!(out.target_area > 0)) throw InputError("the target region has no area");
    }
    // Each element's share of the reference, at least ε (1D) or ε² (2D): elements are told
    // apart at the scale ε, so a denser estimate only comes from elements whose centres
    // coincide (a line inside a curve, crossing strokes), and would ask for thousands of times
    // more elements than the reference has (2 such elements asked for 143 000 in 100 × 80).
    const double eps = ref.options.scale;
    const double per_element =
        std::max(ref.area / static_cast<double>(nref), target.dimension == 1 ? eps : eps * eps);
    const double want = out.target_area / per_element;
    const int n = static_cast<int>(std::lround(want));
    if (n < 1)
        throw InputError(fmt::format(
            "the target ({} {:.4g}) is smaller than one element's share of the reference "
            "({:.4g}): no element fits",
            target.dimension == 1 ? "length" : "area", out.target_area, per_element));
    if (n > 200000)
        throw InputError(fmt::format("the target would hold {} elements (at most 200000)", n));
    Rng rng(o.seed);
    if (target.dimension == 1)
        out.seeds = geom::points_along(target.path, n, &tangents);
    else
        out.seeds = geom::lloyd_points(target.region, n, rng, o.lloyd_iterations);
    const std::size_t nt = out.seeds.size();
    if (nt == 0) throw InputError("no element fits in the target");
    out.neighbours = link(out.seeds, target.dimension);

    // Local frames: canvas axes in 2D; in 1D along the chain at each reference element (its own
    // curve) and along the path at each seed.
    std::vector<Frame> tframe(nt), rframe(nref);
    if (target.dimension == 1) {
        for (std::size_t i = 0; i < nt; ++i) tframe[i].along = tangents[i];
        for (std::size_t r = 0; r < nref; ++r) rframe[r].along = ref.chain_tangent[r];
    }
    // 1D with orient: elements are compared, exchanged and copied in their frames (an element
    // square to a curved reference stays square to the path); otherwise as drawn.
    const bool oriented = target.dimension == 1 && o.orient;
    auto angle_of = [](glm::dvec2 u) { return std::atan2(u.y, u.x); };
    std::vector<double> ref_angle(nref, 0.0), path_angle(nt, 0.0);
    std::vector<geom::Box> rbox(nref);
    for (std::size_t r = 0; r < nref; ++r) {
        if (oriented) ref_angle[r] = angle_of(rframe[r].along);
        rbox[r] = ref.elements[r].box;
        rbox[r].axis = rotate(rbox[r].axis, -ref_angle[r]);
    }
    if (oriented)
        for (std::size_t i = 0; i < nt; ++i) path_angle[i] = angle_of(tangents[i]);

    // Reference neighbourhoods (offsets in the local frame), for every ring count up to o.rings.
    std::vector<std::vector<int>> rring(nref);
    std::vector<std::vector<glm::dvec2>> roff(nref);
    for (std::size_t r = 0; r < nref; ++r) {
        rring[r] = ring_neighbourhood(ref.neighbours, static_cast<int>(r), o.rings);
        for (int j : rring[r])
            roff[r].push_back(rframe[r].local(ref.elements[static_cast<std::size_t>(j)].box.centre -
                                              ref.elements[r].box.centre));
    }
    const Measures m = measures_of(ref, rbox);
    const double L = ref.mean_length;
    const double s_shape = o.sigma_shape * L, s_sup = o.sigma_sup * L;

    // Growth order: breadth first from the seed nearest the centroid.
    glm::dvec2 centroid(0.0);
    for (const auto& s : out.seeds) centroid += s;
    centroid /= static_cast<double>(nt);
    std::size_t start = 0;
    for (std::size_t i = 1; i < nt; ++i)
        if (glm::length(out.seeds[i] - centroid) < glm::length(out.seeds[start] - centroid))
            start = i;
    std::vector<int> order;
    {
        std::vector<int> hop(nt, -1);
        hop[start] = 0;
        std::vector<int> frontier = {static_cast<int>(start)};
        order.push_back(static_cast<int>(start));
        while (!frontier.empty()) {
            std::vector<int> next;
            for (int f : frontier)
                for (int g : out.neighbours[static_cast<std::size_t>(f)])
                    if (hop[static_cast<std::size_t>(g)] < 0) {
                        hop[static_cast<std::size_t>(g)] = hop[static_cast<std::size_t>(f)] + 1;
                        next.push_back(g);
                    }
            std::sort(next.begin(), next.end(), [&](int a, int b) {
                const double da =
                    glm::length(out.seeds[static_cast<std::size_t>(a)] - out.seeds[start]);
                const double db =
                    glm::length(out.seeds[static_cast<std::size_t>(b)] - out.seeds[start]);
                return da < db || (da == db && a < b);
            });
            order.insert(order.end(), next.begin(), next.end());
            frontier = std::move(next);
        }
        // Seeds the graph does not reach (isolated), by distance.
        std::vector<int> rest;
        for (std::size_t i = 0; i < nt; ++i)
            if (hop[i] < 0) rest.push_back(static_cast<int>(i));
        order.insert(order.end(), rest.begin(), rest.end());
    }

    // The reference element nearest the reference's centre starts.
    glm::dvec2 rc(0.0);
    for (const auto& e : ref.elements) rc += e.box.centre;
    rc /= static_cast<double>(nref);
    int first = 0;
    for (std::size_t r = 1; r < nref; ++r)
        if (glm::length(ref.elements[r].box.centre - rc) <
            glm::length(ref.elements[static_cast<std::size_t>(first)].box.centre - rc))
            first = static_cast<int>(r);

    out.source.assign(nt, -1);
    std::vector<int> known;
    std::vector<glm::dvec2> koff;
    std::vector<float> score(nref);
    std::vector<char> pass(nref);
    for (int t : order) {
        const std::size_t ti = static_cast<std::size_t>(t);
        if (t == static_cast<int>(start)) {
            out.source[ti] = first;
            continue;
        }
        known.clear();
        koff.clear();
        for (int j : ring_neighbourhood(out.neighbours, t, o.rings))
            if (out.source[static_cast<std::size_t>(j)] >= 0) {
                known.push_back(j);
                koff.push_back(
                    tframe[ti].local(out.seeds[static_cast<std::size_t>(j)] - out.seeds[ti]));
            }
        if (known.empty()) {  // a seed the growth cannot reach: any element
            out.source[ti] = static_cast<int>(rng.uniform() * static_cast<double>(nref)) %
                             static_cast<int>(nref);
            continue;
        }
        parallel_for(
            0, nref,
            [&](std::size_t r) {
                const auto& ro = roff[r];
                // The mutual nearest pairs (a, b): b the known target neighbour nearest to
                // reference neighbour a, and a the one nearest to b. Searched from the smaller
                // side (each search scans the other side), and summed in a's order either way,
                // so the sums have the same bits.
                thread_local std::vector<std::size_t> mate;
                constexpr std::size_t kNone = ~std::size_t{0};
                mate.assign(ro.size(), kNone);
                if (koff.size() < ro.size()) {
                    for (std::size_t b = 0; b < koff.size(); ++b) {
                        const std::size_t a = nearest(ro, koff[b]);
                        if (nearest(koff, ro[a]) == b) mate[a] = b;
                    }
                } else {
                    for (std::size_t a = 0; a < ro.size(); ++a) {
                        const std::size_t b = nearest(koff, ro[a]);
                        if (nearest(ro, koff[b]) == a) mate[a] = b;
                    }
                }
                double sh = 0, pa = 0, ovv = 0, su = 0, co = 0;
                int pairs = 0;
                for (std::size_t a = 0; a < ro.size(); ++a) {
                    const std::size_t b = mate[a];
                    if (b == kNone) continue;
                    const int er = rring[r][a];
                    const int et = out.source[static_cast<std::size_t>(known[b])];
                    const std::size_t k = m.at(er, et);
                    sh += m.shape[k];
                    pa += m.par[k];
                    ovv += m.ov[k];
                    su += m.sup[k];
                    co += m.col[k];
                    ++pairs;
                }
                if (pairs == 0) {
                    pass[r] = 0;
                    score[r] = 1e30f;
                    return;
                }
                sh /= pairs;
                pa /= pairs;
                ovv /= pairs;
                su /= pairs;
                co /= pairs;
                const bool col = co < o.sigma_col;
                const bool shape = sh < s_shape;
                const bool geo = pa < o.sigma_par && ovv < o.sigma_ov && su < s_sup;
                pass[r] = (col && (shape || geo)) ? 1 : 0;
                const double geo_err = std::max({pa / o.sigma_par, (ovv - 1.0) / (o.sigma_ov - 1.0),
                                                 s_sup > 0 ? su / s_sup : 0.0});
                const double shape_err = s_shape > 0 ? sh / s_shape : 0.0;
                score[r] = static_cast<float>(co / o.sigma_col + std::min(shape_err, geo_err));
            },
            32);
        std::vector<int> cands;
        for (std::size_t r = 0; r < nref; ++r)
            if (pass[r]) cands.push_back(static_cast<int>(r));
        if (!cands.empty()) {
            const std::size_t pick = std::min(
                cands.size() - 1,
                static_cast<std::size_t>(rng.uniform() * static_cast<double>(cands.size())));
            out.source[ti] = cands[pick];
        } else {
            ++out.unmatched;
            out.source[ti] =
                static_cast<int>(std::min_element(score.begin(), score.end()) - score.begin());
        }
    }

    // Copy each chosen element's strokes to its seed.
    std::vector<double> turn(nt, 0.0);
    if (oriented)
        for (std::size_t i = 0; i < nt; ++i)
            turn[i] = path_angle[i] - ref_angle[static_cast<std::size_t>(out.source[i])];
    out.element_strokes.assign(nt, {});
    std::vector<geom::Box> boxes(nt);
    std::vector<glm::vec3> colors(nt);
    for (std::size_t i = 0; i < nt; ++i) {
        const Element& e = ref.elements[static_cast<std::size_t>(out.source[i])];
        boxes[i] = e.box;
        boxes[i].centre = out.seeds[i];
        boxes[i].axis = rotate(e.box.axis, turn[i]);
        colors[i] = e.color;
        for (int s : e.strokes) {
            drawing::Stroke st = ref.drawing.strokes[static_cast<std::size_t>(s)];
            for (auto& p : st.samples)
                p.position = glm::vec2(out.seeds[i] +
                                       rotate(glm::dvec2(p.position) - e.box.centre, turn[i]));
            st.id = static_cast<int>(out.drawing.strokes.size());
            st.cluster = static_cast<int>(i);
            out.element_strokes[i].push_back(st.id);
            out.drawing.strokes.push_back(std::move(st));
        }
    }

    // Variation (ch. 8.2.3).
    if (o.variation > 0) {
        auto similar = [&](int param, std::size_t i) {
            std::vector<int> c;
            geom::Box here = boxes[i];  // in its frame, as the reference's are
            here.axis = rotate(here.axis, -path_angle[i]);
            for (std::size_t r = 0; r < nref; ++r) {
                const auto& b = rbox[r];
                const bool ok =
                    param == 0 ? geom::axis_angle(b, here) < o.sigma_par
                    : param == 1
                        ? std::max(b.length() / std::max(boxes[i].length(), 1e-9),
                                   boxes[i].length() / std::max(b.length(), 1e-9)) < o.sigma_ov
                    : param == 2 ? std::abs(b.thickness() - boxes[i].thickness()) < s_sup
                                 : d_rgb(ref.elements[r].color, colors[i]) < o.sigma_col;
                if (ok) c.push_back(static_cast<int>(r));
            }
            return c;
        };
        for (std::size_t i = 0; i < nt; ++i) {
            for (int param = 0; param < 4; ++param) {
                if (rng.uniform() >= o.variation) continue;
                const auto c = similar(param, i);
                if (c.empty()) continue;
                const std::size_t pick = std::min(
                    c.size() - 1,
                    static_cast<std::size_t>(rng.uniform() * static_cast<double>(c.size())));
                const auto donor_index = static_cast<std::size_t>(c[pick]);
                const Element& donor = ref.elements[donor_index];
                geom::Box& b = boxes[i];
                const glm::dvec2 ctr = b.centre;
                auto each = [&](auto&& fn) {
                    for (int s : out.element_strokes[i])
                        for (auto& p : out.drawing.strokes[static_cast<std::size_t>(s)].samples)
                            fn(p);
                };
                if (param == 0) {  // orientation: turn about the centre to the donor's angle
                    double da =
                        (donor.box.angle() + path_angle[i] - ref_angle[donor_index]) - b.angle();
                    while (da > M_PI / 2) da -= M_PI;
                    while (da < -M_PI / 2) da += M_PI;
                    each([&](drawing::Sample& p) {
                        p.position = glm::vec2(ctr + rotate(glm::dvec2(p.position) - ctr, da));
                    });
                    b.axis = rotate(b.axis, da);
                } else if (param == 1 || param == 2) {  // length or thickness: stretch an axis
                    const glm::dvec2 u = param == 1 ? b.axis : b.normal();
                    const double cur = param == 1 ? b.length() : b.thickness();
                    const double want_len = param == 1 ? donor.box.length() : donor.box.thickness();
                    if (cur <= 1e-9) continue;
                    const double k = want_len / cur;
                    each([&](drawing::Sample& p) {
                        const glm::dvec2 d = glm::dvec2(p.position) - ctr;
                        p.position = glm::vec2(ctr + d + (k - 1.0) * glm::dot(d, u) * u);
                    });
                    (param == 1 ? b.half_a : b.half_b) *= k;
                } else {  // colour: shift towards the donor's mean, in sRGB
                    const glm::vec3 shift = donor.color - colors[i];
                    each([&](drawing::Sample& p) {
                        const glm::dvec3 s = color::linear_to_srgb(glm::dvec3(glm::vec3(p.color)));
                        const glm::dvec3 n2 =
                            glm::clamp(s + glm::dvec3(shift), glm::dvec3(0.0), glm::dvec3(1.0));
                        p.color = glm::vec4(glm::vec3(color::srgb_to_linear(n2)), p.color.a);
                    });
                    colors[i] = donor.color;
                }
            }
        }
        // Positions: to the neighbours' barycentre plus V · S_tar, all at once.
        const std::size_t k_min = target.dimension == 1 ? 2 : 4;
        std::vector<glm::dvec2> moved = out.seeds;
        for (std::size_t i = 0; i < nt; ++i) {
            const auto& nb = out.neighbours[i];
            if (nb.size() < k_min) continue;
            glm::dvec2 bary(0.0);
            double dist = 0;
            for (int j : nb) {
                bary += out.seeds[static_cast<std::size_t>(j)];
                dist += glm::length(out.seeds[static_cast<std::size_t>(j)] - out.seeds[i]);
            }
            bary /= static_cast<double>(nb.size());
            dist /= static_cast<double>(nb.size());
            const std::size_t src = static_cast<std::size_t>(out.source[i]);
            const double a_tar = target.dimension == 1 ? dist : M_PI * dist * dist;
            const double a_ref = ref.neighbourhood_area[src];
            if (!(a_ref > 0)) continue;
            glm::dvec2 s_ref = ref.shift[src];
            if (target.dimension == 1) {  // the shift in the chain's frame, then the path's
                const glm::dvec2 l = ref.chain_shift[src];
                const glm::dvec2 u = tframe[i].along, v(-u.y, u.x);
                s_ref = l.x * u + l.y * v;
            }
            const glm::dvec2 s_tar = s_ref * a_tar / (static_cast<double>(nb.size()) * a_ref);
            moved[i] = bary + o.variation * s_tar;
        }
        for (std::size_t i = 0; i < nt; ++i) {
            const glm::dvec2 d = moved[i] - out.seeds[i];
            if (d == glm::dvec2(0.0)) continue;
            for (int s : out.element_strokes[i])
                for (auto& p : out.drawing.strokes[static_cast<std::size_t>(s)].samples)
                    p.position += glm::vec2(d);
            boxes[i].centre += d;
        }
        out.seeds = moved;
    }
    out.boxes = boxes;
    out.colors = colors;
    out.turn = turn;
    return out;
}

Target rect_target(int width, int height) {
    Target t;
    t.region = geom::Region::rectangle(0, 0, width, height);
    t.width = static_cast<float>(width);
    t.height = static_cast<float>(height);
    return t;
}

Target region_target(const drawing::Drawing& shape, const std::string& name) {
    Target t;
    for (const auto& s : shape.strokes) {
        std::vector<glm::dvec2> ring;
        for (const auto& p : s.samples) ring.emplace_back(p.position);
        if (ring.size() >= 3) t.region.rings.push_back(std::move(ring));
    }
    if (t.region.empty()) throw InputError(name, 0, "no closed shape to fill");
    t.width = shape.width;
    t.height = shape.height;
    return t;
}

Target path_target(const drawing::Drawing& shape, const std::string& name) {
    Target t;
    for (const auto& s : shape.strokes)
        if (s.samples.size() >= 2) {
            for (const auto& q : s.samples) t.path.emplace_back(q.position);
            if (s.closed) t.path.push_back(t.path.front());
            break;
        }
    if (t.path.size() < 2) throw InputError(name, 0, "no path (a stroke of two points or more)");
    t.dimension = 1;
    t.width = shape.width;
    t.height = shape.height;
    return t;
}

}  // namespace depict::synth
