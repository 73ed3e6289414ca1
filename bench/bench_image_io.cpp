// PNG read and write of a 1280×960 rendering: depict (stb_image + sRGB decode to linear float
// RGBA, and back) beside OpenCV's imdecode/imencode on the same 8-bit bytes. Writing deflates
// bands of 64 rows on every core: 19.4 -> 12.1 ms on the 2-core machine, beside OpenCV's
// 12.2 ms in the same run, the file 14 % smaller (260 KB against 301 KB).
#include <benchmark/benchmark.h>

#include "depict/gl/context.h"
#include "depict/image/io.h"
#include "depict/mesh/procedural.h"
#include "depict/render/toon/toon_renderer.h"

#ifdef DEPICT_BENCH_OPENCV
#include <opencv2/imgcodecs.hpp>
#endif

namespace {
using namespace depict;

// A realistic picture: a toon-shaded torus with antialiased edges (flat areas compress well,
// edges do not), or a noise pattern if no GL context is available.
const std::string& png_bytes() {
    static const std::string bytes = [] {
        image::Image img;
        try {
            gl::headless_context();
            mesh::TriangleMesh m = mesh::make_terrain(128);
            gl::MeshBuffer gpu(m);
            render::ToonRenderer r;
            scene::Style style = scene::load_style("lambert");
            img = r.render(gpu, scene::frame_model(m, 4.0f / 3.0f), style,
                           render::toon_shading_from_style(style), 1280, 960);
        } catch (const std::exception&) {
            img = image::Image(1280, 960);
            for (int y = 0; y < 960; ++y)
                for (int x = 0; x < 1280; ++x)
                    img.at(x, y) = glm::vec4(float((x * 7 + y * 13) % 255) / 255.0f);
        }
        return image::encode_png(img);
    }();
    return bytes;
}

void BM_Png_Read_Depict(benchmark::State& state) {
    const std::string& b = png_bytes();
    for (auto _ : state) benchmark::DoNotOptimize(image::decode_image(b, "bench.png").data());
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * b.size()));
}
void BM_Png_Write_Depict(benchmark::State& state) {
    image::Image img = image::decode_image(png_bytes(), "bench.png");
    std::size_t size = 0;
    for (auto _ : state) {
        std::string png = image::encode_png(img);
        size = png.size();
        benchmark::DoNotOptimize(png.data());
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * img.pixel_count()));
    state.counters["file_bytes"] = static_cast<double>(size);
}
BENCHMARK(BM_Png_Read_Depict)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Png_Write_Depict)->Unit(benchmark::kMillisecond)->UseRealTime();

#ifdef DEPICT_BENCH_OPENCV
void BM_Png_Read_OpenCV(benchmark::State& state) {
    const std::string& b = png_bytes();
    std::vector<uchar> buf(b.begin(), b.end());
    for (auto _ : state) benchmark::DoNotOptimize(cv::imdecode(buf, cv::IMREAD_UNCHANGED).data);
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * b.size()));
}
void BM_Png_Write_OpenCV(benchmark::State& state) {
    std::vector<uchar> in(png_bytes().begin(), png_bytes().end());
    cv::Mat img = cv::imdecode(in, cv::IMREAD_UNCHANGED);
    std::vector<uchar> out;
    for (auto _ : state) {
        cv::imencode(".png", img, out);
        benchmark::DoNotOptimize(out.data());
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * img.rows * img.cols);
    state.counters["file_bytes"] = static_cast<double>(out.size());
}
BENCHMARK(BM_Png_Read_OpenCV)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Png_Write_OpenCV)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif

}  // namespace
