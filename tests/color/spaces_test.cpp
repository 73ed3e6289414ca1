#include "depict/color/spaces.h"

#include <gtest/gtest.h>

#include <cmath>

#include "depict/core/error.h"
#include "depict/core/rng.h"

namespace depict::color {
namespace {

void expect_near3(const dvec3& a, const dvec3& b, double tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Srgb, TransferFunctionIsContinuousAndInvertible) {
    // The two pieces of IEC 61966-2-1 meet at 0.04045 / 0.0031308.
    EXPECT_NEAR(srgb_to_linear(0.04045), 0.04045 / 12.92, 1e-7);
    EXPECT_NEAR(linear_to_srgb(0.0031308), 0.0031308 * 12.92, 1e-6);
    for (int i = 0; i <= 1000; ++i) {
        double v = i / 1000.0;
        EXPECT_NEAR(linear_to_srgb(srgb_to_linear(v)), v, 1e-12);
    }
    EXPECT_DOUBLE_EQ(srgb_to_linear(1.0), 1.0);
    EXPECT_DOUBLE_EQ(srgb_to_linear(0.0), 0.0);
}

TEST(Srgb, MatrixReproducesTheStandardLuminanceRowAndWhite) {
    // Y of the primaries: the Rec. 709 luma weights 0.2126, 0.7152, 0.0722 (IEC 61966-2-1).
    EXPECT_NEAR(linear_to_xyz({1, 0, 0}).y, 0.2126, 1e-4);
    EXPECT_NEAR(linear_to_xyz({0, 1, 0}).y, 0.7152, 1e-4);
    EXPECT_NEAR(linear_to_xyz({0, 0, 1}).y, 0.0722, 1e-4);
    expect_near3(linear_to_xyz({1, 1, 1}), d65_white(), 1e-12);
    // D65 chromaticity x = 0.3127, y = 0.3290.
    dvec3 w = d65_white();
    EXPECT_NEAR(w.x / (w.x + w.y + w.z), 0.3127, 1e-12);
    EXPECT_NEAR(w.y / (w.x + w.y + w.z), 0.3290, 1e-12);
}

TEST(Lab, WhiteBlackAndGreyAreNeutral) {
    expect_near3(srgb_to_lab({1, 1, 1}), {100, 0, 0}, 1e-9);
    expect_near3(srgb_to_lab({0, 0, 0}), {0, 0, 0}, 1e-9);
    dvec3 grey = srgb_to_lab({0.5, 0.5, 0.5});
    EXPECT_NEAR(grey.y, 0, 1e-9);
    EXPECT_NEAR(grey.z, 0, 1e-9);
    // Y = 0.18 (photographic mid grey) has L* = 116 * 0.18^(1/3) - 16.
    EXPECT_NEAR(xyz_to_lab(0.18 * d65_white()).x, 116 * std::cbrt(0.18) - 16, 1e-9);
    // Dark colours use the linear segment: L* = kappa * Y.
    EXPECT_NEAR(xyz_to_lab(0.001 * d65_white()).x, 24389.0 / 27.0 * 0.001, 1e-9);
}

TEST(RoundTrips, EverySpaceBackToSrgbTo1e9) {
    Rng rng(11);
    const Space spaces[] = {Space::Linear, Space::Xyz,    Space::Lab,    Space::Lch,   Space::Din99,
                            Space::Din99b, Space::Din99c, Space::Din99d, Space::Din99o};
    for (int i = 0; i < 2000; ++i) {
        dvec3 c(rng.uniform(), rng.uniform(), rng.uniform());
        for (Space s : spaces) {
            dvec3 back = convert(convert(c, Space::Srgb, s), s, Space::Srgb);
            ASSERT_NEAR(back.x, c.x, 1e-9) << space_name(s);
            ASSERT_NEAR(back.y, c.y, 1e-9) << space_name(s);
            ASSERT_NEAR(back.z, c.z, 1e-9) << space_name(s);
        }
    }
}

TEST(Lch, HueIsInDegreesAndWrapped) {
    dvec3 lch = lab_to_lch({50, 0, -10});
    EXPECT_NEAR(lch.y, 10, 1e-12);
    EXPECT_NEAR(lch.z, 270, 1e-12);
    expect_near3(lch_to_lab({60, 20, 90}), {60, 0, 20}, 1e-12);
}

TEST(Bradford, MapsWhiteToWhiteAndRoundTrips) {
    expect_near3(bradford_adapt(d65_white(), d65_white(), d50_white()), d50_white(), 1e-12);
    dvec3 x(0.3, 0.4, 0.2);
    expect_near3(
        bradford_adapt(bradford_adapt(x, d65_white(), d50_white()), d50_white(), d65_white()), x,
        1e-12);
}

// Reference values from the colour-science package's test suite (colour.models.din99), which
// implements Cui et al. (2002) and ASTM D2244-07 independently of depict.
TEST(Din99, MatchesPublishedReferenceValues) {
    expect_near3(lab_to_din99({41.52787529, 52.63858304, 26.92317922}, Din99Variant::Din99),
                 {53.22821988, 28.41634656, 3.89839552}, 1e-7);
    expect_near3(lab_to_din99({55.11636304, -41.08791787, 30.91825778}, Din99Variant::Din99),
                 {66.08943912, -17.35290106, 16.09690691}, 1e-7);
    expect_near3(lab_to_din99({29.80565520, 20.01830466, -48.34913874}, Din99Variant::Din99),
                 {40.71533366, 3.48714163, -21.45321411}, 1e-7);
    const dvec3 lab(55.11636304, -41.08791787, 30.91825778);
    expect_near3(lab_to_din99(lab, Din99Variant::Din99b), {59.12639059, -28.53302263, 18.11595447},
                 1e-7);
    expect_near3(lab_to_din99(lab, Din99Variant::Din99c), {58.95318981, -27.48315361, 19.43995694},
                 1e-7);
    expect_near3(lab_to_din99(lab, Din99Variant::Din99d), {58.86583159, -26.97194924, 20.57222052},
                 1e-7);
    const dvec3 lab99(66.08943912, -17.35290106, 16.09690691);
    expect_near3(din99_to_lab(lab99, Din99Variant::Din99b),
                 {62.34208624, -19.58921167, 20.42580918}, 1e-7);
    expect_near3(din99_to_lab(lab99, Din99Variant::Din99c),
                 {62.50915311, -19.97854178, 19.71543094}, 1e-7);
    expect_near3(din99_to_lab(lab99, Din99Variant::Din99d),
                 {62.59315213, -19.84954543, 18.67113788}, 1e-7);
}

TEST(Din99, DefinitionFromTheFormulas) {
    // DIN99: L99 = 105.509 ln(1 + 0.0158 L); for a neutral colour a99 = b99 = 0.
    expect_near3(lab_to_din99({50, 0, 0}, Din99Variant::Din99),
                 {105.509 * std::log(1 + 0.0158 * 50), 0, 0}, 1e-12);
    // On the e axis (b = a tan 16°, so f = 0): C99 = ln(1 + 0.045 G) / 0.045, hue 0.
    double a = 30 * std::cos(16 * M_PI / 180), b = 30 * std::sin(16 * M_PI / 180);
    expect_near3(lab_to_din99({50, a, b}, Din99Variant::Din99),
                 {105.509 * std::log(1 + 0.0158 * 50), std::log(1 + 0.045 * 30) / 0.045, 0}, 1e-9);
    // DIN99o (DIN 6176): same structure as DIN99b with C99o = ln(1 + 0.075 G) / 0.0435.
    dvec3 o = lab_to_lch(lab_to_din99({40, 20, -35}, Din99Variant::Din99o));
    dvec3 bb = lab_to_lch(lab_to_din99({40, 20, -35}, Din99Variant::Din99b));
    EXPECT_NEAR(o.x, bb.x, 1e-12);
    EXPECT_NEAR(o.z, bb.z, 1e-9);
    EXPECT_NEAR(o.y / bb.y, (1 / 0.0435) / 23.0, 1e-12);
    // kE divides lightness; kCH and kE divide chroma.
    dvec3 base = lab_to_din99({40, 20, -35}, Din99Variant::Din99);
    dvec3 k = lab_to_din99({40, 20, -35}, Din99Variant::Din99, 2.0, 1.5);
    EXPECT_NEAR(k.x, base.x / 2.0, 1e-12);
    EXPECT_NEAR(std::hypot(k.y, k.z), std::hypot(base.y, base.z) / 3.0, 1e-12);
}

TEST(Din99, CAndDModifyXBeforeCielab) {
    dvec3 xyz(0.3, 0.25, 0.4), w = d65_white();
    for (auto [v, m] : {std::pair{Din99Variant::Din99c, 0.1}, {Din99Variant::Din99d, 0.12}}) {
        dvec3 xm(xyz.x * (1 + m) - m * xyz.z, xyz.y, xyz.z), wm(w.x * (1 + m) - m * w.z, w.y, w.z);
        expect_near3(xyz_to_din99(xyz, v), lab_to_din99(xyz_to_lab(xm, wm), v), 1e-12);
        expect_near3(din99_to_xyz(xyz_to_din99(xyz, v), v), xyz, 1e-12);
    }
}

TEST(Hex, ParsesAndFormats) {
    expect_near3(parse_hex("#ff8000"), {1.0, 128 / 255.0, 0.0}, 1e-15);
    expect_near3(parse_hex("FF8000"), {1.0, 128 / 255.0, 0.0}, 1e-15);
    expect_near3(parse_hex("#f80"), {1.0, 136 / 255.0, 0.0}, 1e-15);
    EXPECT_EQ(to_hex({1.0, 128 / 255.0, 0.0}), "#ff8000");
    EXPECT_EQ(to_hex({1.5, -0.2, 0.5}), "#ff0080");
    EXPECT_THROW(parse_hex("#ff80"), InputError);
    EXPECT_THROW(parse_hex("#gg0000"), InputError);
    EXPECT_THROW(parse_hex(""), InputError);
}

TEST(Spaces, ParseNamesAndRejectUnknown) {
    EXPECT_EQ(parse_space("DIN99o"), Space::Din99o);
    EXPECT_EQ(parse_space("srgb"), Space::Srgb);
    try {
        parse_space("hsv");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("din99d"), std::string::npos);
    }
}

}  // namespace
}  // namespace depict::color
