// Painterly rendering (ch. 3) against properties: coverage with k = 0.5 (every pixel of the
// object's mask painted), stroke density in the picture under a 4× zoom, colour and depth
// cut-offs (no stroke crosses a colour edge or a silhouette by more than its thickness, and
// without the cut-off they do), fuzzy visibility (no back-facing stroke), aging (monotonic,
// complete, nothing appears or goes at full opacity), determinism, style errors.
#include "depict/render/painterly/painterly.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <map>

#include "depict/core/error.h"
#include "depict/gl/context.h"
#include "depict/image/io.h"
#include "depict/mesh/procedural.h"
#include "depict/render/toon/toon_renderer.h"
#include "helpers.h"

namespace depict::render {
namespace {

scene::Style style(const std::string& painterly, const std::string& extra = "") {
    return scene::parse_style(
        R"({"renderer": "painterly", "background": "transparent", "samples": 1,
            "lights": [{"direction": [0, 0, 1], "space": "camera"}], )" +
            extra + R"("painterly": )" + painterly + "}",
        "test.json");
}

// Plain strokes: no jitter, hard ends, a solid brush.
const std::string kPlain =
    R"("jitter": {"color": 0, "size": 0, "angle": 0}, "brush": "square", "end_fade": 0)";

scene::Camera looking_down_z(float distance, float fov = 35.0f) {
    scene::Camera c;
    c.eye = {0, 0, distance};
    c.target = {0, 0, 0};
    c.fov_y_deg = fov;
    c.near_plane = 0.05f;
    c.far_plane = 200;
    return c;
}

// The sphere's projected radius in pixels for a camera on the z axis.
float sphere_radius_px(const scene::Camera& c, int height) {
    const float d = glm::length(c.eye);
    return std::tan(std::asin(1.0f / d)) / std::tan(glm::radians(c.fov_y_deg) / 2) * height / 2;
}

TEST(Painterly, CoverageWithKHalfPaintsTheWholeMask) {
    gl::headless_context();
    constexpr int W = 240, H = 180;
    const mesh::TriangleMesh m = mesh::make_sphere(1.0f, 24, 48);
    const scene::Camera cam = looking_down_z(4.0f);
    const scene::Style st = style(R"({"epsilon": 8, "k": 0.5, "length": 16, )" + kPlain +
                                  R"(, "color_threshold": false, "depth_threshold": false,
                                     "visibility": false})");
    PainterlyRenderer r(m, painterly_from_style(st));
    const image::Image paint = r.render(cam, st, W, H, false);
    // The mask: the sphere rendered plainly (pixel centres it covers).
    scene::Style plain = scene::load_style("toon");
    plain.background = glm::vec4(0.0f);
    plain.samples = 1;
    gl::MeshBuffer gpu(m);
    ToonRenderer toon;
    const image::Image mask = toon.render(gpu, cam, plain, toon_shading_from_style(plain), W, H);
    int inside = 0, unpainted = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            if (mask.at(x, y).a > 0.5f) {
                ++inside;
                unpainted += paint.at(x, y).a < 0.99f ? 1 : 0;
            }
    EXPECT_GT(inside, 5000);
    EXPECT_EQ(unpainted, 0);
    // With k = 8 (partial coverage) holes appear: the test can fail.
    const scene::Style sparse = style(R"({"epsilon": 8, "k": 8, "length": 16, )" + kPlain +
                                      R"(, "color_threshold": false, "depth_threshold": false,
                                         "visibility": false})");
    PainterlyRenderer r3(m, painterly_from_style(sparse));
    const image::Image holes = r3.render(cam, sparse, W, H, false);
    int missed = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) missed += mask.at(x, y).a > 0.5f && holes.at(x, y).a < 0.99f;
    EXPECT_GT(missed, 100);
}

