// X-Toon against plain toon shading (thesis Table 2.1: 1.18-1.21x; target here <= 1.05x for
// every detail map but motion): the same model, resolution and MSAA, one pass each, toon first,
// then every X-Toon mode, and a control (toon against toon); the "ratio" counter is the median
// over iterations of the X-Toon frame's time over the toon frame's drawn next to it.
//   10K:  the largest parts of assimp-testmodels' 2CylinderEngine up to ~10K (a mechanical part)
//   50K:  a torus of 51,200 triangles
//   200K: the 200,978-triangle terrain
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <memory>
#include <vector>

#include "depict/gl/context.h"
#include "depict/mesh/io.h"
#include "depict/mesh/procedural.h"
#include "depict/render/toon/toon_renderer.h"
#include "depict/render/toon/xtoon.h"

namespace {
using namespace depict;

const mesh::TriangleMesh* model(int which) {
    static std::map<int, std::unique_ptr<mesh::TriangleMesh>> cache;
    auto& m = cache[which];
    if (!m) {
        m = std::make_unique<mesh::TriangleMesh>();
        if (which == 0) {
            const char* engine =
                "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
            if (!std::filesystem::exists(engine)) return nullptr;
            auto parts = mesh::split_by_object(mesh::load_mesh(engine));
            std::sort(parts.begin(), parts.end(),
                      [](auto& a, auto& b) { return a.triangles.size() > b.triangles.size(); });
            for (auto& p : parts)  // largest parts first while the total stays near 10K
                if (m->triangle_count() + p.triangle_count() <= 10500) mesh::append(*m, p);
        } else if (which == 1) {
            *m = mesh::make_torus(1.0f, 0.35f, 320, 80);
        } else {
            *m = mesh::make_terrain(317);
        }
    }
    return m.get();
}

const char* kModes[] = {
    R"({"renderer": "xtoon", "texture": "blur"})",
    R"({"renderer": "xtoon", "texture": "receding", "detail": {"map": "depth"}})",
    R"({"renderer": "xtoon", "texture": "dof_blur", "detail": {"map": "focus"}})",
    R"({"renderer": "xtoon", "texture": "backlight", "detail": {"map": "silhouette", "r": 1}})",
    R"({"renderer": "xtoon", "texture": "plastic", "detail": {"map": "highlight", "s": 30}})",
    R"({"renderer": "xtoon", "texture": "blur", "detail": {"map": "curvature"}})",
    R"({"renderer": "xtoon", "texture": "receding", "detail": {"map": "motion"}})",
    R"({"renderer": "xtoon", "texture": "receding", "detail": {"map": "depth"}, "shape": {"abstraction": "ellipsoid", "weight": 0.5}})",
    R"({"renderer": "xtoon", "layers": [{"texture": "receding", "detail": {"map": "depth"}},
        {"texture": "plastic", "detail": {"map": "highlight"}, "blend": "screen"}]})",
};
// The control: toon against a second toon renderer, the same frame twice. Its ratio is what
// the method reads when nothing differs (1 up to the machine's noise).
const int kControl = static_cast<int>(std::size(kModes));
const char* kModeNames[] = {"none",      "depth",  "focus",           "silhouette", "highlight",
                            "curvature", "motion", "depth+ellipsoid", "2 layers"};

// Each iteration draws a toon frame and an X-Toon frame, in turn first, and times both: the ratio
// comes from the same stretch of time, so machine noise (two shared cores here) cancels.
void BM_Frame(benchmark::State& state) {
    const int which = static_cast<int>(state.range(0)), res = static_cast<int>(state.range(1));
    const int mode = static_cast<int>(state.range(2));  // kModes' index, or kControl
    const int w = res == 0 ? 640 : 1280, h = res == 0 ? 480 : 960;
    const mesh::TriangleMesh* m = model(which);
    if (!m) {
        state.SkipWithError("2CylinderEngine.glb not installed (assimp-testmodels)");
        return;
    }
    gl::headless_context();
    scene::Camera cam = scene::frame_model(*m, float(w) / float(h));
    glm::mat4 prev = glm::translate(glm::mat4(1.0f), glm::vec3(0.01f, 0, 0)) *
                     cam.projection(float(w) / h) * cam.view();
    scene::Style toon_style = scene::load_style("toon");
    render::ToonShading sh = render::toon_shading_from_style(toon_style);
    gl::MeshBuffer gpu(*m), gpu2(*m);  // the control's second renderer has its own, as X-Toon
    render::ToonRenderer toon;
    scene::Style style;
    render::XToonStyle xs;
    render::XToonRenderer xt;
    render::ToonRenderer toon2;
    const bool control = mode == kControl;
    if (!control) {
        style = scene::parse_style(kModes[mode], "bench");
        xs = render::xtoon_from_style(style);
        xt.set_mesh(*m, xs);
    }
    double t_toon = 0, t_x = 0;
    std::vector<double> ratios;  // per iteration: the median shrugs off the machine's bursts
    double min_toon = 1e30, min_x = 1e30;  // noise only ever adds time: the quietest frames
    // Timed frames; the order alternates by iteration, so neither renderer always draws
    // into caches the other just filled.
    const auto timed = [](const auto& draw) {
        const auto t0 = std::chrono::steady_clock::now();
        draw();
        glFinish();
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
            .count();
    };
    const auto draw_toon = [&] { toon.draw(gpu, cam, toon_style, sh, w, h); };
    const auto draw_other = [&] {
        if (control)
            toon2.draw(gpu2, cam, toon_style, sh, w, h);
        else
            xt.draw(cam, style, xs, w, h, &prev);
    };
    timed(draw_toon);  // untimed first frames: programs compiled, textures folded
    timed(draw_other);
    bool toon_first = true;
    for (auto _ : state) {
        double a = 0, b = 0;
        if (toon_first) {
            a = timed(draw_toon);
            b = timed(draw_other);
        } else {
            b = timed(draw_other);
            a = timed(draw_toon);
        }
        toon_first = !toon_first;
        t_toon += a;
        t_x += b;
        ratios.push_back(b / a);
        min_toon = std::min(min_toon, a);
        min_x = std::min(min_x, b);
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["toon_fps"] = 1000.0 * n / t_toon;
    state.counters["xtoon_fps"] = 1000.0 * n / t_x;
    std::nth_element(ratios.begin(), ratios.begin() + static_cast<long>(ratios.size() / 2),
                     ratios.end());
    state.counters["ratio"] = ratios[ratios.size() / 2];
    state.counters["min_ratio"] = min_x / min_toon;
    state.counters["triangles"] = static_cast<double>(m->triangle_count());
    state.SetLabel(std::string(which == 0   ? "engine10K "
                               : which == 1 ? "torus50K "
                                            : "terrain200K ") +
                   (res == 0 ? "640x480 " : "1280x960 ") +
                   (control ? "toon again" : kModeNames[mode]));
}

void modes(benchmark::internal::Benchmark* b) {
    for (int which = 0; which < 3; ++which)
        for (int res = 0; res < 2; ++res)
            for (int mode = 0; mode <= kControl; ++mode) b->Args({which, res, mode});
}
BENCHMARK(BM_Frame)->Apply(modes)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

}  // namespace
