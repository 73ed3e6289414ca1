// Scene documents (scene/scene_document.h): globs, the document's keys and their errors (each
// naming the JSON path), the meshes placed and joined, and which style each object gets.
#include "depict/scene/scene_document.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "depict/core/error.h"
#include "depict/mesh/procedural.h"
#include "depict/render/scene_renderer.h"
#include "helpers.h"

namespace depict::scene {
namespace {

// The error of parsing `text` (or "" when it parses).
std::string error_of(const std::string& text) {
    try {
        parse_scene_document(text, "scene.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(Glob, MatchesAsTheShellDoes) {
    EXPECT_TRUE(glob_match("Wheels", "Wheels"));
    EXPECT_FALSE(glob_match("Wheels", "Wheels2"));
    EXPECT_TRUE(glob_match("Wheel*", "Wheels"));
    EXPECT_TRUE(glob_match("Wheel*", "Wheel"));
    EXPECT_TRUE(glob_match("*", ""));
    EXPECT_TRUE(glob_match("*_Truck*", "Cesium_Milk_Truck_0"));
    EXPECT_FALSE(glob_match("*_Truck", "Cesium_Milk_Truck_0"));
    EXPECT_TRUE(glob_match("a*b*c", "aXXbYYbZc"));  // backtracking past the first b
    EXPECT_FALSE(glob_match("a*b*c", "aXXbYYbZ"));
    EXPECT_TRUE(glob_match("box?", "box7"));
    EXPECT_FALSE(glob_match("box?", "box"));
    EXPECT_TRUE(glob_match("box[0-3]", "box2"));
    EXPECT_FALSE(glob_match("box[0-3]", "box5"));
    EXPECT_TRUE(glob_match("box[!0-3]", "box5"));
    EXPECT_FALSE(glob_match("box[!0-3]", "box1"));
    EXPECT_TRUE(glob_match("[]x]", "]"));  // a leading ']' is in the set
    EXPECT_TRUE(glob_match("a\\*", "a*"));
    EXPECT_FALSE(glob_match("a\\*", "ab"));
    EXPECT_TRUE(glob_match("truck/*", "truck/Wheels"));
}

TEST(Glob, MalformedGlobsAreErrors) {
    EXPECT_THROW(check_glob(""), InputError);
    EXPECT_THROW(check_glob("box[0-3"), InputError);
    EXPECT_THROW(check_glob("ends\\"), InputError);
    EXPECT_NO_THROW(check_glob("box[0-3]*"));
}

TEST(SceneDocument, ReadsEveryKey) {
    test::TempDir dir;
    test::write_text(dir / "ink.json", R"({"renderer": "hatching"})");
    const std::string text = R"({
      "meshes": ["builtin:pair", {"file": "builtin:sphere", "name": "ball",
                 "translate": [0, 3, 0], "scale": 0.5, "rotate": [0, 90, 0]}],
      "styles": {"zeta": "toon", "ink": "ink.json",
                 "flat": {"renderer": "toon", "toon": {"ramp": ["#ff0000"]}}},
      "style": "flat",
      "objects": [{"match": "torus", "style": "ink", "layer": 2},
                  {"match": ["sph*", "ball/*"], "style": "zeta"}],
      "background": "#000000", "size": "320x240", "seed": 7,
      "camera": {"view": [0, 0, -1], "fov": 30, "path": "orbit:90"},
      "lights": "file", "frames": 12, "fps": 12, "animation": 0, "animation_start": 0.25,
      "frame_range": "2:5",
      "object_motion": "0:spin:90", "halo_px": 5})";
    const SceneDocument d = parse_scene_document(text, (dir / "scene.json").string());
    ASSERT_EQ(d.meshes.size(), 2u);
    EXPECT_EQ(d.meshes[0].name, "pair");
    EXPECT_EQ(d.meshes[1].name, "ball");
    // translate · rotate · scale: (1, 0, 0) scaled to (0.5, 0, 0), turned 90° about y to
    // (0, 0, -0.5), moved up 3.
    const glm::vec4 p = d.meshes[1].transform * glm::vec4(1, 0, 0, 1);
    EXPECT_NEAR(p.x, 0.0f, 1e-6f);
    EXPECT_NEAR(p.y, 3.0f, 1e-6f);
    EXPECT_NEAR(p.z, -0.5f, 1e-6f);
    // In the document's order, not sorted.
    ASSERT_EQ(d.styles.size(), 3u);
    EXPECT_EQ(d.styles[0].name, "zeta");
    EXPECT_EQ(d.styles[1].name, "ink");
    EXPECT_EQ(d.styles[1].style.shading, "hatching");
    EXPECT_EQ(d.styles[2].name, "flat");
    EXPECT_EQ(d.default_style, 2u);
    ASSERT_EQ(d.objects.size(), 2u);
    EXPECT_EQ(d.objects[0].style, 1u);
    EXPECT_EQ(d.objects[0].layer, 2);
    EXPECT_EQ(d.objects[1].patterns.size(), 2u);
    EXPECT_EQ(*d.background, glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(*d.size, std::make_pair(320, 240));
    EXPECT_EQ(*d.seed, 7u);
    EXPECT_EQ(*d.view, glm::vec3(0, 0, -1));
    EXPECT_EQ(*d.fov, 30.0f);
    EXPECT_EQ(d.path, "orbit:90");
    EXPECT_EQ(d.lights, "file");
    EXPECT_EQ(*d.frames, 12);
    EXPECT_EQ(d.animation, "0");
    EXPECT_EQ(*d.animation_start, 0.25);
    EXPECT_EQ(d.frame_range, "2:5");
    EXPECT_EQ(*d.halo_px, 5);
}

TEST(SceneDocument, ErrorsNameTheJsonPath) {
    const std::string meshes = R"("meshes": "builtin:pair")";
    struct Case {
        std::string text, expect;
    };
    const std::vector<Case> cases = {
        {"[1, 2]", "a scene document must be a JSON object"},
        {"{\"meshes\": \"builtin:pair\",\n \"styles\": {", "scene.json:2: malformed JSON"},
        {R"({"styles": {"a": "toon"}})", "meshes: required"},
        {R"({"meshes": []})", "meshes: must name at least one"},
        {"{" + meshes + R"(, "colour": "#fff"})", "colour: unknown key"},
        {"{" + meshes + R"(, "styles": {"a": "no-such-style"}})", "styles.a: "},
        {"{" + meshes + R"(, "styles": {"a": {"renderer": "toonish"}}})", "styles.a: renderer"},
        {"{" + meshes + R"(, "objects": [{"match": "torus", "style": "inky"}]})",
         "objects[0].style: no style 'inky'"},
        {"{" + meshes +
             R"(, "styles": {"a": "toon"}, "objects": [{"match": "tor[us", "style": "a"}]})",
         "objects[0].match: bad glob 'tor[us'"},
        {"{" + meshes +
             R"(, "styles": {"a": "toon"}, "objects": [{"match": ["torus", ""], "style": "a"}]})",
         "objects[0].match[1]: must be a non-empty string"},
        {"{" + meshes + R"(, "objects": [{"style": "toon"}]})", "objects[0]: needs \"match\""},
        {"{" + meshes + R"(, "objects": [{"match": "torus", "style": "toon", "layer": 1.5}]})",
         "objects[0].layer: must be a whole number"},
        {"{" + meshes + R"(, "objects": [{"match": "torus", "style": "toon", "colour": 1}]})",
         "objects[0].colour: unknown key"},
        {"{" + meshes + R"(, "size": "320by240"})", "size: must be"},
        {"{" + meshes + R"(, "size": [0, 240]})", "size[0]: must be in [1, 16384]"},
        {"{" + meshes + R"(, "camera": {"fov": 200}})", "camera.fov: must be in"},
        {"{" + meshes + R"(, "camera": {"file": "Cam", "view": [0, 0, 1]}})", "camera.file:"},
        {"{" + meshes + R"(, "camera": {"path": "spin:9"}})", "camera.path:"},
        {"{" + meshes + R"(, "camera": {"view": [0, 0, 0]}})", "camera.view: must not be zero"},
        {"{" + meshes + R"(, "lights": "sun"})", "lights: must be \"style\""},
        {"{" + meshes + R"(, "frames": 0})", "frames: must be in [1, 100000]"},
        {"{" + meshes + R"(, "fps": 0})", "fps: must be in (0, 1000]"},
        {"{" + meshes + R"(, "animation_start": -1})", "animation_start: must be in [0, 1e+06]"},
        {"{" + meshes + R"(, "object_motion": "0:wobble:3"})", "object_motion:"},
        {"{" + meshes + R"(, "background": "grey"})", "background: not a colour"},
        {R"({"meshes": ["a.obj", "sub/a.ply"]})", "meshes[1]: two meshes are named 'a'"},
        {R"({"meshes": [{"file": "a.obj", "name": "x/y"}]})", "meshes[0].name:"},
        {R"({"meshes": [{"name": "x"}]})", "meshes[0]: a mesh entry needs \"file\""},
    };
    for (const auto& c : cases) {
        const std::string e = error_of(c.text);
        EXPECT_NE(e.find(c.expect), std::string::npos) << c.text << "\n  gave: " << e;
        EXPECT_EQ(e.rfind("scene.json", 0), 0u) << e;  // the file first
    }
}

TEST(SceneDocument, AMissingMeshFileNamesTheEntry) {
    test::TempDir dir;
    const SceneDocument d = parse_scene_document(R"({"meshes": ["builtin:pair", "gone.obj"]})",
                                                 (dir / "scene.json").string());
    try {
        load_scene_mesh(d, {});
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("meshes[1]: no such file"), std::string::npos)
            << e.what();
    }
}

// Two meshes: the second placed by its transform, its objects after the first's, each named
// MESH/OBJECT.
TEST(SceneDocument, MeshesArePlacedAndJoined) {
    const SceneDocument d = parse_scene_document(
        R"({"meshes": ["builtin:pair", {"file": "builtin:sphere", "name": "ball",
            "translate": [0, 5, 0], "scale": 2}]})",
        "scene.json");
    const mesh::TriangleMesh m = load_scene_mesh(d, {});
    const mesh::TriangleMesh pair = mesh::make_pair(), sphere = mesh::make_sphere();
    ASSERT_EQ(m.object_count(), 3u);
    EXPECT_EQ(m.object_names[0], "pair/torus");
    EXPECT_EQ(m.object_names[1], "pair/sphere");
    EXPECT_EQ(m.object_names[2], "ball/sphere");
    ASSERT_EQ(m.vertex_count(), pair.vertex_count() + sphere.vertex_count());
    for (std::size_t i = 0; i < sphere.vertex_count(); i += 97) {
        const glm::vec3 want = 2.0f * sphere.positions[i] + glm::vec3(0, 5, 0);
        const glm::vec3 got = m.positions[pair.vertex_count() + i];
        EXPECT_NEAR(glm::distance(want, got), 0.0f, 1e-5f);
        EXPECT_EQ(m.vertex_object[pair.vertex_count() + i], 2u);
        // A uniform scale keeps the normals.
        EXPECT_NEAR(glm::distance(m.normals[pair.vertex_count() + i], sphere.normals[i]), 0.0f,
                    1e-5f);
    }
}