TEST(Painterly, DensityStaysWithinTwentyPercentOverA4xZoom) {
    gl::headless_context();
    constexpr int W = 400, H = 400;
    const mesh::TriangleMesh m = mesh::make_sphere(1.0f, 32, 64);
    const scene::Style st = style(R"({"epsilon": 8, "k": 1, "length": 16})");
    PainterlyRenderer r(m, painterly_from_style(st));
    std::vector<double> density;
    for (int i = 0; i <= 8; ++i) {
        // The field of view narrowed up to 4 times: the sphere's radius from 40 to 160 pixels.
        const float zoom = std::pow(4.0f, i / 8.0f);
        scene::Camera cam = looking_down_z(12.0f);
        cam.fov_y_deg = glm::degrees(2.0f * std::atan(std::tan(glm::radians(35.0f) / 2) / zoom));
        r.render(cam, st, W, H, false);
        const float rad = sphere_radius_px(cam, H);
        density.push_back(r.stats()[0].drawn / (M_PI * rad * rad));
    }
    double mean = 0;
    for (double d : density) mean += d / density.size();
    double lo = 1e9, hi = 0;
    for (std::size_t i = 0; i < density.size(); ++i) {
        EXPECT_NEAR(density[i] / mean, 1.0, 0.2) << "zoom step " << i;
        lo = std::min(lo, density[i] / mean);
        hi = std::max(hi, density[i] / mean);
    }
    RecordProperty("density_spread", fmt::format("{:.3f} to {:.3f} of the mean", lo, hi));
}

// A plane at z = 0 whose left half (x < 0) faces the light and right half turns from it: a
// colour edge at x = 0 with no change of depth.
mesh::TriangleMesh two_coloured_plane() {
    mesh::TriangleMesh m;
    const glm::vec3 lit(0, 0, 1), dark = glm::normalize(glm::vec3(0.97f, 0, 0.25f));
    for (int half = 0; half < 2; ++half) {
        const float x0 = half == 0 ? -3.0f : 0.0f, x1 = x0 + 3.0f;
        const auto b = static_cast<unsigned>(m.positions.size());
        m.positions.insert(m.positions.end(), {{x0, -3, 0}, {x1, -3, 0}, {x1, 3, 0}, {x0, 3, 0}});
        for (int k = 0; k < 4; ++k) m.normals.push_back(half == 0 ? lit : dark);
        m.triangles.push_back({b, b + 1, b + 2});
        m.triangles.push_back({b, b + 2, b + 3});
    }
    m.vertex_object.assign(m.positions.size(), 0);
    m.object_names = {"plane"};
    return m;
}

TEST(Painterly, SlantThicknessUsesTheTrueViewVector) {
    // A large plane facing a camera with a 90° field of view: its normal is the view axis
    // everywhere (n.z = 1), but toward the picture's edges the view vector turns away from it:
    // the slant thickness is ε · |n·v| = ε · d / |eye − p| — about 0.6 ε at the corners, ε at
    // the centre — not ε everywhere.
    gl::headless_context();
    constexpr int W = 320, H = 240;
    mesh::TriangleMesh m;
    m.positions = {{-20, -20, 0}, {20, -20, 0}, {20, 20, 0}, {-20, 20, 0}};
    m.normals.assign(4, glm::vec3(0, 0, 1));
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    const float d = 4.0f;
    const scene::Camera cam = looking_down_z(d, 90.0f);
    const scene::Style st =
        style(R"({"epsilon": 10, "length": 10, "thickness": 1, "thickness_from": "slant", )"
              R"("thickness_weight": 1, )" +
              kPlain + "}");
    PainterlyRenderer r(m, painterly_from_style(st));
    r.render(cam, st, W, H, false);
    const float aspect = static_cast<float>(W) / H;
    int strokes = 0, edge = 0;
    double worst = 0;
    for (const StrokeRecord& s : r.strokes(0)) {
        // The surface point under the anchor: the view ray through the pixel, at depth d.
        const float x = (2.0f * s.anchor.x / W - 1.0f) * aspect * d;
        const float y = (1.0f - 2.0f * s.anchor.y / H) * d;
        const double ndv = d / std::sqrt(d * d + x * x + y * y);
        worst = std::max(worst, std::abs(s.thickness / 10.0 - ndv));
        ++strokes;
        edge += ndv < 0.7;
    }
    ASSERT_GT(strokes, 200);
    ASSERT_GT(edge, 10);     // strokes where n·v and n.z differ by 30 %
    EXPECT_LT(worst, 0.03);  // within the pixel under the anchor
}

