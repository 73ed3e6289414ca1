// Mesh loading on Debian's assimp-testmodels and the npm bunny.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <glm/geometric.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/rng.h"
#include "depict/image/io.h"
#include "depict/mesh/io.h"
#include "depict/scene/animation.h"
#include "depict/scene/camera.h"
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
                ADD_FAILURE() << files[i] << " variant " << k
                              << ": not an InputError: " << e.what();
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

// The file's cameras (glTF2/cameras/Cameras.gltf: a unit square turned −45° about x, a
// perspective camera, yfov 0.7 rad, and an orthographic one, ymag 1, both at (0.5, 0.5, 3) looking
// down −z): in world space once (assimp 5.2 also copies the node's translation into the
// camera), and the square's corners, turned by the file's quaternion here, land where a pinhole
// at that pose with that yfov puts them, and where parallel rays of that height put them, within
// half a pixel.
TEST(MeshIoData, GltfCamerasProjectTheSquareWhereTheFileSays) {
    DEPICT_REQUIRE_DATA(path, "usr/share/assimp/models/glTF2/cameras/Cameras.gltf");
    const TriangleMesh m = load_mesh(path.string());
    ASSERT_EQ(m.cameras.size(), 2u);
    const FileCamera& persp = m.cameras[0];
    EXPECT_FALSE(persp.orthographic);
    EXPECT_LT(glm::distance(persp.eye, glm::vec3(0.5f, 0.5f, 3.0f)), 1e-5f);
    EXPECT_LT(glm::distance(persp.direction, glm::vec3(0.0f, 0.0f, -1.0f)), 1e-5f);
    EXPECT_NEAR(persp.fov_y_deg, 0.7 * 180.0 / 3.14159265358979, 1e-3);
    EXPECT_TRUE(m.cameras[1].orthographic);
    EXPECT_NEAR(m.cameras[1].half_height, 1.0f, 1e-5f);

    const glm::dvec4 q = glm::normalize(glm::dvec4(-0.383, 0.0, 0.0, 0.92375));  // x y z w
    const double angle = 2.0 * std::atan2(q.x, q.w);                             // about x
    const int size = 400;
    const double f = 1.0 / std::tan(0.35);  // yfov / 2; the aspect is 1
    const scene::Camera cam = scene::camera_from_file(persp, m);
    const glm::mat4 vp = cam.projection(1.0f) * cam.view();
    for (const glm::dvec3 corner :
         {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(1, 1, 0), glm::dvec3(0, 1, 0)}) {
        const glm::dvec3 p(corner.x, corner.y * std::cos(angle), corner.y * std::sin(angle));
        // The mesh has the corner where the node puts it.
        float nearest = 1e9f;
        for (const glm::vec3& v : m.positions)
            nearest = std::min(nearest, static_cast<float>(glm::distance(glm::dvec3(v), p)));
        EXPECT_LT(nearest, 1e-3f);
        const glm::dvec3 d = p - glm::dvec3(0.5, 0.5, 3.0);
        const double ex = (d.x / -d.z * f + 1.0) * 0.5 * size,
                     ey = (1.0 - d.y / -d.z * f) * 0.5 * size;
        const glm::vec4 c = vp * glm::vec4(glm::vec3(p), 1.0f);
        const double px = (c.x / c.w + 1.0) * 0.5 * size, py = (1.0 - c.y / c.w) * 0.5 * size;
        EXPECT_NEAR(px, ex, 0.5) << corner.x << "," << corner.y;
        EXPECT_NEAR(py, ey, 0.5) << corner.x << "," << corner.y;
    }
    // The orthographic camera (xmag = ymag = 1: one unit each side of its axis): the corners
    // land at their offsets from (0.5, 0.5), one unit to half the picture, whatever their depth.
    const scene::Camera ortho = scene::camera_from_file(m.cameras[1], m);
    EXPECT_TRUE(ortho.orthographic);
    const glm::mat4 ovp = ortho.projection(1.0f) * ortho.view();
    for (const glm::dvec3 corner :
         {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(1, 1, 0), glm::dvec3(0, 1, 0)}) {
        const glm::dvec3 p(corner.x, corner.y * std::cos(angle), corner.y * std::sin(angle));
        const double ex = (p.x - 0.5 + 1.0) * 0.5 * size, ey = (1.0 - (p.y - 0.5)) * 0.5 * size;
        const glm::vec4 c = ovp * glm::vec4(glm::vec3(p), 1.0f);
        EXPECT_NEAR((c.x / c.w + 1.0) * 0.5 * size, ex, 0.5) << corner.x << "," << corner.y;
        EXPECT_NEAR((1.0 - c.y / c.w) * 0.5 * size, ey, 0.5) << corner.x << "," << corner.y;
        EXPECT_GT(ortho.depth(glm::vec3(p)), ortho.near_plane);
    }
}

