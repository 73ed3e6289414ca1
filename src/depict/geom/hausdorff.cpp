#include "depict/geom/hausdorff.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

namespace depict::geom {
namespace {
using glm::dvec2;

struct Segment {
    dvec2 a, b;
};

std::vector<Segment> segments(const Polyline& p, bool closed) {
    std::vector<Segment> s;
    if (p.size() == 1) s.push_back({dvec2(p[0]), dvec2(p[0])});
    for (std::size_t i = 1; i < p.size(); ++i) s.push_back({dvec2(p[i - 1]), dvec2(p[i])});
    if (closed && p.size() > 2) s.push_back({dvec2(p.back()), dvec2(p.front())});
    return s;
}

double point_segment2(dvec2 q, const Segment& s) {
    dvec2 v = s.b - s.a;
    double v2 = glm::dot(v, v);
    double t = v2 > 0.0 ? std::clamp(glm::dot(q - s.a, v) / v2, 0.0, 1.0) : 0.0;
    dvec2 d = q - (s.a + t * v);
    return glm::dot(d, d);
}

// c2 t² + c1 t + c0 on [lo, hi].
struct Piece {
    double lo, hi, c2, c1, c0;
};

// Squared distance from a(t) = p0 + t u, t ∈ [0, 1], to segment s, as quadratic pieces.
std::vector<Piece> pieces(dvec2 p0, dvec2 u, const Segment& s) {
    const double l2 = glm::dot(u, u);
    auto to_point = [&](dvec2 q, double lo, double hi) {
        dvec2 w = p0 - q;
        return Piece{lo, hi, l2, 2.0 * glm::dot(w, u), glm::dot(w, w)};
    };
    dvec2 v = s.b - s.a;
    const double v2 = glm::dot(v, v);
    if (!(v2 > 0.0)) return {to_point(s.a, 0.0, 1.0)};
    dvec2 w0 = p0 - s.a;
    // Parameter of the closest point on s: σ(t) = α + β t.
    const double alpha = glm::dot(w0, v) / v2, beta = glm::dot(u, v) / v2;
    auto interior = [&](double lo, double hi) {
        const double g0 = glm::dot(w0, v), g1 = glm::dot(u, v);
        return Piece{lo, hi, l2 - g1 * g1 / v2, 2.0 * glm::dot(w0, u) - 2.0 * g0 * g1 / v2,
                     glm::dot(w0, w0) - g0 * g0 / v2};
    };
    auto piece_at = [&](double lo, double hi) {
        double sigma = alpha + beta * 0.5 * (lo + hi);
        if (sigma < 0.0) return to_point(s.a, lo, hi);
        if (sigma > 1.0) return to_point(s.b, lo, hi);
        return interior(lo, hi);
    };
    std::vector<double> cuts{0.0, 1.0};
    if (beta != 0.0)
        for (double target : {0.0, 1.0}) {
            double t = (target - alpha) / beta;
            if (t > 0.0 && t < 1.0) cuts.push_back(t);
        }
    std::sort(cuts.begin(), cuts.end());
    std::vector<Piece> out;
    for (std::size_t i = 1; i < cuts.size(); ++i)
        if (cuts[i] > cuts[i - 1]) out.push_back(piece_at(cuts[i - 1], cuts[i]));
    if (out.empty()) out.push_back(piece_at(0.0, 1.0));
    return out;
}

// Roots of c2 t² + c1 t + c0 in [lo, hi].
void roots(double c2, double c1, double c0, double lo, double hi, std::vector<double>& out) {
    const double scale = std::max({std::abs(c2), std::abs(c1), std::abs(c0), 1e-300});
    if (std::abs(c2) <= 1e-12 * scale) {
        if (std::abs(c1) > 1e-12 * scale) {
            double t = -c0 / c1;
            if (t >= lo && t <= hi) out.push_back(t);
        }
        return;
    }
    double disc = c1 * c1 - 4.0 * c2 * c0;
    if (disc < 0.0) {
        if (disc > -1e-12 * c1 * c1)
            disc = 0.0;  // a double root lost to rounding
        else
            return;
    }
    const double sq = std::sqrt(disc);
    // The numerically stable pair.
    const double q = -0.5 * (c1 + (c1 >= 0.0 ? sq : -sq));
    for (double t : {q / c2, q != 0.0 ? c0 / q : -c1 / (2.0 * c2)})
        if (t >= lo && t <= hi) out.push_back(t);
}

double box_gap2(const Segment& a, const Segment& b) {
    dvec2 amin = glm::min(a.a, a.b), amax = glm::max(a.a, a.b);
    dvec2 bmin = glm::min(b.a, b.b), bmax = glm::max(b.a, b.b);
    dvec2 gap = glm::max(dvec2(0.0), glm::max(bmin - amax, amin - bmax));
    return glm::dot(gap, gap);
}

}  // namespace

double distance_to_polyline(glm::dvec2 q, const Polyline& p, bool closed) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& s : segments(p, closed)) best = std::min(best, point_segment2(q, s));
    return std::sqrt(best);
}

double directed_hausdorff(const Polyline& pa, const Polyline& pb, bool a_closed, bool b_closed) {
    if (pa.empty()) return 0.0;
    if (pb.empty()) return std::numeric_limits<double>::infinity();
    const std::vector<Segment> A = segments(pa, a_closed), B = segments(pb, b_closed);
    double result2 = 0.0;
    std::vector<std::size_t> cand;
    std::vector<std::vector<Piece>> cand_pieces;
    std::vector<double> ts;
    for (const Segment& sa : A) {
        const dvec2 u = sa.b - sa.a;
        // Upper bound of d(a(t), B) over the segment: each d_j is convex, so at most its larger
        // end value; the envelope is below every d_j.
        double upper2 = std::numeric_limits<double>::infinity();
        for (const Segment& sb : B)
            upper2 = std::min(upper2, std::max(point_segment2(sa.a, sb), point_segment2(sa.b, sb)));
        if (upper2 <= result2) continue;  // cannot raise the maximum
        cand.clear();
        for (std::size_t j = 0; j < B.size(); ++j)
            if (box_gap2(sa, B[j]) <= upper2) cand.push_back(j);
        auto envelope2 = [&](double t) {
            const dvec2 p = sa.a + t * u;
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t j : cand) best = std::min(best, point_segment2(p, B[j]));
            return best;
        };
        ts = {0.0, 1.0};
        if (glm::dot(u, u) > 0.0) {
            cand_pieces.clear();
            for (std::size_t j : cand) cand_pieces.push_back(pieces(sa.a, u, B[j]));
            for (const auto& pj : cand_pieces)
                for (const auto& pc : pj) ts.push_back(pc.lo);
            // Where two distances are equal, piece by piece.
            for (std::size_t i = 0; i < cand_pieces.size(); ++i)
                for (std::size_t k = i + 1; k < cand_pieces.size(); ++k)
                    for (const Piece& x : cand_pieces[i])
                        for (const Piece& y : cand_pieces[k]) {
                            double lo = std::max(x.lo, y.lo), hi = std::min(x.hi, y.hi);
                            if (lo > hi) continue;
                            roots(x.c2 - y.c2, x.c1 - y.c1, x.c0 - y.c0, lo, hi, ts);
                        }
        }
        for (double t : ts) result2 = std::max(result2, envelope2(t));
    }
    return std::sqrt(result2);
}

double hausdorff(const Polyline& a, const Polyline& b, bool a_closed, bool b_closed) {
    return std::max(directed_hausdorff(a, b, a_closed, b_closed),
                    directed_hausdorff(b, a, b_closed, a_closed));
}

}  // namespace depict::geom
