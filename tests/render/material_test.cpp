// The mesh file's materials in the renderers (the style's "color": material, tint): colours and
// textures checked against the files themselves (a ray cast here from each pixel to the mesh,
// the texture coordinate interpolated there, the PNG read here), and analytic properties of
// the colour sources on a mesh without materials.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <optional>

#include "depict/core/error.h"
#include "depict/gl/context.h"
#include "depict/image/io.h"
#include "depict/mesh/io.h"
#include "depict/mesh/procedural.h"
#include "depict/render/style_renderer.h"
#include "depict/render/toon/toon_renderer.h"
#include "depict/scene/style.h"
#include "helpers.h"

namespace depict::render {
namespace {

constexpr int W = 320, H = 240;

// Flat light: ambient 1 and a light of no strength, so a Lambert pixel is its albedo.
scene::Style flat_style(const std::string& color) {
    return scene::parse_style(R"({"renderer": "lambert", "lambert": {"ambient": 1},
        "lights": [{"intensity": 0}], "samples": 1, "background": "#00000000", "color": ")" +
                                  color + "\"}",
                              "flat.json");
}

float luminance(glm::vec3 c) { return glm::dot(c, glm::vec3(0.2126f, 0.7152f, 0.0722f)); }

struct Hit {
    std::size_t triangle;
    glm::vec3 bary;
};

// The triangle nearest the eye under pixel (x, y)'s centre (Möller–Trumbore), if any.
std::optional<Hit> cast(const mesh::TriangleMesh& m, const scene::Camera& cam, int x, int y) {
    const float aspect = float(W) / float(H);
    const glm::mat4 inv = glm::inverse(cam.projection(aspect) * cam.view());
    const float nx = (x + 0.5f) / W * 2 - 1, ny = 1 - (y + 0.5f) / H * 2;
    glm::vec4 a = inv * glm::vec4(nx, ny, -1, 1), b = inv * glm::vec4(nx, ny, 1, 1);
    const glm::vec3 o = glm::vec3(a) / a.w, d = glm::normalize(glm::vec3(b) / b.w - o);
    std::optional<Hit> best;
    float best_t = 1e30f;
    for (std::size_t f = 0; f < m.triangle_count(); ++f) {
        const glm::vec3 p0 = m.positions[m.triangles[f][0]],
                        e1 = m.positions[m.triangles[f][1]] - p0,
                        e2 = m.positions[m.triangles[f][2]] - p0;
        const glm::vec3 pv = glm::cross(d, e2);
        const float det = glm::dot(e1, pv);
        if (std::abs(det) < 1e-12f) continue;
        const glm::vec3 tv = o - p0;
        const float u = glm::dot(tv, pv) / det;
        const glm::vec3 qv = glm::cross(tv, e1);
        const float v = glm::dot(d, qv) / det, t = glm::dot(e2, qv) / det;
        if (u < 0 || v < 0 || u + v > 1 || t <= 0 || t >= best_t) continue;
        best_t = t;
        best = Hit{f, glm::vec3(1 - u - v, u, v)};
    }
    return best;
}

float wrap(float t, mesh::Material::Wrap w) {
    if (w == mesh::Material::Wrap::Clamp) return std::clamp(t, 0.0f, 1.0f);
    if (w == mesh::Material::Wrap::Mirror)
        return 1.0f - std::abs(std::fmod(std::fmod(t, 2.0f) + 2.0f, 2.0f) - 1.0f);
    return t - std::floor(t);
}

// BoxTextured: on every face the camera sees, the pixels show the texel the file's texture
// coordinates put there (glTF's convention, v down the image, and the sampler's wraps), where
// the logo is flat over 13 × 13 texels (mipmapping blurs its edges). A texture upside down,
// mirrored, or wrapped the wrong way shows other colours at most of them.
TEST(Materials, BoxTexturedShowsItsTextureOnEachFaceTheRightWayRound) {
    DEPICT_REQUIRE_DATA(gltf, "usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf");
    const image::Image png = image::read_image(gltf.parent_path() / "CesiumLogoFlat.png");
    gl::headless_context();
    for (const glm::vec3 view : {glm::vec3(0.6f, -0.5f, -1.0f), glm::vec3(-0.6f, 0.5f, 1.0f)}) {
        mesh::TriangleMesh m = mesh::load_mesh(gltf.string());
        const mesh::Material* mat = m.material_of(0);
        ASSERT_NE(mat, nullptr);
        const scene::Camera cam = scene::frame_model(m, float(W) / float(H), view);
        gl::MeshBuffer gpu(m);
        ToonRenderer r;
        const scene::Style style = flat_style("material");
        const image::Image img = r.render(gpu, cam, style, toon_shading_from_style(style), W, H);
        std::map<int, std::pair<int, int>> per_face;  // face normal's axis → (agree, checked)
        for (int y = 1; y < H - 1; y += 2)
            for (int x = 1; x < W - 1; x += 2) {
                const auto hit = cast(m, cam, x, y);
                if (!hit) continue;
                const std::size_t f = hit->triangle;
                glm::vec2 uv(0.0f);
                for (int k = 0; k < 3; ++k) uv += hit->bary[k] * m.corner_uvs[3 * f + k];
                const float s = wrap(uv.x, mat->wrap_u), t = wrap(1.0f - uv.y, mat->wrap_v);
                const int tx = std::clamp(int(s * png.width()), 0, png.width() - 1),
                          ty = std::clamp(int(t * png.height()), 0, png.height() - 1);
                const glm::vec4 texel = png.at(tx, ty);
                bool flat = true;
                for (int j = -6; j <= 6 && flat; ++j)
                    for (int i = -6; i <= 6 && flat; ++i)
                        flat = glm::distance(png.clamped(tx + i, ty + j), texel) < 0.01f;
                if (!flat) continue;
                const glm::vec3 n =
                    glm::cross(m.positions[m.triangles[f][1]] - m.positions[m.triangles[f][0]],
                               m.positions[m.triangles[f][2]] - m.positions[m.triangles[f][0]]);
                const glm::vec3 an = glm::abs(n);
                const int axis = (an.x > an.y && an.x > an.z ? 0
                                  : an.y > an.z              ? 1
                                                             : 2) *
                                     2 +
                                 ((an.x > an.y && an.x > an.z ? n.x
                                   : an.y > an.z              ? n.y
                                                              : n.z) > 0);
                auto& [agree, checked] = per_face[axis];
                ++checked;
                agree += glm::distance(glm::vec3(img.at(x, y)), glm::vec3(texel)) < 0.03f;
            }
        ASSERT_EQ(per_face.size(), 3u) << "a box seen from a corner shows three faces";
        for (const auto& [axis, counts] : per_face) {
            EXPECT_GT(counts.second, 100) << "face " << axis;
            EXPECT_GT(counts.first, 0.97 * counts.second)
                << "face " << axis << ": " << counts.first << " of " << counts.second;
        }
    }
}

// CesiumMilkTruck, each object drawn alone in flat light with its material: the tyres are the
// black of the texture's wheel, the body the white of its paint, the glass its dark green
// diffuse colour (0, 0.0405, 0.0212).
TEST(Materials, MilkTruckBodyGlassAndTyresHaveTheirColours) {
    DEPICT_REQUIRE_DATA(path, "usr/share/assimp/models/glTF/CesiumMilkTruck/CesiumMilkTruck.gltf");
    const mesh::TriangleMesh truck = mesh::load_mesh(path.string());
    gl::headless_context();
    const scene::Style style = flat_style("material");
    const auto objects = mesh::split_by_object(truck);
    int seen = 0;
    for (const auto& o : objects) {
        const std::string name = o.material_of(0)->name;
        mesh::TriangleMesh m = o;
        mesh::compute_vertex_normals(m);
        const scene::Camera cam = scene::frame_model(m, float(W) / float(H));
        gl::MeshBuffer gpu(m);
        ToonRenderer r;
        const image::Image img = r.render(gpu, cam, style, toon_shading_from_style(style), W, H);
        std::vector<float> lum;
        glm::vec3 mean(0.0f);
        for (const auto& p : img.pixels())
            if (p.a > 0.99f) lum.push_back(luminance(glm::vec3(p))), mean += glm::vec3(p);
        ASSERT_GT(lum.size(), 500u) << name;
        mean /= float(lum.size());
        std::nth_element(lum.begin(), lum.begin() + long(lum.size() / 2), lum.end());
        const float median = lum[lum.size() / 2];
        if (name == "Effect-wheels") {
            EXPECT_LT(median, 0.08f) << "tyres";
            ++seen;
        } else if (name == "Effect-truck") {
            EXPECT_GT(median, 0.5f) << "body";
            ++seen;
        } else if (name == "Effect-glass") {
            EXPECT_LT(glm::distance(mean, glm::vec3(0.0f, 0.0405063f, 0.0212407f)), 0.003f);
            ++seen;
        }
    }
    EXPECT_EQ(seen, 4) << "two wheels objects, the body and the glass";
}

// X-Toon with the materials: the truck's glass alone, in the plastic highlight's texture, is
// the glass colour (0, 0.0405, 0.0212) times the texture's tone: no red, green over blue as in
// the glass, never lighter than the glass.
TEST(Materials, XToonShadesTheMaterialsColourByItsTones) {
    DEPICT_REQUIRE_DATA(path, "usr/share/assimp/models/glTF/CesiumMilkTruck/CesiumMilkTruck.gltf");
    gl::headless_context();
    for (const auto& o : mesh::split_by_object(mesh::load_mesh(path.string()))) {
        if (o.material_of(0)->name != "Effect-glass") continue;
        mesh::TriangleMesh m = o;
        mesh::compute_vertex_normals(m);
        scene::Style style = scene::load_style("xtoon-plastic");
        style.color = scene::ColorSource::Material;
        style.samples = 1;
        const scene::Camera cam = scene::frame_model(m, float(W) / float(H));
        StyleRenderer r(m, style, 1, W, H);
        const image::Image img = r.frame(cam, {}, style);
        const glm::vec3 glass(0.0f, 0.0405063f, 0.0212407f);
        int covered = 0;
        float brightest = 0.0f;
        for (const auto& p : img.pixels()) {
            if (glm::distance(p, style.background) < 1e-4f) continue;
            ++covered;
            EXPECT_LT(p.r, 1e-3f);
            EXPECT_NEAR(p.g * glass.b, p.b * glass.g, 2e-4f);
            brightest = std::max(brightest, p.g);
        }
        EXPECT_GT(covered, 500);
        EXPECT_LT(brightest, glass.g + 1e-3f) << "never lighter than the material";
        return;
    }
    FAIL() << "no glass object";
}

// A vertex on a texture seam is one GPU vertex per side of it; per-vertex attributes (X-Toon's
// curvature and abstracted normals) still take one value per mesh vertex and reach every copy:
// the textured box in a curvature-map, shape-blended X-Toon style, tinted by its texture,
// covers the pixels the untextured box covers and is nowhere lighter.
TEST(Materials, SeamsSplitOnTheGpuOnlyAndAttributesFollow) {
    DEPICT_REQUIRE_DATA(gltf, "usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf");
    gl::headless_context();
    const mesh::TriangleMesh m = mesh::load_mesh(gltf.string());
    gl::MeshBuffer gpu(m);
    EXPECT_EQ(gpu.vertex_count(), m.vertex_count());
    EXPECT_NO_THROW(gpu.set_attribute(3, m.normals));
    EXPECT_THROW(gpu.set_attribute(3, std::vector<glm::vec3>(m.vertex_count() + 1)), GlError);
    scene::Style style = scene::parse_style(
        R"({"renderer": "xtoon", "texture": "plastic", "detail": {"map": "curvature"},
            "shape": {"weight": 0.5}, "samples": 1, "background": "#00000000"})",
        "x.json");
    mesh::TriangleMesh bare = m;
    bare.materials.reset();
    bare.object_material.clear();
    bare.corner_uvs.clear();
    const scene::Camera cam = scene::frame_model(m, float(W) / float(H));
    StyleRenderer plain(bare, style, 1, W, H);
    const image::Image a = plain.frame(cam, {}, style);
    style.color = scene::ColorSource::Tint;
    StyleRenderer tinted(m, style, 1, W, H);
    const image::Image b = tinted.frame(cam, {}, style);
    int compared = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const glm::vec4 p = a.at(x, y), q = b.at(x, y);
            EXPECT_EQ(p.a, q.a) << "the same coverage";
            if (p.a < 1.0f) continue;
            // tint ≤ style, channel by channel (a texel is at most 1).
            EXPECT_LE(q.r, p.r + 2e-3f);
            EXPECT_LE(q.g, p.g + 2e-3f);
            EXPECT_LE(q.b, p.b + 2e-3f);
            ++compared;
        }
    EXPECT_GT(compared, 3000);
}

