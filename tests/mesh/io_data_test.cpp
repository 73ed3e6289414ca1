// Mesh loading on Debian's assimp-testmodels and the npm bunny.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <glm/geometric.hpp>

#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/rng.h"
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

// The damaged-mesh experiment (issue 22): every file of assimp-testmodels cut at 1/4, 1/2 and
// 3/4 of its size, and with 16 bytes flipped at seeded places, twice. Each gives a valid mesh or
// an InputError naming the file — never a crash, another exception, or a hang past the reading
// limit (1 s a file here; the hang detector's slack below is generous, not a speed target).
TEST(MeshIoData, DamagedModelsGiveAMeshOrAnInputErrorWithinTheLimit) {
    DEPICT_REQUIRE_DATA(models, kModels);
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::recursive_directory_iterator(models))
        if (e.is_regular_file() && e.file_size() > 0) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    ASSERT_GT(files.size(), 300u);
    test::TempDir dir;
    MeshLimits limits;
    limits.seconds_per_100mb = 1.0;
    Rng rng(22);
    int cases = 0, meshes = 0, refused = 0;
    for (std::size_t i = 0; i < files.size(); ++i) {
        const std::string bytes = read_file(files[i]);
        std::vector<std::string> variants = {bytes.substr(0, bytes.size() / 4),
                                             bytes.substr(0, bytes.size() / 2),
                                             bytes.substr(0, bytes.size() * 3 / 4)};
        for (int flip = 0; flip < 2; ++flip) {
            std::string v = bytes;
            for (int k = 0; k < 16; ++k)
                v[rng.next_u32() % v.size()] ^= static_cast<char>(1 + rng.next_u32() % 255);
            variants.push_back(v);
        }
        for (std::size_t k = 0; k < variants.size(); ++k) {
            if (variants[k].empty()) continue;
            // The file's own name and extension (the format follows it), in a folder of its own.
            const auto case_dir = dir / (std::to_string(i) + "_" + std::to_string(k));
            std::filesystem::create_directories(case_dir);
            const auto damaged = case_dir / files[i].filename();
            test::write_text(damaged, variants[k]);
            ++cases;
            const auto t0 = std::chrono::steady_clock::now();
            try {
                const TriangleMesh m = load_mesh(damaged.string(), limits);
                EXPECT_NO_THROW(validate(m, damaged.string())) << files[i];
                ++meshes;
            } catch (const InputError& e) {
                EXPECT_NE(std::string(e.what()).find(damaged.string()), std::string::npos)
                    << e.what();
                ++refused;
            } catch (const std::exception& e) {
                ADD_FAILURE() << files[i] << " variant " << k << ": not an InputError: "
                              << e.what();
            }
            const double secs =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            EXPECT_LT(secs, limits.seconds_per_100mb + 30.0) << files[i] << " variant " << k;
            std::filesystem::remove_all(case_dir);
        }
    }
    std::printf("damaged meshes: %d cases, %d meshes, %d refused\n", cases, meshes, refused);
    EXPECT_EQ(meshes + refused, cases);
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
