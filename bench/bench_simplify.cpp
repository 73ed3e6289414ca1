// Line-drawing simplification (thesis ch. 7). Targets (live use): ≤ 30 ms for 500 strokes on one
// core, near-linear growth at uniform density (500 → 5 000 strokes: ratio ≤ 10.5), a slider move
// of 10 % ≤ 15 ms reusing the previous level, all shared sketches in under 10 s. The thesis
// reports seconds to a minute for 357–531 lines.
//   Uniform/N: N strokes in over-drawn bundles of five at a constant density (the area grows
//              with N), ε = 6.
//   Sketch:    the largest real sketch (LbkSmart03, 476 strokes), ε = 8.
//   RingSliderMove/0,1: ε moved from 7 to 7.7 on ring: simplified again / the preview that
//              reuses the previous level (simplify::coarsen; target ≤ 15 ms).
//   SliderMoveAllSketches: the preview's error and time over the shared sketches.
//   AllSketches/0: the shared sketches at ε = 8 merged as the thesis (corners kept, every
//              end-to-end overlap taken), one pass; /1 with the default cues; /2 with the
//              default cues at the automatic ε (simplify/scale.h), its measure included.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <thread>

#include "depict/core/rng.h"
#include "depict/drawing/scap.h"
#include "depict/simplify/scale.h"
#include "depict/simplify/simplify.h"

namespace {
using namespace depict;
namespace fs = std::filesystem;

// The real sketches: $DEPICT_SKETCHES, else shared/ beside the source tree.
fs::path sketches() {
    const char* e = std::getenv("DEPICT_SKETCHES");
    return e && *e ? fs::path(e) : fs::path(DEPICT_SOURCE_DIR) / "../shared/data/sketches";
}

// n strokes in bundles of five over-drawn strokes (a sketchy line drawn five times, each a
// little off and shifted along it), the bundles spread at a constant density.
drawing::Drawing uniform(int n, std::uint64_t seed) {
    Rng rng(seed);
    const float side = 60.0f * std::sqrt(static_cast<float>(n));
    drawing::Drawing d;
    d.width = d.height = side;
    for (int i = 0; i < n; i += 5) {
        const float x = static_cast<float>(rng.uniform(0.0, side)),
                    y = static_cast<float>(rng.uniform(0.0, side));
        const float a = static_cast<float>(rng.uniform(0.0, 3.14159265));
        const float bend = static_cast<float>(rng.uniform(-0.01, 0.01));
        for (int k = 0; k < 5 && i + k < n; ++k) {
            const float off = static_cast<float>(rng.uniform(-1.5, 1.5));
            const float shift = static_cast<float>(rng.uniform(-15.0, 15.0));
            drawing::Stroke s;
            s.id = i + k;
            for (int q = 0; q <= 24; ++q) {
                const float t = shift + static_cast<float>(q) * 3.0f, th = a + bend * t;
                const glm::vec2 dir(std::cos(th), std::sin(th)), nrm(-dir.y, dir.x);
                s.samples.push_back({glm::vec2(x, y) + t * dir + off * nrm});
            }
            d.strokes.push_back(std::move(s));
        }
    }
    return d;
}

// A shared sketch, or nothing (and the benchmark skipped) where they are not here.
std::optional<drawing::Drawing> load_sketch(benchmark::State& state, const char* name) {
    const fs::path p = sketches() / name;
    if (!fs::exists(p)) {
        state.SkipWithError("shared/data/sketches missing");
        return std::nullopt;
    }
    return drawing::read_scap(p);
}

// Every shared sketch, or none (and the benchmark skipped) where they are not here.
std::vector<drawing::Drawing> load_sketches(benchmark::State& state) {
    std::vector<drawing::Drawing> all;
    if (fs::is_directory(sketches()))
        for (const auto& e : fs::directory_iterator(sketches()))
            if (e.path().extension() == ".scap") all.push_back(drawing::read_scap(e.path()));
    if (all.empty()) state.SkipWithError("shared/data/sketches missing");
    return all;
}

void BM_SimplifyUniform(benchmark::State& state) {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    const drawing::Drawing d = uniform(static_cast<int>(state.range(0)), 7);
    simplify::SimplifyOptions o;
    o.eps = 6.0f;
    if (state.range(1) == 0) o.cover_angle = 0.0f;  // without the covered copies' pass
    std::size_t out = 0, pairs = 0;
    for (auto _ : state) {
        auto r = simplify::simplify(d, o);
        out = r.drawing.strokes.size(), pairs = r.pairs_tested;
    }
    state.counters["strokes"] = static_cast<double>(d.strokes.size());
    state.counters["clusters"] = static_cast<double>(out);
    state.counters["pairs_per_stroke"] =
        static_cast<double>(pairs) / static_cast<double>(d.strokes.size());
}

void BM_SimplifySketch(benchmark::State& state) {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    const auto sketch = load_sketch(state, "LbkSmart03_SA_cluster.scap");
    if (!sketch) return;
    const drawing::Drawing& d = *sketch;
    simplify::SimplifyOptions o;
    o.eps = 8.0f;
    std::size_t out = 0;
    for (auto _ : state) out = simplify::simplify(d, o).drawing.strokes.size();
    state.counters["strokes"] = static_cast<double>(d.strokes.size());
    state.counters["clusters"] = static_cast<double>(out);
}

// The largest real sketch (ring, 395 strokes, the canvas's worst case) at ε = 7 on 1 thread and
// on all the machine has: the pairs of each merge round are tested in parallel.
void BM_SimplifyRingThreads(benchmark::State& state) {
    const int threads = state.range(0) > 0 ? static_cast<int>(state.range(0))
                                           : static_cast<int>(std::thread::hardware_concurrency());
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(std::max(threads, 1)));
    const auto sketch = load_sketch(state, "ring_SA_cluster.scap");
    if (!sketch) return;
    const drawing::Drawing& d = *sketch;
    simplify::SimplifyOptions o;
    o.eps = 7.0f;
    std::size_t out = 0;
    for (auto _ : state) out = simplify::simplify(d, o).drawing.strokes.size();
    state.counters["threads"] = threads;
    state.counters["clusters"] = static_cast<double>(out);
}

