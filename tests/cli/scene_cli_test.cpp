// `depict render scene.json`: a style per object in one picture, the document's shot as the
// command line's options would give it (and an option given replacing the document's), and
// bad documents: exit 2, the JSON path named, nothing written, the document untouched.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "depict/color/spaces.h"
#include "depict/image/image.h"
#include "depict/image/io.h"
#include "helpers.h"

namespace depict {
namespace {
namespace fs = std::filesystem;
using test::run_cli;

const char* kFlatRed = R"({"renderer": "toon", "toon": {"ramp": ["#ff0000"]}})";
const char* kFlatBlue = R"({"renderer": "toon", "toon": {"ramp": ["#0000ff"]}})";

// The pair (torus left, sphere right) seen from the front: red torus, blue sphere, green ground.
std::string pair_scene(const std::string& extra = "") {
    return std::string(R"({"meshes": "builtin:pair",
        "styles": {"red": )") +
           kFlatRed + R"(, "blue": )" + kFlatBlue + R"(},
        "objects": [{"match": "torus", "style": "red"}, {"match": "sph*", "style": "blue"}],
        "background": "#00ff00", "size": [160, 100], "camera": {"view": [0, 0, -1]})" +
           extra + "}";
}

bool near(const glm::vec4& p, const glm::vec4& q) { return glm::distance(p, q) < 0.02f; }

TEST(SceneCli, EachObjectInItsStyle) {
    test::TempDir dir;
    test::write_text(dir / "scene.json", pair_scene());
    auto r = run_cli(
        {"render", (dir / "scene.json").string(), "-o", (dir / "s.png").string(), "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["styles"], nlohmann::json({"red", "blue"})) << r.out;
    const image::Image img = image::read_image(dir / "s.png");
    ASSERT_EQ(img.width(), 160);
    ASSERT_EQ(img.height(), 100);
    // Along the middle row: red only left of the middle, blue only right, green between.
    int red = 0, blue = 0, green = 0;
    for (int x = 0; x < img.width(); ++x) {
        const glm::vec4 p = img.at(x, 50);
        if (near(p, {1, 0, 0, 1})) {
            ++red;
            EXPECT_LT(x, 80);
        } else if (near(p, {0, 0, 1, 1})) {
            ++blue;
            EXPECT_GT(x, 80);
        } else if (near(p, {0, 1, 0, 1})) {
            ++green;
        }
    }
    EXPECT_GT(red, 10);
    EXPECT_GT(blue, 20);
    EXPECT_GT(green, 20);
    EXPECT_GT(red + blue + green, img.width() - 12);  // only edge pixels mix
}

// A scene of one style is `depict render MESH --style S` with the document's options, byte for
// byte, frames and camera path included; an option given replaces the document's.
TEST(SceneCli, OneStyleIsTheCommandLine) {
    test::TempDir dir;
    test::write_text(dir / "scene.json", R"({"meshes": "builtin:pair", "style": "hatching",
        "size": "120x90", "seed": 4, "frames": 2, "camera": {"view": [0, -0.3, -1], "path": "orbit:30"}})");
    auto a = run_cli({"render", (dir / "scene.json").string(), "-o", (dir / "a.png").string()});
    ASSERT_EQ(a.code, 0) << a.err;
    auto b = run_cli({"render", "builtin:pair", "--style", "hatching", "--size", "120x90", "--seed",
                      "4", "--frames", "2", "--view", "0,-0.3,-1", "--camera-path", "orbit:30",
                      "-o", (dir / "b.png").string()});
    ASSERT_EQ(b.code, 0) << b.err;
    for (const char* f : {"_0000.png", "_0001.png"})
        EXPECT_EQ(test::read_text(dir / (std::string("a") + f)),
                  test::read_text(dir / (std::string("b") + f)))
            << f;
    auto c = run_cli({"render", (dir / "scene.json").string(), "--size", "60x40", "--frames", "1",
                      "-o", (dir / "c.png").string()});
    ASSERT_EQ(c.code, 0) << c.err;
    EXPECT_EQ(image::read_image(dir / "c.png").width(), 60);
}

// depict lines of a scene of two files: its objects' lines in layers named MESH/OBJECT, the
// document's size and camera.
TEST(SceneCli, LinesOfASceneHaveALayerPerObject) {
    test::TempDir dir;
    test::write_text(dir / "scene.json", R"({"meshes": ["builtin:pair",
        {"file": "builtin:sphere", "name": "ball", "translate": [0, 2.6, 0], "scale": 0.8}],
        "size": [200, 150], "camera": {"view": [0, 0, -1]}})");
    auto r = run_cli({"lines", (dir / "scene.json").string(), "-o", (dir / "l.svg").string()});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string svg = test::read_text(dir / "l.svg");
    for (const char* layer : {"pair/torus", "pair/sphere", "ball/sphere"})
        EXPECT_NE(svg.find(layer), std::string::npos) << layer;
    EXPECT_NE(svg.find("width=\"200\""), std::string::npos);
}

// A scene of two stateful styles (a hatched torus tracking its pattern, a painted sphere ageing
// its strokes) in shards: frames 2–3 continued from the state saved after frames 0–1 are the
// bytes of one run; the report has each style's figures; a state of another scene is refused.
TEST(SceneCli, ShardsOfASceneAreOneRunAndReportEachStyle) {
    test::TempDir dir;
    const std::string scene = R"({"meshes": "builtin:pair", "styles": {"ink": "hatching",
        "paint": "painterly"}, "objects": [{"match": "torus", "style": "ink"},
        {"match": "sphere", "style": "paint", "layer": 1}], "size": [96, 64], "frames": 4,
        "camera": {"path": "orbit:40"}})";
    test::write_text(dir / "scene.json", scene);
    const std::string doc = (dir / "scene.json").string();
    auto whole = run_cli({"render", doc, "-o", (dir / "whole.png").string(), "--report",
                          (dir / "report.json").string()});
    ASSERT_EQ(whole.code, 0) << whole.err;
    auto a = run_cli({"render", doc, "--frame-range", "0:1", "--save-state",
                      (dir / "state.bin").string(), "-o", (dir / "part.png").string()});
    ASSERT_EQ(a.code, 0) << a.err;
    auto b = run_cli({"render", doc, "--frame-range", "2:3", "--load-state",
                      (dir / "state.bin").string(), "-o", (dir / "part.png").string(), "--json"});
    ASSERT_EQ(b.code, 0) << b.err;
    EXPECT_EQ(nlohmann::json::parse(b.out)["replayed_frames"], 0) << b.out;
    for (int i = 0; i < 4; ++i) {
        const std::string f = fmt::format("_{:04d}.png", i);
        EXPECT_EQ(test::read_text(dir / ("whole" + f)), test::read_text(dir / ("part" + f))) << f;
    }
    const auto report = nlohmann::json::parse(test::read_text(dir / "report.json"));
    ASSERT_EQ(report["styles"].size(), 2u) << report.dump();
    EXPECT_EQ(report["styles"][0]["name"], "ink");
    EXPECT_EQ(report["styles"][0]["frames"].size(), 3u);  // tracked from frame 1 on
    EXPECT_GT(report["styles"][0]["surface_samples"].get<int>(), 0);
    EXPECT_EQ(report["styles"][1]["name"], "paint");
    EXPECT_EQ(report["styles"][1]["frames"].size(), 4u);
    // The state of this scene into one with other styles: refused, naming them.
    test::write_text(dir / "other.json", R"({"meshes": "builtin:pair", "styles": {"ink": "hatching",
        "wash": "painterly"}, "objects": [{"match": "torus", "style": "ink"},
        {"match": "sphere", "style": "wash"}], "size": [96, 64], "frames": 4,
        "camera": {"path": "orbit:40"}})");
    fs::create_directories(dir / "out");
    auto bad =
        run_cli({"render", (dir / "other.json").string(), "--frame-range", "2:3", "--load-state",
                 (dir / "state.bin").string(), "-o", (dir / "out" / "x.png").string()});
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("saved for a scene of other styles (ink, paint, here ink, wash)"),
              std::string::npos)
        << bad.err;
    EXPECT_EQ(test::count_files(dir / "out"), 0);
}

