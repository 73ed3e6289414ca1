// Recolouring: identity maps leave a picture as it was, the Monge–Kantorovich map carries one
// Gaussian onto the other (A Σ Aᵀ = Σ'), edits move exactly the prototype they name, transfer
// pairs prototypes by lightness rank, association weights are a partition of unity.
#include "depict/palette/recolor.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "depict/color/spaces.h"
#include "depict/core/error.h"
#include "depict/core/rng.h"
#include "depict/image/io.h"
#include "helpers.h"

namespace depict::palette {
namespace {

glm::vec4 lin(const char* hex) {
    return glm::vec4(glm::vec3(color::srgb_to_linear(color::parse_hex(hex))), 1.0f);
}
std::string hex_at(const image::Image& img, int x, int y) {
    return color::to_hex(color::linear_to_srgb(glm::dvec3(glm::vec3(img.at(x, y)))));
}
glm::dmat3 random_spd(Rng& rng) {
    glm::dmat3 m;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) m[c][r] = rng.uniform(-3, 3);
    return m * glm::transpose(m) + glm::dmat3(0.5);
}

TEST(Recolor, TransportMapCarriesOneGaussianOntoTheOther) {
    Rng rng(3);
    RecolorOptions o;
    o.min_variance = 1e-9;
    o.max_gain = 100;
    for (int i = 0; i < 20; ++i) {
        Prototype a, b;
        a.covariance = random_spd(rng);
        b.covariance = random_spd(rng);
        a.mean = glm::dvec3(rng.uniform(0, 100), rng.uniform(-50, 50), rng.uniform(-50, 50));
        b.mean = glm::dvec3(rng.uniform(0, 100), rng.uniform(-50, 50), rng.uniform(-50, 50));
        const GaussianMap m = transport_map(a, b, o);
        const glm::dmat3 pushed = m.A * a.covariance * glm::transpose(m.A);
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r)
                EXPECT_NEAR(pushed[c][r], b.covariance[c][r],
                            1e-6 * (1 + std::abs(b.covariance[c][r])));
        EXPECT_LT(glm::length(m.apply(a.mean) - b.mean), 1e-9);
        // The optimal map is symmetric positive definite.
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) EXPECT_NEAR(m.A[c][r], m.A[r][c], 1e-9);
    }
}

TEST(Recolor, AxesMapOfAPrototypeOntoItselfIsTheIdentity) {
    Rng rng(5);
    Prototype p;
    p.covariance = random_spd(rng);
    refresh_prototype(p, color::Space::Lab);
    const GaussianMap m = axes_map(p, p);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(m.A[c][r], c == r ? 1.0 : 0.0, 1e-9);
    Prototype q = p;
    apply_edit(q, color::Space::Lab, "scale=2");
    const GaussianMap s = axes_map(p, q);
    const glm::dvec3 v = p.axes[0];
    EXPECT_LT(glm::length(s.A * v - 2.0 * v), 1e-9);  // scaled along its own axes
}

TEST(Recolor, IdentityMapsLeaveThePictureUnchanged) {
    image::Image img = test::bands_image({"#0055a4", "#ffffff", "#ef4135"}, 8, 8);
    img.at(3, 3) = lin("#7a6b5c");  // a pixel far from every prototype
    const Extraction ex = extract_palette(img, PaletteOptions{});
    std::vector<GaussianMap> maps;
    for (const auto& p : ex.palette.prototypes) maps.push_back(axes_map(p, p));
    for (Association a : {Association::Soft, Association::Hard}) {
        RecolorOptions o;
        o.association = a;
        const image::Image out = recolor(img, ex.palette, maps, o);
        for (int y = 0; y < img.height(); ++y)
            for (int x = 0; x < img.width(); ++x) EXPECT_EQ(hex_at(out, x, y), hex_at(img, x, y));
    }
}

TEST(Recolor, EditMovesOnlyTheNamedPrototype) {
    const image::Image img = test::bands_image({"#0055a4", "#ffffff", "#ef4135"}, 8, 8);
    const Extraction ex = extract_palette(img, PaletteOptions{});
    Palette target = ex.palette;
    int blue = -1;
    for (std::size_t i = 0; i < target.prototypes.size(); ++i)
        if (target.prototypes[i].term == color::BasicTerm::Blue) blue = static_cast<int>(i);
    ASSERT_GE(blue, 0);
    apply_edit(target.prototypes[static_cast<std::size_t>(blue)], target.space, "hex=#20a040");
    std::vector<GaussianMap> maps;
    for (std::size_t i = 0; i < target.prototypes.size(); ++i)
        maps.push_back(axes_map(ex.palette.prototypes[i], target.prototypes[i]));
    const image::Image out = recolor(img, ex.palette, maps);
    EXPECT_EQ(hex_at(out, 2, 2), "#20a040");
    EXPECT_EQ(hex_at(out, 12, 2), "#ffffff");
    EXPECT_EQ(hex_at(out, 20, 2), "#ef4135");
}

