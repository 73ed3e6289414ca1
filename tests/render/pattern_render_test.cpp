// Dynamic patterns rendered (ch. 4.3): halftone coverage grows monotonically with darkness;
// every kind renders; the pattern follows the object (a pan moves the dots with it) and a
// screen-fixed pattern does not; the CLI writes frames and the sliding report.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <glm/trigonometric.hpp>
#include <nlohmann/json.hpp>

#include "depict/core/error.h"
#include "depict/gl/context.h"
#include "depict/image/io.h"
#include "depict/mesh/procedural.h"
#include "depict/render/patterns/pattern_renderer.h"
#include "helpers.h"

namespace depict::render {
namespace {

constexpr int W = 200, H = 160;

// A style whose tone is the constant grey `g` (a one-colour ramp) and no back light.
scene::Style constant_tone(const std::string& kind, double g) {
    const int v = static_cast<int>(std::lround(255 * g));
    const std::string hex = fmt::format("#{:02x}{:02x}{:02x}", v, v, v);
    return scene::parse_style("{\"renderer\": \"" + kind +
                                  "\", \"background\": \"#ffffff\", \"samples\": 1, \"toon\": "
                                  "{\"ramp\": [\"" +
                                  hex +
                                  "\"]}, \"pattern\": {\"period\": 6, \"ink\": \"#000000\", "
                                  "\"paper\": \"#ffffff\", \"backlight\": {\"strength\": 0}}}",
                              "test.json");
}

// Fraction of the pixels darker than mid-grey (ink), over the whole image.
double ink_fraction(const image::Image& img) {
    double ink = 0;
    for (const auto& p : img.pixels()) ink += (p.r + p.g + p.b) / 3.0f < 0.5f ? 1.0 : 0.0;
    return ink / static_cast<double>(img.pixel_count());
}

mesh::TriangleMesh plane() {
    // A square facing the camera, filling the view.
    mesh::TriangleMesh m;
    m.positions = {{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}};
    m.normals.assign(4, glm::vec3(0, 0, 1));
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    m.vertex_object.assign(4, 0);
    m.object_names = {"plane"};
    return m;
}

scene::Camera front_camera() {
    scene::Camera c;
    c.eye = {0, 0, 3};
    c.target = {0, 0, 0};
    return c;
}

TEST(PatternRenderer, HalftoneCoverageGrowsWithDarkness) {
    gl::headless_context();
    const mesh::TriangleMesh m = plane();
    const gl::MeshBuffer gpu(m);
    PatternRenderer r(PatternKind::Halftone);
    double prev = -1;
    for (double g = 0.9; g >= 0.05; g -= 0.1) {
        const scene::Style st = constant_tone("halftone", g);
        const PatternStyle ps = pattern_from_style(st);
        PatternAnimator anim(m, ps, front_camera(), W, H);
        const double f = ink_fraction(r.render(gpu, front_camera(), st, ps, anim.frames(), W, H));
        EXPECT_GE(f, prev - 0.002) << "grey " << g;  // never less ink for a darker tone
        if (g > 0.25 && g < 0.85) {
            EXPECT_GT(f, prev + 0.02) << "grey " << g;  // and more in the mids
        }
        prev = f;
    }
    EXPECT_GT(prev, 0.8);  // near black: nearly all ink
}

// The mean luminance of an image.
double mean_luminance(const image::Image& img) {
    double sum = 0;
    for (const auto& p : img.pixels()) sum += 0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b;
    return sum / static_cast<double>(img.pixel_count());
}

TEST(PatternRenderer, LodTransitionKeepsTheTone) {
    // A flat tone through a whole level-of-detail transition (the frame's cumulative scale from
    // 1 to 2, where the pattern at s has blended into the one at s/2): the picture neither
    // lightens nor darkens — the mean ink stays within 0.03 of its value at s = 1 (before the
    // tone correction the halftone morph lost up to 0.35 half way),
    // for the halftone morph and for the alpha blend of hatching and paper.
    gl::headless_context();
    const mesh::TriangleMesh m = plane();
    const gl::MeshBuffer gpu(m);
    for (const char* kind : {"halftone", "hatching", "paper"})
        for (double g : {0.3, 0.5, 0.7}) {
            const scene::Style st = constant_tone(kind, g);
            const PatternStyle ps = pattern_from_style(st);
            PatternRenderer r(ps.kind);
            PatternAnimator anim(m, ps, front_camera(), 2 * W, 2 * H);
            std::vector<PatternFrame> frames = anim.frames();
            double ref = 0;
            for (double s : {1.0, 1.2, 1.4, 1.5, 1.6, 1.8, 1.99}) {
                // Scale the frame about its origin: the pattern's period grows with s.
                frames[0].u = anim.frames()[0].u * s;
                frames[0].v = anim.frames()[0].v * s;
                frames[0].scale = s;
                const double ink = 1.0 - mean_luminance(r.render(gpu, front_camera(), st, ps,
                                                                 frames, 2 * W, 2 * H));
                if (s == 1.0) {
                    ref = ink;
                    EXPECT_GT(ink, 0.1) << kind << " grey " << g;
                    continue;
                }
                EXPECT_NEAR(ink, ref, 0.03) << kind << " grey " << g << " scale " << s;
            }
        }
}

TEST(PatternRenderer, PaperEffectOnHatchingKeepsTheMeanInk) {
    // Hatching with the paper effect (paper_contrast 0.8): the ink fails in the grain's
    // hollows — the picture changes, never with more ink than the plain hatching anywhere, and
    // keeps most of it (on the grain's high points, half the paper, the ink is whole).
    gl::headless_context();
    const mesh::TriangleMesh m = plane();
    const gl::MeshBuffer gpu(m);
    scene::Style grainy = scene::parse_style(
        R"({"renderer": "hatching", "background": "#ffffff", "samples": 1,
            "toon": {"ramp": ["#808080"]},
            "pattern": {"period": 12, "ink": "#000000", "paper": "#ffffff",
                        "backlight": {"strength": 0}, "paper_contrast": 0.8}})",
        "test.json");
    scene::Style plain12 = scene::parse_style(
        R"({"renderer": "hatching", "background": "#ffffff", "samples": 1,
            "toon": {"ramp": ["#808080"]},
            "pattern": {"period": 12, "ink": "#000000", "paper": "#ffffff",
                        "backlight": {"strength": 0}}})",
        "test.json");
    const PatternStyle pa = pattern_from_style(plain12), pb = pattern_from_style(grainy);
    EXPECT_EQ(pa.paper_contrast, 0.0f);
    PatternRenderer r(PatternKind::Hatching);
    PatternAnimator anim(m, pa, front_camera(), 2 * W, 2 * H);
    const image::Image ia = r.render(gpu, front_camera(), plain12, pa, anim.frames(), 2 * W, 2 * H);
    const image::Image ib = r.render(gpu, front_camera(), grainy, pb, anim.frames(), 2 * W, 2 * H);
    EXPECT_GT(test::fraction_different(ia, ib, 0.05f), 0.05);
    int darker = 0;
    for (std::size_t i = 0; i < ia.pixels().size(); ++i)
        darker += ib.pixels()[i].g < ia.pixels()[i].g - 1.0f / 255.0f ? 1 : 0;
    EXPECT_EQ(darker, 0);
    const double ink_a = 1.0 - mean_luminance(ia), ink_b = 1.0 - mean_luminance(ib);
    EXPECT_LT(ink_b, ink_a);
    EXPECT_GT(ink_b, 0.6 * ink_a);
    // A grain picture on hatching needs the paper effect.
    try {
        scene::Style bad = scene::parse_style(
            R"({"renderer": "hatching", "pattern": {"texture": "grain.png"}})", "bad.json");
        pattern_from_style(bad);
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("pattern.texture"), std::string::npos) << e.what();
    }
}

