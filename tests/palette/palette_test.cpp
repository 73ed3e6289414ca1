// Palette extraction on synthetic pictures whose regions are known: exact prototypes, the
// three-colour flag at every tolerance (ch. 11.5), ramps ordered along the ramp, thin regions
// dropped by the disc test, noise that adds no prototype, background, --max-colors, terms.
#include "depict/palette/palette.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "depict/color/difference.h"
#include "depict/color/spaces.h"
#include "depict/core/error.h"
#include "depict/core/rng.h"
#include "depict/palette/palette_io.h"
#include "helpers.h"

namespace depict::palette {
namespace {

glm::vec4 lin(const char* hex, float a = 1.0f) {
    const glm::dvec3 l = color::srgb_to_linear(color::parse_hex(hex));
    return glm::vec4(glm::vec3(l), a);
}

glm::dvec3 in_space(const std::string& hex, color::Space s) {
    return linear_to_space(color::srgb_to_linear(color::parse_hex(hex)), s);
}

const std::vector<std::string> kFlag = {"#0055a4", "#ffffff", "#ef4135"};

TEST(Palette, FlagGivesItsThreeColoursAtEveryTolerance) {
    const image::Image flag = test::bands_image(kFlag, 30, 40);
    for (double t : {1.0, 3.0, 5.0, 10.0, 20.0}) {
        PaletteOptions o;
        o.tolerance = t;
        const Extraction ex = extract_palette(flag, o);
        ASSERT_EQ(ex.palette.prototypes.size(), 3u) << "t = " << t;
        for (const std::string& c : kFlag) {
            const glm::dvec3 want = in_space(c, o.space);
            double best = 1e9;
            for (const auto& p : ex.palette.prototypes)
                best = std::min(best, glm::length(p.mean - want));
            EXPECT_LT(best, 1e-3) << c << " t = " << t;
        }
        for (const auto& p : ex.palette.prototypes) {
            EXPECT_NEAR(p.share, 1.0 / 3.0, 1e-12);
            EXPECT_EQ(p.pixels, 30 * 40);
            EXPECT_LT(p.variances[0], 1e-6);  // a flat colour has no spread
        }
        EXPECT_NEAR(ex.mean_delta_e, 0.0, 1e-4);
    }
}

TEST(Palette, EveryKernelMetricAndSpeedupRecoversExactColours) {
    const std::vector<std::string> colors = {"#204060", "#c08040", "#40a040", "#e0e0d0"};
    const image::Image img = test::bands_image(colors, 12, 16);
    for (const char* metric : {"lab", "din99", "din99b", "din99c", "din99d", "din99o"})
        for (Kernel k : {Kernel::Flat, Kernel::Epanechnikov})
            for (Speedup s : {Speedup::None, Speedup::Trajectory}) {
                PaletteOptions o;
                o.space = parse_palette_space(metric);
                o.mean_shift.kernel = k;
                o.mean_shift.speedup = s;
                const Extraction ex = extract_palette(img, o);
                ASSERT_EQ(ex.palette.prototypes.size(), colors.size()) << metric;
                for (const auto& p : ex.palette.prototypes) {
                    double best = 1e9;
                    for (const std::string& c : colors)
                        best = std::min(
                            best, color::delta_e76(p.lab, color::srgb_to_lab(color::parse_hex(c))));
                    EXPECT_LT(best, 1e-3) << metric;
                }
            }
}

TEST(Palette, RampGivesPrototypesOrderedAlongIt) {
    // Blue to green, as in Fig. 11.10.
    const glm::dvec3 a = color::srgb_to_lab(color::parse_hex("#1040c0"));
    const glm::dvec3 b = color::srgb_to_lab(color::parse_hex("#20b040"));
    image::Image img(300, 24);
    for (int x = 0; x < img.width(); ++x) {
        const glm::dvec3 lab = glm::mix(a, b, x / (img.width() - 1.0));
        const glm::vec4 c(glm::vec3(color::srgb_to_linear(color::lab_to_srgb(lab))), 1.0f);
        for (int y = 0; y < img.height(); ++y) img.at(x, y) = c;
    }
    PaletteOptions o;
    o.tolerance = 5;
    const Extraction ex = extract_palette(img, o);
    auto protos = ex.palette.prototypes;
    ASSERT_GE(protos.size(), 3u);
    std::sort(protos.begin(), protos.end(),
              [](const Prototype& p, const Prototype& q) { return p.centroid.x < q.centroid.x; });
    const glm::dvec3 dir = glm::normalize(b - a);
    for (std::size_t i = 1; i < protos.size(); ++i)
        EXPECT_GT(glm::dot(protos[i].lab - protos[i - 1].lab, dir), 0.0) << i;
    // Every prototype is elongated along the ramp: its main axis, in Lab, near the ramp's.
    for (const auto& p : protos) {
        if (p.pixels < 200) continue;
        const glm::dvec3 ax = space_to_lab(p.mean + p.axes[0], o.space) - p.lab;
        EXPECT_GT(std::abs(glm::dot(glm::normalize(ax), dir)), 0.8);
    }
}

TEST(Palette, DiscTestKeepsRegionsAsWideAsSigmaD) {
    // Hand-made label images: the exact disc definition (unit squares covering an open disc).
    auto seg_of = [](const std::vector<std::string>& rows) {
        Segmentation s;
        s.height = static_cast<int>(rows.size());
        s.width = static_cast<int>(rows[0].size());
        int regions = 0;
        for (const auto& r : rows)
            for (char c : r) {
                s.label.push_back(c - '0');
                regions = std::max(regions, c - '0' + 1);
            }
        s.region_size.assign(static_cast<std::size_t>(regions), 0);
        for (int l : s.label) ++s.region_size[static_cast<std::size_t>(l)];
        s.region_kept.assign(static_cast<std::size_t>(regions), 1);
        return s;
    };
    // Region 1: a 3×3 block; region 2: a 2-pixel stripe; region 3: a 2×2 block.
    Segmentation s = seg_of({"0000000000", "0111022000", "0111022033", "0111022033", "0000022000"});
    EXPECT_EQ(denoise(s, 3.0), 1);  // only the 3×3 block holds a disc of diameter 3
    EXPECT_TRUE(s.region_kept[1]);
    EXPECT_FALSE(s.region_kept[2]);
    EXPECT_FALSE(s.region_kept[3]);
    s = seg_of({"0000000000", "0111022000", "0111022033", "0111022033", "0000022000"});
    denoise(s, 2.0);  // diameter 2: a 2×2 block holds it, centred on its middle corner
    EXPECT_TRUE(s.region_kept[1]);
    EXPECT_TRUE(s.region_kept[2]);
    EXPECT_TRUE(s.region_kept[3]);
    s = seg_of({"0000000000", "0111022000", "0111022033", "0111022033", "0000022000"});
    denoise(s, 3.01);  // just over 3: the 3×3 block no longer holds it
    EXPECT_FALSE(s.region_kept[1]);
}

// A 60×40 red field with a 2-pixel blue stripe at x = 10 and a 5-pixel green one at x = 30.
image::Image striped_field() {
    image::Image img(60, 40, lin("#c03030"));
    for (int y = 0; y < 40; ++y) {
        for (int x = 10; x < 12; ++x) img.at(x, y) = lin("#3030c0");
        for (int x = 30; x < 35; ++x) img.at(x, y) = lin("#30c030");
    }
    return img;
}

TEST(Palette, RegionsThinnerThanSigmaDAreDropped) {
    // A red field with a 2-pixel blue stripe (dropped at σd = 3) and a 5-pixel green stripe.
    const image::Image img = striped_field();
    PaletteOptions o;
    const Extraction ex = extract_palette(img, o);
    ASSERT_EQ(ex.palette.prototypes.size(), 2u);
    for (const auto& p : ex.palette.prototypes) EXPECT_NE(color::term_name(p.term), "blue");
    EXPECT_EQ(ex.kept_pixels, 60 * 40 - 2 * 40);
    o.mean_shift.sigma_d = 2;  // now the stripe is as wide as σd
    EXPECT_EQ(extract_palette(img, o).palette.prototypes.size(), 3u);
}

TEST(Palette, NoiseOnFlatRegionsAddsNoPrototype) {
    image::Image img = test::bands_image({"#5080b0", "#d0a060"}, 40, 40);
    Rng rng(7);
    for (auto& px : img.pixels()) {
        // ±1.5 sRGB codes of uniform noise per channel: well under σr once averaged.
        for (int c = 0; c < 3; ++c) {
            const double s = color::linear_to_srgb(px[c]) + (rng.uniform() - 0.5) * 3.0 / 255.0;
            px[c] = static_cast<float>(color::srgb_to_linear(std::clamp(s, 0.0, 1.0)));
        }
    }
    PaletteOptions o;
    const Extraction ex = extract_palette(img, o);
    EXPECT_EQ(ex.palette.prototypes.size(), 2u);
    EXPECT_GT(static_cast<double>(ex.kept_pixels) / static_cast<double>(ex.valid_pixels), 0.9);
    for (const auto& p : ex.palette.prototypes) EXPECT_NEAR(p.share, 0.5, 0.05);
}

TEST(Palette, SharesSumToOneAndKeptPixelsStayWithinReach) {
    image::Image img =
        test::bands_image({"#102030", "#304050", "#506070", "#708090", "#90a0b0"}, 8, 20);
    PaletteOptions o;
    o.tolerance = 8;
    const Extraction ex = extract_palette(img, o);
    double sum = 0;
    for (const auto& p : ex.palette.prototypes) sum += p.share;
    EXPECT_NEAR(sum, 1.0, 1e-12);
    // Each region of interest belongs to a prototype whose converged mode lies within the
    // tolerance of the region's own mode (the grouping radius is t/2 around a seed's mode,
    // and mean shift moves a mode by at most t per step towards denser colours).
    const auto& seg = ex.segmentation;
    for (std::size_t r = 0; r < seg.region_mode.size(); ++r) {
        if (!seg.region_kept[r]) continue;
        const auto& p = ex.palette.prototypes[static_cast<std::size_t>(ex.region_prototype[r])];
        EXPECT_LE(glm::length(p.mean - seg.region_mode[r]), 2 * ex.tolerance_used);
    }
}

TEST(Palette, BackgroundByAlphaOrColourIsIgnored) {
    image::Image img = test::bands_image({"#ffffff", "#c02020", "#2020c0"}, 20, 20);
    for (int y = 0; y < 20; ++y)
        for (int x = 40; x < 60; ++x) img.at(x, y).a = 0.0f;  // the blue band is transparent
    PaletteOptions o;
    Extraction ex = extract_palette(img, o);
    EXPECT_EQ(ex.palette.prototypes.size(), 2u);
    EXPECT_EQ(ex.valid_pixels, 40 * 20);
    o.background = color::parse_hex("#ffffff");
    ex = extract_palette(img, o);
    ASSERT_EQ(ex.palette.prototypes.size(), 1u);
    EXPECT_EQ(color::term_name(ex.palette.prototypes[0].term), "red");
    EXPECT_EQ(ex.pixel_prototype[0], -1);
}

TEST(Palette, MaxColorsRaisesTheTolerance) {
    image::Image img = test::bands_image(
        {"#806040", "#846848", "#886c50", "#a08060", "#a48468", "#404080"}, 10, 12);
    PaletteOptions o;
    o.tolerance = 1;
    EXPECT_EQ(extract_palette(img, o).palette.prototypes.size(), 6u);
    o.max_colors = 3;
    const Extraction ex = extract_palette(img, o);
    EXPECT_LE(ex.palette.prototypes.size(), 3u);
    EXPECT_GT(ex.tolerance_used, 1.0);
    EXPECT_TRUE(ex.max_colors_reached);
}

// The mean CIEDE2000 from every pixel of `img` to its nearest colour of `ex`, computed here
// from the sRGB the palette writes (as bench/palette_score does).
double mean_de2000_to_nearest(const image::Image& img, const Extraction& ex) {
    double sum = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            const glm::vec4 p = img.at(x, y);
            const glm::dvec3 lab =
                color::convert(glm::dvec3(p.r, p.g, p.b), color::Space::Linear, color::Space::Lab);
            double best = 1e300;
            for (const auto& q : ex.palette.prototypes)
                best = std::min(best, color::delta_e2000(lab, color::srgb_to_lab(q.srgb)));
            sum += best;
        }
    return sum / (static_cast<double>(img.width()) * img.height());
}

TEST(Palette, MaxColorsFitsTheColoursThatStandForThePicture) {
    // A red field, a green stripe, and a 2-pixel blue stripe that no region of interest holds
    // (σd = 3): the thesis' prototypes leave it out; three colours fitted to the picture take
    // it, each exactly, with its share of the pixels.
    const image::Image img = striped_field();
    PaletteOptions o;
    o.max_colors = 3;
    o.fit_max_colors = false;
    const Extraction thesis = extract_palette(img, o);
    ASSERT_EQ(thesis.palette.prototypes.size(), 2u);
    o.fit_max_colors = true;
    const Extraction fit = extract_palette(img, o);
    ASSERT_EQ(fit.palette.prototypes.size(), 3u);
    const std::vector<std::pair<std::string, double>> expect = {
        {"#c03030", (60.0 - 7) / 60}, {"#30c030", 5.0 / 60}, {"#3030c0", 2.0 / 60}};
    for (std::size_t k = 0; k < 3; ++k) {
        const Prototype& p = fit.palette.prototypes[k];  // most pixels first
        EXPECT_LT(glm::distance(p.mean, in_space(expect[k].first, o.space)), 0.01) << k;
        EXPECT_NEAR(p.share, expect[k].second, 1e-9) << k;
        EXPECT_LT(p.variances.x, 1e-6) << k;  // flat colours: no spread
    }
    EXPECT_EQ(color::term_name(fit.palette.prototypes[2].term), "blue");
    EXPECT_LT(mean_de2000_to_nearest(img, fit), 0.01);
    EXPECT_GT(mean_de2000_to_nearest(img, thesis), 0.5);
    EXPECT_NEAR(fit.mean_delta_e2000, mean_de2000_to_nearest(img, fit), 0.01);
    // Every pixel painted with its nearest colour.
    for (std::size_t i = 0; i < fit.pixel_prototype.size(); ++i) {
        const int x = static_cast<int>(i % 60);
        const int want = x >= 10 && x < 12 ? 2 : x >= 30 && x < 35 ? 1 : 0;
        ASSERT_EQ(fit.pixel_prototype[i], want) << i;
    }
}

TEST(Palette, MaxColorsFitIsNeverWorseThanThePrototypes) {
    // Smooth ramps and noise: whatever the picture, the fitted palette's mean ΔE2000 to the
    // nearest colour is at most the raised tolerance's.
    Rng rng(3);
    image::Image img(64, 48);
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            const float u = static_cast<float>(x) / 63.0f, v = static_cast<float>(y) / 47.0f;
            const float n = static_cast<float>(rng.uniform(-0.03, 0.03));
            img.at(x, y) = glm::vec4(glm::clamp(glm::vec3(u * u + n, v * (1 - u) + n, 0.3f + n),
                                                glm::vec3(0), glm::vec3(1)),
                                     1.0f);
        }
    for (int n : {2, 4, 7}) {
        PaletteOptions o;
        o.max_colors = n;
        o.fit_max_colors = false;
        const double thesis = mean_de2000_to_nearest(img, extract_palette(img, o));
        o.fit_max_colors = true;
        const Extraction fit = extract_palette(img, o);
        EXPECT_LE(fit.palette.prototypes.size(), static_cast<std::size_t>(n));
        EXPECT_LE(mean_de2000_to_nearest(img, fit), thesis + 1e-9) << n;
        double shares = 0;
        for (const auto& p : fit.palette.prototypes) shares += p.share;
        EXPECT_NEAR(shares, 1.0, 1e-9);
    }
}

