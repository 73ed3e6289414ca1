#include "depict/mesh/procedural.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <map>

#include "depict/core/error.h"

namespace depict::mesh {
namespace {

// Every edge of a closed surface belongs to exactly two triangles, in opposite directions.
void expect_closed_and_oriented(const TriangleMesh& m) {
    std::map<std::pair<unsigned, unsigned>, int> directed;
    for (const auto& t : m.triangles)
        for (int k = 0; k < 3; ++k) directed[{t[k], t[(k + 1) % 3]}]++;
    for (const auto& [e, n] : directed) {
        ASSERT_EQ(n, 1) << "edge used twice in the same direction";
        ASSERT_EQ(directed.count({e.second, e.first}), 1u) << "boundary edge";
    }
}

// Each triangle faces away from `inside` (counter-clockwise seen from outside).
void expect_outward(const TriangleMesh& m, glm::vec3 inside) {
    for (const auto& t : m.triangles) {
        glm::vec3 a = m.positions[t[0]], b = m.positions[t[1]], c = m.positions[t[2]];
        glm::vec3 n = glm::cross(b - a, c - a);
        ASSERT_GT(glm::dot(n, (a + b + c) / 3.0f - inside), 0.0f);
    }
}

TEST(Sphere, VerticesOnTheSphereClosedAndOutward) {
    TriangleMesh m = make_sphere(1.5f, 12, 24);
    for (const auto& p : m.positions) EXPECT_NEAR(glm::length(p), 1.5f, 1e-5f);
    EXPECT_EQ(m.triangles.size(), 2u * 24 * (12 - 1));
    expect_closed_and_oriented(m);
    expect_outward(m, glm::vec3(0.0f));
}

TEST(Torus, ClosedOutwardWithTubeDistance) {
    const float R = 1.0f, r = 0.3f;
    TriangleMesh m = make_torus(R, r, 32, 16);
    expect_closed_and_oriented(m);
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        glm::vec3 p = m.positions[i];
        float ring = std::sqrt(p.x * p.x + p.z * p.z);
        EXPECT_NEAR(std::hypot(ring - R, p.y), r, 1e-5f);
        // The normal points from the tube's core circle to the vertex.
        glm::vec3 core = glm::vec3(p.x, 0, p.z) * (R / ring);
        EXPECT_NEAR(glm::dot(m.normals[i], glm::normalize(p - core)), 1.0f, 1e-5f);
    }
}

TEST(Terrain, SizeDeterminismAndUpwardFaces) {
    TriangleMesh a = make_terrain(40, 7), b = make_terrain(40, 7), c = make_terrain(40, 8);
    EXPECT_EQ(a.triangles.size(), 2u * 40 * 40);
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_NE(a.positions, c.positions);
    for (const auto& t : a.triangles) {
        glm::vec3 n = glm::cross(a.positions[t[1]] - a.positions[t[0]],
                                 a.positions[t[2]] - a.positions[t[0]]);
        ASSERT_GT(n.y, 0.0f);
    }
    float lo = 1e9f, hi = -1e9f;
    for (const auto& p : a.positions) lo = std::min(lo, p.y), hi = std::max(hi, p.y);
    EXPECT_GT(hi - lo, 0.05f);  // not flat
}

TEST(Builtin, NamesAndErrors) {
    EXPECT_EQ(builtin_mesh("terrain:10").triangles.size(), 200u);
    EXPECT_EQ(builtin_mesh("cube").triangles.size(), 12u);
    EXPECT_THROW(builtin_mesh("teapot"), InputError);
    EXPECT_THROW(builtin_mesh("terrain:abc"), InputError);
    EXPECT_THROW(builtin_mesh("terrain:0"), InputError);
}

}  // namespace
}  // namespace depict::mesh
