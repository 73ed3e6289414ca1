#include "cli.h"

#include <fmt/format.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>

#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/log.h"
#include "depict/drawing/scap.h"
#include "depict/image/io.h"
#include "depict/render/style_renderer.h"
#include "depict/scene/style.h"

namespace depict::cli {

std::pair<int, int> parse_size(const std::string& s, const char* option) {
    auto x = s.find_first_of("xX");
    auto bad = [&] {
        return InputError(std::string(option) + ": expected WIDTHxHEIGHT (1 to 16384 each), got '" +
                          s + "'");
    };
    if (x == std::string::npos) throw bad();
    try {
        std::size_t a = 0, b = 0;
        int w = std::stoi(s.substr(0, x), &a);
        int h = std::stoi(s.substr(x + 1), &b);
        if (a != x || b != s.size() - x - 1 || w < 1 || h < 1 || w > 16384 || h > 16384)
            throw bad();
        return {w, h};
    } catch (const InputError&) {
        throw;
    } catch (const std::exception&) {
        throw bad();
    }
}

std::string frame_path(const std::filesystem::path& out, int i, int n) {
    if (n <= 1) return out.string();
    return (out.parent_path() /
            fmt::format("{}_{:04d}{}", out.stem().string(), i, out.extension().string()))
        .string();
}

glm::vec3 parse_view(const std::string& s) {
    glm::vec3 v;
    char tail = 0;
    if (std::sscanf(s.c_str(), "%f,%f,%f%c", &v.x, &v.y, &v.z, &tail) != 3 ||
        !(glm::length(v) > 0.0f) || !std::isfinite(glm::length(v)))
        throw InputError("--view: expected X,Y,Z (a direction toward the model), got '" + s + "'");
    return v;
}

void MeshInputOptions::add_to(CLI::App& sub) {
    sub.add_option("--max-triangles", max_triangles,
                   "Largest mesh accepted (triangles); a larger file is refused before it is "
                   "copied")
        ->capture_default_str();
    sub.add_option("--mesh-timeout", limits.seconds_per_100mb,
                   "Seconds the mesh reader may take per 100 MB of file; past it the file is "
                   "refused as not readable")
        ->capture_default_str();
}

mesh::MeshLimits MeshInputOptions::checked() const {
    if (max_triangles < 1)
        throw InputError("--max-triangles must be at least 1, got " +
                         std::to_string(max_triangles));
    mesh::MeshLimits l = limits;
    l.max_triangles = static_cast<std::size_t>(max_triangles);
    if (!(limits.seconds_per_100mb > 0.0) || !std::isfinite(limits.seconds_per_100mb) ||
        limits.seconds_per_100mb > 86400.0)
        throw InputError("--mesh-timeout must be in (0, 86400] seconds, got " +
                         std::to_string(limits.seconds_per_100mb));
    return l;
}

void CameraOptions::add_to(CLI::App& sub, bool with_fps) {
    frames_option =
        sub.add_option("--frames", frames,
                       "Number of frames along the camera path (with --animation: as many as "
                       "the animation lasts unless given)")
            ->capture_default_str();
    sub.add_option("--animation", animation,
                   "Play a keyframe animation of the mesh file (glTF, Collada, FBX, 3DS …), by "
                   "name or index: its objects (and its camera, with --camera) move as its keys "
                   "say (render --list shows them)");
    if (with_fps)
        sub.add_option("--fps", fps, "--animation: frames per second")->capture_default_str();
    sub.add_option("--animation-start", animation_start,
                   "--animation: its time at frame 0, in seconds (the file's frames for a file "
                   "that states no rate)")
        ->capture_default_str();
    sub.add_option("--camera-path", path,
                   "Camera motion: orbit:DEG[,ELEV] pan:DX,DY zoom:F dolly:F roll:DEG "
                   "keyframes:FILE.json, joined with '+' (default orbit:360 for several frames "
                   "without --object-motion)");
    sub.add_option("--object-motion", object_motion,
                   "Objects moving on their own over the frames: OBJECT:spin:DEG[,AXIS] "
                   "OBJECT:move:DX,DY,DZ OBJECT:scale:F, joined with '+' (OBJECT an id or *)");
    view_option =
        sub.add_option("--view", view, "Direction from the camera toward the model, X,Y,Z");
    fov_option =
        sub.add_option("--fov", fov, "Vertical field of view in degrees")->capture_default_str();
    sub.add_option("--camera", camera,
                   "A camera the mesh file defines (glTF, Collada, FBX, …), by name or index, "
                   "instead of the automatic framing: its position, direction, field of view "
                   "and clip planes (a wrong name lists the file's cameras)");
    sub.add_flag("--orthographic", orthographic,
                 "Frame the model with an orthographic view (parallel rays along --view) "
                 "instead of a perspective one");
}

void CameraOptions::validate() const {
    if (frames < 1 || frames > 100000) throw InputError("--frames must be in [1, 100000]");
    if (!(fov > 1.0f && fov < 170.0f)) throw InputError("--fov must be in (1, 170) degrees");
    if (!camera.empty() &&
        ((view_option && view_option->count() > 0) || (fov_option && fov_option->count() > 0)))
        throw InputError(
            "--camera takes the file camera's direction and field of view: "
            "give --view and --fov only without it");
    if (!(fps > 0.0 && fps <= 1000.0)) throw InputError("--fps must be in (0, 1000]");
    if (!(animation_start >= 0.0 && animation_start <= 1e6))
        throw InputError("--animation-start must be in [0, 1e6] seconds");
    if (orthographic && !camera.empty())
        throw InputError("--orthographic frames the model itself: give it without --camera");
    if (orthographic && fov_option && fov_option->count() > 0)
        throw InputError("--orthographic has no field of view: give --fov only without it");
    try {
        scene::ObjectMotion::parse(object_motion, std::numeric_limits<std::uint32_t>::max());
    } catch (const InputError& e) {
        throw InputError("--object-motion: " + e.reason());
    }
}

ObjectAnimation CameraOptions::object_animation(const mesh::TriangleMesh& mesh) const {
    ObjectAnimation a;
    try {
        a.motion = scene::ObjectMotion::parse(object_motion, mesh.object_count());
    } catch (const InputError& e) {
        throw InputError("--object-motion: " + e.reason());
    }
    for (const auto& b : mesh::object_bounds(mesh)) a.centres.push_back(b.center());
    a.radius = mesh.bounding_radius();
    a.file = file_animation;
    return a;
}

std::vector<glm::mat4> ObjectAnimation::at_frame(int i, int n) const {
    return scene::object_models(motion, centres, radius, file.get(), i, n);
}

void CameraOptions::adopt(const mesh::TriangleMesh& mesh) {
    if (animation.empty()) return;
    file_animation = std::make_shared<scene::FileAnimation>(
        mesh.nodes, scene::find_animation(mesh, animation), fps, animation_start);
    if (!frames_given && !(frames_option && frames_option->count() > 0))
        frames = file_animation->frame_count();
}

scene::CameraPath CameraOptions::camera_path(bool other_motion) const {
    // Several frames and nothing else moving: the camera turns round the model.
    return scene::CameraPath::parse(path.empty() && frames > 1 && object_motion.empty() &&
                                            animation.empty() && !other_motion
                                        ? "orbit:360"
                                        : path);
}

bool given_option(const CLI::App& sub, const char* name) {
    const CLI::Option* o = sub.get_option_no_throw(name);
    return o && o->count() > 0;
}

void adopt_scene_document(const scene::SceneDocument& d,
                          const std::function<bool(const char*)>& given, std::string& size,
                          std::uint64_t& seed, CameraOptions& c, double& fps, std::string& lights,
                          std::string* frame_range) {
    if (given("--style"))
        throw InputError(d.file, 0,
                         "the scene document gives the styles (\"styles\", \"objects\"): "
                         "--style is for a mesh file");
    if (d.size && !given("--size")) size = fmt::format("{}x{}", d.size->first, d.size->second);
    if (d.seed && !given("--seed")) seed = *d.seed;
    if (!given("--camera") && !given("--view") && !given("--fov") && !given("--orthographic")) {
        c.camera = d.camera;
        if (d.view) c.view = fmt::format("{},{},{}", d.view->x, d.view->y, d.view->z);
        if (d.fov) c.fov = *d.fov;
        c.orthographic = d.orthographic;
    }
    if (!d.path.empty() && !given("--camera-path")) c.path = d.path;
    if (!d.object_motion.empty() && !given("--object-motion")) c.object_motion = d.object_motion;
    if (!d.animation.empty() && !given("--animation")) c.animation = d.animation;
    if (d.animation_start && !given("--animation-start")) c.animation_start = *d.animation_start;
    if (d.frames && !given("--frames")) {
        c.frames = *d.frames;
        c.frames_given = true;
    }
    if (d.fps && !given("--fps")) fps = *d.fps;
    if (!d.lights.empty() && !given("--lights")) lights = d.lights;
    if (frame_range && !d.frame_range.empty() && !given("--frame-range"))
        *frame_range = d.frame_range;
}

std::vector<scene::Style> run_styles(const scene::SceneDocument* doc, const std::string& style,
                                     int samples, const std::string& color, const char* dashes,
                                     bool in_documents) {
    std::vector<scene::Style> styles;
    if (doc)
        for (const auto& s : doc->styles) styles.push_back(s.style);
    else
        styles.push_back(scene::load_style(style));
    if (samples < 0 || samples > 16 || (samples & (samples - 1)))
        throw InputError(std::string(dashes) + "samples must be 1, 2, 4, 8 or 16");
    const scene::ColorSource source =
        color.empty() ? scene::ColorSource::Style
                      : scene::color_source_named(color, std::string(dashes) + "color");
    // A scene's one background, and its JSON as written (re-read, it gives the same colour).
    nlohmann::json background;
    if (doc)
        background = !doc->background_json.is_null()
                         ? doc->background_json
                         : styles[doc->default_style].doc.value("background", nlohmann::json());
    const glm::vec4 background_color =
        doc ? doc->background.value_or(styles[doc->default_style].background) : glm::vec4(0.0f);
    for (std::size_t i = 0; i < styles.size(); ++i) {
        scene::Style& s = styles[i];
        if (samples > 0) {
            s.samples = samples;
            if (in_documents) s.doc["samples"] = samples;
        }
        if (!color.empty()) {
            s.color = source;
            if (in_documents) s.doc["color"] = color;
        }
        if (doc) {
            s.background = background_color;
            if (in_documents && background.is_null())
                s.doc.erase("background");
            else if (in_documents)
                s.doc["background"] = background;
        }
        check_scene_style(doc, i, s);
    }
    return styles;
}

void check_scene_style(const scene::SceneDocument* doc, std::size_t i, const scene::Style& style) {
    try {
        render::check_style(style);
    } catch (const InputError& e) {
        if (!doc) throw;
        throw InputError(doc->file, 0,
                         "styles." + doc->styles[i].name + ": " +
                             (e.file() == doc->file ? e.reason() : std::string(e.what())));
    }
}

scene::StyleAssignment assign_scene_styles(const scene::SceneDocument* doc,
                                           const mesh::TriangleMesh& mesh,
                                           const std::vector<scene::Style>& styles) {
    if (!doc) return scene::single_style(styles.front(), mesh.object_count());
    scene::StyleAssignment a = scene::assign_styles(*doc, mesh);
    for (std::size_t k = 0; k < a.styles.size(); ++k)  // in the order assign_styles keeps
        for (std::size_t i = 0; i < doc->styles.size(); ++i)
            if (doc->styles[i].name == a.style_names[k]) a.styles[k] = styles[i];
    return a;
}

std::string describe_camera(const mesh::FileCamera& c, std::size_t index) {
    return fmt::format("{} '{}' {}", index, c.name,
                       c.orthographic ? std::string("orthographic")
                                      : fmt::format("perspective {:.1f}°", c.fov_y_deg));
}

namespace {

// The file's camera named (or numbered) `which`.
std::size_t file_camera_index(const mesh::TriangleMesh& mesh, const std::string& which) {
    const auto& cams = mesh.cameras;
    if (cams.empty()) throw InputError("--camera " + which + ": the mesh file defines no camera");
    std::size_t k = cams.size();
    for (std::size_t i = 0; i < cams.size(); ++i)
        if (cams[i].name == which) k = i;
    if (k == cams.size() && !which.empty() &&
        std::all_of(which.begin(), which.end(), [](unsigned char ch) { return std::isdigit(ch); }))
        k = which.size() < 10 ? static_cast<std::size_t>(std::stoul(which)) : cams.size();
    if (k >= cams.size()) {
        std::string list;
        for (std::size_t i = 0; i < cams.size(); ++i)
            list += (i ? ", " : "") + describe_camera(cams[i], i);
        throw InputError("--camera " + which +
                         ": the mesh file has no such camera (its cameras: " + list + ")");
    }
    return k;
}

// That camera as a depict camera looking at `extent` (the mesh, or what its animation sweeps).
scene::Camera file_camera(const mesh::TriangleMesh& mesh, const std::string& which,
                          const mesh::TriangleMesh& extent) {
    const auto& cams = mesh.cameras;
    const std::size_t k = file_camera_index(mesh, which);
    try {
        return scene::camera_from_file(cams[k], extent);
    } catch (const InputError& e) {
        throw InputError(
            fmt::format("--camera {}: camera {} '{}': {}", which, k, cams[k].name, e.reason()));
    }
}

// What an animation sweeps: the corners of each object's box at every frame, for the framing
// and the clip planes to hold the whole shot.
mesh::TriangleMesh swept(const mesh::TriangleMesh& mesh, const scene::FileAnimation& animation,
                         int frames) {
    const std::vector<mesh::Bounds> boxes = mesh::object_bounds(mesh);
    mesh::TriangleMesh out;
    for (int i = 0; i < frames; ++i) {
        const std::vector<glm::mat4> models = animation.object_models(animation.time(i));
        // A deforming object's box where its vertices are (its fitted similarity's box of the
        // rest need not hold them).
        const auto pose = animation.deformed(animation.time(i));
        std::vector<mesh::Bounds> deformed(boxes.size());
        std::vector<char> seen(boxes.size(), 0);
        if (pose && pose->world.size() == mesh.positions.size())
            for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
                const std::uint32_t k = v < mesh.vertex_object.size() ? mesh.vertex_object[v] : 0;
                if (k >= deformed.size() || !pose->deforms[k]) continue;
                const glm::vec3& p = pose->world[v];
                deformed[k].min = seen[k] ? glm::min(deformed[k].min, p) : p;
                deformed[k].max = seen[k] ? glm::max(deformed[k].max, p) : p;
                seen[k] = 1;
            }
        for (std::size_t k = 0; k < boxes.size(); ++k)
            for (int c = 0; c < 8; ++c) {
                if (pose && k < pose->deforms.size() && pose->deforms[k]) {
                    const mesh::Bounds& b = deformed[k];
                    out.positions.emplace_back((c & 1) ? b.max.x : b.min.x,
                                               (c & 2) ? b.max.y : b.min.y,
                                               (c & 4) ? b.max.z : b.min.z);
                    continue;
                }
                const glm::vec3 p((c & 1) ? boxes[k].max.x : boxes[k].min.x,
                                  (c & 2) ? boxes[k].max.y : boxes[k].min.y,
                                  (c & 4) ? boxes[k].max.z : boxes[k].min.z);
                out.positions.push_back(glm::vec3(
                    (k < models.size() ? models[k] : glm::mat4(1.0f)) * glm::vec4(p, 1.0f)));
            }
    }
    return out;
}

// The camera at time 0 of `o` for `mesh`, framing `extent` (the mesh, or what its animation
// sweeps).
scene::Camera framed(const CameraOptions& o, const mesh::TriangleMesh& mesh,
                     const mesh::TriangleMesh& extent, float aspect) {
    if (!o.camera.empty()) return file_camera(mesh, o.camera, extent);
    if (o.pose) return scene::camera_from_file(*o.pose, extent);
    const glm::vec3 direction =
        o.view.empty() ? glm::vec3(-0.35f, -0.35f, -1.0f) : parse_view(o.view);
    return scene::frame_model(extent, aspect, direction, o.fov, 1.08f, o.orthographic);
}

}  // namespace

