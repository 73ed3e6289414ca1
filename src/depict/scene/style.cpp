#include "depict/scene/style.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "depict/color/spaces.h"
#include "depict/core/check.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/scene/style_schema.h"

namespace depict::scene {
using nlohmann::json;

StyleReader::StyleReader(const json* j, std::string path, std::string file)
    : j_(j), path_(std::move(path)), file_(std::move(file)), schema_(schema_path_of(path_)) {}

StyleReader::StyleReader(const json* j, std::string path, std::string file, std::string schema)
    : j_(j), path_(std::move(path)), file_(std::move(file)), schema_(std::move(schema)) {}

const ParamSpec& StyleReader::spec(const char* key) const {
    const std::string at = schema_.empty() ? key : schema_ + "." + key;
    const ParamSpec* s = find_param(at);
    DEPICT_CHECK_MSG(s != nullptr, "the style schema does not describe " + at);
    return *s;
}

std::string StyleReader::path_of(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
}

void StyleReader::fail(const std::string& path, const std::string& reason) const {
    throw InputError(file_.empty() ? "style" : file_, 0, path + ": " + reason);
}

const json* StyleReader::find(const char* key) const {
    if (!j_ || !j_->is_object()) return nullptr;
    auto it = j_->find(key);
    return it == j_->end() ? nullptr : &*it;
}

bool StyleReader::has(const char* key) const { return find(key) != nullptr; }

double StyleReader::number(const char* key) const {
    const ParamSpec& s = spec(key);
    DEPICT_CHECK_MSG(s.def.is_number(), "no default in the schema for " + s.path);
    return number(key, s.def.get<double>());
}

double StyleReader::number(const char* key, double def) const {
    const ParamSpec& s = spec(key);
    DEPICT_CHECK(s.type == ParamType::Number || s.type == ParamType::NumberOrPair);
    const json* v = find(key);
    if (!v) return def;
    if (s.or_false && v->is_boolean() && !v->get<bool>()) return def;  // the caller asks first
    if (!v->is_number())
        fail(path_of(key), std::string("must be a number") + (s.or_false ? " or false" : "") +
                               ", got " + v->dump());
    double x = v->get<double>();
    if (!std::isfinite(x) || (s.lo_open ? !(x > s.lo) : x < s.lo) || x > s.hi)
        fail(path_of(key), fmt::format("must be in {}, got {}", describe_range(s), v->dump()));
    return x;
}

int StyleReader::integer(const char* key) const {
    const ParamSpec& s = spec(key);
    DEPICT_CHECK_MSG(s.def.is_number_integer(), "no default in the schema for " + s.path);
    return integer(key, s.def.get<int>());
}

int StyleReader::integer(const char* key, int def) const {
    const ParamSpec& s = spec(key);
    DEPICT_CHECK(s.type == ParamType::Integer);
    const json* v = find(key);
    if (!v) return def;
    if (!v->is_number_integer()) fail(path_of(key), "must be an integer, got " + v->dump());
    long long x = v->get<long long>();
    if (static_cast<double>(x) < s.lo || static_cast<double>(x) > s.hi)
        fail(path_of(key), fmt::format("must be in [{}, {}], got {}", s.lo, s.hi, v->dump()));
    return static_cast<int>(x);
}

bool StyleReader::boolean(const char* key) const {
    const ParamSpec& s = spec(key);
    DEPICT_CHECK(s.type == ParamType::Boolean && s.def.is_boolean());
    const json* v = find(key);
    if (!v) return s.def.get<bool>();
    if (!v->is_boolean()) fail(path_of(key), "must be true or false, got " + v->dump());
    return v->get<bool>();
}

std::string StyleReader::string(const char* key, const std::string& def) const {
    const json* v = find(key);
    if (!v) return def;
    if (!v->is_string()) fail(path_of(key), "must be a string, got " + v->dump());
    return v->get<std::string>();
}

std::string StyleReader::choice(const char* key) const {
    const ParamSpec& sp = spec(key);
    DEPICT_CHECK(sp.type == ParamType::Choice || sp.type == ParamType::Tones);
    const std::string s = string(key, sp.def.is_string() ? sp.def.get<std::string>() : "");
    std::string list;
    for (const auto& a : sp.choices) {
        if (s == a) return s;
        list += (list.empty() ? "" : ", ") + a;
    }
    fail(path_of(key), "must be one of " + list + ", got \"" + s + "\"");
}

glm::vec4 StyleReader::color_at(const json& v, const std::string& path) const {
    if (v.is_string()) {
        std::string s = v.get<std::string>();
        if (s == "transparent") return glm::vec4(0.0f);
        std::string hex = s;
        float alpha = 1.0f;
        if (!hex.empty() && hex[0] == '#' && hex.size() == 9) {
            try {
                alpha = static_cast<float>(std::stoi(hex.substr(7, 2), nullptr, 16)) / 255.0f;
            } catch (const std::exception&) {
                fail(path, "not a colour: \"" + s + "\"");
            }
            hex = hex.substr(0, 7);
        }
        try {
            glm::dvec3 lin = color::srgb_to_linear(color::parse_hex(hex));
            return glm::vec4(glm::vec3(lin), alpha);
        } catch (const InputError&) {
            fail(path, "not a colour: \"" + s + "\" (use #rrggbb, #rrggbbaa or [r, g, b])");
        }
    }
    if (v.is_array() && (v.size() == 3 || v.size() == 4)) {
        float c[4] = {0, 0, 0, 1};
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (!v[i].is_number() || !(v[i].get<double>() >= 0.0 && v[i].get<double>() <= 1.0))
                fail(path + "[" + std::to_string(i) + "]", "must be a number in [0, 1]");
            c[i] = v[i].get<float>();
        }
        glm::dvec3 lin = color::srgb_to_linear(glm::dvec3(c[0], c[1], c[2]));
        return glm::vec4(glm::vec3(lin), c[3]);
    }
    fail(path, "not a colour: " + v.dump() + " (use \"#rrggbb\" or [r, g, b] in 0-1 sRGB)");
}

