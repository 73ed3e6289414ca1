// End-to-end tests of `depict color` and the CLI's general behaviour (help, version, usage).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "depict/image/io.h"
#include "helpers.h"

namespace depict {
namespace {
using test::run_cli;

std::vector<double> numbers(const std::string& s) {
    std::istringstream in(s);
    std::vector<double> v;
    std::string tok;
    while (in >> tok) {
        try {
            v.push_back(std::stod(tok));
        } catch (...) {
        }
    }
    return v;
}

TEST(CliColor, DeltaWithNegativePositionalsWithAndWithoutDashes) {
    auto a = run_cli({"color", "delta", "--metric", "ciede2000", "50", "2.6772", "-79.7751", "50",
                      "0", "-82.7485"});
    ASSERT_EQ(a.code, 0) << a.err;
    EXPECT_NEAR(std::stod(a.out), 2.0425, 1e-4);
    auto b = run_cli({"color", "delta", "--metric", "ciede2000", "--", "50", "2.6772", "-79.7751",
                      "50", "0", "-82.7485"});
    ASSERT_EQ(b.code, 0) << b.err;
    EXPECT_EQ(a.out, b.out);
    // Full precision: enough digits to round-trip a double.
    EXPECT_GT(a.out.size(), 15u);
}

TEST(CliColor, DeltaMetricsAndHexInputs) {
    auto e76 = run_cli({"color", "delta", "--metric", "cie76", "50", "0", "0", "53", "4", "0"});
    EXPECT_EQ(e76.out, "5\n");
    // DIN99o (DIN 6176), written out here from the standard: red against green, from their
    // published CIELAB (D65) coordinates, and the same two colours given as hex.
    auto din99o = [](double L, double a, double b) {
        const double c26 = std::cos(26.0 * M_PI / 180), s26 = std::sin(26.0 * M_PI / 180);
        const double e = a * c26 + b * s26, f = 0.83 * (b * c26 - a * s26);
        const double g = std::hypot(e, f), c = std::log(1 + 0.075 * g) / 0.0435;
        const double h = std::atan2(f, e) + 26.0 * M_PI / 180;
        return std::array<double, 3>{303.67 * std::log(1 + 0.0039 * L), c * std::cos(h),
                                     c * std::sin(h)};
    };
    const auto red = din99o(53.2408, 80.0925, 67.2032), green = din99o(87.7347, -86.1827, 83.1793);
    const double expected =
        std::hypot(red[0] - green[0], std::hypot(red[1] - green[1], red[2] - green[2]));
    auto lab = run_cli({"color", "delta", "--metric", "din99o", "53.2408", "80.0925", "67.2032",
                        "87.7347", "-86.1827", "83.1793"});
    ASSERT_EQ(lab.code, 0) << lab.err;
    EXPECT_NEAR(std::stod(lab.out), expected, 1e-9);
    auto hex = run_cli({"color", "delta", "--metric", "din99o", "#ff0000", "#00ff00"});
    ASSERT_EQ(hex.code, 0) << hex.err;
    EXPECT_NEAR(std::stod(hex.out), expected, 2e-3);  // the published Lab has 4 decimals
    auto same = run_cli({"color", "delta", "#336699", "#336699"});
    EXPECT_EQ(same.out, "0\n");
    auto terms = run_cli({"color", "delta", "--terms", "50", "0", "0", "50", "-1", "2"});
    EXPECT_NE(terms.out.find("hbar' 126.8697"), std::string::npos) << terms.out;
    auto json = run_cli({"color", "delta", "--json", "50", "0", "0", "50", "-1", "2"});
    EXPECT_NE(json.out.find("\"delta_e\""), std::string::npos);
}

TEST(CliColor, ConvertBetweenSpaces) {
    auto white = run_cli({"color", "convert", "--from", "srgb", "--to", "lab", "#ffffff"});
    ASSERT_EQ(white.code, 0) << white.err;
    auto v = numbers(white.out);
    ASSERT_EQ(v.size(), 3u);
    EXPECT_NEAR(v[0], 100, 1e-9);
    EXPECT_NEAR(v[1], 0, 1e-9);
    auto back = run_cli({"color", "convert", "--from", "lab", "--to", "srgb", "53.23711559542933",
                         "80.09011352310385", "67.20326351172214"});
    EXPECT_NE(back.out.find("#ff0000"), std::string::npos) << back.out;
    auto two = run_cli(
        {"color", "convert", "--from", "srgb", "--to", "din99", "255", "0", "0", "#00ff00"});
    EXPECT_EQ(numbers(two.out).size(), 6u);
    auto lch = run_cli({"color", "convert", "--from", "lab", "--to", "lch", "50", "0", "-10"});
    v = numbers(lch.out);
    ASSERT_EQ(v.size(), 3u) << lch.out;
    EXPECT_NEAR(v[0], 50, 1e-9);
    EXPECT_NEAR(v[1], 10, 1e-9);
    EXPECT_NEAR(v[2], 270, 1e-9);
    auto gamut = run_cli({"color", "convert", "--from", "lab", "--to", "srgb", "50", "120", "0"});
    EXPECT_EQ(gamut.code, 0);
    EXPECT_NE(gamut.err.find("outside the sRGB gamut"), std::string::npos);
}

TEST(CliColor, NameGivesTheBasicTermAndTheSimilarityOfTwo) {
    // The survey's green and an olive: both green (the olive is a dark yellow-green; a
    // one-centroid model called it brown); the two centroids of green and brown are unlike.
    auto r = run_cli({"color", "name", "#15b01a", "#324610"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out.rfind("#15b01a green green=1.000", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("\n#324610 green green="), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("similarity "), std::string::npos);
    auto far = run_cli({"color", "name", "--json", "#15b01a", "#653700"});
    ASSERT_EQ(far.code, 0) << far.err;
    const auto j = nlohmann::json::parse(far.out);
    EXPECT_EQ(j["colors"][1]["term"], "brown");
    EXPECT_NEAR(j["similarity"].get<double>(), 0.0, 1e-9);  // two centroids: S = 0
    double sum = 0;
    for (const auto& [k, v] : j["colors"][0]["memberships"].items()) sum += v.get<double>();
    EXPECT_NEAR(sum, 1.0, 1e-9);
    // Lab input: the grey axis is grey.
    auto lab = run_cli({"color", "name", "--from", "lab", "60", "0", "0"});
    ASSERT_EQ(lab.code, 0) << lab.err;
    EXPECT_NE(lab.out.find(" grey grey="), std::string::npos) << lab.out;
}

TEST(CliColor, BadInputsExitWithCode2AndAClearMessage) {
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    std::vector<Case> cases = {
        {{"color", "convert", "--from", "hsv", "--to", "lab", "1", "2", "3"},
         "unknown colour space 'hsv'"},
        {{"color", "convert", "--from", "lab", "--to", "foo", "1", "2", "3"},
         "unknown colour space 'foo'"},
        {{"color", "convert", "--from", "lab", "--to", "xyz", "1", "2"}, "come in threes"},
        {{"color", "convert", "--from", "lab", "--to", "xyz", "1", "two", "3"}, "'two' is neither"},
        {{"color", "convert", "--from", "srgb", "--to", "lab", "#12345"}, "not a hex colour"},
        {{"color", "delta", "--metric", "cmc", "50", "0", "0", "50", "0", "0"},
         "unknown colour-difference metric"},
        {{"color", "delta", "50", "0", "0"}, "exactly two colours"},
        {{"color", "delta", "--kl", "0", "50", "0", "0", "50", "0", "0"}, "must be > 0"},
        {{"color", "convert", "--to", "lab", "1", "2", "3"}, "--from"},
        {{"color", "name", "#12345"}, "not a hex colour"},
        {{"color", "name", "--from", "lab", "50", "0"}, "come in threes"},
        {{"color", "name", "--from", "hsv", "1", "2", "3"}, "unknown colour space 'hsv'"},
        {{"color"}, "subcommand"},
        {{"frobnicate"}, "frobnicate"},
    };
    for (const auto& c : cases) {
        auto r = run_cli(c.args);
        EXPECT_EQ(r.code, 2) << c.args.back() << ": " << r.err;
        EXPECT_NE(r.err.find("depict: error: "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        EXPECT_EQ(r.out, "");
    }
}

TEST(Cli, HelpOnEveryVerbAndVersion) {
    for (std::vector<std::string> args : {std::vector<std::string>{"--help"},
                                          {"render", "--help"},
                                          {"demo", "--help"},
                                          {"color", "--help"},
                                          {"color", "convert", "--help"},
                                          {"color", "delta", "--help"}}) {
        auto r = run_cli(args);
        EXPECT_EQ(r.code, 0) << args.front();
        EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
    }
    auto v = run_cli({"--version"});
    EXPECT_EQ(v.code, 0);
    EXPECT_EQ(v.out.rfind("depict ", 0), 0u);
    auto none = run_cli({});
    EXPECT_EQ(none.code, 2);
}

}  // namespace
}  // namespace depict

namespace depict {
namespace {}  // namespace
}  // namespace depict

namespace depict {
namespace {

TEST(CliDraw, ScapToPngAndSvgAndBadInputs) {
    test::TempDir dir;
    test::write_text(dir / "s.scap", "#60 40\n@2\n{\n#1 3\n5 5\n55 35\n}\n");
    auto png = test::run_cli({"draw", (dir / "s.scap").string(), "-o", (dir / "s.png").string(),
                              "--color-by", "cluster"});
    ASSERT_EQ(png.code, 0) << png.err;
    EXPECT_EQ(image::read_image(dir / "s.png").width(), 60);
    auto svg = test::run_cli(
        {"draw", (dir / "s.scap").string(), "-o", (dir / "s.svg").string(), "--json"});
    ASSERT_EQ(svg.code, 0) << svg.err;
    EXPECT_NE(test::read_text(dir / "s.svg").find("<path"), std::string::npos);
    EXPECT_NE(svg.out.find("\"strokes\": 1"), std::string::npos);
    test::write_text(dir / "bad.scap", "#60 40\n{\n#1 3\n5 five\n}\n");
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    for (const Case& c :
         {Case{{"draw", (dir / "bad.scap").string(), "-o", (dir / "o.png").string()},
               "bad.scap:4:"},
          Case{{"draw", (dir / "none.scap").string(), "-o", (dir / "o.png").string()},
               "no such file"},
          Case{{"draw", (dir / "s.scap").string(), "-o", (dir / "o.jpg").string()}, ".png or .svg"},
          Case{{"draw", (dir / "s.scap").string(), "-o", (dir / "o.png").string(), "--color-by",
                "mood"},
               "--color-by"},
          Case{{"draw", (dir / "s.scap").string(), "-o", (dir / "s.scap").string()},
               ".png or .svg"},
          Case{{"draw", (dir / "s.png").string(), "-o", (dir / "o.png").string()},
               "unsupported drawing format"}}) {
        auto r = test::run_cli(c.args);
        EXPECT_EQ(r.code, 2) << c.message << ": " << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "o.png"));
    EXPECT_EQ(test::read_text(dir / "s.scap"), "#60 40\n@2\n{\n#1 3\n5 5\n55 35\n}\n");
    // Hershey text.
    test::write_text(dir / "f.jhf", "   32  1JZ\n  714  9MWRFRT RRYQZR[SZRY\n");
    auto text = test::run_cli(
        {"draw", (dir / "f.jhf").string(), "--text", "!!", "-o", (dir / "t.svg").string()});
    EXPECT_EQ(text.code, 0) << text.err;
    auto notext =
        test::run_cli({"draw", (dir / "f.jhf").string(), "-o", (dir / "t2.svg").string()});
    EXPECT_EQ(notext.code, 2);
    EXPECT_NE(notext.err.find("--text"), std::string::npos);
}

}  // namespace
}  // namespace depict
