#include "depict/simplify/cluster.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>
#include <optional>
#include <queue>
#include <tuple>
#include <unordered_map>

#include "depict/core/parallel.h"

namespace depict::simplify {
namespace {
using glm::vec2;
constexpr float kInf = std::numeric_limits<float>::infinity();

// The acceleration grid over an ε-line's centre samples, cell ε.
struct IndexGrid {
    IndexGrid(const EpsLine& l, float cell) : grid(grid_of(l, cell)) {}
    // Every sample whose centre is within r of q (and some farther).
    template <class F>
    void near(vec2 q, float r, F f) const {
        grid.near(q, reach(r), f);
    }
    // near(), only the samples whose centres are inside the box [lo, hi] (and some others).
    template <class F>
    void near_in(vec2 q, float r, vec2 lo, vec2 hi, F f) const {
        grid.near_in(q, reach(r), lo, hi, f);
    }
    int reach(float r) const { return std::max(1, static_cast<int>(std::ceil(r / grid.cell()))); }
    const SampleGrid& grid;
};

float hull_radius(const EpsLine& l) {
    float r = 0.0f;
    for (std::size_t i = 0; i < l.size(); ++i)
        r = std::max(
            {r, glm::distance(l.p[i], l.hull_pos[i]), glm::distance(l.p[i], l.hull_neg[i])});
    return r;
}

float d2(vec2 a, vec2 b) {
    const vec2 d = a - b;
    return glm::dot(d, d);
}

// Squared distance between samples of two ε-groups: the largest over the four hull-point pairs.
float hull_distance2(const EpsLine& a, std::size_t i, const EpsLine& b, std::size_t j) {
    return std::max({d2(a.hull_pos[i], b.hull_pos[j]), d2(a.hull_pos[i], b.hull_neg[j]),
                     d2(a.hull_neg[i], b.hull_pos[j]), d2(a.hull_neg[i], b.hull_neg[j])});
}

// The hull distance from sample i of `a` to the nearest sample of `b` closer than ε (and its
// index), or inf. The centres are inside the hulls, so samples whose centres are ε apart or
// more are never closer than ε: only the 3 × 3 cells around need looking at.
std::pair<float, int> nearest_one(const EpsLine& a, std::size_t i, const EpsLine& b,
                                  const IndexGrid& gb, float eps) {
    const float eps2 = eps * eps;
    float best = kInf;
    int arg = -1;
    gb.grid.near(a.p[i], 1, [&](int j) {
        const auto jj = static_cast<std::size_t>(j);
        if (d2(a.p[i], b.p[jj]) >= eps2) return;
        const float d = hull_distance2(a, i, b, jj);
        if (d < best || (d == best && j < arg)) best = d, arg = j;
    });
    return {best < eps2 ? std::sqrt(best) : kInf, best < eps2 ? arg : -1};
}

void nearest(const EpsLine& a, const EpsLine& b, const IndexGrid& gb, float eps,
             std::vector<float>& dist, std::vector<int>& idx) {
    dist.assign(a.size(), kInf);
    idx.assign(a.size(), -1);
    // Samples outside b's box grown by ε have nothing of b within ε.
    const vec2 lo = b.lo - vec2(eps), hi = b.hi + vec2(eps);
    for (std::size_t i = 0; i < a.size(); ++i) {
        const vec2 q = a.p[i];
        if (q.x < lo.x || q.y < lo.y || q.x > hi.x || q.y > hi.y) continue;
        std::tie(dist[i], idx[i]) = nearest_one(a, i, b, gb, eps);
    }
}

// nearest() both ways at once: the pairs of samples whose centres are closer than ε are the
// same set seen from either line, and the hull distance is symmetric, so one walk over a's
// samples gives, for each sample of a and of b, what nearest(a, b) and nearest(b, a) give
// (the same ties: the lowest index among equal distances).
void nearest_both(const EpsLine& a, const EpsLine& b, const IndexGrid& gb, float eps,
                  std::vector<float>& da, std::vector<int>& ia, std::vector<float>& db,
                  std::vector<int>& ib) {
    const float eps2 = eps * eps;
    da.assign(a.size(), kInf), ia.assign(a.size(), -1);
    db.assign(b.size(), kInf), ib.assign(b.size(), -1);
    const vec2 lo = b.lo - vec2(eps), hi = b.hi + vec2(eps);
    for (std::size_t i = 0; i < a.size(); ++i) {
        const vec2 q = a.p[i];
        if (q.x < lo.x || q.y < lo.y || q.x > hi.x || q.y > hi.y) continue;
        float best = kInf;
        int arg = -1;
        gb.grid.near(q, 1, [&](int j) {
            const auto jj = static_cast<std::size_t>(j);
            if (d2(q, b.p[jj]) >= eps2) return;
            const float d = hull_distance2(a, i, b, jj);
            if (d < best || (d == best && j < arg)) best = d, arg = j;
            // i ascends: a later i never wins a tie at j.
            if (d < db[jj]) db[jj] = d, ib[jj] = static_cast<int>(i);
        });
        if (best < eps2) da[i] = std::sqrt(best), ia[i] = arg;
    }
    for (std::size_t j = 0; j < b.size(); ++j) {
        if (db[j] < eps2) {
            db[j] = std::sqrt(db[j]);
        } else {
            db[j] = kInf, ib[j] = -1;
        }
    }
}

// Runs of consecutive overlapping samples, [begin, end] inclusive; on a closed line a run may
// wrap around (then begin > end).
std::vector<std::pair<int, int>> runs(const std::vector<char>& on, bool closed) {
    std::vector<std::pair<int, int>> r;
    const int n = static_cast<int>(on.size());
    for (int i = 0; i < n;) {
        if (!on[static_cast<std::size_t>(i)]) {
            ++i;
            continue;
        }
        int j = i;
        while (j + 1 < n && on[static_cast<std::size_t>(j + 1)]) ++j;
        r.push_back({i, j});
        i = j + 1;
    }
    if (closed && r.size() > 1 && r.front().first == 0 && r.back().second == n - 1) {
        r.front().first = r.back().first;  // joined across the seam
        r.pop_back();
    }
    return r;
}

EpsLine reversed(const EpsLine& l) {
    EpsLine r = l;
    r.grid_cache.reset();
    std::reverse(r.p.begin(), r.p.end());
    std::reverse(r.hull_pos.begin(), r.hull_pos.end());
    std::reverse(r.hull_neg.begin(), r.hull_neg.end());
    std::reverse(r.lab.begin(), r.lab.end());
    std::reverse(r.width.begin(), r.width.end());
    std::reverse(r.weight.begin(), r.weight.end());
    std::swap(r.hull_pos, r.hull_neg);  // the normal flips with the direction
    return r;
}

EpsLine rotated(const EpsLine& l, int start) {
    EpsLine r = l;
    r.grid_cache.reset();
    auto rot = [&](auto& v) { std::rotate(v.begin(), v.begin() + start, v.end()); };
    rot(r.p), rot(r.hull_pos), rot(r.hull_neg), rot(r.lab), rot(r.width), rot(r.weight);
    return r;
}

// Samples of l from index b to e (inclusive) resampled to k points by arc fraction.
struct Portion {
    std::vector<vec2> p;
    std::vector<glm::vec3> lab;
    std::vector<float> width, weight;
    void pop_back() { p.pop_back(), lab.pop_back(), width.pop_back(), weight.pop_back(); }
};
Portion resample_portion(const EpsLine& l, int b, int e, int k) {
    std::vector<float> a{0.0f};
    for (int i = b + 1; i <= e; ++i) a.push_back(a.back() + glm::distance(l.p[i - 1], l.p[i]));
    Portion out;
    for (int s = 0; s < k; ++s) {
        const float t = k > 1 ? a.back() * static_cast<float>(s) / static_cast<float>(k - 1) : 0.0f;
        std::size_t j =
            static_cast<std::size_t>(std::lower_bound(a.begin(), a.end(), t) - a.begin());
        j = std::clamp<std::size_t>(j, 1, std::max<std::size_t>(a.size() - 1, 1));
        if (a.size() == 1) {
            out.p.push_back(l.p[b]), out.lab.push_back(l.lab[b]), out.width.push_back(l.width[b]);
            out.weight.push_back(l.weight[b]);
            continue;
        }
        const float seg = a[j] - a[j - 1];
        const float u = seg > 0.0f ? (t - a[j - 1]) / seg : 0.0f;
        const std::size_t i0 = static_cast<std::size_t>(b) + j - 1, i1 = i0 + 1;
        out.p.push_back(glm::mix(l.p[i0], l.p[i1], u));
        out.lab.push_back(glm::mix(l.lab[i0], l.lab[i1], u));
        out.width.push_back(glm::mix(l.width[i0], l.width[i1], u));
        out.weight.push_back(glm::mix(l.weight[i0], l.weight[i1], u));
    }
    return out;
}

float attribute_distance(const ClusterOptions& o, const glm::vec3& la, float wa,
                         const glm::vec3& lb, float wb) {
    switch (o.attribute) {
        case Attribute::None:
            return 0.0f;
        case Attribute::Color:
            return std::min(1.0f, glm::distance(la, lb) / o.color_range);
        case Attribute::Width:
            return std::max(wa, wb) > 0.0f ? std::abs(wa - wb) / std::max(wa, wb) : 0.0f;
        case Attribute::Custom:
            return o.custom ? std::clamp(o.custom(la, wa, lb, wb), 0.0f, 1.0f) : 0.0f;
    }
    return 0.0f;
}

struct Builder {
    EpsLine line;
    std::vector<float> attr_err;  // per sample
    std::vector<int> part;        // per sample: which take() or blend() call made it
    std::vector<char> verbatim;   // per part: copied from one line (take)
    // Per sample: the line it was copied from when its hull can be copied too (farther than
    // ε of arc from every zone, where the other line's hull cannot reach its normal), or null.
    std::vector<const EpsLine*> src;
    std::vector<int> src_index;
    void reserve(std::size_t k) {
        line.p.reserve(k), line.lab.reserve(k), line.width.reserve(k), line.weight.reserve(k);
        attr_err.reserve(k), part.reserve(k), src.reserve(k), src_index.reserve(k);
    }
    // Copy samples b..e (inclusive; nothing when e < b) of l. `zone_before` / `zone_after`: a
    // zone touches this part before b / after e.
    void take(const EpsLine& l, int b, int e, bool zone_before, bool zone_after, int far) {
        if (e < b) return;
        const int id = static_cast<int>(verbatim.size());
        verbatim.push_back(1);
        for (int i = b; i <= e; ++i) {
            line.p.push_back(l.p[i]), line.lab.push_back(l.lab[i]),
                line.width.push_back(l.width[i]), line.weight.push_back(l.weight[i]);
            attr_err.push_back(0.0f);
            const bool near = (zone_before && i - b < far) || (zone_after && e - i < far);
            part.push_back(id), src.push_back(near ? nullptr : &l), src_index.push_back(i);
        }
    }
    // Interpolate inside a path, from a towards b (the weight of b in the mix), the
    // portions resampled alike. Where a zone end is taken by the line that goes on past it,
    // the mix starts (ends) at that line: `start` / `end` is 0 for a, 1 for b; elsewhere, and
    // inside, the new line lies at the weighted mean of the lines present there, b's weight
    // over the sum (ch. 7.2.1: "in the middle of the path"; an over-sketched stroke counts its
    // sketch weight). From a to b (0 → 1: one line hands over to the other, Fig. 7.4b) the mix
    // runs over the whole zone; into and out of the mean it takes `ramp` of the zone at each
    // end, so a line contained in the other pulls the new line along all its length.
    void blend(const Portion& a, const Portion& b, std::optional<float> start,
               std::optional<float> end, float ramp, const ClusterOptions& o) {
        const std::size_t k = a.p.size();
        const int id = static_cast<int>(verbatim.size());
        verbatim.push_back(0);
        auto smooth = [](float u) {
            u = std::clamp(u, 0.0f, 1.0f);
            return u * u * (3.0f - 2.0f * u);
        };
        const bool handover = start && end && *start != *end;
        for (std::size_t s = 0; s < k; ++s) {
            part.push_back(id), src.push_back(nullptr), src_index.push_back(-1);
            const float u = k > 1 ? static_cast<float>(s) / static_cast<float>(k - 1) : 0.5f;
            const float sum = a.weight[s] + b.weight[s];
            float w = sum > 0.0f ? b.weight[s] / sum : 0.5f;
            if (handover) {
                w = *start + (*end - *start) * smooth(u);
            } else {
                if (start) w += (*start - w) * (1.0f - smooth(u / ramp));
                if (end) w += (*end - w) * (1.0f - smooth((1.0f - u) / ramp));
            }
            line.p.push_back(glm::mix(a.p[s], b.p[s], w));
            line.lab.push_back(glm::mix(a.lab[s], b.lab[s], w));
            line.width.push_back(glm::mix(a.width[s], b.width[s], w));
            line.weight.push_back(sum);
            attr_err.push_back(attribute_distance(o, a.lab[s], a.width[s], b.lab[s], b.width[s]));
        }
    }
};

int zone_samples(const EpsLine& a, int a0, int a1, const EpsLine& b, int b0, int b1, float step) {
    auto len = [](const EpsLine& l, int i0, int i1) {
        float s = 0.0f;
        for (int i = i0 + 1; i <= i1; ++i) s += glm::distance(l.p[i - 1], l.p[i]);
        return s;
    };
    const float L = std::max(len(a, a0, a1), len(b, b0, b1));
    return std::clamp(static_cast<int>(std::round(L / step)) + 1, 2, 100000);
}

// The hull of the new line (ch. 7.2.2): along each normal, the extremal intersections with the
// two merged hulls; where the normal meets neither, the closest hull points projected onto it
// (Fig. 7.7).
void build_hull(EpsLine& l, const Builder& from, const EpsLine& a, const EpsLine& b,
                const IndexGrid& ga, const IndexGrid& gb, float eps, float cross_cos) {
    const std::size_t n = l.size();
    l.hull_pos.resize(n), l.hull_neg.resize(n);
    const float ra = hull_radius(a), rb = hull_radius(b);
    const float limit = 1.25f * eps;  // an intersection farther than ε makes the group too thick
    // Every hull segment of a sample lies within its line's hull radius plus its longest step
    // of that sample's centre; so a sample whose centre is farther than that from the normal
    // through c (its strip, limit long each way) has no segment that crosses it there. The
    // margin keeps every crossing the exact test takes.
    auto strip_of = [&](const EpsLine& m, float r) {
        float gap = 0.0f;
        for (std::size_t i = 0; i + 1 < m.size(); ++i)
            gap = std::max(gap, glm::distance(m.p[i], m.p[i + 1]));
        if (m.closed && m.size() > 2) gap = std::max(gap, glm::distance(m.p.back(), m.p[0]));
        return (r + gap) * 1.001f + 1e-4f * eps;
    };
    const float sa = strip_of(a, ra), sb = strip_of(b, rb);
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t k0 = k > 0 ? k - 1 : (l.closed ? n - 1 : k);
        const std::size_t k1 = k + 1 < n ? k + 1 : (l.closed ? 0 : k);
        vec2 t = l.p[k1] - l.p[k0];
        if (glm::dot(t, t) <= 0.0f) t = vec2(1.0f, 0.0f);
        t = glm::normalize(t);
        const vec2 nrm(-t.y, t.x), c = l.p[k];
        // A sample copied from one line away from the zones: its hull is that line's (same
        // normal, and the other line does not overlap it).
        if (const EpsLine* src = from.src[k]) {
            const auto i = static_cast<std::size_t>(from.src_index[k]);
            l.hull_pos[k] = src->hull_pos[i];
            l.hull_neg[k] = src->hull_neg[i];
            continue;
        }
        float tmin = 0.0f, tmax = 0.0f;
        bool hit = false;
        // Each hull boundary segment of m near c: both sides, the end caps, the closing pair.
        // `strip` > 0: only the samples within the strip of the normal through c. The width
        // is measured across the line: a part of m running across it there (crossing it at
        // more than the crossing angle: another branch, the far leg of a bend) is not part of
        // it (end caps are, their samples' direction being m's).
        auto segments = [&](const EpsLine& m, const IndexGrid& g, float r, float strip, auto&& f) {
            const int sz = static_cast<int>(m.size());
            auto each = [&](int i) {
                if (strip > 0.0f) {
                    const vec2 w = m.p[static_cast<std::size_t>(i)] - c;
                    if (std::abs(glm::dot(w, t)) > strip ||
                        std::abs(glm::dot(w, nrm)) > limit + strip)
                        return;
                }
                if (cross_cos >= 0.0f &&
                    crosses_cos(t, tangent_at(m.p, m.closed, static_cast<std::size_t>(i)),
                                cross_cos))
                    return;
                if (i + 1 < sz) {
                    f(m.hull_pos[i], m.hull_pos[i + 1]);
                    f(m.hull_neg[i], m.hull_neg[i + 1]);
                } else if (m.closed && sz > 2) {
                    f(m.hull_pos[i], m.hull_pos[0]);
                    f(m.hull_neg[i], m.hull_neg[0]);
                }
                if ((!m.closed && (i == 0 || i == sz - 1)) || sz == 1)
                    f(m.hull_pos[i], m.hull_neg[i]);
            };
            if (strip > 0.0f) {
                // Only the cells the strip's box overlaps (with a margin for rounding).
                const vec2 half = ((limit + strip) * glm::abs(nrm) + strip * glm::abs(t)) * 1.001f +
                                  vec2(1e-4f * eps);
                g.near_in(c, r, c - half, c + half, each);
            } else {
                g.near(c, r, each);
            }
        };
        // A crossing lies within `limit` of c along the normal, so a segment whose box is
        // farther than that from c on either axis has none (the margin keeps every crossing
        // the exact test below would take).
        const float reach = limit * 1.001f;
        auto intersect = [&](vec2 p, vec2 q) {
            if (std::max(p.x, q.x) < c.x - reach || std::min(p.x, q.x) > c.x + reach ||
                std::max(p.y, q.y) < c.y - reach || std::min(p.y, q.y) > c.y + reach)
                return;
            const vec2 d = q - p;
            const float den = nrm.x * d.y - nrm.y * d.x;
            if (std::abs(den) <= 1e-12f) return;
            const vec2 w = p - c;
            const float s = (w.x * d.y - w.y * d.x) / den;
            const float u = (w.x * nrm.y - w.y * nrm.x) / den;
            if (u >= 0.0f && u <= 1.0f && std::abs(s) <= limit) {
                tmin = std::min(tmin, s), tmax = std::max(tmax, s);
                hit = true;
            }
        };
        segments(a, ga, limit + ra, sa, intersect);
        segments(b, gb, limit + rb, sb, intersect);
        if (!hit) {
            // Fig. 7.7: project each hull's closest point onto the normal.
            for (int side = 0; side < 2; ++side) {
                float best = kInf, tbest = 0.0f;
                auto closest = [&](vec2 p, vec2 q) {
                    const vec2 d = q - p;
                    const float dd = glm::dot(d, d);
                    const float u =
                        dd > 0.0f ? std::clamp(glm::dot(c - p, d) / dd, 0.0f, 1.0f) : 0.0f;
                    const vec2 q2 = p + u * d;
                    const float dist = d2(q2, c);
                    if (dist < best) best = dist, tbest = glm::dot(q2 - c, nrm);
                };
                if (side == 0)
                    segments(a, ga, limit + ra, 0.0f, closest);
                else
                    segments(b, gb, limit + rb, 0.0f, closest);
                if (best < kInf) tmin = std::min(tmin, tbest), tmax = std::max(tmax, tbest);
            }
        }
        l.hull_pos[k] = c + tmax * nrm;
        l.hull_neg[k] = c + tmin * nrm;
    }
}

// The turn (degrees) between a's tangent over [i0, i1] and b's over [j0, j1] (index ranges
// clamped to the lines); 0 when either chord is a point.
float turn_between(const EpsLine& a, int i0, int i1, const EpsLine& b, int j0, int j1) {
    auto chord = [](const EpsLine& l, int from, int to) {
        const int last = static_cast<int>(l.size()) - 1;
        return l.p[static_cast<std::size_t>(std::clamp(to, 0, last))] -
               l.p[static_cast<std::size_t>(std::clamp(from, 0, last))];
    };
    const vec2 da = chord(a, i0, i1), db = chord(b, j0, j1);
    const float la = glm::length(da), lb = glm::length(db);
    if (la <= 0.0f || lb <= 0.0f) return 0.0f;
    return std::acos(std::clamp(glm::dot(da, db) / (la * lb), -1.0f, 1.0f)) * 180.0f /
           3.14159265358979f;
}

// Lines that meet end to end (the zone one sample of each): A's direction over the ε of arc
// before its zone end and B's over the ε after its zone start, when they turn by no more than
// `max_turn` (degrees), B continues A (good continuation, ch. 7.2.2 and Fig. 7.7).
bool continues(const EpsLine& a, int a0, int a1, const EpsLine& b, int b0, int b1, float max_turn) {
    if (max_turn >= 180.0f) return true;
    const int reach = static_cast<int>(std::ceil(1.0f / kStep));
    return turn_between(a, a0 - reach, a1, b, b0, b1 + reach) <= max_turn;
}

// True when the run [first, second] of l's samples close to `other` is where the two cross:
// l goes on past both its ends (always on a closed line) and, at its middle, l and the other
// line's nearest sample cross (crosses_cos(), `cross_cos` from crossing_cos()): a crossing
// alone is no path either way; beside a real overlap it must not count as one.
bool crossing_run(const EpsLine& l, std::pair<int, int> run, const std::vector<int>& nearest_of,
                  const EpsLine& other, float cross_cos) {
    const int size = static_cast<int>(l.size());
    if (!l.closed && (run.first == 0 || run.second == size - 1)) return false;
    const int len =
        run.second >= run.first ? run.second - run.first : run.second + size - run.first;
    const auto mid = static_cast<std::size_t>((run.first + len / 2) % size);
    const int j = nearest_of[mid];
    return j >= 0 &&
           crosses_cos(tangent_at(l.p, l.closed, mid),
                       tangent_at(other.p, other.closed, static_cast<std::size_t>(j)), cross_cos);
}

// When every sample of `r` has a sample of `s` closer than ε whose direction is within the
// angle of cosine `cmin` of its own, and their mean attribute distance is below 1 (as a
// merge's, E < 1): the mean distance from r's samples to s; else nullopt.
std::optional<float> covered_by(const EpsLine& r, const EpsLine& s, const ClusterOptions& o,
                                float cmin) {
    const float eps = o.eps;
    if (o.between_sets_only && r.set == s.set) return std::nullopt;
    if (r.lo.x < s.lo.x - eps || r.lo.y < s.lo.y - eps || r.hi.x > s.hi.x + eps ||
        r.hi.y > s.hi.y + eps)
        return std::nullopt;
    const IndexGrid g(s, std::max(eps, 1e-6f));
    double sum = 0.0, attr = 0.0;
    for (std::size_t i = 0; i < r.size(); ++i) {
        float best = eps * eps;
        int arg = -1;
        g.near(r.p[i], eps, [&](int j) {
            const float d = d2(r.p[i], s.p[static_cast<std::size_t>(j)]);
            if (d < best || (d == best && j < arg)) best = d, arg = j;
        });
        if (arg < 0) return std::nullopt;
        const vec2 ta = tangent_at(r.p, r.closed, i),
                   tb = tangent_at(s.p, s.closed, static_cast<std::size_t>(arg));
        if (std::abs(glm::dot(ta, tb)) < cmin * glm::length(ta) * glm::length(tb))
            return std::nullopt;
        sum += std::sqrt(best);
        const auto j = static_cast<std::size_t>(arg);
        attr += attribute_distance(o, r.lab[i], r.width[i], s.lab[j], s.width[j]);
    }
    const double n = static_cast<double>(std::max<std::size_t>(r.size(), 1));
    if (!(attr / n < 1.0)) return std::nullopt;
    return static_cast<float>(sum / n);
}

// After the merges: each open line covered by a longer one (covered_by()) joins the cluster of
// the one it lies nearest, shortest lines first. The longer line is left as it is, so the
// coverage of every input within ε holds; a node records each join (left: the line, right:
// the covered one).
void absorb_covered(Clustering& c, std::vector<char>& alive, const ClusterOptions& o) {
    if (!(o.cover_angle > 0.0f)) return;
    const float cmin = std::cos(std::min(o.cover_angle, 90.0f) * 3.14159265358979f / 180.0f);
    std::vector<std::pair<float, int>> by_length;  // (length, node), shortest first
    for (std::size_t i = 0; i < c.nodes.size(); ++i)
        if (alive[i]) by_length.emplace_back(c.nodes[i].length(), static_cast<int>(i));
    std::sort(by_length.begin(), by_length.end());
    std::vector<int> live;
    for (const auto& [length, id] : by_length) live.push_back(id);
    // The lines never change shape here: the coverage is tested on the nodes as merged, and
    // holder[k] is the node that now stands for live[k].
    std::vector<int> holder = live;
    const float cell = std::max(o.eps, 1e-6f);
    // Every sample of the lines, by its line's rank in `live`: a line covering r has a sample
    // within ε of r's first, so those are the only ones to test.
    std::vector<vec2> samples;
    std::vector<int> rank_of;
    for (std::size_t k = 0; k < live.size(); ++k) {
        const EpsLine& l = c.nodes[static_cast<std::size_t>(live[k])];
        samples.insert(samples.end(), l.p.begin(), l.p.end());
        rank_of.insert(rank_of.end(), l.size(), static_cast<int>(k));
    }
    if (samples.empty()) return;
    const SampleGrid all(samples, cell);
    std::vector<int> stamp(live.size(), -1), candidates;
    for (std::size_t ri = 0; ri < live.size(); ++ri) {
        const EpsLine& r = c.nodes[static_cast<std::size_t>(live[ri])];
        if (r.closed || r.size() == 0) continue;
        candidates.clear();
        all.near(r.p[0], 1, [&](int j) {
            const int k = rank_of[static_cast<std::size_t>(j)];
            if (k <= static_cast<int>(ri) ||
                stamp[static_cast<std::size_t>(k)] == static_cast<int>(ri) ||
                d2(r.p[0], samples[static_cast<std::size_t>(j)]) >= o.eps * o.eps)
                return;
            stamp[static_cast<std::size_t>(k)] = static_cast<int>(ri);
            candidates.push_back(k);
        });
        std::sort(candidates.begin(), candidates.end());
        std::size_t best = 0;
        float best_mean = kInf;
        for (int k : candidates) {
            const EpsLine& s = c.nodes[static_cast<std::size_t>(live[static_cast<std::size_t>(k)])];
            const std::optional<float> mean = covered_by(r, s, o, cmin);  // builds s's grid once
            if (mean && *mean < best_mean) best = static_cast<std::size_t>(k), best_mean = *mean;
        }
        if (!best) continue;
        const int into = holder[best], from = holder[ri];
        EpsLine joined = c.nodes[static_cast<std::size_t>(into)];
        const auto& more = c.nodes[static_cast<std::size_t>(from)].members;
        joined.members.insert(joined.members.end(), more.begin(), more.end());
        std::sort(joined.members.begin(), joined.members.end());
        joined.left = into, joined.right = from, joined.stroke = -1;
        joined.set = std::max(joined.set, c.nodes[static_cast<std::size_t>(from)].set);
        alive[static_cast<std::size_t>(into)] = alive[static_cast<std::size_t>(from)] = 0;
        c.nodes.push_back(std::move(joined));
        alive.push_back(1);
        holder[best] = static_cast<int>(c.nodes.size()) - 1;
        ++c.merges;
    }
}

}  // namespace

