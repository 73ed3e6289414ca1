#include "depict/scene/scene_document.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <map>
#include <set>

#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/scene/camera_path.h"
#include "depict/scene/object_motion.h"

namespace depict::scene {
namespace fs = std::filesystem;
// Read in the document's order (the styles are listed, and grouped, as written).
using json = nlohmann::ordered_json;

namespace {

// The keys a scene document may have, and those of a mesh entry and of an "objects" entry
// (docs/scene.schema.json lists the same; a test holds them together).
const std::set<std::string> kTopKeys = {
    "meshes",          "styles",      "style",         "objects",
    "background",      "size",        "seed",          "camera",
    "lights",          "frames",      "fps",           "animation",
    "animation_start", "frame_range", "object_motion", "halo_px"};
const std::set<std::string> kMeshKeys = {"file", "name", "translate", "rotate", "scale"};
const std::set<std::string> kObjectKeys = {"match", "material", "style", "layer"};
const std::set<std::string> kCameraKeys = {"file", "view", "fov", "orthographic", "path"};

// Reads one document, every error naming the file and the JSON path.
struct Reader {
    std::string file;

    [[noreturn]] void fail(const std::string& path, const std::string& reason) const {
        throw InputError(file, 0, path.empty() ? reason : path + ": " + reason);
    }
    void only(const json& j, const std::set<std::string>& keys, const std::string& path) const {
        for (const auto& [k, v] : j.items())
            if (!keys.count(k)) {
                std::string list;
                for (const auto& key : keys) list += (list.empty() ? "" : ", ") + key;
                fail(path.empty() ? k : path + "." + k, "unknown key (known: " + list + ")");
            }
    }
    std::string string(const json& v, const std::string& path) const {
        if (!v.is_string() || v.get<std::string>().empty())
            fail(path, "must be a non-empty string");
        return v.get<std::string>();
    }
    double number(const json& v, const std::string& path, double lo, double hi) const {
        if (!v.is_number()) fail(path, "must be a number, got " + v.dump());
        const double x = v.get<double>();
        if (!(x >= lo && x <= hi))
            fail(path, fmt::format("must be in [{:g}, {:g}], got {:g}", lo, hi, x));
        return x;
    }
    int integer(const json& v, const std::string& path, int lo, int hi) const {
        if (!v.is_number_integer()) fail(path, "must be a whole number, got " + v.dump());
        const auto x = v.get<long long>();
        if (x < lo || x > hi) fail(path, fmt::format("must be in [{}, {}], got {}", lo, hi, x));
        return static_cast<int>(x);
    }
    glm::vec3 vec3(const json& v, const std::string& path, double lo, double hi) const {
        if (!v.is_array() || v.size() != 3) fail(path, "must be [x, y, z], got " + v.dump());
        glm::vec3 out;
        for (int i = 0; i < 3; ++i)
            out[i] = static_cast<float>(
                number(v[static_cast<std::size_t>(i)], fmt::format("{}[{}]", path, i), lo, hi));
        return out;
    }
    std::string name_or_index(const json& v, const std::string& path) const {
        if (v.is_number_integer()) return std::to_string(integer(v, path, 0, 1 << 20));
        return string(v, path);
    }
    fs::path resolve(const std::string& p) const {
        const fs::path q(p);
        if (q.is_absolute() || p.rfind("builtin:", 0) == 0) return q;
        return fs::path(file).parent_path() / q;
    }
};

SceneMesh read_mesh(const Reader& r, const json& v, const std::string& path) {
    SceneMesh m;
    if (v.is_string()) {
        m.file = r.resolve(r.string(v, path)).string();
    } else if (v.is_object()) {
        r.only(v, kMeshKeys, path);
        if (!v.contains("file")) r.fail(path, "a mesh entry needs \"file\"");
        m.file = r.resolve(r.string(v["file"], path + ".file")).string();
        if (v.contains("name")) m.name = r.string(v["name"], path + ".name");
        glm::mat4 t(1.0f);
        if (v.contains("translate"))
            t = glm::translate(t, r.vec3(v["translate"], path + ".translate", -1e6, 1e6));
        if (v.contains("rotate")) {
            const glm::vec3 deg = r.vec3(v["rotate"], path + ".rotate", -36000, 36000);
            t = glm::rotate(t, glm::radians(deg.z), glm::vec3(0, 0, 1));
            t = glm::rotate(t, glm::radians(deg.y), glm::vec3(0, 1, 0));
            t = glm::rotate(t, glm::radians(deg.x), glm::vec3(1, 0, 0));
        }
        if (v.contains("scale")) {
            const json& s = v["scale"];
            const glm::vec3 k =
                s.is_array()
                    ? r.vec3(s, path + ".scale", 1e-6, 1e6)
                    : glm::vec3(static_cast<float>(r.number(s, path + ".scale", 1e-6, 1e6)));
            t = glm::scale(t, k);
        }
        m.transform = t;
    } else {
        r.fail(path, "must be a file name or {\"file\": …, \"translate\": …}");
    }
    if (m.name.empty()) {
        const std::string f = m.file;
        m.name = f.rfind("builtin:", 0) == 0 ? f.substr(8) : fs::path(f).stem().string();
    }
    if (m.name.find('/') != std::string::npos)
        r.fail(path + ".name", "a mesh name cannot hold '/' (objects are named MESH/OBJECT)");
    return m;
}

// A style: a preset or file by name, or a style document written inline.
Style read_style(const Reader& r, const json& v, const std::string& path, std::string& source) {
    try {
        if (v.is_string()) {
            source = r.string(v, path);
            const fs::path p = r.resolve(source);
            // A preset by its bare name; a file relative to the document otherwise.
            const bool preset = source.find('/') == std::string::npos &&
                                builtin_style_documents().count(source + ".json") > 0;
            return load_style(preset ? source : p.string());
        }
        if (v.is_object()) return parse_style(v.dump(), r.file);
    } catch (const InputError& e) {
        r.fail(path, (e.file().empty() || e.file() == r.file ? "" : e.file() + ": ") + e.reason());
    }
    r.fail(path, "must be a built-in style's name, a style file or a style document");
}

// A pattern against an object's name: the whole name, or (a pattern without '/') its last
// part, so "Wheels*" matches "truck/Wheels" and a file's "Node/Wheels" alike.
bool matches(const std::string& pattern, const std::string& name) {
    if (pattern.find('/') == std::string::npos) {
        const auto slash = name.rfind('/');
        if (slash != std::string::npos && glob_match(pattern, name.substr(slash + 1))) return true;
    }
    return glob_match(pattern, name);
}

}  // namespace

const std::vector<std::string>& scene_document_keys(const std::string& where) {
    static const std::map<std::string, std::vector<std::string>> keys = {
        {"", {kTopKeys.begin(), kTopKeys.end()}},
        {"meshes[]", {kMeshKeys.begin(), kMeshKeys.end()}},
        {"objects[]", {kObjectKeys.begin(), kObjectKeys.end()}},
        {"camera", {kCameraKeys.begin(), kCameraKeys.end()}}};
    const auto it = keys.find(where);
    if (it == keys.end()) throw InternalError("no scene document keys at '" + where + "'");
    return it->second;
}

bool is_scene_document(const fs::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".json";
}

void check_glob(const std::string& pattern) {
    if (pattern.empty()) throw InputError("an empty glob matches nothing");
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] == '\\') {
            if (++i == pattern.size()) throw InputError("bad glob '" + pattern + "': ends in \\");
        } else if (pattern[i] == '[') {
            std::size_t j = i + 1;
            if (j < pattern.size() && pattern[j] == '!') ++j;
            if (j < pattern.size() && pattern[j] == ']') ++j;  // "[]…]": ']' is in the set
            while (j < pattern.size() && pattern[j] != ']') ++j;
            if (j >= pattern.size()) throw InputError("bad glob '" + pattern + "': [ without ]");
            i = j;
        }
    }
}

