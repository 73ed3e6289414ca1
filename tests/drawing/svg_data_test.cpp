// The SVG reader on real drawings: openclipart (Debian openclipart-svg) and the stroke-only icon
// sets lucide-static and feather-icons (npm). Expected stroke counts come from an independent
// count over the file text: one stroke per subpath of every stroked path, one per other shape.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "depict/drawing/svg.h"
#include "helpers.h"

namespace depict::drawing {
namespace {
namespace fs = std::filesystem;

// Strokes a file should give when every shape element whose attributes contain `stroked` is
// drawn. Plain string scanning (std::regex overflows its stack on long path data).
int expected_strokes(const std::string& text, const std::string& stroked) {
    int n = 0;
    for (std::size_t at = text.find('<'); at != std::string::npos; at = text.find('<', at + 1)) {
        std::size_t name_end = text.find_first_of(" \t\r\n/>", at + 1);
        if (name_end == std::string::npos) break;
        const std::string tag = text.substr(at + 1, name_end - at - 1);
        static const std::vector<std::string> shapes = {"path",    "line",     "rect",   "circle",
                                                        "ellipse", "polyline", "polygon"};
        if (std::find(shapes.begin(), shapes.end(), tag) == shapes.end()) continue;
        const std::string attrs = text.substr(name_end, text.find('>', name_end) - name_end);
        if (attrs.find(stroked) == std::string::npos) continue;
        if (tag != "path") {
            ++n;
            continue;
        }
        std::size_t d = attrs.find("d=\"");
        while (d != std::string::npos &&
               (d == 0 || !std::isspace(static_cast<unsigned char>(attrs[d - 1]))))
            d = attrs.find("d=\"", d + 1);  // not "id=" or "sodipodi:d="
        if (d == std::string::npos) continue;
        d -= 1;
        const std::string p = attrs.substr(d + 4, attrs.find('"', d + 4) - d - 4);
        // A subpath per moveto, and per drawing command right after a closepath (SVG 1.1
        // 8.3.3: it starts a new subpath at the closed one's start).
        for (std::size_t i = 0; i < p.size(); ++i) {
            n += (p[i] == 'M' || p[i] == 'm');
            if (p[i] == 'z' || p[i] == 'Z') {
                std::size_t j = p.find_first_not_of(" \t\n\r,", i + 1);
                n += j != std::string::npos && std::isalpha(static_cast<unsigned char>(p[j])) &&
                     p[j] != 'M' && p[j] != 'm';
            }
        }
    }
    return n;
}

void check_icon_set(const fs::path& dir, std::size_t at_least) {
    std::size_t files = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        if (e.path().extension() != ".svg") continue;
        ++files;
        const std::string text = test::read_text(e.path());
        SvgReport r;
        Drawing d = read_svg(e.path(), {}, &r);
        // Icons: the root sets stroke="currentColor" and fill="none": every shape is a stroke.
        EXPECT_EQ(static_cast<int>(d.strokes.size()), expected_strokes(text, "")) << e.path();
        EXPECT_EQ(r.fill_only_skipped, 0) << e.path();
        EXPECT_EQ(d.width, 24);
        auto b = d.bounds();
        EXPECT_TRUE(b.min.x >= -0.01f && b.max.x <= 24.01f) << e.path();
    }
    EXPECT_GE(files, at_least);
}

TEST(SvgData, LucideIconsLoadWithTheirStrokeCounts) {
    DEPICT_REQUIRE_DATA(dir, "npm/lucide-static/icons");
    check_icon_set(dir, 1000);
}

TEST(SvgData, FeatherIconsLoadWithTheirStrokeCounts) {
    DEPICT_REQUIRE_DATA(dir, "npm/feather-icons/dist/icons");
    check_icon_set(dir, 250);
}

TEST(SvgData, OpenclipartDrawingsLoadWithTheirStrokeCounts) {
    struct Case {
        const char* file;
        int fill_only;  // shapes with a fill and no stroke, counted by hand in the file
    };
    for (Case c : {Case{"animals/mammals/horses/cavallo_architetto_franc_02.svg", 10},
                   Case{"transportation/shelby_cobra_blueprint_i_01.svg", 2}}) {
        DEPICT_REQUIRE_DATA(path, std::string("deb/usr/share/openclipart/svg/") + c.file);
        const std::string text = test::read_text(path);
        SvgReport r;
        Drawing d = read_svg(path, {}, &r);
        // These files style every shape inline: stroked ones name a stroke colour.
        int want = expected_strokes(text, "stroke:#");
        EXPECT_GT(want, 100) << c.file;
        EXPECT_EQ(static_cast<int>(d.strokes.size()), want) << c.file;
        EXPECT_EQ(r.fill_only_skipped, c.fill_only) << c.file;
        auto b = d.bounds();
        EXPECT_GE(b.min.x, 0.0f);
        EXPECT_LE(b.max.x, d.width);
        EXPECT_LE(b.max.y, d.height);
    }
}

}  // namespace
}  // namespace depict::drawing