// Accessor `i` of a glTF 2 document as floats (FLOAT, UNSIGNED_INT or UNSIGNED_SHORT), read
// from its buffer here, independently of assimp.
std::vector<float> gltf_accessor(const nlohmann::json& doc, const std::string& bin, int i) {
    const auto& a = doc["accessors"][i];
    const auto& view = doc["bufferViews"][a["bufferView"].get<int>()];
    const std::map<std::string, int> widths = {{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}};
    const int n = widths.at(a["type"].get<std::string>());
    const int type = a["componentType"].get<int>(), size = type == 5126 || type == 5125 ? 4 : 2;
    const std::size_t stride = view.value("byteStride", n * size);
    const std::size_t start = view.value("byteOffset", 0) + a.value("byteOffset", 0);
    std::vector<float> out;
    for (std::size_t e = 0; e < a["count"].get<std::size_t>(); ++e)
        for (int c = 0; c < n; ++c) {
            const char* p = bin.data() + start + e * stride + static_cast<std::size_t>(c * size);
            if (type == 5126) {
                float f;
                std::memcpy(&f, p, 4);
                out.push_back(f);
            } else if (type == 5125) {
                std::uint32_t u;
                std::memcpy(&u, p, 4);
                out.push_back(static_cast<float>(u));
            } else {
                std::uint16_t u;
                std::memcpy(&u, p, 2);
                out.push_back(u);
            }
        }
    return out;
}

// The wraps of a glTF 2 file's first sampler (a .gltf, or the JSON chunk of a .glb).
std::pair<Material::Wrap, Material::Wrap> gltf_wraps(const std::filesystem::path& path) {
    std::string text = test::read_text(path);
    if (path.extension() == ".glb") {
        std::uint32_t length = 0;
        std::memcpy(&length, text.data() + 12, 4);
        text = text.substr(20, length);
    }
    const auto sampler = nlohmann::json::parse(text)["samplers"][0];
    auto wrap = [](int gl) {
        return gl == 33648   ? Material::Wrap::Mirror
               : gl == 33071 ? Material::Wrap::Clamp
                             : Material::Wrap::Repeat;
    };
    return {wrap(sampler.value("wrapS", 10497)), wrap(sampler.value("wrapT", 10497))};
}

