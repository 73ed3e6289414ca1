// Line extraction per frame at 1280×960 with curvature precomputed (the target: under
// 50 ms for a 200K-triangle model), on a real 221K-triangle scan (opencv-doc rs1_normals.ply),
// the 200K-triangle procedural terrain and a 200K-triangle torus. Beside it: the depth buffer
// alone (the visibility floor), the view-independent preparation (welding, adjacency,
// curvature), and a toon frame of the same mesh on the same GL driver for scale.
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <memory>

#include "bench_data.h"
#include "depict/gl/context.h"
#include "depict/mesh/io.h"
#include "depict/mesh/procedural.h"
#include "depict/render/lines/lines.h"
#include "depict/render/toon/toon_renderer.h"

namespace {
using namespace depict;
constexpr int kW = 1280, kH = 960;

struct Model {
    mesh::TriangleMesh mesh;
    scene::Camera cam;
    std::unique_ptr<render::lines::LineMesh> lines;
};

Model* model(int which) {
    static std::unique_ptr<Model> models[3];
    if (!models[which]) {
        auto m = std::make_unique<Model>();
        if (which == 0) {
            auto p = bench::data_file(
                "deb/usr/share/doc/opencv-doc/examples/surface_matching/data/rs1_normals.ply");
            if (p.empty()) return nullptr;
            m->mesh = mesh::load_mesh(p.string());
        } else if (which == 1) {
            m->mesh = mesh::make_terrain(317);  // 200,978 triangles
        } else {
            m->mesh = mesh::make_torus(1.0f, 0.35f, 448, 224);  // 200,704 triangles
        }
        m->cam = scene::frame_model(m->mesh, float(kW) / float(kH));
        m->lines = std::make_unique<render::lines::LineMesh>(m->mesh, render::lines::LineOptions{});
        models[which] = std::move(m);
    }
    return models[which].get();
}

const char* const kNames[] = {"rs1 scan 221K", "terrain 200K", "torus 200K"};

// The model of the benchmark's argument, labelled; null (the benchmark skipped) when missing.
Model* model_for(benchmark::State& state) {
    Model* m = model(static_cast<int>(state.range(0)));
    if (!m) {
        state.SkipWithError("opencv-doc missing (scripts/test-data.sh)");
        return nullptr;
    }
    state.SetLabel(kNames[state.range(0)]);
    return m;
}

void BM_LinesFrame(benchmark::State& state) {
    Model* m = model_for(state);
    if (!m) return;
    render::lines::LineOptions o;
    render::lines::LineWorkspace ws;
    render::lines::LineStats st;
    for (auto _ : state) {
        drawing::Drawing d = render::lines::extract_lines(*m->lines, m->cam, kW, kH, o, &st, &ws);
        benchmark::DoNotOptimize(d.strokes.data());
    }
    state.counters["triangles"] = static_cast<double>(m->lines->welded().triangle_count());
    state.counters["strokes"] = static_cast<double>(st.strokes);
}

void BM_DepthBufferOnly(benchmark::State& state) {
    Model* m = model_for(state);
    if (!m) return;
    for (auto _ : state) {
        auto depth = render::lines::depth_buffer(m->lines->welded(), m->cam, kW, kH);
        benchmark::DoNotOptimize(depth.data());
    }
}

void BM_LinesPrepare(benchmark::State& state) {
    Model* m = model_for(state);
    if (!m) return;
    for (auto _ : state) {
        render::lines::LineMesh lm(m->mesh, {});
        benchmark::DoNotOptimize(&lm);
    }
}

void BM_ToonFrameSameMesh(benchmark::State& state) {
    Model* m = model_for(state);
    if (!m) return;
    gl::headless_context();
    gl::MeshBuffer gpu(m->mesh);
    scene::Style style = scene::load_style("toon");
    render::ToonShading sh = render::toon_shading_from_style(style);
    render::ToonRenderer r;
    r.draw(gpu, m->cam, style, sh, kW, kH);
    glFinish();
    for (auto _ : state) {
        r.draw(gpu, m->cam, style, sh, kW, kH);
        glFinish();
    }
}

BENCHMARK(BM_LinesFrame)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DepthBufferOnly)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ToonFrameSameMesh)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LinesPrepare)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