TEST(SceneCli, ListShowsEachObjectsStyle) {
    test::TempDir dir;
    test::write_text(dir / "scene.json", pair_scene());
    auto r = run_cli({"render", (dir / "scene.json").string(), "--list", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["objects"].size(), 2u);
    EXPECT_EQ(j["objects"][0]["style"], "red");
    EXPECT_EQ(j["objects"][1]["style"], "blue");
}

TEST(SceneCli, BadDocumentsExitWith2AndWriteNothing) {
    test::TempDir dir;
    fs::create_directories(dir / "out");
    struct Case {
        std::string doc;
        std::vector<std::string> extra;
        std::string expect;
    };
    const std::vector<Case> cases = {
        {R"({"meshes": "builtin:pair", "objects": [{"match": "wheel*", "style": "toon"}]})",
         {},
         "objects[0].match: 'wheel*' matches no object"},
        {R"({"meshes": "builtin:pair", "objects": [{"match": "torus", "style": "ink"}]})",
         {},
         "objects[0].style: no style 'ink'"},
        {R"({"meshes": "builtin:pair", "objects": [{"match": "tor[us", "style": "toon"}]})",
         {},
         "objects[0].match: bad glob"},
        {R"({"meshes": ["builtin:pair", "missing.obj"]})", {}, "meshes[1]: no such file"},
        {R"({"meshes": "builtin:pair", "camera": {"fov": 500}})", {}, "camera.fov"},
        {R"({"meshes": "builtin:pair", "styles": {"a": {"renderer": "toon", "toon": {"ramp": 3}}}})",
         {},
         "styles.a: toon.ramp"},
        {R"({"meshes": "builtin:pair", "styel": "toon"})", {}, "styel: unknown key"},
        {"{\"meshes\": \"builtin:pair\",\n\"style\": }", {}, "scene.json:2: malformed JSON"},
        {R"({"meshes": "builtin:pair"})", {"--style", "toon"}, "--style is for a mesh file"},
        {pair_scene(), {"--passes", "all"}, "--passes is for one style"},
    };
    for (const auto& c : cases) {
        test::write_text(dir / "scene.json", c.doc);
        std::vector<std::string> args = {"render", (dir / "scene.json").string(), "-o",
                                         (dir / "out" / "x.png").string()};
        for (const auto& e : c.extra)
            args.push_back(e == "STATE" ? (dir / "out" / "state.bin").string() : e);
        auto r = run_cli(args);
        EXPECT_EQ(r.code, 2) << c.doc << "\n" << r.err;
        EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.doc << "\n" << r.err;
        EXPECT_EQ(test::count_files(dir / "out"), 0) << c.doc;
        EXPECT_EQ(test::read_text(dir / "scene.json"), c.doc);
    }
}

// A real file: CesiumMilkTruck's wheels (the objects of material Effect-wheels) in one flat
// style, the rest in another; where the object pass of a plain render says a wheel shows, the
// scene shows the wheels' colour, and the body's elsewhere.
TEST(SceneCli, TheTrucksWheelsInTheirOwnStyle) {
    DEPICT_REQUIRE_DATA(truck, "usr/share/assimp/models/glTF/CesiumMilkTruck/CesiumMilkTruck.gltf");
    test::TempDir dir;
    auto listed = run_cli({"render", truck.string(), "--list", "--json"});
    ASSERT_EQ(listed.code, 0) << listed.err;
    std::vector<int> wheels;
    const auto objects = nlohmann::json::parse(listed.out)["objects"];
    for (std::size_t k = 0; k < objects.size(); ++k)
        if (objects[k].value("material", "") == "Effect-wheels")
            wheels.push_back(static_cast<int>(k));
    ASSERT_FALSE(wheels.empty()) << listed.out;
    test::write_text(dir / "scene.json", std::string(R"({"meshes": ")") + truck.string() +
                                             R"(", "styles": {"red": )" + kFlatRed +
                                             R"(, "blue": )" + kFlatBlue + R"(}, "style": "blue",
        "objects": [{"material": "Effect-wheel?", "style": "red"}], "size": [240, 160]})");
    auto r = run_cli({"render", (dir / "scene.json").string(), "-o", (dir / "s.png").string()});
    ASSERT_EQ(r.code, 0) << r.err;
    auto ids = run_cli({"render", truck.string(), "--size", "240x160", "--passes", "object", "-o",
                        (dir / "plain.png").string()});
    ASSERT_EQ(ids.code, 0) << ids.err;
    const image::Image img = image::read_image(dir / "s.png");
    const image::Image obj = image::read_image(dir / "plain.object.png");
    // The pass's 16-bit code values are id + 1 (read_image decodes as sRGB: encoded back here).
    auto id_at = [&](int x, int y) {
        return static_cast<int>(std::lround(color::linear_to_srgb(obj.at(x, y).r) * 65535.0)) - 1;
    };
    int wheel_px = 0, body_px = 0;
    for (int y = 1; y + 1 < img.height(); ++y)
        for (int x = 1; x + 1 < img.width(); ++x) {
            const int id = id_at(x, y);
            bool inside = id >= 0;
            for (int d = 0; d < 9 && inside; ++d)
                inside = id_at(x + d % 3 - 1, y + d / 3 - 1) == id;
            if (!inside) continue;
            const bool wheel = std::find(wheels.begin(), wheels.end(), id) != wheels.end();
            const glm::vec4 want = wheel ? glm::vec4(1, 0, 0, 1) : glm::vec4(0, 0, 1, 1);
            EXPECT_TRUE(near(img.at(x, y), want)) << x << "," << y << " object " << id;
            (wheel ? wheel_px : body_px) += 1;
            if (::testing::Test::HasFailure()) return;
        }
    EXPECT_GT(wheel_px, 100);
    EXPECT_GT(body_px, 1000);
}

}  // namespace
}  // namespace depict
