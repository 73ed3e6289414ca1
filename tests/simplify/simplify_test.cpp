// Line-drawing simplification (thesis ch. 7): the coverage and morphological guarantees,
// invariance under similarities, forks, hatching and colour, closed curves, agreement with the
// artists' clusters on real sketches, and bad inputs.
#include "depict/simplify/simplify.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <map>
#include <numeric>

#include "depict/core/error.h"
#include "depict/core/rng.h"
#include "depict/drawing/scap.h"
#include "depict/geom/hausdorff.h"
#include "depict/geom/polyline.h"
#include "depict/simplify/scale.h"
#include "helpers.h"

namespace depict::simplify {
namespace {
namespace fs = std::filesystem;
using glm::vec2;
constexpr float kPi = 3.14159265358979f;

drawing::Stroke line_stroke(std::vector<vec2> pts, glm::vec4 color = {0, 0, 0, 1},
                            bool closed = false) {
    drawing::Stroke s;
    for (vec2 p : pts) s.samples.push_back({p, 1.0f, 0.0f, color});
    s.closed = closed;
    return s;
}

drawing::Stroke segment(vec2 a, vec2 b, int n = 20, glm::vec4 color = {0, 0, 0, 1}) {
    std::vector<vec2> pts;
    for (int i = 0; i <= n; ++i) pts.push_back(glm::mix(a, b, float(i) / n));
    return line_stroke(pts, color);
}

drawing::Drawing drawing_of(std::vector<drawing::Stroke> strokes, float w = 400, float h = 300) {
    drawing::Drawing d;
    d.width = w, d.height = h;
    d.strokes = std::move(strokes);
    for (std::size_t i = 0; i < d.strokes.size(); ++i) d.strokes[i].id = int(i);
    return d;
}

std::vector<vec2> positions(const drawing::Stroke& s) {
    std::vector<vec2> p;
    for (const auto& q : s.samples) p.push_back(q.position);
    return p;
}

std::vector<int> truth_of(const drawing::Drawing& d) {
    std::vector<int> t;
    for (const auto& s : d.strokes) t.push_back(s.cluster);
    return t;
}

TEST(SimplifyMetrics, AdjustedRandIndexAndPurityByHand) {
    // Contingency [[2,1,0],[0,1,2]]: Σ C(n_ij,2) = 2, rows 6, columns 3, C(6,2) = 15:
    // ARI = (2 − 6·3/15) / ((6 + 3)/2 − 6·3/15) = 0.8 / 3.3.
    std::vector<int> a{0, 0, 0, 1, 1, 1}, b{0, 0, 1, 1, 2, 2};
    EXPECT_NEAR(adjusted_rand_index(a, b), 0.8 / 3.3, 1e-12);
    EXPECT_NEAR(purity(a, b), 4.0 / 6.0, 1e-12);
    EXPECT_NEAR(adjusted_rand_index(a, {5, 5, 5, 7, 7, 7}), 1.0, 1e-12);  // renamed labels
    EXPECT_NEAR(purity({0, 1, 2, 3, 4, 5}, b), 1.0, 1e-12);
}

TEST(Simplify, OverlappingStrokesMergeAndCoverTheirGroup) {
    // Three overlapping pieces of one wavy line, slightly apart, plus one far away.
    auto wave = [](float x0, float x1, float dy) {
        std::vector<vec2> p;
        for (float x = x0; x <= x1; x += 2.0f) p.push_back({x, 100 + 15 * std::sin(x / 30) + dy});
        return line_stroke(p);
    };
    drawing::Drawing d = drawing_of(
        {wave(10, 150, 0), wave(120, 260, 2), wave(230, 380, -2), segment({20, 250}, {380, 250})});
    SimplifyOptions o;
    o.eps = 8;
    SimplifyResult r = simplify(d, o);
    ASSERT_EQ(r.drawing.strokes.size(), 2u);
    EXPECT_EQ(r.stroke_cluster[0], r.stroke_cluster[1]);
    EXPECT_EQ(r.stroke_cluster[1], r.stroke_cluster[2]);
    EXPECT_NE(r.stroke_cluster[0], r.stroke_cluster[3]);
}

// The coverage property (ch. 7.1.3): each new line is within ε of its whole group and the
// group within ε of it, d_SH(l, G) < ε. Hull thickness < ε bounds it by construction; the
// slack is the resampling step (ε/5) the lines are compared at.
void expect_coverage(const drawing::Drawing& d, const SimplifyResult& r, float eps) {
    for (std::size_t c = 0; c < r.drawing.strokes.size(); ++c) {
        const auto& out = r.drawing.strokes[c];
        geom::Polyline l = out.polyline();
        std::vector<geom::Polyline> members;
        for (int si : r.cluster_strokes[c]) {
            if (r.stroke_cluster[static_cast<std::size_t>(si)] != static_cast<int>(c)) continue;
            members.push_back(d.strokes[static_cast<std::size_t>(si)].polyline());
        }
        for (const auto& m : members)
            EXPECT_LT(geom::directed_hausdorff(m, l, false, false), 1.2 * eps) << "cluster " << c;
        double worst = 0;
        for (vec2 q : l) {
            double best = 1e30;
            for (const auto& m : members) best = std::min(best, geom::distance_to_polyline(q, m));
            worst = std::max(worst, best);
        }
        if (!members.empty()) {
            EXPECT_LT(worst, 1.2 * eps) << "cluster " << c;
        }
    }
}

TEST(Simplify, RealSketchesKeepTheCoverageAndMorphologicalProperties) {
    DEPICT_REQUIRE_SKETCHES(sketches);
    for (const char* name : {"Bunny04", "house", "hand1"}) {
        drawing::Drawing d =
            drawing::read_scap(sketches / (std::string(name) + "_SA_cluster.scap"));
        for (float eps : {5.0f, 12.0f}) {
            SimplifyOptions o;
            o.eps = eps;
            SimplifyResult r = simplify(d, o);
            EXPECT_LT(r.drawing.strokes.size(), d.strokes.size()) << name;
            for (const auto& s : r.drawing.strokes)
                EXPECT_FALSE(folds(positions(s), s.closed, eps));
            // Only strokes that were not split into several ε-lines are checked whole.
            expect_coverage(d, r, eps);
        }
    }
}

TEST(Cluster, RootsPartitionTheInputLines) {
    // Every input ε-line ends in exactly one cluster, on every real sketch (a node merged with
    // itself once made members double until memory ran out), merged or joined as a copy.
    DEPICT_REQUIRE_SKETCHES(sketches);
    for (const auto& e : fs::directory_iterator(sketches)) {
        if (e.path().extension() != ".scap") continue;
        drawing::Drawing d = drawing::read_scap(e.path());
        std::vector<int> all(d.strokes.size());
        for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
        ClusterOptions o;
        o.eps = 8.0f;
        o.cover_angle = SimplifyOptions{}.cover_angle;  // the covered copies' joins too
        std::vector<EpsLine> in = to_epsilon_lines(d, all, o.eps);
        const std::size_t n = in.size();
        Clustering c = cluster(std::move(in), o);
        std::vector<int> seen(n, 0);
        for (int r : c.roots)
            for (int m : c.nodes[static_cast<std::size_t>(r)].members)
                ++seen[static_cast<std::size_t>(m)];
        for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(seen[i], 1) << e.path() << " line " << i;
        EXPECT_EQ(c.roots.size() + c.merges, n);
    }
}

// Found by fuzz_simplify: one point millions of units away made a three-sample stroke minutes
// of work at a small ε. The work is bounded by the ε-line samples, refused before any is made.
TEST(Cluster, TheSameClustersWhetherTheNewLinesAreKeptOrMadeAgain) {
    // The queue keeps the ε-groups' new lines up to a budget and makes the others again when
    // they are collapsed: with no budget at all, every line is made again, the same.
    DEPICT_REQUIRE_SKETCHES(sketches);
    const drawing::Drawing d = drawing::read_scap(sketches / "Giraffe03_SA_cluster.scap");
    std::vector<int> strokes(d.strokes.size());
    std::iota(strokes.begin(), strokes.end(), 0);
    ClusterOptions kept, again;
    kept.eps = again.eps = 12.0f;
    again.kept_bytes = 0;
    const auto lines = to_epsilon_lines(d, strokes, kept.eps, 85.0f, 35.0f);
    const Clustering a = cluster(lines, kept), b = cluster(lines, again);
    ASSERT_GT(a.merges, 10u);
    ASSERT_EQ(a.roots, b.roots);
    EXPECT_EQ(a.merges, b.merges);
    for (int r : a.roots) {
        EXPECT_EQ(a.nodes[r].p, b.nodes[r].p);
        EXPECT_EQ(a.nodes[r].members, b.nodes[r].members);
    }
}

TEST(Simplify, TooMuchLineForTheScaleIsAnInputError) {
    drawing::Drawing d;
    d.width = d.height = 200;
    d.strokes.push_back(line_stroke({{100, 50}, {5021180, 8}, {20, 180}}));
    simplify::SimplifyOptions o;
    o.eps = 9;
    try {
        simplify::simplify(d, o);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("over the limit"), std::string::npos) << e.what();
    }
    // The same length at a scale whose samples fit the limit is simplified.
    o.eps = 10042360.0f / (0.3f * 900000.0f);
    EXPECT_NO_THROW(simplify::simplify(d, o));
}

TEST(Simplify, SimilarityInvariance) {
    DEPICT_REQUIRE_SKETCHES(sketches);
    drawing::Drawing d = drawing::read_scap(sketches / "house_SA_cluster.scap");
    SimplifyOptions o;
    o.eps = 9.0f;
    const std::vector<int> base = simplify(d, o).stroke_cluster;
    struct T {
        float angle, scale;
        vec2 shift;
    };
    for (T t : {T{0.0f, 1.0f, {37.5f, -12.25f}}, T{0.5f * kPi, 1.0f, {0, 0}}, T{0.0f, 2.0f, {0, 0}},
                T{kPi, 0.5f, {100, 100}}}) {
        drawing::Drawing m = d;
        const float c = std::cos(t.angle), s = std::sin(t.angle);
        for (auto& st : m.strokes)
            for (auto& q : st.samples) {
                vec2 p = q.position;
                q.position = t.scale * vec2(c * p.x - s * p.y, s * p.x + c * p.y) + t.shift;
            }
        SimplifyOptions om = o;
        om.eps = o.eps * t.scale;
        const std::vector<int> moved = simplify(m, om).stroke_cluster;
        EXPECT_GT(adjusted_rand_index(base, moved), 0.98) << t.angle << " " << t.scale;
    }
}

TEST(Simplify, ForksAreNotMergedIntoAFoldedLine) {
    // Two strokes leaving one point at a narrow angle (Fig. 7.2a): near the junction they are
    // closer than ε, but both go on past the zone: a fork.
    drawing::Drawing d =
        drawing_of({segment({50, 150}, {350, 130}, 60), segment({50, 150}, {350, 170}, 60)});
    SimplifyOptions o;
    o.eps = 10;
    SimplifyResult r = simplify(d, o);
    EXPECT_EQ(r.drawing.strokes.size(), 2u);
    // A Y: the stem merges with one branch at most.
    drawing::Drawing y =
        drawing_of({segment({10, 150}, {150, 150}, 40), segment({150, 150}, {300, 100}, 40),
                    segment({150, 150}, {300, 200}, 40)});
    SimplifyResult ry = simplify(y, o);
    EXPECT_GE(ry.drawing.strokes.size(), 2u);
    for (const auto& s : ry.drawing.strokes) EXPECT_FALSE(folds(positions(s), s.closed, o.eps));
}

// The height of a polyline at abscissa x (the first crossing), or NaN.
float y_at(const drawing::Stroke& s, float x) {
    for (std::size_t i = 1; i < s.samples.size(); ++i) {
        const vec2 a = s.samples[i - 1].position, b = s.samples[i].position;
        if ((a.x - x) * (b.x - x) <= 0.0f && a.x != b.x)
            return a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x);
    }
    return NAN;
}

