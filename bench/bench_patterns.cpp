// Dynamic 2D patterns (thesis ch. 4): the least-squares similarity fit (target ≤ 0.05 ms for
// 500 samples; the fit is O(n)), an object's whole fit with the projection of its samples, and
// whole frames beside plain toon (target ≤ 1.3×).
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <chrono>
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

// Halftone and hatching frames beside the toon frame within each iteration (a toon frame, then a
// pattern frame with its fit), so the drift of a shared machine falls on both alike: their
// times and the ratio as counters. Arg 1: 0 at the pattern's own scale (one layer drawn), 1 half
// way through a level-of-detail transition (both layers: the worst case).
void BM_FramePatternOverToon(benchmark::State& state) {
    PatternScene* s = pattern_scene();
    if (!s) return state.SkipWithError("Wuson.ply not installed (assimp-testmodels)");
    const scene::Style toon_style = scene::load_style("toon");
    const render::ToonShading sh = render::toon_shading_from_style(toon_style);
    render::ToonRenderer toon;
    const int which = static_cast<int>(state.range(0));
    scene::Style style = scene::load_style(which == 0 ? "halftone" : "hatching");
    if (which == 2) style.doc["pattern"]["paper_contrast"] = 0;  // the lines without the grain
    const render::PatternStyle ps = render::pattern_from_style(style);
    render::PatternRenderer r(ps.kind);
    render::PatternAnimator anim(s->mesh, ps, s->cam, 1280, 960);
    const bool blending = state.range(1) == 1;
    auto frames_now = [&] {
        std::vector<render::PatternFrame> frames = anim.frames();
        if (blending)
            for (auto& f : frames) f.scale = 0.5 * (ps.lod_s0 + ps.lod_s1);
        return frames;
    };
    // Warm: both programs compiled (the one-layer and the transition's) before the timing.
    toon.draw(*s->gpu, s->cam, toon_style, sh, 1280, 960);
    r.draw(*s->gpu, s->cam, style, ps, frames_now(), 1280, 960);
    glFinish();
    scene::Camera a = s->cam, b = s->cam;
    b.eye += glm::vec3(0.01f, 0.0f, 0.0f);
    bool flip = false;
    double toon_s = 0, pattern_s = 0;
    using clock = std::chrono::steady_clock;
    for (auto _ : state) {
        auto t0 = clock::now();
        toon.draw(*s->gpu, flip ? b : a, toon_style, sh, 1280, 960);
        glFinish();
        auto t1 = clock::now();
        anim.advance(flip ? b : a, flip ? a : b);
        flip = !flip;
        r.draw(*s->gpu, flip ? b : a, style, ps, frames_now(), 1280, 960);
        glFinish();
        auto t2 = clock::now();
        toon_s += std::chrono::duration<double>(t1 - t0).count();
        pattern_s += std::chrono::duration<double>(t2 - t1).count();
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["toon_ms"] = 1e3 * toon_s / n;
    state.counters["pattern_ms"] = 1e3 * pattern_s / n;
    state.counters["ratio"] = pattern_s / toon_s;
    state.SetLabel(std::string(which == 0   ? "halftone"
                               : which == 1 ? "hatching"
                                            : "hatching without the paper grain") +
                   (blending ? ", LOD blend" : "") + " over toon");
}
BENCHMARK(BM_FramePatternOverToon)
    ->ArgsProduct({{0, 1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
