// Oriented boxes, Delaunay triangulation, regions and Lloyd relaxation: analytic cases and
// properties (the empty-circumcircle property, even-odd areas, the spacing of a centroidal
// Voronoi tessellation).
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <glm/geometric.hpp>

#include "depict/core/rng.h"
#include "depict/geom/box.h"
#include "depict/geom/delaunay.h"
#include "depict/geom/region.h"

namespace depict::geom {
namespace {

TEST(Box, FitRecoversARotatedRectangle) {
    const double a = 0.6;
    const glm::dvec2 u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a)), c(5, -3);
    std::vector<glm::dvec2> pts;
    for (int i = 0; i <= 40; ++i)
        for (double s : {-1.0, 1.0}) {
            pts.push_back(c + (-8.0 + 16.0 * i / 40.0) * u + s * 2.0 * v);
        }
    const Box b = fit_box(pts);
    EXPECT_NEAR(b.angle(), a, 1e-9);
    EXPECT_NEAR(b.half_a, 8.0, 1e-9);
    EXPECT_NEAR(b.half_b, 2.0, 1e-9);
    EXPECT_NEAR(glm::length(b.centre - c), 0.0, 1e-9);
    EXPECT_NEAR(b.distance(c + 10.0 * u), 2.0, 1e-9);
    EXPECT_EQ(b.distance(c + 1.0 * v), 0.0);
}

TEST(Box, HausdorffDistancesOfFilledBoxes) {
    Box small, big;
    small.half_a = 1;
    small.half_b = 0.5;
    big.half_a = 4;
    big.half_b = 3;
    EXPECT_NEAR(directed_hausdorff(small, big), 0.0, 1e-12);  // nested: inside
    EXPECT_NEAR(directed_hausdorff(big, small), std::hypot(3.0, 2.5), 1e-12);
    Box moved = small;
    moved.centre = {10, 0};
    EXPECT_NEAR(directed_hausdorff(moved, small), std::hypot(10.0, 0.0), 1e-12);
    EXPECT_NEAR(centred_hausdorff(moved, small), 0.0, 1e-12);
    Box turned = small;
    turned.axis = {0, 1};
    EXPECT_NEAR(axis_angle(small, turned), M_PI / 2, 1e-12);
}

