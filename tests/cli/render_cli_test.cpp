// End-to-end tests of `depict render` and `depict demo`, bad inputs included: each bad input
// exits with code 2, names the problem, writes nothing and leaves its inputs untouched.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <glm/vector_relational.hpp>
#include <nlohmann/json.hpp>
#include <vector>

#include "depict/drawing/svg.h"
#include "depict/image/image.h"
#include "depict/image/io.h"
#include "depict/mesh/procedural.h"
#include "helpers.h"

namespace depict {
namespace {
namespace fs = std::filesystem;
using test::run_cli;

TEST(CliRender, WritesAPngOfTheRequestedSize) {
    test::TempDir dir;
    auto r = run_cli(
        {"render", "builtin:torus", "-o", (dir / "t.png").string(), "--size", "96x64", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    image::Image img = image::read_image(dir / "t.png");
    EXPECT_EQ(img.width(), 96);
    EXPECT_EQ(img.height(), 64);
    // builtin:torus is make_torus() with its default 96 ring × 48 tube segments
    // (mesh/procedural.h): two triangles a quad.
    const std::size_t triangles = mesh::make_torus().triangles.size();
    EXPECT_EQ(triangles, 2u * 96u * 48u);
    EXPECT_EQ(nlohmann::json::parse(r.out)["triangles"].get<std::size_t>(), triangles) << r.out;
    // The model is there: the centre column has pixels that are not background.
    int fg = 0;
    for (int y = 0; y < 64; ++y) fg += img.at(20, y) != glm::vec4(1.0f);
    EXPECT_GT(fg, 3);
}

// "lines" draws the mesh's lines over any renderer: on a sphere the silhouette is a circle,
// so every line pixel lies in one thin ring about the sphere's centre (the frame's centre).
TEST(CliRender, LinesOverAnyRendererRingTheSphere) {
    test::TempDir dir;
    for (const std::string renderer : {"toon", "xtoon", "painterly"}) {
        test::write_text(dir / "s.json", "{\"renderer\": \"" + renderer +
                                             "\", \"background\": \"#ffffff\", \"lines\": "
                                             "{\"kinds\": \"silhouette\", \"width\": 2, "
                                             "\"color\": \"#ff0000\"}}");
        auto r = run_cli({"render", "builtin:sphere", "--view", "0,0,-1", "--size", "120x120",
                          "--style", (dir / "s.json").string(), "-o", (dir / "l.png").string()});
        ASSERT_EQ(r.code, 0) << renderer << ": " << r.err;
        const image::Image img = image::read_image(dir / "l.png");
        float lo = 1e9f, hi = 0;
        int red = 0;
        for (int y = 0; y < img.height(); ++y)
            for (int x = 0; x < img.width(); ++x) {
                const glm::vec4 p = img.at(x, y);
                if (!(p.r > 0.6f && p.g < 0.15f && p.b < 0.15f)) continue;
                ++red;
                const float d = std::hypot(x + 0.5f - 60.0f, y + 0.5f - 60.0f);
                lo = std::min(lo, d);
                hi = std::max(hi, d);
            }
        EXPECT_GT(red, 150) << renderer << ": the ring is drawn all round";
        EXPECT_LT(hi - lo, 4.0f) << renderer << ": line pixels between " << lo << " and " << hi;
        EXPECT_GT(lo, 30.0f) << renderer;
    }
    test::write_text(dir / "bad.json", R"({"renderer": "halftone", "lines": {"width": 2},
        "pattern": {"lines": {"width": 1}}})");
    auto r = run_cli({"render", "builtin:sphere", "--style", (dir / "bad.json").string(), "-o",
                      (dir / "b.png").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("lines: give lines or pattern.lines"), std::string::npos) << r.err;
}

// No EGL device at all (glvnd pointed at no vendor library): a clear error naming what was
// tried and what to install, exit code 1, nothing written; never a crash.
TEST(CliRender, NoEglDeviceIsAClearErrorNotACrash) {
    test::TempDir dir;
    setenv("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/egl_vendor.json", 1);
    const auto r = run_cli({"render", "builtin:sphere", "-o", (dir / "x.png").string()});
    unsetenv("__EGL_VENDOR_LIBRARY_FILENAMES");
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_NE(r.err.find("could not create a headless OpenGL 4.5 context"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("libegl-mesa0"), std::string::npos) << r.err;
    EXPECT_EQ(test::count_files(dir.path()), 0);
}

TEST(CliRender, FramesAlongACameraPathAreNumbered) {
    test::TempDir dir;
    auto r =
        run_cli({"render", "builtin:cube", "-o", (dir / "anim.png").string(), "--size", "40x30",
                 "--frames", "3", "--camera-path", "orbit:90+dolly:0.8", "--style", "lambert"});
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* f : {"anim_0000.png", "anim_0001.png", "anim_0002.png"})
        EXPECT_TRUE(fs::exists(dir / f)) << f;
    EXPECT_FALSE(fs::exists(dir / "anim.png"));
    EXPECT_NE(test::read_text(dir / "anim_0000.png"), test::read_text(dir / "anim_0002.png"));
}

TEST(CliRender, SameCommandSameBytes) {
    test::TempDir dir;
    for (const char* f : {"a.png", "b.png"})
        ASSERT_EQ(
            run_cli({"render", "builtin:sphere", "-o", (dir / f).string(), "--size", "64x48"}).code,
            0);
    EXPECT_EQ(test::read_text(dir / "a.png"), test::read_text(dir / "b.png"));
}

TEST(CliRender, FrameRangesAndCheckpointsGiveTheFramesOfOneRun) {
    test::TempDir dir;
    fs::create_directories(dir / "one");
    fs::create_directories(dir / "shards");
    const std::vector<std::string> shot = {
        "builtin:torus", "--style",           "painterly", "--size", "96x72", "--frames", "10",
        "--camera-path", "orbit:60+dolly:0.6"};
    auto args = [&](std::vector<std::string> extra) {
        std::vector<std::string> a = {"render"};
        a.insert(a.end(), shot.begin(), shot.end());
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    };
    ASSERT_EQ(run_cli(args({"-o", (dir / "one/f.png").string()})).code, 0);
    // 0:3 saving its state, 4:6 from that state saving another, 7:9 replayed from frame 0.
    const std::string s1 = (dir / "s1.state").string(), s2 = (dir / "s2.state").string();
    const std::string o = (dir / "shards/f.png").string();
    auto r = run_cli(args({"-o", o, "--frame-range", "0:3", "--save-state", s1}));
    ASSERT_EQ(r.code, 0) << r.err;
    r = run_cli(
        args({"-o", o, "--frame-range", "4:6", "--load-state", s1, "--save-state", s2, "--json"}));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["replayed_frames"], 0);
    r = run_cli(args({"-o", o, "--frame-range", "7:", "--json"}));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["replayed_frames"], 7);
    // --state-only: the state at frame 8 and no frame; frames 8: from it are the same again.
    fs::create_directories(dir / "again");
    const std::string s8 = (dir / "s8.state").string(), a = (dir / "again/f.png").string();
    r = run_cli(args({"-o", a, "--frame-range", "8:", "--state-only", "--save-state", s8}));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(test::count_files(dir / "again"), 0);
    r = run_cli(args({"-o", a, "--frame-range", "8:", "--load-state", s8}));
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* f : {"f_0008.png", "f_0009.png"})
        EXPECT_EQ(test::read_text(dir / "one" / f), test::read_text(dir / "again" / f)) << f;
    for (int i = 0; i < 10; ++i) {
        const std::string f = fmt::format("f_{:04d}.png", i);
        EXPECT_EQ(test::read_text(dir / "one" / f), test::read_text(dir / "shards" / f)) << f;
    }
    EXPECT_EQ(test::count_files(dir / "shards"), 10);
    // A state from another shot is refused, nothing written.
    fs::create_directories(dir / "other");
    r = run_cli({"render", "builtin:torus", "--style", "painterly", "--size", "96x72", "--frames",
                 "10", "-o", (dir / "other/f.png").string(), "--frame-range", "4:5", "--load-state",
                 s1});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("another camera path"), std::string::npos) << r.err;
    EXPECT_EQ(test::count_files(dir / "other"), 0);
    // A state later than the range: refused.
    r = run_cli(
        args({"-o", (dir / "other/f.png").string(), "--frame-range", "2:5", "--load-state", s2}));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("continues at frame 7"), std::string::npos) << r.err;
    EXPECT_EQ(test::count_files(dir / "other"), 0);
}