std::pair<float, float> x_extent(const drawing::Stroke& s) {
    float lo = 1e30f, hi = -1e30f;
    for (const auto& q : s.samples)
        lo = std::min(lo, q.position.x), hi = std::max(hi, q.position.x);
    return {lo, hi};
}

TEST(Simplify, LinesThatMeetEndToEndMerge) {
    // Fig. 7.4b's good continuation: a stroke broken in two, the pieces end to end with a gap
    // below ε, is one line (the zone maps to one sample of each line; the orientation that
    // makes it a path is the only one that can be taken).
    SimplifyOptions o;
    o.eps = 10;
    for (float gap : {0.0f, 2.0f, 5.0f, 8.0f}) {
        drawing::Drawing d = drawing_of(
            {segment({20, 100}, {100, 100}), segment({100 + gap, 100}, {200, 100})}, 300, 200);
        SimplifyResult r = simplify(d, o);
        ASSERT_EQ(r.drawing.strokes.size(), 1u) << "gap " << gap;
        const auto [lo, hi] = x_extent(r.drawing.strokes[0]);
        EXPECT_NEAR(lo, 20.0f, 0.5f) << "gap " << gap;
        EXPECT_NEAR(hi, 200.0f, 0.5f) << "gap " << gap;
        // Drawn the other way round, or the second piece reversed: the same.
        std::swap(d.strokes[0], d.strokes[1]);
        EXPECT_EQ(simplify(d, o).drawing.strokes.size(), 1u) << "gap " << gap;
        std::reverse(d.strokes[0].samples.begin(), d.strokes[0].samples.end());
        EXPECT_EQ(simplify(d, o).drawing.strokes.size(), 1u) << "gap " << gap;
    }
    // Gently curved: an arc of radius 150 broken in two, the same gaps along it.
    auto arc = [](float t0, float t1) {
        std::vector<vec2> p;
        for (int i = 0; i <= 40; ++i)
            p.push_back(vec2(150, 250) + 150.0f * vec2(std::cos(t0 + (t1 - t0) * i / 40.0f),
                                                       -std::sin(t0 + (t1 - t0) * i / 40.0f)));
        return line_stroke(p);
    };
    for (float gap : {0.0f, 2.0f, 5.0f, 8.0f}) {
        const float t = gap / 150.0f;  // the gap as an angle on the circle
        SimplifyResult r =
            simplify(drawing_of({arc(0.6f, 1.5f), arc(1.5f + t, 2.4f)}, 300, 300), o);
        EXPECT_EQ(r.drawing.strokes.size(), 1u) << "arc gap " << gap;
    }
    // A gap of ε or more: nothing closer than ε, two lines.
    for (float gap : {10.5f, 15.0f}) {
        drawing::Drawing d = drawing_of(
            {segment({20, 100}, {100, 100}), segment({100 + gap, 100}, {200, 100})}, 300, 200);
        EXPECT_EQ(simplify(d, o).drawing.strokes.size(), 2u) << "gap " << gap;
    }
    // A sharp corner at the junction (60° between the two pieces): along the zone the lines
    // run back toward each other, a fork: two lines.
    const vec2 corner(100, 100),
        back = corner + 80.0f * vec2(-std::cos(kPi / 3), -std::sin(kPi / 3));
    for (const auto& second : {segment(corner, back), segment(back, corner)}) {
        SimplifyResult r = simplify(drawing_of({segment({20, 100}, corner), second}, 300, 200), o);
        EXPECT_EQ(r.drawing.strokes.size(), 2u);
    }
}

