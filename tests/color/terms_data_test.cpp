// The term centroids are the xkcd colour survey's, as matplotlib distributes them (Debian
// python3-matplotlib, gathered by scripts/test-data.sh).
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace depict::color
