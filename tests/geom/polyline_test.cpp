#include "depict/geom/polyline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "depict/core/error.h"
#include "depict/core/rng.h"

namespace depict::geom {
namespace {

Polyline circle(int n, float r) {
    Polyline p;
    for (int i = 0; i <= n; ++i) {
        float a = 6.2831853f * static_cast<float>(i) / static_cast<float>(n);
        p.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    return p;
}

TEST(Polyline, ResampleKeepsTheStepAndTheEnds) {
    Polyline p = {{0, 0}, {10, 0}, {10, 5}};
    Polyline q = resample(p, 1.0f);
    ASSERT_EQ(q.size(), 16u);  // 15 units long: 0..14 and the end
    for (std::size_t i = 1; i + 1 < q.size(); ++i)
        EXPECT_NEAR(glm::distance(q[i - 1], q[i]), 1.0f, 1e-5f);
    EXPECT_EQ(q.front(), p.front());
    EXPECT_EQ(q.back(), p.back());
    EXPECT_NEAR(q[12].y, 2.0f, 1e-5f);  // past the corner at 10
    EXPECT_THROW(resample(p, 0.0f), InputError);
}

TEST(Polyline, CatmullRomPassesThroughTheVerticesAndStaysNearTheCircle) {
    Polyline p = circle(12, 5.0f);
    Polyline s = catmull_rom(p, 10);
    EXPECT_EQ(s.size(), 12u * 10 + 1);
    for (std::size_t i = 0; i < p.size() - 1; ++i) EXPECT_LT(glm::distance(s[i * 10], p[i]), 1e-4f);
    // Between the vertices, much closer to the circle than the chords (sagitta 0.17 here).
    for (std::size_t i = 10; i + 10 < s.size(); ++i) EXPECT_NEAR(glm::length(s[i]), 5.0f, 0.03f);
}

TEST(UniformGrid, NearestAndWithinMatchBruteForce) {
    Rng rng(4);
    std::vector<glm::vec2> pts(2000);
    for (auto& p : pts) p = {rng.uniform(-50, 50), rng.uniform(0, 20)};
    UniformGrid grid(pts, 2.0f);
    for (int k = 0; k < 300; ++k) {
        glm::vec2 q(rng.uniform(-70, 70), rng.uniform(-10, 30));
        int best = -1;
        float bd = 1e30f;
        std::vector<int> near;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            float d = glm::distance(pts[i], q);
            if (d < bd) bd = d, best = static_cast<int>(i);
            if (d <= 3.0f) near.push_back(static_cast<int>(i));
        }
        auto [i, d] = grid.nearest(q);
        ASSERT_EQ(i, best);
        ASSERT_FLOAT_EQ(d, bd);
        ASSERT_EQ(grid.within(q, 3.0f), near);
    }
    std::vector<glm::vec2> none;
    EXPECT_EQ(UniformGrid(none, 1.0f).nearest({0, 0}).first, -1);
}

}  // namespace
}  // namespace depict::geom
