// Hershey fonts from Debian's hershey-fonts-data.
#include <gtest/gtest.h>

#include <filesystem>

#include "depict/drawing/hershey.h"
#include "helpers.h"

namespace depict::drawing {
namespace {

TEST(HersheyData, EveryFontParses) {
    DEPICT_REQUIRE_DATA(dir, "deb/usr/share/hershey-fonts");
    int fonts = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.path().extension() != ".jhf") continue;
        HersheyFont f = read_jhf(e.path());
        EXPECT_GE(f.glyphs.size(), 20u) << e.path();
        ++fonts;
    }
    EXPECT_GE(fonts, 20);
}

TEST(HersheyData, RomanSimplexLetters) {
    DEPICT_REQUIRE_DATA(file, "deb/usr/share/hershey-fonts/rowmans.jhf");
    HersheyFont f = read_jhf(file);
    ASSERT_EQ(f.glyphs.size(), 96u);  // ASCII 32..127
    const HersheyGlyph& I = f.glyphs['I' - 32];
    ASSERT_EQ(I.strokes.size(), 1u);  // a single vertical stroke
    EXPECT_EQ(I.strokes[0].front().x, I.strokes[0].back().x);
    EXPECT_EQ(f.glyphs['H' - 32].strokes.size(), 3u);  // two posts and the bar
    Drawing d = layout_text(f, "IH", 32.0f);
    EXPECT_EQ(d.strokes.size(), 4u);
    // The H starts one I advance to the right.
    float i_adv = static_cast<float>(I.right - I.left);
    float h_left = 1e9f;
    for (std::size_t k = 1; k < d.strokes.size(); ++k)
        for (const auto& s : d.strokes[k].samples) h_left = std::min(h_left, s.position.x);
    EXPECT_GT(h_left, i_adv - 1.0f);
    EXPECT_GT(d.width, i_adv);
}

}  // namespace
}  // namespace depict::drawing
