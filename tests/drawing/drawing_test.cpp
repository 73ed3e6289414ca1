// The Drawing model, .scap input (on the 54 real sketches in shared/data/sketches), SVG output
// and cairo rasterising.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "depict/core/error.h"
#include "depict/drawing/hershey.h"
#include "depict/drawing/raster.h"
#include "depict/drawing/scap.h"
#include "depict/drawing/svg.h"
#include "helpers.h"

namespace depict::drawing {
namespace {
namespace fs = std::filesystem;


TEST(Scap, ParsesStrokesWidthsAndClusters) {
    Drawing d = parse_scap(
        "#100 50\n@2\n{\n\t#1 7\n\t1 2 0.5\n\t3 4 0\n}\n{\n#2 7\n@3\n5 5\n6 6\n}\n", "t.scap");
    EXPECT_EQ(d.width, 100);
    EXPECT_EQ(d.height, 50);
    ASSERT_EQ(d.strokes.size(), 2u);
    EXPECT_EQ(d.strokes[0].id, 1);
    EXPECT_EQ(d.strokes[0].cluster, 7);
    EXPECT_EQ(d.strokes[0].samples[0].width, 2.0f);  // the file's default thickness
    EXPECT_EQ(d.strokes[0].samples[0].pressure, 0.5f);
    EXPECT_EQ(d.strokes[1].samples[1].width, 3.0f);  // the stroke's own thickness
    EXPECT_NEAR(d.strokes[0].arc_length(), std::sqrt(8.0f), 1e-6f);
}

TEST(Scap, CommentedSamplesAreIgnored) {
    Drawing d = parse_scap("#10 10\n{\n#1 1\n1 2\n#\t5 5 0\n3 4\n}\n#\t9 9 0\n", "t.scap");
    ASSERT_EQ(d.strokes.size(), 1u);
    EXPECT_EQ(d.strokes[0].samples.size(), 2u);
}

TEST(Scap, SplitRecordsAfterTheStrokes) {
    Drawing d = parse_scap("#10 10\n{\n#1 1\n1 2\n3 4\n}\n#1 [0, 26) --> #177\n", "t.scap");
    ASSERT_EQ(d.splits.size(), 1u);
    EXPECT_EQ(d.splits[0].source, 1);
    EXPECT_EQ(d.splits[0].begin, 0);
    EXPECT_EQ(d.splits[0].end, 26);
    EXPECT_EQ(d.splits[0].result, 177);
}

TEST(Scap, BadInputsNameTheLine) {
    auto line_of = [](const std::string& text) -> int {
        try {
            parse_scap(text, "bad.scap");
        } catch (const InputError& e) {
            return e.line();
        }
        return -1;
    };
    EXPECT_EQ(line_of(""), 0);
    EXPECT_EQ(line_of("#0 10\n"), 1);
    EXPECT_EQ(line_of("#10 10\n{\n#1 1\n1 2\n"), 4);  // ends inside a stroke
    EXPECT_EQ(line_of("#10 10\n{\n#1 1\nnan 2\n}\n"), 4);
    EXPECT_EQ(line_of("#10 10\n1 2\n"), 2);  // a sample outside a stroke
    EXPECT_EQ(line_of("#10 10\n}\n"), 2);
    EXPECT_EQ(line_of("#10 10\n{\n#1 1\n1e30 2\n}\n"), 4);                // absurd coordinate
    EXPECT_EQ(line_of("#10 10\n{\n#1 1\n1 2\n}\n#1 [0, 3 --> #2\n"), 6);  // bad split record
}

TEST(Scap, AllRealSketchesLoadWithEveryStroke) {
    DEPICT_REQUIRE_SKETCHES(sketches);
    int files = 0;
    for (const auto& e : fs::directory_iterator(sketches)) {
        if (e.path().extension() != ".scap") continue;
        Drawing d = read_scap(e.path());
        // Independent count: the '{' … '}' blocks of the file holding at least one sample line
        // (Pig02fxd01 has one empty stroke, which is dropped).
        std::ifstream in(e.path());
        std::string line;
        std::size_t blocks = 0;
        int in_block = -1;
        while (std::getline(in, line)) {
            auto a = line.find_first_not_of(" \t\r");
            if (a == std::string::npos) continue;
            char c = line[a];
            if (c == '{')
                in_block = 0;
            else if (c == '}')
                blocks += in_block > 0, in_block = -1;
            else if (in_block >= 0 && c != '#' && c != '@')
                ++in_block;
        }
        EXPECT_EQ(d.strokes.size(), blocks) << e.path();
        EXPECT_GT(d.width, 0.0f);
        for (const auto& s : d.strokes) EXPECT_GE(s.cluster, 0) << e.path();
        ++files;
    }
    EXPECT_GE(files, 50);  // 53 sketches in shared/data/sketches
}

TEST(Stroke, BoundsAndPolyline) {
    Stroke s;
    EXPECT_TRUE(s.bounds().empty);
    s.samples = {{{3, 4}}, {{-1, 7}}, {{5, -2}}};
    Bounds2 b = s.bounds();
    EXPECT_FALSE(b.empty);
    EXPECT_EQ(b.min, glm::vec2(-1, -2));
    EXPECT_EQ(b.max, glm::vec2(5, 7));
    EXPECT_EQ(s.polyline().size(), 3u);
    s.closed = true;
    ASSERT_EQ(s.polyline().size(), 4u);
    EXPECT_EQ(s.polyline().back(), glm::vec2(3, 4));
}

TEST(Svg, OnePathPerStrokeInLayersWithTheViewBox) {
    Drawing d;
    d.width = 40, d.height = 30;
    for (int i = 0; i < 3; ++i) {
        Stroke s;
        s.category = i < 2 ? "ink" : "";
        for (int k = 0; k < 4; ++k)
            s.samples.push_back({{float(k), float(i)}, 2.0f, 0.0f, {1, 0, 0, 0.5f}});
        d.strokes.push_back(s);
    }
    std::string svg = write_svg(d);
    EXPECT_NE(svg.find("viewBox=\"0 0 40 30\""), std::string::npos);
    EXPECT_NE(svg.find("inkscape:label=\"ink\""), std::string::npos);
    std::regex path_re("<path ");
    EXPECT_EQ(std::distance(std::sregex_iterator(svg.begin(), svg.end(), path_re),
                            std::sregex_iterator()),
              3);
    EXPECT_NE(svg.find("stroke=\"#ff0000\" stroke-opacity=\"0.5\" stroke-width=\"2\""),
              std::string::npos);
    EXPECT_NE(svg.find("stroke-linecap=\"round\""), std::string::npos);
}

TEST(Raster, AHorizontalLineCoversItsWidth) {
    Drawing d;
    d.width = 100, d.height = 100;
    Stroke s;
    s.samples = {{{10, 50}, 6.0f, 0, {0, 0, 0, 1}}, {{90, 50}, 6.0f, 0, {0, 0, 0, 1}}};
    d.strokes.push_back(s);
    image::Image img = rasterize(d);
    ASSERT_EQ(img.width(), 100);
    EXPECT_LT(img.at(50, 49).r, 0.01f);  // inside the 6-unit line (y 47..53)
    EXPECT_LT(img.at(50, 51).r, 0.01f);
    EXPECT_GT(img.at(50, 44).r, 0.99f);  // outside
    EXPECT_GT(img.at(50, 56).r, 0.99f);
    EXPECT_LT(img.at(8, 50).r, 0.01f);  // the round cap reaches 3 units past the end
    EXPECT_GT(img.at(4, 50).r, 0.99f);
    // Scaled to 200 wide: the same picture at twice the size.
    RasterOptions o;
    o.width = 200;
    image::Image big = rasterize(d, o);
    EXPECT_EQ(big.height(), 200);
    EXPECT_LT(big.at(100, 99).r, 0.01f);
    EXPECT_GT(big.at(100, 89).r, 0.99f);
}

TEST(Raster, VaryingWidthIsHonoured) {
    Drawing d;
    d.width = 100, d.height = 40;
    Stroke s;
    for (int k = 0; k <= 10; ++k)
        s.samples.push_back({{10.0f + 8.0f * k, 20}, 1.0f + 1.5f * k, 0, {0, 0, 0, 1}});
    d.strokes.push_back(s);
    image::Image img = rasterize(d);
    auto thickness = [&](int x) {
        int n = 0;
        for (int y = 0; y < 40; ++y) n += img.at(x, y).r < 0.5f;
        return n;
    };
    EXPECT_LT(thickness(15), thickness(85) - 8);
}

}  // namespace
}  // namespace depict::drawing