bool glob_match(const std::string& pattern, const std::string& name) {
    check_glob(pattern);
    // Iterative matching with one backtrack point (the last '*'): linear in practice.
    std::size_t p = 0, n = 0, star = std::string::npos, resume = 0;
    auto one = [&](std::size_t& pi, char c) -> bool {  // match pattern[pi] against c, advance pi
        if (pattern[pi] == '?') {
            ++pi;
            return true;
        }
        if (pattern[pi] == '\\') {
            pi += 2;
            return pattern[pi - 1] == c;
        }
        if (pattern[pi] == '[') {
            std::size_t j = pi + 1;
            const bool negate = pattern[j] == '!';
            if (negate) ++j;
            bool in = false, first = true;
            for (; first || pattern[j] != ']'; first = false) {
                const char lo = pattern[j];
                if (j + 2 < pattern.size() && pattern[j + 1] == '-' && pattern[j + 2] != ']') {
                    in = in || (c >= lo && c <= pattern[j + 2]);
                    j += 3;
                } else {
                    in = in || c == lo;
                    ++j;
                }
            }
            pi = j + 1;
            return in != negate;
        }
        return pattern[pi++] == c;
    };
    while (n < name.size()) {
        if (p < pattern.size() && pattern[p] == '*') {
            star = p++;
            resume = n;
            continue;
        }
        std::size_t q = p;
        if (p < pattern.size() && one(q, name[n])) {
            p = q;
            ++n;
            continue;
        }
        if (star == std::string::npos) return false;
        p = star + 1;
        n = ++resume;
    }
    while (p < pattern.size() && pattern[p] == '*') ++p;
    return p == pattern.size();
}