TEST(SceneDocument, EachObjectGetsItsStyleAndLayer) {
    const SceneDocument d = parse_scene_document(
        R"({"meshes": ["builtin:pair", {"file": "builtin:sphere", "name": "ball"}],
            "styles": {"ink": "hatching", "warm": "warm"},
            "objects": [{"match": "*", "style": "warm"},
                        {"match": "torus", "style": "ink", "layer": 1},
                        {"match": "ball/*", "style": "ink", "layer": 1}]})",
        "scene.json");
    const mesh::TriangleMesh m = load_scene_mesh(d, {});
    const StyleAssignment a = assign_styles(d, m);
    // The default toon is added but no object uses it; the later entries win.
    ASSERT_EQ(a.styles.size(), 2u);
    EXPECT_EQ(a.style_names[0], "ink");
    EXPECT_EQ(a.style_names[1], "warm");
    ASSERT_EQ(a.groups.size(), 2u);
    ASSERT_EQ(a.object_group.size(), 3u);
    const auto& torus = a.groups[a.object_group[0]];
    const auto& sphere = a.groups[a.object_group[1]];
    EXPECT_EQ(a.style_names[torus.style], "ink");
    EXPECT_EQ(torus.layer, 1);
    EXPECT_EQ(a.style_names[sphere.style], "warm");
    EXPECT_EQ(sphere.layer, 0);
    EXPECT_EQ(a.object_group[2], a.object_group[0]);

    // Objects no entry matches take the default style ("toon" when none is given).
    const SceneDocument only_torus = parse_scene_document(
        R"({"meshes": "builtin:pair", "styles": {"ink": "hatching"},
            "objects": [{"match": "torus", "style": "ink"}]})",
        "scene.json");
    const StyleAssignment b = assign_styles(only_torus, mesh::make_pair());
    ASSERT_EQ(b.styles.size(), 2u);
    EXPECT_EQ(b.styles[b.groups[b.object_group[0]].style].shading, "hatching");
    EXPECT_EQ(b.style_names[b.groups[b.object_group[1]].style], "toon");
}