TEST(Palette, KeepTermsApartUsesTheFuzzySimilarity) {
    // Ch. 11.5: the term similarity S constrains the clustering, not hard dominant-term
    // classes. Walk from the red to the orange centroid: two colours just either side of the
    // point where the dominant term changes are alike (S ≥ 0.5) and merge though their terms
    // differ; the two centroids (S low) never merge, at any tolerance; a stricter
    // --term-similarity splits the close pair too.
    const glm::dvec3 red = color::srgb_to_lab(color::parse_hex("#e50000"));
    const glm::dvec3 orange = color::srgb_to_lab(color::parse_hex("#f97306"));
    double cut = 0;
    for (double s = 0; s <= 1.0; s += 0.001)
        if (color::dominant_term(glm::mix(red, orange, s)) == color::BasicTerm::Orange) {
            cut = s;
            break;
        }
    ASSERT_GT(cut, 0.0);
    auto lab_at = [&](double s) { return glm::mix(red, orange, std::clamp(s, 0.0, 1.0)); };
    auto hex_at = [&](double s) { return color::to_hex(color::lab_to_srgb(lab_at(s))); };
    auto similarity = [&](double s1, double s2) {
        return color::term_similarity(color::term_memberships(lab_at(s1)),
                                      color::term_memberships(lab_at(s2)));
    };
    const double close1 = cut - 0.06, close2 = cut + 0.06;  // apart in stage 1 (σr)
    ASSERT_NE(color::dominant_term(lab_at(close1)), color::dominant_term(lab_at(close2)));
    ASSERT_GE(similarity(close1, close2), 0.5);
    ASSERT_LT(similarity(0.0, 1.0), 0.5);
    auto count = [&](double s1, double s2, bool apart, double min_s) {
        const std::string h1 = hex_at(s1), h2 = hex_at(s2);
        image::Image img = test::bands_image({h1.c_str(), h2.c_str()}, 20, 20);
        PaletteOptions o;
        o.tolerance = 60;
        o.keep_terms_apart = apart;
        o.term_similarity = min_s;
        return extract_palette(img, o).palette.prototypes.size();
    };
    EXPECT_EQ(count(0.0, 1.0, false, 0.5), 1u);  // the tolerance alone merges them
    EXPECT_EQ(count(0.0, 1.0, true, 0.5), 2u);
    EXPECT_EQ(count(close1, close2, true, 0.5), 1u) << "hard term classes would split them";
    EXPECT_EQ(count(close1, close2, true, 0.999), 2u);
}