// Pixels of `img` not equal to the background `bg`.
std::vector<glm::vec4> foreground(const image::Image& img, glm::vec4 bg = glm::vec4(1.0f)) {
    std::vector<glm::vec4> out;
    for (std::size_t i = 0; i < img.pixel_count(); ++i)
        if (glm::any(glm::greaterThan(glm::abs(img.data()[i] - bg), glm::vec4(1.0f / 255))))
            out.push_back(img.data()[i]);
    return out;
}

TEST(CliRender, StyleFileWithRampAndTexture) {
    test::TempDir dir;
    // A 4-texel toon texture, black, red, green, blue from dark to lit: the sphere shows those
    // colours (the tone picks the texel), in bands, and nothing else but their blends.
    image::Image tex(4, 1);
    tex.at(0, 0) = glm::vec4(0, 0, 0, 1);
    tex.at(1, 0) = glm::vec4(1, 0, 0, 1);
    tex.at(2, 0) = glm::vec4(0, 1, 0, 1);
    tex.at(3, 0) = glm::vec4(0, 0, 1, 1);
    image::write_png(dir / "ramp.png", tex);
    test::write_text(dir / "tex.json", R"({"toon": {"texture": "ramp.png"}, "samples": 1})");
    auto r = run_cli({"render", "builtin:sphere", "--style", (dir / "tex.json").string(), "-o",
                      (dir / "out.png").string(), "--size", "64x48"});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::vector<glm::vec4> px = foreground(image::read_image(dir / "out.png"));
    ASSERT_GT(px.size(), 500u);  // the sphere fills about half of the picture
    int red = 0, green = 0, blue = 0;
    for (glm::vec4 c : px) {
        red += c.r > 0.9f && c.g < 0.1f && c.b < 0.1f;
        green += c.g > 0.9f && c.r < 0.1f && c.b < 0.1f;
        blue += c.b > 0.9f && c.r < 0.1f && c.g < 0.1f;
        // Only texels and the blends of neighbours: never all three channels lit.
        EXPECT_LT(std::min({c.r, c.g, c.b}), 0.05f) << c.r << " " << c.g << " " << c.b;
    }
    EXPECT_GT(red, 20);
    EXPECT_GT(green, 20);
    EXPECT_GT(blue, 20);
    // A black-to-white ramp: every pixel a grey, from black (unlit) to near white (lit).
    test::write_text(dir / "ramp.json",
                     R"({"toon": {"ramp": ["#000000", "#ffffff"], "smooth": 0.1}, "samples": 1,
                        "background": "#ff0000"})");
    ASSERT_EQ(run_cli({"render", "builtin:sphere", "--style", (dir / "ramp.json").string(), "-o",
                       (dir / "out2.png").string(), "--size", "64x48"})
                  .code,
              0);
    const std::vector<glm::vec4> grey =
        foreground(image::read_image(dir / "out2.png"), glm::vec4(1, 0, 0, 1));
    ASSERT_GT(grey.size(), 500u);
    float lo = 1, hi = 0;
    for (glm::vec4 c : grey) {
        EXPECT_NEAR(c.r, c.g, 1.0f / 255) << c.r << " " << c.g << " " << c.b;
        EXPECT_NEAR(c.g, c.b, 1.0f / 255);
        lo = std::min(lo, c.g), hi = std::max(hi, c.g);
    }
    EXPECT_LT(lo, 0.02f);
    EXPECT_GT(hi, 0.9f);
}