TEST(SceneDocument, AGlobMatchingNoObjectListsThem) {
    const SceneDocument d = parse_scene_document(
        R"({"meshes": "builtin:pair", "styles": {"ink": "hatching"},
            "objects": [{"match": ["torus", "cub*"], "style": "ink"}]})",
        "scene.json");
    try {
        assign_styles(d, mesh::make_pair());
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("objects[0].match[1]: 'cub*' matches no object"), std::string::npos)
            << what;
        EXPECT_NE(what.find("torus, sphere"), std::string::npos) << what;
    }
}

// docs/scene.schema.json describes exactly the keys the reader takes, at each level.
TEST(SceneDocument, TheSchemaListsTheKeysTheReaderTakes) {
    const auto schema = nlohmann::json::parse(
        test::read_text(std::filesystem::path(DEPICT_SOURCE_DIR) / "docs/scene.schema.json"));
    auto keys = [](const nlohmann::json& props) {
        std::vector<std::string> k;
        for (const auto& [key, v] : props.items()) k.push_back(key);
        std::sort(k.begin(), k.end());
        return k;
    };
    auto sorted = [](std::vector<std::string> v) {
        std::sort(v.begin(), v.end());
        return v;
    };
    EXPECT_EQ(keys(schema["properties"]), sorted(scene_document_keys("")));
    EXPECT_EQ(keys(schema["$defs"]["mesh"]["oneOf"][1]["properties"]),
              sorted(scene_document_keys("meshes[]")));
    EXPECT_EQ(keys(schema["properties"]["objects"]["items"]["properties"]),
              sorted(scene_document_keys("objects[]")));
    EXPECT_EQ(keys(schema["properties"]["camera"]["properties"]),
              sorted(scene_document_keys("camera")));
    EXPECT_EQ(schema["required"], nlohmann::json({"meshes"}));
}

