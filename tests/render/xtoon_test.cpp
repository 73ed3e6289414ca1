// X-Toon against the formulas: a probe texture whose red channel is D and green the tone
// (exactly, under bilinear filtering: texel centres hold 1 − t and s) turns a rendering into a
// picture of the detail map.
#include "depict/render/toon/xtoon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>
#include <string>

#include "depict/core/error.h"
#include "depict/gl/context.h"
#include "depict/mesh/procedural.h"
#include "helpers.h"

namespace depict::render {
namespace {

constexpr int W = 160, H = 120;

// The thesis' detail maps (ch. 2.2), written out here from its text and docs/xtoon.md, so the
// renderer is checked against them and not against its own code. D is clamped to [0, 1] and
// inverted (1 − D) when the map says so.
namespace thesis {
float finish(float D, bool invert) {
    D = std::min(std::max(D, 0.0f), 1.0f);
    return invert ? 1.0f - D : D;
}
// §2.2.1, LOA: D = 1 − log(z / zmin) / log(zmax / zmin), zmax = r zmin; z along the focal axis.
float depth(float z, float zmin, float r) {
    return 1.0f - std::log(z / zmin) / std::log(r * zmin / zmin);
}
// §2.2.1, depth of field around zc (z the distance to the eye), zmin± = zc ± zmin and
// zmax± = zc ± r zmin. The thesis assumes zmax− > 0; where it is not, docs/xtoon.md has the
// near side fall linearly from 1 at zmin− to 0 at the eye: D = z / zmin−.
float focus(float z, float zc, float zmin, float r) {
    const float zmin_m = zc - zmin, zmax_m = zc - r * zmin;
    const float zmin_p = zc + zmin, zmax_p = zc + r * zmin;
    if (z < zc)
        return zmax_m > 0 ? 1.0f - std::log(z / zmin_m) / std::log(zmax_m / zmin_m) : z / zmin_m;
    return std::log(z / zmax_p) / std::log(zmin_p / zmax_p);
}
// §2.2.2: near-silhouette D = |n · v|^r.
float near_silhouette(glm::vec3 n, glm::vec3 v, float r) {
    return std::pow(std::abs(n.x * v.x + n.y * v.y + n.z * v.z), r);
}
// §2.2.2: the Phong highlight D = (v · r)^s, r = 2 (n · l) n − l the mirrored light; taken as 0
// where v · r < 0 (the thesis' |v · r| would light a second highlight opposite the first).
float highlight(glm::vec3 n, glm::vec3 v, glm::vec3 l, float s) {
    const float nl = n.x * l.x + n.y * l.y + n.z * l.z;
    const glm::vec3 r = 2.0f * nl * n - l;
    const float vr = v.x * r.x + v.y * r.y + v.z * r.z;
    return vr > 0 ? std::pow(vr, s) : 0.0f;
}
}  // namespace thesis

image::Image probe_texture(int rows = 64) {
    image::Image t(64, rows);
    for (int y = 0; y < rows; ++y)
        for (int x = 0; x < 64; ++x)
            t.at(x, y) = glm::vec4(1.0f - (y + 0.5f) / rows, (x + 0.5f) / 64.0f, 0, 1);
    return t;
}

// A square at depth z in front of a camera at the origin looking down −z.
mesh::TriangleMesh plane_at(float z, float half) {
    mesh::TriangleMesh m;
    m.object_names = {"plane"};
    m.positions = {{-half, -half, -z}, {half, -half, -z}, {half, half, -z}, {-half, half, -z}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    m.vertex_object.assign(4, 0);
    mesh::compute_vertex_normals(m);
    return m;
}

scene::Camera origin_camera() {
    scene::Camera c;
    c.eye = {0, 0, 0};
    c.target = {0, 0, -1};
    c.fov_y_deg = 40;
    c.near_plane = 0.05f;
    c.far_plane = 200;
    return c;
}

scene::Style plain_style() {
    scene::Style s = scene::parse_style(
        R"({"renderer": "xtoon", "samples": 1, "background": "transparent"})", "");
    s.lights[0].vector = {0, 0, 1};
    return s;
}

XToonStyle one_layer(DetailMap d) {
    XToonStyle xs;
    XToonLayer l;
    l.texture = probe_texture();
    l.detail = d;
    xs.layers.push_back(l);
    return xs;
}

float centre_detail(const mesh::TriangleMesh& m, const scene::Camera& cam, const XToonStyle& xs,
                    const glm::mat4* prev = nullptr) {
    XToonRenderer r;
    r.set_mesh(m, xs);
    image::Image img = r.render(cam, plain_style(), xs, W, H, prev);
    return img.at(W / 2, H / 2).r;
}

TEST(XToonDetail, DepthIsOneAtZminAndZeroAtRTimesZmin) {
    gl::headless_context();
    DetailMap d;
    d.kind = DetailMapKind::Depth;
    d.zmin = 2.0f;
    d.r = 4.0f;
    EXPECT_NEAR(centre_detail(plane_at(2.0f, 5), origin_camera(), one_layer(d)), 1.0f, 0.01f);
    EXPECT_NEAR(centre_detail(plane_at(8.0f, 20), origin_camera(), one_layer(d)), 0.0f, 0.01f);
    // Log scale: half way at z = zmin·sqrt(r).
    EXPECT_NEAR(centre_detail(plane_at(4.0f, 10), origin_camera(), one_layer(d)), 0.5f, 0.01f);
}

TEST(XToonDetail, FocusIsOneAtTheFocusDepthAndFallsOffBothWays) {
    gl::headless_context();
    DetailMap d;
    d.kind = DetailMapKind::Focus;
    d.zmin = 0.5f;
    d.r = 4.0f;
    d.focus = glm::vec3(0, 0, -6);
    EXPECT_NEAR(centre_detail(plane_at(6.0f, 10), origin_camera(), one_layer(d)), 1.0f, 0.01f);
    // zmin− = 5.5, zmax− = 4, zmin+ = 6.5, zmax+ = 8: D = 1 at 5.5 to 6.5, 0 at 4 and 8.
    for (float z : {3.0f, 4.5f, 7.0f, 8.5f}) {
        const float expect = thesis::finish(thesis::focus(z, 6.0f, 0.5f, 4.0f), false);
        EXPECT_NEAR(centre_detail(plane_at(z, 20), origin_camera(), one_layer(d)), expect, 0.01f)
            << z;
    }
    EXPECT_NEAR(centre_detail(plane_at(4.0f, 20), origin_camera(), one_layer(d)), 0.0f, 0.01f);
    EXPECT_NEAR(centre_detail(plane_at(8.0f, 20), origin_camera(), one_layer(d)), 0.0f, 0.01f);
    EXPECT_NEAR(centre_detail(plane_at(5.75f, 20), origin_camera(), one_layer(d)), 1.0f, 0.01f);
    // The depth under a picked pixel: the centre of the plane.
    DetailMap p = d;
    p.focus.reset();
    p.focus_pixel = glm::vec2(W / 2, H / 2);
    EXPECT_NEAR(centre_detail(plane_at(7.0f, 10), origin_camera(), one_layer(p)), 1.0f, 0.01f);
}

// The view-space direction through pixel (x, y)'s centre of a W × H picture (z = −1).
glm::vec3 view_ray(const scene::Camera& cam, int x, int y) {
    const float t = std::tan(glm::radians(cam.fov_y_deg) / 2), a = float(W) / H;
    return {((x + 0.5f) / W * 2 - 1) * t * a, (1 - (y + 0.5f) / H * 2) * t, -1};
}

// A ground plane y = −1 from z = −near to −far before the origin camera: depth and distance
// vary over the whole picture, so every pixel checks the map (folded into the texture or not)
// against the formula.
mesh::TriangleMesh ground(float near, float far) {
    mesh::TriangleMesh m;
    m.object_names = {"ground"};
    m.positions = {{-far, -1, -near}, {far, -1, -near}, {far, -1, -far}, {-far, -1, -far}};
    m.triangles = {{0, 2, 1}, {0, 3, 2}};
    m.vertex_object.assign(4, 0);
    mesh::compute_vertex_normals(m);
    return m;
}

// The largest |D − formula| over the ground's pixels, and how many were checked. The probe has
// 256 rows, so its clamp at the end rows is within 1/512 of D.
// The formula of the map at view-space point p: depth along the focal axis, focus by
// distance to the eye.
float ground_formula(const DetailMap& d, glm::vec3 p, float zc) {
    const float D = d.kind == DetailMapKind::Depth ? thesis::depth(-p.z, d.zmin, d.r)
                                                   : thesis::focus(glm::length(p), zc, d.zmin, d.r);
    return thesis::finish(D, d.invert);
}

std::pair<float, int> ground_error(const DetailMap& d, float zc, const scene::Camera& cam,
                                   const mesh::TriangleMesh& m) {
    XToonStyle xs = one_layer(d);
    xs.layers[0].texture = probe_texture(256);
    XToonRenderer r;
    r.set_mesh(m, xs);
    image::Image img = r.render(cam, plain_style(), xs, W, H);
    float worst = 0;
    int checked = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            if (img.at(x, y).a < 1.0f) continue;
            const glm::vec3 dir = view_ray(cam, x, y);
            if (dir.y > -1e-3f) continue;
            glm::vec3 p = dir * (-1.0f / dir.y);
            worst = std::max(worst, std::abs(img.at(x, y).r - ground_formula(d, p, zc)));
            ++checked;
        }
    return {worst, checked};
}

TEST(XToonDetail, DepthMatchesTheFormulaAtEveryPixel) {
    // zmin = 2, r = 4 folds the logarithm into the texture; r = 10^4 is too steep for its rows
    // and stays the formula per fragment: both give the formula.
    gl::headless_context();
    const mesh::TriangleMesh m = ground(1.0f, 60.0f);
    for (float r : {4.0f, 1e4f}) {
        for (bool invert : {false, true}) {
            DetailMap d;
            d.kind = DetailMapKind::Depth;
            d.zmin = 2.0f;
            d.r = r;
            d.invert = invert;
            auto [worst, checked] = ground_error(d, 0, origin_camera(), m);
            EXPECT_LT(worst, 0.005f) << "r = " << r << " invert " << invert;
            EXPECT_GT(checked, 3000);
        }
    }
}

TEST(XToonDetail, FocusMatchesTheFormulaAtEveryPixel) {
    // The near side logarithmic (zmax− = zc − r zmin > 0) and linear to the eye (< 0).
    gl::headless_context();
    const mesh::TriangleMesh m = ground(1.0f, 60.0f);
    const glm::vec3 focus(0, -1, -6);
    for (auto [zmin, r] : {std::pair{0.5f, 4.0f}, std::pair{2.0f, 4.0f}, std::pair{1.0f, 1.5f}}) {
        DetailMap d;
        d.kind = DetailMapKind::Focus;
        d.zmin = zmin;
        d.r = r;
        d.focus = focus;
        auto [worst, checked] = ground_error(d, glm::length(focus), origin_camera(), m);
        EXPECT_LT(worst, 0.005f) << "zmin = " << zmin << " r = " << r;
        EXPECT_GT(checked, 3000);
    }
}

TEST(XToonDetail, AutomaticDepthRangeFollowsTheCamera) {
    // The automatic range comes from the model's bounding sphere seen from the eye, so a
    // moving camera changes it, and the renderer remakes its folded texture.
    gl::headless_context();
    const mesh::TriangleMesh m = plane_at(10.0f, 1.0f);
    DetailMap d;
    d.kind = DetailMapKind::Depth;
    const XToonStyle xs = one_layer(d);
    XToonRenderer r;
    r.set_mesh(m, xs);
    const float radius = m.bounding_radius();
    for (float eye_z : {0.0f, -7.0f, -4.0f}) {
        scene::Camera cam = origin_camera();
        cam.eye.z = eye_z;
        cam.target.z = eye_z - 1;
        // The sphere's front and back seen from the eye: zmin = d − radius, r zmin = d + radius.
        const float dist = 10.0f + eye_z, zmin = dist - radius, r_auto = (dist + radius) / zmin;
        ASSERT_GT(zmin, 0.0f);
        EXPECT_NEAR(r.render(cam, plain_style(), xs, W, H).at(W / 2, H / 2).r,
                    thesis::finish(thesis::depth(dist, zmin, r_auto), false), 0.01f)
            << "eye at z = " << eye_z;
    }
    // The eye inside the bounding sphere (no front to start from): still a detail in [0, 1].
    scene::Camera inside = origin_camera();
    inside.eye.z = -9.5f;
    inside.target.z = -10.5f;
    const float D = r.render(inside, plain_style(), xs, W, H).at(W / 2, H / 2).r;
    EXPECT_TRUE(D >= 0.0f && D <= 1.0f) << D;
}

struct SphereView {
    mesh::TriangleMesh mesh = mesh::make_sphere(1.0f, 96, 192);
    scene::Camera cam;
    SphereView() { cam = scene::frame_model(mesh, float(W) / H, glm::vec3(0, 0, -1), 35.0f, 1.2f); }
    // View-space normal and position under pixel (x, y).
    bool hit(int x, int y, glm::vec3& n, glm::vec3& p) const {
        glm::vec3 dir = glm::normalize(view_ray(cam, x, y));
        glm::vec3 c(0, 0, -glm::length(cam.eye - cam.target));
        float b = glm::dot(dir, c), disc = b * b - (glm::dot(c, c) - 1);
        if (disc < 0) return false;
        p = dir * (b - std::sqrt(disc));
        n = glm::normalize(p - c);
        return true;
    }
};

// A silhouette map of exponent e (its r) or a highlight map of shininess e (its s).
DetailMap exponent_map(DetailMapKind kind, float e, bool invert) {
    DetailMap d;
    d.kind = kind;
    (kind == DetailMapKind::Silhouette ? d.r : d.s) = e;
    d.invert = invert;
    return d;
}

// Renders the map on the sphere lit from L and checks every other pixel facing the eye
// (n·v ≥ 0.2) against the formula, within allowance(n, p).
void expect_sphere_matches(const DetailMap& d, const glm::vec3& L,
                           const std::function<float(glm::vec3, glm::vec3)>& allowance) {
    SphereView sv;
    XToonStyle xs = one_layer(d);
    scene::Style style = plain_style();
    style.lights[0].vector = L;
    XToonRenderer r;
    r.set_mesh(sv.mesh, xs);
    image::Image img = r.render(sv.cam, style, xs, W, H);
    int checked = 0;
    for (int y = 0; y < H; y += 2)
        for (int x = 0; x < W; x += 2) {
            glm::vec3 n, p;
            if (!sv.hit(x, y, n, p) || glm::dot(n, glm::normalize(-p)) < 0.2f) continue;
            const glm::vec3 v = glm::normalize(-p);
            const float D = d.kind == DetailMapKind::Silhouette
                                ? thesis::near_silhouette(n, v, d.r)
                                : thesis::highlight(n, v, glm::normalize(L), d.s);
            ASSERT_NEAR(img.at(x, y).r, thesis::finish(D, d.invert), allowance(n, p))
                << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, 300);
}

TEST(XToonDetail, SilhouetteMapMatchesTheFormulaAtEveryPixel) {
    // A whole exponent (multiplications in the shader) and fractional ones, plain and inverted
    // (x^r folded into the texture on the CPU): the same formula at every pixel.
    gl::headless_context();
    for (auto [exponent, invert] :
         {std::pair{2.0f, false}, std::pair{2.5f, false}, std::pair{7.3f, true}}) {
        SCOPED_TRACE("r = " + std::to_string(exponent));
        const DetailMap d = exponent_map(DetailMapKind::Silhouette, exponent, invert);
        expect_sphere_matches(d, {0, 0, 1}, [](glm::vec3, glm::vec3) { return 0.02f; });
    }
}

TEST(XToonDetail, HighlightMatchesTheFormulaAtEveryPixel) {
    // Whole (multiplications) and fractional shininess (folded into the texture over the range
    // where x^s is above 1/4096), plain and inverted.
    gl::headless_context();
    const glm::vec3 L = glm::normalize(glm::vec3(0.3f, 0.4f, 0.85f));
    for (auto [shininess, invert] :
         {std::pair{3.0f, false}, std::pair{12.5f, false}, std::pair{60.0f, true}}) {
        SCOPED_TRACE("s = " + std::to_string(shininess));
        const DetailMap d = exponent_map(DetailMapKind::Highlight, shininess, invert);
        // The mesh's interpolated normals differ from the analytic sphere's by ~1e-3 rad,
        // which moves a steep x^s by up to 2e-3 s x^(s−1): allowed on top of the texture's.
        const float s = shininess;
        expect_sphere_matches(d, L, [&](glm::vec3 n, glm::vec3 p) {
            const float x = std::max(glm::dot(glm::reflect(-L, n), glm::normalize(-p)), 0.0f);
            return 0.015f + 2e-3f * s * std::pow(x, s - 1);
        });
    }
}

TEST(XToonDetail, HighlightPeaksWhereTheViewIsTheReflectedLight) {
    gl::headless_context();
    SphereView sv;
    DetailMap d;
    d.kind = DetailMapKind::Highlight;
    d.s = 40.0f;
    XToonStyle xs = one_layer(d);
    scene::Style style = plain_style();
    const glm::vec3 L = glm::normalize(glm::vec3(0.5f, 0.4f, 0.75f));
    style.lights[0].vector = L;
    XToonRenderer r;
    r.set_mesh(sv.mesh, xs);
    image::Image img = r.render(sv.cam, style, xs, W, H);
    int bx = 0, by = 0;
    float best = -1;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            if (img.at(x, y).a > 0.99f && img.at(x, y).r > best)
                best = img.at(x, y).r, bx = x, by = y;
    glm::vec3 n, p;
    ASSERT_TRUE(sv.hit(bx, by, n, p));
    EXPECT_GT(best, 0.97f);
    EXPECT_GT(glm::dot(glm::reflect(-L, n), glm::normalize(-p)), 0.995f);
}

TEST(XToonDetail, MotionDetailFromPixelsMoved) {
    gl::headless_context();
    DetailMap d;
    d.kind = DetailMapKind::Motion;
    d.max = 20.0f;
    scene::Camera cam = origin_camera();
    // Last frame everything was 10 pixels to the left: shift clip x by 10 / (W / 2).
    glm::mat4 prev = glm::translate(glm::mat4(1.0f), glm::vec3(-10.0f / (W / 2.0f), 0, 0)) *
                     cam.projection(float(W) / H) * cam.view();
    EXPECT_NEAR(centre_detail(plane_at(3.0f, 10), cam, one_layer(d), &prev), 0.5f, 0.01f);
    EXPECT_NEAR(centre_detail(plane_at(3.0f, 10), cam, one_layer(d), nullptr), 1.0f, 0.01f);
}

TEST(XToonDetail, VertexAttributeMapIsItsValueOverMaxClamped) {
    // The map is linear in the interpolated attribute, so its texture row is too; the
    // texture's clamp at its end rows is the map's clamp to [0, 1].
    gl::headless_context();
    mesh::TriangleMesh m = plane_at(3.0f, 1.0f);
    m.attribute = {0.2f, 0.6f, 1.0f, 0.6f};  // 0.6 at the centre, on the diagonal 0–2
    struct Case {
        float max;
        bool invert;
        float expect;
    };
    for (const Case& c : {Case{0.8f, false, 0.75f}, Case{0.8f, true, 0.25f},
                          Case{0.5f, false, 1.0f - 0.5f / 64}, Case{0.5f, true, 0.5f / 64}}) {
        DetailMap d;
        d.kind = DetailMapKind::Vertex;
        d.max = c.max;
        d.invert = c.invert;
        EXPECT_NEAR(centre_detail(m, origin_camera(), one_layer(d)), c.expect, 0.01f)
            << "max " << c.max << " invert " << c.invert;
    }
}

TEST(XToonDetail, MotionFollowsObjectsMovingOnTheirOwn) {
    // A still camera; the plane (at depth 3) moved so it appears 10 pixels to the right since
    // the previous frame: the motion map sees 10 pixels from the objects' own model matrices.
    gl::headless_context();
    DetailMap d;
    d.kind = DetailMapKind::Motion;
    d.max = 20.0f;
    const scene::Camera cam = origin_camera();
    // 10 pixels at depth 3: x = 10 / (H / 2) · tan(fov / 2) · 3.
    const float dx = 10.0f / (H / 2.0f) * std::tan(glm::radians(cam.fov_y_deg) / 2) * 3.0f;
    const glm::mat4 before = glm::translate(glm::mat4(1.0f), glm::vec3(-dx, 0, 0));
    const XToonStyle xs = one_layer(d);
    XToonRenderer r;
    r.set_mesh(plane_at(3.0f, 10), xs);
    r.poses().set({glm::mat4(1.0f)}, {before});
    const glm::mat4 vp = cam.projection(float(W) / H) * cam.view();
    EXPECT_NEAR(r.render(cam, plain_style(), xs, W, H, &vp).at(W / 2, H / 2).r, 0.5f, 0.01f);
    r.poses().set({glm::mat4(1.0f)}, {glm::mat4(1.0f)});
    EXPECT_NEAR(r.render(cam, plain_style(), xs, W, H, &vp).at(W / 2, H / 2).r, 1.0f, 0.01f);
}

TEST(XToonShape, SphereBlendedTowardItsOwnNormalsRendersIdentically) {
    gl::headless_context();
    SphereView sv;
    DetailMap d;
    d.kind = DetailMapKind::Silhouette;
    XToonStyle plain = one_layer(d), shaped = one_layer(d);
    shaped.layers[0].abstraction = mesh::Abstraction::Sphere;
    shaped.layers[0].shape_weight = 1.0f;
    XToonRenderer a, b;
    a.set_mesh(sv.mesh, plain);
    b.set_mesh(sv.mesh, shaped);
    scene::Style style = plain_style();
    style.lights[0].vector = glm::normalize(glm::vec3(-0.3f, 0.5f, 0.8f));
    image::Image ia = a.render(sv.cam, style, plain, W, H),
                 ib = b.render(sv.cam, style, shaped, W, H);
    EXPECT_LT(test::fraction_different(ia, ib, 1.0f / 255.0f), 1e-3);
}

TEST(XToonShape, AbstractionChangesShadingButNotTheSilhouette) {
    gl::headless_context();
    mesh::TriangleMesh cube = mesh::make_cube(1.0f);
    scene::Camera cam = scene::frame_model(cube, float(W) / H);
    XToonStyle plain = one_layer({}), shaped = one_layer({});
    shaped.layers[0].abstraction = mesh::Abstraction::Sphere;
    shaped.layers[0].shape_weight = 1.0f;
    XToonRenderer a, b;
    a.set_mesh(cube, plain);
    b.set_mesh(cube, shaped);
    scene::Style style = plain_style();
    style.lights[0].vector = glm::normalize(glm::vec3(-0.3f, 0.5f, 0.8f));
    image::Image ia = a.render(cam, style, plain, W, H), ib = b.render(cam, style, shaped, W, H);
    int differ = 0;
    for (std::size_t i = 0; i < ia.pixel_count(); ++i) {
        ASSERT_EQ(ia.data()[i].a, ib.data()[i].a);  // same coverage: positions never move
        differ += std::abs(ia.data()[i].g - ib.data()[i].g) > 0.05f;
    }
    EXPECT_GT(differ, 500);  // the tone (green) follows the abstracted normals
}

TEST(XToonLayers, BlendModesComposeInOnePass) {
    gl::headless_context();
    auto flat = [](glm::vec4 c) { return image::Image(4, 4, c); };
    const glm::vec4 A(0.2f, 0.5f, 0.8f, 1.0f), B(0.5f, 0.5f, 0.25f, 1.0f);
    struct Case {
        BlendMode mode;
        float opacity;
        glm::vec3 expect;
    };
    const glm::vec3 a(A), b(B);
    for (const Case& c : {Case{BlendMode::Normal, 0.5f, glm::mix(a, b, 0.5f)},
                          Case{BlendMode::Multiply, 1.0f, a * b},
                          Case{BlendMode::Screen, 1.0f, 1.0f - (1.0f - a) * (1.0f - b)},
                          Case{BlendMode::Add, 1.0f, a + b}}) {
        XToonStyle xs;
        XToonLayer base, top;
        base.texture = flat(A);
        top.texture = flat(B);
        top.blend = c.mode;
        top.opacity = c.opacity;
        xs.layers = {base, top};
        XToonRenderer r;
        r.set_mesh(plane_at(3, 10), xs);
        glm::vec4 px = r.render(origin_camera(), plain_style(), xs, W, H).at(W / 2, H / 2);
        EXPECT_NEAR(px.r, c.expect.r, 2e-3f) << static_cast<int>(c.mode);
        EXPECT_NEAR(px.g, c.expect.g, 2e-3f) << static_cast<int>(c.mode);
        EXPECT_NEAR(px.b, c.expect.b, 2e-3f) << static_cast<int>(c.mode);
        EXPECT_NEAR(px.a, 1.0f, 1e-3f);
    }
}

TEST(XToonStyleDoc, TheIssueExampleParsesAndErrorsNameTheirPath) {
    scene::Style s =
        scene::parse_style(R"({"renderer": "xtoon", "texture": "data/toon/receding.png",
        "detail": {"map": "depth", "zmin": 2.0, "r": 4.0},
        "shape": {"abstraction": "ellipsoid", "weight": 0.5}})",
                           "/nonexistent/x.json");
    XToonStyle xs = xtoon_from_style(s);
    ASSERT_EQ(xs.layers.size(), 1u);
    EXPECT_EQ(xs.layers[0].detail.kind, DetailMapKind::Depth);
    EXPECT_EQ(xs.layers[0].abstraction, mesh::Abstraction::Ellipsoid);
    EXPECT_EQ(xs.layers[0].texture.width(), 256);
    auto error = [](const std::string& json) -> std::string {
        try {
            xtoon_from_style(scene::parse_style(json, "x.json"));
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    };
    EXPECT_NE(error(R"({"renderer": "xtoon", "detail": {"map": "depth", "zmin": 0}})")
                  .find("detail.zmin: must be > 0, got 0"),
              std::string::npos);
    EXPECT_NE(error(R"({"renderer": "xtoon", "detail": {"map": "depth", "r": 0.5}})")
                  .find("detail.r: must be > 1, got 0.5"),
              std::string::npos);
    EXPECT_NE(error(R"({"renderer": "xtoon", "detail": {"map": "highlight", "s": 0.5}})")
                  .find("detail.s: must be in [1,"),
              std::string::npos);
    EXPECT_NE(error(R"({"renderer": "xtoon", "detail": {"map": "silhouette", "zmin": 2}})")
                  .find("detail.zmin: does not apply"),
              std::string::npos);
    EXPECT_NE(
        error(R"({"renderer": "xtoon", "layers": [{}, {"detail": {"map": "focus", "r": 1}}]})")
            .find("layers[1].detail.r: must be > 1"),
        std::string::npos);
    EXPECT_NE(error(R"({"renderer": "xtoon", "shape": {"abstraction": "blob"}})")
                  .find("shape.abstraction"),
              std::string::npos);
    EXPECT_NE(error(R"({"renderer": "xtoon", "blend": "overlay"})").find("blend: must be one of"),
              std::string::npos);
    EXPECT_NE(error(R"({"renderer": "xtoon", "texture": "/no/such.png"})").find("texture:"),
              std::string::npos);
    EXPECT_NE(error(R"({"renderer": "xtoon", "detail": {"map": "fog"}})").find("detail.map"),
              std::string::npos);
    EXPECT_NE(error(R"({"renderer": "toon", "detail": {"map": "depth"}})")
                  .find("only the xtoon renderer"),
              std::string::npos);
    EXPECT_NE(error(R"({"renderer": "xtoon", "layers": [{}, {}, {}, {}, {}]})")
                  .find("layers: needs 1 to 4"),
              std::string::npos);
}

TEST(XToonPick, CentrePixelOfAFramedSphereIsItsFrontPoint) {
    SphereView sv;
    glm::vec3 p = pick_surface(sv.mesh, sv.cam, W, H, glm::vec2(W / 2.0f - 0.5f, H / 2.0f - 0.5f));
    EXPECT_NEAR(p.z, 1.0f, 1e-3f);
    EXPECT_THROW(pick_surface(sv.mesh, sv.cam, W, H, glm::vec2(1, 1)), InputError);
    EXPECT_THROW(pick_surface(sv.mesh, sv.cam, W, H, glm::vec2(-5, 1)), InputError);
}

}  // namespace
}  // namespace depict::render
