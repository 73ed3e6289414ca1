// Stroke-pattern analysis and synthesis on patterns made here: clustering by proximity and
// continuation, element counts following the area ratio, smooth gradients kept along a path
// (Fig. 8.6c), alternating colours (8.6f), two kinds of hatching (8.7d), stipples, statistics
// under stated bounds, determinism, variation, bad inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "depict/color/spaces.h"
#include "depict/core/error.h"
#include "depict/core/rng.h"
#include "depict/drawing/svg.h"
#include "depict/synth/statistics.h"
#include "depict/synth/synthesis.h"

namespace depict::synth {
namespace {

drawing::Stroke segment(glm::dvec2 a, glm::dvec2 b, const char* hex = "#000000",
                        float width = 1.0f) {
    drawing::Stroke s;
    const glm::vec4 c(glm::vec3(color::srgb_to_linear(color::parse_hex(hex))), 1.0f);
    for (int i = 0; i <= 8; ++i)
        s.samples.push_back({glm::vec2(a + (b - a) * (i / 8.0)), width, 0.0f, c});
    return s;
}

drawing::Stroke hatch(glm::dvec2 c, double angle, double len, const char* hex = "#000000") {
    const glm::dvec2 u(std::cos(angle), std::sin(angle));
    return segment(c - 0.5 * len * u, c + 0.5 * len * u, hex);
}

// A 2D hatching pattern on a jittered hexagonal lattice: `n`×`n` elements `step` apart; with
// two kinds (or colours), rows alternate.
drawing::Drawing hatching2d(int n, double step, std::uint64_t seed, bool two_kinds = false,
                            bool two_colours = false) {
    Rng rng(seed);
    drawing::Drawing d;
    d.width = d.height = static_cast<float>(n * step);
    const double row = step * std::sqrt(3.0) / 2;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const glm::dvec2 c((x + 0.5 + 0.5 * (y % 2)) * step + rng.uniform(-1, 1),
                               (y + 0.5) * row + rng.uniform(-1, 1));
            const bool odd = y % 2 == 1;
            const double a = two_kinds && odd ? M_PI / 2 + rng.uniform(-0.05, 0.05)
                                              : 0.8 + rng.uniform(-0.1, 0.1);
            d.strokes.push_back(
                hatch(c, a, 0.6 * step, two_colours && odd ? "#2040c0" : "#c03020"));
        }
    return d;
}

// 1D: `n` hatches along x whose angle turns from 60° to 120°.
drawing::Drawing gradient1d(int n) {
    drawing::Drawing d;
    d.width = static_cast<float>(n * 12 + 20);
    d.height = 60;
    for (int i = 0; i < n; ++i)
        d.strokes.push_back(
            hatch({10 + i * 12.0, 30}, (60.0 + 60.0 * i / (n - 1)) * M_PI / 180.0, 20));
    return d;
}

TEST(SynthAnalysis, ClustersByProximityAndContinuation) {
    drawing::Drawing d;
    d.strokes.push_back(segment({0, 0}, {10, 0}));
    d.strokes.push_back(segment({12, 0.3}, {22, 0.3}));  // continues the first (gap 2 < ε)
    d.strokes.push_back(segment({0, 20}, {10, 20}));
    d.strokes.push_back(segment({0, 22}, {10, 22}));  // parallel, 2 apart: proximity
    d.strokes.push_back(segment({40, 0}, {50, 0}));   // far away
    AnalysisOptions o;
    o.scale = 3;
    const auto e = cluster_elements(d, o);
    ASSERT_EQ(e.size(), 3u);
    EXPECT_EQ(e[0].strokes, (std::vector<int>{0, 1}));
    EXPECT_EQ(e[1].strokes, (std::vector<int>{2, 3}));
    EXPECT_EQ(e[2].strokes, (std::vector<int>{4}));
    EXPECT_NEAR(e[0].box.length(), 22.0, 0.5);
    o.scale = 1.5;  // now the gap and the spacing are too wide
    EXPECT_EQ(cluster_elements(d, o).size(), 5u);
}

TEST(SynthAnalysis, LatticeNeighbourhoodsAndShifts) {
    drawing::Drawing d;
    for (int y = 0; y < 6; ++y)
        for (int x = 0; x < 6; ++x)  // a hexagonal lattice: rows offset by half a step
            d.strokes.push_back(
                hatch({x * 20.0 + (y % 2) * 10.0, y * 20.0 * std::sqrt(3.0) / 2}, 0.3, 8));
    AnalysisOptions o;
    o.scale = 2;
    const Analysis a = analyze(d, o);
    ASSERT_EQ(a.elements.size(), 36u);
    for (std::size_t i = 0; i < a.elements.size(); ++i) {
        const glm::dvec2 c = a.elements[i].box.centre;
        const bool interior = c.x > 15 && c.x < 95 && c.y > 10 && c.y < 75;
        if (interior) {
            EXPECT_EQ(a.neighbours[i].size(), 6u);
            EXPECT_LT(glm::length(a.shift[i]), 1e-6);  // a lattice point is its neighbours' centre
        }
    }
    EXPECT_NEAR(a.mean_length, 8.0, 1e-4);  // samples are floats
}

TEST(Synth, CountsFollowTheAreaRatioAndStatisticsStayClose) {
    const drawing::Drawing ref = hatching2d(8, 16, 3);
    AnalysisOptions ao;
    ao.scale = 3;
    const Analysis a = analyze(ref, ao);
    ASSERT_EQ(a.elements.size(), 64u);
    Target t;
    t.region = geom::Region::rectangle(0, 0, 400, 300);
    const Synthesis s = synthesize(a, t, SynthesisOptions{});
    const double want = 64.0 * 400 * 300 / a.area;
    EXPECT_NEAR(static_cast<double>(s.seeds.size()), want, 1.0);
    const auto rep = compare_statistics(reference_statistics(a), result_statistics(a, s), 2);
    const auto& d = rep["distances"];
    EXPECT_NEAR(d["density_ratio"].get<double>(), 1.0, 0.02);
    EXPECT_NEAR(d["nearest_mean_ratio"].get<double>(), 1.0, 0.15);
    EXPECT_LT(d["ks_angle"].get<double>(), 0.25);
    EXPECT_LT(d["ks_length"].get<double>(), 0.25);
    for (const auto& st : s.drawing.strokes)
        for (const auto& p : st.samples) {
            EXPECT_GT(p.position.x, -20.0f);
            EXPECT_LT(p.position.x, 420.0f);
        }
}

TEST(Synth, SmoothGradientIsKeptAlongThePath) {
    const Analysis a = analyze(gradient1d(30), {3.0, Fit::Skeleton, 1});
    Target t;
    t.dimension = 1;
    t.path = {{0, 100}, {a.area, 100}};  // as long as the reference chain
    SynthesisOptions o;
    o.rings = 3;
    const Synthesis s = synthesize(a, t, o);
    ASSERT_EQ(s.seeds.size(), 30u);
    const auto ref = reference_statistics(a), out = result_statistics(a, s);
    EXPECT_GT(ref.trend_angle, 0.95);
    EXPECT_GT(out.trend_angle, 0.8) << "the orientation keeps turning the same way";
}

// 1D: `n` hatches square to their chain, 12 apart along it, swinging ±2 across it in turn —
// along a straight line, or along a semicircle of the same length.
drawing::Drawing square_hatches(int n, bool semicircle) {
    drawing::Drawing d;
    d.width = d.height = 300;
    const double step = 12, radius = step * (n - 1) / M_PI;
    for (int i = 0; i < n; ++i) {
        const double swing = i % 2 ? 2.0 : -2.0;
        if (semicircle) {  // from the left over the top, the hatches radial
            const double t = M_PI - M_PI * i / (n - 1);
            const glm::dvec2 radial(std::cos(t), std::sin(t));
            d.strokes.push_back(hatch(glm::dvec2(150, 100) + (radius + swing) * radial, t, 10));
        } else {
            d.strokes.push_back(hatch({40 + i * step, 150 + swing}, M_PI / 2, 10));
        }
    }
    return d;
}

TEST(Synth, ACurvedOneDimensionalReferenceKeepsItsNeighbourOffsets) {
    // Ch. 8: 1D neighbourhoods follow the reference's own chain. Hatches square to a semicircle,
    // swinging across it, synthesised along a straight path (oriented, full variation) give the
    // same result as the same hatches drawn along a straight line: elements square to the path,
    // and each element's offset across the path the same within half a unit (the semicircle's
    // bend is not taken for a swing). Seen in one global frame instead, the semicircle's hatches
    // would be copied at every angle and its bend would push them all to one side.
    const int n = 17;
    const Analysis line = analyze(square_hatches(n, false), {3.0, Fit::Skeleton, 1});
    const Analysis curve = analyze(square_hatches(n, true), {3.0, Fit::Skeleton, 1});
    ASSERT_EQ(line.elements.size(), static_cast<std::size_t>(n));
    ASSERT_EQ(curve.elements.size(), static_cast<std::size_t>(n));
    // The chain follows the curve: consecutive elements along it are neighbours in the drawing.
    for (std::size_t k = 0; k + 1 < curve.chain.size(); ++k)
        EXPECT_EQ(std::abs(curve.chain[k] - curve.chain[k + 1]), 1);
    // A loop too: 24 hatches round a circle, chained round it (sorted along one axis, the two
    // halves would interleave).
    drawing::Drawing loop;
    for (int i = 0; i < 24; ++i) {
        const double t = 2 * M_PI * i / 24;
        loop.strokes.push_back(
            hatch(glm::dvec2(100, 100) + 50.0 * glm::dvec2(std::cos(t), std::sin(t)), t, 6));
    }
    const Analysis round = analyze(loop, {2.0, Fit::Skeleton, 1});
    ASSERT_EQ(round.chain.size(), 24u);
    for (std::size_t k = 0; k + 1 < round.chain.size(); ++k) {
        const int step = std::abs(round.chain[k] - round.chain[k + 1]);
        EXPECT_TRUE(step == 1 || step == 23) << k;
    }
    Target t;
    t.dimension = 1;
    t.path = {{0, 100}, {line.area, 100}};
    SynthesisOptions o;
    o.orient = true;
    o.variation = 1.0;
    o.seed = 7;
    const Synthesis a = synthesize(line, t, o), b = synthesize(curve, t, o);
    ASSERT_EQ(a.seeds.size(), b.seeds.size());
    ASSERT_GT(a.seeds.size(), 12u);
    double worst_offset = 0, worst_angle = 0, swing = 0;
    for (std::size_t i = 0; i < a.boxes.size(); ++i) {
        const double ya = a.boxes[i].centre.y - 100, yb = b.boxes[i].centre.y - 100;
        worst_offset = std::max(worst_offset, std::abs(ya - yb));
        swing = std::max(swing, std::abs(ya));
        for (const Synthesis* s : {&a, &b}) {
            const glm::dvec2 u = s->boxes[i].axis;
            worst_angle = std::max(worst_angle, std::abs(std::abs(u.y) - 1.0));  // square: |y| = 1
        }
    }
    EXPECT_GT(swing, 0.5) << "variation moves elements across the path";
    EXPECT_LT(worst_offset, 0.5);
    EXPECT_LT(worst_angle, 1.0 - std::cos(glm::radians(5.0)));
}

TEST(Synth, AlternatingColoursAlternate) {
    drawing::Drawing d;
    for (int i = 0; i < 20; ++i)
        d.strokes.push_back(
            hatch({10 + i * 10.0, 20}, M_PI / 2, 14, i % 2 ? "#2040c0" : "#c03020"));
    const Analysis a = analyze(d, {2.0, Fit::Skeleton, 1});
    Target t;
    t.dimension = 1;
    t.path = {{0, 0}, {400, 50}};
    const Synthesis s = synthesize(a, t, SynthesisOptions{});
    const auto out = result_statistics(a, s);
    EXPECT_GT(static_cast<double>(s.seeds.size()), 35.0);
    EXPECT_GT(out.alternation, 0.9);
}

TEST(Synth, TwoKindsOfHatchingKeepAlternating) {
    const Analysis a = analyze(hatching2d(8, 16, 5, true), {3.0, Fit::Skeleton, 2});
    Target t;
    t.region = geom::Region::rectangle(0, 0, 240, 240);
    SynthesisOptions o;
    o.rings = 2;
    const Synthesis s = synthesize(a, t, o);
    double links = 0, crossed = 0, vertical = 0;
    for (std::size_t i = 0; i < s.neighbours.size(); ++i) {
        if (std::abs(s.boxes[i].angle() - M_PI / 2) < 0.3) vertical += 1;
        for (int j : s.neighbours[i]) {
            if (static_cast<std::size_t>(j) < i) continue;
            links += 1;
            if (geom::axis_angle(s.boxes[i], s.boxes[static_cast<std::size_t>(j)]) > M_PI / 4)
                crossed += 1;
        }
    }
    // Both kinds, in about the reference's proportion (half each), and side by side: the
    // target's lattice has its own grain, so the reference's rows become patches, but never one
    // kind alone (crossed links would be 0).
    const double share = vertical / static_cast<double>(s.boxes.size());
    EXPECT_GT(share, 0.3);
    EXPECT_LT(share, 0.7);
    EXPECT_GT(crossed / links, 0.15);
}

TEST(Synth, MultiDirectionalBarsKeepTheirSpreadOfAngles) {
    // Bars in every direction (Fig. 8.7a): the result's angles follow the reference's.
    Rng rng(21);
    drawing::Drawing d;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            d.strokes.push_back(hatch({(x + 0.5 + 0.5 * (y % 2)) * 18, (y + 0.5) * 15.6},
                                      rng.uniform(0, M_PI), rng.uniform(8, 12)));
    const Analysis a = analyze(d, {2.0, Fit::Skeleton, 2});
    ASSERT_EQ(a.elements.size(), 64u);
    Target t;
    t.region = geom::Region::rectangle(0, 0, 300, 300);
    SynthesisOptions o;
    o.rings = 3;
    const Synthesis s = synthesize(a, t, o);
    const auto rep = compare_statistics(reference_statistics(a), result_statistics(a, s), 2);
    EXPECT_LT(rep["distances"]["ks_angle"].get<double>(), 0.25);
    EXPECT_LT(rep["distances"]["ks_length"].get<double>(), 0.25);
}

TEST(Synth, StipplesAndDeterminism) {
    Rng rng(9);
    drawing::Drawing d;
    for (int i = 0; i < 80; ++i) {
        const glm::dvec2 c(rng.uniform(0, 100), rng.uniform(0, 100));
        d.strokes.push_back(segment(c, c + glm::dvec2(0.4, 0.2)));
    }
    const Analysis a = analyze(d, {0.5, Fit::Skeleton, 2});
    Target t;
    t.region = geom::Region::rectangle(0, 0, 150, 150);
    SynthesisOptions o;
    o.seed = 7;
    const auto s1 = drawing::write_svg(synthesize(a, t, o).drawing);
    EXPECT_EQ(s1, drawing::write_svg(synthesize(a, t, o).drawing));
    o.seed = 8;
    EXPECT_NE(s1, drawing::write_svg(synthesize(a, t, o).drawing));
}

TEST(Synth, VariationChangesElementsWithinTheReferenceRange) {
    const Analysis a = analyze(hatching2d(8, 16, 3), {3.0, Fit::Skeleton, 2});
    Target t;
    t.region = geom::Region::rectangle(0, 0, 300, 200);
    SynthesisOptions o;
    const Synthesis plain = synthesize(a, t, o);
    o.variation = 1.0;
    const Synthesis varied = synthesize(a, t, o);
    EXPECT_NE(drawing::write_svg(plain.drawing), drawing::write_svg(varied.drawing));
    const auto rep = compare_statistics(reference_statistics(a), result_statistics(a, varied), 2);
    EXPECT_LT(rep["distances"]["ks_angle"].get<double>(), 0.3);
    EXPECT_NEAR(rep["distances"]["nearest_mean_ratio"].get<double>(), 1.0, 0.2);
}

TEST(Synth, BadInputsAreRejectedOrHandled) {
    drawing::Drawing empty;
    EXPECT_THROW(analyze(empty, {3.0, Fit::Skeleton, 2}), InputError);
    drawing::Drawing one;
    one.strokes.push_back(hatch({5, 5}, 0, 5));
    EXPECT_THROW(analyze(one, {3.0, Fit::Skeleton, 2}), InputError);
    const drawing::Drawing ref = hatching2d(5, 16, 3);
    EXPECT_THROW(analyze(ref, {0.0, Fit::Skeleton, 2}), InputError);
    EXPECT_THROW(analyze(ref, {-1.0, Fit::Skeleton, 2}), InputError);
    const Analysis a = analyze(ref, {3.0, Fit::Skeleton, 2});
    Target tiny;
    tiny.region = geom::Region::rectangle(0, 0, 2, 2);  // smaller than one element's share
    EXPECT_THROW(synthesize(a, tiny, SynthesisOptions{}), InputError);
    Target t;
    t.region = geom::Region::rectangle(0, 0, 100, 100);
    SynthesisOptions o;
    o.rings = 0;
    EXPECT_THROW(synthesize(a, t, o), InputError);
    o.rings = 6;
    EXPECT_THROW(synthesize(a, t, o), InputError);
    o = {};
    o.variation = 1.5;
    EXPECT_THROW(synthesize(a, t, o), InputError);
    Target path;
    path.dimension = 1;
    path.path = {{0, 0}, {100, 0}};
    EXPECT_THROW(synthesize(a, path, SynthesisOptions{}), InputError);  // 2D reference, 1D target
    // A self-intersecting region fills by the even-odd rule: a bow tie is two triangles.
    Target bow;
    bow.region.rings.push_back({{0, 0}, {200, 200}, {200, 0}, {0, 200}});
    const Synthesis s = synthesize(a, bow, SynthesisOptions{});
    for (const auto& p : s.seeds) EXPECT_TRUE(bow.region.contains(p));
}

TEST(SynthStatistics, KolmogorovSmirnovAndSpearman) {
    EXPECT_DOUBLE_EQ(ks_distance({1, 2, 3, 4}, {1, 2, 3, 4}), 0.0);
    EXPECT_DOUBLE_EQ(ks_distance({1, 2}, {3, 4}), 1.0);
    EXPECT_DOUBLE_EQ(ks_distance({1, 2, 3, 4}, {3, 4, 5, 6}), 0.5);
    EXPECT_NEAR(spearman({1, 2, 3, 4, 5}, {2, 4, 6, 8, 10}), 1.0, 1e-12);
    EXPECT_NEAR(spearman({1, 2, 3, 4, 5}, {5, 4, 3, 2, 1}), -1.0, 1e-12);
}

}  // namespace
}  // namespace depict::synth
