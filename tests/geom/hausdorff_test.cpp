// Exact Hausdorff distances: analytic cases where the maximum is between vertices, and a
// property check against dense sampling (the exact value is ≥ any sampled one and within the
// sampling step of it, since distance is 1-Lipschitz along a curve).
#include "depict/geom/hausdorff.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

#include "depict/core/rng.h"

namespace depict::geom {
namespace {

TEST(Hausdorff, MaximumBetweenVerticesIsFound) {
    // From (1, 0), the middle of A, the nearest point of the V is its end (0, 1) or (2, 1):
    // √2, though A's vertices are only 1 away.
    Polyline a{{0, 0}, {2, 0}}, v{{0, 1}, {1, 5}, {2, 1}};
    EXPECT_NEAR(directed_hausdorff(a, v), std::sqrt(2.0), 1e-12);
    // Back: the V's tip (1, 5) is 5 from A's nearest point (1, 0).
    EXPECT_NEAR(directed_hausdorff(v, a), 5.0, 1e-12);
    EXPECT_NEAR(hausdorff(a, v), 5.0, 1e-12);
}

TEST(Hausdorff, ParallelSubAndPointCases) {
    Polyline a{{0, 0}, {10, 0}}, b{{0, 1}, {10, 1}}, sub{{2, 0}, {5, 0}};
    EXPECT_NEAR(hausdorff(a, b), 1.0, 1e-12);
    EXPECT_NEAR(directed_hausdorff(sub, a), 0.0, 1e-12);
    EXPECT_NEAR(directed_hausdorff(a, sub), 5.0, 1e-12);
    Polyline p{{3, 4}};
    EXPECT_NEAR(directed_hausdorff(p, {{0, 0}}), 5.0, 1e-12);
    EXPECT_NEAR(directed_hausdorff(a, p), std::hypot(7.0, 4.0), 1e-12);
    EXPECT_EQ(directed_hausdorff({}, a), 0.0);
    EXPECT_EQ(directed_hausdorff(a, {}), std::numeric_limits<double>::infinity());
}

TEST(Hausdorff, ClosedPolylinesIncludeTheClosingSegment) {
    Polyline square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    // The closing side's middle (0, 1) is 1 from the open polyline's ends.
    EXPECT_NEAR(directed_hausdorff(square, square, true, false), 1.0, 1e-12);
    EXPECT_NEAR(directed_hausdorff(square, square, false, true), 0.0, 1e-12);
    EXPECT_NEAR(distance_to_polyline({-1, 1}, square, true), 1.0, 1e-12);
    EXPECT_NEAR(distance_to_polyline({-1, 1}, square, false), std::sqrt(2.0), 1e-12);
}

TEST(Hausdorff, AgreesWithDenseSamplingOnRandomPolylines) {
    Rng rng(42);
    for (int trial = 0; trial < 200; ++trial) {
        auto random_polyline = [&](int n) {
            Polyline p;
            for (int i = 0; i < n; ++i)
                p.push_back({static_cast<float>(rng.uniform(0.0, 10.0)),
                             static_cast<float>(rng.uniform(0.0, 10.0))});
            return p;
        };
        Polyline a = random_polyline(2 + trial % 7), b = random_polyline(1 + trial % 5);
        double exact = directed_hausdorff(a, b);
        double sampled = 0.0, step = 0.0;
        for (std::size_t i = 1; i < a.size(); ++i) {
            const int k = 2000;
            glm::dvec2 p0(a[i - 1]), p1(a[i]);
            step = std::max(step, glm::length(p1 - p0) / k);
            for (int s = 0; s <= k; ++s)
                sampled =
                    std::max(sampled, distance_to_polyline(p0 + (p1 - p0) * (double(s) / k), b));
        }
        EXPECT_GE(exact, sampled - 1e-9) << "trial " << trial;
        EXPECT_LE(exact, sampled + step + 1e-9) << "trial " << trial;
    }
}

}  // namespace
}  // namespace depict::geom