// The composite of two styles' pictures: covered pixels mix the styles by coverage; an
// uncovered pixel takes the style of the highest layer within the halo, else the nearest.
TEST(SceneComposite, CoverageWeightsAndTheHalo) {
    StyleAssignment a;
    a.styles.resize(2);
    a.style_names = {"red", "blue"};
    a.groups = {{0, 0}, {1, 1}};
    const int w = 20, h = 1;
    const image::Image red(w, h, glm::vec4(1, 0, 0, 1)), blue(w, h, glm::vec4(0, 0, 1, 1));
    std::vector<std::vector<float>> cov(2, std::vector<float>(w, 0.0f));
    cov[0][2] = 1.0f;   // red covers x = 2
    cov[0][9] = 0.25f;  // x = 9: a quarter red, three quarters blue
    cov[1][9] = 0.75f;
    cov[1][16] = 1.0f;  // blue covers x = 16
    const image::Image out = render::composite_styles({red, blue}, cov, a, 3);
    auto at = [&](int x) { return out.at(x, 0); };
    EXPECT_EQ(at(2), glm::vec4(1, 0, 0, 1));
    EXPECT_NEAR(at(9).r, 0.25f, 1e-6f);
    EXPECT_NEAR(at(9).b, 0.75f, 1e-6f);
    // x = 6: 3 from blue's x = 9 (layer 1) and 3 from red's x = 9: blue, the higher layer.
    EXPECT_EQ(at(6), glm::vec4(0, 0, 1, 1));
    // x = 4: red at 2 from x = 2, blue at 5 past the halo: red.
    EXPECT_EQ(at(4), glm::vec4(1, 0, 0, 1));
    // x = 0: red within 2; x = 19: blue within 3; nothing near x = 13 but blue (3 from 16).
    EXPECT_EQ(at(0), glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(at(19), glm::vec4(0, 0, 1, 1));
    EXPECT_EQ(at(13), glm::vec4(0, 0, 1, 1));
    // Beyond every halo: the lowest layer's picture.
    std::vector<std::vector<float>> far(2, std::vector<float>(w, 0.0f));
    far[1][19] = 1.0f;
    EXPECT_EQ(render::composite_styles({red, blue}, far, a, 3).at(5, 0), glm::vec4(1, 0, 0, 1));
}

}  // namespace
}  // namespace depict::scene
