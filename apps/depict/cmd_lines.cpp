// depict lines MESH -o OUT.svg|OUT.png: line drawings extracted from a mesh (silhouettes,
// creases, borders, suggestive contours) with hidden lines removed, one frame or an animation.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>

#include "cli.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/log.h"
#include "depict/core/progress.h"
#include "depict/drawing/raster.h"
#include "depict/drawing/svg.h"
#include "depict/image/io.h"
#include "depict/mesh/io.h"
#include "depict/render/lines/lines.h"
#include "depict/scene/camera_path.h"

namespace depict::cli {
namespace fs = std::filesystem;
namespace {

struct LinesOptions {
    std::string mesh, output, size = "800x600", kinds = "all", hidden = "drop";
    CameraOptions camera;
    MeshInputOptions mesh_input;
    float crease = 40.0f, suggestive = 1.0f, width = 1.5f;
    CLI::App* sub = nullptr;
};

int run_lines(const LinesOptions& given_options, const Common& common) {
    const auto t0 = std::chrono::steady_clock::now();
    // A scene document: its meshes placed and joined (lines per object, MESH/OBJECT), its
    // size and shot; its styles are render's.
    LinesOptions o = given_options;
    std::optional<scene::SceneDocument> doc;
    if (o.mesh.rfind("builtin:", 0) != 0 && scene::is_scene_document(o.mesh)) {
        doc = scene::load_scene_document(o.mesh);
        std::uint64_t seed = 0;
        std::string lights;
        adopt_scene_document(
            *doc, [&](const char* opt) { return given_option(*o.sub, opt); }, o.size, seed,
            o.camera, o.camera.fps, lights, nullptr);
    }
    fs::path out(o.output);
    check_drawing_output(o.output);
    o.camera.validate();
    if (o.hidden != "drop" && o.hidden != "keep")
        throw InputError("--hidden must be drop or keep, got '" + o.hidden + "'");
    if (!(o.crease >= 0.0f && o.crease <= 180.0f))
        throw InputError("--crease-angle must be in [0, 180] degrees");
    if (!(o.suggestive >= 0.0f && o.suggestive < 1e6f))
        throw InputError("--suggestive-threshold must be ≥ 0");
    if (!(o.width > 0.0f && o.width < 1000.0f)) throw InputError("--width must be in (0, 1000)");
    auto [width, height] = parse_size(o.size);
    render::lines::LineOptions lo;
    lo.kinds = render::lines::parse_kinds(o.kinds);
    lo.keep_hidden = o.hidden == "keep";
    lo.crease_angle_deg = o.crease;
    lo.suggestive_threshold = o.suggestive;
    lo.stroke_width = o.width;
    o.camera.camera_path();  // a bad path or --view fails before loading
    if (!o.camera.view.empty()) parse_view(o.camera.view);
    mesh::TriangleMesh m = doc ? scene::load_scene_mesh(*doc, o.mesh_input.checked())
                               : mesh::load_mesh(o.mesh, o.mesh_input.checked());
    CameraOptions camera = o.camera;
    camera.adopt(m);
    const int n = camera.frames;
    for (int i = 0; i < n; ++i) check_not_input(frame_path(out, i, n));

    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    // The shot render draws: the same cameras and poses frame by frame.
    const scene::Shot shot = camera.shot(m, aspect);
    const bool moving = !camera.object_animation(m).empty();
    const auto tp = std::chrono::steady_clock::now();
    auto lm =
        std::make_unique<render::lines::LineMesh>(moving ? shot.posed(m, 0) : m, lo);
    const double prep_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - tp).count();
    log::verbose("{}: {} triangles, {} crease edges; curvature in {:.3f} s", o.mesh,
                 lm->welded().triangle_count(), lm->crease_edge_count(), prep_s);

    Progress progress("lines " + fs::path(o.mesh).filename().string(), static_cast<std::size_t>(n));
    nlohmann::json frames = nlohmann::json::array();
    double extract_s = 0.0;
    render::lines::LineWorkspace workspace;  // buffers reused frame to frame
    for (int i = 0; i < n; ++i) {
        const scene::Camera cam = shot.camera(i);
        render::lines::LineStats st;
        const auto te = std::chrono::steady_clock::now();
        // Objects moving (the file's keys, --object-motion): the mesh as posed in this frame.
        if (moving && i > 0)
            lm = std::make_unique<render::lines::LineMesh>(shot.posed(m, i), lo);
        drawing::Drawing d =
            render::lines::extract_lines(*lm, cam, width, height, lo, &st, &workspace);
        extract_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - te).count();
        const std::string p = frame_path(out, i, n);
        drawing::RasterOptions r;
        r.width = width, r.height = height;
        write_drawing(p, d, drawing::WidthStyle::Stroke, r);
        nlohmann::json f = render::lines::stats_json(st);
        f["output"] = p;
        frames.push_back(f);
        progress.advance();
    }
    progress.finish();
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (common.json) {
        print_json({{"verb", "lines"},
                    {"mesh", o.mesh},
                    {"triangles", lm->welded().triangle_count()},
                    {"size", {width, height}},
                    {"frames", frames},
                    {"curvature_seconds", prep_s},
                    {"extract_seconds_per_frame", extract_s / n},
                    {"seconds", secs}});
    } else {
        log::info("wrote {}{} ({} strokes{}, {:.1f} ms per frame)",
                  frames.front()["output"].get<std::string>(),
                  n > 1 ? fmt::format(" … {} frames", n) : "",
                  frames.front()["strokes"].get<std::size_t>(), n > 1 ? " in the first" : "",
                  1e3 * extract_s / n);
    }
    return 0;
}

}  // namespace

Verb add_lines(CLI::App& app, Common& common) {
    auto o = std::make_shared<LinesOptions>();
    CLI::App* sub = app.add_subcommand(
        "lines",
        "Extract a line drawing from a mesh: silhouettes, creases, borders, suggestive contours");
    sub->add_option("mesh", o->mesh,
                    "Mesh file (OBJ, PLY, STL, OFF, glTF/GLB, FBX, DAE, … or the npm bunny's "
                    "index.js), builtin:sphere|torus|cube|pair|terrain[:CELLS], or a scene "
                    "document (.json: its meshes and shot, docs/scenes.md)")
        ->required();
    sub->add_option("-o,--output", o->output,
                    "Output .svg (vector) or .png (rasterised); OUT_0000 … for several frames")
        ->required();
    sub->add_option("--size", o->size, "Canvas size WIDTHxHEIGHT, pixels")->capture_default_str();
    sub->add_option("--kinds", o->kinds,
                    "Comma-separated: silhouette, crease, border, suggestive, or all")
        ->capture_default_str();
    sub->add_option("--hidden", o->hidden,
                    "drop hidden lines, or keep them (grey, in layers hidden/OBJECT)")
        ->capture_default_str();
    o->camera.add_to(*sub);
    o->mesh_input.add_to(*sub);
    sub->add_option("--crease-angle", o->crease, "Edges sharper than this (degrees) are creases")
        ->capture_default_str();
    sub->add_option("--suggestive-threshold", o->suggestive,
                    "Minimum derivative of radial curvature for suggestive contours, in "
                    "1/(bounding radius)² (higher: fewer, stronger lines)")
        ->capture_default_str();
    sub->add_option("--width", o->width, "Stroke width, pixels")->capture_default_str();
    add_common(*sub, common);
    o->sub = sub;
    return {sub, [o, &common]() { return run_lines(*o, common); }};
}

}  // namespace depict::cli