SceneDocument parse_scene_document(const std::string& text, const std::string& file,
                                   bool meshes_given) {
    json j;
    try {
        j = json::parse(text);
    } catch (const json::parse_error& e) {
        const std::size_t pos = std::min<std::size_t>(e.byte, text.size());
        const int line =
            1 + static_cast<int>(std::count(
                    text.begin(), text.begin() + static_cast<long>(pos > 0 ? pos - 1 : 0), '\n'));
        std::string what = e.what();
        const auto cut = what.find("syntax error");
        throw InputError(file, line,
                         "malformed JSON: " + (cut == std::string::npos ? what : what.substr(cut)));
    } catch (const json::exception& e) {
        throw InputError(file, 0, std::string("malformed JSON: ") + e.what());
    }
    const Reader r{file};
    if (!j.is_object()) r.fail("", "a scene document must be a JSON object");
    r.only(j, kTopKeys, "");
    SceneDocument d;
    d.file = file;

    if (meshes_given) {
        // The caller's mesh stands for the scene: no file to read (load_scene_mesh is not used).
        if (j.contains("meshes"))
            r.fail("meshes", "the scene's mesh is given beside the document: name no mesh file");
    } else {
        if (!j.contains("meshes")) r.fail("meshes", "required: the mesh files of the scene");
        const json& meshes = j["meshes"];
        if (meshes.is_array()) {
            if (meshes.empty()) r.fail("meshes", "must name at least one mesh file");
            for (std::size_t i = 0; i < meshes.size(); ++i)
                d.meshes.push_back(read_mesh(r, meshes[i], fmt::format("meshes[{}]", i)));
        } else {
            d.meshes.push_back(read_mesh(r, meshes, "meshes"));
        }
    }
    std::set<std::string> mesh_names;
    for (std::size_t i = 0; i < d.meshes.size(); ++i)
        if (!mesh_names.insert(d.meshes[i].name).second)
            r.fail(fmt::format("meshes[{}]", i),
                   "two meshes are named '" + d.meshes[i].name + "': give one a \"name\"");

    if (j.contains("styles")) {
        const json& styles = j["styles"];
        if (!styles.is_object() || styles.empty())
            r.fail("styles",
                   "must be an object: a name for each style → a built-in style, a "
                   "style file or a style document");
        for (const auto& [name, v] : styles.items()) {
            SceneStyle s;
            s.name = name;
            s.style = read_style(r, v, "styles." + name, s.source);
            d.styles.push_back(std::move(s));
        }
    }
    auto style_index = [&](const json& v, const std::string& path) {
        const std::string name = r.string(v, path);
        for (std::size_t i = 0; i < d.styles.size(); ++i)
            if (d.styles[i].name == name) return i;
        std::string names;
        for (const auto& s : d.styles) names += (names.empty() ? "" : ", ") + s.name;
        r.fail(path, "no style '" + name + "' in \"styles\"" +
                         (names.empty() ? std::string(" (it has none)") : " (" + names + ")"));
    };
    if (j.contains("style")) {
        // The style of the objects no entry matches: one of "styles", or a preset or file.
        const json& v = j["style"];
        const std::string name = r.string(v, "style");
        auto it = std::find_if(d.styles.begin(), d.styles.end(),
                               [&](const SceneStyle& s) { return s.name == name; });
        if (it != d.styles.end()) {
            d.default_style = static_cast<std::size_t>(it - d.styles.begin());
        } else {
            SceneStyle s;
            s.name = name;
            s.style = read_style(r, v, "style", s.source);
            d.default_style = d.styles.size();
            d.styles.push_back(std::move(s));
        }
    } else {
        SceneStyle s;  // as `depict render` without --style
        s.name = "toon";
        s.source = "toon";
        auto it = std::find_if(d.styles.begin(), d.styles.end(),
                               [&](const SceneStyle& x) { return x.name == "toon"; });
        if (it != d.styles.end()) {
            d.default_style = static_cast<std::size_t>(it - d.styles.begin());
        } else {
            s.style = load_style("toon");
            d.default_style = d.styles.size();
            d.styles.push_back(std::move(s));
        }
    }

    if (j.contains("objects")) {
        const json& objects = j["objects"];
        if (!objects.is_array()) r.fail("objects", "must be a list of {\"match\", \"style\"}");
        for (std::size_t i = 0; i < objects.size(); ++i) {
            const std::string path = fmt::format("objects[{}]", i);
            const json& o = objects[i];
            if (!o.is_object()) r.fail(path, "must be {\"match\": GLOB, \"style\": NAME}");
            r.only(o, kObjectKeys, path);
            if (!o.contains("match") && !o.contains("material"))
                r.fail(path,
                       "needs \"match\" (object names or globs) or \"material\" "
                       "(material names or globs)");
            if (!o.contains("style")) r.fail(path, "needs \"style\": one of \"styles\"");
            SceneObjects e;
            auto globs = [&](const char* key, std::vector<std::string>& into) {
                if (!o.contains(key)) return;
                const json& m = o[key];
                const std::string at = path + "." + key;
                auto add = [&](const json& v, const std::string& p) {
                    const std::string g = r.string(v, p);
                    try {
                        check_glob(g);
                    } catch (const InputError& err) {
                        r.fail(p, err.reason());
                    }
                    into.push_back(g);
                };
                if (m.is_array()) {
                    if (m.empty()) r.fail(at, "must hold at least one glob");
                    for (std::size_t k = 0; k < m.size(); ++k)
                        add(m[k], fmt::format("{}[{}]", at, k));
                } else {
                    add(m, at);
                }
            };
            globs("match", e.patterns);
            globs("material", e.materials);
            e.style = style_index(o["style"], path + ".style");
            if (o.contains("layer")) e.layer = r.integer(o["layer"], path + ".layer", -1000, 1000);
            d.objects.push_back(std::move(e));
        }
    }

    if (j.contains("background")) {
        const nlohmann::json plain = nlohmann::json::parse(j.dump());
        const StyleReader colour(&plain, "", file);
        d.background = colour.color_at(plain["background"], "background");
        d.background_json = plain["background"];
    }
    if (j.contains("size")) {
        const json& s = j["size"];
        if (s.is_string()) {
            const std::string t = s.get<std::string>();
            const auto x = t.find('x');
            try {
                if (x == std::string::npos) throw std::invalid_argument(t);
                std::size_t used = 0;
                const int w = std::stoi(t.substr(0, x), &used);
                if (used != x) throw std::invalid_argument(t);
                const int h = std::stoi(t.substr(x + 1), &used);
                if (used != t.size() - x - 1) throw std::invalid_argument(t);
                d.size = {w, h};
            } catch (const std::exception&) {
                r.fail("size", "must be \"WIDTHxHEIGHT\" or [width, height], got " + s.dump());
            }
        } else if (s.is_array() && s.size() == 2) {
            d.size = {r.integer(s[0], "size[0]", 1, 16384), r.integer(s[1], "size[1]", 1, 16384)};
        } else {
            r.fail("size", "must be \"WIDTHxHEIGHT\" or [width, height], got " + s.dump());
        }
        if (d.size->first < 1 || d.size->first > 16384 || d.size->second < 1 ||
            d.size->second > 16384)
            r.fail("size", "each side must be in [1, 16384]");
    }
    if (j.contains("seed")) {
        const json& s = j["seed"];
        if (!s.is_number_unsigned() && !(s.is_number_integer() && s.get<long long>() >= 0))
            r.fail("seed", "must be a whole number ≥ 0, got " + s.dump());
        d.seed = s.get<std::uint64_t>();
    }
    if (j.contains("camera")) {
        const json& c = j["camera"];
        if (!c.is_object())
            r.fail("camera", "must be an object: file, view, fov, orthographic, path");
        r.only(c, kCameraKeys, "camera");
        if (c.contains("file")) d.camera = r.name_or_index(c["file"], "camera.file");
        if (c.contains("view")) {
            d.view = r.vec3(c["view"], "camera.view", -1e6, 1e6);
            if (glm::dot(*d.view, *d.view) < 1e-12f) r.fail("camera.view", "must not be zero");
        }
        if (c.contains("fov")) {
            d.fov = static_cast<float>(r.number(c["fov"], "camera.fov", 1.0, 170.0));
            if (!(*d.fov > 1.0f && *d.fov < 170.0f))
                r.fail("camera.fov", "must be in (1, 170) degrees");
        }
        if (c.contains("orthographic")) {
            if (!c["orthographic"].is_boolean())
                r.fail("camera.orthographic", "must be true or false");
            d.orthographic = c["orthographic"].get<bool>();
        }
        if (c.contains("path")) {
            d.path = r.string(c["path"], "camera.path");
            try {
                CameraPath::parse(d.path);
            } catch (const InputError& e) {
                r.fail("camera.path", e.reason());
            }
        }
        if (!d.camera.empty() && (d.view || d.fov || d.orthographic))
            r.fail("camera.file",
                   "a file camera has its own direction and field of view: give "
                   "view, fov and orthographic only without it");
        if (d.orthographic && d.fov)
            r.fail("camera.fov", "an orthographic view has no field of view");
    }
    if (j.contains("lights")) {
        d.lights = r.string(j["lights"], "lights");
        if (d.lights != "style" && d.lights != "file")
            r.fail("lights",
                   "must be \"style\" (each style's lights) or \"file\" (the mesh file's)");
    }
    if (j.contains("frames")) d.frames = r.integer(j["frames"], "frames", 1, 100000);
    if (j.contains("fps")) {
        d.fps = r.number(j["fps"], "fps", 0.0, 1000.0);
        if (!(*d.fps > 0.0)) r.fail("fps", "must be in (0, 1000]");
    }
    if (j.contains("animation")) d.animation = r.name_or_index(j["animation"], "animation");
    if (j.contains("animation_start"))
        d.animation_start = r.number(j["animation_start"], "animation_start", 0.0, 1e6);
    if (j.contains("frame_range")) d.frame_range = r.string(j["frame_range"], "frame_range");
    if (j.contains("object_motion")) {
        d.object_motion = r.string(j["object_motion"], "object_motion");
        try {
            ObjectMotion::parse(d.object_motion, std::numeric_limits<std::uint32_t>::max());
        } catch (const InputError& e) {
            r.fail("object_motion", e.reason());
        }
    }
    if (j.contains("halo_px")) d.halo_px = r.integer(j["halo_px"], "halo_px", 0, 256);
    return d;
}