std::optional<EpsLine> merge_pair(const EpsLine& a_in, const EpsLine& b_in, const ClusterOptions& o,
                                  float* error) {
    const float eps = o.eps, step = eps * kStep;
    if (a_in.size() == 0 || b_in.size() == 0) return std::nullopt;
    // Bounding boxes farther than ε apart: no overlap at all.
    if (a_in.lo.x > b_in.hi.x + eps || b_in.lo.x > a_in.hi.x + eps || a_in.lo.y > b_in.hi.y + eps ||
        b_in.lo.y > a_in.hi.y + eps)
        return std::nullopt;
    // Put a closed line first: the configurations below assume it.
    const bool swap = !a_in.closed && b_in.closed;
    const EpsLine& A0 = swap ? b_in : a_in;
    const EpsLine& B0 = swap ? a_in : b_in;
    const float cell = std::max(eps, 1e-6f);
    IndexGrid ga0(A0, cell), gb0(B0, cell);
    const int n = static_cast<int>(A0.size()), m = static_cast<int>(B0.size());
    // Early rejection (ch. 7.3.2): more than two extremities farther than ε from the other line.
    if (!A0.closed && !B0.closed) {
        int far = (nearest_one(A0, 0, B0, gb0, eps).second < 0) +
                  (nearest_one(A0, static_cast<std::size_t>(n - 1), B0, gb0, eps).second < 0) +
                  (nearest_one(B0, 0, A0, ga0, eps).second < 0) +
                  (nearest_one(B0, static_cast<std::size_t>(m - 1), A0, ga0, eps).second < 0);
        if (far > 2) return std::nullopt;
    }
    // Scratch reused from call to call (one set per thread).
    thread_local std::vector<float> da, db;
    thread_local std::vector<int> ia, ib;
    nearest_both(A0, B0, gb0, eps, da, ia, db, ib);
    thread_local std::vector<char> oa, ob;
    oa.assign(static_cast<std::size_t>(n), 0), ob.assign(static_cast<std::size_t>(m), 0);
    for (int i = 0; i < n; ++i) oa[i] = da[i] < eps;
    for (int j = 0; j < m; ++j) ob[j] = db[j] < eps;
    auto ra = runs(oa, A0.closed), rb = runs(ob, B0.closed);
    // Where one line crosses the other they do not overlap: the run is not part of the zone.
    const float cross_cos = crossing_cos(o.crossing_angle);  // < 0: crossings not allowed
    if (cross_cos >= 0.0f) {
        auto drop = [&](std::vector<std::pair<int, int>>& r, const EpsLine& l,
                        const std::vector<int>& nearest_of, const EpsLine& other) {
            r.erase(std::remove_if(r.begin(), r.end(),
                                   [&](std::pair<int, int> run) {
                                       return crossing_run(l, run, nearest_of, other, cross_cos);
                                   }),
                    r.end());
        };
        drop(ra, A0, ia, B0);
        drop(rb, B0, ib, A0);
    }
    if (ra.empty() || rb.empty()) return std::nullopt;

    Builder out;
    out.reserve(static_cast<std::size_t>(n + m + 2));
    const int far =
        static_cast<int>(std::ceil(1.6f / kStep));  // 1.6 ε of arc from a zone: hull copied
    // Into and out of the weighted mean over 2 ε of the zone's arc (at most half of it each).
    auto ramp = [&](int k) {
        return std::min(0.5f, 2.0f / (kStep * static_cast<float>(std::max(k - 1, 1))));
    };
    const std::optional<float> from_a = 0.0f, from_b = 1.0f, mean = std::nullopt;
    bool closed = false;
    // A and B: the two lines as merged (B reversed or rotated to run along A), copied only
    // when they change.
    EpsLine a_store, b_store;
    const EpsLine* pa = &A0;
    const EpsLine* pb = &B0;

    if (A0.closed && B0.closed) {
        // Two loops: an ε-group only when each covers the other entirely; the new loop is their
        // weighted average, B aligned to A (nearest start, same direction).
        if (ra.size() != 1 || rb.size() != 1) return std::nullopt;
        if (!(ra[0].first == 0 && ra[0].second == n - 1) ||
            !(rb[0].first == 0 && rb[0].second == m - 1))
            return std::nullopt;
        // Where a loop crosses itself, the nearest sample of the other may lie on the branch
        // across: the match of a sample is the nearest running along it.
        auto match = [&](int i) {
            const auto ii = static_cast<std::size_t>(i);
            if (cross_cos < 0.0f) return ia[ii];
            const vec2 ti = tangent_at(A0.p, true, ii);
            float best = eps * eps;
            int arg = -1;
            gb0.grid.near(A0.p[ii], 1, [&](int j) {
                const auto jj = static_cast<std::size_t>(j);
                const float d = d2(A0.p[ii], B0.p[jj]);
                if ((d < best || (d == best && j < arg)) &&
                    !crosses_cos(ti, tangent_at(B0.p, true, jj), cross_cos))
                    best = d, arg = j;
            });
            return arg >= 0 ? arg : ia[ii];  // none running along: the nearest
        };
        const int j0 = match(0);
        b_store = rotated(*pb, j0), pb = &b_store;
        const int quarter = std::max(1, n / 4);
        int j1 = match(quarter) - j0;
        j1 = ((j1 % m) + m) % m;
        if (j1 > m / 2) {  // runs the other way
            b_store = rotated(reversed(*pb), m - 1), pb = &b_store;
        }
        const int k = std::max(n, m);
        EpsLine Ac = (*pa), Bc = (*pb);  // close the loops for resampling
        for (EpsLine* c : {&Ac, &Bc})
            c->p.push_back(c->p[0]), c->lab.push_back(c->lab[0]), c->width.push_back(c->width[0]),
                c->weight.push_back(c->weight[0]);
        Portion qa = resample_portion(Ac, 0, n, k + 1), qb = resample_portion(Bc, 0, m, k + 1);
        qa.pop_back(), qb.pop_back();
        out.blend(qa, qb, mean, mean, ramp(k), o);
        closed = true;
    } else if (A0.closed) {
        // An open line inside a loop: B covered entirely, A's overlap one arc of it.
        if (ra.size() != 1 || rb.size() != 1 || !(rb[0].first == 0 && rb[0].second == m - 1))
            return std::nullopt;
        if (ra[0].first == 0 && ra[0].second == n - 1) return std::nullopt;
        // Rotate A so the arc lies inside [1, n−1) and A starts outside it.
        const int start = (ra[0].second + 1) % n;
        a_store = rotated(A0, start), pa = &a_store;
        int a0 = ((ra[0].first - start) % n + n) % n, a1 = ((ra[0].second - start) % n + n) % n;
        std::vector<float> dd;
        std::vector<int> i2;
        IndexGrid gbB((*pb), cell);
        nearest((*pa), (*pb), gbB, eps, dd, i2);
        if (i2[static_cast<std::size_t>(a0)] > i2[static_cast<std::size_t>(a1)])
            b_store = reversed(*pb), pb = &b_store;
        out.take((*pa), 0, a0 - 1, false, true, far);
        const int k = zone_samples((*pa), a0, a1, (*pb), 0, m - 1, step);
        out.blend(resample_portion((*pa), a0, a1, k), resample_portion((*pb), 0, m - 1, k), from_a,
                  from_a, ramp(k), o);
        out.take((*pa), a1 + 1, n - 1, true, false, far);
        closed = true;
    } else if (ra.size() == 2 && rb.size() == 2) {
        // Two paths (Fig. 7.4c): each line's ends overlap the other's: a loop.
        if (!(ra[0].first == 0 && ra[1].second == n - 1 && rb[0].first == 0 &&
              rb[1].second == m - 1))
            return std::nullopt;
        // Orient B so that A's end meets B's start.
        if (ia[static_cast<std::size_t>(n - 1)] > m / 2) {
            b_store = reversed(B0), pb = &b_store;
            rb = {{m - 1 - rb[1].second, m - 1 - rb[1].first},
                  {m - 1 - rb[0].second, m - 1 - rb[0].first}};
        }
        const int a_s = ra[0].second, a_e = ra[1].first, b_s = rb[0].second, b_e = rb[1].first;
        if (a_s >= a_e || b_s >= b_e) return std::nullopt;
        out.take((*pa), a_s + 1, a_e - 1, true, true, far);
        int k = zone_samples((*pa), a_e, n - 1, (*pb), 0, b_s, step);
        out.blend(resample_portion((*pa), a_e, n - 1, k), resample_portion((*pb), 0, b_s, k),
                  from_a, from_b, ramp(k), o);
        out.take((*pb), b_s + 1, b_e - 1, true, true, far);
        k = zone_samples((*pb), b_e, m - 1, (*pa), 0, a_s, step);
        out.blend(resample_portion((*pb), b_e, m - 1, k), resample_portion((*pa), 0, a_s, k),
                  from_a, from_b, ramp(k), o);
        closed = true;
    } else {
        // Open lines, one path (Fig. 7.4b).
        if (ra.size() != 1 || rb.size() != 1) return std::nullopt;
        int a0 = ra[0].first, a1 = ra[0].second, b0 = rb[0].first, b1 = rb[0].second;
        // B's direction along the zone: where the ends of A's zone map to on B, else where
        // the ends of B's zone map to on A. When both collapse to one sample of the other line
        // (lines that meet end to end, Fig. 7.4b's good continuation, or a corner of 90° or
        // more), only one orientation makes the zone a path: take it.
        auto fork = [&](int b_first, int b_last) {
            return (a0 > 0 && b_first > 0) || (a1 < n - 1 && b_last < m - 1);
        };
        const int ja = ia[static_cast<std::size_t>(a0)], jb = ia[static_cast<std::size_t>(a1)];
        const int ka = ib[static_cast<std::size_t>(b0)], kb = ib[static_cast<std::size_t>(b1)];
        const bool junction = ja == jb && ka == kb;
        const bool flip = ja != jb   ? ja > jb
                          : ka != kb ? ka > kb
                                     : fork(b0, b1) && !fork(m - 1 - b1, m - 1 - b0);
        if (flip) {
            b_store = reversed(B0), pb = &b_store;
            std::tie(b0, b1) = std::make_pair(m - 1 - b1, m - 1 - b0);
        }
        // A path: at each end of the zone, at least one line ends there.
        if (fork(b0, b1)) return std::nullopt;
        if (junction && !continues(*pa, a0, a1, *pb, b0, b1, o.junction_turn)) return std::nullopt;
        const bool a_before = a0 > 0, b_before = b0 > 0, a_after = a1 < n - 1, b_after = b1 < m - 1;
        // End to end with an overlap: where the zone begins, the line that starts there runs
        // along the one that goes on before it; where it ends, likewise.
        if (!junction && o.overlap_turn < 180.0f && a_before != b_before && a_after != b_after &&
            a_before != a_after) {
            const int reach = static_cast<int>(std::ceil(1.0f / kStep));
            const EpsLine& first = a_before ? *pa : *pb;   // goes on before the zone, ends in it
            const EpsLine& second = a_before ? *pb : *pa;  // starts in the zone, goes on after
            const int f0 = a_before ? a0 : b0, f1 = a_before ? a1 : b1;
            const int s0 = a_before ? b0 : a0, s1 = a_before ? b1 : a1;
            if (turn_between(first, f0 - reach, f0, second, s0, s0 + reach) > o.overlap_turn ||
                turn_between(first, f1 - reach, f1, second, s1, s1 + reach) > o.overlap_turn)
                return std::nullopt;
        }
        if (a_before) out.take((*pa), 0, a0 - 1, false, true, far);
        if (b_before) out.take((*pb), 0, b0 - 1, false, true, far);
        const int k = zone_samples((*pa), a0, a1, (*pb), b0, b1, step);
        out.blend(resample_portion((*pa), a0, a1, k), resample_portion((*pb), b0, b1, k),
                  a_before   ? from_a
                  : b_before ? from_b
                             : mean,
                  a_after   ? from_a
                  : b_after ? from_b
                            : mean,
                  ramp(k), o);
        if (a_after) out.take((*pa), a1 + 1, n - 1, true, false, far);
        if (b_after) out.take((*pb), b1 + 1, m - 1, true, false, far);
    }
    EpsLine& l = out.line;
    l.closed = closed;
    if (l.p.empty()) return std::nullopt;
    // The morphological property; parts copied from one ε-line cannot fold on themselves.
    if (folds(l.p, closed, eps, &out.part, &out.verbatim, o.crossing_angle)) return std::nullopt;
    // No kink: the parts copied turn less (their lines were cut at corners), so a turn this
    // sharp is where the new line passes from one part to the next.
    if (has_corner(l.p, closed, o.max_turn)) return std::nullopt;
    IndexGrid ga((*pa), cell), gb((*pb), cell);
    build_hull(l, out, (*pa), (*pb), ga, gb, eps, cross_cos);
    float es = 0.0f;
    for (std::size_t k = 0; k < l.size(); ++k)
        es = std::max(es, glm::distance(l.hull_pos[k], l.hull_neg[k]) / eps);
    if (!(es < 1.0f)) return std::nullopt;
    float ea = 0.0f;
    for (float e : out.attr_err) ea += e;
    ea /= static_cast<float>(out.attr_err.size());
    const float err = 1.0f - (1.0f - es) * (1.0f - ea);
    if (!(err < 1.0f)) return std::nullopt;
    l.alpha = a_in.alpha;
    l.set = std::max(a_in.set, b_in.set);
    l.members = a_in.members;
    l.members.insert(l.members.end(), b_in.members.begin(), b_in.members.end());
    std::sort(l.members.begin(), l.members.end());
    l.stroke = -1;
    l.update_bounds();
    if (error) *error = err;
    return l;
}

