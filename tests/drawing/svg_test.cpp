// The SVG reader against analytic geometry (circles, arcs, Béziers, composed transforms), its
// style and structure rules, bad inputs, and write → read round trips.
#include "depict/drawing/svg.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "depict/color/spaces.h"
#include "depict/core/error.h"
#include "depict/drawing/scap.h"
#include "depict/drawing/svg_path.h"
#include "helpers.h"

namespace depict::drawing {
namespace {
constexpr double kPi = 3.14159265358979323846;

Drawing svg(const std::string& body, const std::string& root_attrs = "viewBox=\"0 0 100 100\"",
            SvgReadOptions o = {}, SvgReport* report = nullptr) {
    return parse_svg(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" " + root_attrs + ">" + body + "</svg>", "t.svg",
        o, report);
}

double distance_to_polyline(glm::dvec2 q, const Stroke& s) {
    double best = 1e300;
    const std::size_t n = s.samples.size();
    for (std::size_t i = 0; i + 1 < n + (s.closed ? 1 : 0); ++i) {
        glm::dvec2 a(s.samples[i].position), b(s.samples[(i + 1) % n].position);
        glm::dvec2 ab = b - a;
        double t =
            glm::dot(ab, ab) > 0 ? glm::clamp(glm::dot(q - a, ab) / glm::dot(ab, ab), 0.0, 1.0) : 0;
        best = std::min(best, glm::length(q - (a + t * ab)));
    }
    return best;
}

glm::dvec2 pos(const Stroke& s, std::size_t i) { return glm::dvec2(s.samples.at(i).position); }

TEST(SvgPath, NumbersTheSvgWay) {
    auto subs = svg::flatten_path("M.5.5l1e1-0.5-.5e1,0", {}, 0.1);
    ASSERT_EQ(subs.size(), 1u);
    ASSERT_EQ(subs[0].points.size(), 3u);
    EXPECT_EQ(subs[0].points[0], glm::dvec2(0.5, 0.5));
    EXPECT_EQ(subs[0].points[1], glm::dvec2(10.5, 0.0));
    EXPECT_EQ(subs[0].points[2], glm::dvec2(5.5, 0.0));
}

TEST(SvgPath, ImplicitRepeatsAndLineCommands) {
    // After M, pairs are linetos; after m, relative linetos. H/V absolute and relative.
    auto a = svg::flatten_path("M0 0 10 0 10 10", {}, 0.1);
    ASSERT_EQ(a.size(), 1u);
    EXPECT_EQ(a[0].points.size(), 3u);
    auto b = svg::flatten_path("m1 1 2 0 0 2 h3 v-1 H0 V0 z", {}, 0.1);
    ASSERT_EQ(b.size(), 1u);
    std::vector<glm::dvec2> want{{1, 1}, {3, 1}, {3, 3}, {6, 3}, {6, 2}, {0, 2}, {0, 0}};
    EXPECT_EQ(b[0].points, want);
    EXPECT_TRUE(b[0].closed);
}

TEST(SvgPath, ZReturnsToTheSubpathStartAndNewSubpathsSplit) {
    auto s = svg::flatten_path("M10 10 l5 0 l0 5 z l-5 0 M0 0 L1 1 m5 5 l1 0", {}, 0.1);
    ASSERT_EQ(s.size(), 4u);
    EXPECT_TRUE(s[0].closed);
    // The lineto after z starts at the closed subpath's start point.
    EXPECT_EQ(s[1].points.front(), glm::dvec2(10, 10));
    EXPECT_EQ(s[1].points.back(), glm::dvec2(5, 10));
    EXPECT_EQ(s[3].points.front(), glm::dvec2(6, 6));  // m relative to the last point
}

TEST(SvgPath, ArcIsOnItsCircleAndSweepPicksTheSide) {
    const double tol = 0.01;
    for (const char* d : {"M0 0 A10 10 0 0 1 20 0", "M0 0 a10 10 0 0 1 20 0"}) {
        auto s = svg::flatten_path(d, {}, tol);
        ASSERT_EQ(s.size(), 1u);
        double min_y = 0;
        for (auto p : s[0].points) {
            EXPECT_NEAR(glm::length(p - glm::dvec2(10, 0)), 10.0, 1e-9);
            min_y = std::min(min_y, p.y);
        }
        EXPECT_NEAR(min_y, -10.0, tol);  // positive-angle sweep passes above in y-down
        EXPECT_EQ(s[0].points.back(), glm::dvec2(20, 0));
        // The chords stay within the tolerance of the arc: sagitta of each chord.
        for (std::size_t i = 1; i < s[0].points.size(); ++i) {
            glm::dvec2 m = 0.5 * (s[0].points[i] + s[0].points[i - 1]);
            EXPECT_LE(10.0 - glm::length(m - glm::dvec2(10, 0)), tol);
        }
    }
    // Large-arc flag: three quarters of the circle through (10, 10)... or one quarter.
    auto large = svg::flatten_path("M0 10 A10 10 0 1 0 10 0", {}, 0.01);
    auto small = svg::flatten_path("M0 10 A10 10 0 0 0 10 0", {}, 0.01);
    auto length = [](const svg::Subpath& s) {
        double l = 0;
        for (std::size_t i = 1; i < s.points.size(); ++i)
            l += glm::length(s.points[i] - s.points[i - 1]);
        return l;
    };
    EXPECT_NEAR(length(large[0]), 1.5 * kPi * 10.0, 0.05);
    EXPECT_NEAR(length(small[0]), 0.5 * kPi * 10.0, 0.05);
    // Radii too small are scaled up to just reach: a half circle of radius 5.
    auto tiny = svg::flatten_path("M0 0 A1 1 0 0 1 10 0", {}, 0.01);
    for (auto p : tiny[0].points) EXPECT_NEAR(glm::length(p - glm::dvec2(5, 0)), 5.0, 1e-9);
    // Rotated ellipse arc: points satisfy the rotated ellipse equation, with the centre from
    // the endpoint parametrisation of SVG 1.1 (appendix F.6.5), written out here.
    auto el = svg::flatten_path("M0 0 A20 10 30 0 1 15 10", {}, 0.01);
    ASSERT_GT(el[0].points.size(), 4u);
    {
        const double rx = 20, ry = 10, phi = 30.0 * kPi / 180, cp = std::cos(phi),
                     sp = std::sin(phi);
        const glm::dvec2 p1(0, 0), p2(15, 10), h = (p1 - p2) / 2.0;
        const glm::dvec2 q(cp * h.x + sp * h.y, -sp * h.x + cp * h.y);  // x1', y1'
        ASSERT_LT(q.x * q.x / (rx * rx) + q.y * q.y / (ry * ry), 1.0);  // radii large enough
        const double num = rx * rx * ry * ry - rx * rx * q.y * q.y - ry * ry * q.x * q.x;
        const double den = rx * rx * q.y * q.y + ry * ry * q.x * q.x;
        const double k = std::sqrt(num / den);  // + : large-arc ≠ sweep (0 ≠ 1)
        const glm::dvec2 cq(k * rx * q.y / ry, -k * ry * q.x / rx);
        const glm::dvec2 c = glm::dvec2(cp * cq.x - sp * cq.y, sp * cq.x + cp * cq.y) +
                             (p1 + p2) / 2.0;
        for (glm::dvec2 p : el[0].points) {
            const glm::dvec2 d = p - c;
            const double u = cp * d.x + sp * d.y, v = -sp * d.x + cp * d.y;
            EXPECT_NEAR(u * u / (rx * rx) + v * v / (ry * ry), 1.0, 1e-9) << p.x << "," << p.y;
        }
        EXPECT_NEAR(glm::length(el[0].points.front() - p1), 0.0, 1e-9);
        EXPECT_NEAR(glm::length(el[0].points.back() - p2), 0.0, 1e-9);
    }
}

glm::dvec2 cubic(glm::dvec2 p0, glm::dvec2 p1, glm::dvec2 p2, glm::dvec2 p3, double t) {
    double u = 1 - t;
    return u * u * u * p0 + 3 * u * u * t * p1 + 3 * u * t * t * p2 + t * t * t * p3;
}

Stroke as_stroke(const svg::Subpath& s) {
    Stroke st;
    for (auto p : s.points) st.samples.push_back({glm::vec2(p)});
    st.closed = s.closed;
    return st;
}

TEST(SvgPath, CubicsAndQuadraticsWithinTolerance) {
    const double tol = 0.05;
    glm::dvec2 p0(0, 0), p1(10, 40), p2(40, -20), p3(50, 10);
    auto s = svg::flatten_path("M0 0 C10 40 40 -20 50 10", {}, tol);
    ASSERT_EQ(s.size(), 1u);
    Stroke st = as_stroke(s[0]);
    for (int i = 0; i <= 200; ++i)
        EXPECT_LE(distance_to_polyline(cubic(p0, p1, p2, p3, i / 200.0), st), tol + 1e-6);
    EXPECT_GT(s[0].points.size(), 10u);  // and it is actually subdivided
    // S reflects the previous second control point: the same curve written both ways.
    auto a = svg::flatten_path("M0 0 C10 40 40 -20 50 10 S90 30 100 0", {}, tol);
    auto b = svg::flatten_path("M0 0 C10 40 40 -20 50 10 C60 40 90 30 100 0", {}, tol);
    EXPECT_EQ(a[0].points, b[0].points);
    auto c = svg::flatten_path("m0 0 c10 40 40 -20 50 10 s40 20 50 -10", {}, tol);
    ASSERT_EQ(c[0].points.size(), a[0].points.size());
    for (std::size_t i = 0; i < c[0].points.size(); ++i)
        EXPECT_NEAR(glm::length(c[0].points[i] - a[0].points[i]), 0.0, 1e-9);
    // Q, and T reflecting its control point: the T part peaks at (30, -5).
    auto q = svg::flatten_path("M0 0 Q10 10 20 0 T40 0", {}, 0.01);
    Stroke qs = as_stroke(q[0]);
    EXPECT_LE(distance_to_polyline({10, 5}, qs), 0.01 + 1e-6);
    EXPECT_LE(distance_to_polyline({30, -5}, qs), 0.01 + 1e-6);
    auto qr = svg::flatten_path("m0 0 q10 10 20 0 t20 0", {}, 0.01);
    EXPECT_EQ(qr[0].points.size(), q[0].points.size());
}

TEST(SvgPath, BadDataNamesThePosition) {
    for (const char* d : {"L0 0", "M0", "M0 0 L1", "M0 0 X1 1", "M 0 0 A1 1 0 2 1 5 5", "M0,,0",
                          "M0 0 Lnan 1", "M0 0 L1e999 0", "M0 0 z 5"}) {
        try {
            svg::flatten_path(d, {}, 0.1);
            ADD_FAILURE() << "accepted " << d;
        } catch (const InputError& e) {
            EXPECT_NE(e.reason().find("character"), std::string::npos) << e.what();
        }
    }
}

TEST(SvgTransform, ComposesInOrder) {
    // translate(10,20) rotate(90) scale(2) applied to (1, 0): scale → (2, 0), rotate → (0, 2),
    // translate → (10, 22).
    svg::Affine m = svg::parse_transform("translate(10,20) rotate(90) scale(2)");
    glm::dvec2 p = m.apply({1, 0});
    EXPECT_NEAR(p.x, 10, 1e-12);
    EXPECT_NEAR(p.y, 22, 1e-12);
    svg::Affine r = svg::parse_transform("rotate(180, 5 5)");  // about (5, 5)
    EXPECT_NEAR(r.apply({0, 0}).x, 10, 1e-12);
    EXPECT_NEAR(r.apply({0, 0}).y, 10, 1e-12);
    svg::Affine k = svg::parse_transform("skewX(45)");
    EXPECT_NEAR(k.apply({0, 1}).x, 1, 1e-12);
    svg::Affine ky = svg::parse_transform("skewY(45)");
    EXPECT_NEAR(ky.apply({1, 0}).y, 1, 1e-12);
    svg::Affine mt = svg::parse_transform("matrix(1 2 3 4 5 6)");
    EXPECT_EQ(mt.apply({1, 1}), glm::dvec2(1 + 3 + 5, 2 + 4 + 6));
    for (const char* bad : {"rotate(1 2)", "scale()", "spin(3)", "matrix(1,2,3)", "translate(1"})
        EXPECT_THROW(svg::parse_transform(bad), InputError) << bad;
}

TEST(SvgRead, CircleSamplesAtTheRadiusWithinTolerance) {
    SvgReadOptions o;
    o.tolerance = 0.02;
    Drawing d = svg("<circle cx='50' cy='40' r='30' stroke='black' fill='none'/>",
                    "viewBox='0 0 100 100'", o);
    ASSERT_EQ(d.strokes.size(), 1u);
    const Stroke& s = d.strokes[0];
    EXPECT_TRUE(s.closed);
    for (const auto& p : s.samples)
        EXPECT_NEAR(glm::distance(glm::dvec2(p.position), glm::dvec2(50, 40)), 30.0, 1e-4);
    for (std::size_t i = 0; i < s.samples.size(); ++i) {  // chords within tolerance
        glm::dvec2 m = 0.5 * (pos(s, i) + pos(s, (i + 1) % s.samples.size()));
        EXPECT_LE(30.0 - glm::length(m - glm::dvec2(50, 40)), o.tolerance + 1e-4);
    }
    EXPECT_NEAR(s.arc_length(), 2 * kPi * 30, 0.05);
}

TEST(SvgRead, ShapesAndTheirTransforms) {
    SvgReadOptions fine;
    fine.tolerance = 1e-4;
    Drawing d =
        svg("<g stroke='black' fill='none' transform='translate(10,20)'>"
            "<g transform='rotate(90)'><line x1='0' y1='0' x2='1' y2='0' transform='scale(2)'/></g>"
            "<rect x='0' y='0' width='10' height='5'/>"
            "<polyline points='0,0 1,1 2,0'/><polygon points='0 0 1 0 1 1'/>"
            "<ellipse cx='0' cy='0' rx='4' ry='2' transform='skewX(30)'/>"
            "<rect x='0' y='0' width='20' height='10' rx='3'/>"
            "</g>",
            "viewBox='0 0 100 100'", fine);
    ASSERT_EQ(d.strokes.size(), 6u);
    EXPECT_NEAR(d.strokes[0].samples[0].position.x, 10, 1e-5);
    EXPECT_NEAR(d.strokes[0].samples[1].position.x, 10, 1e-5);
    EXPECT_NEAR(d.strokes[0].samples[1].position.y, 22, 1e-5);
    EXPECT_EQ(d.strokes[1].samples.size(), 4u);
    EXPECT_TRUE(d.strokes[1].closed);
    EXPECT_FALSE(d.strokes[2].closed);
    EXPECT_TRUE(d.strokes[3].closed);
    // The skewed ellipse: every sample satisfies the ellipse equation after undoing the skew.
    const double t = std::tan(30 * kPi / 180);
    for (const auto& p : d.strokes[4].samples) {
        double y = p.position.y - 20, x = p.position.x - 10 - t * y;
        EXPECT_NEAR(x * x / 16 + y * y / 4, 1.0, 1e-4);
    }
    // Rounded rect: its length is the straight parts plus a full ellipse of radius 3.
    EXPECT_NEAR(d.strokes[5].arc_length(), 2 * (20 - 6) + 2 * (10 - 6) + 2 * kPi * 3, 0.05);
    auto b = d.bounds();
    EXPECT_NEAR(b.max.x, 10 + 20, 1e-4);
}

TEST(SvgRead, ViewBoxAndUnitsSetTheCanvas) {
    Drawing d =
        svg("<path d='M-10 -10 L90 40' stroke='#000'/>", "viewBox='-10 -10 100 50' width='10cm'");
    EXPECT_EQ(d.width, 100);
    EXPECT_EQ(d.height, 50);
    EXPECT_EQ(d.strokes[0].samples[0].position, glm::vec2(0, 0));
    EXPECT_EQ(d.strokes[0].samples[1].position, glm::vec2(100, 50));
    Drawing mm = svg("", "width='25.4mm' height='72pt'");
    EXPECT_NEAR(mm.width, 96, 1e-4);
    EXPECT_NEAR(mm.height, 96, 1e-4);
    Drawing none = svg("", "");
    EXPECT_EQ(none.width, 300);  // SVG's default size
}

TEST(SvgRead, InheritedStylesAndOpacity) {
    Drawing d =
        svg("<g stroke='red' stroke-width='3' opacity='0.5'>"
            "  <g style='stroke-opacity:0.5' opacity='0.5'><path d='M0 0 L1 1'/></g>"
            "  <path d='M0 0 L1 1' style='stroke: #00ff00 ; stroke-width: 2px'/>"
            "  <path d='M0 0 L1 1' transform='scale(2)'/>"
            "  <g color='blue'><path d='M0 0 L1 1' stroke='currentColor'/></g>"
            "  <path d='M0 0 L1 1' stroke='rgb(0, 0, 255)'/>"
            "  <path d='M0 0 L1 1' stroke='rgb(100%, 0%, 0%)' stroke-opacity='50%'/>"
            "</g>");
    ASSERT_EQ(d.strokes.size(), 6u);
    const glm::vec4 red = d.strokes[0].samples[0].color;
    EXPECT_NEAR(red.r, 1, 1e-6);
    EXPECT_NEAR(red.a, 0.5 * 0.5 * 0.5, 1e-6);
    EXPECT_EQ(d.strokes[0].samples[0].width, 3);
    EXPECT_NEAR(d.strokes[1].samples[0].color.g, 1, 1e-6);
    EXPECT_EQ(d.strokes[1].samples[0].width, 2);
    EXPECT_NEAR(d.strokes[1].samples[0].color.a, 0.5, 1e-6);
    EXPECT_EQ(d.strokes[2].samples[0].width, 6);  // widths follow the transform's scale
    EXPECT_NEAR(d.strokes[3].samples[0].color.b, 1, 1e-6);
    EXPECT_NEAR(d.strokes[4].samples[0].color.b, 1, 1e-6);
    EXPECT_NEAR(d.strokes[5].samples[0].color.r, 1, 1e-6);
    EXPECT_NEAR(d.strokes[5].samples[0].color.a, 0.25, 1e-6);
}

TEST(SvgRead, FillRuleDisplayVisibilityAndUnsupported) {
    const std::string body =
        "<path d='M0 0 L10 0 L10 10 z'/>"     // fill only (SVG's default black fill)
        "<path d='M0 0 L10 0' fill='none'/>"  // neither
        "<g display='none'><path d='M0 0 L1 1' stroke='black'/></g>"  // not displayed
        "<g visibility='hidden'><path d='M0 0 L1 1' stroke='black'/>"
        "<path d='M0 0 L2 2' stroke='black' visibility='visible'/></g>"
        "<text x='0' y='0'>hi</text><image href='x.png'/>"
        "<path d='M0 0 L5 5' stroke='black' fill='red'/>";
    SvgReport r;
    Drawing d = svg(body, "viewBox='0 0 10 10'", {}, &r);
    ASSERT_EQ(d.strokes.size(), 2u);
    EXPECT_EQ(d.strokes[0].samples[1].position, glm::vec2(2, 2));
    EXPECT_EQ(r.strokes, 2);
    EXPECT_EQ(r.fill_only_skipped, 1);
    EXPECT_EQ(r.invisible_skipped, 3);
    EXPECT_EQ(r.unsupported_skipped, 2);
    SvgReadOptions o;
    o.fills = FillRule::Outline;
    o.outline_width = 0.5f;
    Drawing f = svg(body, "viewBox='0 0 10 10'", o, &r);
    ASSERT_EQ(f.strokes.size(), 3u);
    EXPECT_TRUE(f.strokes[0].closed);
    EXPECT_EQ(f.strokes[0].samples[0].width, 0.5f);
    EXPECT_EQ(r.fill_only_skipped, 0);
}

TEST(SvgRead, InkscapeLayersBecomeCategories) {
    Drawing d =
        svg("<g inkscape:groupmode='layer' inkscape:label='ink' stroke='black' "
            "xmlns:inkscape='http://www.inkscape.org/namespaces/inkscape'>"
            "<path d='M0 0 L1 1'/>"
            "<g inkscape:groupmode='layer' inkscape:label='detail'><path d='M0 0 L1 1'/></g>"
            "<g><path d='M0 0 L1 1'/></g></g><path d='M0 0 L1 1' stroke='black'/>");
    ASSERT_EQ(d.strokes.size(), 4u);
    EXPECT_EQ(d.strokes[0].category, "ink");
    EXPECT_EQ(d.strokes[1].category, "ink/detail");
    EXPECT_EQ(d.strokes[2].category, "ink");  // a plain group is not a layer
    EXPECT_EQ(d.strokes[3].category, "");
}

TEST(SvgRead, UseSymbolsCssAndNestedSvg) {
    Drawing d =
        svg("<style>/* rules */ .ink, #special { stroke: blue; stroke-width: 4 } path.thin "
            "{stroke-width:0.5}</style>"
            "<defs><path id='seg' d='M0 0 L1 0' stroke='black'/>"
            "<symbol id='sym'><path d='M0 0 L0 1' stroke='black'/></symbol></defs>"
            "<use href='#seg' x='5' y='6'/><use xlink:href='#sym' x='1' "
            "xmlns:xlink='http://www.w3.org/1999/xlink'/>"
            "<path class='x ink' d='M0 0 L1 1'/><path id='special' class='thin' d='M0 0 L1 1'/>"
            "<svg x='10' y='10' width='20' height='20' viewBox='0 0 10 10'>"
            "<path d='M0 0 L10 10' stroke='black'/></svg>"
            "<use href='#nowhere'/>");
    ASSERT_EQ(d.strokes.size(), 5u);  // defs and symbols draw only through <use>
    EXPECT_EQ(d.strokes[0].samples[0].position, glm::vec2(5, 6));
    EXPECT_EQ(d.strokes[1].samples[1].position, glm::vec2(1, 1));
    EXPECT_NEAR(d.strokes[2].samples[0].color.b, 1, 1e-6);
    EXPECT_EQ(d.strokes[2].samples[0].width, 4);
    EXPECT_EQ(d.strokes[3].samples[0].width, 0.5f);  // later rules win
    EXPECT_EQ(d.strokes[4].samples[0].position, glm::vec2(10, 10));
    EXPECT_EQ(d.strokes[4].samples[1].position, glm::vec2(30, 30));
}

TEST(SvgRead, BadInputsNameFileLineAndReason) {
    struct Case {
        std::string text;
        int line;
        std::string reason;
    };
    const std::string head = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 10 10'>\n";
    std::vector<Case> cases = {
        {"", 0, "empty"},
        {"   \n", 0, "empty"},
        {head + "<path d='M0 0'\n", 2, "malformed XML"},
        {"<html/>", 1, "not <svg>"},
        {head + "\n<path d='M0 0 Q1' stroke='black'/></svg>", 3, "path data"},
        {head + "<path d='M0 0 L1 1' stroke-width='3furlongs' stroke='black'/></svg>", 2, "unit"},
        {head + "<path d='M0 0 L1e30 1' stroke='black'/></svg>", 2, "absurd"},
        {head + "<line x2='NaN' stroke='black'/></svg>", 2, "length"},
        {head + "<path d='M0 0 L1 1' stroke='#12'/></svg>", 2, "colour"},
        {head + "<path d='M0 0 L1 1' stroke='nocolour'/></svg>", 2, "colour"},
        {head + "<g transform='rotate(1 2)'/></svg>", 2, "rotate"},
        {"<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 0 10'/>", 1, "viewBox"},
        {"<svg xmlns='http://www.w3.org/2000/svg' width='1e9' height='5'/>", 1, "absurd"},
        {head + "<path id='a' d='M0 0'/><g id='b'><use href='#b'/></g></svg>", 2, "nested"},
    };
    for (const auto& c : cases) {
        try {
            parse_svg(c.text, "bad.svg");
            ADD_FAILURE() << "accepted: " << c.text;
        } catch (const InputError& e) {
            EXPECT_EQ(e.file(), "bad.svg");
            EXPECT_EQ(e.line(), c.line) << e.what();
            EXPECT_NE(e.reason().find(c.reason), std::string::npos) << e.what();
        }
    }
}

glm::vec4 srgb8(int r, int g, int b, float a) {
    return glm::vec4(glm::vec3(color::srgb_to_linear(color::dvec3(r, g, b) / 255.0)), a);
}

Drawing sample_drawing() {
    Drawing d;
    d.width = 120, d.height = 80;
    Stroke a;
    a.category = "ink";
    a.nature = Nature::Silhouette;
    a.cluster = 3;
    for (int i = 0; i < 6; ++i)
        a.samples.push_back({{10.25f + 7.0f * i, 20.0f + std::sin(0.7f * i) * 9.0f},
                             0.5f + 0.3f * i,
                             0.1f * i,
                             srgb8(200, 10, 30, 0.75f)});
    Stroke b;
    b.closed = true;
    b.nature = Nature::Crease;
    for (int i = 0; i < 5; ++i)
        b.samples.push_back(
            {{60.0f + 10.0f * std::cos(1.2566f * i), 40.0f + 10.0f * std::sin(1.2566f * i)},
             2.0f,
             0.0f,
             srgb8(0, 0, 255, 1.0f)});
    d.strokes = {a, b};
    return d;
}

void expect_same(const Drawing& a, const Drawing& b) {
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    ASSERT_EQ(a.strokes.size(), b.strokes.size());
    for (std::size_t i = 0; i < a.strokes.size(); ++i) {
        const Stroke &s = a.strokes[i], &t = b.strokes[i];
        EXPECT_EQ(s.category, t.category);
        EXPECT_EQ(s.nature, t.nature);
        EXPECT_EQ(s.cluster, t.cluster);
        EXPECT_EQ(s.closed, t.closed);
        ASSERT_EQ(s.samples.size(), t.samples.size());
        for (std::size_t k = 0; k < s.samples.size(); ++k) {
            EXPECT_EQ(s.samples[k].position, t.samples[k].position);
            EXPECT_FLOAT_EQ(s.samples[k].width, t.samples[k].width);
            EXPECT_FLOAT_EQ(s.samples[k].pressure, t.samples[k].pressure);
            for (int c = 0; c < 4; ++c)
                EXPECT_NEAR(s.samples[k].color[c], t.samples[k].color[c], 1e-6);
        }
    }
}

TEST(SvgRoundTrip, StrokeStyleGivesTheSameDrawing) {
    Drawing d = sample_drawing();
    expect_same(d, parse_svg(write_svg(d), "rt.svg"));
}

TEST(SvgRoundTrip, OutlineStyleGivesTheSameDrawing) {
    Drawing d = sample_drawing();
    std::string text = write_svg(d, WidthStyle::Outline);
    EXPECT_NE(text.find("stroke=\"none\""), std::string::npos);
    expect_same(d, parse_svg(text, "rt.svg"));
}

TEST(SvgRoundTrip, RealSketchesSurvive) {
    DEPICT_REQUIRE_SKETCHES(dir);
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.path().extension() != ".scap" || n >= 6) continue;
        ++n;
        Drawing d = read_scap(e.path());
        Drawing r = parse_svg(write_svg(d), "rt.svg");
        ASSERT_EQ(r.strokes.size(), d.strokes.size()) << e.path();
        for (std::size_t i = 0; i < d.strokes.size(); ++i) {
            EXPECT_EQ(r.strokes[i].cluster, d.strokes[i].cluster);
            ASSERT_EQ(r.strokes[i].samples.size(), d.strokes[i].samples.size());
            for (std::size_t k = 0; k < d.strokes[i].samples.size(); ++k)
                EXPECT_EQ(r.strokes[i].samples[k].position, d.strokes[i].samples[k].position);
        }
    }
    EXPECT_GT(n, 0);
}

TEST(SvgOutline, CoversTheStrokeWidth) {
    // A horizontal stroke of width 4: the outline spans y ∈ [−2, 2] and x ∈ [−2, 12] (caps).
    Stroke s;
    s.samples = {{{0, 0}, 4.0f}, {{10, 0}, 4.0f}};
    auto rings = stroke_outline(s);
    ASSERT_EQ(rings.size(), 1u);
    glm::vec2 lo(1e9f), hi(-1e9f);
    for (auto p : rings[0]) lo = glm::min(lo, p), hi = glm::max(hi, p);
    EXPECT_NEAR(lo.y, -2, 1e-5);
    EXPECT_NEAR(hi.y, 2, 1e-5);
    EXPECT_NEAR(lo.x, -2, 0.05);
    EXPECT_NEAR(hi.x, 12, 0.05);
    s.closed = true;
    s.samples.push_back({{5, 8}, 4.0f});
    EXPECT_EQ(stroke_outline(s).size(), 2u);  // outer and inner boundary
}

}  // namespace
}  // namespace depict::drawing