SceneDocument load_scene_document(const std::string& file) {
    return parse_scene_document(read_file(file, 1 << 24), file);
}

mesh::TriangleMesh load_scene_mesh(const SceneDocument& doc, const mesh::MeshLimits& limits) {
    mesh::TriangleMesh out;
    const bool several = doc.meshes.size() > 1;
    for (std::size_t i = 0; i < doc.meshes.size(); ++i) {
        const SceneMesh& sm = doc.meshes[i];
        const std::string path = several ? fmt::format("meshes[{}]", i) : std::string("meshes");
        mesh::TriangleMesh m;
        if (sm.file.rfind("builtin:", 0) != 0 && !fs::exists(sm.file))
            throw InputError(doc.file, 0, path + ": no such file: " + sm.file);
        try {
            m = mesh::load_mesh(sm.file, limits);
        } catch (const InputError& e) {
            throw InputError(doc.file, 0, path + ": " + e.what());
        }
        if (sm.transform != glm::mat4(1.0f)) {
            const glm::mat3 n = glm::transpose(glm::inverse(glm::mat3(sm.transform)));
            for (auto& p : m.positions) p = glm::vec3(sm.transform * glm::vec4(p, 1.0f));
            for (auto& v : m.normals) {
                const glm::vec3 t = n * v;
                const float len = glm::length(t);
                if (len > 0.0f) v = t / len;
            }
            for (auto& c : m.cameras) {
                c.eye = glm::vec3(sm.transform * glm::vec4(c.eye, 1.0f));
                c.direction = glm::normalize(glm::mat3(sm.transform) * c.direction);
                c.up = glm::normalize(glm::mat3(sm.transform) * c.up);
            }
            for (auto& l : m.lights) {
                l.position = glm::vec3(sm.transform * glm::vec4(l.position, 1.0f));
                l.direction = glm::normalize(glm::mat3(sm.transform) * l.direction);
            }
            if (m.nodes) {
                // The roots carry the placement: the animation composes under it.
                auto g = std::make_shared<mesh::NodeGraph>(*m.nodes);
                for (auto& node : g->nodes)
                    if (node.parent < 0) node.local = sm.transform * node.local;
                m.nodes = std::move(g);
            }
        }
        if (several) {
            if (m.object_names.empty()) m.object_names.push_back("object");
            for (auto& name : m.object_names) name = sm.name + "/" + name;
        }
        if (i == 0) {
            out = std::move(m);
        } else {
            mesh::append(out, m);
            for (auto c : m.cameras) {
                c.node = -1;  // the other files' nodes are not merged: their cameras stand still
                out.cameras.push_back(c);
            }
            out.lights.insert(out.lights.end(), m.lights.begin(), m.lights.end());
        }
    }
    return out;
}

