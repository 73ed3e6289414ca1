// Painterly rendering (thesis ch. 3): anchor selection on the CPU — the octree cut and the
// run-time subdivision — for a 200K-triangle terrain (target ≤ 2 ms per frame), beside a plain
// walk over every particle (what a flat list of one particle per triangle costs per frame);
// and whole painted frames at 800×600 on llvmpipe (strokes per second), beside a toon frame.
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <memory>

#include "depict/gl/context.h"
#include "depict/mesh/particles.h"
#include "depict/mesh/procedural.h"
#include "depict/render/painterly/painterly.h"
#include "depict/render/toon/toon_renderer.h"

namespace {
using namespace depict;

struct Terrain {
    mesh::TriangleMesh mesh = mesh::make_terrain(317);  // 2·317² = 200 978 triangles
    mesh::ParticleTree tree{mesh, 1};
    scene::Camera cam;
    Terrain() { cam = scene::frame_model(mesh, 1920.0f / 1080.0f, glm::vec3(0, -0.8f, -1)); }
};
Terrain& terrain() {
    static Terrain t;
    return t;
}

// Args: the picture's width (height 9/16 of it) and ε in pixels; k = 1.
void BM_AnchorSelection(benchmark::State& state) {
    Terrain& t = terrain();
    const int w = static_cast<int>(state.range(0)), h = w * 9 / 16;
    const float eps = static_cast<float>(state.range(1));
    const glm::mat4 vp = t.cam.projection(float(w) / h) * t.cam.view();
    std::vector<mesh::Anchor> out;
    mesh::SelectionStats st;
    for (auto _ : state) {
        t.tree.select(vp, w, h, eps, out, &st);
        benchmark::DoNotOptimize(out.data());
    }
    state.counters["anchors"] = static_cast<double>(st.selected);
    state.counters["visited"] = static_cast<double>(st.visited);
    state.counters["triangles"] = static_cast<double>(t.mesh.triangle_count());
}
BENCHMARK(BM_AnchorSelection)
    ->Args({800, 8})
    ->Args({800, 16})
    ->Args({1920, 16})
    ->Args({1920, 32})
    ->Unit(benchmark::kMillisecond);

// The baseline: projecting every triangle's particle once (no hierarchy, no density control).
void BM_AnchorProjectAll(benchmark::State& state) {
    Terrain& t = terrain();
    const int w = 1920, h = 1080;
    const glm::mat4 vp = t.cam.projection(float(w) / h) * t.cam.view();
    std::vector<glm::vec3> centres;
    for (const auto& tri : t.mesh.triangles)
        centres.push_back((t.mesh.positions[tri.x] + t.mesh.positions[tri.y] +
                           t.mesh.positions[tri.z]) / 3.0f);
    std::vector<glm::vec2> out(centres.size());
    for (auto _ : state) {
        for (std::size_t i = 0; i < centres.size(); ++i) {
            const glm::vec4 c = vp * glm::vec4(centres[i], 1.0f);
            out[i] = glm::vec2(c) / c.w;
        }
        benchmark::DoNotOptimize(out.data());
    }
}
BENCHMARK(BM_AnchorProjectAll)->Unit(benchmark::kMillisecond);

// Whole painted frames at 800×600 (G-buffers, blur, marching, aging, drawing, read back),
// a toon frame of the same model beside it. Arg: ε in pixels.
void BM_PainterlyFrame(benchmark::State& state) {
    gl::headless_context();
    const mesh::TriangleMesh m = mesh::make_torus(1.0f, 0.35f, 192, 96);
    const scene::Style style = scene::parse_style(
        R"({"renderer": "painterly", "painterly": {"epsilon": )" +
            std::to_string(state.range(0)) + R"(, "length": 24, "brush": "paint"}})",
        "bench.json");
    render::PainterlyRenderer r(m, render::painterly_from_style(style));
    scene::Camera cam = scene::frame_model(m, 800.0f / 600.0f, glm::vec3(0, -0.6f, -1));
    r.render(cam, style, 800, 600, false);
    std::size_t strokes = 0;
    for (auto _ : state) {
        r.render(cam, style, 800, 600, true);
        strokes += r.stats()[0].drawn;
    }
    state.counters["strokes"] = static_cast<double>(r.stats()[0].drawn);
    state.counters["strokes_per_s"] =
        benchmark::Counter(static_cast<double>(strokes), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PainterlyFrame)->Arg(6)->Arg(12)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PainterlyToonBaseline(benchmark::State& state) {
    gl::headless_context();
    const mesh::TriangleMesh m = mesh::make_torus(1.0f, 0.35f, 192, 96);
    gl::MeshBuffer gpu(m);
    const scene::Style style = scene::load_style("toon");
    render::ToonRenderer r;
    scene::Camera cam = scene::frame_model(m, 800.0f / 600.0f, glm::vec3(0, -0.6f, -1));
    for (auto _ : state)
        benchmark::DoNotOptimize(
            r.render(gpu, cam, style, render::toon_shading_from_style(style), 800, 600).data());
}
BENCHMARK(BM_PainterlyToonBaseline)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
