// Dynamic 2D patterns (thesis ch. 4): the least-squares similarity fit (target ≤ 0.05 ms for
// 500 samples; the fit is O(n)), an object's whole fit with the projection of its samples, and
// whole frames beside plain toon (target ≤ 1.3×).
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <filesystem>
#include <memory>

#include "depict/core/rng.h"
#include "depict/gl/context.h"
#include "depict/mesh/io.h"
#include "depict/mesh/procedural.h"
#include "depict/render/patterns/pattern_frame.h"
#include "depict/render/patterns/pattern_renderer.h"

namespace {
using namespace depict;

void BM_FitSimilarity(benchmark::State& state) {
    Rng rng(1);
    std::vector<glm::dvec2> p, c;
    for (int i = 0; i < state.range(0); ++i) {
        const glm::dvec2 q(rng.uniform(0, 640), rng.uniform(0, 480));
        p.push_back(q);
        c.push_back(glm::dvec2(1.01 * q.x - 0.02 * q.y + 3, 0.02 * q.x + 1.01 * q.y - 2));
    }
    for (auto _ : state) benchmark::DoNotOptimize(render::fit_similarity(p, c).z);
}
BENCHMARK(BM_FitSimilarity)->Arg(500)->Unit(benchmark::kMicrosecond);

void BM_ObjectSimilarity(benchmark::State& state) {
    const mesh::TriangleMesh m = mesh::make_sphere(1.0f, 24, 48);
    Rng rng(2);
    const auto s = render::stratified_samples(m, render::sample_cell_for(m, 500), rng);
    scene::Camera a, b;
    a.eye = {0, 0, 3};
    b.eye = {0.2f, 0.05f, 2.95f};
    int used = 0;
    for (auto _ : state)
        benchmark::DoNotOptimize(render::object_similarity(s, 0, a, b, 640, 480, &used).z);
    state.counters["samples"] = static_cast<double>(s.size());
    state.counters["used"] = used;
}
BENCHMARK(BM_ObjectSimilarity)->Unit(benchmark::kMicrosecond);

}  // namespace

// Whole frames at 1280×960 on Wuson (assimp-testmodels), draw only (glFinish): plain toon beside
// halftone and hatching, each with the per-frame fit of its pattern frame. Target: a pattern
// frame ≤ 1.3× the toon frame.
namespace {

struct PatternScene {
    mesh::TriangleMesh mesh;
    std::unique_ptr<gl::MeshBuffer> gpu;
    scene::Camera cam;
};

PatternScene* pattern_scene() {
    static std::unique_ptr<PatternScene> s;
    if (!s) {
        const char* wuson = "/usr/share/assimp/models/PLY/Wuson.ply";
        if (!std::filesystem::exists(wuson)) return nullptr;
        gl::headless_context();
        s = std::make_unique<PatternScene>();
        s->mesh = mesh::load_mesh(wuson);
        s->gpu = std::make_unique<gl::MeshBuffer>(s->mesh);
        s->cam = scene::frame_model(s->mesh, 1280.0f / 960.0f);
    }
    return s.get();
}

void BM_FrameToon(benchmark::State& state) {
    PatternScene* s = pattern_scene();
    if (!s) return state.SkipWithError("Wuson.ply not installed (assimp-testmodels)");
    const scene::Style style = scene::load_style("toon");
    const render::ToonShading sh = render::toon_shading_from_style(style);
    render::ToonRenderer r;
    r.draw(*s->gpu, s->cam, style, sh, 1280, 960);
    glFinish();
    for (auto _ : state) {
        r.draw(*s->gpu, s->cam, style, sh, 1280, 960);
        glFinish();
    }
}
BENCHMARK(BM_FrameToon)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FramePattern(benchmark::State& state) {
    PatternScene* s = pattern_scene();
    if (!s) return state.SkipWithError("Wuson.ply not installed (assimp-testmodels)");
    const scene::Style style = scene::load_style(state.range(0) == 0 ? "halftone" : "hatching");
    const render::PatternStyle ps = render::pattern_from_style(style);
    render::PatternRenderer r(ps.kind);
    render::PatternAnimator anim(s->mesh, ps, s->cam, 1280, 960);
    r.draw(*s->gpu, s->cam, style, ps, anim.frames(), 1280, 960);
    glFinish();
    scene::Camera a = s->cam, b = s->cam;
    b.eye += glm::vec3(0.01f, 0.0f, 0.0f);
    bool flip = false;
    for (auto _ : state) {
        anim.advance(flip ? b : a, flip ? a : b);  // the per-frame fit, both ways
        flip = !flip;
        r.draw(*s->gpu, flip ? b : a, style, ps, anim.frames(), 1280, 960);
        glFinish();
    }
    state.SetLabel(state.range(0) == 0 ? "halftone" : "hatching");
}
BENCHMARK(BM_FramePattern)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
