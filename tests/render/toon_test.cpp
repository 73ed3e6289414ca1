// The toon renderer checked against the analytic sphere: each pixel's normal and tone come
// from a ray-sphere intersection, independent of the GPU.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <optional>

#include "depict/core/error.h"
#include "depict/gl/context.h"
#include "depict/image/io.h"
#include "depict/mesh/procedural.h"
#include "depict/render/toon/toon_ramp.h"
#include "depict/render/toon/toon_renderer.h"
#include "depict/scene/object_motion.h"
#include "helpers.h"

namespace depict::render {
namespace {

constexpr int W = 240, H = 180;

struct SphereScene {
    mesh::TriangleMesh mesh = mesh::make_sphere(1.0f, 96, 192);
    scene::Camera cam;
    float aspect = float(W) / float(H);
    SphereScene() { cam = scene::frame_model(mesh, aspect, glm::vec3(0, 0, -1), 35.0f, 1.25f); }

    // The view-space normal of the sphere under pixel (x, y), if the pixel centre hits it.
    std::optional<glm::vec3> normal_at(int x, int y) const {
        float t = std::tan(glm::radians(cam.fov_y_deg) / 2);
        glm::vec3 dir = glm::normalize(
            glm::vec3(((x + 0.5f) / W * 2 - 1) * t * aspect, (1 - (y + 0.5f) / H * 2) * t, -1.0f));
        glm::vec3 c(0, 0, -glm::length(cam.eye - cam.target));
        float b = glm::dot(dir, c), disc = b * b - (glm::dot(c, c) - 1.0f);
        if (disc < 0) return std::nullopt;
        return glm::normalize(dir * (b - std::sqrt(disc)) - c);
    }
};

scene::Style style_with(const std::string& shading, glm::vec3 light_dir) {
    scene::Style s = scene::load_style(shading);
    s.lights[0].vector = light_dir;
    s.lights[0].space = scene::Light::Space::Camera;
    s.background = glm::vec4(0.0f);
    s.samples = 1;
    return s;
}

TEST(ToonRenderer, LambertBrightestPixelFacesTheLight) {
    gl::headless_context();
    SphereScene sc;
    const glm::vec3 L = glm::normalize(glm::vec3(-0.5f, 0.6f, 0.62f));
    scene::Style style = style_with("lambert", L);
    ToonShading shading = toon_shading_from_style(style);
    gl::MeshBuffer gpu(sc.mesh);
    ToonRenderer r;
    image::Image img = r.render(gpu, sc.cam, style, shading, W, H);
    int bx = 0, by = 0;
    float best = -1;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            if (img.at(x, y).g > best) best = img.at(x, y).g, bx = x, by = y;
    auto n = sc.normal_at(bx, by);
    ASSERT_TRUE(n);
    EXPECT_GT(glm::dot(*n, L), 0.995f);
    // Lambert everywhere: colour = albedo (ambient + n·l), within quantisation of normals.
    int checked = 0;
    for (int y = 0; y < H; y += 3)
        for (int x = 0; x < W; x += 3) {
            auto nn = sc.normal_at(x, y);
            if (!nn || nn->z < 0.3f) continue;
            float expect =
                shading.base_color.g * (shading.ambient + std::max(0.0f, glm::dot(*nn, L)));
            ASSERT_NEAR(img.at(x, y).g, expect, 0.01f) << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, 500);
}

// A spot at the eye aimed down the view axis, a 12° cone fading over its outer half: where a
// pixel's ray is inside 6° the sphere is lit as Lambert (ambient + n·l), outside 12° it has
// the ambient light only, and in between the fade lies between the two.
TEST(ToonRenderer, ASpotLightsItsConeOnly) {
    gl::headless_context();
    SphereScene sc;
    scene::Style style = scene::parse_style(
        R"({"renderer": "lambert", "samples": 1, "background": "#00000000",
            "lights": [{"type": "spot", "position": [0, 0, 0], "aim": [0, 0, -1], "cone": 12,
                        "cone_blend": 0.5}]})",
        "spot.json");
    const ToonShading shading = toon_shading_from_style(style);
    gl::MeshBuffer gpu(sc.mesh);
    ToonRenderer r;
    const image::Image img = r.render(gpu, sc.cam, style, shading, W, H);
    const float t = std::tan(glm::radians(sc.cam.fov_y_deg) / 2);
    int inside = 0, outside = 0, fade = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            auto n = sc.normal_at(x, y);
            if (!n || n->z < 0.3f) continue;
            const glm::vec3 ray = glm::normalize(glm::vec3(((x + 0.5f) / W * 2 - 1) * t * sc.aspect,
                                                           (1 - (y + 0.5f) / H * 2) * t, -1.0f));
            const float angle = glm::degrees(std::acos(-ray.z));
            const float lit =
                shading.base_color.g * (shading.ambient + std::max(0.0f, glm::dot(*n, -ray)));
            const float dark = shading.base_color.g * shading.ambient;
            const float g = img.at(x, y).g;
            if (angle < 5.8f) {
                ASSERT_NEAR(g, lit, 0.01f) << x << "," << y;
                ++inside;
            } else if (angle > 12.2f) {
                ASSERT_NEAR(g, dark, 0.005f) << x << "," << y;
                ++outside;
            } else if (angle > 6.2f && angle < 11.8f) {
                EXPECT_GT(g, dark - 0.005f);
                EXPECT_LT(g, lit + 0.005f);
                ++fade;
            }
        }
    EXPECT_GT(inside, 200);
    EXPECT_GT(outside, 2000);
    EXPECT_GT(fade, 200);
    EXPECT_THROW(scene::parse_style(R"({"lights": [{"type": "spot"}]})", "s.json"), InputError);
    EXPECT_THROW(scene::parse_style(R"({"lights": [{"cone": 10}]})", "s.json"), InputError);
}

