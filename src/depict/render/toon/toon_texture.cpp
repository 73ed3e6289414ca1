#include "depict/render/toon/toon_texture.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/common.hpp>

#include "depict/color/spaces.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/image/filter.h"
#include "depict/image/io.h"
#include "depict/render/toon/toon_ramp.h"

namespace depict::render {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Pair {
    float dark = 0, light = 0;
    float at(float tone) const { return dark + (light - dark) * tone; }
};

struct Operator {
    std::string op;
    float amount = 1.0f;
    float lo = 0.0f, hi = 1.0f, feather = 0.1f;
    Pair from{1.0f, 1.0f}, to{0.0f, 0.0f};
    glm::vec4 color{1.0f};
    float lighten = 0.0f;
    std::vector<image::Image> ramps;
    std::string transition = "smooth";

    float tone_weight(float t) const {
        if (t >= lo && t <= hi) return 1.0f;
        if (feather <= 0.0f) return 0.0f;
        float d = t < lo ? lo - t : t - hi;
        return std::max(0.0f, 1.0f - d / feather);
    }
    // Progress of the effect at detail D for tone t, 0 at `from`, 1 at `to`.
    float progress(float D, float t) const {
        float f = from.at(t), e = to.at(t);
        if (f == e) return D <= f ? 1.0f : 0.0f;
        return std::clamp((D - f) / (e - f), 0.0f, 1.0f);
    }
};

Pair pair_at(const scene::StyleReader& r, const char* key, float def) {
    const json* v = r.find(key);
    if (!v) return {def, def};
    // A number, or [at dark tones, at light tones].
    if (v->is_number()) {
        float x = static_cast<float>(r.number(key, def));
        return {x, x};
    }
    const json& a = r.array(key);
    if (a.size() != 2 || !a[0].is_number() || !a[1].is_number())
        r.fail(r.path_of(key), "must be a number in [0, 1] or [at dark, at light]");
    for (const auto& x : a)
        if (!(x.get<double>() >= 0.0 && x.get<double>() <= 1.0))
            r.fail(r.path_of(key), "values must be in [0, 1]");
    return {a[0].get<float>(), a[1].get<float>()};
}

image::Image ramp_from(const scene::StyleReader& r, int width) {
    r.only_schema_keys();
    return ramp_from_style(r, width);
}

Operator read_operator(const scene::StyleReader& r, int width) {
    Operator o;
    o.op = r.choice("op");
    r.only_schema_keys();
    o.amount = static_cast<float>(r.number("amount"));
    o.feather = static_cast<float>(r.number("feather"));
    if (const json* tv = r.find("tones")) {
        if (tv->is_string()) {
            std::string name = r.choice("tones");
            if (name == "dark")
                o.lo = 0.0f, o.hi = 0.33f;
            else if (name == "middle")
                o.lo = 0.33f, o.hi = 0.67f;
            else if (name == "light")
                o.lo = 0.67f, o.hi = 1.0f;
        } else {
            const json* t = &r.array("tones");
            if (t->size() != 2 || !(*t)[0].is_number() || !(*t)[1].is_number() ||
                !((*t)[0].get<double>() <= (*t)[1].get<double>()))
                r.fail(r.path_of("tones"),
                       "must be dark, middle, light, all or [lo, hi] with lo <= hi");
            o.lo = (*t)[0].get<float>();
            o.hi = (*t)[1].get<float>();
        }
    }
    o.from = pair_at(r, "from", r.spec("from").def.get<float>());
    o.to = pair_at(r, "to", r.spec("to").def.get<float>());
    o.color = r.color("color");
    o.lighten = static_cast<float>(r.number("lighten"));
    o.transition = r.choice("transition");
    if (o.op == "ramps") {
        const json& rs = r.array("ramps");
        if (rs.size() < 2) r.fail(r.path_of("ramps"), "needs at least two ramps");
        for (std::size_t i = 0; i < rs.size(); ++i) {
            if (!rs[i].is_object())
                r.fail(r.path_of("ramps") + "[" + std::to_string(i) + "]",
                       "must be an object {\"ramp\": [...]}");
            o.ramps.push_back(ramp_from(r.element("ramps", i), width));
        }
    } else if (r.has("ramps")) {
        r.fail(r.path_of("ramps"), "only the ramps operator takes ramps");
    }
    return o;
}

float luminance(const glm::vec4& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

void apply(const Operator& o, std::vector<glm::vec4>& row, float D, const glm::vec4& base_mean) {
    const int w = static_cast<int>(row.size());
    auto tone_of = [&](int x) { return (static_cast<float>(x) + 0.5f) / static_cast<float>(w); };
    std::vector<glm::vec4> src = row;
    if (o.op == "ramps") {
        const int k = static_cast<int>(o.ramps.size());
        float u = (1.0f - D) * static_cast<float>(k - 1);
        int i = std::min(k - 2, static_cast<int>(std::floor(u)));
        float f = u - static_cast<float>(i);
        if (o.transition == "smooth")
            f = f * f * (3 - 2 * f);
        else if (o.transition == "stepped")
            f = glm::smoothstep(0.4f, 0.6f, f);
        for (int x = 0; x < w; ++x) {
            glm::vec4 c = glm::mix(o.ramps[static_cast<std::size_t>(i)].at(x, 0),
                                   o.ramps[static_cast<std::size_t>(i + 1)].at(x, 0), f);
            row[static_cast<std::size_t>(x)] =
                glm::mix(src[static_cast<std::size_t>(x)], c, o.amount * o.tone_weight(tone_of(x)));
        }
        return;
    }
    for (int x = 0; x < w; ++x) {
        const float t = tone_of(x);
        const float s = o.amount * o.progress(D, t) * o.tone_weight(t);
        if (s <= 0.0f) continue;
        glm::vec4& c = row[static_cast<std::size_t>(x)];
        const glm::vec4 in = src[static_cast<std::size_t>(x)];
        if (o.op == "blur") {
            float sigma = s * static_cast<float>(w);
            if (sigma < 0.3f) continue;
            int r = static_cast<int>(std::ceil(3 * sigma));
            glm::vec4 acc(0.0f);
            float sum = 0.0f;
            for (int k = -r; k <= r; ++k) {
                float wt = std::exp(-0.5f * static_cast<float>(k * k) / (sigma * sigma));
                acc += wt * src[static_cast<std::size_t>(std::clamp(x + k, 0, w - 1))];
                sum += wt;
            }
            c = acc / sum;
        } else if (o.op == "shift") {
            // Receding shadows: the colour at tone t comes from tone t + shift (darker tones
            // slide toward the dark end), then lightened.
            float from_t = std::min(1.0f, t + s);
            int sx = std::clamp(static_cast<int>(from_t * static_cast<float>(w)), 0, w - 1);
            glm::vec4 moved = src[static_cast<std::size_t>(sx)];
            float l = o.lighten * s / std::max(o.amount, 1e-6f);
            c = glm::vec4(glm::mix(glm::vec3(moved), glm::vec3(1.0f), l), moved.a);
        } else if (o.op == "desaturate") {
            float y = luminance(in);
            c = glm::vec4(glm::mix(glm::vec3(in), glm::vec3(y), s), in.a);
        } else if (o.op == "hue") {
            color::dvec3 lab = color::xyz_to_lab(color::linear_to_xyz(color::dvec3(in)));
            color::dvec3 tgt = color::xyz_to_lab(color::linear_to_xyz(color::dvec3(o.color)));
            lab.y += s * (tgt.y - lab.y);
            lab.z += s * (tgt.z - lab.z);
            color::dvec3 lin = color::xyz_to_linear(color::lab_to_xyz(lab));
            c = glm::vec4(glm::clamp(glm::vec3(lin), glm::vec3(0.0f), glm::vec3(1.0f)), in.a);
        } else if (o.op == "contrast") {
            c = glm::vec4(glm::mix(glm::vec3(in), glm::vec3(base_mean), s), in.a);
        } else if (o.op == "tint") {
            c = glm::vec4(glm::mix(glm::vec3(in), glm::vec3(o.color), s),
                          glm::mix(in.a, o.color.a, s));
        } else if (o.op == "alpha") {
            c.a = in.a * (1.0f - s);
        }
    }
}

}  // namespace

image::Image build_toon_texture(const scene::StyleReader& r) {
    r.only_schema_keys();
    const int width = r.integer("width");
    const int height = r.integer("height");
    image::Image base;
    const json* b = r.find("base");
    if (!b) r.fail(r.path_of("base"), "a texture needs a base ramp");
    if (b->is_string()) {
        image::Image img;
        try {
            img = image::read_image(r.resolve(b->get<std::string>()));
        } catch (const InputError& e) {
            r.fail(r.path_of("base"), e.what());
        }
        base = ramp_from_image(img, width);
    } else {
        base = ramp_from(r.child("base"), width);
    }
    std::vector<Operator> ops;
    const json& list = r.array("operators");
    for (std::size_t i = 0; i < list.size(); ++i)
        ops.push_back(read_operator(r.element("operators", i), width));
    glm::vec4 mean(0.0f);
    for (int x = 0; x < width; ++x) mean += base.at(x, 0);
    mean /= static_cast<float>(width);
    image::Image tex(width, height);
    for (int y = 0; y < height; ++y) {
        float D =
            height == 1 ? 1.0f : 1.0f - static_cast<float>(y) / static_cast<float>(height - 1);
        std::vector<glm::vec4> row(static_cast<std::size_t>(width));
        for (int x = 0; x < width; ++x) row[static_cast<std::size_t>(x)] = base.at(x, 0);
        for (const auto& o : ops) apply(o, row, D, mean);
        for (int x = 0; x < width; ++x) tex.at(x, y) = row[static_cast<std::size_t>(x)];
    }
    return tex;
}

image::Image build_toon_texture_file(const std::string& text, const std::string& file) {
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::exception& e) {
        throw InputError(file, 0, std::string("malformed JSON: ") + e.what());
    }
    if (!doc.is_object()) throw InputError(file, 0, "a toon texture spec must be a JSON object");
    return build_toon_texture(scene::StyleReader(&doc, "", file, "toon_texture"));
}

image::Image load_toon_texture(const std::string& name, const scene::StyleReader& at) {
    const auto& specs = builtin_toon_texture_specs();
    auto builtin = [&](const std::string& stem) -> const std::string* {
        auto it = specs.find(stem + ".json");
        return it == specs.end() ? nullptr : &it->second;
    };
    if (name.find('/') == std::string::npos && name.find('.') == std::string::npos)
        if (const std::string* s = builtin(name))
            return build_toon_texture_file(*s, "data/toon/" + name + ".json");
    fs::path p = at.resolve(name);
    std::error_code ec;
    if (!fs::exists(p, ec) && fs::exists(name, ec)) p = name;  // relative to the working folder
    if (fs::exists(p, ec)) return image::read_image(p);
    if (const std::string* s = builtin(fs::path(name).stem().string()))
        return build_toon_texture_file(*s, "data/toon/" + fs::path(name).stem().string() + ".json");
    std::string names;
    for (const auto& [f, t] : specs)
        names += (names.empty() ? "" : ", ") + f.substr(0, f.size() - 5);
    throw InputError(name, 0, "no such toon texture file, and not a built-in one (" + names + ")");
}

}  // namespace depict::render