// BoxTextured (glTF 2 with its .bin and PNG beside it, the same as one .glb, and with both
// embedded as data URIs): every triangle corner has the position and texture coordinate the
// file's own accessors give it (read here from BoxTextured0.bin, v turned to OpenGL's
// bottom-up convention), and the one material's texture is CesiumLogoFlat.png, texel for texel,
// with the wraps of the file's sampler (the .gltf mirrors across and clamps down, the others
// repeat).
TEST(MeshIoData, BoxTexturedHasTheFilesCoordinatesAndTexture) {
    DEPICT_REQUIRE_DATA(gltf, kModels + "glTF2/BoxTextured-glTF/BoxTextured.gltf");
    const nlohmann::json doc = nlohmann::json::parse(test::read_text(gltf));
    const std::string bin = test::read_text(gltf.parent_path() / "BoxTextured0.bin");
    const auto& prim = doc["meshes"][0]["primitives"][0];
    const auto index = gltf_accessor(doc, bin, prim["indices"].get<int>());
    const auto pos = gltf_accessor(doc, bin, prim["attributes"]["POSITION"].get<int>());
    const auto tex = gltf_accessor(doc, bin, prim["attributes"]["TEXCOORD_0"].get<int>());
    glm::mat4 node(1.0f);  // the root node's matrix, column-major as glTF stores it
    for (int k = 0; k < 16; ++k) node[k / 4][k % 4] = doc["nodes"][0]["matrix"][k].get<float>();
    auto key = [](glm::vec3 p, glm::vec2 uv) {
        auto r = [](float f) { return std::lround(f * 1e4f); };
        return std::vector<long>{r(p.x), r(p.y), r(p.z), r(uv.x), r(uv.y)};
    };
    std::vector<std::vector<long>> expected;
    for (float fi : index) {
        const auto i = static_cast<std::size_t>(fi);
        const glm::vec3 p(node * glm::vec4(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], 1.0f));
        expected.push_back(key(p, glm::vec2(tex[2 * i], 1.0f - tex[2 * i + 1])));
    }
    std::sort(expected.begin(), expected.end());

    const image::Image png = image::read_image(gltf.parent_path() / "CesiumLogoFlat.png");
    std::vector<unsigned char> png_bytes(png.pixel_count() * 4);
    image::to_srgb8_rgba(png, png_bytes.data());
    for (const char* f : {"glTF2/BoxTextured-glTF/BoxTextured.gltf",
                          "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb",
                          "glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf"}) {
        DEPICT_REQUIRE_DATA(path, kModels + f);
        const TriangleMesh m = load_mesh(path.string());
        ASSERT_EQ(m.corner_uvs.size(), 3 * m.triangle_count()) << f;
        std::vector<std::vector<long>> got;
        for (std::size_t t = 0; t < m.triangle_count(); ++t)
            for (int k = 0; k < 3; ++k)
                got.push_back(key(m.positions[m.triangles[t][k]], m.corner_uvs[3 * t + k]));
        std::sort(got.begin(), got.end());
        EXPECT_EQ(got, expected) << f;
        ASSERT_TRUE(m.has_materials()) << f;
        ASSERT_EQ(m.object_count(), 1u);
        const Material* mat = m.material_of(0);
        ASSERT_NE(mat, nullptr) << f;
        EXPECT_EQ(mat->name, "Texture");
        EXPECT_EQ(mat->base_color, glm::vec4(1.0f)) << f << ": no baseColorFactor, so white";
        const auto [wrap_u, wrap_v] = gltf_wraps(path);
        EXPECT_EQ(mat->wrap_u, wrap_u) << f;
        EXPECT_EQ(mat->wrap_v, wrap_v) << f;
        ASSERT_EQ(mat->texture, 0) << f;
        const Texture& t = m.materials->textures[0];
        EXPECT_EQ(t.width, png.width());
        EXPECT_EQ(t.height, png.height());
        EXPECT_TRUE(t.rgba == png_bytes) << f << ": the texture is not the PNG's pixels";
    }
}