scene::Camera CameraOptions::base(const mesh::TriangleMesh& mesh, float aspect) const {
    if (!file_animation) return framed(*this, mesh, mesh, aspect);
    return framed(*this, mesh, swept(mesh, *file_animation, frames), aspect);
}

scene::Shot CameraOptions::shot(const mesh::TriangleMesh& mesh, float aspect,
                                float light_orbit_deg) const {
    scene::Shot s;
    s.frames = frames;
    s.path = camera_path(light_orbit_deg != 0.0f);
    // A deforming mesh's animation skins and morphs this mesh (its vertices as the renderers
    // hold them, crease splits included).
    const std::shared_ptr<const scene::FileAnimation> played =
        file_animation ? file_animation->deforming(mesh) : nullptr;
    // The extent swept once, for the framing and the clip planes (the mesh when nothing is keyed).
    mesh::TriangleMesh sweep;
    if (played) sweep = swept(mesh, *played, frames);
    const mesh::TriangleMesh& extent = played ? sweep : mesh;
    s.base = framed(*this, mesh, extent, aspect);
    s.radius = extent.bounding_radius();
    s.model_centre = extent.bounds().center();
    const ObjectAnimation a = object_animation(mesh);
    s.motion = a.motion;
    s.centres = a.centres;
    s.light_orbit_deg = light_orbit_deg;
    s.animation = played;
    if (!camera.empty() && file_animation)
        s.file_camera = mesh.cameras[file_camera_index(mesh, camera)];
    return s;
}