// A plane facing the camera, lit evenly: every stroke has the same attributes without jitter.
mesh::TriangleMesh facing_plane(float half) {
    mesh::TriangleMesh m;
    m.positions = {{-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0}};
    m.normals.assign(4, glm::vec3(0, 0, 1));
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

std::map<std::uint64_t, StrokeRecord> strokes_by_id(const mesh::TriangleMesh& m,
                                                    const scene::Camera& cam,
                                                    const std::string& layer, int w, int h) {
    const scene::Style st = style(layer);
    PainterlyRenderer r(m, painterly_from_style(st));
    r.render(cam, st, w, h, false);
    std::map<std::uint64_t, StrokeRecord> out;
    for (const StrokeRecord& s : r.strokes(0))
        if (s.visible) out[s.id] = s;
    return out;
}

TEST(Painterly, EachJitterChangesOnlyItsAttribute) {
    // Ch. 3.3.2: length, orientation, thickness, bending and wiggling are each jittered per
    // stroke. Against the same strokes without jitter (same ids), an amount of one changes that
    // attribute for most strokes, within its range, and leaves every other as it was. The
    // bending is a turn over the full length: with the length jittered the curvature changes,
    // the turn (curvature × length) does not; the wiggle is measured in thicknesses.
    gl::headless_context();
    constexpr int W = 240, H = 180;
    const mesh::TriangleMesh m = facing_plane(3.0f);
    const scene::Camera cam = looking_down_z(5.0f);
    const std::string base =
        R"({"epsilon": 10, "length": 30, "thickness": 0.5, "angle": 20, "bending": 40, )"
        R"("wiggle": 0.5, "color_threshold": false, "depth_threshold": false, )"
        R"("brush": "square", "end_fade": 0, "jitter": {"color": 0, "size": 0, "angle": 0)";
    const auto plain = strokes_by_id(m, cam, base + "}}", W, H);
    ASSERT_GT(plain.size(), 100u);
    struct Case {
        const char* key;
        double amount;
        int changed;  // which attribute: 0 length, 1 thickness, 2 direction, 3 turn, 4 wiggle,
                      // 5 colour
    };
    const Case cases[] = {{"length", 0.5, 0}, {"thickness", 0.5, 1}, {"angle", 20, 2},
                          {"bending", 30, 3}, {"wiggle", 0.4, 4},    {"color", 10, 5}};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.key);
        const auto jittered =
            strokes_by_id(m, cam, base + fmt::format(R"(, "{}": {}}}}})", c.key, c.amount), W, H);
        ASSERT_EQ(jittered.size(), plain.size());  // jitter moves no anchor
        int changed[6] = {0, 0, 0, 0, 0, 0};
        double worst[6] = {0, 0, 0, 0, 0, 0};  // the largest relative change
        for (const auto& [id, p] : plain) {
            ASSERT_TRUE(jittered.count(id));
            const StrokeRecord& q = jittered.at(id);
            const double turn_p = p.curvature * p.length, turn_q = q.curvature * q.length;
            const double d[6] = {
                std::abs(q.length / p.length - 1.0),
                std::abs(q.thickness / p.thickness - 1.0),
                std::acos(std::clamp(double(glm::dot(p.direction, q.direction)), -1.0, 1.0)),
                std::abs(turn_q - turn_p),
                std::abs((q.wiggle / q.thickness) / (p.wiggle / p.thickness) - 1.0),
                glm::length(q.color - p.color)};
            for (int a = 0; a < 6; ++a) {
                changed[a] += d[a] > 1e-3;
                worst[a] = std::max(worst[a], d[a]);
            }
            EXPECT_NEAR(glm::length(q.anchor - p.anchor), 0.0, 1e-4);
        }
        const int n = static_cast<int>(plain.size());
        for (int a = 0; a < 6; ++a) {
            if (a == c.changed) {
                EXPECT_GT(changed[a], n * 8 / 10) << "attribute " << a;
            } else {
                EXPECT_EQ(changed[a], 0) << "attribute " << a << " changed by up to " << worst[a];
            }
        }
        // Within the amount: relative for length, thickness and wiggle (the wiggle in
        // thicknesses, its amount over the base 0.5), angles in radians.
        const double range[6] = {
            c.amount,       c.amount, glm::radians(c.amount), glm::radians(c.amount),
            c.amount / 0.5, 1.0};
        if (c.changed < 5) {
            EXPECT_LE(worst[c.changed], range[c.changed] + 1e-3);
        }
    }
}

