// Stroke-pattern synthesis (thesis ch. 8). Targets: 2D synthesis of 1 000 elements with 3 rings
// ≤ 200 ms, 10 000 ≤ 3 s, 1D in a few milliseconds. The thesis took about 1 s (1D) and 5–10 s
// (2D). Reference: 64 hatches on a jittered hexagonal lattice (2D), 30 hatches turning along a
// line (1D); the target is a square (2D) or a straight path (1D) sized for N elements.
#include <benchmark/benchmark.h>

#include <cmath>

#include "depict/color/spaces.h"
#include "depict/core/rng.h"
#include "depict/synth/synthesis.h"

namespace {
using namespace depict;

drawing::Stroke hatch(glm::dvec2 c, double a, double len) {
    drawing::Stroke s;
    const glm::dvec2 u(std::cos(a), std::sin(a));
    for (int i = 0; i <= 8; ++i) s.samples.push_back({glm::vec2(c + (i / 8.0 - 0.5) * len * u)});
    return s;
}

const synth::Analysis& reference(int dimension) {
    static synth::Analysis a2, a1;
    static bool ready = false;
    if (!ready) {
        ready = true;
        Rng rng(3);
        drawing::Drawing d2, d1;
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x)
                d2.strokes.push_back(hatch({(x + 0.5 + 0.5 * (y % 2)) * 16 + rng.uniform(-1, 1),
                                            (y + 0.5) * 13.86 + rng.uniform(-1, 1)},
                                           0.8 + rng.uniform(-0.1, 0.1), 9.6));
        for (int i = 0; i < 30; ++i)
            d1.strokes.push_back(hatch({10 + 12.0 * i, 30}, 1.0 + i * 0.035, 20));
        a2 = synth::analyze(d2, {3.0, synth::Fit::Skeleton, 2});
        a1 = synth::analyze(d1, {3.0, synth::Fit::Skeleton, 1});
    }
    return dimension == 1 ? a1 : a2;
}

void BM_Synth2D(benchmark::State& state) {
    const auto& a = reference(2);
    const double side = std::sqrt(static_cast<double>(state.range(0)) * a.area / a.elements.size());
    synth::Target t;
    t.region = geom::Region::rectangle(0, 0, side, side);
    synth::SynthesisOptions o;
    o.rings = 3;
    std::size_t n = 0;
    for (auto _ : state) n = synth::synthesize(a, t, o).seeds.size();
    state.counters["elements"] = static_cast<double>(n);
}
BENCHMARK(BM_Synth2D)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Synth1D(benchmark::State& state) {
    const auto& a = reference(1);
    const double len = static_cast<double>(state.range(0)) * a.area / a.elements.size();
    synth::Target t;
    t.dimension = 1;
    t.path = {{0, 0}, {len, 0}};
    synth::SynthesisOptions o;
    o.rings = 5;
    std::size_t n = 0;
    for (auto _ : state) n = synth::synthesize(a, t, o).seeds.size();
    state.counters["elements"] = static_cast<double>(n);
}
BENCHMARK(BM_Synth1D)->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