// The slider moved from ε = 7 to 7.7 on ring (1 thread): /0 simplifies the strokes again,
// /1 reuses the previous level's work (simplify::coarsen, the canvas's preview). Counters:
// how close the preview's clusters come to the exact ones (adjusted Rand index, 1 = the same)
// and to the artist's (beside the exact result's).
void BM_SimplifyRingSliderMove(benchmark::State& state) {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    const auto sketch = load_sketch(state, "ring_SA_cluster.scap");
    if (!sketch) return;
    const drawing::Drawing& d = *sketch;
    simplify::SimplifyOptions o;
    o.eps = 7.0f;
    const simplify::SimplifyResult before = simplify::simplify(d, o);
    o.eps = 7.7f;
    const simplify::SimplifyResult exact = simplify::simplify(d, o);
    simplify::SimplifyResult r;
    for (auto _ : state)
        r = state.range(0) == 0 ? simplify::simplify(d, o) : simplify::coarsen(d, before, o);
    std::vector<int> truth;
    for (const auto& s : d.strokes) truth.push_back(s.cluster);
    state.counters["ari_vs_exact"] =
        simplify::adjusted_rand_index(r.stroke_cluster, exact.stroke_cluster);
    state.counters["ari_vs_artist"] = simplify::adjusted_rand_index(r.stroke_cluster, truth);
    state.counters["lines"] = static_cast<double>(r.drawing.strokes.size());
}

// The preview's error on every shared sketch: ε moved from the automatic scale to 1.1 times it;
// the median adjusted Rand index between the preview's clusters and the exact ones, and both
// times summed (1 thread).
void BM_SimplifySliderMoveAllSketches(benchmark::State& state) {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    const std::vector<drawing::Drawing> all = load_sketches(state);
    if (all.empty()) return;
    std::vector<double> ari;
    double exact_ms = 0.0, preview_ms = 0.0;
    for (auto _ : state)
        for (const auto& d : all) {
            simplify::SimplifyOptions o;
            o.eps = simplify::auto_scale(d).epsilon;
            const simplify::SimplifyResult before = simplify::simplify(d, o);
            o.eps *= 1.1f;
            auto t0 = std::chrono::steady_clock::now();
            const simplify::SimplifyResult exact = simplify::simplify(d, o);
            auto t1 = std::chrono::steady_clock::now();
            const simplify::SimplifyResult preview = simplify::coarsen(d, before, o);
            auto t2 = std::chrono::steady_clock::now();
            exact_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
            preview_ms += std::chrono::duration<double, std::milli>(t2 - t1).count();
            ari.push_back(
                simplify::adjusted_rand_index(preview.stroke_cluster, exact.stroke_cluster));
        }
    std::sort(ari.begin(), ari.end());
    state.counters["median_ari_vs_exact"] = ari[ari.size() / 2];
    state.counters["min_ari_vs_exact"] = ari.front();
    state.counters["exact_ms"] = exact_ms;
    state.counters["preview_ms"] = preview_ms;
}

void BM_SimplifyAllSketches(benchmark::State& state) {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    const std::vector<drawing::Drawing> all = load_sketches(state);
    if (all.empty()) return;
    std::size_t strokes = 0;
    for (const auto& d : all) strokes += d.strokes.size();
    simplify::SimplifyOptions o;
    o.eps = 8.0f;
    if (state.range(0) == 0)
        o.corner_angle = 180.0f, o.overlap_turn = 180.0f, o.crossing_angle = 90.0f,
        o.cover_angle = 0.0f;
    if (state.range(0) == 3) o.cover_angle = 0.0f;  // the default cues but this one
    for (auto _ : state)
        for (const auto& d : all) {
            if (state.range(0) == 2) o.eps = simplify::auto_scale(d).epsilon;
            benchmark::DoNotOptimize(simplify::simplify(d, o).drawing.strokes.data());
        }
    state.counters["drawings"] = static_cast<double>(all.size());
    state.counters["strokes"] = static_cast<double>(strokes);
}

BENCHMARK(BM_SimplifyUniform)
    ->ArgNames({"strokes", "cover"})
    ->ArgsProduct({{500, 1000, 2000, 5000}, {1, 0}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
BENCHMARK(BM_SimplifySketch)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimplifyRingThreads)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_SimplifyRingSliderMove)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimplifySliderMoveAllSketches)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SimplifyAllSketches)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
