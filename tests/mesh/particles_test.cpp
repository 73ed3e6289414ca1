// The particle tree of painterly rendering (ch. 3.4): one particle per triangle, unique stable
// ids, the cut's guarantee (every part of the surface is within k·ε of a selected particle on
// the screen), density that follows the view (zooming in adds particles, by run-time
// subdivision once the triangles are too large), culling behind the eye.
#include "depict/mesh/particles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>
#include <map>
#include <set>

#include "depict/core/error.h"
#include "depict/mesh/procedural.h"
#include "depict/scene/camera.h"

namespace depict::mesh {
namespace {

constexpr int W = 400, H = 300;

glm::mat4 view_proj(const scene::Camera& c) { return c.projection(float(W) / H) * c.view(); }

glm::vec2 to_pixels(const glm::mat4& vp, glm::vec3 p) {
    const glm::vec4 c = vp * glm::vec4(p, 1.0f);
    return glm::vec2((c.x / c.w * 0.5f + 0.5f) * W, (c.y / c.w * 0.5f + 0.5f) * H);
}

// Two triangles: the square [−1, 1]² at z = 0, facing +z.
TriangleMesh square() {
    TriangleMesh m;
    m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    m.normals.assign(4, glm::vec3(0, 0, 1));
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    m.vertex_object.assign(4, 0);
    m.object_names = {"plane"};
    return m;
}

TEST(ParticleTree, OneParticlePerTriangleAndUniqueIds) {
    const TriangleMesh m = make_sphere(1.0f, 24, 48);
    const ParticleTree t(m, 3);
    EXPECT_EQ(t.particle_count(), m.triangle_count());
    EXPECT_GT(t.depth(), 3);
    scene::Camera cam = scene::frame_model(m, float(W) / H);
    std::vector<Anchor> a;
    t.select(view_proj(cam), W, H, 8.0f, a);
    std::set<std::uint64_t> ids;
    for (const auto& x : a) ids.insert(x.id);
    EXPECT_EQ(ids.size(), a.size());
    EXPECT_GT(a.size(), 100u);
    // Anchors lie on the sphere with its normals.
    for (const auto& x : a) {
        ASSERT_NEAR(glm::length(x.position), 1.0f, 0.02f);
        ASSERT_GT(glm::dot(x.normal, glm::normalize(x.position)), 0.99f);
    }
}

// A deforming mesh's frame (refit): the sphere squashed to an ellipsoid (z halved), the
// tree refitted: every anchor lies on the ellipsoid, and the cut's guarantee holds on it (every
// vertex facing the camera within the cut size of an anchor on the screen).
TEST(ParticleTree, ARefittedTreeRidesTheDeformedSurface) {
    const TriangleMesh m = make_sphere(1.0f, 24, 48);
    ParticleTree t(m, 3);
    TriangleMesh squashed = m;
    for (auto& p : squashed.positions) p.z *= 0.5f;
    compute_vertex_normals(squashed);
    t.refit(squashed.triangles, squashed.positions, squashed.normals);
    const scene::Camera cam = scene::frame_model(m, float(W) / H, glm::vec3(0, -1, -0.3f));
    const glm::mat4 vp = view_proj(cam);
    std::vector<Anchor> a;
    const float size = 8.0f;
    t.select(vp, W, H, size, a);
    ASSERT_GT(a.size(), 50u);
    for (const auto& x : a) {
        const glm::vec3 q(x.position.x, x.position.y, 2.0f * x.position.z);
        ASSERT_NEAR(glm::length(q), 1.0f, 0.03f) << "on the ellipsoid";
    }
    // The cut's guarantee on the squashed surface: each vertex facing the camera is within
    // the cut size of an anchor (what the strokes cover).
    for (std::size_t v = 0; v < squashed.positions.size(); ++v) {
        const glm::vec3 p = squashed.positions[v];
        if (glm::dot(squashed.normals[v], cam.eye - p) <= 0.0f) continue;
        const glm::vec2 s = to_pixels(vp, p);
        float best = INFINITY;
        for (const auto& x : a) best = std::min(best, glm::length(to_pixels(vp, x.position) - s));
        ASSERT_LT(best, size) << "vertex " << v;
    }
}

TEST(ParticleTree, EveryVertexIsWithinTheCutSizeOfAnAnchor) {
    // The cut stops where a subtree's projection is under k·ε, and a subtree's particle lies in
    // its box: every surface point (here every vertex) projects within k·ε of some anchor.
    const TriangleMesh m = make_torus(1.0f, 0.35f, 64, 32);
    const ParticleTree t(m, 1);
    const scene::Camera cam = scene::frame_model(m, float(W) / H, glm::vec3(0.2f, -0.6f, -1));
    const glm::mat4 vp = view_proj(cam);
    for (float size : {6.0f, 12.0f, 24.0f}) {
        std::vector<Anchor> a;
        t.select(vp, W, H, size, a);
        std::vector<glm::vec2> px;
        for (const auto& x : a) px.push_back(to_pixels(vp, x.position));
        float worst = 0;
        for (const auto& v : m.positions) {
            const glm::vec2 q = to_pixels(vp, v);
            float best = INFINITY;
            for (const auto& p : px) best = std::min(best, glm::length(p - q));
            worst = std::max(worst, best);
        }
        EXPECT_LE(worst, size) << "cut size " << size;
    }
}

TEST(ParticleTree, SubdivisionJitterFollowsTheTrees) {
    // The particles run-time subdivision makes are jittered by the tree's own jitter (the
    // style's particle_jitter), as the built ones are: with jitter 0 each sits at the centroid
    // of its sub-triangle, so the same ids land elsewhere with jitter 0.6.
    const TriangleMesh m = square();
    const ParticleTree still(m, 1, 0.0f), moved(m, 1, 0.6f);
    scene::Camera cam;
    cam.eye = {0, 0, 3};
    cam.target = {0, 0, 0};
    std::vector<Anchor> a, b;
    SelectionStats st;
    still.select(view_proj(cam), W, H, 10.0f, a, &st);
    ASSERT_GT(st.subdivided, 0u);
    moved.select(view_proj(cam), W, H, 10.0f, b);
    std::map<std::uint64_t, glm::vec3> at;
    for (const Anchor& x : b) at[x.id] = x.position;
    int sub = 0, differ = 0;
    for (const Anchor& x : a) {
        if ((x.id >> 32) == 0 || !at.count(x.id)) continue;  // built particles, or not in both
        ++sub;
        differ += glm::length(at[x.id] - x.position) > 1e-4f;
    }
    ASSERT_GT(sub, 20);
    EXPECT_GT(differ, sub * 3 / 5);  // a middle child keeps its parent's: a quarter stay
}

TEST(ParticleTree, ZoomingInAddsParticlesBySubdivision) {
    // Two triangles: far away one or two anchors; zoomed in the triangles are split at run time
    // and the count grows with the projected area (×4 per ×2 zoom, within the cut's slack).
    const TriangleMesh m = square();
    const ParticleTree t(m, 1);
    scene::Camera cam;
    cam.eye = {0, 0, 200};  // the plane spans about 5 pixels
    cam.target = {0, 0, 0};
    cam.far_plane = 1000;
    std::vector<Anchor> a;
    SelectionStats st;
    t.select(view_proj(cam), W, H, 10.0f, a, &st);
    EXPECT_LE(a.size(), 2u);
    EXPECT_EQ(st.subdivided, 0u);
    std::vector<double> density;
    for (float d : {8.0f, 4.0f, 2.0f}) {
        cam.eye.z = d;
        t.select(view_proj(cam), W, H, 10.0f, a, &st);
        EXPECT_GT(st.subdivided, 0u);
        const float side = glm::length(to_pixels(view_proj(cam), {1, 0, 0}) -
                                       to_pixels(view_proj(cam), {-1, 0, 0}));
        const float visible = std::min(side, float(W)) * std::min(side, float(H));
        std::size_t on_screen = 0;
        for (const auto& x : a) {
            const glm::vec2 p = to_pixels(view_proj(cam), x.position);
            on_screen += (p.x >= 0 && p.x < W && p.y >= 0 && p.y < H) ? 1 : 0;
        }
        density.push_back(on_screen / visible);
    }
    // Anchors per pixel of surface stay within a factor 2 while the area grows 16 times.
    for (double x : density) EXPECT_NEAR(x / density[0], 1.0, 0.5);
}

TEST(ParticleTree, TheAnchorBudgetBoundsTheWork) {
    // An eye close to a large plane, 1-pixel strokes: its triangles split 11 levels deep, about
    // 10^5 anchors on the screen. The budget stops
    // the refinement, says so, and the anchors stay within it (and the same on every run).
    const TriangleMesh m = square();
    const ParticleTree t(m, 1);
    scene::Camera cam;
    cam.eye = {0, 0, 0.5f};
    cam.target = {0, 0, 0};
    cam.near_plane = 0.001f;
    std::vector<Anchor> a, b;
    SelectionStats st;
    t.select(view_proj(cam), W, H, 1.0f, a, &st, 32.0f, 10000);
    EXPECT_TRUE(st.truncated);
    EXPECT_LE(a.size(), 10000u);
    EXPECT_GT(a.size(), 1000u);
    t.select(view_proj(cam), W, H, 1.0f, b, nullptr, 32.0f, 10000);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i].id, b[i].id);
    t.select(view_proj(cam), W, H, 40.0f, a, &st);
    EXPECT_FALSE(st.truncated);
}