TEST(Painterly, AWigglingStrokeLeavesItsStraightBand) {
    // A few long horizontal strokes (one particle per triangle: a coarse plane, k·ε larger than
    // its triangles, so nothing is subdivided). Without wiggle every painted pixel lies within
    // half a thickness of some stroke's backbone line; with a wiggle of one thickness the
    // strokes swing out to about 1.5 thicknesses from it, and never farther.
    gl::headless_context();
    constexpr int W = 320, H = 240;
    const mesh::TriangleMesh m = facing_plane(1.0f);
    const scene::Camera cam = looking_down_z(5.0f);
    for (double wiggle : {0.0, 1.0}) {
        SCOPED_TRACE(wiggle);
        const scene::Style st = style(
            fmt::format(R"({{"epsilon": 12, "k": 8, "length": 120, "thickness": 1, "angle": 0, )"
                        R"("wiggle": {}, "wiggle_waves": 2, "color_threshold": false, )"
                        R"("depth_threshold": false, "visibility": false, "brush": "square", )"
                        R"("end_fade": 0, "jitter": {{"color": 0, "size": 0, "angle": 0}}}})",
                        wiggle));
        PainterlyRenderer r(m, painterly_from_style(st));
        const image::Image img = r.render(cam, st, W, H, false);
        const auto& strokes = r.strokes(0);
        ASSERT_FALSE(strokes.empty());
        const float t = strokes[0].thickness;
        double farthest = 0;
        int painted = 0;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                if (img.at(x, y).a < 0.5f) continue;
                ++painted;
                const glm::vec2 p(x + 0.5f, H - (y + 0.5f));  // y up, as the records
                double nearest = 1e9;
                for (const StrokeRecord& s : strokes) {
                    const glm::vec2 d = p - s.anchor;
                    const float along = glm::dot(d, s.direction);
                    if (along < -(s.back + t) || along > s.forward + t) continue;
                    nearest = std::min(nearest,
                                       double(std::abs(d.x * s.direction.y - d.y * s.direction.x)));
                }
                farthest = std::max(farthest, nearest);
            }
        ASSERT_GT(painted, 500);
        if (wiggle == 0.0) {
            EXPECT_LE(farthest, 0.5 * t + 1.0);
        } else {
            EXPECT_GT(farthest, 1.2 * t);
            EXPECT_LE(farthest, 1.5 * t + 1.0);
        }
    }
}

TEST(Painterly, ColourCutOffStopsStrokesAtAColourEdge) {
    gl::headless_context();
    constexpr int W = 320, H = 240;
    const mesh::TriangleMesh m = two_coloured_plane();
    const scene::Camera cam = looking_down_z(5.0f);
    const float edge = W / 2.0f;
    for (bool cut : {true, false}) {
        const scene::Style st = style(R"({"epsilon": 8, "length": 80, "angle": 0, )" + kPlain +
                                      R"(, "depth_threshold": false, "color_threshold": )" +
                                      (cut ? "15" : "false") + "}");
        PainterlyRenderer r(m, painterly_from_style(st));
        r.render(cam, st, W, H, false);
        double worst = 0;
        int strokes = 0;
        for (const StrokeRecord& s : r.strokes(0)) {
            if (std::abs(s.anchor.x - edge) < 1.0f) continue;
            ++strokes;
            const float cap = 0.5f * s.thickness;
            // How far past the edge the stroke reaches (direction ±x).
            const float right = s.anchor.x + std::abs(s.direction.x) * (s.forward + cap);
            const float left = s.anchor.x - std::abs(s.direction.x) * (s.back + cap);
            const double over = s.anchor.x < edge ? right - edge : edge - left;
            worst = std::max(worst, over / s.thickness);
        }
        EXPECT_GT(strokes, 100);
        if (cut) {
            EXPECT_LE(worst, 1.0) << "a stroke crossed the colour edge by more than its thickness";
        } else {
            EXPECT_GT(worst, 3.0) << "without the cut-off, strokes should cross";
        }
    }
}