TEST(Simplify, EndToEndJoinsFollowGoodContinuation) {
    // Pieces meeting end to end join when the second turns by at most junction_turn (20° by
    // default): a 10° bend joins, a right angle (an L, a corner of the drawing) does not,
    // unless every end-to-end path is taken (180°, the thesis' definition alone).
    auto pieces = [](float turn_deg) {
        const float a = turn_deg * kPi / 180.0f;
        const vec2 c(150, 100);
        return drawing_of(
            {segment({50, 100}, c), segment(c, c + 80.0f * vec2(std::cos(a), std::sin(a)))}, 300,
            300);
    };
    SimplifyOptions o;
    o.eps = 10;
    EXPECT_EQ(simplify(pieces(10), o).drawing.strokes.size(), 1u);
    EXPECT_EQ(simplify(pieces(90), o).drawing.strokes.size(), 2u);
    o.junction_turn = 180;
    EXPECT_EQ(simplify(pieces(90), o).drawing.strokes.size(), 1u);
    o.junction_turn = 5;
    EXPECT_EQ(simplify(pieces(10), o).drawing.strokes.size(), 2u);
    for (float bad : {-1.0f, 181.0f, NAN}) {
        o.junction_turn = bad;
        EXPECT_THROW(simplify(pieces(10), o), InputError) << bad;
    }
}

// A polyline through `corners`, sampled every 2 units, shifted by `off` (an over-drawn copy).
drawing::Stroke polyline(std::vector<vec2> corners, vec2 off = {0, 0}, bool closed = false) {
    std::vector<vec2> pts;
    if (closed) corners.push_back(corners.front());
    for (std::size_t i = 0; i + 1 < corners.size(); ++i) {
        const int n = std::max(1, int(glm::distance(corners[i], corners[i + 1]) / 2.0f));
        for (int k = 0; k < n; ++k)
            pts.push_back(glm::mix(corners[i], corners[i + 1], float(k) / n) + off);
    }
    if (!closed) pts.push_back(corners.back() + off);
    return line_stroke(pts, {0, 0, 0, 1}, closed);
}

// The largest distance from the line's samples to the segment a–b.
float off_segment(const drawing::Stroke& s, vec2 a, vec2 b) {
    float worst = 0.0f;
    for (const auto& q : s.samples) {
        const float t =
            std::clamp(glm::dot(q.position - a, b - a) / glm::dot(b - a, b - a), 0.0f, 1.0f);
        worst = std::max(worst, glm::distance(q.position, glm::mix(a, b, t)));
    }
    return worst;
}

TEST(Simplify, CornersSplitOutlinesIntoTheirSides) {
    // Shapes drawn over twice (the copy 3 units off): each side of an L, a V at 30° and a
    // square is its own line, made of both copies of that side; a smooth S stays one line.
    SimplifyOptions o;
    o.eps = 10;
    auto sides_of = [&](const std::vector<vec2>& c, bool closed) {
        return simplify(drawing_of({polyline(c, {0, 0}, closed), polyline(c, {3, -2}, closed)}), o);
    };
    const std::vector<vec2> el = {{60, 60}, {60, 220}, {240, 220}};
    const float v = 15.0f * kPi / 180.0f;
    const std::vector<vec2> vee = {{60 + 200 * std::cos(v), 150 - 200 * std::sin(v)},
                                   {60, 150},
                                   {60 + 200 * std::cos(v), 150 + 200 * std::sin(v)}};
    const std::vector<vec2> square = {{80, 40}, {280, 40}, {280, 240}, {80, 240}};
    for (const auto& [shape, closed] :
         {std::pair{el, false}, std::pair{vee, false}, std::pair{square, true}}) {
        SimplifyResult r = sides_of(shape, closed);
        const std::size_t sides = closed ? shape.size() : shape.size() - 1;
        ASSERT_EQ(r.drawing.strokes.size(), sides) << shape.size() << " corners";
        for (std::size_t i = 0; i < sides; ++i) {
            // Each output line follows one side (within ε, drawn from both copies) …
            const vec2 a = shape[i], b = shape[(i + 1) % shape.size()];
            float best = 1e9f;
            std::size_t which = 0;
            for (std::size_t k = 0; k < sides; ++k) {
                const float e =
                    off_segment(r.drawing.strokes[k], a + vec2(1.5f, -1), b + vec2(1.5f, -1));
                if (e < best) best = e, which = k;
            }
            EXPECT_LT(best, 0.5f * o.eps) << "side " << i;
            EXPECT_EQ(r.cluster_strokes[which], (std::vector<int>{0, 1})) << "side " << i;
        }
    }
    // The thesis' behaviour: corners kept, a shape drawn twice is one line.
    o.corner_angle = 180;
    EXPECT_EQ(sides_of(el, false).drawing.strokes.size(), 1u);
    o.corner_angle = SimplifyOptions{}.corner_angle;
    // An S of radius 4 ε turns 26° between chords 1.8 ε apart: no corner, one line.
    std::vector<vec2> ess;
    for (int i = 0; i <= 120; ++i) {
        const float t = kPi * i / 60.0f;  // two half circles
        ess.push_back(i <= 60
                          ? vec2(150, 110) + 40.0f * vec2(std::sin(t), -std::cos(t))
                          : vec2(150, 190) + 40.0f * vec2(-std::sin(t - kPi), -std::cos(t - kPi)));
    }
    drawing::Stroke s1 = line_stroke(ess), s2 = s1;
    for (auto& q : s2.samples) q.position += vec2(3, -2);
    EXPECT_EQ(simplify(drawing_of({s1, s2}), o).drawing.strokes.size(), 1u);
    for (float bad : {0.0f, -5.0f, 181.0f, NAN}) {
        o.corner_angle = bad;
        EXPECT_THROW(simplify(drawing_of({s1}), o), InputError) << bad;
    }
}

