// Palettes of real pictures from Debian packages (opencv-doc's starry_night.jpg, skimage's
// astronaut, coffee and chelsea): deterministic, shares summing to 1, every kept pixel within
// reach of its prototype, and the mean colour difference reported.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <glm/geometric.hpp>

#include "depict/image/io.h"
#include "depict/palette/palette.h"
#include "depict/palette/palette_io.h"
#include "helpers.h"

namespace depict::palette {
namespace {

void check_picture(const std::string& rel) {
    DEPICT_REQUIRE_DATA(file, rel);
    const image::Image img = image::read_image(file);
    PaletteOptions o;
    o.tolerance = 4;
    const Extraction ex = extract_palette(img, o);
    ASSERT_FALSE(ex.palette.prototypes.empty());
    double sum = 0;
    for (const auto& p : ex.palette.prototypes) {
        sum += p.share;
        EXPECT_GT(p.pixels, 0);
        for (int k = 0; k < 3; ++k) EXPECT_GE(p.variances[k], 0.0);
    }
    EXPECT_NEAR(sum, 1.0, 1e-9);
    // Within the tolerance's reach: a region's mode climbs (mean shift of bandwidth t over the
    // kept modes, weighted by size; recomputed here by brute force) to within t/2 of its
    // prototype's mode.
    const auto& seg = ex.segmentation;
    const double t = ex.tolerance_used;
    std::vector<glm::dvec3> modes;
    std::vector<double> weights;
    std::vector<std::size_t> regions;
    for (std::size_t r = 0; r < seg.region_mode.size(); ++r)
        if (seg.region_kept[r]) {
            modes.push_back(seg.region_mode[r]);
            weights.push_back(seg.region_size[r]);
            regions.push_back(r);
        }
    const std::size_t step = std::max<std::size_t>(1, modes.size() / 300);
    for (std::size_t k = 0; k < modes.size(); k += step) {
        glm::dvec3 x = modes[k];
        for (int it = 0; it < 200; ++it) {
            glm::dvec3 acc(0);
            double w = 0;
            for (std::size_t j = 0; j < modes.size(); ++j)
                if (glm::length(modes[j] - x) <= t) {
                    acc += weights[j] * modes[j];
                    w += weights[j];
                }
            const glm::dvec3 nx = acc / w;
            const bool done = glm::length(nx - x) < 1e-3 * t;
            x = nx;
            if (done) break;
        }
        const auto& p =
            ex.palette.prototypes[static_cast<std::size_t>(ex.region_prototype[regions[k]])];
        ASSERT_LE(glm::length(p.mode - x), 0.5 * t + 0.01 * t) << rel << " region " << regions[k];
    }
    long long kept = 0;
    for (std::size_t i = 0; i < seg.label.size(); ++i) {
        const int l = seg.label[i];
        if (l < 0 || !seg.region_kept[static_cast<std::size_t>(l)]) continue;
        ++kept;
        ASSERT_EQ(ex.pixel_prototype[i], ex.region_prototype[static_cast<std::size_t>(l)]);
    }
    EXPECT_EQ(kept, ex.kept_pixels);
    // Every visible pixel has a prototype.
    for (std::size_t i = 0; i < seg.label.size(); ++i)
        if (ex.features.valid[i]) {
            ASSERT_GE(ex.pixel_prototype[i], 0);
        }
    EXPECT_GT(ex.mean_delta_e, 0.0);
    EXPECT_LT(ex.mean_delta_e, 3 * (o.tolerance + o.mean_shift.sigma_r));
    std::printf(
        "%s: %zu prototypes, %d regions of interest of %d, coverage %.1f%%, mean ΔE %.2f "
        "(ΔE2000 %.2f)\n",
        rel.c_str(), ex.palette.prototypes.size(), ex.kept_regions, ex.regions,
        100.0 * static_cast<double>(ex.kept_pixels) / static_cast<double>(ex.valid_pixels),
        ex.mean_delta_e, ex.mean_delta_e2000);
    // Deterministic: same bytes.
    auto a = extraction_json(ex, "x"), b = extraction_json(extract_palette(img, o), "x");
    EXPECT_EQ(a.dump(), b.dump());
}

TEST(PaletteData, StarryNight) {
    check_picture("deb/usr/share/doc/opencv-doc/examples/data/starry_night.jpg");
}
TEST(PaletteData, Astronaut) {
    check_picture("deb/usr/lib/python3/dist-packages/skimage/data/astronaut.png");
}
TEST(PaletteData, Coffee) {
    check_picture("deb/usr/lib/python3/dist-packages/skimage/data/coffee.png");
}
TEST(PaletteData, Chelsea) {
    check_picture("deb/usr/lib/python3/dist-packages/skimage/data/chelsea.png");
}

}  // namespace
}  // namespace depict::palette

namespace depict::palette {
namespace {

TEST(PaletteData, VectorPathsGiveTheSameBits) {
    DEPICT_REQUIRE_DATA(file, "deb/usr/lib/python3/dist-packages/skimage/data/astronaut.png");
    const image::Image img = image::read_image(file);
    PaletteOptions o;
    const FeatureImage f = to_features(img, o);
    set_simd_path(0);
    const Segmentation portable = mean_shift_segment(f, o.mean_shift);
    set_simd_path(1);
    const Segmentation fast = mean_shift_segment(f, o.mean_shift);
    set_simd_path(-1);
    ASSERT_EQ(portable.pixel_mode.size(), fast.pixel_mode.size());
    EXPECT_EQ(0, std::memcmp(portable.pixel_mode.data(), fast.pixel_mode.data(),
                             portable.pixel_mode.size() * sizeof(glm::vec3)));
    EXPECT_EQ(portable.label, fast.label);
}

}  // namespace
}  // namespace depict::palette
