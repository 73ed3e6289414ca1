// The fuzzy basic-colour-term model: memberships are a partition of unity, the survey centroids
// name themselves, and the canonical CSS colours of each term get that term.
#include "depict/color/terms.h"

#include <gtest/gtest.h>

#include <numeric>

#include "depict/core/error.h"

namespace depict::color {
namespace {

TEST(ColorTerms, MembershipsArePartitionsOfUnity) {
    for (int r = 0; r <= 255; r += 51)
        for (int g = 0; g <= 255; g += 51)
            for (int b = 0; b <= 255; b += 51) {
                const auto mu = term_memberships(srgb_to_lab(dvec3(r, g, b) / 255.0));
                const double sum = std::accumulate(mu.begin(), mu.end(), 0.0);
                EXPECT_NEAR(sum, 1.0, 1e-12);
                for (double m : mu) EXPECT_TRUE(m >= 0.0 && m <= 1.0);
            }
}

TEST(ColorTerms, CentroidsHaveFullMembershipInTheirTerm) {
    for (int i = 0; i < kBasicTermCount; ++i) {
        const auto t = static_cast<BasicTerm>(i);
        const auto mu = term_memberships(srgb_to_lab(parse_hex(term_centroid_hex(t))));
        EXPECT_NEAR(mu[i], 1.0, 1e-9) << term_name(t);
        EXPECT_EQ(dominant_term(mu), t);
    }
}

TEST(ColorTerms, CanonicalCssColoursGetTheirTerm) {
    // CSS Color 4 keywords whose names are the basic terms (or, for brown and purple, their
    // common exemplars), independent of the survey the model is built on.
    const std::pair<const char*, BasicTerm> cases[] = {
        {"#ff0000", BasicTerm::Red},    {"#008000", BasicTerm::Green},
        {"#0000ff", BasicTerm::Blue},   {"#ffff00", BasicTerm::Yellow},
        {"#808080", BasicTerm::Grey},   {"#ffa500", BasicTerm::Orange},
        {"#8b4513", BasicTerm::Brown},  {"#ffc0cb", BasicTerm::Pink},
        {"#800080", BasicTerm::Purple}, {"#0a0a0a", BasicTerm::Black},
        {"#fafafa", BasicTerm::White},
    };
    for (const auto& [hex, term] : cases)
        EXPECT_EQ(term_name(dominant_term(srgb_to_lab(parse_hex(hex)))), term_name(term)) << hex;
}

TEST(ColorTerms, DarkShadesKeepTheirTerm) {
    // Olives and dark greens are green, not brown; a dark red is red and a navy blue, blue —
    // the shades a one-centroid-per-term model gave to a neighbour (its names in the comments).
    // The hues: #324610 and #3c4d03 (the survey's "dark olive green") are yellow-greens of
    // lightness 27–30 (CIELAB hue 110–115°, brown's centroid is at 70°).
    const std::pair<const char*, BasicTerm> cases[] = {
        {"#324610", BasicTerm::Green},  // was brown
        {"#3c4d03", BasicTerm::Green},  // was brown
        {"#556b2f", BasicTerm::Green},  // CSS darkolivegreen
        {"#645403", BasicTerm::Brown},  // the survey's "olive brown" stays brown
        {"#800000", BasicTerm::Red},    // CSS maroon, was brown
        {"#000080", BasicTerm::Blue},   // CSS navy, was purple
        {"#006400", BasicTerm::Green},  // CSS darkgreen
    };
    for (const auto& [hex, term] : cases)
        EXPECT_EQ(term_name(dominant_term(srgb_to_lab(parse_hex(hex)))), term_name(term)) << hex;
    // Every prototype names its own term with full membership.
    for (const TermPrototype& p : term_prototypes()) {
        const auto mu = term_memberships(srgb_to_lab(parse_hex(p.hex)));
        EXPECT_NEAR(mu[static_cast<std::size_t>(p.term)], 1.0, 1e-9) << p.survey_name;
    }
}

TEST(ColorTerms, SimilarityIsOneForEqualColoursAndLowAcrossTerms) {
    const auto red = term_memberships(srgb_to_lab(parse_hex("#e50000")));
    const auto blue = term_memberships(srgb_to_lab(parse_hex("#0343df")));
    EXPECT_NEAR(term_similarity(red, red), 1.0, 1e-12);
    EXPECT_LT(term_similarity(red, blue), 0.2);
    EXPECT_NEAR(term_similarity(red, blue), term_similarity(blue, red), 1e-15);
}

TEST(ColorTerms, NamesParseBackAndBadNamesAreRejected) {
    for (int i = 0; i < kBasicTermCount; ++i)
        EXPECT_EQ(parse_term(term_name(static_cast<BasicTerm>(i))), static_cast<BasicTerm>(i));
    EXPECT_EQ(parse_term("Gray"), BasicTerm::Grey);
    EXPECT_THROW(parse_term("turquoise"), InputError);
}

}  // namespace
}  // namespace depict::color