TEST(ToonRenderer, PhongIsLambertPlusTheHighlightOfTheReflectedLight) {
    // Everywhere on the analytic sphere: albedo (ambient + n·l) + specular (r·v)^shininess,
    // r the light reflected about n and v toward the eye; the highlight peaks where r = v.
    gl::headless_context();
    SphereScene sc;
    const glm::vec3 L = glm::normalize(glm::vec3(-0.5f, 0.6f, 0.62f));
    scene::Style style = style_with("phong", L);
    const ToonShading shading = toon_shading_from_style(style);
    ASSERT_EQ(shading.mode, ToonShading::Mode::Phong);
    gl::MeshBuffer gpu(sc.mesh);
    ToonRenderer r;
    const image::Image img = r.render(gpu, sc.cam, style, shading, W, H);
    const float t = std::tan(glm::radians(sc.cam.fov_y_deg) / 2);
    int checked = 0;
    for (int y = 0; y < H; y += 3)
        for (int x = 0; x < W; x += 3) {
            auto n = sc.normal_at(x, y);
            if (!n || n->z < 0.3f) continue;
            const glm::vec3 v = -glm::normalize(glm::vec3(((x + 0.5f) / W * 2 - 1) * t * sc.aspect,
                                                          (1 - (y + 0.5f) / H * 2) * t, -1.0f));
            const float nl = glm::dot(*n, L);
            const float spec =
                nl > 0
                    ? shading.specular * std::pow(std::max(0.0f, glm::dot(glm::reflect(-L, *n), v)),
                                                  shading.shininess)
                    : 0.0f;
            const float expect =
                shading.base_color.g * (shading.ambient + std::max(0.0f, nl)) + spec;
            ASSERT_NEAR(img.at(x, y).g, expect, 0.02f + 0.05f * spec) << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, 500);
    EXPECT_THROW(toon_shading_from_style(scene::parse_style(
                     R"({"shading": "phong", "phong": {"shininess": 0}})", "t.json")),
                 InputError);
    EXPECT_THROW(toon_shading_from_style(
                     scene::parse_style(R"({"shading": "lambert", "phong": {}})", "t.json")),
                 InputError);
}

