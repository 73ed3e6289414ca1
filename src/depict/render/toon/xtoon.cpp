#include "depict/render/toon/xtoon.h"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "depict/core/error.h"
#include "depict/gl/context.h"
#include "depict/gl/shader_source.h"
#include "depict/image/io.h"
#include "depict/mesh/curvature.h"
#include "depict/render/toon/toon_renderer.h"
#include "depict/render/toon/toon_texture.h"

namespace depict::render {
using nlohmann::json;

// [SECTION] Style
namespace {

// A number > `above` (the schema's upper bound); `def` when absent (0: automatic).
float positive(const scene::StyleReader& r, const char* key, float def, float above) {
    const json* v = r.find(key);
    if (!v) return def;
    const double hi = r.spec(key).hi;
    if (!v->is_number()) r.fail(r.path_of(key), "must be a number, got " + v->dump());
    double x = v->get<double>();
    if (!std::isfinite(x) || !(x > above) || x > hi)
        r.fail(r.path_of(key), fmt::format("must be > {}, got {}", above, v->dump()));
    return static_cast<float>(x);
}

DetailMap read_detail(const scene::StyleReader& r) {
    DetailMap d;
    if (!r.find("map") && r.path().empty()) return d;
    std::string map = r.choice("map");
    r.only_schema_keys();
    d.invert = r.boolean("invert");
    auto no = [&](std::initializer_list<const char*> keys) {
        for (const char* k : keys)
            if (r.has(k)) r.fail(r.path_of(k), "does not apply to the " + map + " map");
    };
    if (map == "depth" || map == "focus") {
        d.kind = map == "depth" ? DetailMapKind::Depth : DetailMapKind::Focus;
        d.zmin = positive(r, "zmin", 0.0f, 0.0f);
        d.r = positive(r, "r", 0.0f, 1.0f);
        no({"s", "max_pixels", "max", "image"});
        if (map == "depth") no({"focus", "focus_pixel", "focus_uv"});
        if (r.has("focus") + r.has("focus_pixel") + r.has("focus_uv") > 1)
            r.fail(r.path_of("focus"), "give one of focus, focus_pixel, focus_uv");
        if (r.has("focus")) d.focus = r.vec3("focus", glm::vec3(0.0f));
        if (r.has("focus_pixel")) {
            const json& a = r.array("focus_pixel");
            if (a.size() != 2 || !a[0].is_number() || !a[1].is_number())
                r.fail(r.path_of("focus_pixel"), "must be [x, y] in pixels");
            d.focus_pixel = glm::vec2(a[0].get<float>(), a[1].get<float>());
        }
        if (r.has("focus_uv")) {
            const json& a = r.array("focus_uv");
            if (a.size() != 2 || !a[0].is_number() || !a[1].is_number() || a[0].get<double>() < 0 ||
                a[0].get<double>() > 1 || a[1].get<double>() < 0 || a[1].get<double>() > 1)
                r.fail(r.path_of("focus_uv"), "must be [u, v] in [0, 1] (0, 0 the top left)");
            d.focus_uv = glm::vec2(a[0].get<float>(), a[1].get<float>());
        }
    } else if (map == "silhouette") {
        d.kind = DetailMapKind::Silhouette;
        d.r = static_cast<float>(r.number("r", 1.0));
        no({"zmin", "focus", "focus_pixel", "focus_uv", "s", "max_pixels", "max", "image"});
    } else if (map == "highlight") {
        d.kind = DetailMapKind::Highlight;
        d.s = static_cast<float>(r.number("s"));
        no({"zmin", "r", "focus", "focus_pixel", "focus_uv", "max_pixels", "max", "image"});
    } else if (map == "motion") {
        d.kind = DetailMapKind::Motion;
        d.max = positive(r, "max_pixels", r.spec("max_pixels").def.get<float>(), 0.0f);
        no({"zmin", "r", "focus", "focus_pixel", "focus_uv", "s", "max", "image"});
    } else if (map == "curvature" || map == "vertex") {
        d.kind = map == "curvature" ? DetailMapKind::Curvature : DetailMapKind::Vertex;
        d.max = r.has("max") ? positive(r, "max", 0.0f, 0.0f) : 0.0f;
        no({"zmin", "r", "focus", "focus_pixel", "focus_uv", "s", "max_pixels", "image"});
    } else if (map == "image") {
        d.kind = DetailMapKind::Image;
        if (!r.has("image")) r.fail(r.path_of("image"), "the image map needs an image file");
        try {
            d.image = image::read_image(r.resolve(r.string("image", "")));
        } catch (const InputError& e) {
            r.fail(r.path_of("image"), e.what());
        }
        no({"zmin", "r", "focus", "focus_pixel", "focus_uv", "s", "max_pixels", "max"});
    }
    return d;
}

XToonLayer read_layer(const scene::StyleReader& r) {
    XToonLayer layer;
    if (const json* t = r.find("texture")) {
        if (t->is_object()) {
            layer.texture = build_toon_texture(r.child("texture"));
        } else if (t->is_string()) {
            try {
                layer.texture = load_toon_texture(t->get<std::string>(), r);
            } catch (const InputError& e) {
                r.fail(r.path_of("texture"), e.what());
            }
        } else {
            r.fail(r.path_of("texture"),
                   "must be a file, a built-in name or a texture spec object");
        }
    } else {
        layer.texture = load_toon_texture(r.spec("texture").def.get<std::string>(), r);
    }
    if (r.has("detail")) layer.detail = read_detail(r.child("detail"));
    scene::StyleReader shape = r.child("shape");
    shape.only_schema_keys();
    layer.abstraction = mesh::parse_abstraction(shape.choice("abstraction"));
    layer.shape_weight = static_cast<float>(
        shape.number("weight", layer.abstraction == mesh::Abstraction::None ? 0.0 : 1.0));
    layer.smooth_iterations = shape.integer("iterations");
    layer.smooth_strength = static_cast<float>(shape.number("strength"));
    if (shape.has("local")) layer.local = read_detail(shape.child("local"));
    std::string blend = r.choice("blend");
    layer.blend = blend == "multiply" ? BlendMode::Multiply
                  : blend == "screen" ? BlendMode::Screen
                  : blend == "add"    ? BlendMode::Add
                                      : BlendMode::Normal;
    layer.opacity = static_cast<float>(r.number("opacity"));
    return layer;
}

}  // namespace

bool XToonStyle::needs_motion() const {
    for (const auto& l : layers)
        if (l.detail.kind == DetailMapKind::Motion || l.local.kind == DetailMapKind::Motion)
            return true;
    return false;
}

XToonStyle xtoon_from_style(const scene::Style& style) {
    XToonStyle xs;
    scene::StyleReader root = style.reader();
    if (root.has("layers")) {
        for (const char* k : {"texture", "detail", "shape", "blend", "opacity"})
            if (root.has(k)) root.fail(k, "with \"layers\", put it inside a layer");
        const json& layers = root.array("layers");
        if (layers.empty() || layers.size() > 4) root.fail("layers", "needs 1 to 4 layers");
        for (std::size_t i = 0; i < layers.size(); ++i) {
            const scene::StyleReader lr = root.element("layers", i);
            lr.only_schema_keys();
            xs.layers.push_back(read_layer(lr));
        }
    } else {
        xs.layers.push_back(read_layer(root));
    }
    return xs;
}

float detail_value(const DetailMap& d, const glm::vec3& p, const glm::vec3& n, const glm::vec3& l,
                   float attribute, float motion, float zc) {
    float D = 1.0f;
    switch (d.kind) {
        case DetailMapKind::None:
            break;
        case DetailMapKind::Depth:
            D = 1.0f - std::log(std::max(-p.z, 1e-6f) / d.zmin) / std::log(d.r);
            break;
        case DetailMapKind::Focus: {
            float z = glm::length(p);
            if (z < zc) {
                float zmin_m = zc - d.zmin, zmax_m = zc - d.r * d.zmin;
                D = zmax_m > 0 ? 1.0f - std::log(z / zmin_m) / std::log(zmax_m / zmin_m)
                               : 1.0f - (zmin_m - z) / std::max(zmin_m, 1e-6f);
            } else {
                float zmin_p = zc + d.zmin, zmax_p = zc + d.r * d.zmin;
                D = std::log(z / zmax_p) / std::log(zmin_p / zmax_p);
            }
            break;
        }
        case DetailMapKind::Silhouette:
            D = std::pow(std::abs(glm::dot(n, glm::normalize(-p))), d.r);
            break;
        case DetailMapKind::Highlight: {
            glm::vec3 r = glm::reflect(-l, n);
            D = std::pow(std::max(glm::dot(glm::normalize(-p), r), 0.0f), d.s);
            break;
        }
        case DetailMapKind::Motion:
            D = 1.0f - motion / d.max;
            break;
        case DetailMapKind::Curvature:
        case DetailMapKind::Vertex:
            D = attribute / (d.max > 0 ? d.max : 1.0f);
            break;
        case DetailMapKind::Image:
            break;
    }
    D = std::clamp(D, 0.0f, 1.0f);
    return d.invert ? 1.0f - D : D;
}

// [SECTION] Picking
glm::vec3 pick_surface(const mesh::TriangleMesh& m, const scene::Camera& cam, int width, int height,
                       glm::vec2 pixel) {
    if (!(pixel.x >= 0 && pixel.y >= 0 && pixel.x < width && pixel.y < height))
        throw InputError(fmt::format("focus_pixel ({}, {}) is outside the {}x{} image", pixel.x,
                                     pixel.y, width, height));
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    glm::mat4 inv = glm::inverse(cam.projection(aspect) * cam.view());
    glm::vec2 ndc((pixel.x + 0.5f) / width * 2 - 1, 1 - (pixel.y + 0.5f) / height * 2);
    glm::vec4 a = inv * glm::vec4(ndc, -1, 1), b = inv * glm::vec4(ndc, 1, 1);
    glm::vec3 o = glm::vec3(a) / a.w, dir = glm::normalize(glm::vec3(b) / b.w - o);
    float best = INFINITY;
    for (const auto& t : m.triangles) {  // Möller & Trumbore 1997
        glm::vec3 p0 = m.positions[t[0]], e1 = m.positions[t[1]] - p0, e2 = m.positions[t[2]] - p0;
        glm::vec3 pv = glm::cross(dir, e2);
        float det = glm::dot(e1, pv);
        if (std::abs(det) < 1e-12f) continue;
        glm::vec3 tv = o - p0;
        float u = glm::dot(tv, pv) / det;
        if (u < 0 || u > 1) continue;
        glm::vec3 qv = glm::cross(tv, e1);
        float v = glm::dot(dir, qv) / det;
        if (v < 0 || u + v > 1) continue;
        float s = glm::dot(e2, qv) / det;
        if (s > 0 && s < best) best = s;
    }
    if (!std::isfinite(best))
        throw InputError(
            fmt::format("focus_pixel ({}, {}) does not see the model", pixel.x, pixel.y));
    return o + best * dir;
}

// [SECTION] Renderer
namespace {
int map_code(DetailMapKind k) {
    switch (k) {
        case DetailMapKind::None:
            return 0;
        case DetailMapKind::Depth:
            return 1;
        case DetailMapKind::Focus:
            return 2;
        case DetailMapKind::Silhouette:
            return 3;
        case DetailMapKind::Highlight:
            return 4;
        case DetailMapKind::Motion:
            return 5;
        case DetailMapKind::Curvature:
        case DetailMapKind::Vertex:
            return 6;
        case DetailMapKind::Image:
            return 7;
    }
    return 0;
}
bool shaped(const XToonLayer& l) {
    return l.shape_weight > 0.0f && l.abstraction != mesh::Abstraction::None;
}
// A whole exponent 1-4 of the silhouette or highlight map, compiled as multiplications; 0 else.
int exponent_code(const DetailMap& d) {
    float e = d.kind == DetailMapKind::Silhouette  ? d.r
              : d.kind == DetailMapKind::Highlight ? d.s
                                                   : 0.0f;
    return e >= 1.0f && e <= 4.0f && e == std::floor(e) ? static_cast<int>(e) : 0;
}
}  // namespace

// A map's parameters with the automatic ones resolved for this frame.
struct ResolvedDetail {
    DetailMap d;
    float zc = 0.0f;      // focus: distance of the focus point to the eye
    glm::vec4 k{0.0f};    // the formulas' constants (detail.glsl Detail::k)
    int linear_near = 0;  // focus: the near side falls off linearly to the eye
    float scale = 1.0f;   // motion, attribute: 1 / the value at which D reaches its end
};

namespace {
// [SECTION] Folding a detail map into its texture
// Depth, focus, and silhouette or highlight with a fractional exponent are functions of one
// cheap quantity per fragment, the proxy x (depth along the focal axis, distance to the eye or
// its square, |n·v|, v·r; detail_proxy in detail.glsl). Their layer's texture is resampled
// along x on the CPU: row j holds the texture at D(x_j) for x_j evenly spaced over [lo, hi],
// where D varies, and the fragment looks the texture up at a row linear in x. No logarithm or
// power per fragment (on llvmpipe a log2 alone costs about 9 % of a toon frame); the texture's
// clamp at its edges is the map's clamp.

struct FoldPlan {
    int proxy = 1;               // detail_proxy's `fold`: focus 1 squared distance, 2 distance
    float lo = 0.0f, hi = 1.0f;  // proxy range sampled; outside it the end rows hold
    std::vector<float> D;        // D at the rows' proxies x_j = lo + (hi − lo) j / (rows − 1)
    // Texture row coordinate (texel centres at (j + ½) / rows) as a · x + b.
    glm::vec2 lookup() const {
        const float n = static_cast<float>(D.size()), span = (n - 1.0f) / (hi - lo);
        return {span / n, (0.5f - lo * span) / n};
    }
};

// D as a function of the proxy: the reference formulas (detail_value) at a view-space point,
// normal and light chosen so the proxy is x.
float detail_of_proxy(const ResolvedDetail& r, int proxy, float x) {
    const glm::vec3 v(0, 0, 1);
    switch (r.d.kind) {
        case DetailMapKind::Depth:
            return detail_value(r.d, -x * v, v, v);
        case DetailMapKind::Focus:
            return detail_value(r.d, -(proxy == 1 ? std::sqrt(std::max(x, 0.0f)) : x) * v, v, v, 0,
                                0, r.zc);
        case DetailMapKind::Silhouette: {  // n·v = x
            const float c = std::clamp(x, 0.0f, 1.0f), s = std::sqrt(1.0f - c * c);
            return detail_value(r.d, -v, {0, s, c}, v);
        }
        case DetailMapKind::Highlight: {  // n = v, the light reflected to (0, s, c): v·r = x
            const float c = std::clamp(x, 0.0f, 1.0f), s = std::sqrt(1.0f - c * c);
            return detail_value(r.d, -v, v, {0, -s, c});
        }
        default:
            return 1.0f;
    }
}

// The rows a map needs, or none when it cannot be folded (it stays a formula per fragment):
// the fewest rows (a power of two, 64 to 2048, and 2^20 texels in all) for which linear
// interpolation between rows stays within a quarter of a texture row (1e-3 to 4e-3 in D) of the
// formula at every row's midpoint, and no row steps D by more than one row of the texture
// (texture_rows of them), so a stepped texture keeps its steps sharp.
std::optional<FoldPlan> fold_plan(const ResolvedDetail& r, int texture_rows, int texture_columns,
                                  int proxy = 1) {
    FoldPlan plan;
    plan.proxy = proxy;
    const DetailMap& d = r.d;
    switch (d.kind) {
        case DetailMapKind::Depth:
            plan.lo = d.zmin, plan.hi = d.r * d.zmin;
            break;
        case DetailMapKind::Focus: {
            // The squared distance first (no square root per fragment); where that needs too
            // many rows (D ∝ z near the eye is steep in z²), the distance.
            const float lo = r.linear_near ? 0.0f : r.zc - d.r * d.zmin, hi = r.zc + d.r * d.zmin;
            plan.lo = proxy == 1 ? lo * lo : lo;
            plan.hi = proxy == 1 ? hi * hi : hi;
            break;
        }
        case DetailMapKind::Silhouette:
        case DetailMapKind::Highlight: {
            const float e = d.kind == DetailMapKind::Silhouette ? d.r : d.s;
            if (exponent_code(d) != 0 || e <= 0.0f) return std::nullopt;  // multiplications
            // Below x = 4096^(−1/e), x^e < 1/4096: the end row's value.
            plan.lo = e > 1.0f ? std::pow(4096.0f, -1.0f / e) : 0.0f;
            plan.hi = 1.0f;
            break;
        }
        default:
            return std::nullopt;
    }
    const auto retry = [&]() -> std::optional<FoldPlan> {
        if (d.kind == DetailMapKind::Focus && proxy == 1)
            return fold_plan(r, texture_rows, texture_columns, 2);
        return std::nullopt;
    };
    if (!(plan.hi > plan.lo) || !std::isfinite(plan.hi)) return retry();
    // One row of the texture in D (at most 1/256: finer textures are smooth), and a quarter of
    // it as the interpolation tolerance.
    const float step_limit =
        texture_rows > 1 ? std::max(1.0f / static_cast<float>(texture_rows - 1), 1.0f / 256.0f)
                         : 1.0f;
    const float tolerance = std::clamp(0.25f * step_limit, 1e-3f, 4e-3f);
    // At most 2048 rows, and 2^20 texels (16 MB) for a wide texture.
    const int max_rows = std::min(2048, (1 << 20) / std::max(texture_columns, 1));
    for (int rows = 64; rows <= max_rows; rows *= 2) {
        const float dx = (plan.hi - plan.lo) / static_cast<float>(rows - 1);
        plan.D.resize(static_cast<std::size_t>(rows));
        for (int j = 0; j < rows; ++j)
            plan.D[static_cast<std::size_t>(j)] =
                detail_of_proxy(r, proxy, plan.lo + dx * static_cast<float>(j));
        bool fine = true;
        for (int j = 0; j + 1 < rows && fine; ++j) {
            const float a = plan.D[static_cast<std::size_t>(j)],
                        b = plan.D[static_cast<std::size_t>(j + 1)];
            const float mid =
                detail_of_proxy(r, proxy, plan.lo + dx * (static_cast<float>(j) + 0.5f));
            fine = std::abs(mid - 0.5f * (a + b)) <= tolerance && std::abs(b - a) <= step_limit;
        }
        if (fine) return plan;
    }
    return retry();
}

// The texture resampled along the proxy: row j holds the original bilinearly sampled at
// v = 1 − D_j (texel centres at (i + ½)/height, clamped at its ends).
image::Image folded_texture(const image::Image& tex, const FoldPlan& plan) {
    const int rows = static_cast<int>(plan.D.size());
    image::Image out(tex.width(), rows);
    for (int j = 0; j < rows; ++j) {
        const float D = plan.D[static_cast<std::size_t>(j)];
        const float y = std::clamp((1.0f - D) * static_cast<float>(tex.height()) - 0.5f, 0.0f,
                                   static_cast<float>(tex.height() - 1));
        const int y0 = static_cast<int>(std::floor(y)), y1 = std::min(y0 + 1, tex.height() - 1);
        const float f = y - static_cast<float>(y0);
        for (int i = 0; i < tex.width(); ++i)
            out.at(i, j) = (1.0f - f) * tex.at(i, y0) + f * tex.at(i, y1);
    }
    return out;
}

// Motion and attribute maps are linear in their value, so the original texture's row is too
// (detail_proxy's `fold` 3); the texture's clamp is the map's.
std::optional<glm::vec2> linear_row(const ResolvedDetail& r) {
    switch (r.d.kind) {
        case DetailMapKind::Motion:  // D = 1 − m·scale, the row 1 − D = m·scale
            return r.d.invert ? glm::vec2(-r.scale, 1.0f) : glm::vec2(r.scale, 0.0f);
        case DetailMapKind::Curvature:
        case DetailMapKind::Vertex:  // D = a·scale, the row 1 − a·scale
            return r.d.invert ? glm::vec2(r.scale, 0.0f) : glm::vec2(-r.scale, 1.0f);
        default:
            return std::nullopt;
    }
}
}  // namespace

XToonRenderer::XToonRenderer() {
    image::Image white(1, 1, glm::vec4(1.0f));
    blank_ = std::make_unique<gl::Texture2D>(white);
}

gl::Program& XToonRenderer::program_for(const XToonStyle& xs, const std::vector<int>& folds,
                                        scene::ColorSource color) {
    bool attribute = false, motion = false, image = false;
    std::string d = fmt::format("#define XT_LAYERS {}\n#define MATERIAL_COLOR {}\n",
                                xs.layers.size(), static_cast<int>(color));
    for (std::size_t i = 0; i < 4; ++i) {
        const XToonLayer* l = i < xs.layers.size() ? &xs.layers[i] : nullptr;
        int map = l ? map_code(l->detail.kind) : 0,
            local = l && shaped(*l) ? map_code(l->local.kind) : 0;
        for (int c : {map, local}) {
            attribute = attribute || c == 6;
            motion = motion || c == 5;
            image = image || c == 7;
        }
        // Shape: 1 blended per fragment (by a local weight), 2 per vertex (the global weight).
        const int shape = !l || !shaped(*l) ? 0 : l->local.kind == DetailMapKind::None ? 2 : 1;
        d += fmt::format(
            "#define XT_MAP{0} {1}\n#define XT_LOCAL{0} {2}\n#define XT_SHAPE{0} {3}\n#define "
            "XT_BLEND{0} {4}\n#define XT_EXP{0} {5}\n#define XT_LEXP{0} {6}\n#define XT_FOLD{0} "
            "{7}\n",
            i, map, local, shape, l ? static_cast<int>(l->blend) : 0,
            l ? exponent_code(l->detail) : 0, l ? exponent_code(l->local) : 0, l ? folds[i] : 0);
    }
    d += fmt::format(
        "#define XT_NEEDS_ATTRIBUTE {}\n#define XT_NEEDS_MOTION {}\n#define XT_NEEDS_IMAGE {}\n"
        "#define XT_PASSES {}\n",
        attribute ? 1 : 0, motion ? 1 : 0, image ? 1 : 0, passes_ ? 1 : 0);
    auto it = programs_.find(d);
    if (it == programs_.end())
        it = programs_
                 .emplace(
                     d, gl::Program({"xtoon.vert", "xtoon.frag"}, gl::embedded_shader_sources(), d))
                 .first;
    return it->second;
}

void XToonRenderer::set_style(const XToonStyle& xs) {
    if (xs.layers.empty() || xs.layers.size() > 4) throw InputError("X-Toon needs 1 to 4 layers");
    // Uploaded once here, not per frame: replacing a texture the previous frame still reads
    // makes the driver wait for it. Folded textures are made in draw, when the frame's
    // parameters are known, and remade only when the fold changes.
    textures_.clear();
    images_.clear();
    folds_.clear();
    folds_.resize(xs.layers.size());
    for (const auto& l : xs.layers) {
        textures_.push_back(std::make_unique<gl::Texture2D>(l.texture));
        const DetailMap* im = l.detail.kind == DetailMapKind::Image  ? &l.detail
                              : l.local.kind == DetailMapKind::Image ? &l.local
                                                                     : nullptr;
        images_.push_back(im ? std::make_unique<gl::Texture2D>(im->image) : nullptr);
    }
    // The composite is opaque when the first layer is: a normal layer over an opaque one keeps
    // coverage 1, and the other modes keep the coverage under them.
    style_peak_ = 0.0f;
    for (const auto& l : xs.layers) style_peak_ = std::max(style_peak_, luminance_peak(l.texture));
    opaque_ = xs.layers[0].opacity >= 1.0f;
    for (const auto& px : xs.layers[0].texture.pixels()) opaque_ = opaque_ && px.a >= 1.0f;
}

void XToonRenderer::set_vertices(const std::vector<glm::vec3>& positions,
                                 const std::vector<glm::vec3>& normals) {
    if (!gpu_) throw InternalError("XToonRenderer::set_vertices before set_mesh");
    mesh_copy_.positions = positions;
    mesh_copy_.normals = normals;
    gpu_->update_vertices(positions, normals);
}

void XToonRenderer::set_mesh(const mesh::TriangleMesh& m, const XToonStyle& xs) {
    set_style(xs);
    mesh_copy_ = m;  // kept for picking the focus under a pixel
    center_ = m.bounds().center();
    radius_ = m.bounding_radius();
    gpu_ = std::make_unique<gl::MeshBuffer>(mesh_copy_);
    for (std::size_t i = 0; i < xs.layers.size(); ++i) {
        const auto& l = xs.layers[i];
        if (l.shape_weight > 0.0f && l.abstraction != mesh::Abstraction::None)
            gpu_->set_attribute(
                static_cast<unsigned>(3 + i),
                mesh::abstract_normals(m, l.abstraction, l.smooth_iterations, l.smooth_strength));
    }
    bool curvature = false, vertex = false;
    for (const auto& l : xs.layers)
        for (const DetailMap* d : {&l.detail, &l.local}) {
            curvature = curvature || d->kind == DetailMapKind::Curvature;
            vertex = vertex || d->kind == DetailMapKind::Vertex;
        }
    if (curvature && vertex)
        throw InputError("X-Toon: curvature and vertex maps cannot be mixed in one style");
    if (vertex && m.attribute.size() != m.positions.size())
        throw InputError("the vertex detail map needs a mesh with vertex colours");
    if (curvature || vertex) {
        std::vector<float> a = curvature ? mesh::curvature_magnitude(m) : m.attribute;
        // Automatic scale: the 90th percentile, so a few sharp spots do not flatten the rest.
        std::vector<float> sorted = a;
        std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() * 9 / 10),
                         sorted.end());
        attribute_max_ = std::max(sorted[sorted.size() * 9 / 10], 1e-6f);
        gpu_->set_attribute(7, a);
    }
}