void check_output_folder(const std::string& path) {
    const std::filesystem::path p(path);
    const std::filesystem::path dir =
        p.parent_path().empty() ? std::filesystem::path(".") : p.parent_path();
    if (!std::filesystem::is_directory(dir))
        throw InputError(path, 0, "output folder " + dir.string() + " does not exist");
}

void check_output(const std::string& path, std::initializer_list<const char*> extensions,
                  const char* what) {
    if (path.empty()) return;
    const std::string ext = std::filesystem::path(path).extension().string();
    for (const char* e : extensions)
        if (ext == e) {
            check_output_folder(path);
            return;
        }
    std::string list;
    for (const char* e : extensions) list += std::string(list.empty() ? "" : " or ") + e;
    throw InputError(path, 0, std::string(what) + " must be " + list);
}

void check_drawing_output(const std::string& path, const char* what) {
    if (path.empty()) throw InputError(path, 0, std::string(what) + " must be .svg or .png");
    check_output(path, {".svg", ".png"}, what);
}

drawing::Drawing read_drawing_input(const std::string& path) {
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".scap") return drawing::read_scap(path);
    if (ext == ".svg") {
        drawing::SvgReadOptions o;
        o.fills = drawing::FillRule::Outline;
        return drawing::read_svg(path, o);
    }
    throw InputError(path, 0, "unsupported drawing format '" + ext + "' (reads .svg, .scap)");
}

