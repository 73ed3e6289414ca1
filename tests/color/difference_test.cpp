#include "depict/color/difference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "depict/core/error.h"
#include "depict/core/rng.h"

namespace depict::color {
namespace {

TEST(DeltaE76, IsEuclidean) { EXPECT_DOUBLE_EQ(delta_e76({50, 0, 0}, {53, 4, 0}), 5.0); }

TEST(DeltaE94, HandComputedExample) {
    // Reference (50, 30, 40): C1 = 50, SC = 1 + 0.045*50 = 3.25, SH = 1 + 0.015*50 = 1.75.
    // Sample (45, 30, 40): only ΔL = 5.  Sample (50, 36, 48): C2 = 60, ΔC = -10, ΔH = 0.
    EXPECT_NEAR(delta_e94({50, 30, 40}, {45, 30, 40}), 5.0, 1e-12);
    EXPECT_NEAR(delta_e94({50, 30, 40}, {50, 36, 48}), 10.0 / 3.25, 1e-12);
    // Pure hue change at constant chroma: ΔH = Δab.
    dvec3 a(50, 50, 0), b(50, 50 * std::cos(0.1), 50 * std::sin(0.1));
    EXPECT_NEAR(delta_e94(a, b), delta_e76(a, b) / 1.75, 1e-9);
    // Textiles: kL = 2.
    EXPECT_NEAR(delta_e94({50, 30, 40}, {45, 30, 40}, Cie94Application::Textiles), 2.5, 1e-12);
}

// Pairs of the CIEDE2000 test set (Sharma, Wu & Dalal 2005, Table 1); the whole table with its
// intermediate values is checked in ciede2000_data_test.cpp.
TEST(Ciede2000, SharmaPairs) {
    EXPECT_NEAR(delta_e2000({50, 2.6772, -79.7751}, {50, 0, -82.7485}), 2.0425, 1e-4);
    EXPECT_NEAR(delta_e2000({50, 0, 0}, {50, -1, 2}), 2.3669, 1e-4);
    EXPECT_NEAR(delta_e2000({50, 2.5, 0}, {73, 25, -18}), 27.1492, 1e-4);
    EXPECT_NEAR(delta_e2000({60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}), 1.2644,
                1e-4);
}

TEST(Ciede2000, IsSymmetricAndZeroOnTheDiagonal) {
    Rng rng(2);
    for (int i = 0; i < 1000; ++i) {
        dvec3 a(rng.uniform(0, 100), rng.uniform(-100, 100), rng.uniform(-100, 100));
        dvec3 b(rng.uniform(0, 100), rng.uniform(-100, 100), rng.uniform(-100, 100));
        ASSERT_NEAR(delta_e2000(a, b), delta_e2000(b, a), 1e-9);
        ASSERT_EQ(delta_e2000(a, a), 0.0);
    }
}

TEST(Ciede2000, ParametricFactorsScaleTheirTerm) {
    // With only a lightness difference, ΔE00 = |ΔL'| / (kL SL).
    auto t = ciede2000_terms({50, 10, 10}, {60, 10, 10});
    EXPECT_NEAR(t.dE, 10.0 / t.SL, 1e-12);
    EXPECT_NEAR(delta_e2000({50, 10, 10}, {60, 10, 10}, 2.0), 5.0 / t.SL, 1e-12);
}

// delta_e2000 takes a shorter road than ciede2000_terms (no hue angles but h̄′'s): the same
// values, on random pairs, near pairs, greys and opposite hues (where it falls back).
TEST(Ciede2000, ShortRoadEqualsTheTermsAsWritten) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> L(0, 100), ab(-110, 110), near(-0.5, 0.5);
    auto check = [](const dvec3& a, const dvec3& b) {
        const double slow = ciede2000_terms(a, b).dE, fast = delta_e2000(a, b);
        EXPECT_NEAR(fast, slow, 1e-11 * std::max(1.0, slow))
            << a.x << " " << a.y << " " << a.z << " / " << b.x << " " << b.y << " " << b.z;
    };
    for (int i = 0; i < 20000; ++i) {
        const dvec3 a(L(rng), ab(rng), ab(rng));
        check(a, dvec3(L(rng), ab(rng), ab(rng)));
        check(a, a + dvec3(near(rng), near(rng), near(rng)));
        check(a, dvec3(L(rng), -a.y, -a.z));  // opposite hues
        check(dvec3(a.x, 0, 0), a);           // a grey
        check(a, dvec3(L(rng), 1e-4 * a.y, 1e-4 * a.z));
    }
}

TEST(DeltaE99, IsEuclideanInDin99) {
    dvec3 a(40, 20, -35), b(42, 18, -30);
    for (auto v : {Din99Variant::Din99, Din99Variant::Din99b, Din99Variant::Din99o})
        EXPECT_NEAR(delta_e99(a, b, v), delta_e76(lab_to_din99(a, v), lab_to_din99(b, v)), 1e-12);
}

TEST(Metric, NamesRoundTripAndUnknownIsAnError) {
    for (auto m : {Metric::Cie76, Metric::Cie94, Metric::Ciede2000, Metric::Din99, Metric::Din99b,
                   Metric::Din99o})
        EXPECT_EQ(parse_metric(metric_name(m)), m);
    EXPECT_THROW(parse_metric("cmc"), InputError);
}

}  // namespace
}  // namespace depict::color
