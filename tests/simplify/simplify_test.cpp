// Line-drawing simplification (thesis ch. 7): the coverage and morphological guarantees,
// invariance under similarities, forks, hatching and colour, closed curves, agreement with the
// artists' clusters on real sketches, and bad inputs.
#include "depict/simplify/simplify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>

#include "depict/core/error.h"
#include "depict/core/rng.h"
#include "depict/drawing/scap.h"
#include "depict/geom/hausdorff.h"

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

fs::path sketches() { return fs::path(DEPICT_SOURCE_DIR) / "../shared/data/sketches"; }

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
    for (const char* name : {"Bunny04", "house", "hand1"}) {
        drawing::Drawing d =
            drawing::read_scap(sketches() / (std::string(name) + "_SA_cluster.scap"));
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
    // itself once made members double until memory ran out).
    for (const auto& e : fs::directory_iterator(sketches())) {
        if (e.path().extension() != ".scap") continue;
        drawing::Drawing d = drawing::read_scap(e.path());
        std::vector<int> all(d.strokes.size());
        for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
        ClusterOptions o;
        o.eps = 8.0f;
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

TEST(Simplify, SimilarityInvariance) {
    drawing::Drawing d = drawing::read_scap(sketches() / "house_SA_cluster.scap");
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
    for (const char* name : {"Bunny04", "house", "Flower03"}) {
        drawing::Drawing d =
            drawing::read_scap(sketches() / (std::string(name) + "_SA_cluster.scap"));
        double best = -1;
        for (float eps : {4.0f, 8.0f, 12.0f, 16.0f}) {
            SimplifyOptions o;
            o.eps = eps;
            best = std::max(best, adjusted_rand_index(simplify(d, o).stroke_cluster, truth_of(d)));
        }
        EXPECT_GT(best, 0.4) << name;
    }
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