TEST(Simplify, JunctionsAreNotContinuations) {
    // A T and an X, each stroke drawn twice: the bar and the stem (the two diagonals) are two
    // lines, never one through the junction.
    SimplifyOptions o;
    o.eps = 10;
    const std::vector<std::vector<vec2>> tee = {{{40, 80}, {260, 80}}, {{150, 80}, {150, 260}}};
    const std::vector<std::vector<vec2>> ex = {{{40, 40}, {260, 260}}, {{40, 260}, {260, 40}}};
    for (const auto& shape : {tee, ex}) {
        std::vector<drawing::Stroke> strokes;
        for (const auto& c : shape)
            strokes.push_back(polyline(c)), strokes.push_back(polyline(c, {2, 3}));
        SimplifyResult r = simplify(drawing_of(strokes), o);
        ASSERT_EQ(r.drawing.strokes.size(), 2u);
        EXPECT_EQ(r.stroke_cluster[0], r.stroke_cluster[1]);
        EXPECT_EQ(r.stroke_cluster[2], r.stroke_cluster[3]);
        EXPECT_NE(r.stroke_cluster[0], r.stroke_cluster[2]);
    }
}

TEST(Simplify, CoveredCopiesJoinTheLineTheyLieAlong) {
    // Three copies of a segment 6 apart at ε = 10: two merge (their hull 6 wide), the third
    // would widen the hull to 12, so no merge takes it, but it lies within ε of the new line
    // all along and runs along it: it joins that cluster, the new line as without it.
    SimplifyOptions o;
    o.eps = 10;
    const drawing::Stroke a = segment({60, 100}, {300, 100}), b = segment({60, 106}, {300, 106}),
                          c = segment({60, 112}, {300, 112});
    SimplifyResult r = simplify(drawing_of({a, b, c}), o);
    ASSERT_EQ(r.drawing.strokes.size(), 1u);
    EXPECT_EQ(r.cluster_strokes[0], (std::vector<int>{0, 1, 2}));
    const SimplifyResult two_ab = simplify(drawing_of({a, b}), o),
                         two_bc = simplify(drawing_of({b, c}), o);
    const auto line = positions(r.drawing.strokes[0]);
    EXPECT_TRUE(line == positions(two_ab.drawing.strokes[0]) ||
                line == positions(two_bc.drawing.strokes[0]));
    expect_coverage(drawing_of({a, b, c}), r, o.eps);
    // As the thesis (0): the third copy is a line of its own.
    o.cover_angle = 0;
    EXPECT_EQ(simplify(drawing_of({a, b, c}), o).drawing.strokes.size(), 2u);
    o.cover_angle = SimplifyOptions{}.cover_angle;
    // A tick across the line, within ε of it all along but at 90°: not a copy.
    const drawing::Stroke tick = segment({180, 96}, {180, 104});
    r = simplify(drawing_of({a, b, tick}), o);
    ASSERT_EQ(r.drawing.strokes.size(), 2u);
    EXPECT_NE(r.stroke_cluster[2], r.stroke_cluster[0]);
    // A copy that leaves the line by more than ε in its middle is not covered.
    std::vector<vec2> bump;
    for (int i = 0; i <= 48; ++i) {
        const float x = 80.0f + 4.0f * static_cast<float>(i);
        bump.push_back({x, 112.0f + 30.0f * std::exp(-std::pow((x - 180.0f) / 20.0f, 2.0f))});
    }
    r = simplify(drawing_of({a, b, line_stroke(bump)}), o);
    EXPECT_NE(r.stroke_cluster[2], r.stroke_cluster[0]);
    for (float bad : {-1.0f, 91.0f, NAN}) {
        o.cover_angle = bad;
        EXPECT_THROW(simplify(drawing_of({a}), o), InputError) << bad;
    }
}

TEST(Simplify, ALineMayCrossItselfButNotFold) {
    // A figure of eight (x = 120 sin t, y = 60 sin 2t: its branches cross at 90° in the middle)
    // drawn twice, the copy 3 units off: one line, crossing itself, with the default crossing
    // angle (35°); cut at the crossing when every return within ε is a fold (90°, the thesis).
    auto eight = [](vec2 off) {
        std::vector<vec2> p;
        for (int i = 0; i <= 240; ++i) {
            const float t = 2 * kPi * static_cast<float>(i) / 240.0f;
            p.push_back(vec2(200, 150) + vec2(120 * std::sin(t), 60 * std::sin(2 * t)) + off);
        }
        return line_stroke(p);
    };
    const drawing::Drawing twice = drawing_of({eight({0, 0}), eight({2, -2.2f})});
    SimplifyOptions o;
    o.eps = 10;
    SimplifyResult r = simplify(twice, o);
    ASSERT_EQ(r.drawing.strokes.size(), 1u);
    EXPECT_EQ(r.cluster_strokes[0], (std::vector<int>{0, 1}));
    EXPECT_EQ(to_epsilon_lines(twice, {0}, o.eps, o.corner_angle, o.crossing_angle).size(), 1u);
    o.crossing_angle = 90;
    EXPECT_GT(to_epsilon_lines(twice, {0}, o.eps, o.corner_angle, o.crossing_angle).size(), 1u);
    EXPECT_GT(simplify(twice, o).drawing.strokes.size(), 1u);
    // Still folds at any crossing angle: a hairpin (legs 0.6 ε apart, running back along each
    // other) and a curl at a stroke's end whose loop (0.8 ε across, 2.5 ε round) crosses the
    // stroke — shorter than kCrossingArc ε of arc, a hook, not a loop.
    std::vector<vec2> hairpin, hook;
    for (int i = 0; i <= 40; ++i) hairpin.push_back({60.0f + 4.0f * i, 100.0f});
    for (int i = 0; i <= 40; ++i) hairpin.push_back({220.0f - 4.0f * i, 106.0f});
    for (int i = 0; i <= 40; ++i) hook.push_back({60.0f + 4.0f * i, 200.0f});
    for (int i = 1; i <= 40; ++i) {
        const float t = 2 * kPi * static_cast<float>(i) / 36.0f;  // a little over a turn
        hook.push_back(vec2(220, 196) + 4.0f * vec2(std::sin(t), std::cos(t)));
    }
    const drawing::Drawing shapes = drawing_of({line_stroke(hairpin), line_stroke(hook)});
    for (float angle : {35.0f, 60.0f, 89.0f}) {
        EXPECT_EQ(to_epsilon_lines(shapes, {0}, 10, 180, angle).size(), 2u) << angle;
        EXPECT_GT(to_epsilon_lines(shapes, {1}, 10, 180, angle).size(), 1u) << angle;
    }
    EXPECT_FALSE(crosses({1, 0}, {-1, 0.01f}, 35));  // back along itself: a fold
    EXPECT_TRUE(crosses({1, 0}, {1, 1}, 35));        // 45° across
    EXPECT_FALSE(crosses({1, 0}, {1, 1}, 50));
    EXPECT_FALSE(crosses({1, 0}, {0, 1}, 90));  // the thesis: never
    for (float bad : {-1.0f, 91.0f, NAN}) {
        o.crossing_angle = bad;
        EXPECT_THROW(simplify(twice, o), InputError) << bad;
    }
}