TEST(Delaunay, TrianglesHaveEmptyCircumcircles) {
    Rng rng(11);
    std::vector<glm::dvec2> p;
    for (int i = 0; i < 300; ++i) p.emplace_back(rng.uniform(0, 100), rng.uniform(0, 60));
    const Triangulation t = delaunay(p);
    ASSERT_GT(t.triangles.size(), 400u);
    for (const auto& tri : t.triangles) {
        const glm::dvec2 a = p[tri[0]], b = p[tri[1]], c = p[tri[2]];
        const double d = 2 * (a.x * (b.y - c.y) + b.x * (c.y - a.y) + c.x * (a.y - b.y));
        ASSERT_NE(d, 0.0);
        const glm::dvec2 o((glm::dot(a, a) * (b.y - c.y) + glm::dot(b, b) * (c.y - a.y) +
                            glm::dot(c, c) * (a.y - b.y)) /
                               d,
                           (glm::dot(a, a) * (c.x - b.x) + glm::dot(b, b) * (a.x - c.x) +
                            glm::dot(c, c) * (b.x - a.x)) /
                               d);
        const double r = glm::length(a - o);
        for (std::size_t k = 0; k < p.size(); ++k)
            ASSERT_GE(glm::length(p[k] - o), r * (1 - 1e-6)) << "point " << k << " inside";
    }
    // Euler: a triangulation of n points with h on the hull has 2n − 2 − h triangles. h from
    // a monotone chain written here (random points: none collinear).
    std::vector<glm::dvec2> sorted = p;
    std::sort(sorted.begin(), sorted.end(),
              [](glm::dvec2 a, glm::dvec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    auto cross = [](glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) {
        return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
    };
    std::vector<glm::dvec2> hull;
    for (int pass = 0; pass < 2; ++pass) {
        const std::size_t base = hull.size();
        for (glm::dvec2 q : sorted) {
            while (hull.size() >= base + 2 && cross(hull[hull.size() - 2], hull.back(), q) <= 0)
                hull.pop_back();
            hull.push_back(q);
        }
        hull.pop_back();  // the last point starts the other chain
        std::reverse(sorted.begin(), sorted.end());
    }
    EXPECT_EQ(t.triangles.size(), 2 * p.size() - 2 - hull.size());
}

TEST(Delaunay, UnskewedEdgesDropFlatTriangles) {
    // A point just inside the long side of a triangle: three triangles, one of them flat
    // (its angle at that point near π).
    const std::vector<glm::dvec2> p = {{0, 0}, {10, 0.5}, {20, 0}, {10, 12}};
    const Triangulation t = delaunay(p);
    EXPECT_EQ(t.edges.size(), 6u);
    EXPECT_EQ(t.triangles.size(), 3u);
    const auto e = unskewed_edges(p, t, 2 * M_PI / 3);
    for (const auto& [i, j] : e) EXPECT_FALSE(i == 0 && j == 2) << "the long flat edge is kept";
    EXPECT_EQ(e.size(), 5u);  // the two fair triangles' edges
}

TEST(Region, EvenOddAreasAndMembership) {
    Region r = Region::rectangle(0, 0, 10, 5);
    EXPECT_NEAR(r.area(), 50.0, 1e-9);
    r.rings.push_back({{2, 1}, {4, 1}, {4, 3}, {2, 3}});  // a hole
    EXPECT_NEAR(r.area(), 46.0, 1e-9);
    EXPECT_TRUE(r.contains({1, 1}));
    EXPECT_FALSE(r.contains({3, 2}));
    Region tri;
    tri.rings.push_back({{0, 0}, {6, 0}, {0, 4}});
    EXPECT_NEAR(tri.area(), 12.0, 1e-9);
    // A self-intersecting bow tie fills as two triangles (even-odd).
    Region bow;
    bow.rings.push_back({{0, 0}, {4, 4}, {4, 0}, {0, 4}});
    EXPECT_NEAR(bow.area(), 8.0, 0.05);
    EXPECT_TRUE(bow.contains({3.5, 2}));
    EXPECT_FALSE(bow.contains({2, 3.5}));
}

TEST(Region, LloydSpreadsPointsEvenly) {
    Region r = Region::rectangle(0, 0, 200, 100);
    r.rings.push_back({{80, 30}, {120, 30}, {120, 70}, {80, 70}});  // a hole
    Rng rng(4);
    const int n = 300;
    const auto p = lloyd_points(r, n, rng);
    ASSERT_EQ(p.size(), static_cast<std::size_t>(n));
    std::vector<double> nn;
    for (std::size_t i = 0; i < p.size(); ++i) {
        EXPECT_TRUE(r.contains(p[i]));
        double best = 1e300;
        for (std::size_t j = 0; j < p.size(); ++j)
            if (j != i) best = std::min(best, glm::length(p[j] - p[i]));
        nn.push_back(best);
    }
    double mean = 0, var = 0;
    for (double d : nn) mean += d;
    mean /= static_cast<double>(nn.size());
    for (double d : nn) var += (d - mean) * (d - mean);
    const double cv = std::sqrt(var / static_cast<double>(nn.size())) / mean;
    // A hexagonal arrangement spaces points by sqrt(2A / (√3 n)) ≈ 1.075 sqrt(A / n); random
    // points have a coefficient of variation of their nearest distances near 0.52.
    const double hex = std::sqrt(2.0 * r.area() / (std::sqrt(3.0) * n));
    EXPECT_GT(mean, 0.8 * hex);  // the borders and the hole pull it down a little
    EXPECT_LT(mean, 1.1 * hex);
    EXPECT_LT(cv, 0.15);
}

TEST(Region, PointsAlongAPathAreEvenlySpaced) {
    const std::vector<glm::dvec2> path = {{0, 0}, {10, 0}, {10, 10}};
    std::vector<glm::dvec2> tan;
    const auto p = points_along(path, 4, &tan);
    ASSERT_EQ(p.size(), 4u);
    EXPECT_NEAR(glm::length(p[0] - glm::dvec2(2.5, 0)), 0, 1e-12);
    EXPECT_NEAR(glm::length(p[2] - glm::dvec2(10, 2.5)), 0, 1e-12);
    EXPECT_NEAR(glm::length(tan[3] - glm::dvec2(0, 1)), 0, 1e-12);
    EXPECT_NEAR(path_length(path), 20.0, 1e-12);
}

}  // namespace
}  // namespace depict::geom
