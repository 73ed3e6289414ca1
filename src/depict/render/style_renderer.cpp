#include "depict/render/style_renderer.h"

#include <glm/mat4x4.hpp>

#include "depict/core/error.h"
#include "depict/core/log.h"
#include "depict/drawing/raster.h"
#include "depict/gl/mesh_buffer.h"
#include "depict/image/draw.h"
#include "depict/render/lines/lines.h"
#include "depict/render/toon/toon_renderer.h"
#include "depict/render/toon/xtoon.h"

namespace depict::render {

namespace {

// The style's "lines" group (any renderer), or the older "pattern.lines" of the patterns.
struct LineStyle {
    lines::LineOptions options;
    glm::vec4 color{0.02f, 0.02f, 0.02f, 1.0f};
    bool on = false;
};

LineStyle line_style_from(const scene::Style& style, const PatternStyle* pattern) {
    LineStyle ls;
    const scene::StyleReader root = style.reader();
    if (pattern && pattern->line_kinds != 0) {
        if (root.has("lines")) root.fail("lines", "give lines or pattern.lines, not both");
        ls.on = true;
        ls.options.kinds = pattern->line_kinds;
        ls.options.stroke_width = pattern->line_width;
        ls.color = pattern->line_color;
        return ls;
    }
    if (!root.has("lines")) return ls;
    const scene::StyleReader ln = root.child("lines");
    ln.only_schema_keys();
    try {
        ls.options.kinds =
            lines::parse_kinds(ln.string("kinds", ln.spec("kinds").def.get<std::string>()));
    } catch (const InputError& e) {
        ln.fail(ln.path_of("kinds"), e.reason());
    }
    ls.options.stroke_width = static_cast<float>(ln.number("width"));
    ls.options.crease_angle_deg = static_cast<float>(ln.number("crease_angle"));
    ls.options.suggestive_threshold = static_cast<float>(ln.number("suggestive_threshold"));
    ls.color = ln.color("color", ls.color);
    ls.on = true;
    return ls;
}

// The line kinds and the nature of their strokes, in the order of their passes.
const std::vector<std::pair<unsigned, drawing::Nature>>& line_natures() {
    static const std::vector<std::pair<unsigned, drawing::Nature>> n = {
        {lines::kSilhouette, drawing::Nature::Silhouette},
        {lines::kCrease, drawing::Nature::Crease},
        {lines::kBorder, drawing::Nature::Border},
        {lines::kSuggestive, drawing::Nature::Suggestive}};
    return n;
}

}  // namespace

void check_style(const scene::Style& style) {
    if (style.shading == "xtoon")
        xtoon_from_style(style);
    else if (is_painterly_renderer(style.shading))
        painterly_from_style(style);
    else if (!is_pattern_renderer(style.shading))
        toon_shading_from_style(style);
    if (is_pattern_renderer(style.shading)) {
        const PatternStyle p = pattern_from_style(style);
        line_style_from(style, &p);
    } else {
        line_style_from(style, nullptr);
    }
}

struct StyleRenderer::Impl {
    const mesh::TriangleMesh& mesh;
    //! A deforming mesh's frame (set_vertices): what the lines are drawn from; null: `mesh`.
    std::unique_ptr<mesh::TriangleMesh> shape;
    const mesh::TriangleMesh& drawn() const { return shape ? *shape : mesh; }
    std::uint64_t seed;
    bool xtoon = false, patterned = false, painterly = false;
    ToonShading shading;
    XToonStyle xstyle;
    PatternStyle pstyle;
    PainterlyStyle paint_style;
    std::unique_ptr<gl::MeshBuffer> gpu;
    std::unique_ptr<ToonRenderer> toon;
    std::unique_ptr<XToonRenderer> xrenderer;
    std::unique_ptr<PatternRenderer> prenderer;
    std::unique_ptr<PatternAnimator> animator;  // made at the first frame (it starts there)
    std::unique_ptr<PainterlyRenderer> painter;
    std::unique_ptr<lines::LineMesh> line_mesh;
    LineStyle line_style;
    lines::LineWorkspace line_workspace;
    glm::mat4 prev_view_projection{1.0f};
    scene::Camera prev_cam;
    std::vector<glm::mat4> prev_models;
    std::unique_ptr<DataPassRenderer> data;  // made at the first frame with passes
    bool passes_on = false;
    // The frame just before (the previous key frame's are prev_*): the data passes' motion.
    glm::mat4 last_view_projection{1.0f};
    std::vector<glm::mat4> last_models;
    // On twos: what the last key frame laid, held over the frames after it.
    struct Held {
        bool valid = false;
        image::Image painting, lines;
        std::vector<image::Image> stroke_layers, nature_lines;
        std::vector<PainterlyStats> painterly;
        std::size_t line_strokes = 0;
    } held;
    //! The renderers draw their passes beside the picture (or stop: plain frames cost nothing).
    void set_passes(bool on) {
        if (on == passes_on) return;
        passes_on = on;
        if (toon) toon->set_passes(on);
        if (xrenderer) xrenderer->set_passes(on);
        if (prenderer) prenderer->set_passes(on);
        if (on && !gpu) gpu = std::make_unique<gl::MeshBuffer>(mesh);
        if (on && !data) data = std::make_unique<DataPassRenderer>();
    }