TEST(PatternRenderer, EveryKindRendersAndTheDotsFollowAPan) {
    gl::headless_context();
    const mesh::TriangleMesh m = plane();
    const gl::MeshBuffer gpu(m);
    for (const char* kind : {"halftone", "hatching", "paper"}) {
        const scene::Style st = constant_tone(kind, 0.5);
        const PatternStyle ps = pattern_from_style(st);
        PatternRenderer r(ps.kind);
        PatternAnimator anim(m, ps, front_camera(), W, H);
        const image::Image a = r.render(gpu, front_camera(), st, ps, anim.frames(), W, H);
        double mean = 0, var = 0;
        for (const auto& p : a.pixels()) mean += p.r;
        mean /= static_cast<double>(a.pixel_count());
        for (const auto& p : a.pixels()) var += (p.r - mean) * (p.r - mean);
        EXPECT_GT(std::sqrt(var / static_cast<double>(a.pixel_count())), 0.05)
            << kind << ": no marks";
        EXPECT_GT(mean, 0.1) << kind;
        EXPECT_LT(mean, 0.9) << kind;
    }
    // Pan by a whole number of pixels: the tracked pattern moves with the plane, so the
    // picture shifts by the same amount (compare the overlapping part).
    const scene::Style st = constant_tone("halftone", 0.5);
    const PatternStyle ps = pattern_from_style(st);
    PatternRenderer r(ps.kind);
    PatternAnimator anim(m, ps, front_camera(), W, H);
    const image::Image a = r.render(gpu, front_camera(), st, ps, anim.frames(), W, H);
    scene::Camera moved = front_camera();
    // The plane spans 2·3·tan(17.5°) world units over H pixels: 10 pixels to the left.
    const float world_per_px = 2.0f * 3.0f * std::tan(glm::radians(17.5f)) / H;
    moved.eye.x += 10 * world_per_px;
    moved.target.x += 10 * world_per_px;
    const auto step = anim.advance(front_camera(), moved);
    EXPECT_LT(step.tracked[0].p95, 0.01);
    const image::Image b = r.render(gpu, moved, st, ps, anim.frames(), W, H);
    int same = 0, total = 0;
    for (int y = 20; y < H - 20; ++y)
        for (int x = 30; x < W - 30; ++x) {
            ++total;
            same += std::abs(a.at(x, y).r - b.at(x - 10, y).r) < 0.1f;
        }
    EXPECT_GT(static_cast<double>(same) / total, 0.97);
}

