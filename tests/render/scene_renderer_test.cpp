// A style per object (render/scene_renderer.h): each object shows its own style wherever it is
// the visible surface (as the independent object-id pass says, hidden parts included), the
// background stays the background, coverage sums to at most one, and one style is exactly
// that style's sequence.
#include "depict/render/scene_renderer.h"

#include <gtest/gtest.h>

#include "depict/gl/context.h"
#include "depict/mesh/procedural.h"
#include "depict/render/passes.h"
#include "depict/render/style_renderer.h"
#include "helpers.h"

namespace depict::render {
namespace {

constexpr int kW = 200, kH = 120;

scene::Style flat(const char* hex) {
    return scene::parse_style(
        std::string(R"({"renderer": "toon", "samples": 4, "toon": {"ramp": [")") + hex + "\"]}}",
        "flat.json");
}

// Where each object is, from the data pass (id + 1, 0 the background), drawn by one style.
image::Image object_ids(const mesh::TriangleMesh& m, const scene::Shot& shot) {
    StyleRenderer r(m, scene::load_style("toon"), 1, kW, kH);
    FramePasses p;
    r.frame(shot.camera(0), shot.models(0), scene::load_style("toon"), &p);
    return p.find("object")->image;
}

// Whether every pixel within `d` of (x, y) has the id of (x, y).
bool interior(const image::Image& ids, int x, int y, int d) {
    for (int dy = -d; dy <= d; ++dy)
        for (int dx = -d; dx <= d; ++dx) {
            const int u = x + dx, v = y + dy;
            if (u < 0 || v < 0 || u >= ids.width() || v >= ids.height()) return false;
            if (ids.at(u, v).r != ids.at(x, y).r) return false;
        }
    return true;
}

// builtin:pair (a torus, object 0, and a sphere, object 1): the torus red, the sphere blue, on
// a green background. Seen from the front they stand apart; seen along x the torus hides part
// of the sphere, so only the id pass (not the objects' outlines) can say where each shows.
TEST(SceneRenderer, EachObjectInItsStyleWhereItIsSeen) {
    gl::headless_context();
    const mesh::TriangleMesh m = mesh::make_pair();
    const scene::Shot shot = test::shot_along(m, "", 1, kW, kH);
    scene::Shot side = shot;
    side.base =
        scene::frame_model(m, static_cast<float>(kW) / kH, glm::vec3(1.0f, -0.2f, -0.3f), 35.0f);
    for (const scene::Shot* s : std::vector<const scene::Shot*>{&shot, &side}) {
        scene::StyleAssignment a;
        a.styles = {flat("#ff0000"), flat("#0000ff")};
        for (auto& st : a.styles) st.background = glm::vec4(0, 1, 0, 1);
        a.style_names = {"red", "blue"};
        a.groups = {{0, 0}, {1, 0}};
        a.object_group = {0, 1};
        SceneRenderer r(m, a, 1, kW, kH, *s);
        ASSERT_TRUE(r.composited());
        const image::Image img = r.render_next();
        const image::Image ids = object_ids(m, *s);
        int counted[3] = {0, 0, 0};
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                float sum = 0.0f;
                for (const auto& c : r.coverage()) sum += c[static_cast<std::size_t>(y) * kW + x];
                ASSERT_LE(sum, 1.0f + 1e-3f);
                if (!interior(ids, x, y, 2)) continue;  // edges mix by coverage
                const int id = static_cast<int>(ids.at(x, y).r);
                const glm::vec4 want = id == 1   ? glm::vec4(1, 0, 0, 1)
                                       : id == 2 ? glm::vec4(0, 0, 1, 1)
                                                 : glm::vec4(0, 1, 0, 1);
                const glm::vec4 got = img.at(x, y);
                EXPECT_NEAR(glm::distance(got, want), 0.0f, 1e-3f)
                    << (s == &shot ? "front" : "side") << " at " << x << "," << y << " id " << id;
                ++counted[id];
                if (::testing::Test::HasFailure()) return;
            }
        EXPECT_GT(counted[1], 300);
        EXPECT_GT(counted[2], 300);
        EXPECT_GT(counted[0], 3000);
    }
}

// Coverage is the objects' antialiased area: it sums (over groups) to the fraction of the
// picture the one-sample id pass calls covered, within the edges' share.
TEST(SceneRenderer, CoverageIsTheObjectsArea) {
    gl::headless_context();
    const mesh::TriangleMesh m = mesh::make_pair();
    const scene::Shot shot = test::shot_along(m, "", 1, kW, kH);
    scene::StyleAssignment a;
    a.styles = {flat("#ff0000"), flat("#0000ff")};
    a.style_names = {"red", "blue"};
    a.groups = {{0, 0}, {1, 0}};
    a.object_group = {0, 1};
    SceneRenderer r(m, a, 1, kW, kH, shot);
    r.render_next();
    const image::Image ids = object_ids(m, shot);
    for (int g = 0; g < 2; ++g) {
        double cov = 0.0, id_area = 0.0;
        for (std::size_t i = 0; i < ids.pixel_count(); ++i) {
            cov += r.coverage()[static_cast<std::size_t>(g)][i];
            id_area += ids.data()[i].r == static_cast<float>(g + 1) ? 1.0 : 0.0;
        }
        EXPECT_GT(id_area, 500.0);
        EXPECT_NEAR(cov, id_area, 0.02 * id_area) << "group " << g;
    }
}

// One style for every object is that style's sequence, byte for byte.
TEST(SceneRenderer, OneStyleIsItsSequence) {
    gl::headless_context();
    const mesh::TriangleMesh m = mesh::make_pair();
    const scene::Shot shot = test::shot_along(m, "orbit:40", 3, kW, kH);
    const scene::Style style = scene::load_style("hatching");
    SceneRenderer scene(m, scene::single_style(style, m.object_count()), 5, kW, kH, shot);
    EXPECT_FALSE(scene.composited());
    SequenceRenderer alone(m, style, 5, kW, kH, shot);
    for (int i = 0; i < 3; ++i) {
        const image::Image a = scene.render_next(), b = alone.render_next();
        ASSERT_EQ(a.pixel_count(), b.pixel_count());
        EXPECT_TRUE(std::equal(a.data(), a.data() + a.pixel_count(), b.data())) << "frame " << i;
    }
}

// Two styles over frames: the same bytes twice (deterministic), and each style's own sequence
// follows the shot (a pattern style tracks, a painterly one ages its strokes).
TEST(SceneRenderer, FramesAreDeterministic) {
    gl::headless_context();
    const mesh::TriangleMesh m = mesh::make_pair();
    const scene::Shot shot = test::shot_along(m, "orbit:30", 3, 120, 80);
    scene::StyleAssignment a;
    a.styles = {scene::load_style("hatching"), scene::load_style("painterly")};
    a.style_names = {"ink", "paint"};
    a.groups = {{0, 0}, {1, 1}};
    a.object_group = {0, 1};
    std::vector<image::Image> first;
    for (int run = 0; run < 2; ++run) {
        SceneRenderer r(m, a, 3, 120, 80, shot);
        for (int i = 0; i < 3; ++i) {
            const image::Image img = r.render_next();
            if (run == 0) {
                first.push_back(img);
            } else {
                EXPECT_TRUE(std::equal(img.data(), img.data() + img.pixel_count(),
                                       first[static_cast<std::size_t>(i)].data()))
                    << "frame " << i;
            }
        }
        EXPECT_TRUE(r.sequence(0).stats().tracked);
        EXPECT_FALSE(r.sequence(1).stats().painterly.empty());
    }
}

}  // namespace
}  // namespace depict::render
