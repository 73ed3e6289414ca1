// Every renderer under an orthographic camera, against the analytic sphere seen along parallel
// rays: the outline is a circle of the sphere's own radius (r / half_height of the half
// picture, not the perspective tan(asin(r / d))), the view vector is the view axis at every
// pixel (n·v = n_z), and moving the eye along the axis changes nothing seen.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <optional>

#include "depict/gl/context.h"
#include "depict/mesh/procedural.h"
#include "depict/render/lines/lines.h"
#include "depict/render/painterly/painterly.h"
#include "depict/render/patterns/pattern_frame.h"
#include "depict/render/toon/toon_renderer.h"
#include "depict/render/toon/xtoon.h"
#include "depict/scene/style.h"
#include "helpers.h"

namespace depict::render {
namespace {

constexpr int W = 240, H = 180;
constexpr float kHalfHeight = 1.25f;                        // the unit sphere: 72 px across
constexpr float kRadiusPx = 1.0f / kHalfHeight * H / 2.0f;  // its outline's radius in pixels

// Looking down −z at the origin from `distance`, parallel rays.
scene::Camera ortho(float distance = 4.0f) {
    scene::Camera c;
    c.eye = {0, 0, distance};
    c.target = {0, 0, 0};
    c.orthographic = true;
    c.half_height = kHalfHeight;
    c.near_plane = std::max(0.5f, distance - 3.5f);
    c.far_plane = distance + 4.0f;
    return c;
}

// The unit sphere's view-space normal under the centre of pixel (x, y), if the ray hits it.
std::optional<glm::vec3> normal_at(int x, int y) {
    const float px = ((x + 0.5f) / W * 2 - 1) * kHalfHeight * W / H;
    const float py = (1 - (y + 0.5f) / H * 2) * kHalfHeight;
    const float rr = px * px + py * py;
    if (rr >= 1.0f) return std::nullopt;
    return glm::vec3(px, py, std::sqrt(1.0f - rr));
}

scene::Style lit(const std::string& shading, glm::vec3 light_dir) {
    scene::Style s = scene::load_style(shading);
    s.lights[0].vector = light_dir;
    s.lights[0].space = scene::Light::Space::Camera;
    s.background = glm::vec4(0.0f);
    s.samples = 1;
    return s;
}

const mesh::TriangleMesh& sphere() {
    static const mesh::TriangleMesh m = mesh::make_sphere(1.0f, 96, 192);
    return m;
}

TEST(Orthographic, ToonOutlineIsACircleOfTheSpheresOwnRadius) {
    gl::headless_context();
    scene::Style style = lit("toon", glm::vec3(0, 0, 1));
    style.samples = 8;
    gl::MeshBuffer gpu(sphere());
    ToonRenderer r;
    const image::Image img = r.render(gpu, ortho(), style, toon_shading_from_style(style), W, H);
    double area = 0;
    for (const auto& p : img.pixels()) area += p.a;
    EXPECT_NEAR(std::sqrt(area / M_PI), kRadiusPx, 0.01 * kRadiusPx);
    // Farther away along the axis: the same picture.
    const image::Image far =
        r.render(gpu, ortho(9.0f), style, toon_shading_from_style(style), W, H);
    EXPECT_LT(test::fraction_different(img, far, 2.0f / 255.0f), 1e-3);
}

// Phong's highlight (r·v)^s with v the view axis at every pixel: the whole picture matches the
// formula, where a view vector toward a point eye would move the highlight and its edges.
TEST(Orthographic, PhongHighlightUsesTheViewAxis) {
    gl::headless_context();
    const glm::vec3 L = glm::normalize(glm::vec3(0.5f, 0.4f, 0.6f));
    const scene::Style style = lit("phong", L);
    const ToonShading shading = toon_shading_from_style(style);
    gl::MeshBuffer gpu(sphere());
    ToonRenderer r;
    const image::Image img = r.render(gpu, ortho(), style, shading, W, H);
    const glm::vec3 v(0, 0, 1);
    int checked = 0;
    for (int y = 0; y < H; y += 3)
        for (int x = 0; x < W; x += 3) {
            const auto n = normal_at(x, y);
            if (!n || n->z < 0.2f) continue;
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
    EXPECT_GT(checked, 800);
}

// X-Toon's near-silhouette map D = |n·v|^r is |n_z|^r: the thesis' formula at every pixel.
TEST(Orthographic, XToonSilhouetteMapIsTheNormalsZ) {
    gl::headless_context();
    XToonStyle xs;
    XToonLayer layer;
    layer.texture = image::Image(64, 64);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            layer.texture.at(x, y) = glm::vec4(1.0f - (y + 0.5f) / 64.0f, (x + 0.5f) / 64.0f, 0, 1);
    layer.detail.kind = DetailMapKind::Silhouette;
    layer.detail.r = 2.0f;
    xs.layers.push_back(layer);
    scene::Style style = scene::parse_style(
        R"({"renderer": "xtoon", "samples": 1, "background": "transparent"})", "");
    style.lights[0].vector = {0, 0, 1};
    XToonRenderer r;
    r.set_mesh(sphere(), xs);
    const image::Image img = r.render(ortho(), style, xs, W, H);
    int checked = 0;
    for (int y = 0; y < H; y += 2)
        for (int x = 0; x < W; x += 2) {
            const auto n = normal_at(x, y);
            if (!n || n->z < 0.2f) continue;
            // The probe texture's red is 1 − row: the row is 1 − D, so red = D (half a texel).
            ASSERT_NEAR(img.at(x, y).r, n->z * n->z, 0.02f) << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, 2000);
}

// The lines: the sphere's silhouette is one closed circle of the sphere's radius, the same
// from any distance along the axis; a sphere behind another has the part of its outline that
// the front one covers hidden (the depth test needs depths along the axis, not clip w).
TEST(Orthographic, LinesSilhouetteAndHiddenParts) {
    lines::LineOptions o;
    o.kinds = lines::kSilhouette;
    const lines::LineMesh lm(sphere(), o);
    for (const float distance : {4.0f, 9.0f}) {
        const drawing::Drawing d = lines::extract_lines(lm, ortho(distance), W, H, o);
        ASSERT_EQ(d.strokes.size(), 1u) << distance;
        EXPECT_TRUE(d.strokes[0].closed);
        float worst = 0.0f;
        for (const auto& p : d.strokes[0].samples)
            worst = std::max(
                worst,
                std::abs(glm::distance(p.position, glm::vec2(W / 2.0f, H / 2.0f)) - kRadiusPx));
        EXPECT_LT(worst, 0.005f * kRadiusPx) << distance;
    }
    mesh::TriangleMesh pair = mesh::make_sphere(1.0f, 64, 128);
    mesh::TriangleMesh back = mesh::make_sphere(1.0f, 64, 128);
    for (auto& p : back.positions) p += glm::vec3(1.2f, 0.0f, -2.0f);
    mesh::append(pair, back);
    o.keep_hidden = true;
    const lines::LineMesh two(pair, o);
    lines::LineStats st;
    const drawing::Drawing d = lines::extract_lines(two, ortho(6.0f), W, H, o, &st);
    EXPECT_GT(st.hidden_strokes, 0u);
    const glm::vec2 front(W / 2.0f, H / 2.0f), behind = front + glm::vec2(1.2f * kRadiusPx, 0.0f);
    int visible = 0, hidden = 0;
    for (const auto& s : d.strokes) {
        const bool is_hidden = s.category.rfind("hidden", 0) == 0;
        for (const auto& p : s.samples) {
            if (std::abs(glm::distance(p.position, behind) - kRadiusPx) > 1.0f) continue;
            // The back outline: visible outside the front disc, hidden inside it (a pixel's
            // slack either way).
            const float into_front = kRadiusPx - glm::distance(p.position, front);
            if (is_hidden) {
                ++hidden;
                EXPECT_GT(into_front, -1.0f) << p.position.x << "," << p.position.y;
            } else {
                ++visible;
                EXPECT_LT(into_front, 1.0f) << p.position.x << "," << p.position.y;
            }
        }
    }
    EXPECT_GT(visible, 10);
    EXPECT_GT(hidden, 5);
}

// The patterns' frame: an orthographic pan is a translation, a change of height a pure scale by
// its ratio, and moving the eye along the axis the identity, for samples at any depth.
TEST(Orthographic, PatternFitsArePanScaleAndIdentity) {
    std::vector<SurfaceSample> s;
    for (const float z : {0.0f, -1.0f, 0.7f})
        for (int y = -3; y <= 3; ++y)
            for (int x = -4; x <= 4; ++x)
                s.push_back({glm::vec3(0.2f * x, 0.2f * y, z), glm::vec3(0, 0, 1), 0});
    const scene::Camera a = ortho(4.0f);
    scene::Camera pan = a, zoom = a, dolly = ortho(7.0f);
    pan.eye.x += 0.3f, pan.target.x += 0.3f;
    zoom.half_height = 0.5f * kHalfHeight;
    const Similarity tp = object_similarity(s, 0, a, pan, W, H);
    EXPECT_NEAR(tp.scale(), 1.0, 1e-5);
    EXPECT_LT(measure_sliding(s, 0, a, pan, W, H, tp).p95, 1e-3);
    const Similarity tz = object_similarity(s, 0, a, zoom, W, H);
    EXPECT_NEAR(tz.scale(), 2.0, 1e-5);
    EXPECT_LT(measure_sliding(s, 0, a, zoom, W, H, tz).p95, 1e-3);
    const Similarity td = object_similarity(s, 0, a, dolly, W, H);
    EXPECT_NEAR(td.scale(), 1.0, 1e-5);
    EXPECT_LT(measure_sliding(s, 0, a, dolly, W, H, Similarity{}).p95, 1e-3);
    // Back faces are not matched: the view vector is the axis, not toward a point eye.
    std::vector<SurfaceSample> tilted = {
        {glm::vec3(0, 0, 0), glm::normalize(glm::vec3(1, 0, 0.01f)), 0},
        {glm::vec3(0, 0, 0), glm::normalize(glm::vec3(1, 0, -0.01f)), 0}};
    const SampleMatch m = match_samples(tilted, 0, a, a, W, H);
    EXPECT_EQ(m.strict.prev.size(), 1u);
}

// The painterly strokes: in an orthographic view a sphere is as large from any distance, so
// the cut selects the same anchors and the painting is the same; their count follows the
// picture's size of the sphere (the height), not the eye's distance.
TEST(Orthographic, PainterlyStrokesFollowThePicturesSizeNotTheDistance) {
    gl::headless_context();
    const mesh::TriangleMesh m = mesh::make_sphere(1.0f, 32, 64);
    const scene::Style st = scene::parse_style(
        R"({"renderer": "painterly", "background": "transparent", "samples": 1,
            "lights": [{"direction": [0, 0, 1], "space": "camera"}],
            "painterly": {"epsilon": 8, "k": 1, "length": 16}})",
        "test.json");
    std::vector<std::size_t> drawn;
    std::vector<image::Image> pictures;
    for (const float distance : {4.0f, 12.0f}) {
        PainterlyRenderer r(m, painterly_from_style(st));
        pictures.push_back(r.render(ortho(distance), st, W, H, false));
        drawn.push_back(r.stats()[0].drawn);
    }
    EXPECT_GT(drawn[0], 50u);
    EXPECT_EQ(drawn[0], drawn[1]);
    EXPECT_LT(test::fraction_different(pictures[0], pictures[1], 2.0f / 255.0f), 0.01);
    PainterlyRenderer r(m, painterly_from_style(st));
    scene::Camera half = ortho();
    half.half_height = 0.75f * kHalfHeight;  // the sphere 4/3 as large: 16/9 the strokes
    r.render(half, st, W, H, false);
    EXPECT_GT(r.stats()[0].drawn, drawn[0] * 3 / 2);
}

}  // namespace
}  // namespace depict::render
