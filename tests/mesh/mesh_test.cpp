#include "depict/mesh/mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "depict/core/error.h"
#include "depict/mesh/procedural.h"

namespace depict::mesh {
namespace {

// A cube as 12 triangles with 3 vertices each (nothing shared), like an STL file.
TriangleMesh triangle_soup_cube() {
    TriangleMesh cube = make_cube(1.0f), soup;
    soup.object_names = {"cube"};
    for (const auto& t : cube.triangles) {
        auto base = static_cast<unsigned>(soup.positions.size());
        for (int k = 0; k < 3; ++k) soup.positions.push_back(cube.positions[t[k]]);
        soup.triangles.emplace_back(base, base + 1, base + 2);
    }
    soup.vertex_object.assign(soup.positions.size(), 0);
    return soup;
}

TEST(Weld, MergesIdenticalPositions) {
    TriangleMesh m = triangle_soup_cube();
    ASSERT_EQ(m.positions.size(), 36u);
    EXPECT_EQ(weld(m), 0u);
    EXPECT_EQ(m.positions.size(), 8u);
    EXPECT_EQ(m.triangles.size(), 12u);
}

TEST(Weld, KeepsObjectsApart) {
    TriangleMesh a = make_cube(1.0f), b = make_cube(1.0f), both;
    append(both, a);
    append(both, b);
    weld(both);
    EXPECT_EQ(both.positions.size(), 16u);  // 8 corners per object, objects not merged
    EXPECT_EQ(both.object_count(), 2u);
}

TEST(Weld, DropsDegenerateTriangles) {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {1, 0, 0}};
    m.triangles = {{0, 1, 2}, {0, 1, 3}, {1, 4, 2}};  // second is collinear, third repeats a vertex
    EXPECT_EQ(weld(m), 2u);
    EXPECT_EQ(m.triangles.size(), 1u);
}

// Angle weighting makes a cube corner's normal the diagonal whatever the triangulation: each
// face contributes 90 degrees. Area or uniform weighting would tilt it toward the face with
// two triangles at that corner.
TEST(Normals, AngleWeightedCubeCornerIsTheDiagonal) {
    TriangleMesh m = triangle_soup_cube();
    weld(m);
    compute_vertex_normals(m);
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        glm::vec3 expected = glm::normalize(m.positions[i]);
        EXPECT_NEAR(glm::dot(m.normals[i], expected), 1.0f, 1e-6f);
    }
}

TEST(Normals, SphereNormalsPointOutward) {
    TriangleMesh m = make_sphere(2.0f, 16, 32);
    compute_vertex_normals(m);
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        EXPECT_GT(glm::dot(m.normals[i], glm::normalize(m.positions[i])), 0.99f);
}

TEST(Creases, ACubeGetsItsFlatFacesBack) {
    TriangleMesh m = triangle_soup_cube();
    weld(m);
    ASSERT_EQ(m.positions.size(), 8u);
    EXPECT_EQ(split_creases(m, 30.0f), 16u);  // each corner: 3 faces, 3 vertices
    compute_vertex_normals(m);
    for (const auto& t : m.triangles) {
        glm::vec3 face = glm::normalize(glm::cross(m.positions[t[1]] - m.positions[t[0]],
                                                   m.positions[t[2]] - m.positions[t[0]]));
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(glm::dot(m.normals[t[k]], face), 1.0f, 1e-6f);
    }
}

TEST(Creases, SmoothSurfacesAndLargeAnglesStayWhole) {
    TriangleMesh s = make_sphere(1.0f, 24, 48);
    EXPECT_EQ(split_creases(s, 30.0f), 0u);
    TriangleMesh c = triangle_soup_cube();
    weld(c);
    EXPECT_EQ(split_creases(c, 95.0f), 0u);  // the cube's 90° edges are below the limit
}

TEST(SplitByObject, OneMeshPerObject) {
    TriangleMesh both;
    append(both, make_cube(1.0f));
    append(both, make_sphere(1.0f, 8, 16));
    auto parts = split_by_object(both);
    ASSERT_EQ(parts.size(), 2u);
    EXPECT_EQ(parts[0].triangles.size(), 12u);
    EXPECT_EQ(parts[1].triangles.size(), make_sphere(1.0f, 8, 16).triangles.size());
    EXPECT_EQ(parts[1].object_names[0], "sphere");
    EXPECT_NO_THROW(validate(parts[1], "part"));
}

TEST(Validate, RejectsEmptyNonFiniteAndBadIndices) {
    TriangleMesh empty;
    EXPECT_THROW(validate(empty, "e.obj"), InputError);
    TriangleMesh nan = make_cube();
    nan.positions[3].y = std::nanf("");
    EXPECT_THROW(validate(nan, "nan.obj"), InputError);
    TriangleMesh inf = make_cube();
    inf.positions[0].x = INFINITY;
    EXPECT_THROW(validate(inf, "inf.obj"), InputError);
    TriangleMesh bad = make_cube();
    bad.triangles[0][1] = 1000;
    EXPECT_THROW(validate(bad, "bad.obj"), InputError);
    TriangleMesh flat;
    flat.positions = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
    flat.triangles = {{0, 1, 2}};
    EXPECT_THROW(validate(flat, "flat.obj"), InputError);
    EXPECT_NO_THROW(validate(make_cube(), "cube"));
}

TEST(Bounds, BoxAndRadius) {
    TriangleMesh m = make_cube(2.0f);
    Bounds b = m.bounds();
    EXPECT_EQ(b.min, glm::vec3(-2.0f));
    EXPECT_EQ(b.max, glm::vec3(2.0f));
    EXPECT_NEAR(m.bounding_radius(), 2.0f * std::sqrt(3.0f), 1e-5f);
}

}  // namespace
}  // namespace depict::mesh