image::Image XToonRenderer::render(const scene::Camera& cam, const scene::Style& style,
                                   const XToonStyle& xs, int width, int height,
                                   const glm::mat4* prev) {
    draw(cam, style, xs, width, height, prev);
    return frame_.resolved().read(0);
}

ResolvedDetail XToonRenderer::resolve(const DetailMap& d, const scene::Camera& cam, int width,
                                      int height) const {
    // Automatic parameters come from the framed model: its bounding sphere seen by the camera.
    ResolvedDetail out;
    out.d = d;
    const float radius = radius_;
    // Orthographic views measure depth and the focus along the view axis (detail.glsl).
    const float dist = cam.orthographic ? cam.depth(center_) : glm::length(center_ - cam.eye);
    float& zmin = out.d.zmin;
    float& r = out.d.r;
    switch (d.kind) {
        case DetailMapKind::Depth:
            if (zmin <= 0) zmin = std::max(dist - radius, 1e-3f * radius);
            if (r <= 1) r = std::max((dist + radius) / zmin, 1.001f);
            // D = 1 − log(z / zmin) / log(r) = k.x + k.y log2(z)
            out.k = glm::vec4(1.0f + std::log2(zmin) / std::log2(r), -1.0f / std::log2(r), 0, 0);
            break;
        case DetailMapKind::Focus: {
            glm::vec3 f =
                d.focus         ? *d.focus
                : d.focus_pixel ? pick_surface(mesh_copy_, cam, width, height, *d.focus_pixel)
                : d.focus_uv    ? pick_surface(mesh_copy_, cam, width, height,
                                               glm::min(*d.focus_uv * glm::vec2(width, height),
                                                        glm::vec2(width - 1, height - 1)))
                                : center_;
            out.zc = cam.orthographic ? cam.depth(f) : glm::length(f - cam.eye);
            if (zmin <= 0) zmin = 0.1f * radius;
            if (r <= 1) r = 6.0f;
            const float zmin_m = out.zc - zmin, zmax_m = out.zc - r * zmin;
            const float zmin_p = out.zc + zmin, zmax_p = out.zc + r * zmin;
            if (zmax_m > 0 && zmin_m > 0) {
                // near: 1 − log(z / zmin−) / log(zmax− / zmin−)
                float den = std::log2(zmax_m / zmin_m);
                out.k.x = 1.0f + std::log2(zmin_m) / den;
                out.k.y = -1.0f / den;
            } else {
                out.linear_near = 1;  // D = z / zmin−, 0 at the eye, 1 at zmin−
                out.k.x = 1.0f / std::max(zmin_m, 1e-6f);
            }
            // far: log(z / zmax+) / log(zmin+ / zmax+)
            float den = std::log2(zmin_p / zmax_p);
            out.k.z = -std::log2(zmax_p) / den;
            out.k.w = 1.0f / den;
            break;
        }
        case DetailMapKind::Motion:
            out.scale = 1.0f / d.max;
            break;
        case DetailMapKind::Curvature:
        case DetailMapKind::Vertex:
            out.d.max = d.max > 0 ? d.max : attribute_max_;
            out.scale = 1.0f / out.d.max;
            break;
        default:
            break;
    }
    return out;
}