Clustering cluster(std::vector<EpsLine> inputs, const ClusterOptions& o) {
    Clustering c;
    c.nodes = std::move(inputs);
    std::vector<char> alive(c.nodes.size(), 1);
    // An ε-group: its error and nodes (a < b), `first` the one merge_pair was given first, and
    // its new line in results[result] while the lines kept stay under o.kept_bytes; past that,
    // only the error is kept (result = kNone) and the line is made again if the edge is
    // collapsed (from the same two nodes: the same line). Many overlapping lines make
    // quadratically many ε-groups: 2 000 strokes piled along one line make 2 million, whose
    // lines took 4 GB.
    constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
    struct Edge {
        float error;
        int a, b, first;
        std::size_t result;
        bool operator>(const Edge& e) const {
            return std::tie(error, a, b) > std::tie(e.error, e.a, e.b);
        }
    };
    std::priority_queue<Edge, std::vector<Edge>, std::greater<Edge>> queue;
    std::vector<EpsLine> results;
    std::vector<std::size_t> free_slots;  // of results, freed by collapsed or stale edges
    std::size_t kept_bytes = 0;
    auto bytes_of = [](const EpsLine& l) {
        return l.size() * (3 * sizeof(vec2) + sizeof(glm::vec3) + 2 * sizeof(float)) +
               l.members.size() * sizeof(int) + sizeof(EpsLine);
    };
    // Pairs (i, j) tested in a batch: merge_pair on each in parallel (they only read the
    // nodes), then the ε-groups queued in the batch's order, so that the result is the same
    // bytes whatever the threads.
    std::vector<std::pair<int, int>> batch;
    auto candidate = [&](int i, int j) {
        if (o.between_sets_only && c.nodes[i].set == c.nodes[j].set) return;
        const EpsLine &a = c.nodes[i], &b = c.nodes[j];
        if (a.lo.x > b.hi.x + o.eps || b.lo.x > a.hi.x + o.eps || a.lo.y > b.hi.y + o.eps ||
            b.lo.y > a.hi.y + o.eps)
            return;
        batch.emplace_back(i, j);
    };
    std::vector<std::optional<EpsLine>> tested;
    std::vector<float> errors;
    auto test_batch = [&] {
        // The nodes' sample grids are made here, once: merge_pair only reads them.
        const float cell = std::max(o.eps, 1e-6f);
        for (const auto& [i, j] : batch) grid_of(c.nodes[i], cell), grid_of(c.nodes[j], cell);
        errors.assign(batch.size(), 0.0f);
        // In slices, so that a batch of millions of pairs never holds all their lines at once.
        constexpr std::size_t kSlice = 4096;
        for (std::size_t s0 = 0; s0 < batch.size(); s0 += kSlice) {
            const std::size_t s1 = std::min(batch.size(), s0 + kSlice);
            tested.assign(s1 - s0, std::nullopt);
            parallel_for(s0, s1, [&](std::size_t k) {
                tested[k - s0] =
                    merge_pair(c.nodes[batch[k].first], c.nodes[batch[k].second], o, &errors[k]);
            });
            for (std::size_t k = s0; k < s1; ++k) {
                std::optional<EpsLine>& t = tested[k - s0];
                if (!t) continue;
                const auto [i, j] = batch[k];
                std::size_t result = kNone;
                const std::size_t bytes = bytes_of(*t);
                if (kept_bytes + bytes <= o.kept_bytes) {
                    kept_bytes += bytes;
                    if (free_slots.empty()) {
                        results.push_back(std::move(*t));
                        result = results.size() - 1;
                    } else {
                        result = free_slots.back();
                        free_slots.pop_back();
                        results[result] = std::move(*t);
                    }
                }
                t.reset();
                queue.push({errors[k], std::min(i, j), std::max(i, j), i, result});
            }
        }
        c.pairs_tested += batch.size();
        batch.clear();
    };
    // Candidate pairs from a coarse grid of the nodes' boxes (grown by ε/2 each, so boxes
    // within ε of each other share a cell): near-linear in the number of lines.
    float cell = 4.0f * o.eps;
    {
        std::vector<float> sizes;
        for (const auto& n : c.nodes) sizes.push_back(glm::length(n.hi - n.lo));
        if (!sizes.empty()) {
            std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
            cell = std::max(cell, sizes[sizes.size() / 2]);
        }
    }
    std::unordered_map<std::int64_t, std::vector<int>> cells;
    auto cell_range = [&](const EpsLine& l, std::int64_t& x0, std::int64_t& y0, std::int64_t& x1,
                          std::int64_t& y1) {
        const vec2 lo = l.lo - vec2(0.5f * o.eps), hi = l.hi + vec2(0.5f * o.eps);
        x0 = static_cast<std::int64_t>(std::floor(lo.x / cell)),
        y0 = static_cast<std::int64_t>(std::floor(lo.y / cell));
        x1 = static_cast<std::int64_t>(std::floor(hi.x / cell)),
        y1 = static_cast<std::int64_t>(std::floor(hi.y / cell));
    };
    auto cell_key = [](std::int64_t x, std::int64_t y) { return x * 73856093LL ^ y * 19349663LL; };
    std::vector<int> stamp;
    int stamp_id = 0;
    // Alive nodes whose boxes may be within ε of node id's, ascending; then register id.
    auto neighbours_then_insert = [&](int id) {
        std::int64_t x0, y0, x1, y1;
        cell_range(c.nodes[static_cast<std::size_t>(id)], x0, y0, x1, y1);
        stamp.resize(c.nodes.size(), -1);
        ++stamp_id;
        stamp[static_cast<std::size_t>(id)] = stamp_id;  // never itself (cell keys can collide)
        std::vector<int> found;
        for (std::int64_t y = y0; y <= y1; ++y)
            for (std::int64_t x = x0; x <= x1; ++x) {
                auto& list = cells[cell_key(x, y)];
                for (int j : list)
                    if (alive[static_cast<std::size_t>(j)] &&
                        stamp[static_cast<std::size_t>(j)] != stamp_id) {
                        stamp[static_cast<std::size_t>(j)] = stamp_id;
                        found.push_back(j);
                    }
                list.push_back(id);
            }
        std::sort(found.begin(), found.end());
        return found;
    };
    for (int i = 0; i < static_cast<int>(c.nodes.size()); ++i)
        for (int j : neighbours_then_insert(i)) candidate(j, i);
    test_batch();
    while (!queue.empty()) {
        Edge e = queue.top();
        queue.pop();
        std::optional<EpsLine> line;
        if (e.result != kNone) {
            kept_bytes -= bytes_of(results[e.result]);
            line = std::move(results[e.result]);
            results[e.result] = EpsLine();
            free_slots.push_back(e.result);
        }
        if (!alive[e.a] || !alive[e.b]) continue;  // an endpoint was merged since
        if (!line) {
            const int second = e.first == e.a ? e.b : e.a;
            line = merge_pair(c.nodes[static_cast<std::size_t>(e.first)],
                              c.nodes[static_cast<std::size_t>(second)], o);
            if (!line) continue;  // cannot happen: the same nodes give the same ε-group
        }
        EpsLine merged = std::move(*line);
        merged.left = e.a, merged.right = e.b;
        alive[e.a] = alive[e.b] = 0;
        c.nodes.push_back(std::move(merged));
        alive.push_back(1);
        ++c.merges;
        const int id = static_cast<int>(c.nodes.size()) - 1;
        // Only edges at the merged nodes change (ch. 7.3.3).
        for (int j : neighbours_then_insert(id)) candidate(j, id);
        test_batch();
    }
    absorb_covered(c, alive, o);
    for (std::size_t i = 0; i < c.nodes.size(); ++i)
        if (alive[i]) c.roots.push_back(static_cast<int>(i));
    return c;
}

}  // namespace depict::simplify