TEST(Recolor, HueEditRotatesTheCentreAboutTheLightnessAxis) {
    Prototype p;
    p.mean = glm::dvec3(50, 30, 0);
    p.covariance = glm::dmat3(4.0);
    refresh_prototype(p, color::Space::Lab);
    apply_edit(p, color::Space::Lab, "hue=90");
    EXPECT_NEAR(p.mean.x, 50, 1e-9);
    EXPECT_NEAR(p.mean.y, 0, 1e-9);
    EXPECT_NEAR(p.mean.z, 30, 1e-9);
    apply_edit(p, color::Space::Lab, "shift=1,2,3");
    EXPECT_NEAR(p.mean.z, 33, 1e-9);
    for (const char* bad : {"hue", "hue=abc", "shift=1,2", "wobble=3", "scale=-1", "chroma=x"})
        EXPECT_THROW(apply_edit(p, color::Space::Lab, bad), InputError) << bad;
}

TEST(Recolor, TransferPairsPrototypesByLightnessRank) {
    const image::Image src = test::bands_image({"#202020", "#808080", "#e0e0e0"}, 8, 8);
    const image::Image ref = test::bands_image({"#f0d000", "#102080", "#c03020"}, 8, 8);
    const Palette ps = extract_palette(src, PaletteOptions{}).palette;
    const Palette pr = extract_palette(ref, PaletteOptions{}).palette;
    const auto partner = match_prototypes(ps, pr, Matching::Share);
    std::vector<GaussianMap> maps;
    for (std::size_t i = 0; i < ps.prototypes.size(); ++i)
        maps.push_back(
            transport_map(ps.prototypes[i], pr.prototypes[static_cast<std::size_t>(partner[i])]));
    const image::Image out = recolor(src, ps, maps);
    EXPECT_EQ(hex_at(out, 2, 2), "#102080");  // darkest to darkest
    EXPECT_EQ(hex_at(out, 10, 2), "#c03020");
    EXPECT_EQ(hex_at(out, 20, 2), "#f0d000");  // lightest to lightest
    const auto nearest = match_prototypes(ps, pr, Matching::Nearest);
    EXPECT_EQ(nearest.size(), 3u);
}

TEST(Recolor, AssociationWeightsArePartitionsOfUnity) {
    const Palette p = extract_palette(test::bands_image({"#0055a4", "#ffffff", "#ef4135"}, 8, 8),
                                      PaletteOptions{})
                          .palette;
    RecolorOptions o;
    for (const char* hex : {"#0055a4", "#808080", "#ff0000", "#123456"}) {
        const glm::dvec3 c = linear_to_space(color::srgb_to_linear(color::parse_hex(hex)), p.space);
        const auto w = associate(p, c, o);
        double sum = 0;
        for (double v : w) sum += v;
        EXPECT_NEAR(sum, 1.0, 1e-12) << hex;
    }
    o.association = Association::Hard;
    const auto w = associate(
        p, linear_to_space(color::srgb_to_linear(color::parse_hex("#e04030")), p.space), o);
    int ones = 0;
    for (std::size_t i = 0; i < w.size(); ++i)
        if (w[i] == 1.0) {
            ++ones;
            EXPECT_EQ(p.prototypes[i].term, color::BasicTerm::Red);
        }
    EXPECT_EQ(ones, 1);
}

TEST(Recolor, MismatchedMapsAndBadOptionsAreRejected) {
    const image::Image img = test::bands_image({"#0055a4", "#ffffff"}, 8, 8);
    const Palette p = extract_palette(img, PaletteOptions{}).palette;
    EXPECT_THROW(recolor(img, p, {}), InputError);
    std::vector<GaussianMap> maps(p.prototypes.size());
    RecolorOptions o;
    o.softness = 0;
    EXPECT_THROW(recolor(img, p, maps, o), InputError);
    o = {};
    o.max_gain = 0.5;
    EXPECT_THROW(recolor(img, p, maps, o), InputError);
}

}  // namespace
}  // namespace depict::palette