TEST(Painterly, DepthCutOffStopsStrokesAtTheSilhouette) {
    gl::headless_context();
    constexpr int W = 320, H = 240;
    mesh::TriangleMesh m = mesh::make_sphere(1.0f, 32, 64);  // object 0
    mesh::TriangleMesh back;
    back.positions = {{-4, -4, -2}, {4, -4, -2}, {4, 4, -2}, {-4, 4, -2}};
    back.normals.assign(4, glm::vec3(0, 0, 1));
    back.triangles = {{0, 1, 2}, {0, 2, 3}};
    back.vertex_object.assign(4, 0);
    back.object_names = {"plane"};
    mesh::append(m, back);  // object 1
    const scene::Camera cam = looking_down_z(5.0f);
    const float rad = sphere_radius_px(cam, H);
    const glm::vec2 centre(W / 2.0f, H / 2.0f);
    for (bool cut : {true, false}) {
        const scene::Style st = style(R"({"epsilon": 6, "length": 60, )" + kPlain +
                                      R"(, "color_threshold": false, "depth_threshold": )" +
                                      (cut ? "0.05" : "false") + "}");
        PainterlyRenderer r(m, painterly_from_style(st));
        r.render(cam, st, W, H, false);
        double worst = -1e9;
        int strokes = 0;
        for (const StrokeRecord& s : r.strokes(0)) {
            if (s.object != 0) continue;
            ++strokes;
            const float cap = 0.5f * s.thickness;
            for (float t : {s.forward + cap, -(s.back + cap)}) {
                const glm::vec2 end = s.anchor + t * s.direction;
                worst = std::max(worst, double((glm::length(end - centre) - rad) / s.thickness));
            }
        }
        EXPECT_GT(strokes, 100);
        if (cut) {
            EXPECT_LE(worst, 1.0) << "a stroke crossed the silhouette by more than its thickness";
        } else {
            EXPECT_GT(worst, 3.0);
        }
    }
}

TEST(Painterly, FuzzyVisibilityRemovesBackFacingStrokes) {
    gl::headless_context();
    constexpr int W = 240, H = 180;
    const mesh::TriangleMesh m = mesh::make_sphere(1.0f, 24, 48);
    const scene::Camera cam = looking_down_z(4.0f);
    for (bool fuzzy : {true, false}) {
        const scene::Style st = style(R"({"epsilon": 8, "k": 2, "length": 16, "visibility": )" +
                                      std::string(fuzzy ? "0.03" : "false") + "}");
        PainterlyRenderer r(m, painterly_from_style(st));
        r.render(cam, st, W, H, false);
        int back = 0;
        for (const StrokeRecord& s : r.strokes(0))
            back += s.depth > 4.0f ? 1 : 0;  // behind the centre
        if (fuzzy) {
            EXPECT_EQ(back, 0);
        } else {
            EXPECT_GT(back, 10);
        }
    }
}