TEST(ToonRenderer, SilhouetteIsACircleOfTheProjectedRadius) {
    gl::headless_context();
    SphereScene sc;
    scene::Style style = style_with("toon", glm::vec3(0, 0, 1));
    style.samples = 8;
    gl::MeshBuffer gpu(sc.mesh);
    ToonRenderer r;
    image::Image img = r.render(gpu, sc.cam, style, toon_shading_from_style(style), W, H);
    double area = 0;
    for (const auto& p : img.pixels()) area += p.a;
    float d = glm::length(sc.cam.eye - sc.cam.target);
    float radius_px =
        std::tan(std::asin(1.0f / d)) / std::tan(glm::radians(sc.cam.fov_y_deg) / 2) * H / 2;
    EXPECT_NEAR(std::sqrt(area / M_PI), radius_px, 0.01 * radius_px);
}

TEST(ToonRenderer, ObjectPosesMatchTheMeshMovedOnTheCpu) {
    // The pair (a torus and a sphere), each object moved by its own model matrix on the GPU,
    // renders as the same mesh moved on the CPU (mesh::posed): positions and normals.
    gl::headless_context();
    const mesh::TriangleMesh pair = mesh::make_pair();
    const auto b = mesh::object_bounds(pair);
    const scene::ObjectMotion motion =
        scene::ObjectMotion::parse("0:spin:50,1,1,0+0:move:0,0.2,0+1:scale:0.7", 2);
    const auto models = motion.at(1.0f, {b[0].center(), b[1].center()}, 1.0f);
    const scene::Camera cam = scene::frame_model(pair, float(W) / H, glm::vec3(0, 0, -1));
    scene::Style style = style_with("toon", glm::normalize(glm::vec3(0.3f, 0.6f, 1)));
    const ToonShading shading = toon_shading_from_style(style);
    gl::MeshBuffer gpu(pair), moved(mesh::posed(pair, models));
    ToonRenderer r;
    const image::Image still = r.render(gpu, cam, style, shading, W, H);
    r.poses().set(models);
    const image::Image posed = r.render(gpu, cam, style, shading, W, H);
    r.poses().clear();
    const image::Image cpu = r.render(moved, cam, style, shading, W, H);
    EXPECT_LT(test::fraction_different(posed, cpu, 2.0f / 255.0f), 2e-3);
    EXPECT_GT(test::fraction_different(posed, still, 2.0f / 255.0f), 0.05);
}

TEST(ToonRenderer, BandsChangeWhereToneCrossesTheRampSteps) {
    gl::headless_context();
    SphereScene sc;
    const glm::vec3 L = glm::normalize(glm::vec3(0.4f, 0.3f, 0.85f));
    scene::Style style = style_with("toon", L);
    ToonShading shading;
    std::vector<glm::vec4> colors = {
        {0.1f, 0.0f, 0.0f, 1}, {0.0f, 0.5f, 0.0f, 1}, {0.0f, 0.0f, 0.9f, 1}};
    const std::vector<float> thresholds = {0.35f, 0.7f};
    shading.ramp = make_banded_ramp(colors, thresholds);
    gl::MeshBuffer gpu(sc.mesh);
    ToonRenderer r;
    image::Image img = r.render(gpu, sc.cam, style, shading, W, H);
    int checked = 0, wrong = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            auto n = sc.normal_at(x, y);
            if (!n || n->z < 0.4f) continue;  // away from the silhouette (perspective: n·v < n.z)
            float tone = std::clamp(glm::dot(*n, L), 0.0f, 1.0f);
            if (std::abs(tone - thresholds[0]) < 0.02f || std::abs(tone - thresholds[1]) < 0.02f)
                continue;
            int band = tone < thresholds[0] ? 0 : tone < thresholds[1] ? 1 : 2;
            glm::vec4 p = img.at(x, y);
            ++checked;
            wrong += glm::length(glm::vec3(p) - glm::vec3(colors[static_cast<std::size_t>(band)])) >
                     0.02f;
        }
    EXPECT_GT(checked, 10000);
    EXPECT_EQ(wrong, 0);
}

