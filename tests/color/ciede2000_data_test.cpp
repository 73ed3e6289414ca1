// CIEDE2000 against the full test table of Sharma, Wu & Dalal (2005), as shipped by Debian's
// python3-skimage (skimage/color/tests/ciede2000_test_data.txt): 34 pairs with every
// intermediate value, printed to 4 decimals.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "depict/color/difference.h"
#include "helpers.h"

namespace depict::color {
namespace {

TEST(Ciede2000Data, ReproducesAll34SharmaPairsWithIntermediates) {
    DEPICT_REQUIRE_DATA(
        file, "deb/usr/lib/python3/dist-packages/skimage/color/tests/ciede2000_test_data.txt");
    std::ifstream in(file);
    std::string line;
    int pairs = 0;
    const double tol = 1e-4;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ss(line);
        // pair 1 L1 a1 b1 ap1 cp1 hp1 hbar G T SL SC SH RT dE 2 L2 a2 b2 ap2 cp2 hp2
        double v[22];
        for (double& x : v) ASSERT_TRUE(ss >> x) << line;
        Ciede2000Terms t = ciede2000_terms({v[2], v[3], v[4]}, {v[17], v[18], v[19]});
        SCOPED_TRACE("pair " + std::to_string(static_cast<int>(v[0])));
        // The table's inputs are printed to 4 decimals but its hue angles were computed from
        // the unrounded inputs: for a small C', a rounding of ±5e-5 in a and b moves
        // h' = atan2(b, a') by up to (|a'| + (1 + G)|b|) · 5e-5 / C'^2 radians. Allow that.
        auto hue_tol = [&](double ap, double b, double cp) {
            return cp == 0 ? tol
                           : tol + (std::abs(ap) + (1 + t.G) * std::abs(b)) * 5e-5 / (cp * cp) *
                                       180 / M_PI;
        };
        const double h1_tol = hue_tol(t.a1p, v[4], t.C1p), h2_tol = hue_tol(t.a2p, v[19], t.C2p);
        EXPECT_NEAR(t.a1p, v[5], tol);
        EXPECT_NEAR(t.C1p, v[6], tol);
        EXPECT_NEAR(t.h1p, v[7], h1_tol);
        EXPECT_NEAR(t.hbar_p, v[8], 0.5 * (h1_tol + h2_tol));
        EXPECT_NEAR(t.G, v[9], tol);
        EXPECT_NEAR(t.T, v[10], tol);
        EXPECT_NEAR(t.SL, v[11], tol);
        EXPECT_NEAR(t.SC, v[12], tol);
        EXPECT_NEAR(t.SH, v[13], tol);
        EXPECT_NEAR(t.RT, v[14], tol);
        EXPECT_NEAR(t.dE, v[15], tol);
        EXPECT_NEAR(t.a2p, v[20], tol);
        EXPECT_NEAR(t.C2p, v[21], tol);
        double h2 = 0;
        ASSERT_TRUE(ss >> h2);
        EXPECT_NEAR(t.h2p, h2, h2_tol);
        // Swapping the pair changes nothing in ΔE.
        EXPECT_NEAR(delta_e2000({v[17], v[18], v[19]}, {v[2], v[3], v[4]}), v[15], tol);
        ++pairs;
    }
    EXPECT_EQ(pairs, 34);
}

}  // namespace
}  // namespace depict::color