TEST(Simplify, LoopsDrawnInPiecesAreOneLineOnRealSketches) {
    // The shared sketches of one self-crossing curve drawn in pieces (loop, pretzel; their
    // artists' clusters: one): one cluster at some ε of the grid with the default crossing
    // angle, never as the thesis merges (a crossing folds).
    DEPICT_REQUIRE_SKETCHES(sketches);
    for (const char* name : {"loop", "pretzel"}) {
        const drawing::Drawing d =
            drawing::read_scap(sketches / (std::string(name) + "_SA_cluster.scap"));
        auto one_at_some_scale = [&](float crossing_angle) {
            for (float eps = 4.0f; eps <= 30.0f; eps *= 1.12f) {
                SimplifyOptions o;
                o.eps = eps;
                o.crossing_angle = crossing_angle;
                if (simplify(d, o).drawing.strokes.size() == 1) return true;
            }
            return false;
        };
        EXPECT_TRUE(one_at_some_scale(SimplifyOptions{}.crossing_angle)) << name;
        EXPECT_FALSE(one_at_some_scale(90.0f)) << name;
    }
}

TEST(Simplify, AContainedLineMovesTheNewLineByItsWeight) {
    // A sketch from x = 40 to 160 at y = 106 over a line at y = 100 from 20 to 280: inside the
    // path the new line lies at the weighted mean, 100 + 6 W / (1 + W) (ch. 7.2.1, "in the
    // middle of the path"; the sketch counts W times), and it keeps the line's extent.
    drawing::Drawing base = drawing_of({segment({20, 100}, {280, 100}, 60)}, 300, 200);
    drawing::Drawing sketch = drawing_of({segment({40, 106}, {160, 106}, 30)}, 300, 200);
    SimplifyOptions o;
    o.eps = 10;
    for (float w : {1.0f, 5.0f}) {
        SimplifyResult r = oversketch(base, sketch, o, w);
        ASSERT_EQ(r.drawing.strokes.size(), 1u) << "W " << w;
        const drawing::Stroke& l = r.drawing.strokes[0];
        const float expected = 100.0f + 6.0f * w / (1.0f + w);
        for (float x : {70.0f, 100.0f, 130.0f}) EXPECT_NEAR(y_at(l, x), expected, 0.5f) << w;
        // Away from the sketch the line is the old one.
        EXPECT_NEAR(y_at(l, 240.0f), 100.0f, 1e-3f);
        const auto [lo, hi] = x_extent(l);
        EXPECT_NEAR(lo, 20.0f, 0.5f);
        EXPECT_NEAR(hi, 280.0f, 0.5f);
    }
    // Plain simplification weighs both lines alike: the middle, 103.
    drawing::Drawing both = base;
    both.strokes.push_back(sketch.strokes[0]);
    both.strokes[1].id = 1;
    SimplifyResult r = simplify(both, o);
    ASSERT_EQ(r.drawing.strokes.size(), 1u);
    EXPECT_NEAR(y_at(r.drawing.strokes[0], 100.0f), 103.0f, 0.5f);
    // A longer sketch over a shorter line: the new line covers both, blended where both are.
    drawing::Drawing shorter = drawing_of({segment({100, 100}, {200, 100}, 30)}, 300, 200);
    drawing::Drawing longer = drawing_of({segment({20, 106}, {280, 106}, 60)}, 300, 200);
    SimplifyResult c = oversketch(shorter, longer, o, 2.0f);
    ASSERT_EQ(c.drawing.strokes.size(), 1u);
    const auto [lo, hi] = x_extent(c.drawing.strokes[0]);
    EXPECT_NEAR(lo, 20.0f, 0.5f);
    EXPECT_NEAR(hi, 280.0f, 0.5f);
    EXPECT_NEAR(y_at(c.drawing.strokes[0], 150.0f), 100.0f + 6.0f * 2.0f / 3.0f, 0.5f);
    EXPECT_NEAR(y_at(c.drawing.strokes[0], 40.0f), 106.0f, 1e-3f);
}

TEST(Simplify, LevelsOfDetailKeepTheUsersListsAndPriorities) {
    // Lines A, B, A, 4 apart, A and B in two user lists: at ε = 10 the two A lines merge and B
    // stays apart. As a series (ε = 2, then 10), level 2 starts from level 1's lines and must
    // keep their lists: the same 2 lines.
    drawing::Drawing d =
        drawing_of({segment({20, 100}, {280, 100}, 60), segment({20, 104}, {280, 104}, 60),
                    segment({60, 108}, {200, 108}, 30)},
                   300, 200);
    SimplifyOptions o;
    o.eps = 10;
    o.category_by = CategoryBy::List;
    o.category_list = {{0, "A"}, {1, "B"}, {2, "A"}};
    ASSERT_EQ(simplify(d, o).drawing.strokes.size(), 2u);
    std::vector<SimplifyResult> levels = simplify_levels(d, {2.0f, 10.0f}, o);
    ASSERT_EQ(levels.size(), 2u);
    EXPECT_EQ(levels[0].drawing.strokes.size(), 3u);
    ASSERT_EQ(levels[1].drawing.strokes.size(), 2u);
    // Every output line of every level is in the list of its input strokes.
    for (const SimplifyResult& r : levels) {
        std::map<std::string, int> per_list;
        for (const auto& s : r.drawing.strokes) {
            auto it = r.category_list.find(s.id);
            ASSERT_NE(it, r.category_list.end()) << "line " << s.id;
            ++per_list[it->second];
        }
        EXPECT_EQ(per_list["B"], 1);
    }
    // Priorities steer the longest strategy at every level: the short A line, marked, is the
    // one kept (140 long), not the long one (260).
    o.strategy = Strategy::Longest;
    o.significance = Significance::Priority;
    o.priority = {{2, 10.0f}};
    levels = simplify_levels(d, {2.0f, 10.0f}, o);
    ASSERT_EQ(levels[1].drawing.strokes.size(), 2u);
    std::vector<float> lengths;
    for (const auto& s : levels[1].drawing.strokes) lengths.push_back(s.arc_length());
    std::sort(lengths.begin(), lengths.end());
    EXPECT_NEAR(lengths[0], 140.0f, 2.0f);  // A: the marked line
    EXPECT_NEAR(lengths[1], 260.0f, 2.0f);  // B
    EXPECT_THROW(simplify_levels(d, {10.0f, 2.0f}, o), InputError);
}