void write_drawing(const std::string& path, const drawing::Drawing& d, drawing::WidthStyle style,
                   const drawing::RasterOptions& raster) {
    if (std::filesystem::path(path).extension() == ".svg")
        write_file_atomic(path, drawing::write_svg(d, style));
    else
        image::write_png(path, drawing::rasterize(d, raster));
}

std::string style_option_help() {
    std::string presets;
    for (const auto& n : scene::builtin_style_names()) presets += (presets.empty() ? "" : ", ") + n;
    return "A built-in style (" + presets + ") or a style JSON file";
}

void add_common(CLI::App& sub, Common& common, bool with_seed) {
    sub.add_flag("-q,--quiet", common.quiet, "Print nothing but errors");
    sub.add_flag("-v,--verbose", common.verbose, "Print details of the work");
    sub.add_flag("--json", common.json, "Print a machine-readable report on stdout");
    if (with_seed) sub.add_option("--seed", common.seed, "Random seed (same seed, same bytes)");
    sub.add_option("--threads", common.threads,
                   "Worker threads (0: all); the output is the same bytes whatever the number")
        ->capture_default_str();
}

void print_json(const nlohmann::json& report) { std::cout << report.dump(2) << std::endl; }

std::string shell_quote(const std::string& s) {
    bool plain = !s.empty();
    for (char c : s)
        plain = plain && (std::isalnum(static_cast<unsigned char>(c)) ||
                          std::string("-_./:=,+#@%").find(c) != std::string::npos);
    if (plain && s[0] != '#') return s;
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string command_line(const std::vector<std::string>& args) {
    std::string out = "depict";
    for (const auto& a : args) out += " " + shell_quote(a);
    return out;
}

int run(const std::vector<std::string>& args) {
    CLI::App app("depict: expressive rendering and style acquisition", "depict");
    app.require_subcommand(0, 1);
    app.set_version_flag("--version", std::string("depict ") + DEPICT_VERSION);
    app.footer("Run 'depict VERB --help' for the options of a verb.");
    Common common;
    std::vector<Verb> verbs = {
        add_color(app, common),      add_render(app, common),  add_toon_texture(app, common),
        add_draw(app, common),       add_lines(app, common),   add_simplify(app, common),
        add_oversketch(app, common), add_palette(app, common), add_recolor(app, common),
        add_analyze(app, common),    add_synth(app, common),   add_styles(app, common),
        add_studio(app, common),     add_batch(app, common),   add_demo(app, common)};

    clear_protected_inputs();
    try {
        std::vector<std::string> reversed(args.rbegin(), args.rend());
        app.parse(reversed);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "depict: error: %s\n", e.what());
        std::fprintf(stderr, "Run 'depict --help' or 'depict VERB --help' for usage.\n");
        return 2;
    }
    log::set_level(common.quiet     ? log::Level::Quiet
                   : common.verbose ? log::Level::Verbose
                                    : log::Level::Normal);
    try {
        if (common.threads < 0 || common.threads > 1024)
            throw InputError("--threads must be in [0, 1024], got " +
                             std::to_string(common.threads));
        std::optional<tbb::global_control> threads;
        if (common.threads > 0)
            threads.emplace(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(common.threads));
        for (auto& v : verbs)
            if (v.sub->parsed()) return v.run();
        std::cout << app.help();
        return args.empty() ? 2 : 0;
    } catch (const InputError& e) {
        std::fprintf(stderr, "depict: error: %s\n", e.what());
        return 2;
    } catch (const IoError& e) {
        std::fprintf(stderr, "depict: error: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "depict: error: %s\n", e.what());
        return 1;
    }
}

}  // namespace depict::cli
