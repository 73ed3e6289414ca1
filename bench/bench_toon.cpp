// Frames per second of the toon renderer at 1280×960, headless: a 200K-triangle procedural
// terrain and Wuson.ply (assimp-testmodels). Lambert is the baseline; "draw" ends with glFinish,
// "readback" adds the float RGBA read into an Image. The milk truck (glTF, a 2048² texture)
// with the colour from the style, the materials or both (/0 style, /1 material, /2 tint): the
// cost of the materials beside the plain frame. The file's animation: evaluating the keys of
// Collada/anims_with_full_rotations_between_keys.DAE (64 nested nodes) for a frame, beside the
// toon frame of the posed boxes at 1280×960 (the evaluation, the poses' upload and the draw).
// Skinning a 100K-vertex mesh for a frame, beside the toon frame of the same mesh.
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <memory>

#include "depict/gl/context.h"
#include "depict/mesh/io.h"
#include "depict/mesh/procedural.h"
#include "depict/render/scene_renderer.h"
#include "depict/render/toon/toon_renderer.h"
#include "depict/scene/animation.h"
#include "depict/scene/scene_document.h"

namespace {
using namespace depict;

struct Scene {
    mesh::TriangleMesh mesh;
    std::unique_ptr<gl::MeshBuffer> gpu;
    scene::Camera cam;
};

Scene* scene_for(int which) {
    static std::unique_ptr<Scene> scenes[3];
    if (!scenes[which]) {
        gl::headless_context();
        auto s = std::make_unique<Scene>();
        if (which == 0) {
            s->mesh = mesh::make_terrain(317);  // 2·317² = 200,978 triangles
        } else {
            const char* file =
                which == 1 ? "/usr/share/assimp/models/PLY/Wuson.ply"
                           : "/usr/share/assimp/models/glTF/CesiumMilkTruck/CesiumMilkTruck.gltf";
            if (!std::filesystem::exists(file)) return nullptr;
            s->mesh = mesh::load_mesh(file);
        }
        s->gpu = std::make_unique<gl::MeshBuffer>(s->mesh);
        s->cam = scene::frame_model(s->mesh, 1280.0f / 960.0f);
        scenes[which] = std::move(s);
    }
    return scenes[which].get();
}

void run(benchmark::State& state, int which, const char* shading, bool readback,
         scene::ColorSource color = scene::ColorSource::Style) {
    Scene* s = scene_for(which);
    if (!s) {
        state.SkipWithError("the model is not installed (assimp-testmodels)");
        return;
    }
    scene::Style style = scene::load_style(shading);
    style.color = color;
    render::ToonShading sh = render::toon_shading_from_style(style);
    render::ToonRenderer r;
    r.draw(*s->gpu, s->cam, style, sh, 1280, 960);  // warm up: allocate targets, compile
    glFinish();
    for (auto _ : state) {
        if (readback) {
            image::Image img = r.render(*s->gpu, s->cam, style, sh, 1280, 960);
            benchmark::DoNotOptimize(img.data());
        } else {
            r.draw(*s->gpu, s->cam, style, sh, 1280, 960);
            glFinish();
        }
    }
    state.counters["fps"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["triangles"] = static_cast<double>(s->mesh.triangle_count());
}

void BM_Toon_Terrain200K_Draw(benchmark::State& s) { run(s, 0, "toon", false); }
void BM_Lambert_Terrain200K_Draw(benchmark::State& s) { run(s, 0, "lambert", false); }
void BM_Toon_Terrain200K_Readback(benchmark::State& s) { run(s, 0, "toon", true); }
void BM_Toon_Wuson_Draw(benchmark::State& s) { run(s, 1, "toon", false); }
void BM_Lambert_Wuson_Draw(benchmark::State& s) { run(s, 1, "lambert", false); }
void BM_Toon_Wuson_Readback(benchmark::State& s) { run(s, 1, "toon", true); }
void BM_Toon_MilkTruck_Draw(benchmark::State& s) {
    run(s, 2, "toon", false, static_cast<scene::ColorSource>(s.range(0)));
}

// The nested boxes, their animation and the toon frame posed by it.
struct Animated {
    mesh::TriangleMesh mesh;
    std::unique_ptr<gl::MeshBuffer> gpu;
    std::unique_ptr<scene::FileAnimation> animation;
    scene::Camera cam;
};

Animated* animated() {
    static std::unique_ptr<Animated> a;
    const char* file =
        "/usr/share/assimp/models/Collada/anims_with_full_rotations_between_keys.DAE";
    if (!a && std::filesystem::exists(file)) {
        gl::headless_context();
        a = std::make_unique<Animated>();
        a->mesh = mesh::load_mesh(file);
        a->gpu = std::make_unique<gl::MeshBuffer>(a->mesh);
        a->animation = std::make_unique<scene::FileAnimation>(a->mesh.nodes, 0, 24.0);
        a->cam = scene::frame_model(a->mesh, 1280.0f / 960.0f);
    }
    return a.get();
}

void BM_Animation_NestedBoxes_Eval(benchmark::State& state) {
    Animated* a = animated();
    if (!a) {
        state.SkipWithError("the model is not installed (assimp-testmodels)");
        return;
    }
    int frame = 0;
    for (auto _ : state) {
        auto models = a->animation->object_models(a->animation->time(frame++ % 288));
        benchmark::DoNotOptimize(models.data());
    }
    state.counters["nodes"] = static_cast<double>(a->mesh.nodes->nodes.size());
}

void BM_Toon_NestedBoxes_AnimatedDraw(benchmark::State& state) {
    Animated* a = animated();
    if (!a) {
        state.SkipWithError("the model is not installed (assimp-testmodels)");
        return;
    }
    const bool animate = state.range(0) != 0;
    const scene::Style style = scene::load_style("toon");
    const render::ToonShading sh = render::toon_shading_from_style(style);
    render::ToonRenderer r;
    r.poses().set(a->animation->object_models(0.0));
    r.draw(*a->gpu, a->cam, style, sh, 1280, 960);  // warm up
    glFinish();
    int frame = 0;
    for (auto _ : state) {
        if (animate) r.poses().set(a->animation->object_models(a->animation->time(frame++ % 288)));
        r.draw(*a->gpu, a->cam, style, sh, 1280, 960);
        glFinish();
    }
}

// Skinning: the 200K-triangle terrain (101K vertices) on two bones — the second, at the
// terrain's middle, turning about its axis — each vertex weighted by where it lies across the
// middle. /0 the animation's deformation of a frame (morph-free linear blend skinning of
// positions and normals, each object's fitted similarity and its vertices in that frame), /1
// that and the vertices' upload, /2 and the toon draw, beside BM_Toon_Terrain200K_Draw.
struct Skinned {
    mesh::TriangleMesh mesh;
    std::unique_ptr<gl::MeshBuffer> gpu;
    std::unique_ptr<scene::FileAnimation> animation;
    scene::Camera cam;
};

Skinned* skinned() {
    static std::unique_ptr<Skinned> s;
    if (s) return s.get();
    gl::headless_context();
    s = std::make_unique<Skinned>();
    s->mesh = mesh::make_terrain(317);
    const mesh::Bounds b = s->mesh.bounds();
    const float mid = b.center().x, half = 0.5f * (b.max.x - b.min.x);
    auto graph = std::make_shared<mesh::NodeGraph>();
    mesh::Node root, joint;
    root.name = "root";
    joint.name = "joint";
    joint.parent = 0;
    joint.translation = glm::vec3(mid, 0.0f, 0.0f);
    joint.local = glm::translate(glm::mat4(1.0f), joint.translation);
    graph->nodes = {root, joint};
    graph->object_node = {-1};
    mesh::NodeAnimation turn;
    turn.name = "turn";
    mesh::NodeKeys k;
    k.node = 1;
    k.rotation_times = {0.0, 1.0, 2.0};
    k.rotations = {glm::quat(1, 0, 0, 0), glm::angleAxis(0.6f, glm::vec3(0, 0, 1)),
                   glm::quat(1, 0, 0, 0)};
    turn.duration = 2.0;
    turn.channels = {k};
    graph->animations = {turn};
    s->mesh.nodes = graph;
    auto d = std::make_shared<mesh::Deformation>();
    d->base = s->mesh.positions;
    d->bone_node = {0, 1};
    d->bone_offset = {glm::mat4(1.0f), glm::inverse(joint.local)};
    for (const glm::vec3& p : s->mesh.positions) {
        const float w = glm::clamp(0.5f + (p.x - mid) / half, 0.0f, 1.0f);
        d->joints.emplace_back(0, 1, 0, 0);
        d->weights.emplace_back(1.0f - w, w, 0.0f, 0.0f);
    }
    s->mesh.deformation = d;
    s->gpu = std::make_unique<gl::MeshBuffer>(s->mesh);
    s->animation = std::make_unique<scene::FileAnimation>(
        graph, 0, 24.0, 0.0, std::make_shared<mesh::TriangleMesh>(s->mesh));
    s->cam = scene::frame_model(s->mesh, 1280.0f / 960.0f);
    return s.get();
}

void BM_Skin_Terrain100K(benchmark::State& state) {
    Skinned* s = skinned();
    const int what = static_cast<int>(state.range(0));
    const scene::Style style = scene::load_style("toon");
    const render::ToonShading sh = render::toon_shading_from_style(style);
    render::ToonRenderer r;
    int frame = 1;
    for (auto _ : state) {
        // A new time each frame: nothing cached.
        const auto pose = s->animation->deformed(s->animation->time(frame++ % 48));
        benchmark::DoNotOptimize(pose->local.data());
        if (what >= 1) {
            s->gpu->update_vertices(pose->local, pose->local_normals);
            r.poses().set(pose->fits);
        }
        if (what >= 2) r.draw(*s->gpu, s->cam, style, sh, 1280, 960);
        if (what >= 1) glFinish();
    }
    state.counters["vertices"] = static_cast<double>(s->mesh.vertex_count());
}

// A scene of styles per object (render/scene_renderer.h) on the milk truck at 1280×960, each
// frame read back: 0 the toon style alone, 1 hatching alone, 2 toon for the body and hatching
// for the wheels (both styles drawn, the coverage pass and the composite). The scene's own
// cost is 2 − (0 + 1).
void BM_Scene_MilkTruck_Frame(benchmark::State& state) {
    Scene* s = scene_for(2);
    if (!s) {
        state.SkipWithError("the model is not installed (assimp-testmodels)");
        return;
    }
    const int which = static_cast<int>(state.range(0));
    scene::StyleAssignment a;
    if (which < 2) {
        a = scene::single_style(scene::load_style(which == 0 ? "toon" : "hatching"),
                                s->mesh.object_count());
    } else {
        a.styles = {scene::load_style("toon"), scene::load_style("hatching")};
        a.style_names = {"body", "wheels"};
        a.groups = {{0, 0}, {1, 1}};
        for (std::size_t k = 0; k < s->mesh.object_count(); ++k) {
            const mesh::Material* m = s->mesh.material_of(k);
            a.object_group.push_back(m && m->name == "Effect-wheels" ? 1 : 0);
        }
    }
    scene::Shot shot;
    shot.frames = 1 << 20;
    shot.base = s->cam;
    render::SceneRenderer r(s->mesh, a, 1, 1280, 960, shot);
    r.render_next();  // warm up
    for (auto _ : state) {
        image::Image img = r.render_next();
        benchmark::DoNotOptimize(img.data());
    }
}

BENCHMARK(BM_Animation_NestedBoxes_Eval)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Skin_Terrain100K)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Scene_MilkTruck_Frame)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Toon_NestedBoxes_AnimatedDraw)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Toon_Terrain200K_Draw)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Lambert_Terrain200K_Draw)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Toon_Terrain200K_Readback)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Toon_Wuson_Draw)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Lambert_Wuson_Draw)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Toon_Wuson_Readback)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Toon_MilkTruck_Draw)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
