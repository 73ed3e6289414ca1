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

// Texture coordinates are per corner: each corner keeps its own through welding (which merges
// the soup's 36 vertices into 8 and drops a degenerate triangle with its corners), crease
// splitting and the split by object.
TEST(CornerUvs, FollowTheirCornersThroughWeldCreasesAndSplits) {
    TriangleMesh m = triangle_soup_cube();
    auto uv_of = [](glm::vec3 p, std::size_t f) {  // a function of the corner, unique to it
        return glm::vec2(p.x + 3.0f * p.y + 9.0f * p.z, static_cast<float>(f));
    };
    for (std::size_t f = 0; f < m.triangles.size(); ++f)
        for (int k = 0; k < 3; ++k)
            m.corner_uvs.push_back(uv_of(m.positions[m.triangles[f][k]], f));
    // A degenerate triangle last, whose corners must go with it.
    m.triangles.emplace_back(0, 0, 1);
    for (int k = 0; k < 3; ++k) m.corner_uvs.emplace_back(-1.0f);
    auto check = [&](const TriangleMesh& t, const char* when) {
        ASSERT_EQ(t.corner_uvs.size(), 3 * t.triangles.size()) << when;
        for (std::size_t f = 0; f < t.triangles.size(); ++f)
            for (int k = 0; k < 3; ++k)
                EXPECT_EQ(t.corner_uvs[3 * f + k],
                          uv_of(t.positions[t.triangles[f][k]],
                                static_cast<std::size_t>(t.corner_uvs[3 * f + k].y)))
                    << when << " " << f;
    };
    EXPECT_EQ(weld(m), 1u);
    EXPECT_EQ(m.positions.size(), 8u);
    check(m, "welded");
    split_creases(m, 30.0f);
    EXPECT_EQ(m.positions.size(), 24u);
    check(m, "creases split");
    TriangleMesh two = m;
    append(two, m);
    ASSERT_EQ(two.object_count(), 2u);
    for (const TriangleMesh& part : split_by_object(two)) check(part, "split by object");
}

// Appending meshes keeps each object's material: the second mesh's indices move past the
// first's materials and textures, and an object without one stays without.
TEST(MeshMaterials, AppendKeepsEachObjectsMaterial) {
    TriangleMesh a = make_cube(1.0f), b = make_cube(2.0f), plain = make_cube(3.0f);
    auto set_a = std::make_shared<MaterialSet>();
    set_a->materials = {{"red", glm::vec4(1, 0, 0, 1), -1}};
    a.materials = set_a;
    a.object_material = {0};
    auto set_b = std::make_shared<MaterialSet>();
    set_b->textures.push_back(Texture{"t.png", 1, 1, {1, 2, 3, 4}});
    set_b->materials = {{"unused", glm::vec4(1), -1}, {"textured", glm::vec4(0, 1, 0, 1), 0}};
    b.materials = set_b;
    b.object_material = {1};
    append(a, b);
    append(a, plain);
    ASSERT_EQ(a.object_count(), 3u);
    ASSERT_NE(a.material_of(0), nullptr);
    EXPECT_EQ(a.material_of(0)->name, "red");
    ASSERT_NE(a.material_of(1), nullptr);
    EXPECT_EQ(a.material_of(1)->name, "textured");
    ASSERT_EQ(a.material_of(1)->texture, 0);
    EXPECT_EQ(a.materials->textures[0].rgba, (std::vector<std::uint8_t>{1, 2, 3, 4}));
    EXPECT_EQ(a.material_of(2), nullptr);
    EXPECT_EQ(a.materials.get() != set_a.get(), true)
        << "the first mesh's set is shared, not changed";
    EXPECT_EQ(set_a->materials.size(), 1u);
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
