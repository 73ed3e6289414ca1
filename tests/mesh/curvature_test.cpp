// Rusinkiewicz's curvature estimator against analytic curvatures: a sphere (k1 = k2 = 1/R, no
// derivative) and a torus, whose principal curvatures are 1/r along the tube and
// cos v / (R + r cos v) around the axis, and whose derivative ∂k2/∂s along the tube is
// −R sin v / (r (R + r cos v)²).
#include "depict/mesh/curvature.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "depict/mesh/procedural.h"

namespace depict::mesh {
namespace {

TEST(Curvatures, SphereHasUniformCurvatureAndNoDerivative) {
    const float R = 2.0f;
    TriangleMesh m = make_sphere(R, 64, 128);
    Curvatures c = estimate_curvatures(m);
    double worst = 0.0, worst_d = 0.0;
    for (std::size_t i = 0; i < m.vertex_count(); ++i) {
        if (std::abs(m.normals[i].y) > 0.95f) continue;  // pole fans are badly shaped
        worst = std::max(
            {worst, double(std::abs(c.k1[i] - 1 / R) * R), double(std::abs(c.k2[i] - 1 / R) * R)});
        worst_d = std::max(worst_d, double(glm::length(c.dcurv[i])) * R * R);
        EXPECT_NEAR(glm::dot(c.dir1[i], m.normals[i]), 0.0f, 1e-4f);
        EXPECT_NEAR(glm::dot(c.dir1[i], c.dir2[i]), 0.0f, 1e-4f);
    }
    EXPECT_LT(worst, 0.02);    // relative error of the curvatures
    EXPECT_LT(worst_d, 0.05);  // derivative, relative to 1/R²
}

TEST(Curvatures, TorusMatchesItsAnalyticCurvaturesAndDerivative) {
    const float R = 1.0f, r = 0.35f;
    TriangleMesh m = make_torus(R, r, 192, 96);
    Curvatures c = estimate_curvatures(m);
    double e1 = 0, e2 = 0, ed = 0, ed_scale = 0;
    for (std::size_t i = 0; i < m.vertex_count(); ++i) {
        const glm::vec3 p = m.positions[i];
        const float rho = std::hypot(p.x, p.z);
        const float cv = (rho - R) / r, sv = p.y / r;
        const float k_par = cv / (R + r * cv);
        e1 = std::max(e1, double(std::abs(c.k1[i] - 1 / r)) * r);
        e2 = std::max(e2, double(std::abs(c.k2[i] - k_par)) * r);
        // Tube direction m = dP/dv / r, parallel direction around the axis.
        const glm::vec3 radial(p.x / rho, 0.0f, p.z / rho);
        const glm::vec3 tube = -sv * radial + glm::vec3(0, cv, 0);
        const glm::vec3 par = glm::normalize(glm::cross(m.normals[i], tube));
        EXPECT_GT(std::abs(glm::dot(c.dir1[i], tube)), 0.99f);  // max curvature along the tube
        const float want = -R * sv / (r * (R + r * cv) * (R + r * cv));
        ed = std::max(ed, double(std::abs(c.derivative(i, tube, par, par) - want)));
        ed_scale = std::max(ed_scale, double(std::abs(want)));
    }
    EXPECT_LT(e1, 0.02);
    EXPECT_LT(e2, 0.02);
    EXPECT_LT(ed / ed_scale, 0.05);
}

TEST(Curvatures, NeedsNormalsAndSurvivesDegenerateTriangles) {
    TriangleMesh m = make_sphere(1.0f, 8, 16);
    m.positions.push_back(m.positions[0]);
    m.normals.push_back(m.normals[0]);
    m.vertex_object.push_back(0);
    m.triangles.push_back({0, 0, static_cast<unsigned>(m.vertex_count() - 1)});
    Curvatures c = estimate_curvatures(m);
    for (float k : c.k1) EXPECT_TRUE(std::isfinite(k));
    m.normals.clear();
    EXPECT_EQ(estimate_curvatures(m).k1[0], 0.0f);
}

}  // namespace
}  // namespace depict::mesh