TEST(CliRender, BadInputsExitWithCode2WriteNothingAndKeepInputs) {
    test::TempDir dir;
    test::write_text(dir / "notes.txt", "This is a shopping list, not a mesh.\n");
    test::write_text(dir / "empty.obj", "");
    test::write_text(dir / "nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
    test::write_text(dir / "malformed.json", "{\n  \"shading\": \"toon\"\n  \"samples\": 4\n}\n");
    test::write_text(dir / "badvalue.json", "{\"lambert\": {\"ambient\": 7}}");
    test::write_text(dir / "corrupt.png",
                     std::string("\x89PNG\r\n\x1a\n", 8) + "garbage garbage garbage");
    test::write_text(dir / "badtex.json", "{\"toon\": {\"texture\": \"corrupt.png\"}}");
    image::write_png(dir / "precious.png", image::Image(2, 2, glm::vec4(0.5f)));
    test::write_text(dir / "precious.json", "{\"toon\": {\"texture\": \"precious.png\"}}");
    const std::string precious = test::read_text(dir / "precious.png");
    const std::string out = (dir / "out.png").string();
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    std::vector<Case> cases = {
        {{"render", (dir / "missing.obj").string(), "-o", out}, "missing.obj: no such file"},
        {{"render", (dir / "notes.txt").string(), "-o", out}, "notes.txt: not a readable mesh"},
        {{"render", (dir / "empty.obj").string(), "-o", out}, "empty.obj: empty file"},
        {{"render", (dir / "nan.obj").string(), "-o", out}, "nan.obj"},
        {{"render", "builtin:teapot", "-o", out}, "unknown built-in mesh"},
        {{"render", "builtin:sphere", "-o", out, "--style", (dir / "malformed.json").string()},
         "malformed.json:3: malformed JSON"},
        {{"render", "builtin:sphere", "-o", out, "--style", (dir / "badvalue.json").string()},
         "lambert.ambient: must be in [0, 1], got 7"},
        {{"render", "builtin:sphere", "-o", out, "--style", (dir / "badtex.json").string()},
         "toon.texture"},
        {{"render", "builtin:sphere", "-o", out, "--style", "nonexistent"},
         "nonexistent: no such file"},
        {{"render", "builtin:sphere", "-o", out, "--size", "0x10"}, "--size"},
        {{"render", "builtin:sphere", "-o", out, "--size", "big"}, "--size"},
        {{"render", "builtin:sphere", "-o", (dir / "out.jpg").string()}, "must be a .png"},
        {{"render", "builtin:sphere", "-o", (dir / "no/such/dir/out.png").string()},
         "does not exist"},
        {{"render", "builtin:sphere", "-o", out, "--camera-path", "spin:3", "--frames", "2"},
         "unknown camera path move"},
        {{"render", "builtin:sphere", "-o", out, "--frames", "0"}, "--frames"},
        {{"render", "builtin:sphere", "-o", out, "--samples", "3"}, "--samples"},
        {{"render", "builtin:sphere", "-o", (dir / "precious.png").string(), "--style",
          (dir / "precious.json").string()},
         "refusing to overwrite an input"},
        {{"render", "builtin:sphere"}, "--output"},
        {{"render", "builtin:sphere", "-o", out, "--frames", "4", "--frame-range", "3:1"},
         "ends before it begins"},
        {{"render", "builtin:sphere", "-o", out, "--frames", "4", "--frame-range", "2:4"},
         "goes past the last frame"},
        {{"render", "builtin:sphere", "-o", out, "--frames", "4", "--frame-range", "x"},
         "not a frame number"},
        {{"render", "builtin:sphere", "-o", out, "--frames", "4", "--load-state",
          (dir / "missing.state").string()},
         "missing.state: --load-state: no such file"},
        {{"render", "builtin:sphere", "-o", out, "--frames", "4", "--load-state",
          (dir / "notes.txt").string()},
         "not a depict render state"},
        {{"render", "builtin:sphere", "-o", out, "--frames", "4", "--save-state",
          (dir / "no/such/dir/s.state").string()},
         "does not exist"},
        {{"render", "builtin:sphere", "-o", out, "--frames", "4", "--state-only"},
         "--state-only saves the state"},
        {{"render", "builtin:sphere", "-o", out, "--camera", "0"}, "defines no camera"},
        {{"render", "builtin:sphere", "-o", out, "--color", "materials"},
         "colour source 'materials': give style, material or tint"},
        {{"render", "builtin:sphere"}, "-o/--output is required (or --list)"},
        {{"render", "builtin:sphere", "-o", out, "--lights", "sun"},
         "--lights sun: give style (the style's lights) or file"},
        {{"render", "builtin:sphere", "-o", out, "--lights", "file"},
         "the mesh file defines no light"},
        {{"render", "builtin:sphere", "--list", "-o", out}, "--list prints what the file holds"},
        {{"render", "builtin:sphere", "-o", out, "--orthographic", "--fov", "20"},
         "--orthographic has no field of view"},
        {{"render", "builtin:sphere", "-o", out, "--animation", "0"},
         "--animation 0: the mesh file has no animation"},
    };
    const fs::path cameras = test::data_file("usr/share/assimp/models/glTF2/cameras/Cameras.gltf");
    if (!cameras.empty()) {
        const std::string c = cameras.string();
        cases.push_back({{"render", c, "-o", out, "--camera", "nope"},
                         "no such camera (its cameras: 0 'nodes[1]' perspective 40.1°, 1 "
                         "'nodes[2]' orthographic)"});
        cases.push_back({{"render", c, "-o", out, "--camera", "7"}, "no such camera"});
        cases.push_back({{"render", c, "-o", out, "--camera", "1", "--orthographic"},
                         "--orthographic frames the model itself: give it without --camera"});
        cases.push_back({{"render", c, "-o", out, "--camera", "0", "--view", "0,0,-1"},
                         "give --view and --fov only without it"});
        cases.push_back({{"render", c, "-o", out, "--camera", "nodes[1]", "--fov", "20"}, "--fov"});
    }
    const fs::path nested = test::data_file(
        "usr/share/assimp/models/Collada/anims_with_full_rotations_between_keys.DAE");
    if (!nested.empty())
        cases.push_back({{"render", nested.string(), "-o", out, "--animation", "walk"},
                         "no such animation (its animations: 0 'animation' 11.97 s, 64 nodes)"});
    const int before = test::count_files(dir.path());
    for (const auto& c : cases) {
        auto r = run_cli(c.args);
        EXPECT_EQ(r.code, 2) << c.message << ": " << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos)
            << "expected '" << c.message << "' in: " << r.err;
        EXPECT_NE(r.err.find("depict: error: "), std::string::npos);
    }
    EXPECT_EQ(test::count_files(dir.path()), before) << "a failed command wrote a file";
    EXPECT_EQ(test::read_text(dir / "precious.png"), precious);
}

