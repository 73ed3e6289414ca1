// Dynamic 2D patterns (thesis ch. 4): the least-squares similarity fit. Target: ≤ 0.05 ms for
// 500 samples (the fit is O(n)); beside it the projection of the samples by two cameras.
#include <benchmark/benchmark.h>

#include "depict/core/rng.h"
#include "depict/mesh/procedural.h"
#include "depict/render/patterns/pattern_frame.h"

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
