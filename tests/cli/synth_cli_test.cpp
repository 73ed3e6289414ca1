// End-to-end tests of `depict analyze` and `depict synth`: SVG and PNG outputs, 1D, 2D in a
// rectangle and in an SVG region with a hole, the report, and bad inputs (exit code 2, the
// problem named, nothing written, inputs untouched).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "depict/drawing/svg.h"
#include "helpers.h"

namespace depict {
namespace {
namespace fs = std::filesystem;


TEST(CliSynth, CoincidentElementCentresDoNotInflateTheDensity) {
    // Two elements whose centres nearly coincide (two close lines across a curve): their spacing
    // says almost nothing about the pattern's density. Each element's share is at least ε², so
    // a 100 × 80 target holds at most 8000 / 9 elements of at most 2 strokes (it asked for
    // 143 000 elements and ran for a minute).
    test::TempDir dir;
    test::write_text(dir / "ref.svg",
                     "<svg xmlns='http://www.w3.org/2000/svg' width='100' height='80' "
                     "viewBox='0 0 100 80'><path d='M10 10 L90 70' stroke='black' fill='none'/>"
                     "<path d='M10 12 L90 72' stroke='black' fill='none'/>"
                     "<path d='M20 60 C40 10 60 10 80 60' stroke='black' fill='none'/></svg>");
    auto r = test::run_cli({"synth", (dir / "ref.svg").string(), "-e", "3", "--rect", "100x80",
                            "-o", (dir / "o.svg").string()});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto strokes = drawing::read_svg(dir / "o.svg").strokes.size();
    EXPECT_GT(strokes, 0u);
    EXPECT_LE(strokes, 2u * 8000u / 9u);
}

TEST(CliSynth, AnalyzeAndSynthesiseIn1DAnd2D) {
    test::TempDir dir;
    test::write_text(dir / "ref.svg", test::hatch_svg(6));
    auto a = test::run_cli({"analyze", (dir / "ref.svg").string(), "-e", "3", "-o",
                            (dir / "an.svg").string(), "--json"});
    ASSERT_EQ(a.code, 0) << a.err;
    EXPECT_EQ(nlohmann::json::parse(a.out)["elements"].size(), 36u);
    const std::string an = test::read_text(dir / "an.svg");
    EXPECT_NE(an.find("neighbourhoods"), std::string::npos);
    auto r = test::run_cli({"synth", (dir / "ref.svg").string(), "-e", "3", "--rect", "300x200",
                            "-o", (dir / "out.png").string(), "--report",
                            (dir / "rep.json").string(), "--rings", "3", "--variation", "0.5"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto rep = nlohmann::json::parse(test::read_text(dir / "rep.json"));
    EXPECT_NEAR(rep["distances"]["density_ratio"].get<double>(), 1.0, 0.05);
    EXPECT_GT(rep["elements"]["result"].get<int>(), 36);
    // A region with a hole (even-odd), from SVG.
    test::write_text(
        dir / "region.svg",
        "<svg xmlns='http://www.w3.org/2000/svg' width='300' height='300'>"
        "<path d='M10 10 H290 V290 H10 Z M100 100 H200 V200 H100 Z' fill='#ccc'/></svg>");
    r = test::run_cli({"synth", (dir / "ref.svg").string(), "-e", "3", "--region",
                       (dir / "region.svg").string(), "-o", (dir / "region_out.svg").string(),
                       "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const drawing::Drawing d = drawing::read_svg(dir / "region_out.svg");
    for (const auto& s : d.strokes) {
        const glm::vec2 c = 0.5f * (s.samples.front().position + s.samples.back().position);
        EXPECT_FALSE(c.x > 108 && c.x < 192 && c.y > 108 && c.y < 192) << "a stroke in the hole";
    }
    // 1D along a path, turned with it.
    test::write_text(dir / "path.svg",
                     "<svg xmlns='http://www.w3.org/2000/svg' width='400' height='200'>"
                     "<path d='M10 150 Q200 -50 390 150' stroke='black' fill='none'/></svg>");
    r = test::run_cli({"synth", (dir / "ref.svg").string(), "-e", "3", "--path",
                       (dir / "path.svg").string(), "--orient", "-o",
                       (dir / "path_out.svg").string(), "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["parameters"]["dimension"], 1);
    // Same seed, same bytes.
    auto again =
        test::run_cli({"synth", (dir / "ref.svg").string(), "-e", "3", "--rect", "300x200", "-o",
                       (dir / "out2.png").string(), "--rings", "3", "--variation", "0.5"});
    ASSERT_EQ(again.code, 0);
    EXPECT_EQ(test::read_text(dir / "out.png"), test::read_text(dir / "out2.png"));
}

TEST(CliSynth, BadInputsExitWith2AndWriteNothing) {
    test::TempDir dir;
    test::write_text(dir / "ref.svg", test::hatch_svg(5));
    test::write_text(dir / "one.svg", test::hatch_svg(5, true));
    test::write_text(dir / "empty.svg",
                     "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'/>");
    test::write_text(dir / "bad.svg", "<svg><path d='M0 0 L'");
    test::write_text(dir / "tiny.svg",
                     "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>"
                     "<rect x='0' y='0' width='2' height='2'/></svg>");
    const std::string before = test::read_text(dir / "ref.svg");
    const int files = test::count_files(dir.path());
    const std::string ref = (dir / "ref.svg").string(), out = (dir / "o.svg").string();
    struct Case {
        std::vector<std::string> args;
        const char* says;
    };
    const std::vector<Case> cases = {
        {{"analyze", (dir / "missing.svg").string(), "-e", "3", "-o", out}, "missing.svg"},
        {{"analyze", (dir / "bad.svg").string(), "-e", "3", "-o", out}, "bad.svg"},
        {{"analyze", (dir / "empty.svg").string(), "-e", "3", "-o", out}, "no stroke"},
        {{"analyze", (dir / "one.svg").string(), "-e", "3", "-o", out}, "one element"},
        {{"analyze", ref, "-e", "0", "-o", out}, "--scale"},
        {{"analyze", ref, "-e", "-1", "-o", out}, "--scale"},
        {{"analyze", ref, "-e", "3", "-o", (dir / "o.txt").string()}, ".svg or .png"},
        {{"analyze", ref, "-e", "3", "-o", ref}, "ref.svg"},
        {{"synth", ref, "-e", "3", "-o", out}, "exactly one"},
        {{"synth", ref, "-e", "3", "-o", out, "--rect", "100x100", "--path", ref}, "exactly one"},
        {{"synth", ref, "-e", "3", "-o", out, "--region", (dir / "tiny.svg").string()},
         "no element fits"},
        {{"synth", ref, "-e", "3", "-o", out, "--rect", "100x100", "--rings", "0"}, "--rings"},
        {{"synth", ref, "-e", "3", "-o", out, "--rect", "100x100", "--variation", "2"},
         "--variation"},
        {{"synth", ref, "-e", "3", "-o", out, "--rect", "0x100"}, "--rect"},
        {{"synth", ref, "-e", "3", "-o", out, "--path", (dir / "empty.svg").string()}, "no path"},
        {{"synth", ref, "-e", "3", "-o", out, "--rect", "100x100", "--report",
          (dir / "r.txt").string()},
         ".json"},
        {{"synth", (dir / "one.svg").string(), "-e", "3", "-o", out, "--rect", "100x100"},
         "one element"},
    };
    for (const auto& c : cases) {
        const auto r = test::run_cli(c.args);
        EXPECT_EQ(r.code, 2) << c.says << "\n" << r.err;
        EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
        EXPECT_EQ(test::count_files(dir.path()), files) << c.says;
    }
    EXPECT_EQ(test::read_text(dir / "ref.svg"), before);
}

}  // namespace
}  // namespace depict
