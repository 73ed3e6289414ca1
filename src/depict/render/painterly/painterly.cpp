#include "depict/render/painterly/painterly.h"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "depict/core/check.h"
#include "depict/core/error.h"
#include "depict/core/rng.h"
#include "depict/gl/context.h"
#include "depict/gl/shader_source.h"
#include "depict/image/draw.h"
#include "depict/image/io.h"
#include "depict/mesh/curvature.h"
#include "depict/render/toon/toon_renderer.h"
#include "depict/render/toon/xtoon.h"
#include "depict/scene/style_schema.h"

namespace depict::render {
namespace {

constexpr int kSegments = 8;                   //!< quads along a stroke
constexpr int kWiggleSegments = 32;            //!< along a wiggling one
constexpr std::size_t kVec4PerInput = 4;       //!< StrokeIn: four vec4
constexpr std::size_t kFloatsPerStroke = 16;   // StrokeOut: four vec4
constexpr std::size_t kMaxAnchors = 4u << 20;  // per layer, object and frame

//! A threshold: a number in the schema's range, or false for none (−1).
float threshold(const scene::StyleReader& r, const char* key) {
    const nlohmann::json* v = r.find(key);
    if (v && v->is_boolean()) {
        if (v->get<bool>()) r.fail(r.path_of(key), "must be a number or false");
        return -1.0f;
    }
    return static_cast<float>(r.number(key));
}

PainterlyLayer parse_layer(const scene::StyleReader& r) {
    PainterlyLayer l;
    l.epsilon = static_cast<float>(r.number("epsilon"));
    l.k = static_cast<float>(r.number("k"));
    l.shading = r.string("shading", r.spec("shading").def.get<std::string>());
    l.shading_style = shading_style_at(r, "shading");
    l.length = static_cast<float>(r.number("length"));
    l.thickness = static_cast<float>(r.number("thickness"));
    const std::string tf = r.choice("thickness_from");
    l.thickness_from = tf == "slant"                 ? StrokeThickness::Slant
                       : tf == "curvature"           ? StrokeThickness::Curvature
                       : tf == "curvature_magnitude" ? StrokeThickness::CurvatureMagnitude
                                                     : StrokeThickness::Global;
    l.thickness_weight = static_cast<float>(r.number("thickness_weight"));
    const std::string o = r.choice("orientation");
    l.orientation = o == "silhouette"  ? StrokeOrientation::Silhouette
                    : o == "curvature" ? StrokeOrientation::Curvature
                                       : StrokeOrientation::Global;
    l.angle_deg = static_cast<float>(r.number("angle"));
    l.rotation_deg = static_cast<float>(r.number("rotation"));
    l.bending_deg = static_cast<float>(r.number("bending"));
    l.wiggle = static_cast<float>(r.number("wiggle"));
    l.wiggle_waves = static_cast<float>(r.number("wiggle_waves"));
    l.color_threshold = threshold(r, "color_threshold");
    l.depth_threshold = threshold(r, "depth_threshold");
    l.visibility = threshold(r, "visibility");
    const scene::StyleReader j = r.child("jitter");
    j.only_schema_keys();
    l.jitter_color = static_cast<float>(j.number("color"));
    l.jitter_size = static_cast<float>(j.number("size"));
    l.jitter_angle_deg = static_cast<float>(j.number("angle"));
    l.jitter_length = static_cast<float>(j.number("length"));
    l.jitter_thickness = static_cast<float>(j.number("thickness"));
    l.jitter_bending_deg = static_cast<float>(j.number("bending"));
    l.jitter_wiggle = static_cast<float>(j.number("wiggle"));
    const std::string b = r.string("brush", r.spec("brush").def.get<std::string>());
    if (b == "square")
        l.brush = Brush::Square;
    else if (b == "round")
        l.brush = Brush::Round;
    else if (b == "pencil")
        l.brush = Brush::Pencil;
    else if (b == "paint")
        l.brush = Brush::Paint;
    else if (b == "wash")
        l.brush = Brush::Wash;
    else {
        const std::string ext = std::filesystem::path(b).extension().string();
        if (ext != ".png" && ext != ".PNG")
            r.fail(r.path_of("brush"),
                   "must be square, round, pencil, paint, wash or a .png picture, got '" + b + "'");
        try {
            l.brush_image = image::read_image(r.resolve(b));
        } catch (const InputError& e) {
            r.fail(r.path_of("brush"), e.what());
        }
        l.brush = Brush::Picture;
        // A picture without transparency gives its darkness as the alpha.
        bool opaque = true;
        for (const auto& p : l.brush_image.pixels()) opaque = opaque && p.a >= 1.0f;
        if (opaque)
            for (auto& p : l.brush_image.pixels())
                p.a = 1.0f - std::clamp(0.2126f * p.r + 0.7152f * p.g + 0.0722f * p.b, 0.0f, 1.0f);
    }
    l.end_fade = static_cast<float>(r.number("end_fade"));
    l.opacity = static_cast<float>(r.number("opacity"));
    return l;
}

}  // namespace

bool is_painterly_renderer(const std::string& shading) { return shading == "painterly"; }

PainterlyStyle painterly_from_style(const scene::Style& style) {
    PainterlyStyle ps;
    const scene::StyleReader r = style.reader().child("painterly");
    const bool layered = r.has("layers");
    if (layered) {
        // The layers' keys go inside "layers": beside it only painterly's own.
        for (const auto& [key, value] : style.doc["painterly"].items()) {
            (void)value;
            if (key == "aging_frames" || key == "particle_jitter" || key == "layers") continue;
            if (scene::find_param("painterly.layers[]." + key))
                r.fail(r.path_of(key), "give the layers' keys inside \"layers\", not beside it");
            r.fail(r.path_of(key),
                   "unknown key (valid here: aging_frames, particle_jitter, layers)");
        }
    } else {
        r.only_schema_keys();  // one layer: its keys directly in "painterly"
    }
    ps.aging_frames = r.integer("aging_frames");
    ps.particle_jitter = static_cast<float>(r.number("particle_jitter"));
    if (layered) {
        for (const scene::StyleReader& lr : r.elements("layers", 8))
            ps.layers.push_back(parse_layer(lr));
    } else {
        ps.layers.push_back(parse_layer(r));
    }
    return ps;
}

//! A layer's GPU side: its shading, its brush, its strokes' ages.
struct PainterlyRenderer::Layer {
    std::unique_ptr<ToonRenderer> toon;
    std::unique_ptr<XToonRenderer> xtoon;
    ToonShading toon_shading;
    XToonStyle xtoon_style;
    std::unique_ptr<gl::Texture2D> brush;
    std::unordered_map<std::uint64_t, StrokeState> states;
    std::vector<float> outputs;  //!< this frame's StrokeOut, all candidates
    std::vector<glm::vec2> order;
};

PainterlyRenderer::PainterlyRenderer(const mesh::TriangleMesh& mesh, const PainterlyStyle& ps,
                                     std::uint64_t seed)
    : style_(ps),
      seed_(seed),
      gbuffer_program_({"painterly_gbuffer.vert", "painterly_gbuffer.frag"},
                       gl::embedded_shader_sources()),
      blur_program_({"painterly_blur.comp"}, gl::embedded_shader_sources()),
      march_program_({"painterly_march.comp"}, gl::embedded_shader_sources()) {
    DEPICT_CHECK(!ps.layers.empty());
    radius_ = mesh.bounding_radius();
    center_ = mesh.bounds().center();
    triangles_ = mesh.triangles;
    const std::size_t objects = std::max<std::size_t>(1, mesh.object_count());
    for (std::size_t k = 0; k < objects; ++k) {
        try {
            trees_.push_back(std::make_unique<mesh::ParticleTree>(
                mesh, seed, ps.particle_jitter, objects > 1 ? static_cast<int>(k) : -1));
        } catch (const InputError&) {
            trees_.push_back(nullptr);  // an object without triangles
        }
    }
    gpu_ = std::make_unique<gl::MeshBuffer>(mesh);
    // Curvature attributes: the direction of largest curvature, and (|k1| + |k2|)·R and K·R²
    // normalised by their 95th percentiles, so the weights mean the same on any model.
    const mesh::Curvatures c = mesh::estimate_curvatures(mesh);
    std::vector<float> mag(mesh.vertex_count()), gauss(mesh.vertex_count());
    for (std::size_t i = 0; i < mesh.vertex_count(); ++i) {
        mag[i] = (std::abs(c.k1[i]) + std::abs(c.k2[i])) * radius_;
        gauss[i] = c.k1[i] * c.k2[i] * radius_ * radius_;
    }
    auto p95 = [](std::vector<float> v) {
        for (auto& x : v) x = std::abs(x);
        if (v.empty()) return 1.0f;
        const std::size_t k = v.size() * 95 / 100;
        std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
        return std::max(v[k], 1e-6f);
    };
    const float mag_scale = p95(mag), gauss_scale = p95(gauss);
    std::vector<glm::vec3> curv(mesh.vertex_count());
    for (std::size_t i = 0; i < mesh.vertex_count(); ++i)
        curv[i] = glm::vec3(std::min(mag[i] / mag_scale, 1.0f),
                            std::clamp(gauss[i] / gauss_scale, -1.0f, 1.0f), 0.0f);
    gpu_->set_attribute(3, c.dir1);
    gpu_->set_attribute(4, curv);
    for (const PainterlyLayer& l : ps.layers) {
        auto layer = std::make_unique<Layer>();
        if (l.shading_style.shading == "xtoon") {
            layer->xtoon = std::make_unique<XToonRenderer>();
            layer->xtoon_style = xtoon_from_style(l.shading_style);
            layer->xtoon->set_mesh(mesh, layer->xtoon_style);
        } else {
            layer->toon = std::make_unique<ToonRenderer>();
            layer->toon_shading = toon_shading_from_style(l.shading_style);
        }
        if (l.brush == Brush::Picture)
            layer->brush = std::make_unique<gl::Texture2D>(l.brush_image);
        const int b = static_cast<int>(l.brush);
        if (!stroke_programs_.count(b))
            stroke_programs_.emplace(b,
                                     gl::Program({"painterly_stroke.vert", "painterly_stroke.frag"},
                                                 gl::embedded_shader_sources(),
                                                 "#define BRUSH " + std::to_string(b) + "\n"));
        layers_.push_back(std::move(layer));
    }
    stats_.resize(layers_.size());
    records_.resize(layers_.size());
    glCreateBuffers(3, buffers_);
    glCreateVertexArrays(1, &vao_);
}

PainterlyRenderer::~PainterlyRenderer() {
    glDeleteBuffers(3, buffers_);
    glDeleteVertexArrays(1, &vao_);
}

void PainterlyRenderer::set_vertices(const std::vector<glm::vec3>& positions,
                                     const std::vector<glm::vec3>& normals) {
    gpu_->update_vertices(positions, normals);
    for (auto& t : trees_)  // the strokes' anchors ride the bent surface
        if (t) t->refit(triangles_, positions, normals);
}

void PainterlyRenderer::set_object_models(const std::vector<glm::mat4>& models) {
    models_ = models;
    poses_.set(models);
    for (auto& l : layers_) {
        if (l->toon) l->toon->poses().set(models);
        if (l->xtoon) l->xtoon->poses().set(models);
    }
}

std::vector<glm::mat4> PainterlyRenderer::object_view_projections(const glm::mat4& vp) const {
    std::vector<glm::mat4> out(std::max(trees_.size(), models_.size()), vp);
    for (std::size_t k = 0; k < models_.size(); ++k) out[k] = vp * models_[k];
    return out;
}

void PainterlyRenderer::prepare(const scene::Camera& cam, const scene::Style& style, int width,
                                int height, bool continuing, bool exact) {
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    const glm::mat4 vp = cam.projection(aspect) * cam.view();
    // The attribute G-buffers, shared by the layers.
    if (!gbuffer_ || gbuffer_->width() != width || gbuffer_->height() != height) {
        gbuffer_ = std::make_unique<gl::Framebuffer>(
            width, height, std::vector<unsigned>{GL_RGBA32F, GL_RGBA32F, GL_RGBA32F}, true, 1);
        for (int i = 0; i < 2; ++i) {
            blur_tmp_[i] = std::make_unique<gl::Texture2D>(width, height, GL_RGBA32F);
            blurred_[i] = std::make_unique<gl::Texture2D>(width, height, GL_RGBA32F);
        }
    }
    gbuffer_->bind();
    for (int i = 0; i < 3; ++i) gbuffer_->clear(i, glm::vec4(0.0f));
    gbuffer_->clear_depth();
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    gbuffer_program_.use();
    set_view_and_lights(gbuffer_program_, cam, style, aspect);
    poses_.bind(gbuffer_program_);
    if (!exact) {  // visibility only: the depth (target 0's x) is all the replay reads
        glColorMaski(0, GL_TRUE, GL_FALSE, GL_FALSE, GL_FALSE);
        glColorMaski(1, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glColorMaski(2, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    }
    gpu_->draw();
    if (!exact)
        for (GLuint i = 0; i < 3; ++i) glColorMaski(i, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl::check_error("painterly G-buffers");
    for (std::size_t i = 0; i < layers_.size(); ++i)
        paint_layer(i, cam, style, object_view_projections(vp), width, height, continuing, exact);
}

void PainterlyRenderer::replay(const scene::Camera& cam, const scene::Style& style, int width,
                               int height, bool continuing, bool exact) {
    drawing_ = false;
    prepare(cam, style, width, height, continuing, exact);
    drawing_ = true;
}

namespace {
constexpr std::uint32_t kStateMagic = 0x50544e31;  // "PNT1": a painterly state follows
}  // namespace

void PainterlyRenderer::save_state(ByteWriter& out) const {
    out.put(kStateMagic);
    out.put<std::uint64_t>(layers_.size());
    for (const auto& layer : layers_) {
        // By id, so the bytes do not depend on the hash map's order.
        std::vector<std::uint64_t> ids;
        ids.reserve(layer->states.size());
        for (const auto& [id, s] : layer->states) ids.push_back(id);
        std::sort(ids.begin(), ids.end());
        out.put<std::uint64_t>(ids.size());
        for (std::uint64_t id : ids) {
            const StrokeState& s = layer->states.at(id);
            out.put(id);
            out.put(s.age);
            out.put<std::uint8_t>(s.wanted ? 1 : 0);
            out.put<std::uint8_t>(s.exact ? 1 : 0);
            out.put(s.anchor.id);
            out.put(s.anchor.position);
            out.put(s.anchor.normal);
            out.put(s.anchor.object);
            out.put_all(s.last);
        }
    }
}

void PainterlyRenderer::load_state(ByteReader& in) {
    if (in.get<std::uint32_t>() != kStateMagic) in.fail("not a painterly state");
    if (in.get<std::uint64_t>() != layers_.size())
        in.fail("a painterly state with another number of layers");
    for (auto& layer : layers_) {
        layer->states.clear();
        const std::size_t n = in.get_count(48);
        for (std::size_t i = 0; i < n; ++i) {
            const auto id = in.get<std::uint64_t>();
            StrokeState s;
            s.age = in.get<float>();
            s.wanted = in.get<std::uint8_t>() != 0;
            s.exact = in.get<std::uint8_t>() != 0;
            s.anchor.id = in.get<std::uint64_t>();
            s.anchor.position = in.get<glm::vec3>();
            s.anchor.normal = in.get<glm::vec3>();
            s.anchor.object = in.get<std::uint32_t>();
            s.last = in.get_all<float>();
            if (s.last.size() != kFloatsPerStroke || !(s.age > 0.0f && s.age <= 1.0f) ||
                s.anchor.id != id || !layer->states.emplace(id, std::move(s)).second)
                in.fail("a damaged painterly stroke state");
        }
    }
}

image::Image PainterlyRenderer::render(const scene::Camera& cam, const scene::Style& style,
                                       int width, int height, bool continuing,
                                       std::vector<image::Image>* layers) {
    prepare(cam, style, width, height, continuing, true);
    frame_.set_extra_targets(layers ? 1 : 0);
    if (layers) layers->resize(layers_.size());  // the images of the last frame reused
    // The strokes, layer over layer, back to front within each.
    frame_.begin(width, height, style.samples, style.background);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glBindVertexArray(vao_);
    for (std::size_t i = 0; i < layers_.size(); ++i) {
        Layer& layer = *layers_[i];
        if (layer.order.empty()) {
            if (layers) (*layers)[i] = image::Image(width, height, glm::vec4(0.0f));
            continue;
        }
        const PainterlyLayer& pl = style_.layers[i];
        gl::Program& prog = stroke_programs_.at(static_cast<int>(pl.brush));
        prog.use();
        glNamedBufferData(buffers_[1],
                          static_cast<GLsizeiptr>(layer.outputs.size() * sizeof(float)),
                          layer.outputs.data(), GL_DYNAMIC_DRAW);
        glNamedBufferData(buffers_[2],
                          static_cast<GLsizeiptr>(layer.order.size() * sizeof(glm::vec2)),
                          layer.order.data(), GL_DYNAMIC_DRAW);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, buffers_[1]);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, buffers_[2]);
        prog.set("u_viewport", glm::vec2(width, height));
        prog.set("u_opacity", pl.opacity);
        prog.set("u_end_fade", pl.end_fade);
        const bool wiggles = pl.wiggle > 0.0f || pl.jitter_wiggle > 0.0f;
        const int segments = wiggles ? kWiggleSegments : kSegments;
        prog.set("u_segments", segments);
        prog.set("u_wiggle_waves", pl.wiggle_waves);
        if (layer.brush) layer.brush->bind(0);
        prog.set("u_brush", 0);
        glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 2 * (segments + 1),
                              static_cast<GLsizei>(layer.order.size()));
        // The layer alone (the second target, cleared after each layer), for its pass.
        if (layers) frame_.read_and_clear(1, (*layers)[i]);
    }
    glBindVertexArray(0);
    glDisable(GL_BLEND);
    gl::check_error("painting the strokes");
    frame_.end();
    image::Image img = frame_.resolved().read(0);
    // Premultiplied to straight alpha (a transparent background).
    image::unpremultiply(img);
    return img;
}

void PainterlyRenderer::paint_layer(std::size_t index, const scene::Camera& cam,
                                    const scene::Style& style,
                                    const std::vector<glm::mat4>& object_vp, int width, int height,
                                    bool continuing, bool exact) {
    Layer& layer = *layers_[index];
    const PainterlyLayer& pl = style_.layers[index];
    PainterlyStats& st = stats_[index];
    st = PainterlyStats{};
    // 1. Colour from the layer's shading, lit by the painterly style's lights.
    scene::Style sh = pl.shading_style;
    if (style.color != scene::ColorSource::Style) sh.color = style.color;  // the materials'
    sh.samples = 1;
    sh.lights = style.lights;
    unsigned color_tex = 0;
    if (!exact) {
        // Replaying visibility only: no colour, no blur.
    } else if (layer.xtoon) {
        layer.xtoon->draw(cam, sh, layer.xtoon_style, width, height);
        color_tex = layer.xtoon->target().texture(0);
    } else {
        layer.toon->draw(*gpu_, cam, sh, layer.toon_shading, width, height);
        color_tex = layer.toon->target().texture(0);
    }
    // 2. Colour and depth blurred at the painting scale.
    if (exact) {
        blur_program_.use();
        glBindTextureUnit(0, color_tex);
        glBindTextureUnit(1, gbuffer_->texture(0));
        blur_program_.set("u_color", 0);
        blur_program_.set("u_gbuffer", 1);
        blur_program_.set("u_source_color", 2);
        blur_program_.set("u_source_depth", 3);
        blur_program_.set("u_far", glm::length(cam.eye - center_) + 10.0f * radius_);
        blur_program_.set("u_radius",
                          std::max(0, static_cast<int>(std::lround(0.5f * pl.epsilon))));
        blur_program_.set("u_size", glm::ivec2(width, height));
        blur_program_.set("u_pass", 0);
        glBindImageTexture(0, blur_tmp_[0]->id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
        glBindImageTexture(1, blur_tmp_[1]->id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
        glDispatchCompute(static_cast<GLuint>((height + 63) / 64), 1, 1);
        glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
        blur_program_.set("u_pass", 1);
        blur_tmp_[0]->bind(2);
        blur_tmp_[1]->bind(3);
        glBindImageTexture(0, blurred_[0]->id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
        glBindImageTexture(1, blurred_[1]->id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
        glDispatchCompute(static_cast<GLuint>((width + 63) / 64), 1, 1);
        glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    }
    // 3. The anchors: each object's cut, then the strokes still fading out.
    std::vector<mesh::Anchor> candidates;
    for (std::size_t k = 0; k < trees_.size(); ++k) {
        if (!trees_[k]) continue;
        mesh::SelectionStats ss;
        trees_[k]->select(object_vp[k], width, height, pl.k * pl.epsilon, scratch_, &ss, 32.0f,
                          kMaxAnchors);
        st.subdivided += ss.subdivided;
        if (ss.truncated)
            throw InputError(fmt::format(
                "painterly: layer {} asks for more than {} strokes in this frame (epsilon {} px, "
                "k {}); raise epsilon or k, or render smaller",
                index, kMaxAnchors, pl.epsilon, pl.k));
        candidates.insert(candidates.end(), scratch_.begin(), scratch_.end());
    }
    st.anchors = candidates.size();
    for (auto& [id, s] : layer.states) s.wanted = false;
    std::vector<std::uint64_t> fading;
    {
        std::unordered_map<std::uint64_t, char> selected;
        selected.reserve(candidates.size() * 2);
        for (const auto& a : candidates) selected.emplace(a.id, 1);
        for (const auto& [id, s] : layer.states)
            if (!selected.count(id)) fading.push_back(id);
        std::sort(fading.begin(), fading.end());
        for (std::uint64_t id : fading) candidates.push_back(layer.states[id].anchor);
    }
    const std::size_t selected_count = st.anchors;
    // 4. The strokes' inputs: the anchor in pixels (y up) and its eye depth, the jitter.
    std::vector<glm::vec4> in(kVec4PerInput * candidates.size());
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const mesh::Anchor& a = candidates[i];
        const glm::vec4 clip = object_vp[std::min<std::size_t>(a.object, object_vp.size() - 1)] *
                               glm::vec4(a.position, 1.0f);
        glm::vec2 px(-1e6f);
        if (clip.w > 0.0f)
            px = glm::vec2((clip.x / clip.w * 0.5f + 0.5f) * width,
                           (clip.y / clip.w * 0.5f + 0.5f) * height);
        // The eye depth: clip w in perspective; orthographic, undone from clip z.
        const float depth = cam.orthographic ? 0.5f * (clip.z * (cam.far_plane - cam.near_plane) +
                                                       cam.far_plane + cam.near_plane)
                                             : clip.w;
        glm::vec4* si = &in[kVec4PerInput * i];
        si[0] = glm::vec4(px, depth, 0.0f);
        if (!exact) continue;  // visibility only: no jitter
        // One stream per stroke id and layer: each attribute its own draws, in a fixed order
        // (the later ones drawn after the first, so adding them changed no earlier stroke).
        Rng rng(seed_ ^ (a.id * 0x9e3779b97f4a7c15ull), index + 1);
        auto sym = [&] { return static_cast<float>(rng.uniform(-1.0, 1.0)); };
        const float j0 = sym(), j1 = sym(), j2 = sym(), j3 = sym();
        si[1] = glm::vec4(j0, j1, j2, j3);
        const float j4 = sym();
        si[2] = glm::vec4(j4, static_cast<float>(rng.uniform(0.0, 100.0)), 0.0f, 0.0f);
        const float j5 = sym(), j6 = sym(), j7 = sym(), j8 = sym();
        si[3] = glm::vec4(j5, j6, j7, j8);
    }
    // 5. Attributes, visibility and marching on the GPU.
    layer.outputs.assign(kFloatsPerStroke * candidates.size(), 0.0f);
    if (!candidates.empty()) {
        glNamedBufferData(buffers_[0], static_cast<GLsizeiptr>(in.size() * sizeof(glm::vec4)),
                          in.data(), GL_DYNAMIC_DRAW);
        glNamedBufferData(buffers_[1],
                          static_cast<GLsizeiptr>(layer.outputs.size() * sizeof(float)), nullptr,
                          GL_DYNAMIC_DRAW);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffers_[0]);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, buffers_[1]);
        march_program_.use();
        glBindTextureUnit(0, gbuffer_->texture(0));
        glBindTextureUnit(1, gbuffer_->texture(1));
        blurred_[0]->bind(2);
        blurred_[1]->bind(3);
        glBindTextureUnit(4, gbuffer_->texture(2));
        march_program_.set("u_gbuffer", 0);
        march_program_.set("u_curvature", 1);
        march_program_.set("u_object", 4);
        march_program_.set("u_blurred_color", 2);
        march_program_.set("u_blurred_depth", 3);
        march_program_.set("u_size", glm::ivec2(width, height));
        march_program_.set("u_count", static_cast<int>(candidates.size()));
        march_program_.set("u_epsilon", pl.epsilon);
        march_program_.set("u_length", pl.length);
        march_program_.set("u_thickness", pl.thickness);
        march_program_.set("u_thickness_mode", static_cast<int>(pl.thickness_from));
        march_program_.set("u_thickness_weight", pl.thickness_weight);
        march_program_.set("u_orientation_mode", static_cast<int>(pl.orientation));
        march_program_.set("u_angle", glm::radians(pl.angle_deg));
        march_program_.set("u_rotation", glm::radians(pl.rotation_deg));
        march_program_.set("u_bending", glm::radians(pl.bending_deg));
        march_program_.set("u_jitter_color", pl.jitter_color);
        march_program_.set("u_jitter_size", pl.jitter_size);
        march_program_.set("u_jitter_angle", glm::radians(pl.jitter_angle_deg));
        march_program_.set("u_jitter_length", pl.jitter_length);
        march_program_.set("u_jitter_thickness", pl.jitter_thickness);
        march_program_.set("u_jitter_bending", glm::radians(pl.jitter_bending_deg));
        march_program_.set("u_wiggle", pl.wiggle);
        march_program_.set("u_jitter_wiggle", pl.jitter_wiggle);
        march_program_.set("u_color_threshold", pl.color_threshold);
        march_program_.set("u_depth_threshold",
                           pl.depth_threshold < 0 ? -1.0f : pl.depth_threshold * radius_);
        march_program_.set("u_visibility", pl.visibility < 0 ? -1.0f : pl.visibility * radius_);
        march_program_.set("u_visibility_only", exact ? 0 : 1);
        glDispatchCompute(static_cast<GLuint>((candidates.size() + 63) / 64), 1, 1);
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
        glGetNamedBufferSubData(buffers_[1], 0,
                                static_cast<GLsizeiptr>(layer.outputs.size() * sizeof(float)),
                                layer.outputs.data());
        gl::check_error("painterly strokes");
    }
    // 6. Aging: a stroke wanted (selected and visible) grows older toward 1; one no longer
    // wanted grows younger toward 0 and goes. Nothing appears or goes at full opacity, except
    // on a first frame, painted at full age.
    const float step = 1.0f / static_cast<float>(style_.aging_frames);
    struct Drawn {
        float depth;
        std::size_t candidate;
        float age;
    };
    std::vector<Drawn> drawn;
    auto& records = records_[index];
    records.clear();
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const mesh::Anchor& a = candidates[i];
        float* out = &layer.outputs[kFloatsPerStroke * i];
        const bool visible = out[11] > 0.5f;
        const bool wanted = i < selected_count && visible;
        auto it = layer.states.find(a.id);
        const StrokeState* state = nullptr;
        if (wanted) {
            if (it == layer.states.end()) {
                it = layer.states.emplace(a.id, StrokeState{}).first;
                it->second.age = continuing ? 0.0f : 1.0f;
                ++st.appeared;
            }
            StrokeState& s = it->second;
            s.wanted = true;
            s.anchor = a;
            s.age = std::min(1.0f, s.age + (continuing ? step : 1.0f));
            s.last.assign(out, out + kFloatsPerStroke);
            s.exact = exact;
            state = &s;
        } else if (it != layer.states.end()) {
            StrokeState& s = it->second;
            if (s.age >= 1.0f) ++st.disappeared;  // it begins to go
            s.age = continuing ? s.age - step : 0.0f;
            if (s.age <= 0.0f) {
                layer.states.erase(it);
                continue;
            }
            // Drawn as it last looked, where its anchor is now (a replay keeps the last
            // aging_frames + 2 frames exact, so that look is never a visibility replay's).
            DEPICT_CHECK(s.exact || !drawing_);
            const float x = out[0], y = out[1];
            std::copy(s.last.begin(), s.last.end(), out);
            out[0] = x;
            out[1] = y;
            state = &s;
        } else {
            continue;
        }
        const StrokeState& s = *state;
        if (s.age < 1.0f) (s.wanted ? st.fading_in : st.fading_out) += 1;
        if (!drawing_) continue;  // a replay: the state is all it needs
        drawn.push_back({out[12], i, s.age});
        StrokeRecord rec;
        rec.id = a.id;
        rec.anchor = glm::vec2(out[0], out[1]);
        rec.direction = glm::vec2(out[2], out[3]);
        rec.thickness = out[4];
        rec.back = out[5];
        rec.forward = out[6];
        rec.curvature = out[7];
        rec.color = glm::vec3(out[8], out[9], out[10]);
        rec.visible = visible;
        rec.depth = out[12];
        rec.length = out[13];
        rec.wiggle = out[15];
        rec.age = s.age;
        rec.object = a.object;
        records.push_back(rec);
    }
    // Back to front (ties by id, so the order is the same on every run).
    layer.order.clear();
    if (!drawing_) return;
    std::sort(drawn.begin(), drawn.end(), [&](const Drawn& a, const Drawn& b) {
        if (a.depth != b.depth) return a.depth > b.depth;
        return candidates[a.candidate].id < candidates[b.candidate].id;
    });
    for (const Drawn& d : drawn) layer.order.emplace_back(static_cast<float>(d.candidate), d.age);
    st.drawn = layer.order.size();
}

}  // namespace depict::render