// CesiumMilkTruck (glTF 1): four materials as the file names them, the glass and window trim
// their diffuse colours, the body and the wheels one texture (read once) that is the PNG beside
// the file; each object has the material of its primitive.
TEST(MeshIoData, MilkTruckMaterialsAreTheFilesMaterials) {
    DEPICT_REQUIRE_DATA(path, kModels + "glTF/CesiumMilkTruck/CesiumMilkTruck.gltf");
    const TriangleMesh m = load_mesh(path.string());
    ASSERT_TRUE(m.has_materials());
    std::map<std::string, const Material*> by_name;  // glTF 1 materials go by their ids
    for (const auto& mat : m.materials->materials)
        by_name[mat.name.substr(mat.name.rfind('-') + 1)] = &mat;
    for (const char* n : {"glass", "truck", "wheels", "window_trim"})
        ASSERT_TRUE(by_name.count(n)) << n;
    const glm::vec4 glass(0.0f, 0.0405063f, 0.0212407f, 1.0f);  // "diffuse" in the file
    EXPECT_LT(glm::distance(by_name["glass"]->base_color, glass), 1e-5f);
    EXPECT_LT(
        glm::distance(by_name["window_trim"]->base_color, glm::vec4(0.064f, 0.064f, 0.064f, 1)),
        1e-5f);
    EXPECT_EQ(by_name["glass"]->texture, -1);
    ASSERT_EQ(m.materials->textures.size(), 1u);
    EXPECT_EQ(by_name["truck"]->texture, 0);
    EXPECT_EQ(by_name["wheels"]->texture, 0);
    const image::Image png = image::read_image(path.parent_path() / "CesiumMilkTruck.png");
    EXPECT_EQ(m.materials->textures[0].width, png.width());
    // Three primitives of the truck mesh and the wheels twice: five objects, each with one.
    std::map<std::string, int> objects_with;
    for (std::size_t k = 0; k < m.object_count(); ++k) {
        const Material* mat = m.material_of(k);
        ASSERT_NE(mat, nullptr) << m.object_names[k];
        ++objects_with[mat->name.substr(mat->name.rfind('-') + 1)];
    }
    EXPECT_EQ(objects_with["wheels"], 2);
    EXPECT_EQ(objects_with["glass"], 1);
    EXPECT_EQ(objects_with["truck"], 1);
}

// Collada/lights.dae (Blender, Z up): each light where its node's matrix puts it, read here
// from the XML (the translation column; Z up turned to depict's Y up: (x, z, −y)); the kinds as
// the file's <light> elements say (<point>, <directional>, <spot>; the <ambient> "Hemi" left
// out, the style's ambient term does that), directional and spot ones pointing down their
// node's −z (straight down here: the nodes are not turned).
TEST(MeshIoData, ColladaLightsAreWhereTheirNodesPutThem) {
    DEPICT_REQUIRE_DATA(path, kModels + "Collada/lights.dae");
    const std::string xml = test::read_text(path);
    ASSERT_NE(xml.find("<up_axis>Z_UP</up_axis>"), std::string::npos);
    const TriangleMesh m = load_mesh(path.string());
    std::map<std::string, const FileLight*> by_name;
    for (const auto& l : m.lights) by_name[l.name] = &l;
    int checked = 0;
    for (const char* name : {"Lamp", "Sun", "Spot", "Hemi", "Area"}) {
        const std::size_t def = xml.find(std::string("<light id=\"") + name + "-light\"");
        ASSERT_NE(def, std::string::npos) << name;
        std::string kind;
        for (const char* k : {"point", "directional", "spot", "ambient"}) {
            const std::size_t at = xml.find(std::string("<") + k + ">", def);
            if (at != std::string::npos && (kind.empty() || at < xml.find("<" + kind + ">", def)))
                kind = k;
        }
        if (kind == "ambient") {
            EXPECT_EQ(by_name.count(name), 0u) << name << ": ambient lights are left out";
            continue;
        }
        ASSERT_EQ(by_name.count(name), 1u) << name;
        const FileLight& l = *by_name[name];
        const FileLight::Type want = kind == "point"         ? FileLight::Type::Point
                                     : kind == "directional" ? FileLight::Type::Directional
                                                             : FileLight::Type::Spot;
        EXPECT_EQ(l.type, want) << name;
        const std::size_t node = xml.find(std::string("<node id=\"") + name + "\"");
        const std::size_t mat = xml.find('>', xml.find("<matrix", node)) + 1;
        std::istringstream in(xml.substr(mat, xml.find('<', mat) - mat));
        float a[16];
        for (float& v : a) in >> v;
        const glm::vec3 z_up(a[3], a[7], a[11]);
        const glm::vec3 expected(z_up.x, z_up.z, -z_up.y);
        if (want != FileLight::Type::Directional) {
            EXPECT_LT(glm::distance(l.position, expected), 1e-4f) << name;
        }
        if (want != FileLight::Type::Point) {
            EXPECT_LT(glm::distance(l.direction, glm::vec3(0, -1, 0)), 1e-5f) << name;
        }
        EXPECT_EQ(l.color, glm::vec3(1.0f)) << name;
        ++checked;
    }
    EXPECT_EQ(checked, 4);
    EXPECT_EQ(m.lights.size(), 4u);
}

