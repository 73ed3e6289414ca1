// End-to-end tests of `depict draw` (SVG, .scap and Hershey input; PNG and SVG output) and
// `depict lines`, bad inputs included: exit code 2, the problem named, nothing written, inputs
// untouched.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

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

TEST(CliSimplify, SvgReportClustersLodAndOversketch) {
    test::TempDir dir;
    const fs::path sketch =
        fs::path(DEPICT_SOURCE_DIR) / "../shared/data/sketches/house_SA_cluster.scap";
    auto r = test::run_cli({"simplify", sketch.string(), "-o", (dir / "s.svg").string(),
                            "--epsilon", "8", "--clusters", (dir / "c.svg").string(), "--report",
                            (dir / "r.json").string(), "--width-from-hull"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto report = nlohmann::json::parse(test::read_text(dir / "r.json"));
    const auto& level = report["levels"][0];
    EXPECT_LT(level["output_lines"].get<int>(), level["input_lines"].get<int>());
    EXPECT_GT(level["adjusted_rand_index"].get<double>(), 0.2);
    EXPECT_EQ(level["output_line_input_ids"].size(), level["output_lines"].get<std::size_t>());
    EXPECT_LT(level["length_out"].get<double>(), level["length_in"].get<double>());
    drawing::Drawing out = drawing::read_svg(dir / "s.svg");
    EXPECT_EQ(out.strokes.size(), level["output_lines"].get<std::size_t>());
    EXPECT_EQ(drawing::read_svg(dir / "c.svg").strokes.size(),
              level["input_lines"].get<std::size_t>());
    // A level-of-detail series: each level from the previous one, fewer lines each time.
    auto lod = test::run_cli({"simplify", sketch.string(), "-o", (dir / "lod.svg").string(),
                              "--lod", "4,8,16", "--json"});
    ASSERT_EQ(lod.code, 0) << lod.err;
    std::size_t prev = 1u << 30;
    for (const char* f : {"lod_0000.svg", "lod_0001.svg", "lod_0002.svg"}) {
        const std::size_t n = drawing::read_svg(dir / f).strokes.size();
        EXPECT_LE(n, prev) << f;
        prev = n;
    }
    // Over-sketching the simplified drawing with the first few strokes again.
    auto os = test::run_cli({"oversketch", (dir / "s.svg").string(), (dir / "s.svg").string(), "-o",
                             (dir / "o.svg").string(), "-e", "8"});
    ASSERT_EQ(os.code, 0) << os.err;
    EXPECT_LE(drawing::read_svg(dir / "o.svg").strokes.size(), 2 * out.strokes.size());
    // Same command, same bytes.
    for (const char* f : {"a.svg", "b.svg"})
        ASSERT_EQ(
            test::run_cli({"simplify", sketch.string(), "-o", (dir / f).string(), "-e", "6"}).code,
            0);
    EXPECT_EQ(test::read_text(dir / "a.svg"), test::read_text(dir / "b.svg"));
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
             Case{{"simplify", one, "-o", out}, "--epsilon is required"},
             Case{{"simplify", one, "-o", out, "-e", "5", "--strategy", "median"}, "strategy"},
             Case{{"simplify", one, "-o", out, "-e", "5", "--category-by", "mood"},
                  "--category-by"},
             Case{{"simplify", one, "-o", out, "-e", "5", "--attribute", "smell"}, "--attribute"},
             Case{{"simplify", one, "-o", out, "--lod", "8,4"}, "--lod"},
             Case{{"simplify", one, "-o", out, "-e", "5", "--epsilon-for", "x"}, "--epsilon-for"},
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
