// Production outputs at 1920×1080 (render --passes, -o .exr, video): a frame with every pass
// beside the same frame without (the passes' extra draws and readbacks), the multi-layer EXR
// and PNG writing of those passes, and MP4 encoding of 100 frames at 1280×720 (frames per
// second, through ffmpeg). Target: passes + writing ≤ 25 % of the frame; video ≥ 30 frames/s.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "depict/core/background.h"
#include "depict/gl/context.h"
#include "depict/image/exr.h"
#include "depict/image/io.h"
#include "depict/image/video.h"
#include "depict/mesh/io.h"
#include "depict/mesh/procedural.h"
#include "depict/render/style_renderer.h"

namespace {
using namespace depict;
namespace fs = std::filesystem;

constexpr int kW = 1920, kH = 1080;

const mesh::TriangleMesh& bunny_or_torus() {
    static const mesh::TriangleMesh m = [] {
        const char* wuson = "/usr/share/assimp/models/PLY/Wuson.ply";
        return fs::exists(wuson) ? mesh::load_mesh(wuson) : mesh::make_torus();
    }();
    return m;
}

// A style's renderer at 1080p with the mesh framed, a first frame drawn (programs compiled,
// targets allocated).
struct Setup {
    const mesh::TriangleMesh& mesh = bunny_or_torus();
    scene::Style style;
    scene::Camera cam;
    render::StyleRenderer renderer;
    render::FramePasses passes;
    image::Image picture;
    Setup(const char* style_name, bool with_passes)
        : style(scene::load_style(style_name)),
          cam(scene::frame_model(mesh, static_cast<float>(kW) / kH)),
          renderer((gl::headless_context(), mesh), style, 1, kW, kH),
          picture(renderer.frame(cam, {}, style, with_passes ? &passes : nullptr)) {}
};

void frame(benchmark::State& state, const char* style_name, bool passes) {
    Setup s(style_name, passes);
    for (auto _ : state) {
        image::Image img = s.renderer.frame(s.cam, {}, s.style, passes ? &s.passes : nullptr);
        benchmark::DoNotOptimize(img.data());
    }
    state.counters["passes"] = static_cast<double>(s.passes.passes.size());
}

// Writing as depict render does (the file written atomically: a temporary file, fsync, rename)
// or, `in_memory`, the EXR encoding alone.
void write_passes(benchmark::State& state, const char* style_name, bool exr, bool in_memory = false,
                  image::ExrCompression compression = image::ExrCompression::zip) {
    const image::ExrOptions options{compression};
    Setup s(style_name, true);
    const render::FramePasses& p = s.passes;
    const image::Image& img = s.picture;
    const scene::Camera& cam = s.cam;
    const std::vector<std::string> all = render::pass_names(s.style);
    const fs::path dir = fs::temp_directory_path() / "depict-bench-passes";
    fs::create_directories(dir);
    std::size_t bytes = 0;
    for (auto _ : state) {
        if (in_memory) {
            std::vector<image::ExrLayer> layers = {{"", {"R", "G", "B", "A"}, &img, false, true}};
            for (const render::Pass& pass : p.passes)
                layers.push_back({pass.name, pass.channels, &pass.image, pass.full_float});
            bytes = image::encode_exr(layers, {}, options).size();
        } else if (exr) {
            render::write_exr_frame(dir / "f.exr", img, p, all, options);
            bytes = fs::file_size(dir / "f.exr");
        } else {
            bytes = 0;
            for (const std::string& f :
                 render::write_png_passes(dir / "f.png", p, all, 8, cam.far_plane))
                bytes += fs::file_size(f);
        }
    }
    state.counters["MB"] = static_cast<double>(bytes) / 1e6;
    fs::remove_all(dir);
}

// Four frames of a sequence drawn and written one after the other, by the drawing thread (as
// depict render wrote them before) or, `overlapped`, each on a BackgroundJob while the next is
// drawn (as it does now, two sets of passes in turn): the picture as PNG, or with every pass
// as one EXR a frame.
void sequence(benchmark::State& state, bool exr, bool overlapped) {
    Setup s("toon", exr);
    const std::vector<std::string> all = render::pass_names(s.style);
    const fs::path dir = fs::temp_directory_path() / "depict-bench-sequence";
    fs::create_directories(dir);
    render::FramePasses buffers[2];
    constexpr int kFrames = 4;
    for (auto _ : state) {
        BackgroundJob writer;
        for (int f = 0; f < kFrames; ++f) {
            const render::FramePasses* drawn = &buffers[f % 2];
            image::Image img =
                s.renderer.frame(s.cam, {}, s.style, exr ? &buffers[f % 2] : nullptr);
            auto write = [&, f, drawn, picture = std::move(img)] {
                const fs::path out = dir / ("f" + std::to_string(f) + (exr ? ".exr" : ".png"));
                if (exr)
                    render::write_exr_frame(out, picture, *drawn, all);
                else
                    image::write_png(out, picture);
            };
            if (overlapped)
                writer.run(write);
            else
                write();
        }
        writer.wait();
    }
    state.counters["frames/s"] = benchmark::Counter(static_cast<double>(kFrames),
                                                    benchmark::Counter::kIsIterationInvariantRate);
    fs::remove_all(dir);
}

void BM_Frame1080_Toon(benchmark::State& s) { frame(s, "toon", false); }
void BM_Frame1080_Toon_Passes(benchmark::State& s) { frame(s, "toon", true); }
void BM_Frame1080_Hatching(benchmark::State& s) { frame(s, "hatching", false); }
void BM_Frame1080_Hatching_Passes(benchmark::State& s) { frame(s, "hatching", true); }
void BM_Frame1080_XToon(benchmark::State& s) { frame(s, "xtoon-layers", false); }
void BM_Frame1080_XToon_Passes(benchmark::State& s) { frame(s, "xtoon-layers", true); }
void BM_WriteExr1080_Toon(benchmark::State& s) { write_passes(s, "toon", true); }
void BM_EncodeExr1080_Toon(benchmark::State& s) { write_passes(s, "toon", true, true); }
void BM_WriteExr1080_Toon_Rle(benchmark::State& s) {
    write_passes(s, "toon", true, false, image::ExrCompression::rle);
}
void BM_WriteExr1080_Toon_None(benchmark::State& s) {
    write_passes(s, "toon", true, false, image::ExrCompression::none);
}
void BM_WriteExr1080_Toon_Piz(benchmark::State& s) {
    write_passes(s, "toon", true, false, image::ExrCompression::piz);
}
void BM_WriteExr1080_Toon_Zips(benchmark::State& s) {
    write_passes(s, "toon", true, false, image::ExrCompression::zips);
}
void BM_WriteExr1080_Toon_Dwaa(benchmark::State& s) {
    write_passes(s, "toon", true, false, image::ExrCompression::dwaa);
}
void BM_Sequence1080_Toon_Png(benchmark::State& s) { sequence(s, false, false); }
void BM_Sequence1080_Toon_Png_Overlapped(benchmark::State& s) { sequence(s, false, true); }
void BM_Sequence1080_Toon_ExrPasses(benchmark::State& s) { sequence(s, true, false); }
void BM_Sequence1080_Toon_ExrPasses_Overlapped(benchmark::State& s) { sequence(s, true, true); }
void BM_EncodeExr1080_Hatching(benchmark::State& s) { write_passes(s, "hatching", true, true); }
void BM_WriteExr1080_Hatching(benchmark::State& s) { write_passes(s, "hatching", true); }
void BM_WritePngPasses1080_Hatching(benchmark::State& s) { write_passes(s, "hatching", false); }

BENCHMARK(BM_Frame1080_Toon)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Frame1080_Toon_Passes)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WriteExr1080_Toon)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EncodeExr1080_Toon)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WriteExr1080_Toon_Rle)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WriteExr1080_Toon_None)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WriteExr1080_Toon_Piz)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WriteExr1080_Toon_Zips)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WriteExr1080_Toon_Dwaa)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Sequence1080_Toon_Png)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Sequence1080_Toon_Png_Overlapped)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Sequence1080_Toon_ExrPasses)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Sequence1080_Toon_ExrPasses_Overlapped)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Frame1080_Hatching)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Frame1080_Hatching_Passes)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WriteExr1080_Hatching)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EncodeExr1080_Hatching)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WritePngPasses1080_Hatching)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Frame1080_XToon)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Frame1080_XToon_Passes)->Unit(benchmark::kMillisecond)->UseRealTime();