TEST(ParticleTree, IdsAreStableAcrossNearbyViews) {
    const TriangleMesh m = make_sphere(1.0f, 32, 64);
    const ParticleTree t(m, 1);
    scene::Camera a = scene::frame_model(m, float(W) / H), b = a;
    b.eye = glm::vec3(glm::rotate(glm::mat4(1.0f), glm::radians(3.0f), glm::vec3(0, 1, 0)) *
                      glm::vec4(a.eye, 1.0f));
    std::vector<Anchor> x, y;
    t.select(view_proj(a), W, H, 10.0f, x);
    t.select(view_proj(b), W, H, 10.0f, y);
    std::set<std::uint64_t> ids;
    for (const auto& p : x) ids.insert(p.id);
    std::size_t shared = 0;
    for (const auto& p : y) shared += ids.count(p.id);
    EXPECT_GT(shared, 0.9 * y.size());
    // And the same tree, same camera: the same anchors in the same order.
    std::vector<Anchor> z;
    t.select(view_proj(a), W, H, 10.0f, z);
    ASSERT_EQ(z.size(), x.size());
    for (std::size_t i = 0; i < z.size(); ++i) EXPECT_EQ(z[i].id, x[i].id);
}

TEST(ParticleTree, ObjectsAndCulling) {
    const TriangleMesh pair = make_pair();
    const ParticleTree torus(pair, 1, 0.2f, 0), sphere(pair, 1, 0.2f, 1);
    scene::Camera cam = scene::frame_model(pair, float(W) / H, glm::vec3(0, 0, -1));
    std::vector<Anchor> a, b;
    torus.select(view_proj(cam), W, H, 10.0f, a);
    sphere.select(view_proj(cam), W, H, 10.0f, b);
    for (const auto& x : a) EXPECT_EQ(x.object, 0u);
    for (const auto& x : b) EXPECT_EQ(x.object, 1u);
    std::set<std::uint64_t> ids;
    for (const auto& x : a) ids.insert(x.id);
    for (const auto& x : b) EXPECT_EQ(ids.count(x.id), 0u);  // one id space over the mesh
    // Looking away: nothing in front of the eye.
    scene::Camera away = cam;
    away.target = cam.eye + (cam.eye - cam.target);
    torus.select(view_proj(away), W, H, 10.0f, a);
    EXPECT_LE(a.size(), 1u);
    EXPECT_THROW(ParticleTree(pair, 1, 0.2f, 5), InputError);
}

}  // namespace
}  // namespace depict::mesh
