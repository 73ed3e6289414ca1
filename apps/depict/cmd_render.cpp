// depict render MESH -o OUT.png: toon, Lambert, Phong, X-Toon, dynamic-pattern or painterly
// renderings of a mesh, one frame or an animation along a camera path, objects moving on their
// own.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include "cli.h"
#include "depict/core/background.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/log.h"
#include "depict/core/progress.h"
#include "depict/gl/context.h"
#include "depict/image/io.h"
#include "depict/image/video.h"
#include "depict/mesh/io.h"
#include "depict/render/passes.h"
#include "depict/render/scene_renderer.h"
#include "depict/render/sequence.h"
#include "depict/render/style_renderer.h"
#include "depict/scene/scene_document.h"

namespace depict::cli {
namespace fs = std::filesystem;
namespace {

struct RenderOptions {
    std::string mesh, output, style = "toon", size = "800x600";
    CameraOptions camera;
    MeshInputOptions mesh_input;
    int samples = 0;
    std::string color;             //!< style, material, tint: overrides the style's "color"
    std::string lights = "style";  //!< style, or file: the mesh file's lights
    float crease = 0.0f;
    std::string report;        //!< dynamic patterns: the measured sliding per frame (.json)
    float light_orbit = 0.0f;  //!< degrees the lights turn about the up axis over the frames
    std::string frame_range;   //!< "A:B": only those frames, as one run would make them
    std::string save_state, load_state;
    bool state_only = false;  //!< replay to the range's first frame and save the state, no frames
    std::string passes;       //!< the passes to write beside (or into, EXR) each frame
    int bit_depth = 8;        //!< PNG: 8 or 16 bits a channel
    double fps = 24.0;        //!< video
    int quality = 80;         //!< video
    std::string video_preset = image::VideoOptions{}.preset;  //!< video: encoder speed
    std::string exr_compression = "zip";  //!< EXR: image::parse_exr_compression's names
    std::string on = "1";     //!< stop-motion timing: re-lay the marks every N frames, or auto
    bool list = false;        //!< print what the mesh file holds and render nothing
    CLI::App* sub = nullptr;  //!< to tell the options given from the defaults (scene documents)
};

std::string hex_color(const glm::vec4& linear) {
    return fmt::format("#{:02x}{:02x}{:02x}", image::linear_to_srgb8(linear.r),
                       image::linear_to_srgb8(linear.g), image::linear_to_srgb8(linear.b));
}

const char* light_type(const mesh::FileLight& l) {
    return l.type == mesh::FileLight::Type::Directional ? "directional"
           : l.type == mesh::FileLight::Type::Spot      ? "spot"
                                                        : "point";
}

// render FILE --list: the file as authored — its objects with their materials, the materials,
// the textures and the cameras — the names --camera and styles refer to.
int list_mesh(const RenderOptions& o, const Common& common,
              const scene::SceneDocument* doc = nullptr) {
    const mesh::TriangleMesh m = doc ? scene::load_scene_mesh(*doc, o.mesh_input.checked())
                                     : mesh::load_mesh(o.mesh, o.mesh_input.checked());
    // A scene document: each object's style and layer.
    std::optional<scene::StyleAssignment> styles;
    if (doc) styles = scene::assign_styles(*doc, m);
    auto style_of = [&](std::size_t k) {
        const auto& g = styles->groups[styles->object_group[k]];
        return std::make_pair(styles->style_names[g.style], g.layer);
    };
    std::vector<std::size_t> triangles(std::max<std::size_t>(1, m.object_count()), 0);
    for (const auto& t : m.triangles)
        ++triangles[std::min<std::size_t>(t[0] < m.vertex_object.size() ? m.vertex_object[t[0]] : 0,
                                          triangles.size() - 1)];
    const mesh::MaterialSet none;
    const mesh::MaterialSet& set = m.materials ? *m.materials : none;
    auto wrap_name = [](mesh::Material::Wrap w) {
        return w == mesh::Material::Wrap::Mirror  ? "mirror"
               : w == mesh::Material::Wrap::Clamp ? "clamp"
                                                  : "repeat";
    };
    if (common.json) {
        nlohmann::json objects = nlohmann::json::array(), materials = nlohmann::json::array(),
                       textures = nlohmann::json::array(), cameras = nlohmann::json::array(),
                       lights = nlohmann::json::array();
        for (const auto& l : m.lights) {
            nlohmann::json j = {{"name", l.name},
                                {"type", light_type(l)},
                                {"color", {l.color.r, l.color.g, l.color.b}}};
            if (l.type != mesh::FileLight::Type::Directional)
                j["position"] = {l.position.x, l.position.y, l.position.z};
            if (l.type != mesh::FileLight::Type::Point)
                j["direction"] = {l.direction.x, l.direction.y, l.direction.z};
            if (l.type == mesh::FileLight::Type::Spot)
                j["cone_deg"] = {l.inner_cone_deg, l.outer_cone_deg};
            lights.push_back(j);
        }
        for (std::size_t k = 0; k < m.object_count(); ++k) {
            nlohmann::json obj = {{"name", m.object_names[k]}, {"triangles", triangles[k]}};
            if (const mesh::Material* mat = m.material_of(k)) obj["material"] = mat->name;
            if (styles) {
                obj["style"] = style_of(k).first;
                obj["layer"] = style_of(k).second;
            }
            objects.push_back(obj);
        }
        for (const auto& mat : set.materials) {
            nlohmann::json j = {{"name", mat.name},
                                {"color", hex_color(mat.base_color)},
                                {"opacity", mat.base_color.a}};
            if (mat.texture >= 0)
                j["texture"] = {{"name", set.textures[static_cast<std::size_t>(mat.texture)].name},
                                {"wrap", {wrap_name(mat.wrap_u), wrap_name(mat.wrap_v)}}};
            materials.push_back(j);
        }
        for (const auto& t : set.textures)
            textures.push_back({{"name", t.name}, {"width", t.width}, {"height", t.height}});
        for (std::size_t i = 0; i < m.cameras.size(); ++i) {
            const auto& c = m.cameras[i];
            nlohmann::json j = {{"index", i},
                                {"name", c.name},
                                {"type", c.orthographic ? "orthographic" : "perspective"},
                                {"eye", {c.eye.x, c.eye.y, c.eye.z}},
                                {"direction", {c.direction.x, c.direction.y, c.direction.z}}};
            if (c.orthographic)
                j["half_height"] = c.half_height;
            else
                j["fov_y_deg"] = c.fov_y_deg;
            cameras.push_back(j);
        }
        nlohmann::json animations = nlohmann::json::array();
        if (m.nodes)
            for (std::size_t i = 0; i < m.nodes->animations.size(); ++i) {
                const auto& a = m.nodes->animations[i];
                animations.push_back({{"index", i},
                                      {"name", a.name},
                                      {a.in_frames ? "frames" : "seconds", a.duration},
                                      {"nodes", a.channels.size()}});
            }
        print_json({{"mesh", o.mesh},
                    {"triangles", m.triangle_count()},
                    {"texture_coordinates", !m.corner_uvs.empty()},
                    {"objects", objects},
                    {"materials", materials},
                    {"textures", textures},
                    {"cameras", cameras},
                    {"lights", lights},
                    {"animations", animations}});
        return 0;
    }
    fmt::print("{}: {} triangles, {} objects, {} materials, {} textures, {} cameras, {} lights{}\n",
               o.mesh, m.triangle_count(), m.object_count(), set.materials.size(),
               set.textures.size(), m.cameras.size(), m.lights.size(),
               m.corner_uvs.empty() ? "" : ", texture coordinates");
    fmt::print("objects:\n");
    for (std::size_t k = 0; k < m.object_count(); ++k) {
        const mesh::Material* mat = m.material_of(k);
        fmt::print("  {} '{}' {} triangles{}{}\n", k, m.object_names[k], triangles[k],
                   mat ? ", material '" + mat->name + "'" : std::string(),
                   styles
                       ? fmt::format(", style '{}' layer {}", style_of(k).first, style_of(k).second)
                       : std::string());
    }
    if (!set.materials.empty()) fmt::print("materials:\n");
    for (std::size_t i = 0; i < set.materials.size(); ++i) {
        const auto& mat = set.materials[i];
        std::string tex;
        if (mat.texture >= 0)
            tex = fmt::format(", texture '{}' ({}, {})",
                              set.textures[static_cast<std::size_t>(mat.texture)].name,
                              wrap_name(mat.wrap_u), wrap_name(mat.wrap_v));
        fmt::print("  {} '{}' {}{}{}\n", i, mat.name, hex_color(mat.base_color),
                   mat.base_color.a < 1.0f ? fmt::format(" opacity {:.2f}", mat.base_color.a)
                                           : std::string(),
                   tex);
    }
    if (!set.textures.empty()) fmt::print("textures:\n");
    for (std::size_t i = 0; i < set.textures.size(); ++i)
        fmt::print("  {} '{}' {}x{}\n", i, set.textures[i].name, set.textures[i].width,
                   set.textures[i].height);
    if (!m.cameras.empty()) fmt::print("cameras:\n");
    for (std::size_t i = 0; i < m.cameras.size(); ++i)
        fmt::print("  {}\n", describe_camera(m.cameras[i], i));
    if (!m.lights.empty()) fmt::print("lights:\n");
    for (std::size_t i = 0; i < m.lights.size(); ++i) {
        const auto& l = m.lights[i];
        std::string where;
        if (l.type != mesh::FileLight::Type::Directional)
            where += fmt::format(" at {:g},{:g},{:g}", l.position.x, l.position.y, l.position.z);
        if (l.type != mesh::FileLight::Type::Point)
            where += fmt::format(" toward {:.3f},{:.3f},{:.3f}", l.direction.x, l.direction.y,
                                 l.direction.z);
        if (l.type == mesh::FileLight::Type::Spot)
            where += fmt::format(", cone {:.1f}° (full from {:.1f}°)", l.outer_cone_deg,
                                 l.inner_cone_deg);
        fmt::print("  {} '{}' {}{}\n", i, l.name, light_type(l), where);
    }
    if (m.nodes && !m.nodes->animations.empty()) fmt::print("animations:\n");
    for (std::size_t i = 0; m.nodes && i < m.nodes->animations.size(); ++i)
        fmt::print("  {}\n", scene::describe_animation(m.nodes->animations[i], i));
    return 0;
}

// What -o names: frames as PNG or EXR files, or one video file.
enum class OutputKind { Png, Exr, Video };

OutputKind output_kind(const std::string& output) {
    std::string ext = fs::path(output).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".png") return OutputKind::Png;
    if (ext == ".exr") return OutputKind::Exr;
    if (image::is_video_path(output)) return OutputKind::Video;
    throw InputError(output, 0,
                     "output must be a .png or .exr file (a frame each) or a .mp4, .webm, .gif "
                     "or .apng video");
}

int run_render(const RenderOptions& given_options, Common& common) {
    // A scene document (scene/scene_document.h): the meshes, a style per object, the shot.
    std::optional<scene::SceneDocument> doc;
    RenderOptions o = given_options;
    if (o.mesh.rfind("builtin:", 0) != 0 && scene::is_scene_document(o.mesh)) {
        doc = scene::load_scene_document(o.mesh);
        adopt_scene_document(
            *doc, [&](const char* opt) { return given_option(*o.sub, opt); }, o.size, common.seed,
            o.camera, o.fps, o.lights, &o.frame_range);
    }
    if (o.list) {
        if (!o.output.empty()) throw InputError("--list prints what the file holds: give no -o");
        return list_mesh(o, common, doc ? &*doc : nullptr);
    }
    if (o.output.empty()) throw InputError("-o/--output is required (or --list)");
    auto t0 = std::chrono::steady_clock::now();
    fs::path out(o.output);
    const OutputKind kind = output_kind(o.output);
    if (o.bit_depth != 8 && o.bit_depth != 16)
        throw InputError("--bit-depth must be 8 or 16 (bits a channel of a PNG)");
    if (o.bit_depth != 8 && kind != OutputKind::Png)
        throw InputError("--bit-depth is for PNG output (EXR is half float, video 8-bit)");
    if (kind == OutputKind::Video && !o.passes.empty())
        throw InputError(
            "--passes writes files per frame: give -o a .exr (one multi-layer file a frame) or "
            ".png (a PNG a pass) name");
    if (kind == OutputKind::Video && (o.state_only))
        throw InputError("--state-only draws no frame: there is no video to encode");
    image::ExrOptions exr;
    exr.compression = image::parse_exr_compression(o.exr_compression);
    if (o.exr_compression != "zip" && kind != OutputKind::Exr)
        throw InputError("--exr-compression is for .exr output");
    image::VideoOptions video;
    video.fps = o.fps;
    video.quality = o.quality;
    video.preset = o.video_preset;
    video.check();
    if (kind == OutputKind::Video) image::require_ffmpeg(out);
    CameraOptions camera = o.camera;  // --animation's frames come with the mesh (adopt)
    camera.fps = o.fps;
    camera.validate();
    const render::Timing timing = render::Timing::parse(o.on);
    auto [width, height] = parse_size(o.size);
    check_output_folder(o.output);
    check_output(o.report, {".json"}, "--report");

    // Validate every input before any GL work or output. Every file read is protected from
    // being overwritten (core/file.h).
    // The styles: --style's, or the scene document's (each adjusted by --samples and --color).
    // (Before reading the mesh: a bad style costs nothing.)
    const std::vector<scene::Style> styles =
        run_styles(doc ? &*doc : nullptr, o.style, o.samples, o.color, "--", false);
    // The style of the reports and passes: the only one (checked once the objects have theirs).
    scene::Style style = styles[doc ? doc->default_style : 0];
    if (o.lights != "style" && o.lights != "file")
        throw InputError("--lights " + o.lights +
                         ": give style (the style's lights) or file (the "
                         "mesh file's)");
    auto measures = [](const scene::Style& s) {
        return render::is_pattern_renderer(s.shading) || render::is_painterly_renderer(s.shading);
    };
    auto check_report = [&](bool measured) {
        if (!o.report.empty() && !measured)
            throw InputError(
                "--report measures the sliding of dynamic patterns or the strokes of a painting: "
                "it needs a halftone, hatching, paper or painterly style");
    };
    if (!doc) check_report(measures(style));  // a scene's objects have theirs once it is read
    if (!(std::abs(o.light_orbit) <= 36000.0f))
        throw InputError("--light-orbit must be a number of degrees in [-36000, 36000]");
    if (!(o.crease >= 0.0f && o.crease <= 180.0f))
        throw InputError("--crease-angle must be in [0, 180] degrees");
    // (Checked again once the mesh gives an animation its frames.)
    if (!o.frame_range.empty() && camera.animation.empty())
        render::FrameRange::parse(o.frame_range, camera.frames);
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
    mesh::TriangleMesh m = doc ? scene::load_scene_mesh(*doc, o.mesh_input.checked())
                               : mesh::load_mesh(o.mesh, o.mesh_input.checked());
    scene::StyleAssignment assignment = assign_scene_styles(doc ? &*doc : nullptr, m, styles);
    const bool several = assignment.styles.size() > 1 || assignment.groups.size() > 1;
    if (several && !o.passes.empty())
        throw InputError(o.mesh, 0,
                         fmt::format("--passes is for one style, and this scene draws its objects "
                                     "in {} styles: render them one style at a time for passes",
                                     assignment.styles.size()));
    if (!several) style = assignment.styles.front();
    // --report: each style's that measures something (patterns' sliding, painterly strokes).
    std::vector<bool> reported;
    for (const auto& s : assignment.styles) reported.push_back(measures(s));
    check_report(std::find(reported.begin(), reported.end(), true) != reported.end());
    const std::vector<std::string> passes =
        o.passes.empty() ? std::vector<std::string>{}
                         : render::select_passes(o.passes, render::pass_names(style));
    camera.adopt(m);
    const render::FrameRange range = o.frame_range.empty()
                                         ? render::FrameRange{0, camera.frames - 1}
                                         : render::FrameRange::parse(o.frame_range, camera.frames);
    if (o.lights == "file") {
        style.lights = scene::lights_from_file(m);
        for (auto& s : assignment.styles) s.lights = style.lights;
    }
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
    scene::Shot shot = camera.shot(m, aspect, o.light_orbit);
    // --state-only: the state before the range's first frame, no frame drawn.
    const int last = o.state_only ? range.first - 1 : range.last;
    // A video is one file; frames are a file each (and a PNG a pass beside them).
    const int frame_files = kind == OutputKind::Video ? 1 : camera.frames;
    if (kind == OutputKind::Video)
        check_not_input(out);
    else
        for (int i = range.first; i <= last; ++i) {
            const std::string p = frame_path(out, i, frame_files);
            check_not_input(p);
            if (kind == OutputKind::Png)
                for (const std::string& name : passes)
                    check_not_input(render::pass_png_path(p, name));
        }
    if (!o.report.empty()) check_not_input(o.report);
    if (!o.save_state.empty()) check_not_input(o.save_state);

    // On twos: a state is saved before a key frame (a held frame needs its key's marks).
    const std::vector<bool> keys = render::key_frames(shot, m, timing, width, height);
    const int saved_at = last + 1;
    if (!o.save_state.empty() && saved_at < camera.frames &&
        !keys[static_cast<std::size_t>(saved_at)])
        throw InputError(o.save_state, 0,
                         fmt::format("--save-state: frame {} holds the marks of an earlier key "
                                     "frame (--on {}): end the range before a key frame",
                                     saved_at, timing.describe()));
    gl::Context& ctx = gl::headless_context();
    render::SceneRenderer sequence(m, assignment, common.seed, width, height, shot, timing);
    const int replayed = sequence.start_at(range.first, o.load_state);
    Progress progress("render " + fs::path(o.mesh).filename().string(),
                      static_cast<std::size_t>(replayed + last - range.first + 1));
    const double replay_secs = sequence.replay_to(range.first, &progress);
    nlohmann::json outputs = nlohmann::json::array();
    // Per style: painterly, the strokes per frame and layer; patterns, the sliding per frame.
    std::vector<nlohmann::json> report_frames(assignment.styles.size(), nlohmann::json::array());
    nlohmann::json pass_files = nlohmann::json::array();
    std::unique_ptr<image::VideoWriter> encoder;
    if (kind == OutputKind::Video && last >= range.first)
        encoder = std::make_unique<image::VideoWriter>(out, width, height, video);
    // Frame k is encoded and written on a thread of its own while frame k + 1 is drawn (the
    // same bytes, written as before): two sets of passes in turn, the one being written left
    // alone until its job is done (BackgroundJob::run waits for it before the next starts).
    render::FramePasses frame_passes[2];
    std::vector<std::vector<std::string>> frame_pass_files(
        static_cast<std::size_t>(std::max(0, last - range.first + 1)));
    BackgroundJob writer;
    for (int i = range.first; i <= last; ++i) {
        const auto nth = static_cast<std::size_t>(i - range.first);
        render::FramePasses& fp = frame_passes[nth % 2];
        image::Image img = sequence.render_next(passes.empty() ? nullptr : &fp);
        for (std::size_t k = 0; k < assignment.styles.size(); ++k) {
            if (!reported[k]) continue;
            const render::FrameStats& st = sequence.sequence(k).stats();
            nlohmann::json& frames = report_frames[k];
            // On twos a held frame re-lays nothing: its marks are the key frame's.
            if (render::is_painterly_renderer(assignment.styles[k].shading))
                frames.push_back(
                    {{"frame", i}, {"held", st.held}, {"layers", render::painterly_report(st)}});
            else if (st.tracked)
                frames.push_back(
                    {{"frame", i}, {"objects", render::sliding_report(st, m.object_names)}});
            else if (st.held)
                frames.push_back({{"frame", i}, {"held", true}});
        }
        if (encoder) {
            encoder->add(img);
        } else {
            std::string p = frame_path(out, i, frame_files);
            outputs.push_back(p);
            const float far = sequence.shot().camera(i).far_plane;
            const render::FramePasses* drawn = &fp;
            writer.run([&, p, far, nth, drawn, picture = std::move(img)] {
                if (kind == OutputKind::Exr) {
                    render::write_exr_frame(p, picture, *drawn, passes, exr);
                } else {
                    image::write_png(p, picture, o.bit_depth);
                    if (!passes.empty())
                        frame_pass_files[nth] =
                            render::write_png_passes(p, *drawn, passes, o.bit_depth, far);
                }
            });
        }
        progress.advance();
    }
    writer.wait();
    for (const auto& files : frame_pass_files)
        for (const std::string& f : files) pass_files.push_back(f);
    if (encoder) {
        encoder->finish();
        outputs.push_back(out.string());
    }
    progress.finish();
    if (!o.save_state.empty()) sequence.save_state(o.save_state);
    if (!o.report.empty()) {
        // Painterly: the strokes per frame and layer; patterns: the sliding per frame and object.
        nlohmann::json report = {{"mesh", o.mesh},
                                 {"style", o.style},
                                 {"size", {width, height}},
                                 {"on", timing.describe()}};
        auto style_report = [&](std::size_t k, nlohmann::json& into) {
            if (!render::is_painterly_renderer(assignment.styles[k].shading))
                into["surface_samples"] = sequence.sequence(k).renderer().surface_samples();
            into["frames"] = report_frames[k];
        };
        if (!several) {
            style_report(0, report);
        } else {
            // A scene: each measured style's report under its name.
            report["styles"] = nlohmann::json::array();
            for (std::size_t k = 0; k < assignment.styles.size(); ++k) {
                if (!reported[k]) continue;
                nlohmann::json r = {{"name", assignment.style_names[k]},
                                    {"shading", assignment.styles[k].shading}};
                style_report(k, r);
                report["styles"].push_back(r);
            }
        }
        write_file_atomic(o.report, report.dump(2) + "\n");
    }
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    nlohmann::json key_list = nlohmann::json::array();
    for (std::size_t i = 0; i < keys.size(); ++i)
        if (keys[i]) key_list.push_back(i);
    if (common.json) {
        print_json(
            {{"verb", "render"},
             {"mesh", o.mesh},
             {"vertices", m.vertex_count()},
             {"triangles", m.triangle_count()},
             {"objects", m.object_count()},
             {"style", o.style},
             {"shading", style.shading},
             {"styles", assignment.style_names},
             {"size", {width, height}},
             {"frames", camera.frames},
             {"frame_range", {range.first, range.last}},
             {"replayed_frames", replayed},
             {"replay_seconds", replay_secs},
             {"outputs", outputs},
             {"passes", passes},
             {"on", timing.describe()},
             {"key_frames", key_list},
             {"pass_files", pass_files},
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
                    "index.js), builtin:sphere|torus|cube|pair|terrain[:CELLS], or a scene "
                    "document (.json: meshes, a style per object, the shot; docs/scenes.md)")
        ->required();
    sub->add_option("-o,--output", o->output,
                    "Output: .png or .exr (OUT_0000.png … when --frames > 1; EXR: linear half "
                    "float, premultiplied), or the whole sequence as a .mp4, .webm, .gif or "
                    ".apng video (encoded by ffmpeg)");
    sub->add_flag("--list", o->list,
                  "Print what the mesh file holds — its objects and their materials, the "
                  "materials (colour, texture), textures, cameras (the names --camera takes) and "
                  "lights "
                  "— and render nothing (--json: as JSON)");
    sub->add_option("--passes", o->passes,
                    "Also write the frame's passes for compositing: all, or names and groups "
                    "separated by commas — surface, marks, strokes (strokes1 …), lines "
                    "(lines_silhouette …), depth, normal, object, motion, tone, highlight, "
                    "detail; color, data. Into the .exr as layers, or beside the .png as "
                    "OUT.NAME.png (docs/render.md)");
    sub->add_option("--bit-depth", o->bit_depth, "PNG bits a channel: 8 or 16")
        ->capture_default_str();
    sub->add_option("--exr-compression", o->exr_compression,
                    "EXR: zip (lossless, smallest), none or rle (fastest to write), zips, piz, "
                    "or dwaa (lossy, small)")
        ->capture_default_str();
    sub->add_option("--fps", o->fps, "Frames per second: a video's, and --animation's")
        ->capture_default_str();
    sub->add_option("--quality", o->quality,
                    "Video: 0–100, the encoder's constant quality (MP4, WebM)")
        ->capture_default_str();
    sub->add_option("--video-preset", o->video_preset,
                    "Video: encoder speed, ultrafast … veryslow (x264's presets; WebM the "
                    "matching libvpx speed): slower makes smaller files")
        ->capture_default_str();
    sub->add_option("--style", o->style, style_option_help())->capture_default_str();
    sub->add_option("--size", o->size, "Image size WIDTHxHEIGHT")->capture_default_str();
    o->camera.add_to(*sub, false);  // render's --fps is the video's and the animation's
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
    sub->add_option("--on", o->on,
                    "Stop-motion timing: the camera and objects move every frame but the marks "
                    "(painterly strokes, pattern frames, lines, the X-Toon motion map) are "
                    "re-laid every N frames (1–8) and held between; auto: re-laid once the "
                    "surface has slipped 3 pixels, held at most 4 frames; a list for the shots "
                    "of a sequence, each later one with its first frame: 2,1@48,auto@96")
        ->capture_default_str();
    sub->add_option("--lights", o->lights,
                    "Which lights: style (the style's) or file (the mesh file's directional, "
                    "point and spot lights, in world space, the first the key light)")
        ->capture_default_str();
    sub->add_option("--samples", o->samples,
                    "Antialiasing samples (1, 2, 4, 8, 16; default from style)");
    sub->add_option("--color", o->color,
                    "Where the surface colour comes from (default from the style's \"color\"): "
                    "style, its own colours; material, the mesh file's materials (base colour and "
                    "texture) shaded by the style's tones; tint, the style's colours times the "
                    "materials'");
    add_common(*sub, common, /*with_seed=*/true);
    o->sub = sub;
    return {sub, [o, &common]() { return run_render(*o, common); }};
}

}  // namespace depict::cli