const XToonRenderer::Fold& XToonRenderer::fold_for(std::size_t i, const XToonLayer& l,
                                                   const ResolvedDetail& r) {
    const std::array<float, 8> key = {static_cast<float>(r.d.kind),
                                      r.d.zmin,
                                      r.d.r,
                                      r.d.s,
                                      r.zc,
                                      r.d.invert ? 1.0f : 0.0f,
                                      static_cast<float>(r.linear_near),
                                      static_cast<float>(l.texture.height())};
    Fold& f = folds_[i];
    if (f.key == key) return f;  // a fresh Fold's zero key is no map's that folds
    const std::optional<FoldPlan> plan = fold_plan(r, l.texture.height(), l.texture.width());
    f.key = key;
    f.proxy = plan ? plan->proxy : 0;
    if (!plan) return f;
    f.lookup = plan->lookup();
    if (!f.texture || f.rows != plan->D) {
        // A new texture, not one rewritten under the previous frame still reading it.
        f.texture = std::make_unique<gl::Texture2D>(folded_texture(l.texture, *plan));
        f.rows = plan->D;
    }
    return f;
}

void XToonRenderer::draw(const scene::Camera& cam, const scene::Style& style, const XToonStyle& xs,
                         int width, int height, const glm::mat4* prev) {
    if (!gpu_) throw InternalError("XToonRenderer::draw before set_mesh");
    if (textures_.size() != xs.layers.size())
        throw InternalError("XToonRenderer: call set_style after changing the layers");
    // This frame's parameters, and which maps fold into their texture: planned again only
    // when the parameters change, the texture remade only when its rows do.
    std::vector<ResolvedDetail> details, locals;
    std::vector<int> folds;          // detail_proxy's `fold` per layer, 0: the formula
    std::vector<glm::vec2> lookups;  // the texture row as lookup.x · proxy + lookup.y
    for (std::size_t i = 0; i < xs.layers.size(); ++i) {
        const XToonLayer& l = xs.layers[i];
        details.push_back(resolve(l.detail, cam, width, height));
        locals.push_back(resolve(l.local, cam, width, height));
        const ResolvedDetail& r = details.back();
        if (const Fold& f = fold_for(i, l, r); f.proxy != 0) {
            folds.push_back(f.proxy);
            lookups.push_back(f.lookup);
        } else if (const std::optional<glm::vec2> row = linear_row(r)) {
            folds.push_back(3);
            lookups.push_back(*row);
        } else {
            folds.push_back(0);
            lookups.emplace_back(0.0f);
        }
    }

    frame_.begin(width, height, style.samples, style.background);
    // Textures with alpha (fuzzy fading, aerial perspective) show the background through; when
    // the composite is opaque (set_style) blending, costly on software rasterisers, stays off.
    if (!opaque_) {
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    }

    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    gl::Program& program = program_for(xs, folds, style.color);
    program.use();
    if (style.color != scene::ColorSource::Style) bind_materials(program, *gpu_, style_peak_);
    set_view_and_lights(program, cam, style, aspect);
    poses_.bind(program);
    program.set("u_prev_view_projection", prev ? *prev : cam.projection(aspect) * cam.view());
    program.set("u_viewport", glm::vec2(width, height));

    auto set_detail = [&](const std::string& name, const ResolvedDetail& r) {
        program.set((name + ".k").c_str(), r.k);
        program.set((name + ".zc").c_str(), r.zc);
        program.set((name + ".linear_near").c_str(), r.linear_near);
        program.set((name + ".r").c_str(), r.d.r);
        program.set((name + ".s").c_str(), r.d.s);
        program.set((name + ".scale").c_str(), r.scale);
        program.set((name + ".invert").c_str(), r.d.invert ? 1 : 0);
    };
    for (std::size_t i = 0; i < xs.layers.size(); ++i) {
        const XToonLayer& l = xs.layers[i];
        const std::string p = "u_layers[" + std::to_string(i) + "]";
        set_detail(p + ".detail", details[i]);
        set_detail(p + ".local", locals[i]);
        const float weight = shaped(l) ? l.shape_weight : 0.0f;
        program.set((p + ".shape_weight").c_str(), weight);
        program.set(("u_shape_weight[" + std::to_string(i) + "]").c_str(), weight);
        program.set((p + ".opacity").c_str(), l.opacity);
        program.set((p + ".fold").c_str(), lookups[i]);
        (folds_[i].proxy != 0 ? *folds_[i].texture : *textures_[i]).bind(static_cast<unsigned>(i));
        program.set(("u_texture[" + std::to_string(i) + "]").c_str(), static_cast<int>(i));
        (images_[i] ? *images_[i] : *blank_).bind(static_cast<unsigned>(4 + i));
        program.set(("u_image[" + std::to_string(i) + "]").c_str(), static_cast<int>(4 + i));
    }
    for (std::size_t i = xs.layers.size(); i < 4; ++i) {
        blank_->bind(static_cast<unsigned>(i));
        blank_->bind(static_cast<unsigned>(4 + i));
        program.set(("u_texture[" + std::to_string(i) + "]").c_str(), static_cast<int>(i));
        program.set(("u_image[" + std::to_string(i) + "]").c_str(), static_cast<int>(4 + i));
    }
    gpu_->draw();
    glDisable(GL_BLEND);
    gl::check_error("drawing with the X-Toon shader");
    frame_.end();
}

}  // namespace depict::render
