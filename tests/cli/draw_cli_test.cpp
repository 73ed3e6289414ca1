// End-to-end tests of `depict draw` (SVG, .scap and Hershey input; PNG and SVG output) and
// `depict lines`, bad inputs included: exit code 2, the problem named, nothing written, inputs
// untouched.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "depict/drawing/svg.h"
#include "depict/image/image.h"
#include "depict/image/io.h"
#include "helpers.h"

namespace depict {
namespace {
namespace fs = std::filesystem;

TEST(CliDraw, SvgInToPngAndSvgOutWithOutlines) {
    test::TempDir dir;
    const std::string svg =
        "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 50 40'>"
        "<path d='M5 5 C20 30 30 -10 45 35' stroke='red' stroke-width='3' fill='none'/>"
        "<rect x='2' y='2' width='10' height='10' fill='blue'/></svg>";
    test::write_text(dir / "in.svg", svg);
    auto png = test::run_cli({"draw", (dir / "in.svg").string(), "-o", (dir / "o.png").string(),
                              "--size", "100x80", "--json"});
    ASSERT_EQ(png.code, 0) << png.err;
    EXPECT_NE(png.out.find("\"fill_only_skipped\": 1"), std::string::npos) << png.out;
    image::Image img = image::read_image(dir / "o.png");
    EXPECT_EQ(img.width(), 100);
    EXPECT_EQ(img.at(20, 5), glm::vec4(1.0f));  // the fill-only rect is skipped
    auto fills = test::run_cli({"draw", (dir / "in.svg").string(), "-o", (dir / "f.svg").string(),
                                "--fills", "outline", "--json"});
    ASSERT_EQ(fills.code, 0) << fills.err;
    EXPECT_NE(fills.out.find("\"strokes\": 2"), std::string::npos) << fills.out;
    auto outline = test::run_cli({"draw", (dir / "in.svg").string(), "-o",
                                  (dir / "out.svg").string(), "--width-style", "outline"});
    ASSERT_EQ(outline.code, 0) << outline.err;
    const std::string text = test::read_text(dir / "out.svg");
    EXPECT_NE(text.find("stroke=\"none\""), std::string::npos);
    EXPECT_NE(text.find("data-centerline"), std::string::npos);
    // The outlined file reads back as the same strokes.
    auto a = drawing::read_svg(dir / "in.svg"), b = drawing::read_svg(dir / "out.svg");
    ASSERT_EQ(a.strokes.size(), b.strokes.size());
    EXPECT_EQ(a.strokes[0].samples.size(), b.strokes[0].samples.size());
    EXPECT_EQ(test::read_text(dir / "in.svg"), svg);
}

TEST(CliDraw, BadSvgInputsExitWith2AndWriteNothing) {
    test::TempDir dir;
    test::write_text(dir / "empty.svg", "");
    test::write_text(dir / "broken.svg",
                     "<svg xmlns='http://www.w3.org/2000/svg'>\n<path d='M0 0'\n");
    test::write_text(
        dir / "badpath.svg",
        "<svg xmlns='http://www.w3.org/2000/svg'>\n\n<path d='M0 0 L 1' stroke='#000'/></svg>");
    test::write_text(dir / "unit.svg",
                     "<svg xmlns='http://www.w3.org/2000/svg' width='3parsecs'/>");
    test::write_text(dir / "ok.svg", "<svg xmlns='http://www.w3.org/2000/svg'/>");
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const std::string out = (dir / "o.png").string();
    for (const Case& c : {
             Case{{"draw", (dir / "empty.svg").string(), "-o", out}, "empty.svg: empty file"},
             Case{{"draw", (dir / "broken.svg").string(), "-o", out},
                  "broken.svg:2: malformed XML"},
             Case{{"draw", (dir / "badpath.svg").string(), "-o", out},
                  "badpath.svg:3: <path>: path data"},
             Case{{"draw", (dir / "unit.svg").string(), "-o", out}, "unknown unit 'parsecs'"},
             Case{{"draw", (dir / "ok.svg").string(), "-o", out, "--width-style", "fat"},
                  "--width-style"},
             Case{{"draw", (dir / "ok.svg").string(), "-o", out, "--fills", "paint"}, "--fills"},
             Case{{"draw", (dir / "ok.svg").string(), "-o", out, "--tolerance", "0"},
                  "--tolerance"},
             Case{{"draw", (dir / "ok.svg").string(), "-o", (dir / "ok.svg").string()},
                  "refusing to overwrite an input"},
         }) {
        const int before = test::count_files(dir.path());
        auto r = test::run_cli(c.args);
        EXPECT_EQ(r.code, 2) << c.message << ": " << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        EXPECT_EQ(test::count_files(dir.path()), before);
    }
    EXPECT_EQ(test::read_text(dir / "ok.svg"), "<svg xmlns='http://www.w3.org/2000/svg'/>");
}

TEST(CliLines, SvgWithLayersPngAndFrames) {
    test::TempDir dir;
    auto r = test::run_cli({"lines", "builtin:cube", "-o", (dir / "c.svg").string(), "--size",
                            "320x240", "--hidden", "keep", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string svg = test::read_text(dir / "c.svg");
    EXPECT_NE(svg.find("inkscape:label=\"cube\""), std::string::npos);
    EXPECT_NE(svg.find("inkscape:label=\"hidden/cube\""), std::string::npos);
    drawing::Drawing d = drawing::read_svg(dir / "c.svg");
    EXPECT_EQ(d.width, 320);
    int crease = 0, sil = 0;
    for (const auto& s : d.strokes) {
        crease += s.nature == drawing::Nature::Crease && s.category == "cube";
        sil += s.nature == drawing::Nature::Silhouette && s.category == "cube";
    }
    EXPECT_EQ(crease, 3);  // the three edges inside the outline
    EXPECT_GE(sil, 1);
    auto png = test::run_cli({"lines", "builtin:torus", "-o", (dir / "t.png").string(), "--size",
                              "160x120", "--frames", "2", "--kinds", "silhouette"});
    ASSERT_EQ(png.code, 0) << png.err;
    EXPECT_TRUE(fs::exists(dir / "t_0000.png"));
    EXPECT_TRUE(fs::exists(dir / "t_0001.png"));
    EXPECT_EQ(image::read_image(dir / "t_0001.png").width(), 160);
    // Same command, same bytes.
    for (const char* f : {"a.svg", "b.svg"})
        ASSERT_EQ(
            test::run_cli({"lines", "builtin:torus", "-o", (dir / f).string(), "--size", "200x150"})
                .code,
            0);
    EXPECT_EQ(test::read_text(dir / "a.svg"), test::read_text(dir / "b.svg"));
}

TEST(CliLines, BadInputsExitWith2WriteNothingAndKeepInputs) {
    test::TempDir dir;
    test::write_text(dir / "notes.txt", "not a mesh\n");
    test::write_text(dir / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const std::string tri = test::read_text(dir / "tri.obj");
    const std::string out = (dir / "o.svg").string();
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    for (const Case& c : {
             Case{{"lines", (dir / "missing.obj").string(), "-o", out}, "no such file"},
             Case{{"lines", (dir / "notes.txt").string(), "-o", out}, "notes.txt"},
             Case{{"lines", "builtin:cube", "-o", out, "--kinds", "silhouette,outline"},
                  "unknown line kind 'outline'"},
             Case{{"lines", "builtin:cube", "-o", out, "--hidden", "ghost"}, "--hidden"},
             Case{{"lines", "builtin:cube", "-o", out, "--crease-angle", "400"}, "--crease-angle"},
             Case{{"lines", "builtin:cube", "-o", out, "--size", "0x5"}, "--size"},
             Case{{"lines", "builtin:cube", "-o", out, "--view", "0,0,0"}, "--view"},
             Case{{"lines", "builtin:cube", "-o", out, "--width", "-1"}, "--width"},
             Case{{"lines", "builtin:cube", "-o", (dir / "o.pdf").string()}, ".svg or .png"},
             Case{{"lines", "builtin:cube", "-o", (dir / "no/dir/o.svg").string()},
                  "does not exist"},
             Case{{"lines", (dir / "tri.obj").string(), "-o", (dir / "tri.obj").string()},
                  ".svg or .png"},
         }) {
        const int before = test::count_files(dir.path());
        auto r = test::run_cli(c.args);
        EXPECT_EQ(r.code, 2) << c.message << ": " << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        EXPECT_EQ(test::count_files(dir.path()), before);
    }
    EXPECT_EQ(test::read_text(dir / "tri.obj"), tri);
}

}  // namespace
}  // namespace depict

namespace depict {
namespace {

// A drawing made for the test, so it runs without the shared sketches: two groups 80 apart,
// each of six gently curved strokes at offsets 0, 1, 6, 7, 18 and 19 (canvas units) across
// the line, each shifted a little along it. Their known structure: at ε = 4 the pairs 1 apart
// merge (3 lines a group), at ε = 8 also the pairs 6 apart (0, 1, 6, 7 together; 18, 19 stay
// 11 away: 2 lines), at ε = 16 the rest (15 apart: 1 line). The data-cluster ids are the
// ε = 8 grouping, so the adjusted Rand index at ε = 8 is 1 when the clustering is right.
std::string layered_drawing_svg() {
    std::string svg =
        "<svg xmlns='http://www.w3.org/2000/svg' width='300' height='200' "
        "viewBox='0 0 300 200'>\n";
    int truth = 0;
    for (float y0 : {40.0f, 120.0f}) {
        const float offsets[] = {0, 1, 6, 7, 18, 19};
        for (int k = 0; k < 6; ++k) {
            const float shift = (k % 2 == 0 ? -3.0f : 3.0f);
            std::string d;
            for (float x = 20; x <= 260.0f + 0.5f; x += 5.0f) {
                const float y = y0 + offsets[k] + 4.0f * std::sin((x + shift) / 40.0f);
                d += (d.empty() ? "M" : " L") + std::to_string(x + shift) + " " + std::to_string(y);
            }
            svg += "<path d='" + d +
                   "' stroke='black' stroke-width='1' fill='none' data-cluster='" +
                   std::to_string(truth + (k < 4 ? 0 : 1)) + "'/>\n";
        }
        truth += 2;
    }
    return svg + "</svg>\n";
}

TEST(CliSimplify, SvgReportClustersLodAndOversketch) {
    test::TempDir dir;
    const fs::path sketch = dir / "layers.svg";
    test::write_text(sketch, layered_drawing_svg());
    const std::string original = test::read_text(sketch);
    auto r = test::run_cli({"simplify", sketch.string(), "-o", (dir / "s.svg").string(),
                            "--epsilon", "8", "--clusters", (dir / "c.svg").string(), "--report",
                            (dir / "r.json").string(), "--width-from-hull"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto report = nlohmann::json::parse(test::read_text(dir / "r.json"));
    const auto& level = report["levels"][0];
    EXPECT_EQ(level["input_lines"].get<int>(), 12);
    EXPECT_EQ(level["output_lines"].get<int>(), 4);  // the data-cluster groups
    EXPECT_NEAR(level["adjusted_rand_index"].get<double>(), 1.0, 1e-9);
    EXPECT_NEAR(level["purity"].get<double>(), 1.0, 1e-9);
    // Each output line lists the input ids of one group: 0-3, 4-5, 6-9, 10-11.
    std::set<std::vector<int>> groups;
    for (const auto& ids : level["output_line_input_ids"]) {
        std::vector<int> v = ids.get<std::vector<int>>();
        std::sort(v.begin(), v.end());
        groups.insert(v);
    }
    EXPECT_EQ(groups, (std::set<std::vector<int>>{{0, 1, 2, 3}, {4, 5}, {6, 7, 8, 9}, {10, 11}}));
    EXPECT_LT(level["length_out"].get<double>(), level["length_in"].get<double>() / 2.5);
    drawing::Drawing out = drawing::read_svg(dir / "s.svg");
    ASSERT_EQ(out.strokes.size(), 4u);
    // --width-from-hull: the groups of four are about 7 thick (offsets 0 to 7), the pairs 1.
    std::vector<float> widths;
    for (const auto& s : out.strokes) widths.push_back(s.samples[s.samples.size() / 2].width);
    std::sort(widths.begin(), widths.end());
    EXPECT_LT(widths[1], 2.5f);
    EXPECT_GT(widths[2], 5.0f);
    EXPECT_LT(widths[3], 8.0f);
    // --clusters: the input again, each stroke with its cluster.
    drawing::Drawing clusters = drawing::read_svg(dir / "c.svg");
    ASSERT_EQ(clusters.strokes.size(), 12u);
    for (int g = 0; g < 2; ++g) {
        EXPECT_EQ(clusters.strokes[6 * g].cluster, clusters.strokes[6 * g + 3].cluster);
        EXPECT_EQ(clusters.strokes[6 * g + 4].cluster, clusters.strokes[6 * g + 5].cluster);
        EXPECT_NE(clusters.strokes[6 * g].cluster, clusters.strokes[6 * g + 4].cluster);
    }
    // A level-of-detail series, each level from the previous one: 6, 4 and 2 lines.
    auto lod = test::run_cli({"simplify", sketch.string(), "-o", (dir / "lod.svg").string(),
                              "--lod", "4,8,16", "--json"});
    ASSERT_EQ(lod.code, 0) << lod.err;
    std::vector<std::size_t> counts;
    for (const char* f : {"lod_0000.svg", "lod_0001.svg", "lod_0002.svg"})
        counts.push_back(drawing::read_svg(dir / f).strokes.size());
    EXPECT_EQ(counts, (std::vector<std::size_t>{6, 4, 2}));
    // Over-sketching: a new stroke along the lower line of the first group merges into it; one
    // far from every line stays a line of its own.
    test::write_text(dir / "new.svg",
                     "<svg xmlns='http://www.w3.org/2000/svg' width='300' height='200'>"
                     "<path d='M60 59 L200 59' stroke='black' fill='none'/>"
                     "<path d='M60 190 L200 190' stroke='black' fill='none'/></svg>");
    auto os = test::run_cli({"oversketch", (dir / "s.svg").string(), (dir / "new.svg").string(),
                             "-o", (dir / "o.svg").string(), "-e", "8"});
    ASSERT_EQ(os.code, 0) << os.err;
    EXPECT_EQ(drawing::read_svg(dir / "o.svg").strokes.size(), out.strokes.size() + 1);
    // Same command, same bytes; the input untouched.
    for (const char* f : {"a.svg", "b.svg"})
        ASSERT_EQ(
            test::run_cli({"simplify", sketch.string(), "-o", (dir / f).string(), "-e", "6"}).code,
            0);
    EXPECT_EQ(test::read_text(dir / "a.svg"), test::read_text(dir / "b.svg"));
    EXPECT_EQ(test::read_text(sketch), original);
}

TEST(CliSimplify, LevelsOfDetailKeepTheUsersLists) {
    // Lines A, B, A 4 apart (A and B two user lists): one pass at ε = 10 merges the A lines and
    // keeps B; the series 2, 10 must give the same 2 lines at its second level.
    test::TempDir dir;
    test::write_text(dir / "aba.svg",
                     "<svg xmlns='http://www.w3.org/2000/svg' width='300' height='200'>"
                     "<path d='M20 100 L280 100' stroke='black' fill='none'/>"
                     "<path d='M20 104 L280 104' stroke='black' fill='none'/>"
                     "<path d='M60 108 L200 108' stroke='black' fill='none'/></svg>");
    test::write_text(dir / "lists.json", R"({"categories": {"A": [0, 2], "B": [1]}})");
    const std::string in = (dir / "aba.svg").string();
    auto one = test::run_cli({"simplify", in, "-o", (dir / "one.svg").string(), "-e", "10",
                              "--categories", (dir / "lists.json").string()});
    ASSERT_EQ(one.code, 0) << one.err;
    EXPECT_EQ(drawing::read_svg(dir / "one.svg").strokes.size(), 2u);
    auto lod = test::run_cli({"simplify", in, "-o", (dir / "lod.svg").string(), "--lod", "2,10",
                              "--categories", (dir / "lists.json").string()});
    ASSERT_EQ(lod.code, 0) << lod.err;
    EXPECT_EQ(drawing::read_svg(dir / "lod_0000.svg").strokes.size(), 3u);
    EXPECT_EQ(drawing::read_svg(dir / "lod_0001.svg").strokes.size(), 2u);
}

TEST(CliSimplify, BadInputsExitWith2AndWriteNothing) {
    test::TempDir dir;
    test::write_text(dir / "empty.svg",
                     "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 10 10'/>");
    test::write_text(
        dir / "one.svg",
        "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 100 100'><path d='M10 10 L90 90' "
        "stroke='black'/></svg>");
    const std::string one = (dir / "one.svg").string(), out = (dir / "o.svg").string();
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    for (const Case& c : {
             Case{{"simplify", (dir / "empty.svg").string(), "-o", out, "-e", "2"}, "no strokes"},
             Case{{"simplify", one, "-o", out, "-e", "0"}, "must be > 0"},
             Case{{"simplify", one, "-o", out, "-e", "-1"}, "must be > 0"},
             Case{{"simplify", one, "-o", out, "-e", "5000"}, "larger than the drawing"},
             Case{{"simplify", one, "-o", out, "-e", "8px"}, "is not a number (or auto)"},
             Case{{"simplify", one, "-o", out, "-e", "fine"}, "is not a number (or auto)"},
             Case{{"simplify", one, "-o", out, "-e", "5", "--lod", "4,8"}, "not both"},
             Case{{"simplify", one, "-o", out, "--corner-angle", "0"}, "--corner-angle"},
             Case{{"simplify", one, "-o", out, "--corner-angle", "200"}, "--corner-angle"},
             Case{{"simplify", one, "-o", out, "--overlap-turn", "-1"}, "--overlap-turn"},
             Case{{"simplify", one, "-o", out, "--crossing-angle", "91"}, "--crossing-angle"},
             Case{{"simplify", one, "-o", out, "--crossing-angle", "-2"}, "--crossing-angle"},
             Case{{"simplify", one, "-o", out, "--cover-angle", "-1"}, "--cover-angle"},
             Case{{"simplify", one, "-o", out, "--cover-angle", "120"}, "--cover-angle"},
             Case{{"simplify", one, "-o", out, "-e", "5", "--strategy", "median"}, "strategy"},
             Case{{"simplify", one, "-o", out, "-e", "5", "--category-by", "mood"},
                  "--category-by"},
             Case{{"simplify", one, "-o", out, "-e", "5", "--attribute", "smell"}, "--attribute"},
             Case{{"simplify", one, "-o", out, "--lod", "8,4"}, "--lod"},
             Case{{"simplify", one, "-o", out, "-e", "5", "--epsilon-for", "x"}, "--epsilon-for"},
             Case{{"simplify", one, "-o", out, "-e", "5", "--junction-turn", "-5"},
                  "--junction-turn"},
             Case{{"simplify", one, "-o", out, "-e", "5", "--junction-turn", "nan"},
                  "--junction-turn"},
             Case{{"simplify", one, "-o", (dir / "o.txt").string(), "-e", "5"}, ".svg or .png"},
             Case{{"simplify", one, "-o", one, "-e", "5"}, "refusing to overwrite an input"},
             Case{{"simplify", (dir / "none.svg").string(), "-o", out, "-e", "5"}, "no such file"},
             Case{{"oversketch", one, (dir / "empty.svg").string(), "-o", out, "-e", "5"},
                  "no strokes"},
         }) {
        const int before = test::count_files(dir.path());
        auto r = test::run_cli(c.args);
        EXPECT_EQ(r.code, 2) << c.message << ": " << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        EXPECT_EQ(test::count_files(dir.path()), before) << c.message;
    }
}

}  // namespace
}  // namespace depict