// The studio's preview (coarsen): the previous result simplified again is the next level of a
// level-of-detail series, its clusters given in the input's strokes.
TEST(Simplify, CoarsenIsTheNextLevelOfDetailInTheInputsStrokes) {
    // Twelve bundles of three over-drawn strokes, 5 apart, and lone strokes between.
    Rng rng(11);
    std::vector<drawing::Stroke> strokes;
    for (int b = 0; b < 12; ++b) {
        const vec2 at(40.0f + 60.0f * static_cast<float>(b % 4), 40.0f + 70.0f * (b / 4));
        const float a = static_cast<float>(rng.uniform(0.0, kPi));
        const vec2 dir(std::cos(a), std::sin(a)), nrm(-dir.y, dir.x);
        for (int k = 0; k < 3; ++k) {
            const vec2 off = static_cast<float>(rng.uniform(-1.5, 1.5)) * nrm;
            strokes.push_back(segment(at - 20.0f * dir + off, at + 20.0f * dir + off, 20));
        }
        if (b % 3 == 0) strokes.push_back(segment(at + 5.0f * nrm, at + 5.0f * nrm + 15.0f * dir));
    }
    const drawing::Drawing d = drawing_of(strokes, 300, 260);
    SimplifyOptions o;
    o.eps = 3.0f;
    const SimplifyResult prev = simplify(d, o);
    o.eps = 7.0f;
    const SimplifyResult c = coarsen(d, prev, o);
    const std::vector<SimplifyResult> levels = simplify_levels(d, {3.0f, 7.0f}, o);
    ASSERT_EQ(c.drawing.strokes.size(), levels[1].drawing.strokes.size());
    EXPECT_LT(c.drawing.strokes.size(), prev.drawing.strokes.size()) << "nothing merged at 7";
    for (std::size_t i = 0; i < c.drawing.strokes.size(); ++i)
        EXPECT_EQ(positions(c.drawing.strokes[i]), positions(levels[1].drawing.strokes[i])) << i;
    ASSERT_EQ(c.stroke_cluster.size(), d.strokes.size());
    std::vector<int> covered(d.strokes.size(), 0);
    for (std::size_t k = 0; k < c.cluster_strokes.size(); ++k) {
        EXPECT_TRUE(std::is_sorted(c.cluster_strokes[k].begin(), c.cluster_strokes[k].end()));
        for (int s : c.cluster_strokes[k]) ++covered[static_cast<std::size_t>(s)];
    }
    for (std::size_t s = 0; s < d.strokes.size(); ++s) {
        // Through the previous level: the input stroke's line, then that line's cluster.
        const int line = prev.stroke_cluster[s];
        ASSERT_GE(line, 0);
        EXPECT_EQ(c.stroke_cluster[s], levels[1].stroke_cluster[static_cast<std::size_t>(line)]);
        const auto& members = c.cluster_strokes[static_cast<std::size_t>(c.stroke_cluster[s])];
        EXPECT_TRUE(std::binary_search(members.begin(), members.end(), static_cast<int>(s)));
        EXPECT_GE(covered[s], 1) << "stroke " << s << " in no cluster";
    }
    // A previous result of another drawing is refused.
    drawing::Drawing other = d;
    other.strokes.pop_back();
    EXPECT_THROW(coarsen(other, prev, o), InputError);
}

TEST(Simplify, HatchingFartherThanEpsilonStaysApart) {
    std::vector<drawing::Stroke> close, apart;
    for (int i = 0; i < 8; ++i) {
        apart.push_back(segment({50, 50 + 15.0f * i}, {350, 50 + 15.0f * i}));
        close.push_back(segment({50, 50 + 3.0f * i}, {350, 50 + 3.0f * i}));
    }
    SimplifyOptions o;
    o.eps = 10;
    EXPECT_EQ(simplify(drawing_of(apart), o).drawing.strokes.size(), 8u);  // spacing 1.5 ε
    EXPECT_LT(simplify(drawing_of(close), o).drawing.strokes.size(), 8u);  // spacing 0.3 ε
}

TEST(Simplify, DifferentColoursDoNotMergeWithTheColourAttribute) {
    const glm::vec4 red(1, 0, 0, 1), blue(0, 0, 1, 1);
    drawing::Drawing d = drawing_of(
        {segment({50, 100}, {350, 100}, 40, red), segment({50, 103}, {350, 103}, 40, blue)});
    SimplifyOptions o;
    o.eps = 10;
    EXPECT_EQ(simplify(d, o).drawing.strokes.size(), 2u);
    o.attribute = Attribute::None;
    EXPECT_EQ(simplify(d, o).drawing.strokes.size(), 1u);
    // A plugged attribute distance: here, lines whose widths differ at all never merge.
    o.attribute = Attribute::Custom;
    o.custom = [](const glm::vec3&, float wa, const glm::vec3&, float wb) {
        return wa == wb ? 0.0f : 1.0f;
    };
    drawing::Drawing w =
        drawing_of({segment({50, 100}, {350, 100}), segment({50, 103}, {350, 103})});
    EXPECT_EQ(simplify(w, o).drawing.strokes.size(), 1u);
    for (auto& q : w.strokes[1].samples) q.width = 3.0f;
    EXPECT_EQ(simplify(w, o).drawing.strokes.size(), 2u);
    // Similar colours still merge.
    drawing::Drawing e = drawing_of({segment({50, 100}, {350, 100}, 40, red),
                                     segment({50, 103}, {350, 103}, 40, {0.9f, 0.05f, 0, 1})});
    o.attribute = Attribute::Color;
    EXPECT_EQ(simplify(e, o).drawing.strokes.size(), 1u);
}

TEST(Simplify, ClosedCurves) {
    auto arc = [](float t0, float t1, float r) {
        std::vector<vec2> p;
        for (int i = 0; i <= 80; ++i) {
            float t = t0 + (t1 - t0) * i / 80.0f;
            p.push_back(vec2(200, 150) + r * vec2(std::cos(t), std::sin(t)));
        }
        return line_stroke(p);
    };
    SimplifyOptions o;
    o.eps = 8;
    // Two arcs that overlap at both ends (Fig. 7.4c): one closed line.
    SimplifyResult r = simplify(drawing_of({arc(0.0f, 3.6f, 100), arc(3.3f, 6.6f, 102)}), o);
    ASSERT_EQ(r.drawing.strokes.size(), 1u);
    EXPECT_TRUE(r.drawing.strokes[0].closed);
    // A stroke whose ends meet is closed; an arc on it merges into it.
    SimplifyResult c = simplify(drawing_of({arc(0.0f, 2 * kPi, 100), arc(1.0f, 2.0f, 103)}), o);
    ASSERT_EQ(c.drawing.strokes.size(), 1u);
    EXPECT_TRUE(c.drawing.strokes[0].closed);
}

