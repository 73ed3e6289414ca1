// depict render MESH -o OUT.png: toon, Lambert, Phong, X-Toon, dynamic-pattern or painterly
// renderings of a mesh, one frame or an animation along a camera path, objects moving on their
// own.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "cli.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/log.h"
#include "depict/core/progress.h"
#include "depict/gl/context.h"
#include "depict/image/io.h"
#include "depict/mesh/io.h"
#include "depict/render/sequence.h"
#include "depict/render/style_renderer.h"

namespace depict::cli {
namespace fs = std::filesystem;
namespace {

struct RenderOptions {
    std::string mesh, output, style = "toon", size = "800x600";
    CameraOptions camera;
    MeshInputOptions mesh_input;
    int samples = 0;
    float crease = 0.0f;
    std::string report;        //!< dynamic patterns: the measured sliding per frame (.json)
    float light_orbit = 0.0f;  //!< degrees the lights turn about the up axis over the frames
    std::string frame_range;   //!< "A:B": only those frames, as one run would make them
    std::string save_state, load_state;
    bool state_only = false;  //!< replay to the range's first frame and save the state, no frames
};

int run_render(const RenderOptions& o, const Common& common) {
    auto t0 = std::chrono::steady_clock::now();
    fs::path out(o.output);
    std::string ext = out.extension().string();
    if (ext != ".png" && ext != ".PNG") throw InputError(o.output, 0, "output must be a .png file");
    o.camera.validate();
    auto [width, height] = parse_size(o.size);
    check_output_folder(o.output);
    check_output(o.report, {".json"}, "--report");

    // Validate every input before any GL work or output. Every file read is protected from
    // being overwritten (core/file.h).
    scene::Style style = scene::load_style(o.style);
    if (o.samples > 0) {
        if (o.samples > 16 || (o.samples & (o.samples - 1)))
            throw InputError("--samples must be 1, 2, 4, 8 or 16");
        style.samples = o.samples;
    }
    const bool patterned = render::is_pattern_renderer(style.shading);
    const bool painterly = render::is_painterly_renderer(style.shading);
    if (!o.report.empty() && !patterned && !painterly)
        throw InputError(
            "--report measures the sliding of dynamic patterns or the strokes of a painting: it "
            "needs a halftone, hatching, paper or painterly style");
    if (!(std::abs(o.light_orbit) <= 36000.0f))
        throw InputError("--light-orbit must be a number of degrees in [-36000, 36000]");
    render::check_style(style);  // before reading the mesh: a bad style costs nothing
    if (!(o.crease >= 0.0f && o.crease <= 180.0f))
        throw InputError("--crease-angle must be in [0, 180] degrees");
    const render::FrameRange range =
        o.frame_range.empty() ? render::FrameRange{0, o.camera.frames - 1}
                              : render::FrameRange::parse(o.frame_range, o.camera.frames);
    if (!o.load_state.empty()) {
        if (!fs::is_regular_file(o.load_state))
            throw InputError(o.load_state, 0, "--load-state: no such file");
        protect_input(o.load_state);  // the state read is not replaced by the one saved
    }
    if (!o.save_state.empty()) check_output_folder(o.save_state);
    if (o.state_only && o.save_state.empty())
        throw InputError(
            "--state-only saves the state at the range's first frame: give --save-state");
    if (o.state_only && !o.report.empty())
        throw InputError("--state-only draws no frame: --report has nothing to measure");
    mesh::TriangleMesh m = mesh::load_mesh(o.mesh, o.mesh_input.checked());
    if (o.crease > 0.0f) {
        std::size_t added = mesh::split_creases(m, o.crease);
        mesh::compute_vertex_normals(m);
        log::verbose("{}: {} vertices added along creases over {} degrees", o.mesh, added,
                     o.crease);
    }
    log::verbose("{}: {} vertices, {} triangles, {} objects", o.mesh, m.vertex_count(),
                 m.triangle_count(), m.object_count());
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    // A moving light is motion enough: no default orbit.
    scene::Shot shot = o.camera.shot(m, aspect, o.light_orbit);
    // --state-only: the state before the range's first frame, no frame drawn.
    const int last = o.state_only ? range.first - 1 : range.last;
    for (int i = range.first; i <= last; ++i) check_not_input(frame_path(out, i, o.camera.frames));
    if (!o.report.empty()) check_not_input(o.report);
    if (!o.save_state.empty()) check_not_input(o.save_state);

    gl::Context& ctx = gl::headless_context();
    render::SequenceRenderer sequence(m, style, common.seed, width, height, std::move(shot));
    const int replayed = sequence.start_at(range.first, o.load_state);
    Progress progress("render " + fs::path(o.mesh).filename().string(),
                      static_cast<std::size_t>(replayed + last - range.first + 1));
    const double replay_secs = sequence.replay_to(range.first, &progress);
    nlohmann::json outputs = nlohmann::json::array();
    nlohmann::json sliding = nlohmann::json::array();
    nlohmann::json strokes = nlohmann::json::array();  // painterly: per frame and layer
    for (int i = range.first; i <= last; ++i) {
        image::Image img = sequence.render_next();
        const render::FrameStats& st = sequence.stats();
        if (st.tracked)
            sliding.push_back(
                {{"frame", i}, {"objects", render::sliding_report(st, m.object_names)}});
        if (painterly) strokes.push_back({{"frame", i}, {"layers", render::painterly_report(st)}});
        std::string p = frame_path(out, i, o.camera.frames);
        image::write_png(p, img);
        outputs.push_back(p);
        progress.advance();
    }
    progress.finish();
    if (!o.save_state.empty()) sequence.save_state(o.save_state);
    if (!o.report.empty()) {
        // Painterly: the strokes per frame and layer; patterns: the sliding per frame and object.
        nlohmann::json report = {{"mesh", o.mesh}, {"style", o.style}, {"size", {width, height}}};
        if (painterly) {
            report["frames"] = strokes;
        } else {
            report["surface_samples"] = sequence.renderer().surface_samples();
            report["frames"] = sliding;
        }
        write_file_atomic(o.report, report.dump(2) + "\n");
    }
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (common.json) {
        print_json(
            {{"verb", "render"},
             {"mesh", o.mesh},
             {"vertices", m.vertex_count()},
             {"triangles", m.triangle_count()},
             {"objects", m.object_count()},
             {"style", o.style},
             {"shading", style.shading},
             {"size", {width, height}},
             {"frames", o.camera.frames},
             {"frame_range", {range.first, range.last}},
             {"replayed_frames", replayed},
             {"replay_seconds", replay_secs},
             {"outputs", outputs},
             {"state", o.save_state.empty() ? nlohmann::json() : nlohmann::json(o.save_state)},
             {"gl_renderer", ctx.renderer()},
             {"gl_platform", ctx.platform()},
             {"seconds", secs}});
    } else {
        if (outputs.empty())
            log::info("wrote {} (the state at frame {}, {:.2f} s)", o.save_state, range.first,
                      secs);
        else
            log::info("wrote {}{} ({} triangles, {:.2f} s)", outputs.front().get<std::string>(),
                      outputs.size() > 1 ? fmt::format(" … {} frames", outputs.size()) : "",
                      m.triangle_count(), secs);
    }
    return 0;
}

}  // namespace

Verb add_render(CLI::App& app, Common& common) {
    auto o = std::make_shared<RenderOptions>();
    CLI::App* sub = app.add_subcommand("render",
                                       "Render a mesh: toon, Lambert, X-Toon, dynamic patterns or "
                                       "painterly (headless OpenGL 4.5)");
    sub->add_option("mesh", o->mesh,
                    "Mesh file (OBJ, PLY, STL, OFF, glTF/GLB, FBX, DAE, … or the npm bunny's "
                    "index.js), or builtin:sphere|torus|cube|pair|terrain[:CELLS]")
        ->required();
    sub->add_option("-o,--output", o->output, "Output PNG (OUT_0000.png … when --frames > 1)")
        ->required();
    sub->add_option("--style", o->style, style_option_help())->capture_default_str();
    sub->add_option("--size", o->size, "Image size WIDTHxHEIGHT")->capture_default_str();
    o->camera.add_to(*sub);
    o->mesh_input.add_to(*sub);
    sub->add_option(
        "--crease-angle", o->crease,
        "Keep edges sharper than this many degrees hard (0: smooth normals everywhere)");
    sub->add_option("--report", o->report,
                    "Dynamic patterns: the measured sliding per frame and object, beside a "
                    "screen-fixed pattern and a fit without scale; painterly: the strokes per "
                    "frame and layer, those appearing and disappearing (.json)");
    sub->add_option("--light-orbit", o->light_orbit,
                    "Turn the lights this many degrees about the up axis over the frames (the "
                    "camera stays still unless --camera-path moves it)");
    sub->add_option("--frame-range", o->frame_range,
                    "Only frames A:B (inclusive; A: or :B open-ended) of --frames, each the same "
                    "bytes as in one run: the state before A is replayed without drawing");
    sub->add_option("--save-state", o->save_state,
                    "After the last frame, save the state the next frame needs (painterly "
                    "strokes' ages, pattern frames, the motion map's camera) to this file");
    sub->add_option("--load-state", o->load_state,
                    "Continue from a state --save-state wrote (same mesh, style, seed, size and "
                    "shot), replaying from its frame instead of frame 0");
    sub->add_flag("--state-only", o->state_only,
                  "Draw nothing: replay the state to the first frame of --frame-range and save it "
                  "(--save-state), for shards that start there");
    sub->add_option("--samples", o->samples,
                    "Antialiasing samples (1, 2, 4, 8, 16; default from style)");
    add_common(*sub, common, /*with_seed=*/true);
    return {sub, [o, &common]() { return run_render(*o, common); }};
}

}  // namespace depict::cli
