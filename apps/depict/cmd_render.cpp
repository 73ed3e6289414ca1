// depict render MESH -o OUT.png: toon, Lambert, Phong, X-Toon, dynamic-pattern or painterly
// renderings of a mesh, one frame or an animation along a camera path, objects moving on their
// own.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <glm/trigonometric.hpp>
#include <memory>

#include "cli.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/log.h"
#include "depict/core/progress.h"
#include "depict/gl/context.h"
#include "depict/image/draw.h"
#include "depict/image/io.h"
#include "depict/mesh/io.h"
#include "depict/render/lines/lines.h"
#include "depict/render/painterly/painterly.h"
#include "depict/render/patterns/pattern_renderer.h"
#include "depict/render/toon/toon_renderer.h"
#include "depict/render/toon/xtoon.h"
#include "depict/scene/camera_path.h"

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
};

//! The style's lights turned by `deg` about the up axis (the camera's for camera-space lights,
//! the world's for world-space ones).
scene::Style with_lights_turned(scene::Style s, float deg) {
    if (deg == 0.0f) return s;
    const float a = glm::radians(deg), c = std::cos(a), sn = std::sin(a);
    for (auto& l : s.lights)
        l.vector = glm::vec3(c * l.vector.x + sn * l.vector.z, l.vector.y,
                             -sn * l.vector.x + c * l.vector.z);
    return s;
}

