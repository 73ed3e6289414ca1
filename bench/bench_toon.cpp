// Frames per second of the toon renderer at 1280×960, headless: a 200K-triangle procedural
// terrain and Wuson.ply (assimp-testmodels). Lambert is the baseline; "draw" ends with glFinish,
// "readback" adds the float RGBA read into an Image. The milk truck (glTF, a 2048² texture)
// with the colour from the style, the materials or both (/0 style, /1 material, /2 tint): the
// cost of the materials beside the plain frame.
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <filesystem>
#include <memory>

#include "depict/gl/context.h"
#include "depict/mesh/io.h"
#include "depict/mesh/procedural.h"
#include "depict/render/toon/toon_renderer.h"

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

BENCHMARK(BM_Toon_Terrain200K_Draw)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Lambert_Terrain200K_Draw)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Toon_Terrain200K_Readback)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Toon_Wuson_Draw)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Lambert_Wuson_Draw)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Toon_Wuson_Readback)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Toon_MilkTruck_Draw)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
