// Colour differences per million pairs: CIEDE2000 beside CIE76 (the cheapest metric) and DIN99.
#include <benchmark/benchmark.h>

#include <vector>

#include "depict/color/difference.h"
#include "depict/core/rng.h"

namespace {
using namespace depict;

const std::vector<color::dvec3>& labs() {
    static const std::vector<color::dvec3> v = [] {
        Rng rng(1);
        std::vector<color::dvec3> out(1000001);
        for (auto& c : out)
            c = {rng.uniform(0, 100), rng.uniform(-100, 100), rng.uniform(-100, 100)};
        return out;
    }();
    return v;
}

template <typename F>
void per_million(benchmark::State& state, F f) {
    const auto& v = labs();
    for (auto _ : state) {
        double sum = 0;
        for (std::size_t i = 0; i + 1 < v.size(); ++i) sum += f(v[i], v[i + 1]);
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 1000000);
}

void BM_DeltaE2000_PerMillion(benchmark::State& s) {
    per_million(s, [](auto& a, auto& b) { return color::delta_e2000(a, b); });
}
void BM_DeltaE76_PerMillion(benchmark::State& s) {
    per_million(s, [](auto& a, auto& b) { return color::delta_e76(a, b); });
}
void BM_DeltaE99_PerMillion(benchmark::State& s) {
    per_million(s, [](auto& a, auto& b) { return color::delta_e99(a, b); });
}
BENCHMARK(BM_DeltaE2000_PerMillion)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DeltaE76_PerMillion)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DeltaE99_PerMillion)->Unit(benchmark::kMillisecond);

}  // namespace