TEST(PatternRenderer, LinesAreDrawnOverThePattern) {
    test::TempDir dir;
    const std::string base =
        "{\"renderer\": \"halftone\", \"background\": \"#ffffff\", \"pattern\": {\"paper\": "
        "\"#ffffff\", \"ink\": \"#000000\"";
    test::write_text(dir / "plain.json", base + "}}");
    test::write_text(dir / "lines.json",
                     base + ", \"lines\": {\"kinds\": \"silhouette\", \"width\": 3}}}");
    for (const char* s : {"plain", "lines"}) {
        const auto r = test::run_cli(
            {"render", "builtin:sphere", "--style", (dir / (std::string(s) + ".json")).string(),
             "-o", (dir / (std::string(s) + ".png")).string(), "--size", "160x120"});
        ASSERT_EQ(r.code, 0) << r.err;
    }
    const double plain = ink_fraction(image::read_image(dir / "plain.png"));
    const double lined = ink_fraction(image::read_image(dir / "lines.png"));
    // A 3-pixel ring around a sphere of radius ~50 pixels: ~940 pixels, 5 % of 160 × 120.
    EXPECT_GT(lined, plain + 0.02);
    test::write_text(dir / "bad.json", base + ", \"lines\": {\"kinds\": \"outline\"}}}");
    const auto bad = test::run_cli({"render", "builtin:sphere", "--style",
                                    (dir / "bad.json").string(), "-o", (dir / "bad.png").string()});
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("pattern.lines.kinds"), std::string::npos) << bad.err;
}

TEST(PatternRenderer, PaperGrainFromAPicture) {
    test::TempDir dir;
    // A grain of vertical stripes: the paper's ink follows it, unlike the procedural grain.
    image::Image grain(32, 32);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x)
            grain.at(x, y) = glm::vec4(glm::vec3(x < 16 ? 0.0f : 1.0f), 1.0f);
    image::write_png(dir / "grain.png", grain);
    const std::string base = "{\"renderer\": \"paper\", \"pattern\": {\"period\": 40";
    test::write_text(dir / "tex.json", base + ", \"texture\": \"grain.png\"}}");
    test::write_text(dir / "proc.json", base + "}}");
    for (const char* s : {"tex", "proc"}) {
        const auto r = test::run_cli(
            {"render", "builtin:sphere", "--style", (dir / (std::string(s) + ".json")).string(),
             "-o", (dir / (std::string(s) + ".png")).string(), "--size", "160x120"});
        ASSERT_EQ(r.code, 0) << r.err;
    }
    EXPECT_GT(test::fraction_different(image::read_image(dir / "tex.png"),
                                       image::read_image(dir / "proc.png"), 0.05f),
              0.05);
    test::write_text(dir / "missing.json", base + ", \"texture\": \"nope.png\"}}");
    const auto bad =
        test::run_cli({"render", "builtin:sphere", "--style", (dir / "missing.json").string(), "-o",
                       (dir / "m.png").string()});
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("pattern.texture"), std::string::npos) << bad.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "m.png"));
}

