#include "depict/core/rng.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "depict/core/check.h"

namespace depict {
namespace {

// Reference output of PCG32 (O'Neill's pcg32-demo, pcg32_srandom_r(&rng, 42u, 54u)).
TEST(Rng, MatchesThePcg32ReferenceSequence) {
    Rng rng(42u, 54u);
    const std::uint32_t expected[] = {0xa15c02b7, 0x7b47f409, 0xba1d3330,
                                      0x83d2f293, 0xbfa4784b, 0xcbed606e};
    for (std::uint32_t e : expected) EXPECT_EQ(rng.next_u32(), e);
}

TEST(Rng, SameSeedSameSequenceOtherSeedOtherSequence) {
    Rng a(7), b(7), c(8);
    int same = 0;
    for (int i = 0; i < 100; ++i) {
        std::uint32_t x = a.next_u32();
        EXPECT_EQ(x, b.next_u32());
        same += x == c.next_u32();
    }
    EXPECT_LT(same, 3);
}

TEST(Rng, UniformIsInRangeWithTheRightMean) {
    Rng rng(1);
    double sum = 0, sum2 = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        double u = rng.uniform();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        sum += u;
        sum2 += u * u;
    }
    EXPECT_NEAR(sum / n, 0.5, 0.005);
    EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12.0, 0.002);
}

TEST(Rng, BelowCoversTheRangeOnly) {
    Rng rng(3);
    std::set<std::uint32_t> seen;
    for (int i = 0; i < 1000; ++i) {
        std::uint32_t v = rng.below(7);
        ASSERT_LT(v, 7u);
        seen.insert(v);
    }
    EXPECT_EQ(seen.size(), 7u);
}

TEST(Rng, NormalHasUnitVariance) {
    Rng rng(5);
    double sum = 0, sum2 = 0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        double x = rng.normal();
        sum += x;
        sum2 += x * x;
    }
    EXPECT_NEAR(sum / n, 0.0, 0.02);
    EXPECT_NEAR(sum2 / n, 1.0, 0.02);
}

TEST(Check, FailedCheckThrowsInternalErrorWithLocation) {
    try {
        DEPICT_CHECK(1 + 1 == 3);
        FAIL();
    } catch (const InternalError& e) {
        EXPECT_NE(std::string(e.what()).find("rng_test.cpp"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("1 + 1 == 3"), std::string::npos);
    }
}

}  // namespace
}  // namespace depict