nlohmann::json sliding_json(const render::Sliding& s) {
    return {{"mean", s.mean}, {"median", s.median}, {"p95", s.p95}, {"samples", s.samples}};
}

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
    const bool xtoon = style.shading == "xtoon";
    const bool patterned = render::is_pattern_renderer(style.shading);
    const bool painterly = render::is_painterly_renderer(style.shading);
    if (!o.report.empty() && !patterned && !painterly)
        throw InputError(
            "--report measures the sliding of dynamic patterns or the strokes of a painting: it "
            "needs a halftone, hatching, paper or painterly style");
    if (!(std::abs(o.light_orbit) <= 36000.0f))
        throw InputError("--light-orbit must be a number of degrees in [-36000, 36000]");
    render::ToonShading shading;
    render::XToonStyle xstyle;
    render::PatternStyle pstyle;
    render::PainterlyStyle paint_style;
    if (xtoon)
        xstyle = render::xtoon_from_style(style);
    else if (patterned)
        pstyle = render::pattern_from_style(style);
    else if (painterly)
        paint_style = render::painterly_from_style(style);
    else
        shading = render::toon_shading_from_style(style);
    // A moving light is motion enough: no default orbit.
    scene::CameraPath path = o.camera.camera_path(o.light_orbit != 0.0f);
    if (!(o.crease >= 0.0f && o.crease <= 180.0f))
        throw InputError("--crease-angle must be in [0, 180] degrees");
    mesh::TriangleMesh m = mesh::load_mesh(o.mesh, o.mesh_input.checked());
    if (o.crease > 0.0f) {
        std::size_t added = mesh::split_creases(m, o.crease);
        mesh::compute_vertex_normals(m);
        log::verbose("{}: {} vertices added along creases over {} degrees", o.mesh, added,
                     o.crease);
    }
    log::verbose("{}: {} vertices, {} triangles, {} objects", o.mesh, m.vertex_count(),
                 m.triangle_count(), m.object_count());
    const ObjectAnimation objects = o.camera.object_animation(m);
    for (int i = 0; i < o.camera.frames; ++i) check_not_input(frame_path(out, i, o.camera.frames));
    if (!o.report.empty()) check_not_input(o.report);

    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    scene::Camera base = o.camera.base(m, aspect);
    const float radius = m.bounding_radius();

    gl::Context& ctx = gl::headless_context();
    std::unique_ptr<gl::MeshBuffer> gpu;
    std::unique_ptr<render::ToonRenderer> toon;
    std::unique_ptr<render::XToonRenderer> xrenderer;
    std::unique_ptr<render::PatternRenderer> prenderer;
    std::unique_ptr<render::PatternAnimator> animator;
    std::unique_ptr<render::PainterlyRenderer> painter;
    std::unique_ptr<render::lines::LineMesh> line_mesh;
    render::lines::LineOptions line_options;
    render::lines::LineWorkspace line_workspace;
    if (patterned && pstyle.line_kinds != 0) {
        line_options.kinds = pstyle.line_kinds;
        line_options.stroke_width = pstyle.line_width;
        line_mesh = std::make_unique<render::lines::LineMesh>(
            objects.empty() ? m : mesh::posed(m, objects.at_frame(0, o.camera.frames)),
            line_options);
    }
    if (painterly) {
        painter = std::make_unique<render::PainterlyRenderer>(m, paint_style, common.seed);
    } else if (patterned) {
        gpu = std::make_unique<gl::MeshBuffer>(m);
        prenderer = std::make_unique<render::PatternRenderer>(pstyle.kind);
        animator = std::make_unique<render::PatternAnimator>(
            m, pstyle, path.at(base, scene::CameraPath::frame_time(0, o.camera.frames), radius),
            width, height, common.seed, objects.at_frame(0, o.camera.frames));
    } else if (xtoon) {
        xrenderer = std::make_unique<render::XToonRenderer>();
        xrenderer->set_mesh(m, xstyle);
    } else {
        gpu = std::make_unique<gl::MeshBuffer>(m);
        toon = std::make_unique<render::ToonRenderer>();
    }
    glm::mat4 prev_view_projection(1.0f);
    Progress progress("render " + fs::path(o.mesh).filename().string(),
                      static_cast<std::size_t>(o.camera.frames));
    nlohmann::json outputs = nlohmann::json::array();
    nlohmann::json sliding = nlohmann::json::array();
    nlohmann::json strokes = nlohmann::json::array();  // painterly: per frame and layer
    scene::Camera prev_cam;
    std::vector<glm::mat4> prev_models;
    for (int i = 0; i < o.camera.frames; ++i) {
        scene::Camera cam =
            path.at(base, scene::CameraPath::frame_time(i, o.camera.frames), radius);
        const std::vector<glm::mat4> models = objects.at_frame(i, o.camera.frames);
        if (!objects.empty()) {
            // Each object placed by its own model matrix (the previous frame's too, for the
            // motion detail map).
            const std::vector<glm::mat4>& before = i > 0 ? prev_models : models;
            if (toon) toon->poses().set(models, before);
            if (xrenderer) xrenderer->poses().set(models, before);
            if (prenderer) prenderer->poses().set(models, before);
            if (painter) painter->set_object_models(models);
        }
        const scene::Style frame_style = with_lights_turned(
            style, o.light_orbit * scene::CameraPath::frame_time(i, o.camera.frames));
        // The motion map compares with the previous frame (none before the first).
        const glm::mat4 view_projection = cam.projection(aspect) * cam.view();
        if (patterned && i > 0) {
            const auto step = animator->advance(prev_cam, cam, prev_models, models);
            nlohmann::json objs = nlohmann::json::array();
            for (std::size_t k = 0; k < step.tracked.size(); ++k)
                objs.push_back({{"object", k},
                                {"name", k < m.object_names.size() ? m.object_names[k] : ""},
                                {"samples_used", step.used[k]},
                                {"tracked", sliding_json(step.tracked[k])},
                                {"shower_door", sliding_json(step.screen[k])},
                                {"no_scale", sliding_json(step.no_scale[k])}});
            sliding.push_back({{"frame", i}, {"objects", objs}});
        }
        image::Image img = painter     ? painter->render(cam, frame_style, width, height, i > 0)
                           : patterned ? prenderer->render(*gpu, cam, frame_style, pstyle,
                                                           animator->frames(), width, height)
                           : xtoon     ? xrenderer->render(cam, frame_style, xstyle, width, height,
                                                       i > 0 ? &prev_view_projection : nullptr)
                                   : toon->render(*gpu, cam, frame_style, shading, width, height);
        if (painter) {
            nlohmann::json layers = nlohmann::json::array();
            for (const auto& st : painter->stats())
                layers.push_back({{"anchors", st.anchors},
                                  {"strokes", st.drawn},
                                  {"appeared", st.appeared},
                                  {"disappeared", st.disappeared},
                                  {"fading_in", st.fading_in},
                                  {"fading_out", st.fading_out},
                                  {"subdivided_triangles", st.subdivided}});
            strokes.push_back({{"frame", i}, {"layers", layers}});
        }
        if (line_mesh) {
            // The lines as strokes over the pattern: rasterised on a transparent canvas, then
            // blended over the frame.
            // Objects moving on their own: the lines of the mesh as posed in this frame.
            if (!objects.empty() && i > 0)
                line_mesh =
                    std::make_unique<render::lines::LineMesh>(mesh::posed(m, models), line_options);
            drawing::Drawing d = render::lines::extract_lines(
                *line_mesh, cam, width, height, line_options, nullptr, &line_workspace);
            for (auto& st : d.strokes)
                for (auto& p : st.samples) p.color = pstyle.line_color;
            drawing::RasterOptions ro;
            ro.width = width;
            ro.height = height;
            ro.background = glm::vec4(0.0f);
            const image::Image lines = drawing::rasterize(d, ro);
            log::verbose("{} line strokes over the pattern", d.strokes.size());
            image::composite_over(img, lines);
        }
        prev_view_projection = view_projection;
        prev_cam = cam;
        prev_models = models;
        std::string p = frame_path(out, i, o.camera.frames);
        image::write_png(p, img);
        outputs.push_back(p);
        progress.advance();
    }
    progress.finish();
    if (!o.report.empty()) {
        // Painterly: the strokes per frame and layer; patterns: the sliding per frame and object.
        nlohmann::json report = {{"mesh", o.mesh}, {"style", o.style}, {"size", {width, height}}};
        if (painterly) {
            report["frames"] = strokes;
        } else {
            report["surface_samples"] = animator->sample_count();
            report["frames"] = sliding;
        }
        write_file_atomic(o.report, report.dump(2) + "\n");
    }
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (common.json) {
        print_json({{"verb", "render"},
                    {"mesh", o.mesh},
                    {"vertices", m.vertex_count()},
                    {"triangles", m.triangle_count()},
                    {"objects", m.object_count()},
                    {"style", o.style},
                    {"shading", style.shading},
                    {"size", {width, height}},
                    {"frames", o.camera.frames},
                    {"outputs", outputs},
                    {"gl_renderer", ctx.renderer()},
                    {"gl_platform", ctx.platform()},
                    {"seconds", secs}});
    } else {
        log::info("wrote {}{} ({} triangles, {:.2f} s)", outputs.front().get<std::string>(),
                  o.camera.frames > 1 ? fmt::format(" … {} frames", o.camera.frames) : "",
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
    std::string presets;
    for (const auto& n : scene::builtin_style_names()) presets += (presets.empty() ? "" : ", ") + n;
    sub->add_option("--style", o->style, "A built-in style (" + presets + ") or a style JSON file")
        ->capture_default_str();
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
    sub->add_option("--samples", o->samples,
                    "Antialiasing samples (1, 2, 4, 8, 16; default from style)");
    add_common(*sub, common);
    return {sub, [o, &common]() { return run_render(*o, common); }};
}

}  // namespace depict::cli
