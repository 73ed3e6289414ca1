// depict.Mesh, depict.render and depict.lines: meshes from files or arrays, rendered by every
// renderer (render::StyleRenderer, as `depict render` and the studio) and their lines extracted
// (as `depict lines`), with the CLI's camera options (cli::CameraOptions).
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <mutex>

#include "../../apps/depict/cli.h"
#include "bind.h"
#include "depict/core/file.h"
#include "depict/gl/context.h"
#include "depict/image/filter.h"
#include "depict/mesh/io.h"
#include "depict/mesh/mesh.h"
#include "depict/render/lines/lines.h"
#include "depict/render/scene_renderer.h"
#include "depict/render/sequence.h"
#include "depict/render/style_renderer.h"
#include "depict/render/toon/toon_texture.h"
#include "depict/scene/animation.h"
#include "depict/scene/camera_path.h"
#include "depict/scene/scene_document.h"
#include "depict/scene/style.h"
#include "depict/scene/style_schema.h"

namespace depict::python {
namespace {

using mesh::TriangleMesh;

// A vector of `n` finite numbers from a Python sequence (`what` names it in errors).
glm::vec3 vec3_of(const py::handle& o, const std::string& what) {
    auto d = as_doubles(o, what.c_str());
    if (d.size() != 3) throw InputError(what + ": expected three numbers");
    check_finite(d.data(), 3, what.c_str());
    return {d.data()[0], d.data()[1], d.data()[2]};
}

// Mesh(materials=[{"name", "color"}], object_materials=[...]): what a file's materials give
// (the base colour, linear RGB or RGBA) and each object's, as mesh::load_mesh reads them.
void set_materials(TriangleMesh& m, const py::object& materials,
                   const py::object& object_materials) {
    if (materials.is_none() != object_materials.is_none())
        throw InputError("Mesh: give materials and object_materials together");
    if (materials.is_none()) return;
    auto set = std::make_shared<mesh::MaterialSet>();
    std::size_t i = 0;
    for (const auto item : materials.cast<py::list>()) {
        const std::string where = fmt::format("Mesh: materials[{}]", i++);
        if (!py::isinstance<py::dict>(item))
            throw InputError(where + ": expected a dict with name and color");
        mesh::Material mat;
        for (auto [k, v] : item.cast<py::dict>()) {
            const std::string key = py::str(k);
            if (key == "name") {
                mat.name = py::str(v).cast<std::string>();
            } else if (key == "color") {
                auto c = as_doubles(v, (where + ".color").c_str());
                if (c.size() != 3 && c.size() != 4)
                    throw InputError(where + ".color: expected 3 or 4 numbers (linear RGB[A])");
                check_finite(c.data(), static_cast<std::size_t>(c.size()), where.c_str());
                for (py::ssize_t q = 0; q < c.size(); ++q) {
                    if (c.data()[q] < 0.0 || c.data()[q] > 1.0)
                        throw InputError(where + ".color: each component must be in [0, 1]");
                    mat.base_color[static_cast<int>(q)] = static_cast<float>(c.data()[q]);
                }
            } else {
                throw InputError(where + ": unknown key '" + key + "' (name, color)");
            }
        }
        set->materials.push_back(mat);
    }
    const auto ids = object_materials.cast<std::vector<long long>>();
    if (ids.size() != m.object_names.size())
        throw InputError(fmt::format("Mesh: {} object_materials for {} objects", ids.size(),
                                     m.object_names.size()));
    for (std::size_t k = 0; k < ids.size(); ++k) {
        if (ids[k] < -1 || ids[k] >= static_cast<long long>(set->materials.size()))
            throw InputError(
                fmt::format("Mesh: object_materials[{}] = {} is not a material "
                            "(0 … {}, or -1 for none)",
                            k, ids[k], set->materials.size() - 1));
        m.object_material.push_back(ids[k] < 0 ? mesh::kNoMaterial
                                               : static_cast<std::uint32_t>(ids[k]));
    }
    m.materials = std::move(set);
}

// Mesh(lights=[{"type", "position", "direction", "color", "inner_cone", "outer_cone",
// "name"}]): the lights a file would define (depict render's --lights file).
void set_lights(TriangleMesh& m, const py::object& lights) {
    if (lights.is_none()) return;
    std::size_t i = 0;
    for (const auto item : lights.cast<py::list>()) {
        const std::string where = fmt::format("Mesh: lights[{}]", i++);
        if (!py::isinstance<py::dict>(item))
            throw InputError(where + ": expected a dict with type, position, direction, color");
        mesh::FileLight l;
        for (auto [k, v] : item.cast<py::dict>()) {
            const std::string key = py::str(k);
            if (key == "type") {
                const std::string t = py::str(v);
                if (t == "directional")
                    l.type = mesh::FileLight::Type::Directional;
                else if (t == "point")
                    l.type = mesh::FileLight::Type::Point;
                else if (t == "spot")
                    l.type = mesh::FileLight::Type::Spot;
                else
                    throw InputError(where + ".type: directional, point or spot, got '" + t + "'");
            } else if (key == "name") {
                l.name = py::str(v).cast<std::string>();
            } else if (key == "position") {
                l.position = vec3_of(v, where + ".position");
            } else if (key == "direction") {
                l.direction = vec3_of(v, where + ".direction");
                if (glm::length(l.direction) < 1e-9f)
                    throw InputError(where + ".direction: must not be zero");
                l.direction = glm::normalize(l.direction);
            } else if (key == "color") {
                l.color = vec3_of(v, where + ".color");
                if (l.color.r < 0.0f || l.color.g < 0.0f || l.color.b < 0.0f)
                    throw InputError(where + ".color: must not be negative");
            } else if (key == "inner_cone" || key == "outer_cone") {
                const float deg = v.cast<float>();
                if (!(deg >= 0.0f && deg <= 90.0f))
                    throw InputError(where + "." + key + ": a half-angle in [0, 90] degrees");
                (key == "inner_cone" ? l.inner_cone_deg : l.outer_cone_deg) = deg;
            } else {
                throw InputError(where + ": unknown key '" + key +
                                 "' (type, name, position, direction, color, inner_cone, "
                                 "outer_cone)");
            }
        }
        if (l.inner_cone_deg > l.outer_cone_deg)
            throw InputError(where + ": inner_cone is wider than outer_cone");
        m.lights.push_back(l);
    }
}

TriangleMesh mesh_from_arrays(const py::object& vertices, const py::object& faces,
                              const py::object& normals, const py::object& object_ids,
                              const py::object& object_names, const py::object& materials,
                              const py::object& object_materials, const py::object& lights) {
    auto v = as_doubles(vertices, "Mesh: vertices");
    if (v.ndim() != 2 || v.shape(1) != 3)
        throw InputError("Mesh: vertices must have shape (N, 3), got " + shape_of(v));
    check_finite(v.data(), static_cast<std::size_t>(v.size()), "Mesh: vertices");
    py::array fa = py::array::ensure(faces);
    if (!fa || (fa.dtype().kind() != 'i' && fa.dtype().kind() != 'u'))
        throw InputError("Mesh: faces must be an integer array of shape (M, 3)");
    auto f = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(fa);
    if (f.ndim() != 2 || f.shape(1) != 3)
        throw InputError("Mesh: faces must have shape (M, 3), got " + shape_of(f));
    TriangleMesh m;
    const auto nv = static_cast<std::size_t>(v.shape(0));
    for (std::size_t i = 0; i < nv; ++i)
        m.positions.emplace_back(v.at(i, 0), v.at(i, 1), v.at(i, 2));
    for (py::ssize_t i = 0; i < f.shape(0); ++i) {
        glm::uvec3 t;
        for (int k = 0; k < 3; ++k) {
            const long long idx = f.at(i, k);
            if (idx < 0 || static_cast<std::size_t>(idx) >= nv)
                throw InputError(fmt::format("Mesh: face {} refers to vertex {}, outside 0..{}", i,
                                             idx, nv == 0 ? 0 : nv - 1));
            t[k] = static_cast<unsigned>(idx);
        }
        m.triangles.push_back(t);
    }
    m.vertex_object.assign(nv, 0);
    m.object_names = {"mesh"};
    // Objects: per vertex its object (0 … K−1), and their names (the lines' layers, the scene
    // document's globs).
    if (!object_ids.is_none()) {
        py::array oa = py::array::ensure(object_ids);
        if (!oa || (oa.dtype().kind() != 'i' && oa.dtype().kind() != 'u'))
            throw InputError("Mesh: object_ids must be an integer array, one per vertex");
        auto o = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(oa);
        if (o.ndim() != 1 || static_cast<std::size_t>(o.shape(0)) != nv)
            throw InputError("Mesh: object_ids must hold one id per vertex, got " + shape_of(o));
        long long most = 0;
        for (std::size_t i = 0; i < nv; ++i) {
            const long long k = o.at(static_cast<py::ssize_t>(i));
            if (k < 0 || k > 1000000)
                throw InputError(
                    fmt::format("Mesh: object id {} of vertex {} is out of range", k, i));
            m.vertex_object[i] = static_cast<std::uint32_t>(k);
            most = std::max(most, k);
        }
        m.object_names.clear();
        for (long long k = 0; k <= most; ++k) m.object_names.push_back(fmt::format("object{}", k));
    }
    if (!object_names.is_none()) {
        const auto names = object_names.cast<std::vector<std::string>>();
        if (names.size() != m.object_names.size())
            throw InputError(fmt::format("Mesh: {} object names for {} objects", names.size(),
                                         m.object_names.size()));
        m.object_names = names;
    }
    if (!normals.is_none()) {
        auto n = as_doubles(normals, "Mesh: normals");
        if (n.ndim() != 2 || n.shape(0) != v.shape(0) || n.shape(1) != 3)
            throw InputError("Mesh: normals must have the vertices' shape, got " + shape_of(n));
        check_finite(n.data(), static_cast<std::size_t>(n.size()), "Mesh: normals");
        for (std::size_t i = 0; i < nv; ++i)
            m.normals.push_back(glm::normalize(glm::vec3(n.at(i, 0), n.at(i, 1), n.at(i, 2))));
    } else {
        m.normals.assign(nv, glm::vec3(0, 0, 1));
        mesh::compute_vertex_normals(m);
    }
    set_materials(m, materials, object_materials);
    set_lights(m, lights);
    mesh::validate(m, "Mesh");
    return m;
}

template <class T, int N>
py::array_t<T> rows(const std::vector<glm::vec<N, T>>& v) {
    py::array_t<T> out({static_cast<py::ssize_t>(v.size()), static_cast<py::ssize_t>(N)});
    T* o = out.mutable_data();
    for (std::size_t i = 0; i < v.size(); ++i)
        for (int k = 0; k < N; ++k)
            o[static_cast<std::size_t>(N) * i + static_cast<std::size_t>(k)] = v[i][k];
    return out;
}

const TriangleMesh& as_mesh(const py::object& o, std::unique_ptr<TriangleMesh>& keep) {
    if (py::isinstance<TriangleMesh>(o)) return o.cast<const TriangleMesh&>();
    if (is_path(o)) {
        const std::string path = fspath(o);
        py::gil_scoped_release release;
        keep = std::make_unique<TriangleMesh>(mesh::load_mesh(path));
        return *keep;
    }
    throw InputError("expected a depict.Mesh or a mesh file's path");
}

scene::Style as_style(const py::object& o) {
    if (is_path(o)) return scene::load_style(fspath(o));
    if (py::isinstance<py::dict>(o))
        return scene::parse_style(from_python(o, "style").dump(2), "<style dict>");
    throw InputError("style: expected a preset name, a style JSON file or a dict");
}

std::pair<int, int> as_size(const py::object& o) {
    if (py::isinstance<py::str>(o)) return cli::parse_size(o.cast<std::string>());
    std::pair<int, int> s;
    try {
        s = o.cast<std::pair<int, int>>();
    } catch (const py::cast_error&) {
        throw InputError("size: expected (width, height) or 'WxH'");
    }
    return cli::parse_size(std::to_string(s.first) + "x" + std::to_string(s.second), "size");
}

// The camera keywords: view (X,Y,Z toward the model), fov, path, object_motion, camera,
// orthographic.
cli::CameraOptions camera_options(const py::object& camera, int frames) {
    cli::CameraOptions c;
    c.frames = frames;
    c.frames_given = true;  // frames= is always the count, with an animation too
    if (!camera.is_none()) {
        if (!py::isinstance<py::dict>(camera))
            throw InputError(
                "camera: expected a dict with view, fov, path, object_motion, camera and "
                "orthographic (any of them)");
        for (auto [k, v] : camera.cast<py::dict>()) {
            const std::string key = py::str(k);
            if (key == "view") {
                if (py::isinstance<py::str>(v)) {
                    c.view = v.cast<std::string>();
                } else {
                    auto d = as_doubles(v, "camera view");
                    if (d.size() != 3) throw InputError("camera view: expected three numbers");
                    c.view = fmt::format("{},{},{}", static_cast<float>(d.data()[0]),
                                         static_cast<float>(d.data()[1]),
                                         static_cast<float>(d.data()[2]));
                }
                cli::parse_view(c.view);
            } else if (key == "fov") {
                c.fov = v.cast<float>();
            } else if (key == "path") {
                c.path = v.cast<std::string>();
            } else if (key == "object_motion") {
                c.object_motion = v.cast<std::string>();
            } else if (key == "camera") {  // a camera of the file, by name or index
                c.camera = py::str(v).cast<std::string>();
            } else if (key == "animation") {  // a keyframe animation of the file
                c.animation = py::str(v).cast<std::string>();
            } else if (key == "fps") {
                c.fps = v.cast<double>();
            } else if (key == "animation_start") {  // the animation's time at frame 0
                c.animation_start = v.cast<double>();
            } else if (key == "eye" || key == "direction" || key == "up") {
                // A camera by its pose (the Blender add-on's active camera).
                auto d = as_doubles(v, ("camera " + key).c_str());
                if (d.size() != 3) throw InputError("camera " + key + ": expected three numbers");
                check_finite(d.data(), 3, ("camera " + key).c_str());
                if (!c.pose) c.pose = mesh::FileCamera{};
                const glm::vec3 p(d.data()[0], d.data()[1], d.data()[2]);
                (key == "eye"         ? c.pose->eye
                 : key == "direction" ? c.pose->direction
                                      : c.pose->up) = p;
            } else if (key == "half_height") {
                // A camera by its pose, orthographic: half the view's height in world units.
                const float x = v.cast<float>();
                if (!(x > 0.0f && x < 1e30f))
                    throw InputError("camera half_height: must be a positive number");
                if (!c.pose) c.pose = mesh::FileCamera{};
                c.pose->half_height = x;
            } else if (key == "orthographic") {
                if (!py::isinstance<py::bool_>(v))
                    throw InputError("camera orthographic: expected True or False");
                c.orthographic = v.cast<bool>();
            } else {
                throw InputError("camera: unknown key '" + key +
                                 "' (view, fov, path, object_motion, camera, orthographic, "
                                 "animation, fps, animation_start, eye, direction, up, "
                                 "half_height)");
            }
        }
        const py::dict d = camera.cast<py::dict>();
        if (d.contains("camera") && (d.contains("view") || d.contains("fov")))
            throw InputError(
                "camera: a camera of the file takes its own direction and field of view: give "
                "view and fov only without it");
        if (c.orthographic && !c.camera.empty())
            throw InputError(
                "camera: orthographic frames the model itself: give it without a camera of the "
                "file");
        if (c.orthographic && d.contains("fov"))
            throw InputError("camera: orthographic has no field of view: give fov only without it");
        if (c.pose) {
            if (!d.contains("eye") || !d.contains("direction"))
                throw InputError("camera: a camera by its pose needs eye and direction (up, fov)");
            if (d.contains("camera") || d.contains("view") || c.orthographic)
                throw InputError(
                    "camera: a camera by its pose (eye, direction) takes no camera, view or "
                    "orthographic");
            if (glm::length(c.pose->direction) < 1e-9f || glm::length(c.pose->up) < 1e-9f)
                throw InputError("camera: direction and up must not be zero");
            c.pose->direction = glm::normalize(c.pose->direction);
            c.pose->up = glm::normalize(c.pose->up);
            c.pose->fov_y_deg = c.fov;
            c.pose->orthographic = d.contains("half_height");
            if (c.pose->orthographic && d.contains("fov"))
                throw InputError(
                    "camera: half_height makes the pose orthographic: give fov only without it");
        }
    }
    c.validate();
    return c;
}

//! frame_range: None (every frame), "A:B" or a (first, last) pair, inclusive.
render::FrameRange as_frame_range(const py::object& o, int frames) {
    if (o.is_none()) return {0, frames - 1};
    if (py::isinstance<py::str>(o))
        return render::FrameRange::parse(o.cast<std::string>(), frames, "frame_range");
    if (py::isinstance<py::tuple>(o) || py::isinstance<py::list>(o)) {
        const py::sequence seq = o.cast<py::sequence>();
        if (seq.size() == 2 && py::isinstance<py::int_>(seq[0]) && py::isinstance<py::int_>(seq[1]))
            return render::FrameRange::parse(
                fmt::format("{}:{}", seq[0].cast<long long>(), seq[1].cast<long long>()), frames,
                "frame_range");
    }
    throw InputError("frame_range must be None, 'A:B' or a (first, last) pair of frame numbers");
}

py::tuple render(const py::object& mesh_obj, const py::object& style_obj,
                 const py::object& size_obj, const py::object& camera, int frames,
                 std::uint64_t seed, int samples, float crease, float light_orbit,
                 const py::object& frame_range, const py::object& load_state,
                 const py::object& save_state, const py::object& state_only_obj,
                 const py::object& passes_obj, const py::object& on_obj, const py::object& color,
                 const std::string& lights, const py::object& progress) {
    const InputsScope inputs;  // this call's inputs, released when it returns
    const auto t0 = std::chrono::steady_clock::now();
    const cli::CameraOptions cam_opts = camera_options(camera, frames);
    const auto [width, height] = as_size(size_obj);
    scene::Style style = as_style(style_obj);
    if (samples > 0) {
        if (samples > 16 || (samples & (samples - 1)))
            throw InputError("samples must be 1, 2, 4, 8 or 16");
        style.samples = samples;
    }
    if (!color.is_none())
        style.color = scene::color_source_named(py::str(color).cast<std::string>(), "color");
    if (!(std::abs(light_orbit) <= 36000.0f))
        throw InputError("light_orbit must be a number of degrees in [-36000, 36000]");
    if (!(crease >= 0.0f && crease <= 180.0f))
        throw InputError("crease_angle must be in [0, 180] degrees");
    render::check_style(style);
    // passes: None, or "all" / names and groups as depict render --passes; on: 1 … 8 or "auto".
    const std::vector<std::string> pass_list =
        passes_obj.is_none() ? std::vector<std::string>{}
                             : render::select_passes(py::str(passes_obj).cast<std::string>(),
                                                     render::pass_names(style));
    const render::Timing timing = render::Timing::parse(py::str(on_obj).cast<std::string>(), "on");
    const render::FrameRange range = as_frame_range(frame_range, frames);
    const std::string load_path = load_state.is_none() ? "" : fspath(load_state);
    const std::string save_path = save_state.is_none() ? "" : fspath(save_state);
    if (!load_path.empty() && !std::filesystem::is_regular_file(load_path))
        throw InputError(load_path, 0, "load_state: no such file");
    // state_only: True (the state at frame_range's first frame, ready to draw from), "replay"
    // (a state to continue a replay from: no exact tail, cheaper), False.
    bool state_only = false, exact_tail = true;
    if (py::isinstance<py::str>(state_only_obj)) {
        if (state_only_obj.cast<std::string>() != "replay")
            throw InputError("state_only must be True, False or 'replay'");
        state_only = true;
        exact_tail = false;
    } else if (py::isinstance<py::bool_>(state_only_obj)) {
        state_only = state_only_obj.cast<bool>();
    } else {
        throw InputError("state_only must be True, False or 'replay'");
    }
    if (state_only && save_path.empty())
        throw InputError(
            "state_only saves the state at frame_range's first frame: give save_state");
    if (!save_path.empty()) {
        cli::check_output_folder(save_path);
        if (save_path == load_path)
            throw InputError(save_path, 0, "save_state would overwrite load_state");
    }
    cam_opts.camera_path(light_orbit != 0.0f);  // a bad path fails before the mesh is read
    std::unique_ptr<TriangleMesh> loaded;
    const TriangleMesh& given = as_mesh(mesh_obj, loaded);
    cli::CameraOptions shot_opts = cam_opts;
    shot_opts.adopt(given);  // animation: the file's keys
    if (lights == "file")
        style.lights = scene::lights_from_file(given);
    else if (lights != "style")
        throw InputError("lights must be 'style' (the style's lights) or 'file' (the mesh file's)");
    const bool painterly = render::is_painterly_renderer(style.shading);
    std::vector<image::Image> images;
    std::vector<render::FramePasses> frame_passes;
    std::vector<int> keys;
    nlohmann::json stats = nlohmann::json::array();
    std::string gl_renderer;
    std::size_t triangles = 0;
    int replayed = 0;
    double replay_secs = 0;
    run_long(progress, [&] {
        TriangleMesh split;
        const TriangleMesh* m = &given;
        if (crease > 0.0f) {
            split = given;
            mesh::split_creases(split, crease);
            mesh::compute_vertex_normals(split);
            m = &split;
        }
        triangles = m->triangle_count();
        const float aspect = static_cast<float>(width) / static_cast<float>(height);
        gl::Context& ctx = gl::headless_context();
        gl_renderer = ctx.renderer();
        render::SequenceRenderer sequence(*m, style, seed, width, height,
                                          shot_opts.shot(*m, aspect, light_orbit), timing);
        for (int i = 0; i < frames; ++i)
            if (sequence.is_key(i)) keys.push_back(i);
        replayed = sequence.start_at(range.first, load_path);
        const int last = state_only ? range.first - 1 : range.last;
        Progress bar("render", static_cast<std::size_t>(replayed + last - range.first + 1));
        replay_secs = sequence.replay_to(range.first, &bar, exact_tail);
        for (int i = range.first; i <= last; ++i) {
            if (!pass_list.empty()) frame_passes.emplace_back();
            images.push_back(
                sequence.render_next(pass_list.empty() ? nullptr : &frame_passes.back()));
            const render::FrameStats& st = sequence.stats();
            nlohmann::json f = {{"frame", i}, {"held", st.held}};
            if (painterly) f["layers"] = render::painterly_report(st);
            if (st.tracked) f["objects"] = render::sliding_report(st, m->object_names);
            stats.push_back(f);
            bar.advance();
        }
        if (!save_path.empty()) sequence.save_state(save_path);
    });
    nlohmann::json report = {
        {"shading", style.shading},
        {"size", {width, height}},
        {"frames", stats},
        {"frame_range", {range.first, range.last}},
        {"replayed_frames", replayed},
        {"replay_seconds", replay_secs},
        {"triangles", triangles},
        {"seed", seed},
        {"gl_renderer", gl_renderer},
        {"on", timing.describe()},
        {"key_frames", keys},
        {"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
    py::list out;
    for (auto& img : images) out.append(py::cast(std::move(img)));
    py::dict rep = to_python(report).cast<py::dict>();
    if (!pass_list.empty()) {
        // Per frame: pass name → float32 array H × W × channels (colour premultiplied, linear).
        py::list all;
        for (const render::FramePasses& fp : frame_passes) {
            py::dict d;
            for (const std::string& name : pass_list) {
                const render::Pass* p = fp.find(name);
                const auto c = static_cast<py::ssize_t>(p->channels.size());
                py::array_t<float> a(
                    {static_cast<py::ssize_t>(height), static_cast<py::ssize_t>(width), c});
                float* dst = a.mutable_data();
                const glm::vec4* src = p->image.data();
                for (std::size_t i = 0; i < p->image.pixel_count(); ++i)
                    for (py::ssize_t k = 0; k < c; ++k)
                        dst[static_cast<std::size_t>(c) * i + static_cast<std::size_t>(k)] =
                            src[i][static_cast<int>(k)];
                d[py::str(name)] = a;
            }
            all.append(d);
        }
        rep["passes"] = all;
        rep["background"] =
            py::make_tuple(frame_passes.front().background.r, frame_passes.front().background.g,
                           frame_passes.front().background.b, frame_passes.front().background.a);
    }
    return py::make_tuple(out, rep);
}

// A scene document (scene/scene_document.h): each object in its style, the document's shot; a
// keyword given replaces the document's value, as an option does on the command line.
py::tuple render_scene(const py::object& path_obj, const py::object& size_obj,
                       const py::object& camera, const py::object& frames_obj,
                       const py::object& seed_obj, int samples, const py::object& color,
                       const py::object& lights_obj, const py::object& frame_range,
                       const py::object& mesh_obj, const py::object& progress) {
    const InputsScope inputs;
    const auto t0 = std::chrono::steady_clock::now();
    // The document: a file, or a dict as the file would hold (its files relative to the
    // working folder); its meshes, or the mesh given (the Blender add-on's evaluated scene).
    if (!mesh_obj.is_none() && !py::isinstance<TriangleMesh>(mesh_obj))
        throw InputError("render_scene: mesh must be a depict.Mesh");
    const bool given_mesh = !mesh_obj.is_none();
    scene::SceneDocument doc;
    if (py::isinstance<py::dict>(path_obj)) {
        const std::string text =
            py::module_::import("json").attr("dumps")(path_obj).cast<std::string>();
        doc = scene::parse_scene_document(text, "scene", given_mesh);
    } else if (is_path(path_obj)) {
        if (given_mesh)
            throw InputError("render_scene: mesh= goes with a document given as a dict");
        doc = scene::load_scene_document(fspath(path_obj));
    } else {
        throw InputError("render_scene: expected a scene document's path or a dict");
    }
    cli::CameraOptions c =
        camera_options(camera, frames_obj.is_none() ? 1 : frames_obj.cast<int>());
    c.frames_given = !frames_obj.is_none();  // else the document's or the animation's
    const py::dict cam = camera.is_none() ? py::dict() : camera.cast<py::dict>();
    std::string size = "800x600";
    if (!size_obj.is_none()) {
        const auto [w, h] = as_size(size_obj);
        size = fmt::format("{}x{}", w, h);
    }
    std::uint64_t seed = seed_obj.is_none() ? 1 : seed_obj.cast<std::uint64_t>();
    std::string lights = lights_obj.is_none() ? "style" : py::str(lights_obj).cast<std::string>();
    std::string range_spec;
    double fps = c.fps;
    const std::map<std::string, bool> given = {
        {"--size", !size_obj.is_none()},
        {"--seed", !seed_obj.is_none()},
        {"--frames", !frames_obj.is_none()},
        {"--lights", !lights_obj.is_none()},
        {"--frame-range", !frame_range.is_none()},
        {"--camera", cam.contains("camera")},
        {"--view", cam.contains("view")},
        {"--fov", cam.contains("fov")},
        {"--orthographic", cam.contains("orthographic")},
        {"--camera-path", cam.contains("path")},
        {"--object-motion", cam.contains("object_motion")},
        {"--animation", cam.contains("animation")},
        {"--fps", cam.contains("fps")},
        {"--animation-start", cam.contains("animation_start")}};
    cli::adopt_scene_document(
        doc,
        [&](const char* option) {
            const auto it = given.find(option);
            return it != given.end() && it->second;
        },
        size, seed, c, fps, lights, &range_spec);
    c.fps = fps;
    c.validate();
    const auto [width, height] = cli::parse_size(size, "size");
    if (lights != "style" && lights != "file")
        throw InputError("lights must be 'style' (the styles' lights) or 'file' (the mesh file's)");
    const std::vector<scene::Style> styles = cli::run_styles(
        &doc, "", samples, color.is_none() ? "" : py::str(color).cast<std::string>(), "", false);
    c.camera_path();  // a bad path fails before the meshes are read
    TriangleMesh m;
    if (given_mesh) {
        m = mesh_obj.cast<const TriangleMesh&>();
    } else {
        py::gil_scoped_release release;
        m = scene::load_scene_mesh(doc, {});
    }
    scene::StyleAssignment assignment = cli::assign_scene_styles(&doc, m, styles);
    c.adopt(m);
    const render::FrameRange range =
        !frame_range.is_none() ? as_frame_range(frame_range, c.frames)
        : range_spec.empty()   ? render::FrameRange{0, c.frames - 1}
                               : render::FrameRange::parse(range_spec, c.frames, "frame_range");
    if (lights == "file")
        for (auto& s : assignment.styles) s.lights = scene::lights_from_file(m);
    std::vector<image::Image> images;
    std::string gl_renderer;
    run_long(progress, [&] {
        const float aspect = static_cast<float>(width) / static_cast<float>(height);
        gl::Context& ctx = gl::headless_context();
        gl_renderer = ctx.renderer();
        render::SceneRenderer r(m, assignment, seed, width, height, c.shot(m, aspect));
        const int replayed = r.start_at(range.first, "");
        Progress bar("render", static_cast<std::size_t>(replayed + range.count()));
        r.replay_to(range.first, &bar);
        for (int i = range.first; i <= range.last; ++i) {
            images.push_back(r.render_next());
            bar.advance();
        }
    });
    nlohmann::json objects = nlohmann::json::array();
    for (std::size_t k = 0; k < assignment.object_group.size() && k < m.object_count(); ++k) {
        const auto& g = assignment.groups[assignment.object_group[k]];
        objects.push_back({{"name", m.object_names[k]},
                           {"style", assignment.style_names[g.style]},
                           {"layer", g.layer}});
    }
    const nlohmann::json report = {
        {"scene", doc.file},
        {"styles", assignment.style_names},
        {"objects", objects},
        {"size", {width, height}},
        {"frames", c.frames},
        {"frame_range", {range.first, range.last}},
        {"triangles", m.triangle_count()},
        {"seed", seed},
        {"gl_renderer", gl_renderer},
        {"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
    py::list out;
    for (auto& img : images) out.append(py::cast(std::move(img)));
    return py::make_tuple(out, to_python(report));
}

// Line workspaces kept between calls: a fresh one per call costs a picture-sized depth and
// face buffer in new pages each time (a third of a small mesh's frame at 1280x960). A pool,
// not one workspace, so calls from several Python threads do not wait for each other.
class WorkspacePool {
  public:
    std::unique_ptr<render::lines::LineWorkspace> take() {
        const std::lock_guard lock(mutex_);
        if (free_.empty()) return std::make_unique<render::lines::LineWorkspace>();
        auto w = std::move(free_.back());
        free_.pop_back();
        return w;
    }
    void give(std::unique_ptr<render::lines::LineWorkspace> w) {
        const std::lock_guard lock(mutex_);
        if (free_.size() < kKept) free_.push_back(std::move(w));
    }

  private:
    static constexpr std::size_t kKept = 4;
    std::mutex mutex_;
    std::vector<std::unique_ptr<render::lines::LineWorkspace>> free_;
};

WorkspacePool& line_workspaces() {
    static WorkspacePool pool;
    return pool;
}

py::tuple lines(const py::object& mesh_obj, const py::object& size_obj, const py::object& camera,
                int frames, const std::string& kinds, const std::string& hidden, float crease,
                float suggestive, float width_px, const py::object& progress) {
    const InputsScope inputs;  // this call's inputs, released when it returns
    const cli::CameraOptions cam_opts = camera_options(camera, frames);
    if (hidden != "drop" && hidden != "keep")
        throw InputError("hidden must be drop or keep, got '" + hidden + "'");
    if (!(crease >= 0.0f && crease <= 180.0f))
        throw InputError("crease_angle must be in [0, 180] degrees");
    if (!(suggestive >= 0.0f && suggestive < 1e6f))
        throw InputError("suggestive_threshold must be ≥ 0");
    if (!(width_px > 0.0f && width_px < 1000.0f)) throw InputError("width must be in (0, 1000)");
    const auto [width, height] = as_size(size_obj);
    render::lines::LineOptions lo;
    lo.kinds = render::lines::parse_kinds(kinds);
    lo.keep_hidden = hidden == "keep";
    lo.crease_angle_deg = crease;
    lo.suggestive_threshold = suggestive;
    lo.stroke_width = width_px;
    cam_opts.camera_path();  // a bad path fails before the mesh is read
    std::unique_ptr<TriangleMesh> loaded;
    const TriangleMesh& m = as_mesh(mesh_obj, loaded);
    cli::CameraOptions shot_opts = cam_opts;
    shot_opts.adopt(m);
    std::vector<drawing::Drawing> out;
    nlohmann::json stats = nlohmann::json::array();
    run_long(progress, [&] {
        // The shot depict lines draws: its cameras and poses frame by frame.
        const bool moving = !shot_opts.object_animation(m).empty();
        const float aspect = static_cast<float>(width) / static_cast<float>(height);
        const scene::Shot shot = shot_opts.shot(m, aspect);
        auto lm = std::make_unique<render::lines::LineMesh>(moving ? shot.posed(m, 0) : m, lo);
        auto workspace = line_workspaces().take();
        Progress bar("lines", static_cast<std::size_t>(frames));
        for (int i = 0; i < frames; ++i) {
            const scene::Camera cam = shot.camera(i);
            if (moving && i > 0)
                lm = std::make_unique<render::lines::LineMesh>(shot.posed(m, i), lo);
            render::lines::LineStats st;
            out.push_back(
                render::lines::extract_lines(*lm, cam, width, height, lo, &st, workspace.get()));
            nlohmann::json f = render::lines::stats_json(st);
            f["frame"] = i;
            stats.push_back(f);
            bar.advance();
        }
        line_workspaces().give(std::move(workspace));
    });
    py::list drawings;
    for (auto& d : out) drawings.append(py::cast(std::move(d)));
    return py::make_tuple(drawings, to_python({{"size", {width, height}}, {"frames", stats}}));
}

}  // namespace

void bind_scene(py::module_& m) {
    py::class_<TriangleMesh>(
        m, "Mesh",
        R"doc(A triangle mesh: welded positions, per-vertex normals, triangles, object ids.

Mesh.load(path) reads OBJ, PLY, STL, OFF, glTF/GLB, FBX, DAE, … (assimp) or builtin:sphere,
builtin:torus, builtin:cube, builtin:pair, builtin:terrain[:CELLS]; Mesh(vertices, faces)
makes one from arrays (normals computed when not given).)doc")
        .def(py::init(&mesh_from_arrays), py::arg("vertices"), py::arg("faces"),
             py::arg("normals") = py::none(), py::arg("object_ids") = py::none(),
             py::arg("object_names") = py::none(), py::arg("materials") = py::none(),
             py::arg("object_materials") = py::none(), py::arg("lights") = py::none(),
             "A mesh from vertices (N×3), faces (M×3 vertex indices, counter-clockwise seen from "
             "outside), optional normals (N×3), object_ids (one per vertex, 0 … K−1), "
             "object_names (K), materials (dicts with name and color, linear RGB[A] in [0, 1]: "
             "a style's \"color\": \"material\" and a scene's material globs use them) with "
             "object_materials (K indices, -1: none), and lights (dicts with type directional, "
             "point or spot, position, direction, color, inner_cone, outer_cone in degrees: "
             "what --lights file takes).")
        .def_static(
            "load",
            [](const std::string& path, long long max_triangles, double timeout) {
                const InputsScope inputs;
                if (max_triangles < 1) throw InputError("max_triangles must be at least 1");
                if (!(timeout > 0.0 && timeout <= 86400.0))
                    throw InputError("timeout must be in (0, 86400] seconds per 100 MB");
                mesh::MeshLimits l;
                l.max_triangles = static_cast<std::size_t>(max_triangles);
                l.seconds_per_100mb = timeout;
                py::gil_scoped_release release;
                return mesh::load_mesh(path, l);
            },
            py::arg("path"), py::arg("max_triangles") = 50'000'000LL, py::arg("timeout") = 10.0,
            "Read a mesh file or a builtin: shape (as depict render's --max-triangles and "
            "--mesh-timeout bound it).")
        .def_property_readonly(
            "vertices", [](const TriangleMesh& t) { return rows(t.positions); },
            "N×3 float32 positions (a copy).")
        .def_property_readonly(
            "normals", [](const TriangleMesh& t) { return rows(t.normals); },
            "N×3 float32 unit normals (a copy).")
        .def_property_readonly(
            "faces", [](const TriangleMesh& t) { return rows(t.triangles); },
            "M×3 uint32 vertex indices (a copy).")
        .def_property_readonly(
            "object_ids",
            [](const TriangleMesh& t) {
                return py::array_t<std::uint32_t>(t.vertex_object.size(), t.vertex_object.data());
            },
            "Per vertex, the object it belongs to.")
        .def_readonly("object_names", &TriangleMesh::object_names)
        .def_property_readonly(
            "materials",
            [](const TriangleMesh& t) {
                py::list out;
                for (std::size_t k = 0; k < t.object_count(); ++k) {
                    const mesh::Material* mat = t.material_of(k);
                    if (!mat) {
                        out.append(py::none());
                        continue;
                    }
                    py::dict d;
                    d["name"] = mat->name;
                    d["color"] = py::make_tuple(mat->base_color.r, mat->base_color.g,
                                                mat->base_color.b, mat->base_color.a);
                    d["texture"] =
                        mat->texture < 0
                            ? py::object(py::none())
                            : py::object(py::str(
                                  t.materials->textures[static_cast<std::size_t>(mat->texture)]
                                      .name));
                    out.append(d);
                }
                return out;
            },
            "Per object, its material as the file gives it: a dict of name, color (linear RGBA) "
            "and texture (its file or '*N' for an embedded one, or None), or None.")
        .def_property_readonly(
            "cameras",
            [](const TriangleMesh& t) {
                py::list out;
                for (const auto& c : t.cameras) {
                    py::dict d;
                    d["name"] = c.name;
                    d["orthographic"] = c.orthographic;
                    d["eye"] = py::make_tuple(c.eye.x, c.eye.y, c.eye.z);
                    d["direction"] = py::make_tuple(c.direction.x, c.direction.y, c.direction.z);
                    if (c.orthographic)
                        d["half_height"] = c.half_height;
                    else
                        d["fov_y_deg"] = c.fov_y_deg;
                    out.append(d);
                }
                return out;
            },
            "The cameras the file defines (the names camera={'camera': NAME} takes), as dicts.")
        .def_property_readonly(
            "deforms", [](const TriangleMesh& t) { return t.deformation != nullptr; },
            "Whether the file skins (bones) or morphs (targets) the mesh's vertices.")
        .def(
            "at",
            [](const TriangleMesh& t, double time, const py::object& animation) {
                const InputsScope inputs;
                if (!std::isfinite(time)) throw InputError("at: time must be a finite number");
                const std::string which = py::str(animation).cast<std::string>();
                // The animation as depict render --animation plays it, at `time` itself.
                const scene::FileAnimation played(
                    t.nodes, scene::find_animation(t, which), 1.0, 0.0,
                    t.deformation ? std::make_shared<TriangleMesh>(t) : nullptr);
                TriangleMesh shape = t;
                if (const auto pose = played.deformed(time))
                    shape.positions = pose->local, shape.normals = pose->local_normals;
                TriangleMesh out = mesh::posed(shape, played.object_models(time));
                out.nodes = nullptr;  // a still: nothing left to play
                return out;
            },
            py::arg("time"), py::arg("animation") = 0,
            "The mesh where the file's animation (a name or an index) puts it at `time` seconds "
            "(the file's frames when it states no rate): its nodes' keys, skinning and morph "
            "targets applied, as depict render --animation draws that time; a still mesh.")
        .def_property_readonly("vertex_count", &TriangleMesh::vertex_count)
        .def_property_readonly("triangle_count", &TriangleMesh::triangle_count)
        .def_property_readonly("bounding_radius", &TriangleMesh::bounding_radius)
        .def("__repr__", [](const TriangleMesh& t) {
            return fmt::format("<depict.Mesh {} vertices, {} triangles, {} objects>",
                               t.vertex_count(), t.triangle_count(), t.object_count());
        });

    m.def("render", &render, py::arg("mesh"), py::arg("style") = "toon", py::kw_only(),
          py::arg("size") = py::make_tuple(800, 600), py::arg("camera") = py::none(),
          py::arg("frames") = 1, py::arg("seed") = 1, py::arg("samples") = 0,
          py::arg("crease_angle") = 0.0f, py::arg("light_orbit") = 0.0f,
          py::arg("frame_range") = py::none(), py::arg("load_state") = py::none(),
          py::arg("save_state") = py::none(), py::arg("state_only") = py::bool_(false),
          py::arg("passes") = py::none(), py::arg("on") = 1, py::arg("color") = py::none(),
          py::arg("lights") = "style", py::arg("progress") = py::none(),
          R"doc(Render a mesh with any of depict's renderers; returns (frames, report).

mesh: a depict.Mesh or a mesh file's path. style: a preset name (toon, lambert, phong, xtoon-…,
painterly, halftone, hatching, paper, …), a style JSON file or a dict (docs/style-reference.md).
size: (width, height). camera: a dict of camera (a camera of the file, by name or index: --camera),
view (X, Y, Z toward the model), fov (degrees), orthographic (True: parallel rays), path
(orbit:DEG[,ELEV] pan:DX,DY zoom:F dolly:F roll:DEG keyframes:FILE.json, joined with '+'),
object_motion (OBJECT:spin:DEG[,AXIS] …). frames: along the path (orbit:360 by default when
several frames and nothing else moves). seed: same seed, same pixels. samples: antialiasing
(0: the style's). crease_angle: keep sharper edges hard. light_orbit: degrees the lights turn.
frame_range: only frames (first, last) or "A:B" of `frames`, each the same pixels as in one run
(the state before is replayed without drawing); load_state / save_state: a checkpoint file to
continue from / to write after the last frame (depict render's --load-state / --save-state);
state_only: draw nothing, save the state at frame_range's first frame (--state-only); 'replay':
the same without the exact looks of the last exact_replay_frames(style) frames (cheaper: a
state to continue replaying from; frames can be drawn from that many frames later).
passes: None, "all" or names and groups (surface, marks, strokes, lines, depth, normal, object,
motion, tone, highlight, detail; color, data) as depict render --passes: report["passes"] is then
per frame a dict of float32 arrays H × W × channels (colour passes premultiplied, linear; over
report["background"] in order they give the frame). on: stop-motion timing, 1 … 8 or "auto"
(--on): the marks re-laid every N frames, report["key_frames"] lists those frames.
color: None (the style's "color"), "style", "material" or "tint" (--color: the mesh file's
materials shaded by the style, or the style's colours tinted by them; docs/scenes.md).
lights: "style" or "file" (--lights: the mesh file's directional, point and spot lights).
progress: callable(label, done, total) (depict.render shows a tqdm bar when tqdm is installed).

frames is a list of depict.Image (the pixels `depict render` writes for the same arguments);
report a dict (per frame: painterly strokes per layer, pattern sliding per object).)doc");
    m.def("render_scene", &render_scene, py::arg("scene"), py::kw_only(),
          py::arg("size") = py::none(), py::arg("camera") = py::none(),
          py::arg("frames") = py::none(), py::arg("seed") = py::none(), py::arg("samples") = 0,
          py::arg("color") = py::none(), py::arg("lights") = py::none(),
          py::arg("frame_range") = py::none(), py::arg("mesh") = py::none(),
          py::arg("progress") = py::none(),
          R"doc(Render a scene document (scene.json: mesh files, a style per object, the shot;
docs/scenes.md), or a dict holding what the file would; returns (frames, report).

With mesh (a depict.Mesh: its object names are what the document's globs match, its materials
and lights what the file's would be) the dict names no "meshes": the Blender add-on's render
engine hands its evaluated scene over so.

Each keyword left None takes the document's value (else depict render's default); one given
replaces it, as an option does on the command line: size, camera (a dict as render's; its
camera, view, fov or orthographic replace the document's whole camera), frames, seed, lights
("style" or "file"), frame_range; samples (0: each style's) and color (None: each style's)
apply to every style. frames are the pixels `depict render scene.json` writes; report names
the styles and each object's style and layer.)doc");
    m.def(
        "lines", &lines, py::arg("mesh"), py::kw_only(), py::arg("size") = py::make_tuple(800, 600),
        py::arg("camera") = py::none(), py::arg("frames") = 1, py::arg("kinds") = "all",
        py::arg("hidden") = "drop", py::arg("crease_angle") = 40.0f,
        py::arg("suggestive_threshold") = 1.0f, py::arg("width") = 1.5f,
        py::arg("progress") = py::none(),
        R"doc(Extract a mesh's lines as drawings; returns (drawings, report), one drawing per frame.

kinds: 'all' or a comma list of silhouette, crease, border, suggestive. hidden: 'drop' or 'keep'
(hidden parts kept in category hidden/OBJECT). crease_angle: degrees. suggestive_threshold: the
suggestive contours' curvature threshold. width: stroke width in pixels. size and camera as in
depict.render. The drawings are those `depict lines` writes for the same arguments.)doc");
    m.def(
        "exact_replay_frames",
        [](const py::object& style) { return render::exact_replay_frames(as_style(style)); },
        py::arg("style"),
        "How many frames before a drawn frame its state must be replayed exactly (painterly: "
        "aging_frames + 2; other renderers 0): a state saved with state_only='replay' at F can "
        "be drawn from at F + this.");
    m.def("style_presets", &scene::builtin_style_names, "The built-in style names.");
    m.def(
        "style_schema", []() { return to_python(scene::style_schema_json()); },
        "Every style parameter: name, type, range, default and doc line (depict styles "
        "--schema), the description the JSON reader, the studio's panel and the docs use.");
    m.def(
        "load_style",
        [](const py::object& style) {
            const InputsScope inputs;
            const scene::Style s = as_style(style);
            render::check_style(s);  // the renderer's own keys, as depict render checks them
            return to_python(s.doc);
        },
        py::arg("style"),
        "A style (preset name, JSON file or dict) read and checked, as its JSON document: "
        "depict.InputError names the JSON path of a bad value.");
    m.def(
        "toon_texture",
        [](const std::string& spec, const py::object& resize) {
            const InputsScope inputs;
            const auto& builtin = render::builtin_toon_texture_specs();
            const auto it = builtin.find(spec + ".json");
            image::Image tex =
                it != builtin.end() && !std::filesystem::exists(spec)
                    ? render::build_toon_texture_file(it->second, "data/toon/" + it->first)
                    : render::build_toon_texture_file(read_file(spec, 1 << 24), spec);
            if (!resize.is_none()) {
                const auto [w, h] = as_size(resize);
                tex = image::resize(tex, w, h, image::ResampleFilter::Triangle);
            }
            return tex;
        },
        py::arg("spec"), py::kw_only(), py::arg("resize") = py::none(),
        "A 2D X-Toon texture (x: tone, y: detail, top row D = 1) from a spec JSON file or a "
        "built-in spec name, as depict toon-texture; resize=(width, height) resamples it.");
}

}  // namespace depict::python
