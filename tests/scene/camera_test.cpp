#include "depict/scene/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "depict/mesh/procedural.h"

namespace depict::scene {
namespace {

TEST(Camera, FocalAxisAndDepth) {
    Camera c;
    c.eye = {0, 0, 5};
    c.target = {0, 0, 0};
    EXPECT_NEAR(glm::length(c.focal_axis() - glm::vec3(0, 0, -1)), 0.0f, 1e-6f);
    EXPECT_NEAR(c.depth({3, 2, 1}), 4.0f, 1e-6f);
    // The view matrix puts the target on the -z axis of view space.
    glm::vec4 t = c.view() * glm::vec4(c.target, 1.0f);
    EXPECT_NEAR(t.x, 0.0f, 1e-6f);
    EXPECT_NEAR(t.y, 0.0f, 1e-6f);
    EXPECT_NEAR(t.z, -5.0f, 1e-5f);
}

TEST(Camera, LookingStraightDownStillHasAValidView) {
    Camera c;
    c.eye = {0, 5, 0};
    c.target = {0, 0, 0};
    glm::mat4 v = c.view();
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) ASSERT_TRUE(std::isfinite(v[i][j]));
    // A rigid motion (orthonormal rotation part) that puts the eye at the origin and the
    // target 5 ahead on −z: the up vector parallel to the view did not degenerate it.
    const glm::mat3 rot(v);
    const glm::mat3 should_be_identity = glm::transpose(rot) * rot;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            EXPECT_NEAR(should_be_identity[i][j], i == j ? 1.0f : 0.0f, 1e-5f) << i << "," << j;
    EXPECT_NEAR(glm::determinant(rot), 1.0f, 1e-5f);
    const glm::vec4 eye = v * glm::vec4(c.eye, 1.0f), target = v * glm::vec4(c.target, 1.0f);
    EXPECT_NEAR(glm::length(glm::vec3(eye)), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(glm::vec3(target) - glm::vec3(0, 0, -5)), 0.0f, 1e-5f);
}

// The framed sphere's silhouette is a circle of the analytic projected radius, inside the view.
TEST(FrameModel, SphereSilhouetteHasTheAnalyticRadius) {
    const float r = 2.0f, fov = 40.0f, margin = 1.1f, aspect = 4.0f / 3.0f;
    mesh::TriangleMesh sphere = mesh::make_sphere(r, 64, 128);
    for (auto& p : sphere.positions) p += glm::vec3(1, 2, 3);
    Camera cam = frame_model(sphere, aspect, glm::vec3(0.3f, -0.2f, -1.0f), fov, margin);
    EXPECT_NEAR(glm::length(cam.target - glm::vec3(1, 2, 3)), 0.0f, 1e-4f);
    float d = glm::length(cam.eye - cam.target);
    float half = glm::radians(fov) / 2;
    // Project the vertices: the largest NDC radius is the silhouette's.
    glm::mat4 pv = cam.projection(aspect) * cam.view();
    float max_r = 0;
    for (const auto& p : sphere.positions) {
        glm::vec4 c = pv * glm::vec4(p, 1.0f);
        glm::vec2 ndc = glm::vec2(c) / c.w;
        ASSERT_GT(c.w, cam.near_plane);
        ASSERT_LT(c.z / c.w, 1.0f);
        max_r = std::max(max_r, std::hypot(ndc.x * aspect, ndc.y));
    }
    float expected = std::tan(std::asin(r / d)) / std::tan(half);
    EXPECT_NEAR(max_r, expected, 2e-3f);
    // Tight framing: the silhouette fills the (vertical, smaller) view up to the margin.
    EXPECT_NEAR(max_r, 1.0f / margin, 2e-3f);
}

TEST(FrameModel, ClipPlanesHugTheModel) {
    mesh::TriangleMesh sphere = mesh::make_sphere(1.0f, 8, 16);
    Camera cam = frame_model(sphere, 1.0f);
    float d = glm::length(cam.eye - cam.target);
    EXPECT_LT(cam.near_plane, d - 1.0f);
    EXPECT_GT(cam.far_plane, d + 1.0f);
    EXPECT_LT(cam.far_plane, d + 1.2f);
}

// An orthographic camera maps a point's offset from the view axis to the picture linearly,
// half_height world units to half the picture's height, whatever its depth; the view vector is
// the same everywhere, against the focal axis.
TEST(Camera, OrthographicProjectsAlongParallelRays) {
    Camera c;
    c.eye = {0, 0, 5};
    c.target = {0, 0, 0};
    c.orthographic = true;
    c.half_height = 2.0f;
    c.near_plane = 1.0f;
    c.far_plane = 9.0f;
    const float aspect = 1.5f;
    const glm::mat4 pv = c.projection(aspect) * c.view();
    for (const float z : {-3.0f, 0.0f, 3.5f}) {
        const glm::vec4 q = pv * glm::vec4(1.5f, -0.5f, z, 1.0f);
        EXPECT_NEAR(q.w, 1.0f, 1e-6f);
        EXPECT_NEAR(q.x, 1.5f / (2.0f * aspect), 1e-6f) << z;
        EXPECT_NEAR(q.y, -0.5f / 2.0f, 1e-6f) << z;
        // Depth maps to [-1, 1] between the planes, linearly.
        EXPECT_NEAR(q.z, -1.0f + 2.0f * ((5.0f - z) - 1.0f) / 8.0f, 1e-5f) << z;
        EXPECT_NEAR(glm::distance(c.toward_viewer({1.5f, -0.5f, z}), glm::vec3(0, 0, 1)), 0.0f,
                    1e-6f);
    }
    c.orthographic = false;
    EXPECT_NEAR(glm::distance(c.toward_viewer({0, 3, 1}), glm::normalize(glm::vec3(0, -3, 4))),
                0.0f, 1e-6f);
}

// An orthographic framing of a sphere: its outline, a circle of the sphere's own radius (no
// perspective: r / half_height of the half picture), fills the smaller side up to the margin.
TEST(FrameModel, OrthographicFramingFitsTheSphereToTheMargin) {
    const float r = 2.0f, margin = 1.1f, aspect = 4.0f / 3.0f;
    mesh::TriangleMesh sphere = mesh::make_sphere(r, 64, 128);
    for (auto& p : sphere.positions) p += glm::vec3(1, 2, 3);
    const Camera cam =
        frame_model(sphere, aspect, glm::vec3(0.3f, -0.2f, -1.0f), 35.0f, margin, true);
    ASSERT_TRUE(cam.orthographic);
    EXPECT_NEAR(cam.half_height, r * margin, 2e-3f * r);
    const glm::mat4 pv = cam.projection(aspect) * cam.view();
    for (const auto& p : sphere.positions) {
        const glm::vec4 c = pv * glm::vec4(p, 1.0f);
        ASSERT_GT(cam.depth(p), cam.near_plane);
        ASSERT_LT(cam.depth(p), cam.far_plane);
        ASSERT_LE(std::hypot(c.x * aspect, c.y), 1.0f / margin + 1e-4f);
    }
}

}  // namespace
}  // namespace depict::scene