glm::vec4 StyleReader::color(const char* key) const {
    const ParamSpec& s = spec(key);
    DEPICT_CHECK(s.type == ParamType::Color && !s.def.is_null());
    const json* v = find(key);
    return color_at(v ? *v : s.def, path_of(key));
}

glm::vec4 StyleReader::color(const char* key, const glm::vec4& def) const {
    DEPICT_CHECK(spec(key).type == ParamType::Color);
    const json* v = find(key);
    return v ? color_at(*v, path_of(key)) : def;
}

glm::vec3 StyleReader::vec3(const char* key, const glm::vec3& def) const {
    const json* v = find(key);
    if (!v) return def;
    if (!v->is_array() || v->size() != 3) fail(path_of(key), "must be [x, y, z], got " + v->dump());
    glm::vec3 out;
    for (int i = 0; i < 3; ++i) {
        const json& c = (*v)[static_cast<std::size_t>(i)];
        if (!c.is_number() || !std::isfinite(c.get<double>()))
            fail(path_of(key) + "[" + std::to_string(i) + "]", "must be a finite number");
        out[i] = c.get<float>();
    }
    return out;
}

StyleReader StyleReader::child(const char* key) const {
    static const json empty = json::object();
    const json* v = find(key);
    const std::string schema = schema_.empty() ? key : schema_ + "." + key;
    if (!v) return StyleReader(&empty, path_of(key), file_, schema);
    if (!v->is_object()) fail(path_of(key), "must be an object, got " + v->dump());
    return StyleReader(v, path_of(key), file_, schema);
}