TEST(Palette, DeterministicAndDownscaledPastTheLimit) {
    image::Image img(90, 70);
    for (int y = 0; y < 70; ++y)
        for (int x = 0; x < 90; ++x)
            img.at(x, y) = glm::vec4(x / 90.0f, y / 70.0f, ((x / 15 + y / 10) % 3) / 2.0f, 1.0f);
    PaletteOptions o;
    auto a = extraction_json(extract_palette(img, o), "x");
    auto b = extraction_json(extract_palette(img, o), "x");
    EXPECT_EQ(a.dump(), b.dump());
    o.max_pixels = 1000;
    const Extraction small = extract_palette(img, o);
    EXPECT_LE(static_cast<long long>(small.features.width) * small.features.height, 1000);
    EXPECT_NEAR(static_cast<double>(small.features.width) / small.features.height, 90.0 / 70.0,
                0.05);
}

TEST(Palette, BadInputsAreRejected) {
    PaletteOptions o;
    const image::Image flag = test::bands_image(kFlag, 10, 10);
    o.tolerance = 0;
    EXPECT_THROW(extract_palette(flag, o), InputError);
    o.tolerance = -1;
    EXPECT_THROW(extract_palette(flag, o), InputError);
    o = {};
    o.mean_shift.sigma_d = 0;
    EXPECT_THROW(extract_palette(flag, o), InputError);
    o = {};
    o.mean_shift.sigma_r = std::nan("");
    EXPECT_THROW(extract_palette(flag, o), InputError);
    o = {};
    EXPECT_THROW(extract_palette(image::Image(1, 1), o), InputError);  // no region of interest
    EXPECT_THROW(extract_palette(image::Image(8, 8, glm::vec4(0)), o), InputError);  // transparent
    EXPECT_THROW(parse_palette_space("ciede2000"), InputError);
    o.mean_shift.sigma_d = 1;  // a 1×1 picture has its one-pixel region at σd = 1
    EXPECT_EQ(extract_palette(image::Image(1, 1), o).palette.prototypes.size(), 1u);
}

