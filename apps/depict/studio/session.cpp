#include "session.h"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "depict/core/check.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/log.h"
#include "depict/render/lines/lines.h"
#include "depict/scene/style_schema.h"

namespace depict::studio {
namespace fs = std::filesystem;
using nlohmann::json;

json::json_pointer pointer_of(const std::string& path_in) {
    std::string path = path_in.rfind("style.", 0) == 0 ? path_in.substr(6) : path_in;
    if (path.empty()) throw InputError("a parameter path is empty");
    std::string ptr;
    std::string key;
    auto flush = [&] {
        if (key.empty()) throw InputError("'" + path_in + "': an empty key");
        ptr += "/" + key;
        key.clear();
    };
    for (std::size_t i = 0; i < path.size(); ++i) {
        const char c = path[i];
        if (c == '.') {
            if (!key.empty())
                flush();
            else if (i == 0 || path[i - 1] != ']')
                throw InputError("'" + path_in + "': an empty key");
        } else if (c == '[') {
            if (!key.empty()) flush();
            const auto close = path.find(']', i);
            const std::string index =
                path.substr(i + 1, close == std::string::npos ? 0 : close - i - 1);
            if (close == std::string::npos || index.empty() ||
                index.find_first_not_of("0123456789") != std::string::npos || index.size() > 4)
                throw InputError("'" + path_in + "': an index must be [N]");
            ptr += "/" + index;
            i = close;
        } else if (c == '/' || c == '~' || c == ']') {
            throw InputError("'" + path_in + "': '" + std::string(1, c) + "' in a key");
        } else {
            key += c;
        }
    }
    if (!key.empty()) flush();
    return json::json_pointer(ptr);
}

Session::Session(mesh::TriangleMesh mesh, scene::Style style, SessionSetup setup)
    : mesh_(std::move(mesh)), style_(std::move(style)), setup_(std::move(setup)) {
    style_file_ = style_.file;
    assignment_ = scene::single_style(style_, mesh_.object_count());
    style_files_ = {style_file_};
    others_.resize(1);
}

Session::Session(mesh::TriangleMesh mesh, scene::StyleAssignment styles, SessionSetup setup)
    : mesh_(std::move(mesh)), setup_(std::move(setup)), assignment_(std::move(styles)) {
    DEPICT_CHECK(!assignment_.styles.empty());
    style_ = assignment_.styles.front();
    for (const auto& st : assignment_.styles)  // a style written inline has no file of its own
        style_files_.push_back(st.file == setup_.mesh_name ? std::string() : st.file);
    style_file_ = style_files_.front();
    others_.resize(assignment_.styles.size());
}

Session::~Session() = default;

// [SECTION] Scene styles
bool Session::edit_style(const std::string& name) {
    const auto& names = assignment_.style_names;
    const auto it = std::find(names.begin(), names.end(), name);
    ++revision_;
    if (it == names.end()) {
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
        error_ = "edit-style " + name + ": the scene has no such style (" + list + ")";
        return false;
    }
    const auto k = static_cast<std::size_t>(it - names.begin());
    if (k == current_) return true;
    assignment_.styles[current_] = style_;
    style_files_[current_] = style_file_;
    others_[current_] = std::move(renderer_);
    current_ = k;
    style_ = assignment_.styles[k];
    style_file_ = style_files_[k];
    renderer_ = std::move(others_[k]);
    error_.clear();
    return true;
}

// [SECTION] Style
bool Session::adopt(const std::function<scene::Style()>& make, const std::string& what) {
    ++revision_;
    try {
        scene::Style s = make();
        render::check_style(s);  // read as `depict render` reads it: every error it would give
        style_ = std::move(s);
        renderer_.reset();
        dirty_ = true;
        error_.clear();
        return true;
    } catch (const InputError& e) {
        error_ = what.empty() ? e.what() : what + ": " + e.what();
    } catch (const IoError& e) {  // a style file that cannot be read just now
        error_ = e.what();
    }
    log::verbose("studio: {}", error_);
    return false;
}

bool Session::apply(json doc, const std::string& file, const std::string& what) {
    return adopt(
        [&] {
            scene::Style s = scene::parse_style(doc.dump(), file);
            if (file.empty()) s.file.clear();
            return s;
        },
        what);
}

bool Session::set(const std::string& path, const json& value) {
    json doc = style_.doc;
    try {
        const json::json_pointer ptr = pointer_of(path);
        const std::string clean = path.rfind("style.", 0) == 0 ? path.substr(6) : path;
        if (!scene::find_param(scene::schema_path_of(clean)))
            throw InputError(clean + ": not a style parameter (depict styles --schema lists them)");
        doc[ptr] = value;
    } catch (const InputError& e) {
        ++revision_;
        error_ = e.what();
        return false;
    } catch (const json::exception& e) {
        ++revision_;
        error_ = path + ": " + e.what();
        return false;
    }
    return apply(std::move(doc), style_file_, "");
}

bool Session::switch_renderer(const std::string& renderer) {
    json doc = style_.doc;
    for (auto it = doc.begin(); it != doc.end();) {
        const scene::ParamSpec* s = scene::find_param(it.key());
        if (s && s->type != scene::ParamType::Text && s->path != "renderer" &&
            !scene::param_applies(*s, renderer))
            it = doc.erase(it);
        else
            ++it;
    }
    doc.erase("shading");
    doc["renderer"] = renderer;
    return apply(std::move(doc), style_file_, "renderer " + renderer);
}

bool Session::unset(const std::string& path) {
    json doc = style_.doc;
    try {
        const json::json_pointer ptr = pointer_of(path);
        if (!doc.contains(ptr)) return true;
        json& parent = doc[ptr.parent_pointer()];
        if (parent.is_object())
            parent.erase(ptr.back());
        else
            parent.erase(static_cast<std::size_t>(std::stoul(ptr.back())));
    } catch (const InputError& e) {
        ++revision_;
        error_ = e.what();
        return false;
    }
    return apply(std::move(doc), style_file_, "");
}

bool Session::load_style(const std::string& name_or_file) {
    const bool ok = adopt([&] { return scene::load_style(name_or_file); }, "");
    if (ok) style_file_ = style_.file;
    return ok;
}

bool Session::reload() {
    if (style_file_.empty()) return true;
    ++reloads_;
    // Read as load_style would, with the file's own name in every message; a file that cannot
    // be read now (half renamed, unreadable) is an error like a bad value.
    return adopt([&] { return scene::parse_style(read_file(style_file_, 1 << 24), style_file_); },
                 "");
}

void Session::save_style(const std::string& file) {
    if (fs::path(file).extension() != ".json")
        throw InputError(file, 0, "a style is saved as a .json file");
    // A deliberate save over the style being edited is allowed; the mesh and the style's
    // other inputs stay protected.
    if (!style_file_.empty()) {
        std::error_code ec;
        if (fs::weakly_canonical(file, ec) == fs::weakly_canonical(style_file_, ec))
            release_input(file);
    }
    write_file_atomic(file, style_.doc.dump(2) + "\n");
    protect_input(file);
}

std::vector<fs::path> Session::watched_files() const {
    std::vector<fs::path> out;
    if (style_file_.empty()) return out;
    out.emplace_back(style_file_);
    // Every file-valued parameter that names a file (not a built-in) beside the style.
    const scene::StyleReader root = style_.reader();
    std::function<void(const json&, const std::string&)> walk = [&](const json& j,
                                                                    const std::string& path) {
        if (j.is_object()) {
            for (const auto& [k, v] : j.items()) walk(v, path.empty() ? k : path + "." + k);
        } else if (j.is_array()) {
            for (std::size_t i = 0; i < j.size(); ++i)
                walk(j[i], path + "[" + std::to_string(i) + "]");
        } else if (j.is_string()) {
            const scene::ParamSpec* s = scene::find_param(scene::schema_path_of(path));
            if (!s || s->type != scene::ParamType::File) return;
            const std::string v = j.get<std::string>();
            for (const auto& b : s->choices)
                if (v == b) return;
            const fs::path p = root.resolve(v);
            std::error_code ec;
            if (fs::exists(p, ec)) out.push_back(p);
        }
    };
    walk(style_.doc, "");
    return out;
}

// [SECTION] Camera
void Session::camera(const std::string& move) {
    CameraOffsets& o = offsets_;
    if (move == "reset") {
        o = {};
    } else if (move == "orthographic" || move == "perspective") {
        orthographic_ = move == "orthographic";
    } else {
        const auto colon = move.find(':');
        const std::string name = move.substr(0, colon);
        std::vector<float> v;
        if (colon != std::string::npos) {
            std::string rest = move.substr(colon + 1);
            std::size_t from = 0;
            while (from <= rest.size()) {
                const auto comma = std::min(rest.find(',', from), rest.size());
                const std::string part = rest.substr(from, comma - from);
                char* end = nullptr;
                const float x = std::strtof(part.c_str(), &end);
                if (part.empty() || *end != '\0' || !std::isfinite(x) || std::abs(x) > 1e6f)
                    throw InputError("camera " + move + ": '" + part + "' is not a number");
                v.push_back(x);
                from = comma + 1;
            }
        }
        auto need = [&](std::size_t lo, std::size_t hi) {
            if (v.size() < lo || v.size() > hi)
                throw InputError(
                    fmt::format("camera {}: {} takes {} to {} numbers", move, name, lo, hi));
        };
        if (name == "orbit") {
            need(1, 2);
            o.yaw += v[0];
            if (v.size() > 1) o.pitch = std::clamp(o.pitch + v[1], -89.0f, 89.0f);
        } else if (name == "pan") {
            need(2, 2);
            o.pan_x += v[0];
            o.pan_y += v[1];
        } else if (name == "dolly") {
            need(1, 1);
            if (!(v[0] > 0.0f)) throw InputError("camera " + move + ": dolly must be > 0");
            o.dolly = std::clamp(o.dolly * v[0], 0.02f, 50.0f);
        } else if (name == "roll") {
            need(1, 1);
            o.roll += v[0];
        } else {
            throw InputError("camera " + move +
                             ": expected orbit:YAW[,PITCH], pan:DX,DY, dolly:F, roll:DEG, reset, "
                             "orthographic or perspective");
        }
    }
    live_ = true;
    dirty_ = true;
}

bool Session::light(const glm::vec3& d) {
    if (!(glm::length(d) > 0.0f)) {
        error_ = "light: the direction must not be zero";
        ++revision_;
        return false;
    }
    json doc = style_.doc;
    json lights = doc.contains("lights") && doc["lights"].is_array() && !doc["lights"].empty()
                      ? doc["lights"]
                      : json::array({json::object()});
    lights[0]["direction"] = {d.x, d.y, d.z};
    lights[0].erase("position");
    lights[0]["type"] = "directional";
    doc["lights"] = lights;
    return apply(std::move(doc), style_file_, "light");
}

scene::Camera Session::camera_at(int i) const {
    // What the shot holds: with the file's animation, all the objects sweep (as the CLI).
    const float radius = setup_.shot.animation ? setup_.shot.radius : mesh_.bounding_radius();
    // The framed view, or the file camera where the file's keys put it at frame i.
    scene::Camera b = setup_.shot.file_camera ? setup_.shot.base_at(i) : setup_.base;
    // Another projection: the target as large in the picture in both (the view's height there).
    const float half_angle = glm::radians(b.fov_y_deg) * 0.5f;
    if (orthographic_ && *orthographic_ && !b.orthographic) {
        b.orthographic = true;
        b.half_height = glm::length(b.target - b.eye) * std::tan(half_angle);
    } else if (orthographic_ && !*orthographic_ && b.orthographic) {
        b.orthographic = false;
        b.eye = b.target - b.focal_axis() * (b.half_height / std::tan(half_angle));
    }
    if (!offsets_.identity())
        b = scene::CameraPath::parse(fmt::format("orbit:{},{}+dolly:{}+pan:{},{}+roll:{}",
                                                 offsets_.yaw, offsets_.pitch, offsets_.dolly,
                                                 offsets_.pan_x, offsets_.pan_y, offsets_.roll))
                .at(b, 1.0f, radius);
    return setup_.path.at(b, scene::CameraPath::frame_time(i, setup_.frames), radius);
}

drawing::Drawing Session::lines_drawing(unsigned kinds) const {
    render::lines::LineOptions lo;
    lo.kinds = kinds;
    const std::vector<glm::mat4> models = setup_.objects.at_frame(frame_, setup_.frames);
    const auto pose = setup_.shot.deformed(frame_);
    mesh::TriangleMesh shape = mesh_;
    if (pose && pose->local.size() == shape.positions.size())
        shape.positions = pose->local, shape.normals = pose->local_normals;
    const render::lines::LineMesh lm(models.empty() ? shape : mesh::posed(shape, models), lo);
    return render::lines::extract_lines(lm, camera_at(frame_), setup_.width, setup_.height, lo);
}

// [SECTION] Timeline
void Session::go_to(int i) {
    i = std::clamp(i, 0, setup_.frames - 1);
    if (i == frame_ && !live_) return;
    frame_ = i;
    live_ = false;
    dirty_ = true;
}

void Session::step() {
    if (frame_ + 1 < setup_.frames)
        go_to(frame_ + 1);
    else if (setup_.frames > 1)
        go_to(0);
    else if (render::is_painterly_renderer(style_.shading)) {
        // One frame and painterly strokes: the next frame ages them (the picture settles).
        live_ = true;
        dirty_ = true;
    }
}

// [SECTION] Picture
void Session::draw_frame(int i) {
    const auto t0 = std::chrono::steady_clock::now();
    const bool timed = epoxy_gl_version() >= 33;
    if (timed) {
        if (!query_) glGenQueries(1, &query_);
        glBeginQuery(GL_TIME_ELAPSED, query_);
    }
    const scene::Camera cam = camera_at(i);
    const std::vector<glm::mat4> models = setup_.objects.at_frame(i, setup_.frames);
    // A deforming mesh: this frame's vertices to every renderer (as the CLI's sequence does).
    const auto pose = setup_.shot.deformed(i);
    if (pose) {
        renderer_->set_vertices(pose->local, pose->local_normals);
        for (std::size_t k = 0; k < others_.size(); ++k)
            if (k != current_ && others_[k])
                others_[k]->set_vertices(pose->local, pose->local_normals);
    }
    if (!composited()) {
        picture_ = renderer_->frame(cam, models, style_);
    } else {
        // Each style draws the whole mesh; the picture takes each pixel from the styles whose
        // objects cover it, as `depict render scene.json` does.
        std::vector<image::Image> pictures;
        for (std::size_t k = 0; k < others_.size(); ++k)
            pictures.push_back(k == current_
                                   ? renderer_->frame(cam, models, style_)
                                   : others_[k]->frame(cam, models, assignment_.styles[k]));
        if (!coverage_)
            coverage_ = std::make_unique<render::CoverageRenderer>(mesh_, assignment_, setup_.width,
                                                                   setup_.height);
        const int halo = assignment_.halo_px > 0
                             ? assignment_.halo_px
                             : render::default_halo_px(setup_.width, setup_.height);
        if (pose) coverage_->set_vertices(pose->local, pose->local_normals);
        picture_ =
            render::composite_styles(pictures, coverage_->draw(cam, models), assignment_, halo);
    }
    if (timed) {
        glEndQuery(GL_TIME_ELAPSED);
        GLuint64 ns = 0;
        glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &ns);
        gpu_ms = static_cast<double>(ns) * 1e-6;
    }
    cpu_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ++draws;
}