TEST(ToonRenderer, SameInputsSameBytes) {
    gl::headless_context();
    mesh::TriangleMesh m = mesh::make_torus();
    scene::Style style = scene::load_style("toon");
    scene::Camera cam = scene::frame_model(m, 4.0f / 3.0f);
    gl::MeshBuffer gpu(m);
    ToonRenderer r;
    ToonShading sh = toon_shading_from_style(style);
    std::string a = image::encode_png(r.render(gpu, cam, style, sh, 160, 120));
    std::string b = image::encode_png(r.render(gpu, cam, style, sh, 160, 120));
    EXPECT_EQ(a, b);
}

// The golden torus: the toon preset on make_torus() seen from (0, −0.7, −1), 200 × 150.
image::Image golden_torus(const scene::Style& style, float turn_deg = 0.0f) {
    gl::headless_context();
    mesh::TriangleMesh m = mesh::make_torus();
    scene::Camera cam = scene::frame_model(m, 4.0f / 3.0f, glm::vec3(0, -0.7f, -1));
    // Turn the camera about the vertical axis through its target.
    const float a = glm::radians(turn_deg);
    const glm::vec3 d = cam.eye - cam.target;
    cam.eye = cam.target + glm::vec3(std::cos(a) * d.x + std::sin(a) * d.z, d.y,
                                     -std::sin(a) * d.x + std::cos(a) * d.z);
    gl::MeshBuffer gpu(m);
    ToonRenderer r;
    return r.render(gpu, cam, style, toon_shading_from_style(style), 200, 150);
}

// The comparison with the golden image: at most 20 pixels of 30 000 (0.07 %) may differ by
// more than 1/255 in a channel — room for a few antialiased edge pixels of another driver,
// none for a band boundary that moved (the controls below move 167, 191 and 298 on llvmpipe).
constexpr int kGoldenSlackPixels = 20;
int pixels_off(const image::Image& a, const image::Image& b) {
    return static_cast<int>(std::lround(test::fraction_different(a, b, 1.0f / 255.0f) *
                                        static_cast<double>(a.pixel_count())));
}

// Golden image made by the project (`make golden` sets DEPICT_UPDATE_GOLDEN=1).
TEST(GoldenToon, TorusMatchesTheGoldenImage) {
    const scene::Style style = scene::load_style("toon");
    const image::Image img = golden_torus(style);
    const std::string golden = std::string(DEPICT_SOURCE_DIR) + "/tests/golden/torus_toon.png";
    if (const char* u = std::getenv("DEPICT_UPDATE_GOLDEN"); u && std::string(u) == "1") {
        image::write_png(golden, img);
        GTEST_SKIP() << "golden image updated: " << golden;
    }
    const image::Image ref = image::read_image(golden);
    ASSERT_EQ(img.width(), ref.width());
    ASSERT_EQ(img.height(), ref.height());
    EXPECT_LE(pixels_off(img, ref), kGoldenSlackPixels);
}

// Failing controls: the comparison above catches a camera turned by 2°, the light by 1° and
// the band thresholds moved by 0.01.
TEST(GoldenToon, SmallChangesFailTheComparison) {
    const std::string golden = std::string(DEPICT_SOURCE_DIR) + "/tests/golden/torus_toon.png";
    const image::Image ref = image::read_image(golden);
    const scene::Style style = scene::load_style("toon");
    EXPECT_GT(pixels_off(golden_torus(style, 2.0f), ref), kGoldenSlackPixels) << "camera 2°";
    scene::Style lit = style;
    const glm::vec3 l = lit.lights[0].vector;
    const float a = glm::radians(1.0f);
    lit.lights[0].vector = {std::cos(a) * l.x - std::sin(a) * l.y,
                            std::sin(a) * l.x + std::cos(a) * l.y, l.z};
    EXPECT_GT(pixels_off(golden_torus(lit), ref), kGoldenSlackPixels) << "light 1°";
    const scene::Style bands = scene::parse_style(
        R"({"shading": "toon", "background": "#ffffff",
            "toon": {"ramp": ["#2e3a59", "#7486b0", "#dde4f0"], "thresholds": [0.31, 0.66]}})",
        "");
    EXPECT_GT(pixels_off(golden_torus(bands), ref), kGoldenSlackPixels) << "thresholds + 0.01";
}

}  // namespace
}  // namespace depict::render