TEST(Painterly, AgingIsMonotonicAndComplete) {
    gl::headless_context();
    constexpr int W = 240, H = 180;
    const mesh::TriangleMesh m = mesh::make_torus(1.0f, 0.35f, 48, 24);
    const scene::Style st = style(R"({"epsilon": 8, "length": 20, "aging_frames": 4})");
    PainterlyRenderer r(m, painterly_from_style(st));
    const float step = 0.25f;
    std::map<std::uint64_t, float> prev;
    std::map<std::uint64_t, int> frames_seen;
    int appeared = 0, went = 0, full = 0;
    for (int f = 0; f < 14; ++f) {
        scene::Camera cam = scene::frame_model(m, float(W) / H, glm::vec3(0, -0.6f, -1));
        // Turning and coming closer: strokes appear (zoom, disocclusion) and go (occlusion).
        const float a = glm::radians(8.0f * f);
        const glm::vec3 d = cam.eye - cam.target;
        cam.eye =
            cam.target + (1.0f - 0.03f * f) * glm::vec3(std::cos(a) * d.x + std::sin(a) * d.z, d.y,
                                                        -std::sin(a) * d.x + std::cos(a) * d.z);
        r.render(cam, st, W, H, f > 0);
        std::map<std::uint64_t, float> now;
        for (const StrokeRecord& s : r.strokes(0)) now[s.id] = s.age;
        for (const auto& [id, age] : now) {
            ASSERT_GT(age, 0.0f);
            ASSERT_LE(age, 1.0f);
            auto it = prev.find(id);
            if (f > 0 && it == prev.end()) {
                ++appeared;
                ASSERT_LE(age, step + 1e-5f) << "a stroke appeared at opacity " << age;
            } else if (f > 0) {
                ASSERT_LE(std::abs(age - it->second), step + 1e-5f);
            }
            if (++frames_seen[id] >= 5 && age == 1.0f) ++full;
        }
        if (f == 0) {
            for (const auto& [id, age] : now) ASSERT_EQ(age, 1.0f);  // a first frame: full age
        }
        for (const auto& [id, age] : prev) {
            if (!now.count(id)) {
                ++went;
                ASSERT_LE(age, step + 1e-5f) << "a stroke went at opacity " << age;
            }
        }
        prev = now;
    }
    EXPECT_GT(appeared, 20);
    EXPECT_GT(went, 20);
    EXPECT_GT(full, 100);
}

TEST(Painterly, AMovingLightRecoloursTheStrokesWithoutAddingOrRemovingAny) {
    // Fig. 3.10: the light moves, the strokes keep their anchors (none appears or goes) and
    // take the new lighting's colours.
    gl::headless_context();
    constexpr int W = 200, H = 150;
    const mesh::TriangleMesh m = mesh::make_sphere(1.0f, 24, 48);
    const scene::Camera cam = looking_down_z(4.0f);
    scene::Style st = style(R"({"epsilon": 8, "length": 20, "shading": "dusk"})");
    PainterlyRenderer r(m, painterly_from_style(st));
    const image::Image a = r.render(cam, st, W, H, false);
    const std::size_t drawn = r.stats()[0].drawn;
    st.lights[0].vector = glm::normalize(glm::vec3(0.8f, -0.2f, 0.5f));
    const image::Image b = r.render(cam, st, W, H, true);
    EXPECT_EQ(r.stats()[0].appeared, 0u);
    EXPECT_EQ(r.stats()[0].disappeared, 0u);
    EXPECT_EQ(r.stats()[0].drawn, drawn);
    EXPECT_GT(test::fraction_different(a, b, 0.05f), 0.2);
}

TEST(Painterly, APictureBrushPaintsWithItsAlpha) {
    // A brush from a PNG: its alpha where it has transparency, else its darkness. A clear brush
    // paints nothing; a black opaque one (darkness 1) paints fully; a white one nothing.
    gl::headless_context();
    constexpr int W = 160, H = 120;
    test::TempDir dir;
    const mesh::TriangleMesh m = mesh::make_sphere(1.0f, 16, 32);
    const scene::Camera cam = looking_down_z(4.0f);
    int n = 0;
    auto painted = [&](glm::vec4 texel) {
        image::Image brush(8, 4);
        for (auto& p : brush.pixels()) p = texel;
        const std::string file = (dir / ("brush" + std::to_string(n++) + ".png")).string();
        image::write_png(file, brush);
        const scene::Style st = style(R"({"epsilon": 8, "k": 0.5, "length": 16, "end_fade": 0,
            "jitter": {"color": 0, "size": 0, "angle": 0}, "color_threshold": false,
            "depth_threshold": false, "visibility": false, "brush": ")" +
                                      file + "\"}");
        PainterlyRenderer r(m, painterly_from_style(st));
        const image::Image img = r.render(cam, st, W, H, false);
        double a = 0;
        for (const auto& p : img.pixels()) a = std::max<double>(a, p.a);
        return a;
    };
    EXPECT_LT(painted(glm::vec4(0.0f, 0.0f, 0.0f, 0.0f)), 0.01);
    EXPECT_GT(painted(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)), 0.99);
    EXPECT_LT(painted(glm::vec4(1.0f, 1.0f, 1.0f, 1.0f)), 0.01);
}

