// End-to-end tests of `depict palette` and `depict recolor`: every output format, 16-bit and
// grey inputs, and bad inputs (exit code 2, the problem named, nothing written, inputs untouched).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "depict/color/spaces.h"
#include "depict/image/io.h"
#include "helpers.h"

namespace depict {
namespace {
namespace fs = std::filesystem;

// A flag: blue, white, red bands of 20×30 pixels.
void write_flag(const fs::path& p) {
    image::write_png(p, test::bands_image({"#0055a4", "#ffffff", "#ef4135"}, 20, 30));
}

TEST(CliPalette, WritesEveryFormatAndPicture) {
    test::TempDir dir;
    write_flag(dir / "flag.png");
    const auto r = test::run_cli({"palette", (dir / "flag.png").string(), "-o",
                                  (dir / "p.json").string(), "--swatch", (dir / "sw.png").string(),
                                  "--segmentation", (dir / "seg.png").string(), "--scatter",
                                  (dir / "sc.png").string(), "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["prototypes"].size(), 3u);
    EXPECT_EQ(j["parameters"]["metric"], "din99b");
    EXPECT_EQ(j["statistics"]["regions_of_interest"], 3);
    const auto file = nlohmann::json::parse(test::read_text(dir / "p.json"));
    EXPECT_EQ(file["prototypes"], j["prototypes"]);
    const image::Image seg = image::read_image(dir / "seg.png");
    const image::Image flag = image::read_image(dir / "flag.png");
    EXPECT_LT(test::fraction_different(seg, flag, 1.0f / 255.0f), 1e-9);
    EXPECT_GT(image::read_image(dir / "sw.png").width(), 100);
    // The scatter: three square panels (L–a, L–b, a–b) of scatter_image's default 400 px side,
    // 8 px apart and from the border.
    const int panel = 400, gap = 8;
    const image::Image sc = image::read_image(dir / "sc.png");
    EXPECT_EQ(sc.width(), 3 * panel + 4 * gap);
    EXPECT_EQ(sc.height(), panel + 2 * gap);
    for (const char* ext : {"gpl", "css"}) {
        const auto o = test::run_cli({"palette", (dir / "flag.png").string(), "-o",
                                      (dir / (std::string("p.") + ext)).string(), "-q"});
        ASSERT_EQ(o.code, 0) << o.err;
    }
    EXPECT_NE(test::read_text(dir / "p.gpl").find("GIMP Palette"), std::string::npos);
    EXPECT_NE(test::read_text(dir / "p.css").find("--palette-1"), std::string::npos);
    const auto svg = test::run_cli({"palette", (dir / "flag.png").string(), "--swatch",
                                    (dir / "sw.svg").string(), "--metric", "lab", "--max-colors",
                                    "2", "--kernel", "epanechnikov"});
    ASSERT_EQ(svg.code, 0) << svg.err;
    EXPECT_NE(test::read_text(dir / "sw.svg").find("<svg"), std::string::npos);
}

TEST(CliPalette, SixteenBitAndGreyPicturesAreRead) {
    test::TempDir dir;
    std::vector<std::uint16_t> rgb16, grey;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 32; ++x) {
            const bool left = x < 16;
            for (std::uint16_t v : {left ? 60000 : 1000, left ? 2000 : 30000, left ? 1000 : 50000})
                rgb16.push_back(v);
            grey.push_back(left ? 40 : 200);
        }
    test::write_text(dir / "c16.png", test::encode_png_raw(32, 16, 3, 16, rgb16));
    test::write_text(dir / "g8.png", test::encode_png_raw(32, 16, 1, 8, grey));
    for (const char* f : {"c16.png", "g8.png"}) {
        const auto r = test::run_cli({"palette", (dir / f).string(), "--json"});
        ASSERT_EQ(r.code, 0) << f << r.err;
        EXPECT_EQ(nlohmann::json::parse(r.out)["prototypes"].size(), 2u) << f;
    }
}

TEST(CliPalette, BadInputsExitWith2AndWriteNothing) {
    test::TempDir dir;
    write_flag(dir / "flag.png");
    const std::string flag = (dir / "flag.png").string();
    const std::string before = test::read_text(dir / "flag.png");
    test::write_text(dir / "corrupt.png", "\x89PNG\r\n\x1a\nnot really");
    test::write_text(dir / "truncated.png", before.substr(0, before.size() / 2));
    image::write_png(dir / "one.png", image::Image(1, 1));
    image::write_png(dir / "clear.png", image::Image(8, 8, glm::vec4(0)));
    {
        // A valid header claiming 100000 × 100000 pixels (CRC not updated: rejected either way).
        std::string big = test::encode_png_raw(1, 1, 3, 8, {1, 2, 3});
        for (std::size_t at : {16u, 20u})
            for (int i = 0; i < 4; ++i)
                big[at + static_cast<std::size_t>(i)] =
                    static_cast<char>((100000u >> (24 - 8 * i)) & 0xFF);
        test::write_text(dir / "huge.png", big);
    }
    const int files = test::count_files(dir.path());
    const std::string out = (dir / "out.json").string();
    struct Case {
        std::vector<std::string> args;
        const char* says;
    };
    const std::vector<Case> cases = {
        {{"palette", (dir / "missing.png").string(), "-o", out}, "missing.png"},
        {{"palette", (dir / "corrupt.png").string(), "-o", out}, "corrupt.png"},
        {{"palette", (dir / "truncated.png").string(), "-o", out}, "truncated.png"},
        {{"palette", (dir / "one.png").string(), "-o", out}, "sigma-d"},
        {{"palette", (dir / "clear.png").string(), "-o", out}, "transparent"},
        {{"palette", (dir / "huge.png").string(), "-o", out}, "huge.png"},
        {{"palette", flag, "-o", out, "--tolerance", "0"}, "--tolerance"},
        {{"palette", flag, "-o", out, "--tolerance", "-2"}, "--tolerance"},
        {{"palette", flag, "-o", out, "--sigma-d", "0"}, "--sigma-d"},
        {{"palette", flag, "-o", out, "--keep-terms-apart", "--term-similarity", "1.5"},
         "--term-similarity must be in [0, 1]"},
        {{"palette", flag, "-o", out, "--metric", "ciede2000"}, "--metric"},
        {{"palette", flag, "-o", out, "--kernel", "gauss"}, "--kernel"},
        {{"palette", flag, "-o", out, "--max-colors", "3", "--max-colors-by", "median"},
         "--max-colors-by must be fit or tolerance"},
        {{"palette", flag, "-o", (dir / "out.txt").string()}, ".json"},
        {{"palette", flag, "--swatch", (dir / "sw.jpg").string()}, "--swatch"},
        {{"palette", flag, "-o", (dir / "no/such/dir/p.json").string()}, "no/such/dir"},
        {{"palette", flag}, "nothing to write"},
        {{"palette", flag, "-o", flag.substr(0, flag.size() - 4) + ".json", "--segmentation", flag},
         "flag.png"},
        {{"palette", flag, "-o", out, "--background", "#12"}, "#12"},
        {{"recolor", flag, "-o", (dir / "r.png").string()}, "exactly one"},
        {{"recolor", flag, "-o", (dir / "r.png").string(), "--edit", "9:hue=10"}, "prototype 9"},
        {{"recolor", flag, "-o", (dir / "r.png").string(), "--edit", "1:wobble=1"}, "wobble"},
        {{"recolor", flag, "-o", (dir / "r.png").string(), "--to", (dir / "missing.json").string()},
         "missing.json"},
        {{"recolor", flag, "-o", (dir / "r.png").string(), "--like",
          (dir / "corrupt.png").string()},
         "corrupt.png"},
        {{"recolor", flag, "-o", (dir / "r.jpg").string(), "--edit", "1:hue=10"}, ".png"},
        {{"recolor", flag, "-o", flag, "--edit", "1:hue=10"}, "flag.png"},
    };
    for (const auto& c : cases) {
        const auto r = test::run_cli(c.args);
        EXPECT_EQ(r.code, 2) << c.args[1] << " " << c.says << "\n" << r.err;
        EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
        EXPECT_EQ(test::count_files(dir.path()), files) << c.says;
    }
    EXPECT_EQ(test::read_text(dir / "flag.png"), before);
}

TEST(CliRecolor, EditToAndLike) {
    test::TempDir dir;
    write_flag(dir / "flag.png");
    const std::string flag = (dir / "flag.png").string();
    ASSERT_EQ(test::run_cli({"palette", flag, "-o", (dir / "p.json").string()}).code, 0);
    // --to: an edited copy of the palette (the blue prototype's hex changed).
    auto p = nlohmann::json::parse(test::read_text(dir / "p.json"));
    for (auto& q : p["prototypes"])
        if (q["term"] == "blue") q["hex"] = "#20a040";
    test::write_text(dir / "q.json", p.dump());
    auto r = test::run_cli({"recolor", flag, "--palette", (dir / "p.json").string(), "--to",
                            (dir / "q.json").string(), "-o", (dir / "to.png").string()});
    ASSERT_EQ(r.code, 0) << r.err;
    image::Image out = image::read_image(dir / "to.png");
    auto hex = [](const image::Image& img, int x, int y) {
        return color::to_hex(color::linear_to_srgb(glm::dvec3(glm::vec3(img.at(x, y)))));
    };
    EXPECT_EQ(hex(out, 5, 5), "#20a040");
    EXPECT_EQ(hex(out, 30, 5), "#ffffff");
    // --edit, with the target palette written.
    r = test::run_cli({"recolor", flag, "-o", (dir / "e.png").string(), "--edit", "1:lightness=-20",
                       "--target-palette", (dir / "t.json").string(), "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    // The edited prototype (the first) is 20 darker in the palette's space (DIN99b, its
    // "mean"), the others as they were; in the picture its band darkens (CIELAB L by more
    // than 10) and the others keep their colour.
    const auto t = nlohmann::json::parse(test::read_text(dir / "t.json"));
    ASSERT_EQ(t["prototypes"].size(), p["prototypes"].size());
    const auto original = nlohmann::json::parse(test::read_text(dir / "p.json"));
    for (std::size_t k = 0; k < t["prototypes"].size(); ++k) {
        const auto& before = original["prototypes"][k];
        const auto& after = t["prototypes"][k];
        const double dl = after["mean"][0].get<double>() - before["mean"][0].get<double>();
        EXPECT_NEAR(dl, k == 0 ? -20.0 : 0.0, 1e-6) << "prototype " << k + 1;
        if (k != 0) {
            EXPECT_EQ(after["hex"], before["hex"]) << "prototype " << k + 1;
        }
    }
    const image::Image edited = image::read_image(dir / "e.png");
    const std::string first = original["prototypes"][0]["hex"];
    int moved = 0;
    for (int band = 0; band < 3; ++band) {
        const int x = 20 * band + 10;
        const std::string was = hex(image::read_image(dir / "flag.png"), x, 15);
        const glm::dvec3 lab_was = color::srgb_to_lab(color::parse_hex(was));
        const glm::dvec3 lab_now =
            color::srgb_to_lab(color::linear_to_srgb(glm::dvec3(glm::vec3(edited.at(x, 15)))));
        if (was == first) {
            ++moved;
            EXPECT_LT(lab_now.x, lab_was.x - 10.0) << was;
        } else {
            EXPECT_EQ(hex(edited, x, 15), was);
        }
    }
    EXPECT_EQ(moved, 1);
    // --like: a flag of other colours; lightness ranks pair the bands.
    image::write_png(dir / "other.png",
                     test::bands_image({"#101040", "#f0e000", "#30a030"}, 20, 30));
    r = test::run_cli({"recolor", flag, "--like", (dir / "other.png").string(), "-o",
                       (dir / "like.png").string(), "--association", "hard"});
    ASSERT_EQ(r.code, 0) << r.err;
    out = image::read_image(dir / "like.png");
    EXPECT_EQ(hex(out, 30, 5), "#f0e000");  // white, the lightest, takes the yellow
}

}  // namespace
}  // namespace depict