StyleReader StyleReader::element(const char* key, std::size_t i) const {
    const json& a = array(key);
    DEPICT_CHECK(i < a.size());
    const std::string p = path_of(key) + "[" + std::to_string(i) + "]";
    if (!a[i].is_object()) fail(p, "must be an object, got " + a[i].dump());
    return StyleReader(&a[i], p, file_, (schema_.empty() ? key : schema_ + "." + key) + "[]");
}

void StyleReader::only_schema_keys() const {
    if (!j_ || !j_->is_object()) return;
    const std::vector<const ParamSpec*> specs = params_in(schema_);
    for (auto it = j_->begin(); it != j_->end(); ++it) {
        const bool ok = std::any_of(specs.begin(), specs.end(),
                                    [&](const ParamSpec* s) { return s->key() == it.key(); });
        if (!ok) {
            std::string list;
            for (const ParamSpec* s : specs) list += (list.empty() ? "" : ", ") + s->key();
            fail(path_of(it.key()), "unknown key (valid here: " + list + ")");
        }
    }
}

const json& StyleReader::array(const char* key) const {
    static const json empty = json::array();
    const json* v = find(key);
    if (!v) return empty;
    if (!v->is_array()) fail(path_of(key), "must be an array, got " + v->dump());
    return *v;
}

std::vector<StyleReader> StyleReader::elements(const char* key, std::size_t most) const {
    const json& arr = array(key);
    if (arr.empty()) fail(path_of(key), "needs at least one layer");
    if (arr.size() > most) fail(path_of(key), fmt::format("at most {} layers", most));
    std::vector<StyleReader> out;
    for (std::size_t i = 0; i < arr.size(); ++i) {
        out.push_back(element(key, i));
        out.back().only_schema_keys();
    }
    return out;
}

void StyleReader::only_keys(std::initializer_list<const char*> allowed) const {
    if (!j_ || !j_->is_object()) return;
    for (auto it = j_->begin(); it != j_->end(); ++it) {
        bool ok = std::any_of(allowed.begin(), allowed.end(),
                              [&](const char* a) { return it.key() == a; });
        if (!ok) {
            std::string list;
            for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
            fail(path_of(it.key()), "unknown key (valid here: " + list + ")");
        }
    }
}

std::filesystem::path StyleReader::resolve(const std::string& p) const {
    std::filesystem::path path(p);
    if (path.is_absolute() || file_.empty()) return path;
    return std::filesystem::path(file_).parent_path() / path;
}

namespace {

Light parse_light(const StyleReader& r) {
    r.only_schema_keys();
    Light l;
    std::string type = r.choice("type");
    l.type = type == "point"  ? Light::Type::Point
             : type == "spot" ? Light::Type::Spot
                              : Light::Type::Directional;
    l.space = r.choice("space") == "world" ? Light::Space::World : Light::Space::Camera;
    if (l.type == Light::Type::Directional) {
        l.vector = r.vec3("direction", l.vector);
        if (!(glm::length(l.vector) > 0.0f)) r.fail(r.path_of("direction"), "must not be zero");
    } else {
        if (!r.has("position"))
            r.fail(r.path_of("position"), "a " + type + " light needs a position");
        l.vector = r.vec3("position", glm::vec3(0.0f));
    }
    if (l.type == Light::Type::Spot) {
        l.aim = r.vec3("aim", l.aim);
        if (!(glm::length(l.aim) > 0.0f)) r.fail(r.path_of("aim"), "must not be zero");
        l.cone_deg = static_cast<float>(r.number("cone"));
        l.cone_blend = static_cast<float>(r.number("cone_blend"));
    } else {
        for (const char* k : {"aim", "cone", "cone_blend"})
            if (r.has(k)) r.fail(r.path_of(k), "only a spot light takes this");
    }
    l.color = glm::vec3(r.color("color"));
    l.intensity = static_cast<float>(r.number("intensity"));
    return l;
}

}  // namespace