TEST(Painterly, SameSeedSameImageAndLayers) {
    gl::headless_context();
    constexpr int W = 200, H = 150;
    const mesh::TriangleMesh m = mesh::make_torus();
    const scene::Camera cam = scene::frame_model(m, float(W) / H, glm::vec3(0, -0.6f, -1));
    const scene::Style st = style(R"({"layers": [
        {"epsilon": 12, "length": 30, "brush": "paint", "shading": "toon"},
        {"epsilon": 4, "length": 12, "brush": "pencil", "orientation": "curvature",
         "thickness_from": "slant", "opacity": 0.8}]})");
    const PainterlyStyle ps = painterly_from_style(st);
    ASSERT_EQ(ps.layers.size(), 2u);
    PainterlyRenderer a(m, ps, 7), b(m, ps, 7), c(m, ps, 8);
    const image::Image ia = a.render(cam, st, W, H, false), ib = b.render(cam, st, W, H, false),
                       ic = c.render(cam, st, W, H, false);
    EXPECT_EQ(test::fraction_different(ia, ib, 0.0f), 0.0);
    EXPECT_GT(test::fraction_different(ia, ic, 1.0f / 255.0f), 0.01);
    EXPECT_GT(a.stats()[1].drawn, a.stats()[0].drawn);  // the finer layer has more strokes
}

TEST(Painterly, StyleErrorsNameTheirJsonPath) {
    auto fails = [](const std::string& painterly, const std::string& path) {
        try {
            painterly_from_style(style(painterly));
            ADD_FAILURE() << painterly << " was accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        }
    };
    fails(R"({"epsilon": 0})", "painterly.epsilon");
    fails(R"({"k": -1})", "painterly.k");
    fails(R"({"brush": "crayon"})", "painterly.brush");
    fails(R"({"brush": "missing.png"})", "painterly.brush");
    fails(R"({"shading": "halftone"})", "painterly.shading");
    fails(R"({"shading": "nope"})", "painterly.shading");
    fails(R"({"orientation": "up"})", "painterly.orientation");
    fails(R"({"color_threshold": true})", "painterly.color_threshold");
    fails(R"({"jitter": {"hue": 3}})", "painterly.jitter");
    fails(R"({"wobble": 3})", "painterly.wobble");
    fails(R"({"layers": []})", "painterly.layers");
    fails(R"({"layers": [{"epsilon": 4}, {"length": -2}]})", "painterly.layers[1].length");
    fails(R"({"layers": [{}], "epsilon": 3})", "painterly.epsilon");
    EXPECT_THROW(scene::parse_style(R"({"renderer": "toon", "painterly": {}})", "t.json"),
                 InputError);
}

TEST(Painterly, CliRendersFramesAndTheStrokeReport) {
    test::TempDir dir;
    test::write_text(dir / "p.json", R"({"renderer": "painterly", "painterly": {"epsilon": 8}})");
    auto r = test::run_cli({"render", "builtin:torus", "--style", (dir / "p.json").string(), "-o",
                            (dir / "p.png").string(), "--size", "160x120", "--frames", "3",
                            "--camera-path", "zoom:2", "--light-orbit", "60", "--report",
                            (dir / "r.json").string()});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(test::read_text(dir / "r.json"));
    ASSERT_EQ(j["frames"].size(), 3u);
    EXPECT_GT(j["frames"][2]["layers"][0]["appeared"].get<int>(), 0);  // zooming in adds strokes
    EXPECT_TRUE(std::filesystem::exists(dir / "p_0002.png"));
    test::write_text(dir / "bad.json",
                     R"({"renderer": "painterly", "painterly": {"epsilon": 1000}})");
    r = test::run_cli({"render", "builtin:torus", "--style", (dir / "bad.json").string(), "-o",
                       (dir / "bad.png").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("painterly.epsilon"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "bad.png"));
}

}  // namespace
}  // namespace depict::render