const image::Image& Session::picture() {
    if (!dirty_) return picture_;
    if (ensure_renderers()) {
        drawn_ = -1;
        in_step_ = false;
    }
    bool stateless = true;
    for (std::size_t k = 0; k < others_.size(); ++k) {
        const std::string& r = k == current_ ? style_.shading : assignment_.styles[k].shading;
        stateless = stateless && (r == "toon" || r == "lambert" || r == "phong");
    }
    if (live_) {
        // A moved camera continues the sequence: strokes age, patterns track the move.
        draw_frame(frame_);
        drawn_ = frame_;
        in_step_ = false;
        live_ = false;
    } else if (stateless) {
        restart_all();
        draw_frame(frame_);
        drawn_ = frame_;
        in_step_ = true;
    } else if (in_step_ && drawn_ == frame_ - 1) {
        draw_frame(frame_);
        drawn_ = frame_;
    } else {
        // Not the next frame: replay from frame 0, so the picture is the CLI's frame.
        restart_all();
        for (int k = 0; k <= frame_; ++k) draw_frame(k);
        drawn_ = frame_;
        in_step_ = true;
    }
    dirty_ = false;
    return picture_;
}

bool Session::ensure_renderers() {
    bool made = false;
    if (!renderer_) {
        renderer_ = std::make_unique<render::StyleRenderer>(mesh_, style_, setup_.seed,
                                                            setup_.width, setup_.height);
        made = true;
    }
    for (std::size_t k = 0; k < others_.size(); ++k)
        if (k != current_ && !others_[k]) {
            others_[k] = std::make_unique<render::StyleRenderer>(
                mesh_, assignment_.styles[k], setup_.seed, setup_.width, setup_.height);
            made = true;
        }
    return made;
}

void Session::restart_all() {
    renderer_->restart();
    for (auto& r : others_)
        if (r) r->restart();
}

const render::FrameStats& Session::stats() const {
    static const render::FrameStats none;
    return renderer_ ? renderer_->stats() : none;
}

}  // namespace depict::studio