// A camera of the file (by index or name) frames the picture as the file says: Cameras.gltf's
// perspective camera at (0.5, 0.5, 3), yfov 0.7, sees the square turned −45° about x between
// the rows and columns a pinhole at that pose puts its corners (computed here from the file's
// numbers: x 0.5 ± 0.5 over a depth of 3 or 3.71, y 0.5 then 0.5 − 0.707 at depth 3.71).
TEST(CliRender, AFileCameraFramesThePictureAsTheFileSays) {
    DEPICT_REQUIRE_DATA(path, "usr/share/assimp/models/glTF2/cameras/Cameras.gltf");
    test::TempDir dir;
    for (const char* which : {"0", "nodes[1]"}) {
        const fs::path out = dir / (std::string(which).size() == 1 ? "index.png" : "name.png");
        auto r = run_cli(
            {"render", path.string(), "--camera", which, "--size", "200x200", "-o", out.string()});
        ASSERT_EQ(r.code, 0) << r.err;
        const image::Image img = image::read_image(out);
        const glm::vec4 bg = img.at(0, 0);
        auto covered = [&](double x, double y) {
            const glm::vec4 c = img.at(static_cast<int>(x), static_cast<int>(y));
            return glm::distance(c, bg) > 0.05f;
        };
        const double f = 100.0 / std::tan(0.35);  // pixels per unit at depth 1
        const double z0 = 3.0, z1 = 3.0 + std::sqrt(0.5);
        const double row_near = 100.0 + 0.5 * f / z0;                    // y = 0, z = 0
        const double row_far = 100.0 - (std::sqrt(0.5) - 0.5) * f / z1;  // y = 0.707, z = -0.707
        const double mid_row = 0.5 * (row_near + row_far);
        EXPECT_TRUE(covered(100, mid_row)) << which;
        EXPECT_FALSE(covered(100, row_near + 4)) << which << ": below the near edge";
        EXPECT_FALSE(covered(100, row_far - 4)) << which << ": above the far edge";
        const double half_near = 0.5 * f / z0;  // x = 0 and 1 at the near edge
        EXPECT_TRUE(covered(100 - half_near + 4, row_near - 2)) << which;
        EXPECT_FALSE(covered(100 - half_near - 4, row_near - 2)) << which;
    }
}