// Without materials every object is white: "tint" is the style's colours unchanged (the same
// bytes), and "material" keeps the toon ramp's tones as greys, the lightest band white
// (each band's luminance over the lightest's).
TEST(Materials, WithoutMaterialsTintIsTheStyleAndMaterialItsTonesInGrey) {
    gl::headless_context();
    mesh::TriangleMesh m = mesh::make_sphere(1.0f, 48, 96);
    const scene::Camera cam = scene::frame_model(m, float(W) / float(H));
    gl::MeshBuffer gpu(m);
    ToonRenderer r;
    scene::Style style = scene::load_style("toon");
    style.samples = 1;
    const ToonShading shading = toon_shading_from_style(style);
    const image::Image plain = r.render(gpu, cam, style, shading, W, H);
    style.color = scene::ColorSource::Tint;
    const image::Image tint = r.render(gpu, cam, style, shading, W, H);
    EXPECT_TRUE(image::encode_png(plain) == image::encode_png(tint));
    style.color = scene::ColorSource::Material;
    const image::Image grey = r.render(gpu, cam, style, shading, W, H);
    float peak = 0.0f;
    std::vector<float> bands;
    for (const auto& p : shading.ramp.pixels()) peak = std::max(peak, luminance(glm::vec3(p)));
    for (const auto& p : shading.ramp.pixels()) bands.push_back(luminance(glm::vec3(p)) / peak);
    int checked = 0;
    bool white = false;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const glm::vec4 p = plain.at(x, y), g = grey.at(x, y);
            if (p == style.background) continue;
            EXPECT_NEAR(g.r, g.g, 1e-3f);
            EXPECT_NEAR(g.g, g.b, 1e-3f);
            // The same band as the style's pixel: its luminance over the peak.
            EXPECT_NEAR(g.g, luminance(glm::vec3(p)) / peak, 2e-3f) << x << "," << y;
            white = white || g.g > 0.999f;
            ++checked;
        }
    EXPECT_GT(checked, 5000);
    EXPECT_TRUE(white) << "the lightest band is white";
}

}  // namespace
}  // namespace depict::render