Style parse_style(const std::string& text, const std::string& file) {
    Style s;
    s.file = file;
    try {
        s.doc = json::parse(text);
    } catch (const json::parse_error& e) {
        std::size_t pos = std::min<std::size_t>(e.byte, text.size());
        int line =
            1 + static_cast<int>(std::count(
                    text.begin(), text.begin() + static_cast<long>(pos > 0 ? pos - 1 : 0), '\n'));
        std::string what = e.what();
        auto cut = what.find("syntax error");
        throw InputError(file, line,
                         "malformed JSON: " + (cut == std::string::npos ? what : what.substr(cut)));
    } catch (const json::exception& e) {  // e.g. a number too large for a double
        throw InputError(file, 0, std::string("malformed JSON: ") + e.what());
    }
    if (!s.doc.is_object()) throw InputError(file, 0, "a style document must be a JSON object");
    StyleReader r = s.reader();
    r.only_schema_keys();
    if (r.has("renderer") && r.has("shading"))
        r.fail("shading", "give renderer or shading, not both");
    s.shading = r.has("shading") ? r.choice("shading") : r.choice("renderer");
    const bool patterned =
        s.shading == "halftone" || s.shading == "hatching" || s.shading == "paper";
    if (!patterned && r.has("pattern"))
        r.fail("pattern", "only the halftone, hatching and paper renderers take this");
    if (s.shading != "painterly" && r.has("painterly"))
        r.fail("painterly", "only the painterly renderer takes this");
    if (s.shading != "xtoon")
        for (const char* k : {"texture", "detail", "shape", "blend", "opacity", "layers"})
            if (r.has(k))
                r.fail(k, "only the xtoon renderer takes this (set \"renderer\": \"xtoon\")");
    s.background = r.color("background");
    s.color = color_source_named(r.choice("color"), file);
    s.samples = r.integer("samples");
    if (s.samples & (s.samples - 1)) r.fail("samples", "must be 1, 2, 4, 8 or 16");
    if (r.has("lights")) {
        const json& lights = r.array("lights");
        if (lights.empty()) r.fail("lights", "needs at least one light");
        s.lights.clear();
        for (std::size_t i = 0; i < lights.size(); ++i)
            s.lights.push_back(parse_light(r.element("lights", i)));
    }
    return s;
}

ColorSource color_source_named(const std::string& name, const std::string& where) {
    if (name == "style") return ColorSource::Style;
    if (name == "material") return ColorSource::Material;
    if (name == "tint") return ColorSource::Tint;
    throw InputError(where, 0, "colour source '" + name + "': give style, material or tint");
}

std::vector<std::string> builtin_style_names() {
    std::vector<std::string> names;
    for (const auto& [file, text] : builtin_style_documents())
        names.push_back(file.substr(0, file.size() - 5));  // without ".json"
    std::sort(names.begin(), names.end());  // by name ("hatching" before "hatching-…")
    return names;
}

Style load_style(const std::string& name_or_file) {
    const auto& builtin = builtin_style_documents();
    auto it = builtin.find(name_or_file + ".json");
    if (it != builtin.end() && name_or_file.find('/') == std::string::npos) {
        Style s = parse_style(it->second, "data/styles/" + it->first);
        s.file.clear();  // not a file of the user's: nothing to protect, nothing relative
        return s;
    }
    std::error_code ec;
    if (!std::filesystem::exists(name_or_file, ec)) {
        std::string names;
        for (const auto& n : builtin_style_names()) names += (names.empty() ? "" : ", ") + n;
        throw InputError(name_or_file, 0, "no such file, and not a built-in style (" + names + ")");
    }
    return parse_style(read_file(name_or_file, 1 << 24), name_or_file);
}

Style lights_turned(Style s, float deg) {
    if (deg == 0.0f) return s;
    const float a = glm::radians(deg), c = std::cos(a), sn = std::sin(a);
    for (auto& l : s.lights)
        l.vector = glm::vec3(c * l.vector.x + sn * l.vector.z, l.vector.y,
                             -sn * l.vector.x + c * l.vector.z);
    return s;
}

}  // namespace depict::scene