StyleAssignment single_style(const Style& style, std::size_t objects) {
    StyleAssignment a;
    a.styles = {style};
    a.style_names = {"style"};
    a.groups = {StyleAssignment::Group{}};
    a.object_group.assign(std::max<std::size_t>(1, objects), 0);
    return a;
}

StyleAssignment assign_styles(const SceneDocument& doc, const mesh::TriangleMesh& mesh) {
    const std::size_t n = std::max<std::size_t>(1, mesh.object_count());
    auto name_of = [&](std::size_t k) {
        return k < mesh.object_names.size() ? mesh.object_names[k] : std::string("object");
    };
    auto material_of = [&](std::size_t k) {
        const mesh::Material* m = mesh.material_of(k);
        return m ? m->name : std::string();
    };
    auto list = [&](auto&& name) {
        std::vector<std::string> seen;
        for (std::size_t k = 0; k < n; ++k) {
            const std::string s = name(k);
            if (!s.empty() && std::find(seen.begin(), seen.end(), s) == seen.end())
                seen.push_back(s);
        }
        std::string out;
        for (std::size_t i = 0; i < seen.size() && i < 40; ++i)
            out += (out.empty() ? "" : ", ") + seen[i];
        if (seen.size() > 40) out += fmt::format(", … ({} in all)", seen.size());
        return out.empty() ? std::string("none") : out;
    };
    // Per object, the (style, layer) the last matching entry gives.
    std::vector<std::pair<std::size_t, int>> chosen(n, {doc.default_style, 0});
    for (std::size_t e = 0; e < doc.objects.size(); ++e) {
        const SceneObjects& entry = doc.objects[e];
        // Each glob matches some object, else the entry is a mistake.
        auto check = [&](const std::vector<std::string>& globs, const char* key, auto&& name,
                         const char* what) {
            for (std::size_t p = 0; p < globs.size(); ++p) {
                bool any = false;
                for (std::size_t k = 0; k < n && !any; ++k)
                    any = std::string(key) == "match" ? matches(globs[p], name(k))
                                                      : glob_match(globs[p], name(k));
                if (any) continue;
                const std::string path = globs.size() > 1
                                             ? fmt::format("objects[{}].{}[{}]", e, key, p)
                                             : fmt::format("objects[{}].{}", e, key);
                throw InputError(doc.file, 0,
                                 fmt::format("{}: '{}' matches no {} of the scene (its {}s: {})",
                                             path, globs[p], what, what, list(name)));
            }
        };
        check(entry.patterns, "match", name_of, "object");
        check(entry.materials, "material", material_of, "material");
        bool any = false;
        for (std::size_t k = 0; k < n; ++k) {
            const bool by_name =
                entry.patterns.empty() ||
                std::any_of(entry.patterns.begin(), entry.patterns.end(),
                            [&](const std::string& g) { return matches(g, name_of(k)); });
            const bool by_material =
                entry.materials.empty() ||
                std::any_of(entry.materials.begin(), entry.materials.end(),
                            [&](const std::string& g) { return glob_match(g, material_of(k)); });
            if (by_name && by_material) {
                chosen[k] = {entry.style, entry.layer};
                any = true;
            }
        }
        if (!any)
            throw InputError(doc.file, 0,
                             fmt::format("objects[{}]: no object has both a name \"match\" "
                                         "matches and a material \"material\" matches",
                                         e));
    }
    // The styles used, in the document's order; groups by (style, layer).
    StyleAssignment a;
    std::map<std::size_t, std::size_t> style_slot;
    std::map<std::pair<std::size_t, int>, std::uint32_t> group_of;
    std::set<std::pair<std::size_t, int>> used(chosen.begin(), chosen.end());
    for (const auto& [s, layer] : used) {
        if (!style_slot.count(s)) {
            style_slot[s] = a.styles.size();
            a.styles.push_back(doc.styles[s].style);
            a.style_names.push_back(doc.styles[s].name);
        }
        group_of[{s, layer}] = static_cast<std::uint32_t>(a.groups.size());
        a.groups.push_back({style_slot[s], layer});
    }
    for (std::size_t k = 0; k < n; ++k) a.object_group.push_back(group_of[chosen[k]]);
    a.halo_px = doc.halo_px.value_or(0);
    return a;
}

}  // namespace depict::scene