// The file's orthographic camera (Cameras.gltf's second: xmag = ymag = 1 at (0.5, 0.5, 3)):
// parallel rays put the square's x in [0, 1] at columns 50 to 150 of 200 whatever the depth,
// its near edge (y = 0) at row 150 and its far edge (y = 0.707) at row 79.3, where the
// perspective camera's rows differ (the far edge foreshortened).
TEST(CliRender, AnOrthographicFileCameraProjectsAlongParallelRays) {
    DEPICT_REQUIRE_DATA(path, "usr/share/assimp/models/glTF2/cameras/Cameras.gltf");
    test::TempDir dir;
    const fs::path out = dir / "ortho.png";
    auto r = run_cli(
        {"render", path.string(), "--camera", "nodes[2]", "--size", "200x200", "-o", out.string()});
    ASSERT_EQ(r.code, 0) << r.err;
    const image::Image img = image::read_image(out);
    const glm::vec4 bg = img.at(0, 0);
    auto covered = [&](double x, double y) {
        return glm::distance(img.at(static_cast<int>(x), static_cast<int>(y)), bg) > 0.05f;
    };
    const double row_near = 150.0, row_far = 100.0 - (std::sqrt(0.5) - 0.5) * 100.0;
    for (const double row : {row_far + 3, 0.5 * (row_near + row_far), row_near - 3}) {
        EXPECT_TRUE(covered(53, row)) << row;
        EXPECT_TRUE(covered(147, row)) << row;
        EXPECT_FALSE(covered(47, row)) << row;
        EXPECT_FALSE(covered(153, row)) << row;
    }
    EXPECT_FALSE(covered(100, row_near + 3));
    EXPECT_FALSE(covered(100, row_far - 3));
    // --orthographic frames a model itself: a sphere's outline is a circle of its own radius,
    // which fills the picture's height up to the framing's margin (1.08).
    const fs::path sphere = dir / "sphere.png";
    r = run_cli({"render", "builtin:sphere", "--orthographic", "--style", "toon", "--size",
                 "216x216", "-o", sphere.string()});
    ASSERT_EQ(r.code, 0) << r.err;
    const image::Image s = image::read_image(sphere);
    const glm::vec4 sbg = s.at(0, 0);
    double area = 0;
    for (int y = 0; y < s.height(); ++y)
        for (int x = 0; x < s.width(); ++x) area += glm::distance(s.at(x, y), sbg) > 0.05f;
    EXPECT_NEAR(std::sqrt(area / M_PI), 108.0 / 1.08, 1.5);
}