TEST(Simplify, CategoriesSeparateAndTakeTheirOwnScale) {
    drawing::Stroke a = segment({50, 100}, {350, 100}), b = segment({50, 104}, {350, 104});
    a.nature = drawing::Nature::Silhouette, b.nature = drawing::Nature::Suggestive;
    SimplifyOptions o;
    o.eps = 10;
    o.attribute = Attribute::None;
    EXPECT_EQ(simplify(drawing_of({a, b}), o).drawing.strokes.size(), 1u);
    o.category_by = CategoryBy::Nature;
    EXPECT_EQ(simplify(drawing_of({a, b}), o).drawing.strokes.size(), 2u);
    // A category's own ε: two silhouettes 14 apart merge only at its larger scale.
    drawing::Stroke c = segment({50, 114}, {350, 114});
    c.nature = drawing::Nature::Silhouette;
    EXPECT_EQ(simplify(drawing_of({a, c}), o).drawing.strokes.size(), 2u);
    o.eps_for["silhouette"] = 20;
    EXPECT_EQ(simplify(drawing_of({a, c}), o).drawing.strokes.size(), 1u);
}

TEST(Simplify, UserListsAndPriorities) {
    // Two overlapping strokes: a long one (id 0) and a short one (id 1).
    drawing::Drawing d =
        drawing_of({segment({50, 100}, {350, 100}, 60), segment({100, 103}, {300, 103}, 40)});
    SimplifyOptions o;
    o.eps = 10;
    o.category_by = CategoryBy::List;
    o.category_list = {{0, "outline"}, {1, "detail"}};
    EXPECT_EQ(simplify(d, o).drawing.strokes.size(), 2u);
    o.category_list = {{0, "outline"}, {1, "outline"}};
    EXPECT_EQ(simplify(d, o).drawing.strokes.size(), 1u);
    // The most significant line: by length the long one, by priority the one the user marks.
    o.strategy = Strategy::Longest;
    o.significance = Significance::Length;
    EXPECT_NEAR(simplify(d, o).drawing.strokes[0].arc_length(), 300.0f, 2.0f);
    o.significance = Significance::Priority;
    o.priority = {{1, 5.0f}};
    EXPECT_NEAR(simplify(d, o).drawing.strokes[0].arc_length(), 200.0f, 2.0f);
}

TEST(Simplify, OversketchMergesOnlyThroughTheNewStroke) {
    // Two base lines close together stay apart (no edges inside a set) while the new stroke is
    // elsewhere; a new stroke over them gathers them, and is weighted higher.
    drawing::Drawing base =
        drawing_of({segment({50, 100}, {350, 100}), segment({50, 104}, {350, 104})});
    SimplifyOptions o;
    o.eps = 10;
    SimplifyResult apart = oversketch(base, drawing_of({segment({60, 200}, {340, 200})}), o);
    EXPECT_EQ(apart.drawing.strokes.size(), 3u);
    SimplifyResult over = oversketch(base, drawing_of({segment({50, 108}, {350, 108})}), o, 4.0f);
    ASSERT_EQ(over.drawing.strokes.size(), 1u);
    // The heavier new stroke pulls the average toward itself: above the base lines' mean.
    float y = 0;
    for (const auto& q : over.drawing.strokes[0].samples) y += q.position.y;
    y /= float(over.drawing.strokes[0].samples.size());
    EXPECT_GT(y, 104.0f);
}

TEST(Simplify, AgreesWithTheArtistsClustersOnRealSketches) {
    // Chance agreement is ARI 0; every stroke alone or all strokes together score 0 too.
    DEPICT_REQUIRE_SKETCHES(sketches);
    for (const char* name : {"Bunny04", "house", "Flower03"}) {
        drawing::Drawing d =
            drawing::read_scap(sketches / (std::string(name) + "_SA_cluster.scap"));
        double best = -1;
        for (float eps : {4.0f, 8.0f, 12.0f, 16.0f}) {
            SimplifyOptions o;
            o.eps = eps;
            best = std::max(best, adjusted_rand_index(simplify(d, o).stroke_cluster, truth_of(d)));
        }
        EXPECT_GT(best, 0.4) << name;
    }
}

// The arc length of a stroke (round the loop when closed).
float length_of(const drawing::Stroke& s) {
    float l = 0.0f;
    for (std::size_t i = 1; i < s.samples.size(); ++i)
        l += glm::distance(s.samples[i - 1].position, s.samples[i].position);
    if (s.closed && s.samples.size() > 1)
        l += glm::distance(s.samples.back().position, s.samples.front().position);
    return l;
}

// The largest turn of a line between its chords of ε before and after any point (the line
// resampled every ε / 4 of arc; cyclic on closed lines), in degrees.
float largest_turn(const drawing::Stroke& s, float eps) {
    std::vector<vec2> p = positions(s);
    if (s.closed && !p.empty()) p.push_back(p.front());
    const std::vector<vec2> q = geom::resample(p, eps / 4);
    const long n = static_cast<long>(q.size());
    float worst = 0.0f;
    for (long i = 0; i < n; ++i) {
        if (!s.closed && (i < 4 || i + 4 >= n)) continue;
        const vec2 a = q[static_cast<std::size_t>((i - 4 + n) % n)],
                   b = q[static_cast<std::size_t>((i + 4) % n)];
        const vec2 u = q[static_cast<std::size_t>(i)] - a, v = b - q[static_cast<std::size_t>(i)];
        if (glm::length(u) <= 0.0f || glm::length(v) <= 0.0f) continue;
        worst = std::max(worst, std::acos(std::clamp(glm::dot(glm::normalize(u), glm::normalize(v)),
                                                     -1.0f, 1.0f)) *
                                    180.0f / kPi);
    }
    return worst;
}

TEST(Simplify, FittedLinesTurnBoundedlyOnRealSketches) {
    // Corners sharper than the corner angle (85°) are cut before clustering and the new lines
    // average their members, so no new line turns by much more than it between chords of ε:
    // at most 105° (the margin: the cut measures chords of 1.2 ε). Lines whose points are all
    // within 2 ε of each other are dots at the scale and not measured (a loop that small is
    // a circle of radius under ε, which turns more than that between chords of ε), nor loops
    // shorter than 6 ε, too short for the corner test (4 chords of 1.2 ε and their gaps).
    DEPICT_REQUIRE_SKETCHES(sketches);
    int measured = 0;
    for (const auto& e : fs::directory_iterator(sketches)) {
        if (e.path().extension() != ".scap") continue;
        const drawing::Drawing d = drawing::read_scap(e.path());
        for (float eps : {4.0f, 8.0f, 12.0f}) {
            SimplifyOptions o;
            o.eps = eps;
            const SimplifyResult r = simplify(d, o);
            for (const auto& s : r.drawing.strokes) {
                // Its diameter (the box's diagonal bounds it: ≥ diagonal / √2).
                const drawing::Bounds2 b = s.bounds();
                float diameter = glm::distance(b.min, b.max) / std::sqrt(2.0f);
                if (diameter < 2 * eps)
                    for (const auto& x : s.samples)
                        for (const auto& y : s.samples)
                            diameter = std::max(diameter, glm::distance(x.position, y.position));
                if (diameter < 2 * eps) continue;
                if (s.closed && length_of(s) < 6 * eps) continue;
                ++measured;
                ASSERT_LE(largest_turn(s, eps), 105.0f) << e.path().filename() << " at ε = " << eps;
            }
        }
    }
    EXPECT_GT(measured, 1000);
}