// 100 frames of 1280×720 as MP4: ten rendered toon frames of an orbit, cycled (the encoder
// sees motion), fed through the pipe as render -o .mp4 does.
void video_mp4(benchmark::State& state, const char* preset) {
    if (!image::have_ffmpeg()) {
        state.SkipWithError("ffmpeg not installed (scripts/install-deps.sh)");
        return;
    }
    gl::headless_context();
    const mesh::TriangleMesh& m = bunny_or_torus();
    const scene::Style style = scene::load_style("toon");
    render::StyleRenderer r(m, style, 1, 1280, 720);
    std::vector<image::Image> frames;
    for (int i = 0; i < 10; ++i) {
        scene::Camera cam = scene::frame_model(
            m, 1280.0f / 720.0f,
            glm::vec3(std::sin(0.1f * static_cast<float>(i)) - 0.35f, -0.35f, -1.0f));
        frames.push_back(r.frame(cam, {}, style));
    }
    const fs::path out = fs::temp_directory_path() / "depict-bench-video.mp4";
    for (auto _ : state) {
        image::VideoOptions options;
        options.preset = preset;
        image::VideoWriter v(out, 1280, 720, options);
        for (int i = 0; i < 100; ++i) v.add(frames[static_cast<std::size_t>(i % 10)]);
        v.finish();
    }
    state.counters["frames_per_s"] = benchmark::Counter(
        100.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["MB"] = static_cast<double>(fs::file_size(out)) / 1e6;
    fs::remove(out);
}
// The default preset beside the one used before it.
void BM_VideoMp4_720p_100Frames(benchmark::State& s) { video_mp4(s, "superfast"); }
void BM_VideoMp4_720p_100Frames_Veryfast(benchmark::State& s) { video_mp4(s, "veryfast"); }
BENCHMARK(BM_VideoMp4_720p_100Frames)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK(BM_VideoMp4_720p_100Frames_Veryfast)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);

}  // namespace
