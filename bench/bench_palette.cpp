// Palette extraction (thesis ch. 11). Targets: the full pipeline on a 2048² picture ≤ 10 s on
// 2 cores, 512² ≤ 1 s, and faster than OpenCV's pyrMeanShiftFiltering alone (filtering only,
// no regions) at the same σd = σr = 3 on the same picture, side by side.
//   Pictures: skimage's astronaut (512², a photograph) and a 2048² picture made of 4×4 copies
//   of it (the photograph's texture at its own scale, not an upscale that would smooth it).
//   Palette/N:      the four stages, DIN99b, t = 3, exact mean shift, all cores.
//   Segment/N/P:    stage 1 alone (mean shift and regions), for the ratio to OpenCV; P = 0
//                   forces the portable SSE code instead of AVX2 (the same bits).
//   OpenCvFilter/N: cv::pyrMeanShiftFiltering(sp = 3, sr = 3, maxLevel = 0) on the 8-bit RGB
//                   picture (OpenCV's own colour units; it filters, it forms no regions).
//   Speedup/N:      stage 1 with --speedup trajectory; counters give its error against the
//                   exact modes (mean ΔE of the pixel modes, share of pixels whose mode moved
//                   by more than σr/2).
#include <benchmark/benchmark.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "bench_data.h"
#include "depict/image/io.h"
#include "depict/palette/palette.h"

#ifdef DEPICT_BENCH_OPENCV
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#endif

namespace {
using namespace depict;

const image::Image& picture(int size) {
    static image::Image small, large;
    static bool loaded = false;
    if (!loaded) {
        loaded = true;
        const auto f =
            bench::data_file("deb/usr/lib/python3/dist-packages/skimage/data/astronaut.png");
        if (f.empty()) return small;
        small = image::read_image(f);
        large = image::Image(small.width() * 4, small.height() * 4);
        for (int y = 0; y < large.height(); ++y)
            for (int x = 0; x < large.width(); ++x)
                large.at(x, y) = small.at(x % small.width(), y % small.height());
    }
    return size > 512 ? large : small;
}

bool need_picture(benchmark::State& state, const image::Image& img) {
    if (img.empty()) {
        state.SkipWithError("test data missing (run scripts/test-data.sh)");
        return false;
    }
    return true;
}

void BM_Palette(benchmark::State& state) {
    const image::Image& img = picture(static_cast<int>(state.range(0)));
    if (!need_picture(state, img)) return;
    palette::PaletteOptions o;
    std::size_t protos = 0;
    double kept = 0;
    palette::Extraction ex;
    for (auto _ : state) {
        ex = palette::extract_palette(img, o);
        protos = ex.palette.prototypes.size();
        kept = static_cast<double>(ex.kept_pixels) / static_cast<double>(ex.valid_pixels);
    }
    // Stage times of the last run, milliseconds.
    state.counters["ms_features"] = 1e3 * ex.seconds_features;
    state.counters["ms_segment"] = 1e3 * ex.seconds_segment;
    state.counters["ms_denoise"] = 1e3 * ex.seconds_denoise;
    state.counters["ms_cluster"] = 1e3 * ex.seconds_cluster;
    state.counters["ms_pca"] = 1e3 * ex.seconds_pca;
    state.counters["prototypes"] = static_cast<double>(protos);
    state.counters["coverage"] = kept;
    state.counters["Mpx/s"] = benchmark::Counter(static_cast<double>(img.pixel_count()) * 1e-6,
                                                 benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Palette)->Arg(512)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();

// --max-colors 12 on the 2048² picture: fitted (1) beside the raised tolerance alone (0), the
// fit's own time as a counter.
void BM_PaletteMaxColors(benchmark::State& state) {
    const image::Image& img = picture(static_cast<int>(state.range(0)));
    if (!need_picture(state, img)) return;
    palette::PaletteOptions o;
    o.max_colors = 12;
    o.fit_max_colors = state.range(1) != 0;
    palette::Extraction ex;
    for (auto _ : state) ex = palette::extract_palette(img, o);
    state.counters["ms_fit"] = 1e3 * ex.seconds_fit;
    state.counters["colours"] = static_cast<double>(ex.palette.prototypes.size());
    state.counters["mean_de2000"] = ex.mean_delta_e2000;
}
BENCHMARK(BM_PaletteMaxColors)
    ->Args({2048, 0})
    ->Args({2048, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_Segment(benchmark::State& state) {
    const image::Image& img = picture(static_cast<int>(state.range(0)));
    if (!need_picture(state, img)) return;
    palette::PaletteOptions o;
    const palette::FeatureImage f = palette::to_features(img, o);
    double iters = 0;
    palette::set_simd_path(static_cast<int>(state.range(1)));
    for (auto _ : state) {
        auto s = palette::mean_shift_segment(f, o.mean_shift);
        iters = s.mean_iterations;
        benchmark::DoNotOptimize(s.region_mode.data());
    }
    palette::set_simd_path(-1);
    state.counters["iterations"] = iters;
}
// Second argument: the vector code (−1 fastest available, 0 portable SSE; same bits).
BENCHMARK(BM_Segment)
    ->Args({512, -1})
    ->Args({2048, -1})
    ->Args({2048, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_Speedup(benchmark::State& state) {
    const image::Image& img = picture(static_cast<int>(state.range(0)));
    if (!need_picture(state, img)) return;
    palette::PaletteOptions o;
    const palette::FeatureImage f = palette::to_features(img, o);
    const auto exact = palette::mean_shift_segment(f, o.mean_shift);
    o.mean_shift.speedup = palette::Speedup::Trajectory;
    palette::Segmentation fast;
    for (auto _ : state) fast = palette::mean_shift_segment(f, o.mean_shift);
    double sum = 0;
    std::size_t moved = 0;
    for (std::size_t i = 0; i < exact.pixel_mode.size(); ++i) {
        const double d = glm::length(glm::dvec3(exact.pixel_mode[i] - fast.pixel_mode[i]));
        sum += d;
        moved += d > 0.5 * o.mean_shift.sigma_r;
    }
    state.counters["mean_dE"] = sum / static_cast<double>(exact.pixel_mode.size());
    state.counters["moved"] =
        static_cast<double>(moved) / static_cast<double>(exact.pixel_mode.size());
    state.counters["regions_exact"] = static_cast<double>(exact.region_mode.size());
    state.counters["regions_fast"] = static_cast<double>(fast.region_mode.size());
}
BENCHMARK(BM_Speedup)->Arg(512)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();

#ifdef DEPICT_BENCH_OPENCV
void BM_OpenCvFilter(benchmark::State& state) {
    const image::Image& img = picture(static_cast<int>(state.range(0)));
    if (!need_picture(state, img)) return;
    cv::Mat src(img.height(), img.width(), CV_8UC3), dst;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            const glm::vec4 p = img.at(x, y);
            src.at<cv::Vec3b>(y, x) =
                cv::Vec3b(image::linear_to_srgb8(p.b), image::linear_to_srgb8(p.g),
                          image::linear_to_srgb8(p.r));
        }
    for (auto _ : state) {
        cv::pyrMeanShiftFiltering(src, dst, 3, 3, 0);
        benchmark::DoNotOptimize(dst.data);
    }
    state.counters["threads"] = cv::getNumThreads();
}
BENCHMARK(BM_OpenCvFilter)->Arg(512)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif

}  // namespace
