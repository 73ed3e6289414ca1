// The term centroids are the xkcd colour survey's, as matplotlib distributes them (Debian
// python3-matplotlib, gathered by scripts/test-data.sh).
#include <gtest/gtest.h>

#include <iostream>
#include <regex>

#include "depict/color/terms.h"
#include "helpers.h"

namespace depict::color {
namespace {

TEST(ColorTermsData, CentroidsMatchMatplotlibXkcdColors) {
    DEPICT_REQUIRE_DATA(file, "deb/usr/lib/python3/dist-packages/matplotlib/_color_data.py");
    const std::string text = test::read_text(file);
    const auto start = text.find("XKCD_COLORS");
    ASSERT_NE(start, std::string::npos);
    const std::string xkcd = text.substr(start);
    for (int i = 0; i < kBasicTermCount; ++i) {
        const auto t = static_cast<BasicTerm>(i);
        const std::regex entry("'" + term_name(t) + "':\\s*'(#[0-9a-fA-F]{6})'");
        std::smatch m;
        ASSERT_TRUE(std::regex_search(xkcd, m, entry)) << term_name(t);
        EXPECT_EQ(m[1].str(), std::string(term_centroid_hex(t))) << term_name(t);
    }
}

TEST(ColorTermsData, PrototypesMatchMatplotlibXkcdColors) {
    DEPICT_REQUIRE_DATA(file, "deb/usr/lib/python3/dist-packages/matplotlib/_color_data.py");
    const std::string text = test::read_text(file);
    const std::string xkcd = text.substr(text.find("XKCD_COLORS"));
    for (const TermPrototype& p : term_prototypes()) {
        const std::regex entry("'" + std::string(p.survey_name) + "':\\s*'(#[0-9a-fA-F]{6})'");
        std::smatch m;
        ASSERT_TRUE(std::regex_search(xkcd, m, entry)) << p.survey_name;
        EXPECT_EQ(m[1].str(), std::string(p.hex)) << p.survey_name;
    }
}

TEST(ColorTermsData, CssNamedColoursAreNamedByTheirLastWord) {
    // A held-out reference: the CSS Color 4 named colours (W3C, §6.1; as matplotlib's
    // CSS4_COLORS) whose names end in a basic term — "darkolivegreen", "midnightblue",
    // "saddlebrown" — named by that term. The model is built on another source (the xkcd
    // survey); some CSS names are poor colour names ("aliceblue" is nearly white, "orangered"
    // red-orange), so the bar is a share: at least 78 % (61 of 77 are named so, 79 %; the
    // single-centroid model named 52, 68 %).
    DEPICT_REQUIRE_DATA(file, "deb/usr/lib/python3/dist-packages/matplotlib/_color_data.py");
    const std::string text = test::read_text(file);
    std::string css = text.substr(text.find("CSS4_COLORS"));
    css = css.substr(0, css.find('}'));
    const std::regex entry("'([a-z]+)':\\s*'(#[0-9A-Fa-f]{6})'");
    int named = 0, right = 0;
    for (std::sregex_iterator it(css.begin(), css.end(), entry), end; it != end; ++it) {
        const std::string name = (*it)[1].str(), hex = (*it)[2].str();
        for (int i = 0; i < kBasicTermCount; ++i) {
            std::string term = term_name(static_cast<BasicTerm>(i));
            bool ends = name.size() >= term.size() &&
                        name.compare(name.size() - term.size(), term.size(), term) == 0;
            if (!ends && term == "grey")
                ends = name.size() >= 4 && name.compare(name.size() - 4, 4, "gray") == 0;
            if (!ends) continue;
            ++named;
            const BasicTerm got = dominant_term(srgb_to_lab(parse_hex(hex)));
            right += got == static_cast<BasicTerm>(i);
            if (got != static_cast<BasicTerm>(i))
                std::cout << name << " " << hex << " named " << term_name(got) << "\n";
            break;
        }
    }
    EXPECT_GT(named, 70);
    EXPECT_GE(right, 0.78 * named) << right << " of " << named;
}

}  // namespace
}  // namespace depict::color