TEST(AutoScale, IsTheSpacingOfNearParallelStrokes) {
    // Three parallel lines 4 apart, a crossing one (never parallel to them) and an oblique one
    // far off: every paired sample's nearest parallel neighbour is 4 away, the spacing.
    drawing::Drawing d =
        drawing_of({segment({20, 100}, {380, 100}, 90), segment({20, 104}, {380, 104}, 90),
                    segment({20, 108}, {380, 108}, 90), segment({200, 20}, {200, 96}, 40),
                    segment({20, 250}, {120, 290}, 40)});
    const AutoScale a = auto_scale(d);
    EXPECT_NEAR(a.spacing, 4.0f, 0.01f);
    EXPECT_NEAR(a.diameter, std::hypot(360.0f, 150.0f), 1e-3f);  // (380, 100) to (20, 250)
    // The median stroke: the lengths are 360, 360, 360, 76 and √(100² + 40²).
    EXPECT_NEAR(a.stroke_length, 360.0f, 1e-3f);
    const float stroke_weight = 1.0f - kAutoScaleSizeWeight - kAutoScaleSpacingWeight;
    EXPECT_NEAR(a.epsilon,
                kAutoScaleFactor * std::pow(a.diameter, kAutoScaleSizeWeight) *
                    std::pow(4.0f, kAutoScaleSpacingWeight) * std::pow(360.0f, stroke_weight),
                0.01f);
    EXPECT_GT(a.paired, a.samples / 2);
    EXPECT_LT(a.paired, a.samples);  // the crossing and the far lines have no parallel neighbour
    // Similarity: turned, moved and scaled ×2, ε ×2.
    drawing::Drawing m = d;
    const float c = std::cos(0.7f), s = std::sin(0.7f);
    for (auto& st : m.strokes)
        for (auto& q : st.samples)
            q.position = 2.0f * vec2(c * q.position.x - s * q.position.y,
                                     s * q.position.x + c * q.position.y) +
                         vec2(500, -30);
    EXPECT_NEAR(auto_scale(m).epsilon / a.epsilon, 2.0f, 0.02f);
    // One stroke alone has no neighbour: its spacing is the sampling step, a thousandth of
    // its extent (500), and its length the stroke's.
    const AutoScale one = auto_scale(drawing_of({segment({0, 0}, {300, 400})}));
    EXPECT_EQ(one.paired, 0u);
    EXPECT_NEAR(one.spacing, 0.5f, 1e-4f);
    EXPECT_NEAR(one.stroke_length, 500.0f, 1e-3f);
    EXPECT_NEAR(one.epsilon,
                kAutoScaleFactor * std::pow(500.0f, 1.0f - kAutoScaleSpacingWeight) *
                    std::pow(0.5f, kAutoScaleSpacingWeight),
                1e-3f);
    // Nothing to measure: an error, not a guess.
    EXPECT_THROW(auto_scale(drawing_of({})), InputError);
    EXPECT_THROW(auto_scale(drawing_of({line_stroke({{5, 5}, {5, 5}})})), InputError);
}

TEST(AutoScale, IsSimilarityInvariantOnRealSketches) {
    DEPICT_REQUIRE_SKETCHES(sketches);
    for (const char* name : {"house", "Bunny04", "LbkSmart03"}) {
        drawing::Drawing d =
            drawing::read_scap(sketches / (std::string(name) + "_SA_cluster.scap"));
        const float e = auto_scale(d).epsilon;
        for (auto& st : d.strokes)
            for (auto& q : st.samples) q.position = 2.0f * q.position + vec2(13, 7);
        EXPECT_NEAR(auto_scale(d).epsilon / e, 2.0f, 0.04f) << name;
    }
}

TEST(AutoScale, AgreesWithTheArtistsBetterThanAFixedScale) {
    // On the real sketches, the automatic ε against a fixed ε of 8 (what a user would guess
    // without it: the scale of the docs' examples) and against each drawing's best ε of a grid:
    // the median agreement is higher than at 8 and reaches the 0.65 issue 21 asked for, and
    // three drawings in four are within 0.1 of their best.
    DEPICT_REQUIRE_SKETCHES(sketches);
    std::vector<double> at_auto, at_8;
    int near_best = 0, drawings = 0;
    for (const auto& e : fs::directory_iterator(sketches)) {
        if (e.path().extension() != ".scap") continue;
        const drawing::Drawing d = drawing::read_scap(e.path());
        const std::vector<int> truth = truth_of(d);
        auto ari = [&](float eps) {
            SimplifyOptions o;
            o.eps = eps;
            return adjusted_rand_index(simplify(d, o).stroke_cluster, truth);
        };
        const double a = ari(auto_scale(d).epsilon);
        double best = a;
        for (float eps : {4.0f, 6.0f, 8.0f, 10.0f, 12.0f, 16.0f, 20.0f}) {
            const double v = ari(eps);
            best = std::max(best, v);
            if (eps == 8.0f) at_8.push_back(v);
        }
        at_auto.push_back(a);
        near_best += a >= best - 0.1;
        ++drawings;
    }
    ASSERT_GT(drawings, 20);
    auto median = [](std::vector<double> v) {
        std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
        return v[v.size() / 2];
    };
    EXPECT_GT(median(at_auto), median(at_8) + 0.05);
    EXPECT_GE(median(at_auto), 0.65);
    EXPECT_GE(near_best, drawings * 3 / 4) << near_best << " of " << drawings;
}

TEST(Simplify, BadAndDegenerateInputs) {
    SimplifyOptions o;
    o.eps = 10;
    EXPECT_THROW(simplify(drawing_of({}), o), InputError);
    drawing::Drawing ok = drawing_of({segment({0, 0}, {100, 0})});
    o.eps = 0;
    EXPECT_THROW(simplify(ok, o), InputError);
    o.eps = -3;
    EXPECT_THROW(simplify(ok, o), InputError);
    o.eps = NAN;
    EXPECT_THROW(simplify(ok, o), InputError);
    o.eps = 1000;  // larger than the drawing
    EXPECT_THROW(simplify(ok, o), InputError);
    // One-point, duplicate-point and zero-length strokes are handled, never a crash.
    o.eps = 10;
    drawing::Drawing odd =
        drawing_of({line_stroke({{50, 50}}), line_stroke({{60, 60}, {60, 60}, {60, 60}}),
                    segment({0, 55}, {200, 55}), line_stroke({{10, 10}, {10, 10}, {90, 10}})});
    SimplifyResult r = simplify(odd, o);
    EXPECT_GE(r.drawing.strokes.size(), 1u);
    EXPECT_LE(r.drawing.strokes.size(), 4u);
    for (int c : r.stroke_cluster) EXPECT_GE(c, 0);
}

}  // namespace
}  // namespace depict::simplify