TEST(PaletteIo, JsonRoundTripAndErrorsNameThePath) {
    const Extraction ex = extract_palette(test::bands_image(kFlag, 10, 10), PaletteOptions{});
    const std::string text = palette_json(ex.palette).dump();
    const Palette back = parse_palette_json(text, "p.json");
    ASSERT_EQ(back.prototypes.size(), 3u);
    EXPECT_EQ(back.space, ex.palette.space);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_LT(glm::length(back.prototypes[i].mean - ex.palette.prototypes[i].mean), 1e-9);
        EXPECT_EQ(color::to_hex(back.prototypes[i].srgb),
                  color::to_hex(ex.palette.prototypes[i].srgb));
    }
    // An edited hex wins over the stale mean.
    auto j = nlohmann::json::parse(text);
    j["prototypes"][0]["hex"] = "#00ff00";
    const Palette edited = parse_palette_json(j.dump(), "p.json");
    EXPECT_EQ(color::to_hex(edited.prototypes[0].srgb), "#00ff00");
    auto expect_error = [](const std::string& doc, const std::string& part) {
        try {
            parse_palette_json(doc, "p.json");
            ADD_FAILURE() << "no error for " << doc;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    };
    expect_error("{", "not JSON");
    expect_error("{\"prototypes\": []}", "space");
    expect_error("{\"space\": \"din99b\", \"prototypes\": []}", "prototypes");
    expect_error("{\"space\": \"xyz\", \"prototypes\": [{\"hex\": \"#fff\"}]}", "space");
    expect_error("{\"space\": \"lab\", \"prototypes\": [{\"mean\": [1, 2]}]}",
                 "prototypes[0].mean");
    expect_error("{\"space\": \"lab\", \"prototypes\": [{\"hex\": \"#zzz\"}]}",
                 "prototypes[0].hex");
    expect_error(
        "{\"space\": \"lab\", \"prototypes\": [{\"lab\": [50, 0, 0], \"covariance\": "
        "[[1,2,0],[0,1,0],[0,0,1]]}]}",
        "symmetric");
    expect_error("{\"space\": \"lab\", \"prototypes\": [{\"share\": 1}]}", "needs a mean");
}

TEST(PaletteIo, GplAndCssListEveryPrototype) {
    const Extraction ex = extract_palette(test::bands_image(kFlag, 10, 10), PaletteOptions{});
    const std::string gpl = palette_gpl(ex.palette, "flag");
    EXPECT_EQ(gpl.rfind("GIMP Palette\nName: flag\n", 0), 0u);
    EXPECT_NE(gpl.find("255 255 255"), std::string::npos);
    EXPECT_NE(gpl.find("  0  85 164"), std::string::npos);
    const std::string css = palette_css(ex.palette);
    EXPECT_NE(css.find("--palette-3: "), std::string::npos);
    EXPECT_NE(css.find("#ef4135"), std::string::npos);
}

}  // namespace
}  // namespace depict::palette
