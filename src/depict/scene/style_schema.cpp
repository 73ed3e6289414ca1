#include "depict/scene/style_schema.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <optional>

namespace depict::scene {
using nlohmann::json;

namespace {

// [SECTION] The table
// A small builder so that each parameter is one line: path, range, default, doc.
struct Builder {
    std::vector<ParamSpec> specs;
    std::string renderers;  // for the next specs, until changed

    ParamSpec& add(std::string path, ParamType t, std::string doc) {
        ParamSpec s;
        s.path = std::move(path);
        s.type = t;
        s.doc = std::move(doc);
        specs.push_back(std::move(s));
        return specs.back();
    }
    ParamSpec& group(std::string path, std::string doc, std::string renderer_list = "") {
        ParamSpec& s = add(std::move(path), ParamType::Object, std::move(doc));
        s.renderers = std::move(renderer_list);
        return s;
    }
    ParamSpec& list(std::string path, double most, std::string doc, std::string like = "-") {
        ParamSpec& s = add(std::move(path), ParamType::List, std::move(doc));
        s.hi = most;
        if (like != "-") s.like = std::move(like);
        return s;
    }
    ParamSpec& number(std::string path, json def, double lo, double hi, std::string doc) {
        ParamSpec& s = add(std::move(path), ParamType::Number, std::move(doc));
        s.def = std::move(def);
        s.lo = lo;
        s.hi = hi;
        return s;
    }
    ParamSpec& above(std::string path, json def, double lo, double hi, std::string doc) {
        ParamSpec& s = number(std::move(path), std::move(def), lo, hi, std::move(doc));
        s.lo_open = true;
        return s;
    }
    ParamSpec& integer(std::string path, json def, double lo, double hi, std::string doc) {
        ParamSpec& s = add(std::move(path), ParamType::Integer, std::move(doc));
        s.def = std::move(def);
        s.lo = lo;
        s.hi = hi;
        return s;
    }
    ParamSpec& choice(std::string path, json def, std::vector<std::string> values,
                      std::string doc) {
        ParamSpec& s = add(std::move(path), ParamType::Choice, std::move(doc));
        s.def = std::move(def);
        s.choices = std::move(values);
        return s;
    }
    ParamSpec& color(std::string path, json def, std::string doc) {
        ParamSpec& s = add(std::move(path), ParamType::Color, std::move(doc));
        s.def = std::move(def);
        return s;
    }
    ParamSpec& file(std::string path, json def, std::vector<std::string> builtins,
                    std::string doc) {
        ParamSpec& s = add(std::move(path), ParamType::File, std::move(doc));
        s.def = std::move(def);
        s.choices = std::move(builtins);
        return s;
    }
};

std::vector<ParamSpec> build() {
    Builder b;
    const std::vector<std::string> renderers = {"toon",     "lambert",  "phong", "xtoon",
                                                "halftone", "hatching", "paper", "painterly"};
    // Common
    b.add("name", ParamType::Text, "the style's name (the studio's presets list, the gallery)");
    b.add("description", ParamType::Text, "a sentence about the style");
    b.choice("renderer", "toon", renderers,
             "the renderer (`shading` is the older name of this key; give one of them)");
    b.choice("shading", nullptr, renderers, "the older name of `renderer`");
    b.color("background", "#ffffff", "the colour behind the model");
    b.choice("color", "style", {"style", "material", "tint"},
             "where the surface colour comes from: the style's colours; the mesh file's "
             "materials (base colour and texture) shaded by the style's tones; or the style's "
             "colours multiplied by the materials'");
    b.integer("samples", 4, 1, 16, "MSAA samples: 1, 2, 4, 8 or 16").choices = {"1", "2", "4", "8",
                                                                                "16"};
    b.list("lights", 0,
           "the lights; toon shading uses the first (the key light), others sum up to 8");
    b.choice("lights[].type", "directional", {"directional", "point", "spot"}, "the kind of light");
    b.add("lights[].direction", ParamType::Vec3, "toward a directional light").def =
        json::array({-0.4, 0.6, 0.7});
    b.add("lights[].position", ParamType::Vec3,
          "where a point or spot light is (a point or spot light needs it)");
    b.add("lights[].aim", ParamType::Vec3, "spot: the direction it points along").def =
        json::array({0, 0, -1});
    b.number("lights[].cone", 30, 0.1, 89.9, "spot: the cone's half-angle, degrees");
    b.number("lights[].cone_blend", 0.15, 0, 1,
             "spot: the share of the cone over which the light fades toward its edge");
    b.choice("lights[].space", "camera", {"camera", "world"},
             "camera: x right, y up, z toward the viewer; world: the mesh's axes");
    b.color("lights[].color", "#ffffff", "the light's colour");
    b.number("lights[].intensity", 1, 0, 1000, "the light's strength");

    // Mesh lines over any renderer
    b.group("lines", "mesh lines drawn over the picture, whatever the renderer (docs/lines.md)");
    b.add("lines.kinds", ParamType::Flags, "which lines").choices = {"silhouette", "crease",
                                                                     "border", "suggestive", "all"};
    b.specs.back().def = "silhouette";
    b.number("lines.width", 1.5, 0.1, 64, "their width in pixels");
    b.color("lines.color", nullptr, "their colour (near black)");
    b.number("lines.crease_angle", 40, 0, 180,
             "the dihedral angle above which an edge is a crease");
    b.number("lines.suggestive_threshold", 1, 0, 1000,
             "the least D_w κ_r of a suggestive contour, in 1/radius² (larger: fewer)");

    // Toon, Lambert, Phong (the tone of the dynamic patterns is a toon shading too)
    b.group("toon", "the toon ramp: tone n·l through a 1D texture", "toon halftone hatching paper");
    b.add("toon.ramp", ParamType::ColorList,
          "the colours, darkest tone first (default: the toon preset's three blues)")
        .hi = 64;
    b.add("toon.thresholds", ParamType::NumberList,
          "tone n·l where each band starts: increasing, one fewer than the colours (default: "
          "equally spaced)")
        .hi = 1;
    b.number("toon.smooth", 0, 0, 1, "width in tone of the blend across each threshold");
    b.file("toon.texture", nullptr, {}, "a PNG whose top row is the ramp, instead of `ramp`");
    b.group("lambert", "diffuse shading", "lambert");
    b.color("lambert.color", "#cbbba0", "the albedo");
    b.number("lambert.ambient", 0.1, 0, 1, "light that reaches every surface");
    b.group("phong", "diffuse shading with a highlight (r·v)^shininess", "phong");
    b.color("phong.color", "#cbbba0", "the albedo");
    b.number("phong.ambient", 0.1, 0, 1, "light that reaches every surface");
    b.number("phong.specular", 0.5, 0, 4, "the highlight's strength");
    b.number("phong.shininess", 32, 1, 1000, "the highlight's exponent (larger: smaller)");

    // X-Toon (ch. 2): `layers` holds 1 to 4 layers, or the root holds one layer's keys
    const std::vector<std::string> maps = {"none",       "depth",     "focus",
                                           "silhouette", "highlight", "motion",
                                           "curvature",  "vertex",    "image"};
    b.list("layers", 4, "X-Toon layers, painted in order (or one layer's keys at the root)")
        .renderers = "xtoon";
    b.add("layers[].name", ParamType::Text, "the layer's name");
    b.file("layers[].texture", "blur", {"<toon textures>"},
           "the 2D toon texture (tone across, detail down): a built-in, a PNG, a spec file, or an "
           "inline spec object (toon_texture)")
        .like = "toon_texture";
    b.group("layers[].detail", "the detail map D that picks the texture's row");
    b.choice("layers[].detail.map", "none", maps,
             "what D follows (docs/xtoon.md has each formula)");
    b.add("layers[].detail.invert", ParamType::Boolean, "use 1 − D").def = false;
    b.above("layers[].detail.zmin", nullptr, 0, 1e9,
            "depth, focus: the nearest depth (automatic: the model's bounding sphere; focus: 0.1 × "
            "radius)");
    b.number("layers[].detail.r", nullptr, 0, 1e9,
             "depth, focus: far / near ratio, > 1 (automatic; focus 6); silhouette: the exponent "
             "of |n·v|, ≥ 0 (1)");
    b.add("layers[].detail.focus", ParamType::Vec3,
          "focus: the world point in focus (default: the bounding-box centre)");
    auto& fp = b.add("layers[].detail.focus_pixel", ParamType::Vec2,
                     "focus: the pixel [x, y] whose surface is in focus");
    fp.hi = 1e6;
    auto& fu = b.add("layers[].detail.focus_uv", ParamType::Vec2,
                     "focus: [u, v] in the frame, 0, 0 the top left");
    fu.hi = 1;
    b.number("layers[].detail.s", 20, 1, 10000, "highlight: the exponent of max(v·r, 0)");
    b.above("layers[].detail.max_pixels", 20, 0, 1e9,
            "motion: the motion in pixels that gives D = 0");
    b.above("layers[].detail.max", nullptr, 0, 1e9,
            "curvature, vertex: the value that gives D = 1 (the 90th percentile)");
    b.file("layers[].detail.image", nullptr, {},
           "image: a PNG whose red channel is D, stretched to the frame");
    b.group("layers[].shape", "shape detail: normals blended toward an abstract shape (ch. 2.3)");
    b.choice("layers[].shape.abstraction", "none",
             {"none", "smoothed", "ellipsoid", "ellipsoid-pca", "cylinder", "sphere"},
             "the abstract shape");
    b.number("layers[].shape.weight", nullptr, 0, 1,
             "how far toward it (1 with an abstraction, else 0)");
    b.integer("layers[].shape.iterations", 20, 0, 10000, "smoothed: Laplacian smoothing steps");
    b.number("layers[].shape.strength", 0.5, 0, 1, "smoothed: the step size");
    b.group("layers[].shape.local",
            "a detail map weighting the shape per pixel (the keys of detail)")
        .like = "layers[].detail";
    b.choice("layers[].blend", "normal", {"normal", "multiply", "screen", "add"},
             "how a layer goes over those below it");
    b.number("layers[].opacity", 1, 0, 1, "the layer's opacity");

    // Toon textures (data/toon/*.json, `depict toon-texture`, or inline as `texture`)
    b.group("toon_texture", "a toon texture spec: a base ramp and operators down the detail axis",
            "xtoon");
    b.add("toon_texture.name", ParamType::Text, "the texture's name");
    b.add("toon_texture.description", ParamType::Text, "a sentence about it");
    b.integer("toon_texture.width", 256, 2, 4096, "texels across (tone)");
    b.integer("toon_texture.height", 64, 1, 4096, "texels down (detail)");
    b.group("toon_texture.base", "the ramp at full detail (or a PNG whose top row it is)");
    b.add("toon_texture.base.ramp", ParamType::ColorList, "the colours, darkest first").hi = 64;
    b.add("toon_texture.base.thresholds", ParamType::NumberList, "where each band starts").hi = 1;
    b.number("toon_texture.base.smooth", 0, 0, 1, "the blend across each threshold");
    b.list("toon_texture.operators", 0, "applied in order to each row, by its detail D");
    b.choice("toon_texture.operators[].op", nullptr,
             {"blur", "shift", "ramps", "desaturate", "hue", "contrast", "tint", "alpha"},
             "the operator (docs/toon-texture.md)");
    b.number("toon_texture.operators[].amount", 1, 0, 1, "its strength at D = 0");
    b.add("toon_texture.operators[].tones", ParamType::Tones, "the tones it touches").choices = {
        "dark", "middle", "light", "all"};
    b.specs.back().def = "all";
    b.number("toon_texture.operators[].feather", 0.1, 0, 1, "the soft edge of `tones`");
    auto& from = b.add("toon_texture.operators[].from", ParamType::NumberOrPair,
                       "the detail where it starts (or [at dark, at light])");
    from.hi = 1;
    from.def = 1;
    auto& to = b.add("toon_texture.operators[].to", ParamType::NumberOrPair,
                     "the detail where it is full (or [at dark, at light])");
    to.hi = 1;
    to.def = 0;
    b.color("toon_texture.operators[].color", "#ffffff", "tint: the colour");
    b.number("toon_texture.operators[].lighten", 0, 0, 1, "tint: lighten toward white");
    b.choice("toon_texture.operators[].transition", "smooth", {"linear", "smooth", "stepped"},
             "ramps: how one ramp gives way to the next");
    b.list("toon_texture.operators[].ramps", 0, "ramps: two or more ramps down the detail axis",
           "toon_texture.base");

    // Dynamic patterns (ch. 4)
    b.group("pattern", "the 2D pattern that follows the 3D motion", "halftone hatching paper");
    b.number("pattern.period", 8, 1, 512, "pixels between dots or lines");
    b.number("pattern.angle", 0, -360, 360, "degrees");
    b.color("pattern.ink", nullptr, "the marks' colour (near black)");
    b.color("pattern.paper", nullptr, "the paper's colour (the background)");
    b.number("pattern.edge", 0.1, 0.001, 0.5, "the marks' soft edge, in periods");
    b.integer("pattern.layers", 1, 1, 2, "hatching: 2 adds cross-hatching in the dark tones");
    b.list("pattern.hatching", 8,
           "hatching: 1 to 8 layers of lines, each with its own direction, spacing, width, ink "
           "and tones (instead of `layers`)")
        .renderers = "hatching";
    b.number("pattern.hatching[].angle", 0, -360, 360,
             "the lines' direction, degrees from the pattern's (0: along u)");
    b.number("pattern.hatching[].spacing", 1, 0.1, 16, "periods between the lines");
    b.number("pattern.hatching[].width", 1, 0.01, 1,
             "the most of the spacing a line covers (at tone_full)");
    b.color("pattern.hatching[].ink", nullptr, "the lines' colour (default: the pattern's ink)");
    b.above("pattern.hatching[].tone_begin", 1, 0, 1,
            "the tone below which the lines appear (thin)");
    b.number("pattern.hatching[].tone_full", 0, 0, 1,
             "the tone at which they reach their width (less than tone_begin)");
    b.number("pattern.paper_contrast", nullptr, 0, 2,
             "paper: how much the grain moves the ink, in [0, 2] (0.5); hatching: the paper "
             "effect on the lines, in [0, 1] (0.5, as the thesis always applies it); halftone: "
             "the same (0, none)");
    b.number("pattern.grain_period", 48, 4, 4096,
             "halftone, hatching: the paper grain's own period in pixels (it moves with the "
             "pattern, at its own fixed scale)");
    b.number("pattern.tone_gamma", 1, 0.1, 10, "tone^gamma before the marks");
    b.file("pattern.shading", nullptr, {"<styles>"},
           "the tone reference: a toon, lambert, phong or xtoon style drawn first, its "
           "luminance the tone (default: this style's toon section)");
    b.choice("pattern.surface", "paper", {"paper", "shading"},
             "under the marks: the paper colour, or the tone reference's colours");
    b.choice("pattern.blend", "normal", {"normal", "multiply"},
             "the ink over the surface in its own colour, or multiplied with it");
    b.group("pattern.backlight", "light from behind the silhouettes");
    b.number("pattern.backlight.power", 3, 0.1, 64, "how close to the silhouette");
    b.number("pattern.backlight.strength", 0.8, 0, 1, "how strong");
    b.group("pattern.lod", "the fractal level of detail: scale thresholds");
    b.number("pattern.lod.s0", 1.3, 1, 2, "where the next level starts to blend in");
    b.number("pattern.lod.s1", 1.7, 1, 2, "where it is full (greater than s0)");
    b.integer("pattern.samples", 300, 3, 100000, "surface samples per object for the tracking");
    b.choice("pattern.tracking", "similarity", {"similarity", "no-scale", "screen"},
             "how the pattern frame follows the samples (screen: fixed, the shower door)");
    b.choice("pattern.weights", "none", {"none", "facing", "projected-area"},
             "the samples' weights in the fit");
    b.file("pattern.texture", nullptr, {}, "a paper grain picture (luminance), tiled");
    b.group("pattern.lines", "mesh lines drawn over the pattern");
    b.add("pattern.lines.kinds", ParamType::Flags, "which lines").choices = {
        "silhouette", "crease", "border", "suggestive", "all"};
    b.specs.back().def = "silhouette";
    b.number("pattern.lines.width", 1.5, 0.1, 64, "their width in pixels");
    b.color("pattern.lines.color", nullptr, "their colour (near black)");

    // Painterly (ch. 3)
    b.group("painterly", "strokes on particles at view-dependent density", "painterly").like =
        "painterly.layers[]";
    b.integer("painterly.aging_frames", 8, 1, 1000, "frames a stroke takes to appear or vanish");
    b.number("painterly.particle_jitter", 0.2, 0, 0.9, "how far particles move off the grid");
    b.list("painterly.layers", 8,
           "1 to 8 layers, painted in order (or one layer's keys in painterly itself)");
    b.number("painterly.layers[].epsilon", 10, 1, 256,
             "the painting scale ε: pixels between strokes");
    b.number("painterly.layers[].k", 1, 0.1, 8, "the density's growth with depth");
    b.file("painterly.layers[].shading", "lambert", {"<styles>"},
           "the style that colours the strokes (toon, lambert, phong or xtoon)");
    b.number("painterly.layers[].length", 30, 1, 4096, "stroke length, pixels");
    b.number("painterly.layers[].thickness", 1, 0.05, 1, "stroke width, in ε");
    b.choice("painterly.layers[].thickness_from", "global",
             {"global", "slant", "curvature", "curvature_magnitude"},
             "what thins the strokes: slant |n·v|, Gaussian curvature, or its magnitude");
    b.number("painterly.layers[].thickness_weight", 1, 0, 1, "how much");
    b.choice("painterly.layers[].orientation", "global", {"global", "silhouette", "curvature"},
             "what the strokes follow");
    b.number("painterly.layers[].angle", 45, -360, 360, "global orientation, degrees");
    b.number("painterly.layers[].rotation", 0, -360, 360, "added to the orientation, degrees");
    b.number("painterly.layers[].bending", 0, -360, 360, "curve along the stroke, degrees");
    b.number("painterly.layers[].wiggle", 0, 0, 2,
             "a sideways wave along the stroke, its amplitude in thicknesses");
    b.number("painterly.layers[].wiggle_waves", 1.5, 0.25, 8, "waves over the stroke's length");
    b.number("painterly.layers[].color_threshold", 15, 0, 400,
             "ΔE at which a stroke stops (false: never)")
        .or_false = true;
    b.number("painterly.layers[].depth_threshold", 0.08, 0, 100,
             "depth jump at which a stroke stops (false: never)")
        .or_false = true;
    b.number("painterly.layers[].visibility", 0.03, 0, 100,
             "depth tolerance of the visibility test (false: none)")
        .or_false = true;
    b.group("painterly.layers[].jitter", "per-stroke randomness");
    b.number("painterly.layers[].jitter.color", 4, 0, 100, "ΔE");
    b.number("painterly.layers[].jitter.size", 0.15, 0, 0.9,
             "length and thickness together, relative");
    b.number("painterly.layers[].jitter.angle", 8, 0, 180, "orientation, degrees");
    b.number("painterly.layers[].jitter.length", 0, 0, 0.9, "length alone, relative");
    b.number("painterly.layers[].jitter.thickness", 0, 0, 0.9, "thickness alone, relative");
    b.number("painterly.layers[].jitter.bending", 0, 0, 360, "the turn along the stroke, degrees");
    b.number("painterly.layers[].jitter.wiggle", 0, 0, 2, "the wiggle's amplitude, thicknesses");
    b.file("painterly.layers[].brush", "round", {"square", "round", "pencil", "paint", "wash"},
           "the brush: a built-in or a .png picture (its alpha, or its darkness)");
    b.number("painterly.layers[].end_fade", 1, 0, 1, "how the stroke fades at its ends");
    b.number("painterly.layers[].opacity", 1, 0, 1, "the layer's opacity");
    return b.specs;
}

}  // namespace

// [SECTION] Lookups
std::string ParamSpec::key() const {
    std::string k = path.substr(path.rfind('.') == std::string::npos ? 0 : path.rfind('.') + 1);
    if (k.size() > 2 && k.compare(k.size() - 2, 2, "[]") == 0) k.resize(k.size() - 2);
    return k;
}

std::string ParamSpec::parent() const {
    const auto dot = path.rfind('.');
    return dot == std::string::npos ? "" : path.substr(0, dot);
}

const std::vector<ParamSpec>& style_schema() {
    static const std::vector<ParamSpec> specs = build();
    return specs;
}

namespace {

const std::map<std::string, const ParamSpec*>& by_path() {
    static const auto index = [] {
        std::map<std::string, const ParamSpec*> m;
        for (const auto& s : style_schema()) {
            m[s.path] = &s;
            if (s.type == ParamType::List) m[s.path + "[]"] = &s;
        }
        return m;
    }();
    return index;
}

bool ends_with_items(const std::string& g) {
    return g.size() >= 2 && g.compare(g.size() - 2, 2, "[]") == 0;
}

// Whose keys the group `g` (a canonical path, "layers[]" for a list's items) takes, if any.
std::optional<std::string> like_of(const std::string& g) {
    if (g.empty()) return std::string("layers[]");  // the root holds one X-Toon layer's keys
    auto it = by_path().find(g);
    if (it == by_path().end() || it->second->like.empty()) return std::nullopt;
    const ParamSpec& s = *it->second;
    if (s.type == ParamType::List && !ends_with_items(g)) return std::nullopt;  // the list itself
    return s.like;
}

std::string join_path(const std::string& group, const std::string& key) {
    return group.empty() ? key : group + "." + key;
}

}  // namespace

std::string schema_path_of(const std::string& json_path) {
    std::string out;
    for (std::size_t i = 0; i < json_path.size(); ++i) {
        if (json_path[i] == '[') {
            out += "[]";
            while (i < json_path.size() && json_path[i] != ']') ++i;
        } else {
            out += json_path[i];
        }
    }
    return out;
}

const ParamSpec* find_param(const std::string& path) {
    // Walk down from the root; a key missing from a group is looked up in the group it is like
    // ("layers[].detail.r": layers[] is like the root, so detail, then r).
    std::string group;
    std::size_t from = 0;
    while (from <= path.size()) {
        const std::size_t dot = std::min(path.find('.', from), path.size());
        const std::string key = path.substr(from, dot - from);
        std::string candidate = join_path(group, key);
        for (int guard = 0; !by_path().count(candidate) && guard < 8; ++guard) {
            const auto like = like_of(group);
            if (!like) return nullptr;
            group = *like;
            candidate = join_path(group, key);
        }
        if (!by_path().count(candidate)) return nullptr;
        group = candidate;
        from = dot + 1;
    }
    auto it = by_path().find(group);
    return it == by_path().end() ? nullptr : it->second;
}

std::vector<const ParamSpec*> params_in(const std::string& path) {
    // The group's own spelling in the table ("layers[].detail" is "detail").
    std::string group = path;
    if (!path.empty()) {
        const ParamSpec* g = find_param(path);
        if (!g) return {};
        group = g->path + (g->type == ParamType::List && ends_with_items(path) ? "[]" : "");
    }
    std::vector<const ParamSpec*> out;
    for (const auto& s : style_schema())
        if (s.parent() == group) out.push_back(&s);
    if (const auto like = like_of(group))
        for (const ParamSpec* s : params_in(*like)) {
            const bool shadowed = std::any_of(
                out.begin(), out.end(), [&](const ParamSpec* o) { return o->key() == s->key(); });
            if (!shadowed) out.push_back(s);
        }
    return out;
}

bool param_applies(const ParamSpec& spec, const std::string& renderer) {
    // The nearest renderer list on the way to the root decides.
    const ParamSpec* s = &spec;
    for (int guard = 0; s && guard < 16; ++guard) {
        if (!s->renderers.empty()) {
            const std::string padded = " " + s->renderers + " ";
            return padded.find(" " + renderer + " ") != std::string::npos;
        }
        std::string parent = s->parent();
        if (parent.size() > 2 && parent.compare(parent.size() - 2, 2, "[]") == 0)
            parent.resize(parent.size() - 2);
        if (parent.empty()) return true;
        s = find_param(parent);
    }
    return true;
}

const std::vector<std::string>& renderer_names() {
    static const std::vector<std::string> names = find_param("renderer")->choices;
    return names;
}

const char* to_string(ParamType t) {
    switch (t) {
        case ParamType::Number:
            return "number";
        case ParamType::Integer:
            return "integer";
        case ParamType::Boolean:
            return "boolean";
        case ParamType::Choice:
            return "choice";
        case ParamType::Text:
            return "text";
        case ParamType::Color:
            return "colour";
        case ParamType::Vec2:
            return "[x, y]";
        case ParamType::Vec3:
            return "[x, y, z]";
        case ParamType::File:
            return "file";
        case ParamType::ColorList:
            return "colours";
        case ParamType::NumberList:
            return "numbers";
        case ParamType::NumberOrPair:
            return "number or pair";
        case ParamType::Tones:
            return "tones";
        case ParamType::Flags:
            return "flags";
        case ParamType::Object:
            return "group";
        case ParamType::List:
            return "list";
    }
    return "?";
}

namespace {

std::string join(const std::vector<std::string>& v, const char* sep) {
    std::string out;
    for (const auto& s : v) out += (out.empty() ? "" : sep) + s;
    return out;
}

std::string builtin_words(const std::vector<std::string>& choices) {
    std::vector<std::string> words;
    for (const auto& c : choices)
        words.push_back(c == "<toon textures>" ? "a built-in toon texture"
                        : c == "<styles>"      ? "a built-in style"
                                               : c);
    return join(words, ", ");
}

}  // namespace

std::string describe_range(const ParamSpec& s) {
    switch (s.type) {
        case ParamType::Number:
            return fmt::format("{}{}, {}]{}", s.lo_open ? "(" : "[", s.lo, s.hi,
                               s.or_false ? " or false" : "");
        case ParamType::Integer:
            return s.choices.empty() ? fmt::format("[{}, {}]", s.lo, s.hi) : join(s.choices, ", ");
        case ParamType::Choice:
        case ParamType::Flags:
            return join(s.choices, ", ");
        case ParamType::Tones:
            return join(s.choices, ", ") + " or [lo, hi]";
        case ParamType::NumberOrPair:
            return fmt::format("[{}, {}] or [dark, light]", s.lo, s.hi);
        case ParamType::Vec2:
            return fmt::format("each in [{}, {}]", s.lo, s.hi);
        case ParamType::ColorList:
            return fmt::format("1 to {} colours", s.hi);
        case ParamType::NumberList:
            return fmt::format("increasing, in ({}, {})", s.lo, s.hi);
        case ParamType::File:
            return s.choices.empty() ? "a file" : builtin_words(s.choices) + " or a file";
        case ParamType::List:
            return s.hi > 0 ? fmt::format("at most {}", s.hi) : "";
        case ParamType::Color:
            return "#rrggbb, #rrggbbaa, [r, g, b(, a)], transparent";
        default:
            return "";
    }
}

std::string style_schema_markdown() {
    std::string out =
        "# Style reference\n\n"
        "Every key of a style document, written from the schema in src/depict/scene/"
        "style_schema.cpp by `depict styles --markdown` (the JSON reader, its error messages and "
        "the studio's style panel use the same table). `[]` stands for any element of a list. "
        "[styles.md](styles.md) explains the document; each renderer's page shows the pictures.\n";
    for (const auto& s : style_schema()) {
        const bool top = s.parent().empty();
        const bool heading =
            top && (s.type == ParamType::Object ||
                    (s.type == ParamType::List && s.path != "lights") || s.path == "name");
        if (heading) {
            const std::string title = s.path == "name"     ? "Common keys"
                                      : s.path == "layers" ? "X-Toon layers (`renderer: xtoon`)"
                                                           : "`" + s.path + "`: " + s.doc;
            out += "\n## " + title +
                   "\n\n| key | type | default | range / values | |\n"
                   "|---|---|---|---|---|\n";
            if (s.type == ParamType::Object) continue;
        }
        std::string def = s.def.is_null() ? "—" : "`" + s.def.dump() + "`";
        std::string renderers = s.renderers.empty() ? "" : " (" + s.renderers + ")";
        std::string like = s.like.empty() ? "" : " Keys: those of `" + s.like + "`.";
        out += fmt::format("| `{}` | {} | {} | {} | {}{}{} |\n", s.path, to_string(s.type), def,
                           describe_range(s), s.doc, renderers, like);
    }
    return out;
}

json style_schema_json() {
    json out = json::array();
    for (const auto& s : style_schema()) {
        json j = {{"path", s.path},
                  {"type", to_string(s.type)},
                  {"doc", s.doc},
                  {"default", s.def},
                  {"range", describe_range(s)}};
        if (s.type == ParamType::Number || s.type == ParamType::Integer) {
            j["min"] = s.lo;
            j["max"] = s.hi;
        }
        if (!s.choices.empty()) j["choices"] = s.choices;
        if (!s.like.empty()) j["like"] = s.like;
        if (!s.renderers.empty()) j["renderers"] = s.renderers;
        out.push_back(j);
    }
    return out;
}

}  // namespace depict::scene