// A texture the file names but that is not there: the mesh loads, its material keeps its
// colour and has no texture (a warning names the file).
TEST(MeshIoData, AMissingTextureLeavesTheMaterialsColour) {
    DEPICT_REQUIRE_DATA(gltf, kModels + "glTF2/BoxTextured-glTF/BoxTextured.gltf");
    test::TempDir dir;
    std::filesystem::copy(gltf, dir / "BoxTextured.gltf");
    std::filesystem::copy(gltf.parent_path() / "BoxTextured0.bin", dir / "BoxTextured0.bin");
    const TriangleMesh m = load_mesh((dir / "BoxTextured.gltf").string());
    ASSERT_TRUE(m.has_materials());
    EXPECT_EQ(m.material_of(0)->texture, -1);
    EXPECT_TRUE(m.materials->textures.empty());
    EXPECT_EQ(m.corner_uvs.size(), 3 * m.triangle_count());
}

// glTF2/textureTransform/TextureTransformTest.gltf (KHR_texture_transform): every corner of the
// offset, rotated and scaled planes has the coordinate the extension's formula gives, computed
// here from the document: uv' = offset + R(rotation) (scale uv) in glTF's v-down space, uv read
// from the primitive's TEXCOORD_0 accessor in the .bin; the markers without a transform keep
// theirs.
TEST(MeshIoData, GltfTextureTransformsMoveTheCoordinatesAsTheExtensionSays) {
    DEPICT_REQUIRE_DATA(path, kModels + "glTF2/textureTransform/TextureTransformTest.gltf");
    const auto doc = nlohmann::json::parse(test::read_text(path));
    const std::string bin = test::read_text(path.parent_path() / "TextureTransformTest.bin");
    const TriangleMesh m = load_mesh(path.string());
    int checked = 0, moved = 0;
    for (const auto& mesh_doc : doc["meshes"]) {
        const std::string name = mesh_doc["name"];
        const auto& prim = mesh_doc["primitives"][0];
        const auto& mat = doc["materials"][prim["material"].get<int>()];
        const auto& tex = mat["pbrMetallicRoughness"]["baseColorTexture"];
        glm::vec2 offset(0.0f), scale(1.0f);
        float rotation = 0.0f;
        if (tex.contains("extensions")) {
            const auto& k = tex["extensions"]["KHR_texture_transform"];
            if (k.contains("offset")) offset = {k["offset"][0], k["offset"][1]};
            if (k.contains("scale")) scale = {k["scale"][0], k["scale"][1]};
            rotation = k.value("rotation", 0.0f);
        }
        const std::vector<float> uv = gltf_accessor(doc, bin, prim["attributes"]["TEXCOORD_0"]);
        const std::vector<float> index = gltf_accessor(doc, bin, prim["indices"]);
        for (std::size_t o = 0; o < m.object_count(); ++o) {
            if (m.object_names[o].size() < name.size() ||
                m.object_names[o].compare(m.object_names[o].size() - name.size(), name.size(),
                                          name) != 0)
                continue;
            // The plane's corners as a set (assimp orders a primitive's corners its own way):
            // each coordinate the object has is one the formula gives, and the other way round.
            std::vector<glm::vec2> want, got;
            for (const float v : index) {
                const auto k = static_cast<std::size_t>(v);
                const glm::vec2 sc = glm::vec2(uv[2 * k], uv[2 * k + 1]) * scale;
                const glm::vec2 t =
                    offset + glm::vec2(std::cos(rotation) * sc.x + std::sin(rotation) * sc.y,
                                       -std::sin(rotation) * sc.x + std::cos(rotation) * sc.y);
                want.emplace_back(t.x, 1.0f - t.y);  // OpenGL's v up
            }
            for (std::size_t f = 0; f < m.triangles.size(); ++f)
                if (m.vertex_object[m.triangles[f].x] == o)
                    for (std::size_t c = 0; c < 3; ++c) got.push_back(m.corner_uvs[3 * f + c]);
            ASSERT_EQ(got.size(), want.size()) << m.object_names[o];
            auto nearest = [](const glm::vec2& p, const std::vector<glm::vec2>& in) {
                float d = 1e9f;
                for (const auto& q : in) d = std::min(d, glm::distance(p, q));
                return d;
            };
            for (const auto& p : got) EXPECT_LT(nearest(p, want), 1e-5f) << m.object_names[o];
            for (const auto& p : want) EXPECT_LT(nearest(p, got), 1e-5f) << m.object_names[o];
            checked += static_cast<int>(got.size());
            moved += tex.contains("extensions");
        }
    }
    EXPECT_EQ(checked, 12 * 6);  // 12 planes of two triangles
    EXPECT_EQ(moved, 6);
}

