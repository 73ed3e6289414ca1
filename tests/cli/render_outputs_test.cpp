// `depict render`'s production outputs (issue: passes, 16-bit and float, video): the passes as
// PNGs beside each frame and as layers of one EXR a frame, read back by an independent reader
// (oiiotool, OpenImageIO) with the values depict wrote; 16-bit PNG; video files that decode
// (ffprobe) to the frame count, size and rate asked for; the same command, the same bytes; bad
// inputs exit 2 and write nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "depict/color/spaces.h"
#include "depict/image/exr.h"
#include "depict/image/io.h"
#include "helpers.h"

namespace depict {
namespace {
namespace fs = std::filesystem;
using test::run_cli;

// The tools of a test: present under CI (install-deps.sh installs them), skipped elsewhere.
#define NEED_PROGRAM(name)                                                         \
    do {                                                                           \
        if (!test::have_program(name)) {                                           \
            if (test::in_ci()) FAIL() << name << " missing under CI";              \
            GTEST_SKIP() << name << " is not installed (scripts/install-deps.sh)"; \
        }                                                                          \
    } while (0)

TEST(CliRenderOutputs, PassesAsPngsBesideEachFrame) {
    test::TempDir dir;
    auto r = run_cli({"render", "builtin:torus", "--style", "hatching", "--size", "96x72",
                      "--frames", "2", "--camera-path", "orbit:20", "--passes", "all", "-o",
                      (dir / "f.png").string(), "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["passes"], (nlohmann::json{"surface", "marks", "lines_silhouette", "depth",
                                           "normal", "object", "motion", "tone", "highlight"}));
    for (const char* frame : {"f_0000", "f_0001"}) {
        for (const char* pass : {"surface", "marks", "lines_silhouette", "depth", "normal",
                                 "object", "motion", "tone", "highlight"}) {
            const fs::path p = dir / (std::string(frame) + "." + pass + ".png");
            ASSERT_TRUE(fs::exists(p)) << p;
            const image::Image img = image::read_image(p);
            EXPECT_EQ(img.width(), 96);
            EXPECT_EQ(img.height(), 72);
            const bool data = std::string(pass) != "surface" && std::string(pass) != "marks" &&
                              std::string(pass) != "lines_silhouette";
            EXPECT_EQ(img.source_bits(), data ? 16 : 8) << p;
        }
    }
    EXPECT_EQ(j["pass_files"].size(), 18u);
    // The object pass: id + 1 inside the torus (one object), 0 on the background corner — its
    // 16-bit code values (read_image decodes as sRGB: encoded back here).
    const image::Image obj = image::read_image(dir / "f_0000.object.png");
    auto code = [](float v) { return std::lround(color::linear_to_srgb(v) * 65535.0); };
    EXPECT_EQ(code(obj.at(0, 0).r), 0);
    int ones = 0;
    for (const auto& p : obj.pixels()) ones += code(p.r) == 1 ? 1 : 0;
    EXPECT_GT(ones, 500);
}

// oiiotool's channel list of `file` ("R", "G", …, in the order --dumpdata prints them) and the
// value of every channel at each pixel.
struct Dumped {
    std::vector<std::string> channels;
    std::vector<std::vector<double>> pixels;
};
Dumped oiio_dump(const fs::path& file) {
    Dumped d;
    const std::string info = test::capture("oiiotool --info -v '" + file.string() + "' 2>&1");
    const std::size_t at = info.find("channel list: ");
    if (at == std::string::npos) return d;
    std::istringstream list(info.substr(at + 14, info.find('\n', at) - at - 14));
    std::string item;
    while (std::getline(list, item, ',')) {
        item.erase(0, item.find_first_not_of(' '));
        d.channels.push_back(item.substr(0, item.find(' ')));
    }
    std::istringstream dump(test::capture("oiiotool --dumpdata '" + file.string() + "' 2>&1"));
    std::string line;
    while (std::getline(dump, line)) {
        const std::size_t colon = line.find("):");
        if (line.find("Pixel (") == std::string::npos || colon == std::string::npos) continue;
        std::istringstream values(line.substr(colon + 2));
        std::vector<double> v;
        double x;
        while (values >> x) v.push_back(x);
        d.pixels.push_back(v);
    }
    return d;
}

TEST(CliRenderOutputs, ExrLayersReadBackByOiiotool) {
    NEED_PROGRAM("oiiotool");
    test::TempDir dir;
    const fs::path exr = dir / "f.exr";
    auto r = run_cli({"render", "builtin:pair", "--style", "xtoon-layers", "--size", "24x18",
                      "--passes", "all", "-o", exr.string()});
    ASSERT_EQ(r.code, 0) << r.err;
    const image::ExrChannels ours = image::read_exr(exr);
    const Dumped theirs = oiio_dump(exr);
    ASSERT_EQ(theirs.channels.size(), ours.channels.size());
    ASSERT_EQ(theirs.pixels.size(), 24u * 18u);
    for (const char* ch : {"R", "A", "surface.R", "surface.A", "depth.Z", "normal.Z", "object.id",
                           "motion.X", "tone.Y", "highlight.Y", "detail.D1", "detail.D2"}) {
        const auto it = std::find(theirs.channels.begin(), theirs.channels.end(), ch);
        ASSERT_NE(it, theirs.channels.end()) << ch << " missing for oiiotool";
        const auto c = static_cast<std::size_t>(it - theirs.channels.begin());
        for (std::size_t i = 0; i < theirs.pixels.size(); ++i)
            ASSERT_NEAR(theirs.pixels[i][c], ours.channels.at(ch)[i],
                        1e-6 * std::max(1.0, std::abs(theirs.pixels[i][c])))
                << ch << " at pixel " << i;
    }
    // Another compression, the same values for the other reader.
    const fs::path rle = dir / "rle.exr";
    r = run_cli({"render", "builtin:pair", "--style", "xtoon-layers", "--size", "24x18", "--passes",
                 "all", "--exr-compression", "rle", "-o", rle.string()});
    ASSERT_EQ(r.code, 0) << r.err;
    const Dumped rle_theirs = oiio_dump(rle);
    ASSERT_EQ(rle_theirs.pixels.size(), theirs.pixels.size());
    for (std::size_t i = 0; i < theirs.pixels.size(); ++i)
        ASSERT_EQ(rle_theirs.pixels[i], theirs.pixels[i]) << "pixel " << i;
    EXPECT_NE(test::capture("oiiotool --info -v '" + rle.string() + "'").find("rle"),
              std::string::npos);
    // The colour space: linear Rec. 709 as the file says (OpenImageIO reads it as "Linear").
    EXPECT_NE(test::capture("oiiotool --info -v '" + exr.string() + "'").find("Linear"),
              std::string::npos);
}

// The recipe of docs/render.md run by oiiotool: background, surface, marks, lines, each "over"
// the last, gives the frame's beauty back within the tolerance of the passes' test (2 codes of
// 8-bit sRGB: under 0.01 in linear light); without the marks it does not.
TEST(CliRenderOutputs, DocumentedRecipeRebuildsThePicture) {
    NEED_PROGRAM("oiiotool");
    test::TempDir dir;
    const std::string f = (dir / "h.exr").string();
    ASSERT_EQ(run_cli({"render", "builtin:torus", "--style", "hatching", "--size", "160x120",
                       "--passes", "all", "-o", f})
                  .code,
              0);
    auto layer = [&](const std::string& name) {
        return " '" + f + "' --ch R=" + name + ".R,G=" + name + ".G,B=" + name + ".B,A=" + name +
               ".A";
    };
    auto max_error = [&](const std::string& ops) {
        const std::string rebuilt = (dir / "rebuilt.exr").string();
        int rc = 0;
        test::capture("oiiotool" + ops + " -o '" + rebuilt + "' 2>&1", &rc);
        EXPECT_EQ(rc, 0);
        const std::string diff =
            test::capture("oiiotool '" + f + "' --ch R,G,B,A '" + rebuilt + "' --diff 2>&1");
        const std::size_t at = diff.find("Max error  = ");
        return at == std::string::npos ? 1e9 : std::stod(diff.substr(at + 13));
    };
    const std::string base =
        layer("surface") + " --pattern constant:color=1,1,1,1 160x120 4 --swap --over";
    EXPECT_LT(max_error(base + layer("marks") + " --swap --over" + layer("lines_silhouette") +
                        " --swap --over"),
              0.01);
    EXPECT_GT(max_error(base + layer("lines_silhouette") + " --swap --over"), 0.5);
}

TEST(CliRenderOutputs, SixteenBitPngAndSameBytes) {
    test::TempDir dir;
    const std::string a = (dir / "a.png").string(), b = (dir / "b.png").string(),
                      e1 = (dir / "e1.exr").string(), e2 = (dir / "e2.exr").string();
    ASSERT_EQ(run_cli({"render", "builtin:torus", "--size", "64x48", "-o", a}).code, 0);
    auto r = run_cli({"render", "builtin:torus", "--size", "64x48", "--bit-depth", "16", "-o", b});
    ASSERT_EQ(r.code, 0) << r.err;
    const image::Image eight = image::read_image(a), sixteen = image::read_image(b);
    EXPECT_EQ(sixteen.source_bits(), 16);
    // The same picture, finer: every channel within half an 8-bit step of the 8-bit file (in
    // sRGB codes), and not the 8-bit values widened (some differ by more than a twentieth).
    double worst = 0.0;
    int finer = 0;
    for (std::size_t i = 0; i < eight.pixel_count(); ++i)
        for (int c = 0; c < 3; ++c) {
            const double d = std::abs(double(image::linear_to_srgb8(eight.data()[i][c])) -
                                      255.0 * color::linear_to_srgb(sixteen.data()[i][c]));
            worst = std::max(worst, d);
            finer += d > 0.05 ? 1 : 0;
        }
    EXPECT_LE(worst, 0.51);
    EXPECT_GT(finer, 100);
    for (const auto& out : {e1, e2})
        ASSERT_EQ(run_cli({"render", "builtin:torus", "--style", "painterly", "--size", "64x48",
                           "--passes", "all", "-o", out})
                      .code,
                  0);
    EXPECT_EQ(test::read_text(e1), test::read_text(e2)) << "the same command, other bytes";
}

// A sequence writes frame k while it draws frame k + 1, with two sets of passes in turn: each
// frame's files (the picture and every pass, PNG and EXR) must be the bytes of that frame
// rendered alone (--frame-range k:k), not of its neighbour's passes.
TEST(CliRenderOutputs, EachFrameOfASequenceIsWrittenAsWhenRenderedAlone) {
    test::TempDir dir;
    fs::create_directories(dir / "alone");
    auto render = [&](const fs::path& out, const char* range) {
        std::vector<std::string> a = {
            "render", "builtin:torus", "--style",  "hatching", "--size", "64x48", "--frames",
            "3",      "--camera-path", "orbit:90", "--passes", "all",    "-o",    out.string()};
        if (range) a.insert(a.end(), {"--frame-range", range});
        return run_cli(a);
    };
    for (const char* ext : {".png", ".exr"}) {
        ASSERT_EQ(render(dir / (std::string("s") + ext), nullptr).code, 0);
        for (const char* range : {"0:0", "1:1", "2:2"})
            ASSERT_EQ(render(dir / "alone" / (std::string("s") + ext), range).code, 0) << range;
    }
    int compared = 0;
    for (const auto& e : fs::directory_iterator(dir / "alone")) {
        const fs::path seq = dir / e.path().filename();
        ASSERT_TRUE(fs::exists(seq)) << seq;
        EXPECT_EQ(test::read_text(seq), test::read_text(e.path())) << e.path().filename();
        ++compared;
    }
    EXPECT_EQ(compared, 3 * (1 + 9) + 3);  // PNG: the frame and 9 passes; EXR: one file
    // And the frames differ (the camera moves), so a frame written with another's passes
    // could not pass the comparison.
    EXPECT_NE(test::read_text(dir / "s_0000.depth.png"), test::read_text(dir / "s_0001.depth.png"));
    EXPECT_NE(test::read_text(dir / "s_0001.exr"), test::read_text(dir / "s_0002.exr"));
}

// A frame that cannot be written (its path is a folder) stops the sequence with the reason:
// the frames before it are written, none after it, no temporary file is left.
TEST(CliRenderOutputs, AFrameThatCannotBeWrittenStopsTheSequence) {
    test::TempDir dir;
    fs::create_directories(dir / "f_0002.png");
    auto r = run_cli({"render", "builtin:torus", "--size", "48x36", "--frames", "5", "-o",
                      (dir / "f.png").string()});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("f_0002.png"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(dir / "f_0000.png"));
    EXPECT_TRUE(fs::exists(dir / "f_0001.png"));
    EXPECT_FALSE(fs::exists(dir / "f_0003.png"));
    EXPECT_FALSE(fs::exists(dir / "f_0004.png"));
    for (const auto& e : fs::directory_iterator(dir.path()))
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(CliRenderOutputs, VideoDecodesToTheFramesAsked) {
    NEED_PROGRAM("ffprobe");
    test::TempDir dir;
    for (const char* ext : {"mp4", "webm", "gif", "apng"}) {
        const std::string e = ext;
        const fs::path out = dir / ("v." + e);
        auto r = run_cli({"render", "builtin:torus", "--size", "81x60", "--frames", "10",
                          "--camera-path", "orbit:30", "--fps", "12", "--on", "2", "-o",
                          out.string(), "--json"});
        ASSERT_EQ(r.code, 0) << e << ": " << r.err;
        const std::string probe = test::capture(
            "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
            "stream=nb_read_frames,width,height,r_frame_rate -of json '" +
            out.string() + "'");
        const auto s = nlohmann::json::parse(probe)["streams"][0];
        EXPECT_EQ(s["nb_read_frames"], "10") << e;
        // 4:2:0 video pads an odd width to the next even one.
        EXPECT_EQ(s["width"], e == "mp4" || e == "webm" ? 82 : 81) << e;
        EXPECT_EQ(s["height"], 60) << e;
        const std::string rate = s["r_frame_rate"];
        const double num = std::stod(rate.substr(0, rate.find('/'))),
                     den = std::stod(rate.substr(rate.find('/') + 1));
        // GIF stores delays in 1/100 s: 1/12 s as 8 and 9 in turn.
        EXPECT_NEAR(num / den, 12.0, e == "gif" ? 0.05 : 1e-9) << e << " " << rate;
        // Nothing but the video is left (no temporary file, no frames).
        EXPECT_EQ(test::count_files(dir.path()), 1) << e;
        fs::remove(out);
    }
    // The preset reaches x264: it writes its settings into the stream (subme: 0 for ultrafast,
    // 10 for veryslow in x264's preset table).
    for (const auto& [preset, subme] :
         {std::pair{"ultrafast", "subme=0 "}, std::pair{"veryslow", "subme=10 "}}) {
        const fs::path out = dir / (std::string(preset) + ".mp4");
        auto r = run_cli({"render", "builtin:torus", "--size", "64x48", "--frames", "3",
                          "--video-preset", preset, "-o", out.string()});
        ASSERT_EQ(r.code, 0) << preset << ": " << r.err;
        EXPECT_NE(test::read_text(out).find(subme), std::string::npos) << preset;
    }
}

TEST(CliRenderOutputs, BadInputsExitWith2AndWriteNothing) {
    test::TempDir dir;
    const std::string png = (dir / "o.png").string(), exr = (dir / "o.exr").string(),
                      mp4 = (dir / "o.mp4").string();
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"render", "builtin:sphere", "-o", png, "--passes", "shadow"}, "unknown pass 'shadow'"},
        {{"render", "builtin:sphere", "-o", png, "--passes", "marks"}, "makes no 'marks' pass"},
        {{"render", "builtin:sphere", "-o", png, "--passes", "surface,,depth"}, "an empty name"},
        {{"render", "builtin:sphere", "-o", mp4, "--frames", "3", "--passes", "all"},
         "--passes writes files per frame"},
        {{"render", "builtin:sphere", "-o", png, "--on", "0"}, "--on: '0' is not a timing"},
        {{"render", "builtin:sphere", "-o", png, "--on", "often"}, "--on: 'often'"},
        {{"render", "builtin:sphere", "-o", png, "--bit-depth", "12"}, "--bit-depth must be 8"},
        {{"render", "builtin:sphere", "-o", exr, "--bit-depth", "16"}, "--bit-depth is for PNG"},
        {{"render", "builtin:sphere", "-o", exr, "--exr-compression", "lzma"},
         "unknown EXR compression 'lzma'"},
        {{"render", "builtin:sphere", "-o", png, "--exr-compression", "rle"},
         "--exr-compression is for .exr"},
        {{"render", "builtin:sphere", "-o", (dir / "o.tiff").string()}, "a .mp4, .webm"},
        {{"render", "builtin:sphere", "-o", (dir / "o.avi").string()}, "output must be"},
        {{"render", "builtin:sphere", "-o", mp4, "--fps", "0"}, "--fps must be in"},
        {{"render", "builtin:sphere", "-o", mp4, "--quality", "101"}, "--quality must be in"},
        {{"render", "builtin:sphere", "-o", mp4, "--video-preset", "quick"},
         "unknown preset 'quick'"},
        {{"render", "builtin:sphere", "-o", png, "--frames", "6", "--on", "3", "--frame-range",
          "0:1", "--save-state", (dir / "s.state").string()},
         "holds the marks of an earlier key frame"},
    };
    for (const auto& c : cases) {
        auto r = run_cli(c.args);
        EXPECT_EQ(r.code, 2) << c.message << ": " << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos)
            << "expected '" << c.message << "' in: " << r.err;
    }
    EXPECT_EQ(test::count_files(dir.path()), 0) << "a failed command wrote a file";
}

}  // namespace
}  // namespace depict