TEST(PatternRenderer, CliObjectMotionTracksEachObject) {
    // The pair under a still camera: the torus rolls about the view axis and the sphere moves
    // and grows — similarities on the screen but for perspective (the torus' tube and the
    // sphere have depth), so the tracked pattern slides a small fraction of what a
    // screen-fixed one does. (The exact case, flat objects, is in pattern_frame_test.)
    test::TempDir dir;
    auto r = test::run_cli(
        {"render", "builtin:pair", "--style", "halftone", "-o", (dir / "p.png").string(), "--size",
         "240x160", "--frames", "3", "--view", "0,0,-1", "--object-motion",
         "0:spin:40,z+1:move:0,0.2,0+1:scale:1.3", "--report", (dir / "p.json").string()});
    ASSERT_EQ(r.code, 0) << r.err;
    for (int i = 0; i < 3; ++i)
        EXPECT_TRUE(std::filesystem::exists(dir / fmt::format("p_{:04d}.png", i)));
    const auto j = nlohmann::json::parse(test::read_text(dir / "p.json"));
    ASSERT_EQ(j["frames"].size(), 2u);
    for (const auto& f : j["frames"]) {
        ASSERT_EQ(f["objects"].size(), 2u);
        for (const auto& o : f["objects"]) {
            EXPECT_GT(o["shower_door"]["mean"].get<double>(), 5.0) << o.dump();
            EXPECT_LT(o["tracked"]["mean"].get<double>(),
                      0.1 * o["shower_door"]["mean"].get<double>())
                << o.dump();
            EXPECT_LT(o["tracked"]["p95"].get<double>(), 2.0) << o.dump();
        }
    }
    // Bad descriptions: exit 2, nothing written.
    for (const char* bad : {"5:spin:10", "0:wobble:3", "0:move:1", "x"}) {
        r = test::run_cli({"render", "builtin:pair", "-o", (dir / "bad.png").string(), "--frames",
                           "2", "--object-motion", bad});
        EXPECT_EQ(r.code, 2) << bad;
        EXPECT_NE(r.err.find("--object-motion"), std::string::npos) << r.err;
        EXPECT_FALSE(std::filesystem::exists(dir / "bad_0000.png"));
    }
}

TEST(PatternRenderer, CliWritesFramesAndTheSlidingReport) {
    test::TempDir dir;
    auto r = test::run_cli({"render", "builtin:sphere", "--style", "halftone", "-o",
                            (dir / "h.png").string(), "--size", "160x120", "--frames", "3",
                            "--camera-path", "orbit:20", "--report", (dir / "s.json").string()});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(test::read_text(dir / "s.json"));
    ASSERT_EQ(j["frames"].size(), 2u);
    for (const auto& f : j["frames"]) {
        const auto& o = f["objects"][0];
        EXPECT_LT(o["tracked"]["mean"].get<double>(), o["shower_door"]["mean"].get<double>());
    }
    r = test::run_cli({"render", "builtin:sphere", "--style", "toon", "-o",
                       (dir / "t.png").string(), "--report", (dir / "t.json").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--report"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(dir / "t.png"));
    r = test::run_cli({"render", "builtin:sphere", "--style", (dir / "missing_style.json").string(),
                       "-o", (dir / "u.png").string()});
    EXPECT_EQ(r.code, 2);
    test::write_text(dir / "bad.json",
                     "{\"renderer\": \"halftone\", \"pattern\": {\"period\": 0}}");
    r = test::run_cli({"render", "builtin:sphere", "--style", (dir / "bad.json").string(), "-o",
                       (dir / "u.png").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("pattern.period"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace depict::render