    Impl(const mesh::TriangleMesh& m, std::uint64_t s) : mesh(m), seed(s) {}
};

StyleRenderer::StyleRenderer(const mesh::TriangleMesh& mesh, const scene::Style& style,
                             std::uint64_t seed, int width, int height)
    : impl_(std::make_unique<Impl>(mesh, seed)), style_(style), width_(width), height_(height) {
    Impl& d = *impl_;
    d.xtoon = style.shading == "xtoon";
    d.patterned = is_pattern_renderer(style.shading);
    d.painterly = is_painterly_renderer(style.shading);
    if (d.xtoon)
        d.xstyle = xtoon_from_style(style);
    else if (d.patterned)
        d.pstyle = pattern_from_style(style);
    else if (d.painterly)
        d.paint_style = painterly_from_style(style);
    else
        d.shading = toon_shading_from_style(style);
    if (d.painterly) {
        d.painter = std::make_unique<PainterlyRenderer>(mesh, d.paint_style, seed);
    } else if (d.patterned) {
        d.gpu = std::make_unique<gl::MeshBuffer>(mesh);
        d.prenderer = std::make_unique<PatternRenderer>(d.pstyle.kind);
        d.prenderer->set_reference_mesh(mesh, d.pstyle);
    } else if (d.xtoon) {
        d.xrenderer = std::make_unique<XToonRenderer>();
        d.xrenderer->set_mesh(mesh, d.xstyle);
    } else {
        d.gpu = std::make_unique<gl::MeshBuffer>(mesh);
        d.toon = std::make_unique<ToonRenderer>();
    }
    d.line_style = line_style_from(style, d.patterned ? &d.pstyle : nullptr);
}

StyleRenderer::~StyleRenderer() = default;

void StyleRenderer::set_vertices(const std::vector<glm::vec3>& positions,
                                 const std::vector<glm::vec3>& normals) {
    Impl& d = *impl_;
    if (positions.size() != d.mesh.positions.size() || normals.size() != positions.size())
        throw InternalError("StyleRenderer::set_vertices: another mesh's vertices");
    // The lines' mesh (a copy), the GPU's and the painterly particles follow; the pattern
    // samples stay on the rest surface, moved by the objects' (fitted) model matrices.
    if (!d.shape) d.shape = std::make_unique<mesh::TriangleMesh>(d.mesh);
    d.shape->positions = positions;
    d.shape->normals = normals;
    if (d.gpu) d.gpu->update_vertices(positions, normals);
    if (d.xrenderer) d.xrenderer->set_vertices(positions, normals);
    if (d.painter) d.painter->set_vertices(positions, normals);
    // The lines' mesh is rebuilt at each frame of moving objects, from d.drawn().
}

void StyleRenderer::restart() {
    frames_ = 0;
    stats_ = {};
    if (impl_->painterly)  // strokes are born anew: a fresh painter, as for a new run
        impl_->painter =
            std::make_unique<PainterlyRenderer>(impl_->mesh, impl_->paint_style, impl_->seed);
}

std::size_t StyleRenderer::surface_samples() const {
    return impl_->animator ? impl_->animator->sample_count() : 0;
}

std::vector<std::string> pass_names(const scene::Style& style) {
    check_style(style);
    std::vector<std::string> names;
    const bool patterned = is_pattern_renderer(style.shading);
    if (is_painterly_renderer(style.shading)) {
        const std::size_t layers = painterly_from_style(style).layers.size();
        for (std::size_t i = 1; i <= layers; ++i) names.push_back("strokes" + std::to_string(i));
    } else {
        names.push_back("surface");
        if (patterned) names.push_back("marks");
    }
    PatternStyle ps;
    if (patterned) ps = pattern_from_style(style);
    const LineStyle ls = line_style_from(style, patterned ? &ps : nullptr);
    if (ls.on)
        for (const auto& [kind, nature] : line_natures())
            if (ls.options.kinds & kind) names.push_back("lines_" + drawing::nature_name(nature));
    for (const char* n : {"depth", "normal", "object", "motion", "tone", "highlight"})
        names.emplace_back(n);
    if (style.shading == "xtoon") names.emplace_back("detail");
    return names;
}

std::vector<PatternFrame> StyleRenderer::pattern_frames() const {
    return impl_->animator ? impl_->animator->frames() : std::vector<PatternFrame>{};
}

image::Image StyleRenderer::frame(const scene::Camera& cam, const std::vector<glm::mat4>& models,
                                  const scene::Style& frame_style, FramePasses* passes,
                                  bool relay) {
    Impl& d = *impl_;
    const bool first = begin_frame(cam, models);
    relay = relay || first || !d.held.valid;
    stats_.held = !relay;
    d.set_passes(passes != nullptr);
    if (d.line_style.on && (first || !d.line_mesh))
        d.line_mesh = std::make_unique<lines::LineMesh>(
            models.empty() ? d.drawn() : mesh::posed(d.drawn(), models), d.line_style.options);
    if (!models.empty()) {
        // Each object placed by its own model matrix (the previous frame's too, for the
        // motion detail map).
        const std::vector<glm::mat4>& before = first ? models : d.prev_models;
        if (d.toon) d.toon->poses().set(models, before);
        if (d.xrenderer) d.xrenderer->poses().set(models, before);
        if (d.prenderer) d.prenderer->set_poses(models, before);
        if (d.painter) d.painter->set_object_models(models);
    }
    if (d.patterned && !first && relay) {
        stats_.step = d.animator->advance(d.prev_cam, cam, d.prev_models, models);
        stats_.tracked = true;
    }
    const bool held_painting = d.painter && !relay;
    if (held_painting && passes && d.held.stroke_layers.empty())
        throw InputError("a held painterly frame's passes need its key frame drawn with passes");
    image::Image img = held_painting ? d.held.painting
                       : d.painter   ? d.painter->render(cam, frame_style, width_, height_, !first,
                                                       passes ? &d.held.stroke_layers : nullptr)
                       : d.patterned ? d.prenderer->render(*d.gpu, cam, frame_style, d.pstyle,
                                                           d.animator->frames(), width_, height_)
                       : d.xtoon
                           ? d.xrenderer->render(cam, frame_style, d.xstyle, width_, height_,
                                                 first ? nullptr : &d.prev_view_projection)
                           : d.toon->render(*d.gpu, cam, frame_style, d.shading, width_, height_);
    if (d.painter) stats_.painterly = held_painting ? d.held.painterly : d.painter->stats();
    if (d.painter && relay) {
        d.held.painting = img;
        d.held.painterly = stats_.painterly;
        if (!passes) d.held.stroke_layers.clear();
    }
    // The passes fill the slots of the last frame's (their pixels reused: no allocation).
    std::size_t slot = 0;
    const std::vector<std::string> rgba = {"R", "G", "B", "A"};
    if (passes) {
        // The colour passes bottom to top, from the draw that made the picture.
        passes->background = frame_style.background;
        if (d.toon) d.toon->read_pass(1, passes->slot(slot++, "surface", rgba, true).image);
        if (d.xrenderer)
            d.xrenderer->read_pass(1, passes->slot(slot++, "surface", rgba, true).image);
        if (d.prenderer) {
            d.prenderer->read_pass(1, passes->slot(slot++, "surface", rgba, true).image);
            d.prenderer->read_pass(2, passes->slot(slot++, "marks", rgba, true).image);
        }
        for (std::size_t i = 0; i < d.held.stroke_layers.size(); ++i)
            passes->slot(slot++, "strokes" + std::to_string(i + 1), rgba, true).image =
                d.held.stroke_layers[i];
    }
    if (d.line_mesh && relay) {
        // The lines as strokes over the picture: rasterised on a transparent canvas, then
        // blended over the frame; objects moving on their own: the lines of the mesh as posed
        // in this frame.
        if (!models.empty() && !first)
            d.line_mesh = std::make_unique<lines::LineMesh>(mesh::posed(d.drawn(), models),
                                                            d.line_style.options);
        drawing::Drawing lines_drawn = lines::extract_lines(
            *d.line_mesh, cam, width_, height_, d.line_style.options, nullptr, &d.line_workspace);
        for (auto& st : lines_drawn.strokes)
            for (auto& p : st.samples) p.color = d.line_style.color;
        drawing::RasterOptions ro;
        ro.width = width_;
        ro.height = height_;
        ro.background = glm::vec4(0.0f);
        d.held.lines = drawing::rasterize(lines_drawn, ro);
        d.held.line_strokes = lines_drawn.strokes.size();
        d.held.nature_lines.clear();
        if (passes)  // a pass per nature the style draws (empty when none is seen)
            for (const auto& [kind, nature] : line_natures()) {
                if (!(d.line_style.options.kinds & kind)) continue;
                drawing::Drawing one;
                one.width = lines_drawn.width;
                one.height = lines_drawn.height;
                for (const auto& st : lines_drawn.strokes)
                    if (st.nature == nature) one.strokes.push_back(st);
                d.held.nature_lines.push_back(image::premultiplied(drawing::rasterize(one, ro)));
            }
        log::verbose("{} line strokes over the picture", lines_drawn.strokes.size());
    }
    if (d.line_mesh) {
        image::composite_over(img, d.held.lines);
        stats_.line_strokes = d.held.line_strokes;
        if (passes) {
            if (d.held.nature_lines.empty())
                throw InputError("a held frame's line passes need its key frame drawn with passes");
            std::size_t k = 0;
            for (const auto& [kind, nature] : line_natures())
                if (d.line_style.options.kinds & kind)
                    passes->slot(slot++, "lines_" + drawing::nature_name(nature), rgba, true)
                        .image = d.held.nature_lines[k++];
        }
    }
    if (passes) {
        // The data passes: one more draw, with this frame's and the previous frame's poses.
        const float aspect = static_cast<float>(width_) / static_cast<float>(height_);
        const glm::mat4 vp_now = cam.projection(aspect) * cam.view();
        const float shininess =
            d.toon && d.shading.mode == ToonShading::Mode::Phong ? d.shading.shininess : 30.0f;
        d.data->render(*d.gpu, cam, frame_style, models, first ? models : d.last_models,
                       first ? vp_now : d.last_view_projection, shininess, width_, height_, *passes,
                       slot);
        if (d.prenderer)  // the patterns' tone: the tone reference their marks follow
            for (Pass& p : passes->passes)
                if (p.name == "tone") d.prenderer->read_pass(3, p.image);
        if (d.xrenderer) {
            std::vector<std::string> layers;
            for (std::size_t i = 0; i < d.xstyle.layers.size() && i < 4; ++i)
                layers.push_back("D" + std::to_string(i + 1));
            d.xrenderer->read_pass(2, passes->slot(slot++, "detail", layers, false).image);
        }
        passes->passes.erase(passes->passes.begin() + static_cast<std::ptrdiff_t>(slot),
                             passes->passes.end());
    }
    if (relay) d.held.valid = true;
    end_frame(cam, models, relay);
    return img;
}

void StyleRenderer::replay(const scene::Camera& cam, const std::vector<glm::mat4>& models,
                           const scene::Style& frame_style, bool exact, bool relay) {
    // What frame() does to the state, in the same order, without drawing: the lines carry
    // nothing from frame to frame, the toon and X-Toon renderers only the previous camera and
    // poses.
    Impl& d = *impl_;
    const bool first = begin_frame(cam, models);
    relay = relay || first;
    // A replayed key frame lays no marks to hold: a held frame after it must draw it first
    // (SequenceRenderer draws the key frame before a held frame it starts at).
    if (relay) d.held.valid = false;
    if (d.painter && relay) {
        if (!models.empty()) d.painter->set_object_models(models);
        d.painter->replay(cam, frame_style, width_, height_, !first, exact);
    }
    if (d.patterned && !first && relay) d.animator->advance(d.prev_cam, cam, d.prev_models, models);
    end_frame(cam, models, relay);
}

bool StyleRenderer::begin_frame(const scene::Camera& cam, const std::vector<glm::mat4>& models) {
    Impl& d = *impl_;
    const bool first = frames_ == 0;
    stats_ = {};
    if (d.patterned && first)
        d.animator = std::make_unique<PatternAnimator>(d.mesh, d.pstyle, cam, width_, height_,
                                                       d.seed, models);
    return first;
}

void StyleRenderer::end_frame(const scene::Camera& cam, const std::vector<glm::mat4>& models,
                              bool relay) {
    Impl& d = *impl_;
    const float aspect = static_cast<float>(width_) / static_cast<float>(height_);
    d.last_view_projection = cam.projection(aspect) * cam.view();
    d.last_models = models;
    if (relay) {  // on twos: the marks move on from key frame to key frame
        d.prev_view_projection = d.last_view_projection;
        d.prev_cam = cam;
        d.prev_models = models;
    }
    ++frames_;
}

int StyleRenderer::exact_replay_frames() const {
    return impl_->painterly ? impl_->paint_style.aging_frames + 2 : 0;
}

int exact_replay_frames(const scene::Style& style) {
    // A stroke fading out is drawn as it last looked, at most aging_frames (+ 1 for rounding)
    // frames ago.
    return is_painterly_renderer(style.shading) ? painterly_from_style(style).aging_frames + 2 : 0;
}

namespace {
constexpr std::uint32_t kRendererStateMagic = 0x53545231;  // "STR1"
}  // namespace

void StyleRenderer::save_state(ByteWriter& out) const {
    const Impl& d = *impl_;
    out.put(kRendererStateMagic);
    out.put<std::int32_t>(frames_);
    out.put(d.prev_view_projection);
    out.put(d.prev_cam);
    out.put_all(d.prev_models);
    out.put(d.last_view_projection);
    out.put_all(d.last_models);
    out.put<std::uint8_t>(d.animator ? 1 : 0);
    if (d.animator) out.put_all(d.animator->frames());
    out.put<std::uint8_t>(d.painter ? 1 : 0);
    if (d.painter) d.painter->save_state(out);
}

void StyleRenderer::load_state(ByteReader& in, const scene::Camera& first_cam,
                               const std::vector<glm::mat4>& first_models) {
    Impl& d = *impl_;
    if (in.get<std::uint32_t>() != kRendererStateMagic) in.fail("not a render state");
    const int frames = in.get<std::int32_t>();
    if (frames < 0) in.fail("a negative frame count");
    d.prev_view_projection = in.get<glm::mat4>();
    d.prev_cam = in.get<scene::Camera>();
    d.prev_models = in.get_all<glm::mat4>();
    d.last_view_projection = in.get<glm::mat4>();
    d.last_models = in.get_all<glm::mat4>();
    d.held.valid = false;
    const bool tracked = in.get<std::uint8_t>() != 0;
    if (tracked != (d.patterned && frames > 0)) in.fail("a state of another renderer");
    if (tracked) {
        d.animator = std::make_unique<PatternAnimator>(d.mesh, d.pstyle, first_cam, width_, height_,
                                                       d.seed, first_models);
        try {
            d.animator->restore(in.get_all<PatternFrame>());
        } catch (const InputError& e) {
            in.fail(e.reason());
        }
    }
    const bool painted = in.get<std::uint8_t>() != 0;
    if (painted != d.painterly) in.fail("a state of another renderer");
    if (d.painter) d.painter->load_state(in);
    frames_ = frames;
    stats_ = {};
}

namespace {
nlohmann::json sliding_json(const Sliding& s) {
    return {{"mean", s.mean}, {"median", s.median}, {"p95", s.p95}, {"samples", s.samples}};
}
}  // namespace

nlohmann::json sliding_report(const FrameStats& st, const std::vector<std::string>& names) {
    if (!st.tracked) return nullptr;
    nlohmann::json objs = nlohmann::json::array();
    for (std::size_t k = 0; k < st.step.tracked.size(); ++k)
        objs.push_back({{"object", k},
                        {"name", k < names.size() ? names[k] : ""},
                        {"samples_used", st.step.used[k]},
                        {"tracked", sliding_json(st.step.tracked[k])},
                        {"shower_door", sliding_json(st.step.screen[k])},
                        {"no_scale", sliding_json(st.step.no_scale[k])}});
    return objs;
}

nlohmann::json painterly_report(const FrameStats& st) {
    nlohmann::json layers = nlohmann::json::array();
    for (const auto& ls : st.painterly)
        layers.push_back({{"anchors", ls.anchors},
                          {"strokes", ls.drawn},
                          {"appeared", ls.appeared},
                          {"disappeared", ls.disappeared},
                          {"fading_in", ls.fading_in},
                          {"fading_out", ls.fading_out},
                          {"subdivided_triangles", ls.subdivided}});
    return layers;
}

}  // namespace depict::render