// Collada/anims_with_full_rotations_between_keys.DAE (3ds Max, Z up): 64 boxes, each a child of
// the one before, all turning about the same z axis from 1080° to 1440° between two keys (a
// whole turn between them, which assimp splits into quarter-turn keys). Box b turns with its
// b ancestors: at time t the b-th box is its rest place turned b·θ(t) about the up axis, θ read
// here from each box's own keys in the XML, linear in t (slerp about a fixed axis is). Checked
// at several times, for every box.
TEST(MeshIoData, ColladaNestedKeysTurnEachBoxWithItsParents) {
    DEPICT_REQUIRE_DATA(path, kModels + "Collada/anims_with_full_rotations_between_keys.DAE");
    const std::string xml = test::read_text(path);
    ASSERT_NE(xml.find("<up_axis>Z_UP</up_axis>"), std::string::npos);
    auto floats = [&](const std::string& id) {
        const std::size_t at = xml.find('>', xml.find("id=\"" + id + "\"")) + 1;
        std::istringstream in(xml.substr(at, xml.find('<', at) - at));
        std::vector<double> v;
        for (double x; in >> x;) v.push_back(x);
        return v;
    };
    const TriangleMesh m = load_mesh(path.string());
    ASSERT_TRUE(m.nodes);
    ASSERT_EQ(m.nodes->animations.size(), 1u);
    const scene::FileAnimation anim(m.nodes, 0, 24.0);
    const std::vector<Bounds> rest = object_bounds(m);
    int checked = 0;
    for (const double t : {0.0, 1.7, 4.0, 6.0, 9.25, 12.0}) {
        const std::vector<glm::mat4> models = anim.object_models(t);
        ASSERT_EQ(models.size(), m.object_count());
        double turned = 0.0;  // the sum of the ancestors' angles, degrees
        for (int b = 1; b <= 64; ++b) {
            const std::string box = fmt::format("Box{:03d}", b);
            const std::vector<double> times = floats(box + "-rotateZ.ANGLE-input-array"),
                                      angles = floats(box + "-rotateZ.ANGLE-output-array");
            ASSERT_EQ(times.size(), 2u) << box;
            const double s = std::clamp((t - times[0]) / (times[1] - times[0]), 0.0, 1.0);
            turned += angles[0] + s * (angles[1] - angles[0]);
            std::size_t k = m.object_count();
            for (std::size_t o = 0; o < m.object_count(); ++o)
                if (m.object_names[o].rfind(box + "-Pivot", 0) == 0) k = o;
            ASSERT_LT(k, m.object_count()) << box;
            const glm::dvec3 c = rest[k].center();
            const double a = glm::radians(turned);  // about Collada's z: depict's y
            const glm::dvec3 want(std::cos(a) * c.x + std::sin(a) * c.z, c.y,
                                  -std::sin(a) * c.x + std::cos(a) * c.z);
            const glm::vec3 got = glm::vec3(models[k] * glm::vec4(glm::vec3(c), 1.0f));
            EXPECT_LT(glm::distance(glm::dvec3(got), want), 2e-3 * (1.0 + glm::length(c)))
                << box << " at t = " << t;
            ++checked;
        }
    }
    EXPECT_EQ(checked, 6 * 64);
}

}  // namespace
}  // namespace depict::mesh