namespace depict::drawing {
namespace {

// One glyph for the space and one for '!': a vertical stroke and a dot (pen up between).
const char* kTinyFont = "   32  1JZ\n  714  9MWRFRT RRYQZR[SZRY\n";

TEST(Hershey, ParsesPenUpsAndMargins) {
    HersheyFont f = parse_jhf(kTinyFont, "t.jhf");
    ASSERT_EQ(f.glyphs.size(), 2u);
    EXPECT_EQ(f.glyphs[0].right - f.glyphs[0].left, 'Z' - 'J');
    ASSERT_EQ(f.glyphs[1].strokes.size(), 2u);
    EXPECT_EQ(f.glyphs[1].strokes[0].size(), 2u);
    EXPECT_EQ(f.glyphs[1].strokes[0][0], glm::ivec2(0, 'F' - 'R'));
    Drawing d = layout_text(f, "! !\n!", 64.0f);
    EXPECT_EQ(d.strokes.size(), 6u);
    EXPECT_NEAR(d.height, 2 * 40 * 2.0f, 1e-4f);  // two lines at scale 2
}

TEST(Hershey, BadFontsNameTheLine) {
    auto line_of = [](const std::string& t) {
        try {
            parse_jhf(t, "bad.jhf");
        } catch (const InputError& e) {
            return e.line();
        }
        return -1;
    };
    EXPECT_EQ(line_of(""), 0);
    EXPECT_EQ(line_of("   32  1JZ\nabc\n"), 2);
    EXPECT_EQ(line_of("  714  9MWRFRT\n"), 1);  // fewer vertices than announced
    EXPECT_EQ(line_of("  714  xMWRFRT RRYQZR[SZRY\n"), 1);
}

}  // namespace
}  // namespace depict::drawing
