// Mesh loading on Debian's assimp-testmodels and the npm bunny.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "depict/core/error.h"
#include "depict/mesh/io.h"
#include "helpers.h"

namespace depict::mesh {
namespace {

const std::string kModels = "usr/share/assimp/models/";

TEST(MeshIoData, OneModelInFourFormatsGivesTheSameShape) {
    // Wuson is shipped as PLY, OFF, STL and OBJ: the same surface, so the same bounds.
    std::vector<Bounds> bounds;
    for (const char* f : {"PLY/Wuson.ply", "OFF/Wuson.off", "STL/Wuson.stl", "OBJ/WusonOBJ.obj"}) {
        DEPICT_REQUIRE_DATA(file, kModels + f);
        TriangleMesh m = load_mesh(file.string());
        EXPECT_GT(m.triangle_count(), 1000u) << f;
        bounds.push_back(m.bounds());
    }
    for (const auto& b : bounds) {
        EXPECT_NEAR(b.diagonal(), bounds[0].diagonal(), 1e-3f * bounds[0].diagonal());
    }
}

TEST(MeshIoData, ReadsEveryListedFormat) {
    for (const char* f :
         {"glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb",
          "glTF2/BoxTextured-glTF/BoxTextured.gltf", "FBX/box.fbx", "Collada/duck.dae",
          "PLY/cube_binary.ply", "STL/Spider_ascii.stl", "OFF/Cube.off", "OBJ/spider.obj"}) {
        DEPICT_REQUIRE_DATA(file, kModels + f);
        TriangleMesh m = load_mesh(file.string());
        EXPECT_GE(m.triangle_count(), 12u) << f;
        for (const auto& n : m.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-4f) << f;
    }
}

TEST(MeshIoData, KeepsObjectIds) {
    DEPICT_REQUIRE_DATA(file, kModels + "glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
    TriangleMesh m = load_mesh(file.string());
    EXPECT_GT(m.object_count(), 10u);
    std::vector<bool> used(m.object_count(), false);
    for (auto o : m.vertex_object) used.at(o) = true;
    for (bool u : used) EXPECT_TRUE(u);
}

TEST(MeshIoData, InvalidModelsAreInputErrors) {
    for (const char* f :
         {"invalid/empty.off", "glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb",
          "glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf"}) {
        DEPICT_REQUIRE_DATA(file, kModels + f);
        EXPECT_THROW(load_mesh(file.string()), InputError) << f;
    }
}

TEST(MeshIoData, StanfordBunnyFromNpm) {
    DEPICT_REQUIRE_DATA(file, "npm/bunny/index.js");
    TriangleMesh m = load_mesh(file.string());
    EXPECT_GT(m.vertex_count(), 1500u);
    EXPECT_GT(m.triangle_count(), 3000u);
    // The bunny stands on y: taller than it is deep is false, wider is roughly equal; just check
    // it has real extent in every axis.
    glm::vec3 e = m.bounds().extent();
    EXPECT_GT(std::min({e.x, e.y, e.z}), 0.3f * std::max({e.x, e.y, e.z}));
}

}  // namespace
}  // namespace depict::mesh
