#include "depict/mesh/abstract_shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "depict/core/error.h"
#include "depict/mesh/curvature.h"
#include "depict/mesh/procedural.h"

namespace depict::mesh {
namespace {

// A stretched octahedron: two vertices on the principal axis (the cylinder's degenerate case),
// and once more with a vertex at the centre (the sphere's and ellipsoid's).
TriangleMesh spindle(bool with_centre) {
    TriangleMesh m;
    m.object_names = {"spindle"};
    m.positions = {{5, 0, 0}, {-5, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    m.triangles = {{0, 2, 4}, {0, 4, 3}, {0, 3, 5}, {0, 5, 2},
                   {1, 4, 2}, {1, 3, 4}, {1, 5, 3}, {1, 2, 5}};
    if (with_centre) {
        m.positions.push_back({0, 0, 0});
        m.triangles.push_back({6, 0, 2});
    }
    m.vertex_object.assign(m.positions.size(), 0);
    compute_vertex_normals(m);
    return m;
}

TEST(AbstractShapes, EveryNormalIsUnitAndFiniteEvenOnAxesAndCentres) {
    TriangleMesh flat;  // a flat square: zero extent along z
    flat.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, 0}};
    flat.triangles = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
    flat.vertex_object.assign(5, 0);
    compute_vertex_normals(flat);
    for (const TriangleMesh& m :
         {spindle(false), spindle(true), make_sphere(1, 8, 16), make_cube(), flat, make_torus()})
        for (Abstraction a :
             {Abstraction::Smoothed, Abstraction::Ellipsoid, Abstraction::EllipsoidPca,
              Abstraction::Cylinder, Abstraction::Sphere}) {
            auto n = abstract_normals(m, a);
            ASSERT_EQ(n.size(), m.positions.size());
            for (const auto& v : n) {
                ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
                ASSERT_NEAR(glm::length(v), 1.0f, 1e-5f);
            }
        }
}

TEST(AbstractShapes, SphereAbstractionOfASphereIsItsOwnNormals) {
    TriangleMesh s = make_sphere(2.0f, 16, 32);
    auto n = abstract_normals(s, Abstraction::Sphere);
    for (std::size_t i = 0; i < n.size(); ++i)
        EXPECT_NEAR(glm::dot(n[i], s.normals[i]), 1.0f, 1e-5f);
    // And the ellipsoid of a sphere's (cubic) bounding box is a sphere too.
    auto e = abstract_normals(s, Abstraction::Ellipsoid);
    for (std::size_t i = 0; i < e.size(); ++i)
        EXPECT_NEAR(glm::dot(e[i], s.normals[i]), 1.0f, 1e-4f);
}

TEST(AbstractShapes, CylinderNormalsAreOrthogonalToThePrincipalAxis) {
    TriangleMesh m = spindle(false);
    PrincipalFrame f = principal_frame(m);
    EXPECT_NEAR(std::abs(f.axis[0].x), 1.0f, 1e-5f);  // the long axis is x
    auto n = abstract_normals(m, Abstraction::Cylinder);
    for (const auto& v : n) EXPECT_NEAR(glm::dot(v, f.axis[0]), 0.0f, 1e-5f);
}

TEST(AbstractShapes, SmoothingFlattensNormalVariation) {
    TriangleMesh t = make_terrain(24, 3);
    auto spread = [](const std::vector<glm::vec3>& n) {
        glm::vec3 mean(0.0f);
        for (const auto& v : n) mean += v;
        return 1.0f - glm::length(mean) / static_cast<float>(n.size());
    };
    EXPECT_LT(spread(smoothed_normals(t, 30, 0.5f)), 0.5f * spread(t.normals));
    EXPECT_THROW(parse_abstraction("blob"), InputError);
}

TEST(Curvature, SphereHasCurvatureOneOverRadius) {
    for (float r : {0.5f, 2.0f}) {
        TriangleMesh s = make_sphere(r, 64, 128);
        auto k = curvature_magnitude(s);
        double mean = 0;
        for (float v : k) mean += v;
        EXPECT_NEAR(mean / k.size(), 1.0 / r, 0.02 / r);
    }
}

}  // namespace
}  // namespace depict::mesh