// --animation plays the file's keys: as many frames as it lasts at --fps (11.97 s at 2 a
// second: 24), or --frames; the objects move (frames differ), render and lines alike, and
// --list names the animation.
TEST(CliRender, AnAnimationOfTheFilePlaysItsKeys) {
    DEPICT_REQUIRE_DATA(
        path, "usr/share/assimp/models/Collada/anims_with_full_rotations_between_keys.DAE");
    test::TempDir dir;
    auto r = run_cli({"render", path.string(), "--animation", "animation", "--fps", "2", "--size",
                      "64x48", "-o", (dir / "a.png").string(), "-q"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(test::count_files(dir.path()), 24);
    EXPECT_FALSE(test::read_text(dir / "a_0000.png") == test::read_text(dir / "a_0006.png"));
    r = run_cli({"lines", path.string(), "--animation", "0", "--frames", "3", "--fps", "0.25",
                 "--size", "320x240", "-o", (dir / "l.svg").string(), "-q"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_FALSE(test::read_text(dir / "l_0000.svg") == test::read_text(dir / "l_0001.svg"));
    r = run_cli({"lines", path.string(), "--animation", "0", "--fps", "0", "-o",
                 (dir / "bad.svg").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--fps must be in (0, 1000]"), std::string::npos) << r.err;
    // --animation-start 3 at 2 frames a second: 6 frames fewer (the frames themselves are
    // FileAnimation.AStartTimeShiftsTheFrames's; the framing holds what the shorter run sweeps).
    r = run_cli({"render", path.string(), "--animation", "0", "--fps", "2", "--animation-start",
                 "3", "--size", "64x48", "-o", (dir / "s.png").string(), "-q"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "s_0017.png"));
    EXPECT_FALSE(fs::exists(dir / "s_0018.png"));
    r = run_cli({"render", path.string(), "--animation", "0", "--animation-start", "-1", "-o",
                 (dir / "bad.png").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--animation-start must be in [0, 1e6]"), std::string::npos) << r.err;
    const auto list = run_cli({"render", path.string(), "--list"});
    EXPECT_NE(list.out.find("animations:\n  0 'animation' 11.97 s, 64 nodes"), std::string::npos)
        << list.out;
}

// render FILE --list: the file as authored, nothing written — the milk truck's five objects
// (the truck's three primitives, the wheels twice) with their materials, the four materials
// with the glass's colour as the file gives it (diffuse 0, 0.0405, 0.0212 linear: #003928 in
// sRGB) and the one texture, 2048 × 2048; the cameras of Cameras.gltf as --camera names them.
TEST(CliRender, ListShowsTheFilesObjectsMaterialsTexturesAndCameras) {
    DEPICT_REQUIRE_DATA(truck, "usr/share/assimp/models/glTF/CesiumMilkTruck/CesiumMilkTruck.gltf");
    test::TempDir dir;
    auto r = run_cli({"render", truck.string(), "--list"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("3624 triangles, 5 objects, 4 materials, 1 textures, 0 cameras"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("'Effect-glass' #003928"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("0 'CesiumMilkTruck.png' 2048x2048"), std::string::npos) << r.out;
    auto j = run_cli({"render", truck.string(), "--list", "--json"});
    ASSERT_EQ(j.code, 0) << j.err;
    const auto doc = nlohmann::json::parse(j.out);
    ASSERT_EQ(doc["objects"].size(), 5u);
    int wheels = 0;
    for (const auto& o : doc["objects"]) wheels += o.value("material", "") == "Effect-wheels";
    EXPECT_EQ(wheels, 2);
    EXPECT_EQ(doc["textures"][0]["width"], 2048);
    EXPECT_EQ(test::count_files(dir.path()), 0);
    DEPICT_REQUIRE_DATA(cameras, "usr/share/assimp/models/glTF2/cameras/Cameras.gltf");
    auto c = run_cli({"render", cameras.string(), "--list"});
    ASSERT_EQ(c.code, 0) << c.err;
    EXPECT_NE(c.out.find("cameras:\n  0 'nodes[1]' perspective 40.1°\n  1 'nodes[2]' orthographic"),
              std::string::npos)
        << c.out;
}

// --lights file: the file's lights replace the style's. Collada/lights.dae's key light is a
// point lamp above its model's side (0, 1, −1): lit by it, the model's side toward −z is lighter
// than the side toward +z, which the style's upper-left camera light does not give.
TEST(CliRender, TheFilesLightsLightTheModel) {
    DEPICT_REQUIRE_DATA(path, "usr/share/assimp/models/Collada/lights.dae");
    test::TempDir dir;
    for (const char* lights : {"style", "file"}) {
        const fs::path out = dir / (std::string(lights) + ".png");
        auto r = run_cli({"render", path.string(), "--style", "lambert", "--lights", lights,
                          "--view", "-1,0,0", "--size", "160x120", "-o", out.string()});
        ASSERT_EQ(r.code, 0) << r.err;
    }
    EXPECT_FALSE(test::read_text(dir / "style.png") == test::read_text(dir / "file.png"));
    // Seen along −x (the view's right is −z): the right half lit more than the left.
    const image::Image img = image::read_image(dir / "file.png");
    const glm::vec4 bg = img.at(0, 0);
    double left = 0, right = 0;
    int nl = 0, nr = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            const glm::vec4 p = img.at(x, y);
            if (glm::distance(p, bg) < 1e-3f) continue;
            (x < img.width() / 2 ? left : right) += p.g;
            ++(x < img.width() / 2 ? nl : nr);
        }
    ASSERT_GT(nl, 100);
    ASSERT_GT(nr, 100);
    EXPECT_GT(right / nr, left / nl + 0.05);
}

// A mesh without materials has white ones: every renderer gives the style's own picture when
// its colours are tinted by them (the same bytes), from the toon ramp to the painting's
// strokes and the patterns' paper or shaded surface.
TEST(CliRender, TintByTheWhiteOfAMeshWithoutMaterialsIsTheStyle) {
    test::TempDir dir;
    for (const char* style :
         {"toon", "phong", "xtoon-plastic", "halftone", "hatching-ink-toon", "painterly"}) {
        std::string bytes[2];
        for (int k = 0; k < 2; ++k) {
            const fs::path out = dir / (std::string(style) + std::to_string(k) + ".png");
            std::vector<std::string> args = {"render", "builtin:torus", "--style", style,
                                             "--size", "160x120",       "-o",      out.string()};
            if (k == 1) args.insert(args.end(), {"--color", "tint"});
            auto r = run_cli(args);
            ASSERT_EQ(r.code, 0) << style << ": " << r.err;
            bytes[k] = test::read_text(out);
        }
        EXPECT_TRUE(bytes[0] == bytes[1]) << style;
    }
}

TEST(CliDemo, BadInputsExitWith2) {
    test::TempDir dir;
    test::write_text(dir / "file", "not a folder");
    auto a = run_cli({"demo", "-o", (dir / "file").string()});
    EXPECT_EQ(a.code, 2) << a.err;
    EXPECT_NE(a.err.find("depict: error: "), std::string::npos);
    EXPECT_EQ(test::read_text(dir / "file"), "not a folder");
    auto b = run_cli({"demo", "-o", (dir / "g").string(), "--size", "0x0"});
    EXPECT_EQ(b.code, 2);
    EXPECT_NE(b.err.find("--size"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(dir / "g"));
}

TEST(CliDemo, WritesAGalleryWhoseImagesExist) {
    test::TempDir dir;
    auto r = run_cli({"demo", "-o", (dir / "g").string(), "--size", "160x120", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    std::string html = test::read_text(dir / "g/index.html");
    EXPECT_NE(html.find("Toon shading"), std::string::npos);
    EXPECT_NE(html.find("Colour differences"), std::string::npos);
    EXPECT_NE(html.find("depict render"), std::string::npos);
    // Every image the page shows exists and decodes (SVGs read back with strokes).
    std::size_t pos = 0;
    int images = 0;
    while ((pos = html.find("<img src=\"", pos)) != std::string::npos) {
        pos += 10;
        std::string src = html.substr(pos, html.find('"', pos) - pos);
        if (fs::path(src).extension() == ".svg") {
            drawing::Drawing d;
            EXPECT_NO_THROW(d = drawing::read_svg(dir / "g" / src)) << src;
            EXPECT_GT(d.strokes.size(), 0u) << src;
        } else {
            EXPECT_NO_THROW(image::read_image(dir / "g" / src)) << src;
        }
        ++images;
    }
    EXPECT_GE(images, 8);
}

}  // namespace
}  // namespace depict

namespace depict {
namespace {

TEST(CliToonTexture, BuiltinAndSpecFileAndBadInputs) {
    test::TempDir dir;
    auto r = test::run_cli({"toon-texture", "receding", "-o", (dir / "r.png").string()});
    ASSERT_EQ(r.code, 0) << r.err;
    image::Image t = image::read_image(dir / "r.png");
    EXPECT_EQ(t.width(), 256);
    EXPECT_EQ(t.height(), 64);
    test::write_text(dir / "spec.json",
                     R"({"width": 32, "height": 8, "base": {"ramp": ["#000", "#fff"]},
        "operators": [{"op": "alpha", "amount": 1}]})");
    ASSERT_EQ(test::run_cli(
                  {"toon-texture", (dir / "spec.json").string(), "-o", (dir / "s.png").string()})
                  .code,
              0);
    image::Image s = image::read_image(dir / "s.png");
    EXPECT_EQ(s.at(3, 0).a, 1.0f);  // D = 1
    EXPECT_EQ(s.at(3, 7).a, 0.0f);  // D = 0
    test::write_text(dir / "bad.json",
                     R"({"base": {"ramp": ["#000"]}, "operators": [{"op": "blur", "amount": 3}]})");
    auto bad = test::run_cli(
        {"toon-texture", (dir / "bad.json").string(), "-o", (dir / "bad.png").string()});
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("operators[0].amount: must be in [0, 1], got 3"), std::string::npos)
        << bad.err;
    auto missing = test::run_cli(
        {"toon-texture", (dir / "none.json").string(), "-o", (dir / "m.png").string()});
    EXPECT_EQ(missing.code, 2);
    EXPECT_FALSE(std::filesystem::exists(dir / "bad.png"));
    EXPECT_FALSE(std::filesystem::exists(dir / "m.png"));
}

// Fraction of pixels that are background in one picture and not in the other: how far two
// renders of one mesh disagree about where the model is.
double coverage_difference(const image::Image& a, const image::Image& b, glm::vec4 bg) {
    std::size_t differ = 0;
    auto is_bg = [&](glm::vec4 c) {
        return glm::all(glm::lessThanEqual(glm::abs(c - bg), glm::vec4(1.0f / 255)));
    };
    for (std::size_t i = 0; i < a.pixel_count(); ++i)
        differ += is_bg(a.data()[i]) != is_bg(b.data()[i]);
    return static_cast<double>(differ) / static_cast<double>(a.pixel_count());
}

TEST(CliXToon, TheIssueExampleWorksAsWritten) {
    test::TempDir dir;
    const std::string with = R"("detail": {"map": "depth", "zmin": 2.0, "r": 4.0},)";
    for (const std::string& detail : {with, std::string()})
        test::write_text(dir / (detail.empty() ? "plain.json" : "xtoon.json"),
                         R"({"renderer": "xtoon", "texture": "data/toon/receding.png", )" + detail +
                             R"( "shape": {"abstraction": "ellipsoid", "weight": 0.5}})");
    for (const char* name : {"xtoon", "plain"}) {
        auto r = test::run_cli({"render", "builtin:torus", "--style",
                                (dir / (std::string(name) + ".json")).string(), "-o",
                                (dir / (std::string(name) + ".png")).string(), "--size", "80x60"});
        ASSERT_EQ(r.code, 0) << r.err;
    }
    const image::Image x = image::read_image(dir / "xtoon.png"),
                       plain = image::read_image(dir / "plain.png");
    EXPECT_EQ(x.width(), 80);
    // The depth map changes the shading, not where the torus is.
    EXPECT_GT(test::fraction_different(x, plain, 0.05f), 0.05);
    EXPECT_LT(coverage_difference(x, plain, glm::vec4(1.0f)), 0.01);
}

TEST(CliXToon, EveryPresetRenders) {
    // Every xtoon-*.json under data/styles (listed from the source tree, so a new preset is
    // tested too) renders a shaded sphere that differs from plain toon shading.
    test::TempDir dir;
    ASSERT_EQ(test::run_cli({"render", "builtin:sphere", "-o", (dir / "toon.png").string(),
                             "--size", "48x36"})
                  .code,
              0);
    const image::Image toon = image::read_image(dir / "toon.png");
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(
             std::filesystem::path(DEPICT_SOURCE_DIR) / "data/styles")) {
        const std::string st = e.path().stem().string();
        if (e.path().extension() != ".json" || st.rfind("xtoon-", 0) != 0) continue;
        ++n;
        const fs::path out = dir / (st + ".png");
        auto r = test::run_cli(
            {"render", "builtin:sphere", "--style", st, "-o", out.string(), "--size", "48x36"});
        ASSERT_EQ(r.code, 0) << st << ": " << r.err;
        const image::Image img = image::read_image(out);
        EXPECT_GT(foreground(img, img.at(0, 0)).size(), 300u) << st;  // a sphere, not a flat fill
        EXPECT_GT(test::fraction_different(img, toon, 0.02f), 0.02) << st;
    }
    EXPECT_GE(n, 18);
}

TEST(CliXToon, MotionMapChangesWithTheCameraPath) {
    test::TempDir dir;
    auto r = test::run_cli({"render", "builtin:torus", "--style", "xtoon-motion", "--frames", "3",
                            "--camera-path", "orbit:60", "-o", (dir / "m.png").string(), "--size",
                            "64x48"});
    ASSERT_EQ(r.code, 0) << r.err;
    // Frame 0 has no previous frame (full detail); later frames moved: coarser detail.
    image::Image f0 = image::read_image(dir / "m_0000.png"),
                 f2 = image::read_image(dir / "m_0002.png");
    EXPECT_GT(test::fraction_different(f0, f2, 0.05f), 0.05);
}

TEST(CliXToon, BadStylesExitWith2AndNameThePath) {
    test::TempDir dir;
    struct Case {
        const char* json;
        const char* message;
    };
    for (const Case& c :
         {Case{R"({"renderer": "xtoon", "detail": {"map": "depth", "r": 0.5}})",
               "detail.r: must be > 1, got 0.5"},
          Case{R"({"renderer": "xtoon", "detail": {"map": "focus", "focus_pixel": [9999, 5]}})",
               "focus_pixel"},
          Case{R"({"renderer": "xtoon", "detail": {"map": "vertex"}})", "vertex colours"},
          Case{R"({"renderer": "xtoon", "texture": "nope"})", "texture:"},
          Case{R"({"renderer": "xtoon", "layers": [{"blend": "burn"}]})", "layers[0].blend"}}) {
        test::write_text(dir / "s.json", c.json);
        auto r = test::run_cli({"render", "builtin:sphere", "--style", (dir / "s.json").string(),
                                "-o", (dir / "o.png").string(), "--size", "32x24"});
        EXPECT_EQ(r.code, 2) << c.json;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        EXPECT_FALSE(std::filesystem::exists(dir / "o.png"));
    }
}

}  // namespace
}  // namespace depict

namespace depict {
namespace {

// The style examples the docs show render as documented.
TEST(CliXToon, DocsExamplesRender) {
    test::TempDir dir;
    const std::filesystem::path examples =
        std::filesystem::path(DEPICT_SOURCE_DIR) / "docs/examples";
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(examples)) {
        if (e.path().extension() != ".json") continue;
        std::string mesh = "builtin:sphere";
        if (e.path().stem() == "vertex") {
            mesh = "/usr/share/assimp/models/OBJ/cube_with_vertexcolors.obj";
            if (!std::filesystem::exists(mesh)) continue;
        }
        const fs::path out = dir / (e.path().stem().string() + ".png");
        auto r = test::run_cli(
            {"render", mesh, "--style", e.path().string(), "-o", out.string(), "--size", "48x36"});
        ASSERT_EQ(r.code, 0) << e.path() << ": " << r.err;
        // A shaded model: some pixels away from the background, several tones among them.
        const image::Image img = image::read_image(out);
        const std::vector<glm::vec4> px = foreground(img, img.at(0, 0));
        EXPECT_GT(px.size(), 100u) << e.path();
        float lo = 1, hi = 0;
        for (glm::vec4 c : px) {
            const float l = (c.r + c.g + c.b) / 3;
            lo = std::min(lo, l), hi = std::max(hi, l);
        }
        EXPECT_GT(hi - lo, 0.1f) << e.path();
        ++n;
    }
    EXPECT_GE(n, 9);
}

}  // namespace
}  // namespace depict
