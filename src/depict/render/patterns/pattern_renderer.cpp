#include "depict/render/patterns/pattern_renderer.h"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <string>

#include "depict/color/spaces.h"
#include "depict/core/error.h"
#include "depict/gl/shader_source.h"
#include "depict/image/io.h"
#include "depict/render/lines/lines.h"

namespace depict::render {

bool is_pattern_renderer(const std::string& shading) {
    return shading == "halftone" || shading == "hatching" || shading == "paper";
}

PatternStyle pattern_from_style(const scene::Style& style) {
    PatternStyle p;
    p.kind = style.shading == "hatching" ? PatternKind::Hatching
             : style.shading == "paper"  ? PatternKind::Paper
                                         : PatternKind::Halftone;
    scene::Style tone_style = style;
    tone_style.shading = "toon";
    p.tone = toon_shading_from_style(tone_style);
    const scene::StyleReader r = style.reader().child("pattern");
    r.only_schema_keys();
    p.period = static_cast<float>(r.number("period"));
    p.angle_deg = static_cast<float>(r.number("angle"));
    p.ink = r.color("ink", p.ink);
    p.paper = r.color("paper", style.background.a > 0 ? style.background : p.paper);
    p.edge = static_cast<float>(r.number("edge"));
    p.layers = r.integer("layers");
    if (r.has("hatching")) {
        if (p.kind != PatternKind::Hatching)
            r.fail(r.path_of("hatching"), "only the hatching renderer takes this");
        if (r.has("layers"))
            r.fail(r.path_of("layers"), "give either layers or hatching, not both");
        for (const scene::StyleReader& lr : r.elements("hatching", 8)) {
            HatchLayer h;
            h.angle_deg = static_cast<float>(lr.number("angle"));
            h.spacing = static_cast<float>(lr.number("spacing"));
            h.width = static_cast<float>(lr.number("width"));
            h.ink = lr.color("ink", p.ink);
            h.tone_begin = static_cast<float>(lr.number("tone_begin"));
            h.tone_full = static_cast<float>(lr.number("tone_full"));
            if (!(h.tone_full < h.tone_begin))
                lr.fail(lr.path_of("tone_full"),
                        fmt::format("must be less than tone_begin ({}), got {}", h.tone_begin,
                                    h.tone_full));
            p.hatching.push_back(h);
        }
    } else if (p.layers == 1) {
        p.hatching = {HatchLayer{0.0f, 1.0f, 1.0f, 1.0f, 0.0f, p.ink}};
    } else {
        // Lines reach full width at tone 0.375, and a crossing layer the dark half: at 0.5 and
        // below, full at −0.125 (black is reached before full width, as it always was).
        p.hatching = {HatchLayer{0.0f, 1.0f, 1.0f, 1.0f, 0.375f, p.ink},
                      HatchLayer{90.0f, 1.0f, 1.0f, 0.5f, -0.125f, p.ink}};
    }
    // Paper: how much the grain moves the ink (default 0.5); halftone and hatching: the paper
    // effect on their marks, in [0, 1] (default 0, none).
    p.paper_contrast =
        static_cast<float>(r.number("paper_contrast", p.kind == PatternKind::Halftone ? 0.0 : 0.5));
    p.grain_period = static_cast<float>(r.number("grain_period"));
    if (p.kind == PatternKind::Paper && r.has("grain_period"))
        r.fail(r.path_of("grain_period"),
               "the paper renderer's grain has the pattern's period: set period");
    if (p.kind != PatternKind::Paper && p.paper_contrast > 1.0f)
        r.fail(r.path_of("paper_contrast"),
               fmt::format("must be in [0, 1] for {}, got {}", style.shading, p.paper_contrast));
    p.tone_gamma = static_cast<float>(r.number("tone_gamma"));
    if (r.has("shading")) {
        p.shading = shading_style_at(r, "shading");
        if (p.shading->shading != "xtoon") p.shading_toon = toon_shading_from_style(*p.shading);
    }
    p.surface = r.choice("surface") == "shading" ? PatternSurface::Shading : PatternSurface::Paper;
    p.blend = r.choice("blend") == "multiply" ? InkBlend::Multiply : InkBlend::Normal;
    if (p.kind == PatternKind::Paper && p.surface == PatternSurface::Shading)
        r.fail(r.path_of("surface"), "the paper renderer's surface is its paper");
    const scene::StyleReader b = r.child("backlight");
    b.only_schema_keys();
    p.backlight_power = static_cast<float>(b.number("power"));
    p.backlight_strength = static_cast<float>(b.number("strength"));
    const scene::StyleReader l = r.child("lod");
    l.only_schema_keys();
    p.lod_s0 = l.number("s0");
    p.lod_s1 = l.number("s1");
    if (!(p.lod_s0 < p.lod_s1)) l.fail(l.path_of("s1"), "must be greater than s0");
    p.samples = r.integer("samples");
    const std::string t = r.choice("tracking");
    p.tracking = t == "screen"     ? Tracking::Screen
                 : t == "no-scale" ? Tracking::NoScale
                                   : Tracking::Similarity;
    const std::string w = r.choice("weights");
    p.weights = w == "facing"           ? SampleWeights::Facing
                : w == "projected-area" ? SampleWeights::ProjectedArea
                                        : SampleWeights::None;
    if (r.has("texture")) {
        if (p.kind != PatternKind::Paper && !(p.paper_contrast > 0.0f))
            r.fail(r.path_of("texture"),
                   "a grain picture needs the paper renderer, or paper_contrast > 0");
        const std::string file = r.string("texture", "");
        try {
            p.paper_texture = image::read_image(r.resolve(file));
        } catch (const InputError& e) {
            r.fail(r.path_of("texture"), e.what());
        }
    }
    if (r.has("lines")) {
        const scene::StyleReader ln = r.child("lines");
        ln.only_schema_keys();
        try {
            p.line_kinds =
                lines::parse_kinds(ln.string("kinds", ln.spec("kinds").def.get<std::string>()));
        } catch (const InputError& e) {
            ln.fail(ln.path_of("kinds"), e.reason());
        }
        p.line_width = static_cast<float>(ln.number("width"));
        p.line_color = ln.color("color", p.line_color);
    }
    return p;
}

PatternAnimator::PatternAnimator(const mesh::TriangleMesh& m, const PatternStyle& s,
                                 const scene::Camera& first, int width, int height,
                                 std::uint64_t seed, const std::vector<glm::mat4>& first_models)
    : style_(s),
      width_(width),
      height_(height),
      objects_(std::max<std::size_t>(1, m.object_count())) {
    Rng rng(seed);
    const std::size_t target = static_cast<std::size_t>(s.samples) * objects_;
    samples_ = stratified_samples(m, sample_cell_for(m, static_cast<int>(target)), rng);
    frames_.resize(objects_);
    const double a = glm::radians(static_cast<double>(s.angle_deg));
    for (std::size_t k = 0; k < objects_; ++k) {
        // Anchor each pattern on its object: o at the projected centroid of its samples.
        glm::dvec2 c(0.5 * width, 0.5 * height);
        double n = 0;
        glm::dvec2 sum(0.0);
        for (const auto& smp : samples_)
            if (smp.object == k) {
                SurfaceSample placed = smp;
                if (k < first_models.size())
                    placed.position = glm::vec3(first_models[k] * glm::vec4(smp.position, 1.0f));
                const Projected p = project(placed, first, width, height);
                if (p.before_near) {
                    sum += p.pixel;
                    n += 1;
                }
            }
        if (n > 0) c = sum / n;
        frames_[k].o = c;
        frames_[k].u = static_cast<double>(s.period) * glm::dvec2(std::cos(a), std::sin(a));
        frames_[k].v = static_cast<double>(s.period) * glm::dvec2(-std::sin(a), std::cos(a));
    }
}

void PatternAnimator::restore(std::vector<PatternFrame> frames) {
    if (frames.size() != frames_.size())
        throw InputError("a pattern state for " + std::to_string(frames.size()) + " objects, not " +
                         std::to_string(frames_.size()));
    frames_ = std::move(frames);
}

PatternAnimator::Step PatternAnimator::advance(const scene::Camera& prev, const scene::Camera& cur,
                                               const std::vector<glm::mat4>& prev_models,
                                               const std::vector<glm::mat4>& cur_models) {
    Step st;
    const glm::mat4 identity(1.0f);
    for (std::size_t k = 0; k < objects_; ++k) {
        // Project the samples once; the fit and the three slidings all use those positions.
        const SampleMatch m =
            match_samples(samples_, static_cast<std::uint32_t>(k), prev, cur, width_, height_, 3.0,
                          k < prev_models.size() ? prev_models[k] : identity,
                          k < cur_models.size() ? cur_models[k] : identity, style_.weights);
        int used = 0;
        const Similarity fit = fit_object(m, &used);
        Similarity flat = fit;
        if (std::abs(flat.z) > 0) flat.z /= std::abs(flat.z);
        st.used.push_back(used);
        st.screen.push_back(sliding_of(m.strict, Similarity{}));
        st.no_scale.push_back(sliding_of(m.strict, flat));
        st.tracked.push_back(style_.tracking == Tracking::Screen    ? st.screen.back()
                             : style_.tracking == Tracking::NoScale ? st.no_scale.back()
                                                                    : sliding_of(m.strict, fit));
        if (style_.tracking == Tracking::Similarity) frames_[k].update(fit);
        if (style_.tracking == Tracking::NoScale) frames_[k].update(flat);
    }
    return st;
}

namespace {

//! The tone the marks follow, as a table of n·l (x, the toon ramp's texels) and |n·v| (y, 64
//! rows from 0 to 1): the ramp's luminance as it is seen (through the sRGB transfer curve),
//! raised to the tone gamma, then lightened by the virtual back light, tone + (1 − tone) ·
//! strength · (1 − n·v)^power — once per texel here, not per fragment.
void tone_table(const image::Image& ramp, const PatternStyle& ps, image::Image& out) {
    constexpr int rows = 64;
    if (out.width() != ramp.width() || out.height() != rows) out = image::Image(ramp.width(), rows);
    for (int x = 0; x < ramp.width(); ++x) {
        const glm::vec4 c = ramp.at(x, ramp.height() / 2);
        const float lum = std::clamp(0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b, 0.0f, 1.0f);
        float tone = static_cast<float>(color::linear_to_srgb(static_cast<double>(lum)));
        if (ps.tone_gamma != 1.0f) tone = std::pow(tone, ps.tone_gamma);
        for (int y = 0; y < rows; ++y) {
            const float ndv = static_cast<float>(y) / (rows - 1);
            const float light = ps.backlight_strength * std::pow(1.0f - ndv, ps.backlight_power);
            const float t = tone + (1.0f - tone) * light;
            out.at(x, y) = glm::vec4(t, t, t, 1.0f);
        }
    }
}

//! The halftone screen's response, for the tone-corrected morph of its level of detail (ch.
//! 4.3.3): texel (i, j) of 256 × 33 holds, for tone x = i/255 and transition t = j/32, the
//! thresholds of the two layers (red: the pattern at its scale, green: at half its size) such
//! that layer a covers 1 − (1 − C)^(1−t) of the page and layer b 1 − (1 − C)^t, C being what
//! the screen covers at x alone; coverage and quantiles of h = 0.5 + 0.2 (sin 2πu + sin 2πv)
//! from 512² samples of one period.
image::Image halftone_lut() {
    constexpr int n = 512, tones = 256, steps = 33;
    std::vector<float> h;
    h.reserve(n * n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const double a = 2.0 * M_PI * (x + 0.5) / n, b = 2.0 * M_PI * (y + 0.5) / n;
            h.push_back(static_cast<float>(0.5 + 0.2 * (std::sin(a) + std::sin(b))));
        }
    std::sort(h.begin(), h.end());
    auto coverage = [&](double threshold) {  // the fraction of the period with h > threshold
        const auto above = h.end() - std::upper_bound(h.begin(), h.end(), threshold);
        return static_cast<double>(above) / static_cast<double>(h.size());
    };
    auto threshold = [&](double c) {  // the threshold leaving a fraction c above it
        const auto k = static_cast<std::size_t>(
            std::clamp<double>(std::round((1.0 - c) * (h.size() - 1)), 0, h.size() - 1));
        return h[k];
    };
    image::Image lut(tones, steps);
    for (int j = 0; j < steps; ++j) {
        const double t = static_cast<double>(j) / (steps - 1);
        for (int i = 0; i < tones; ++i) {
            const double c = coverage(static_cast<double>(i) / (tones - 1));
            const double ca = 1.0 - std::pow(1.0 - c, 1.0 - t), cb = 1.0 - std::pow(1.0 - c, t);
            lut.at(i, j) = glm::vec4(threshold(ca), threshold(cb), 0.0f, 1.0f);
        }
    }
    return lut;
}

}  // namespace

PatternRenderer::PatternRenderer(PatternKind kind) : kind_(kind) {
    if (kind == PatternKind::Halftone) {
        static const image::Image lut = halftone_lut();  // the screen's: the same for all
        halftone_lut_ = std::make_unique<gl::Texture2D>(lut);
    }
    // The common one, compiled now (shader errors show up here).
    program_for(false, false, false, kind == PatternKind::Hatching ? 2 : 0, 0);
}

gl::Program& PatternRenderer::program_for(bool blend, bool grain, bool reference, int layers,
                                          int material) {
    const int key =
        (blend ? 1 : 0) + (grain ? 2 : 0) + (reference ? 4 : 0) + 8 * layers + 128 * material;
    auto it = programs_.find(key);
    if (it == programs_.end())
        it = programs_
                 .emplace(
                     key,
                     gl::Program({"mesh.vert", "pattern.frag"}, gl::embedded_shader_sources(),
                                 fmt::format("#define PATTERN_KIND {}\n#define "
                                             "PATTERN_BLEND {}\n#define PATTERN_GRAIN "
                                             "{}\n#define PATTERN_REFERENCE {}\n"
                                             "#define PATTERN_LAYERS {}\n#define PATTERN_FRAMES 1\n"
                                             "#define MATERIAL_COLOR {}\n",
                                             static_cast<int>(kind_), blend ? 1 : 0, grain ? 1 : 0,
                                             reference ? 1 : 0, layers, material)))
                 .first;
    return it->second;
}

PatternRenderer::~PatternRenderer() {
    if (frames_buffer_ != 0) glDeleteBuffers(1, &frames_buffer_);
}

void PatternRenderer::set_poses(const std::vector<glm::mat4>& current,
                                const std::vector<glm::mat4>& previous) {
    poses_.set(current, previous);
    models_ = current;
    prev_models_ = previous;
    if (ref_toon_) ref_toon_->poses().set(current, previous);
    if (ref_xtoon_) ref_xtoon_->poses().set(current, previous);
}

void PatternRenderer::set_reference_mesh(const mesh::TriangleMesh& mesh, const PatternStyle& ps) {
    if (!ps.shading || ps.shading->shading != "xtoon") return;
    ref_xstyle_ = xtoon_from_style(*ps.shading);
    ref_xtoon_ = std::make_unique<XToonRenderer>();
    ref_xtoon_->set_mesh(mesh, ref_xstyle_);
    ref_xtoon_->poses().set(models_, prev_models_);
}

unsigned PatternRenderer::draw_reference(const gl::MeshBuffer& mesh, const scene::Camera& cam,
                                         const scene::Style& style, const PatternStyle& ps,
                                         int width, int height) {
    // The reference in the style's light, one sample a pixel (the marks antialias themselves).
    scene::Style sh = ps.shading ? *ps.shading : style;
    if (!ps.shading) sh.shading = "toon";  // the style's own toon section: ps.tone
    // The materials are in the reference when it is the surface (else on the paper only: the
    // tone stays the shading's).
    if (ps.surface != PatternSurface::Shading)
        sh.color = scene::ColorSource::Style;
    else if (style.color != scene::ColorSource::Style)
        sh.color = style.color;
    sh.samples = 1;
    sh.lights = style.lights;
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    const glm::mat4 vp = cam.projection(aspect) * cam.view();
    if (sh.shading == "xtoon") {
        if (!ref_xtoon_)
            throw InputError("an X-Toon tone reference needs its mesh (set_reference_mesh)");
        ref_xtoon_->draw(cam, sh, ref_xstyle_, width, height,
                         ref_prev_vp_ ? &*ref_prev_vp_ : nullptr);
        ref_prev_vp_ = vp;
        return ref_xtoon_->target().texture(0);
    }
    if (!ref_toon_) {
        ref_toon_ = std::make_unique<ToonRenderer>();
        ref_toon_->poses().set(models_, prev_models_);
    }
    ref_toon_->draw(mesh, cam, sh, ps.shading ? ps.shading_toon : ps.tone, width, height);
    return ref_toon_->target().texture(0);
}

image::Image PatternRenderer::render(const gl::MeshBuffer& mesh, const scene::Camera& cam,
                                     const scene::Style& style, const PatternStyle& ps,
                                     const std::vector<PatternFrame>& frames, int width,
                                     int height) {
    draw(mesh, cam, style, ps, frames, width, height);
    return frame_.resolved().read(0);
}

void PatternRenderer::draw(const gl::MeshBuffer& mesh, const scene::Camera& cam,
                           const scene::Style& style, const PatternStyle& ps,
                           const std::vector<PatternFrame>& frames, int width, int height) {
    // The tone reference first (its own framebuffer), then the marks that read it.
    const unsigned reference =
        ps.needs_reference() ? draw_reference(mesh, cam, style, ps, width, height) : 0;
    frame_.begin(width, height, style.samples, style.background);
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    bool blending = false;
    // The frames, two vec4 per object, in a shader storage buffer (any number of objects).
    std::vector<glm::vec4> packed;
    const std::size_t count = std::max<std::size_t>(1, frames.size());
    for (std::size_t k = 0; k < count; ++k) {
        const PatternFrame f = k < frames.size() ? frames[k] : PatternFrame{};
        // The pattern at its folded scale: the frame's axes scaled back by folded / s.
        const LodBlend lod = lod_blend(f.scale, ps.lod_s0, ps.lod_s1);
        const double back = lod.folded / f.scale;
        packed.emplace_back(glm::vec2(f.o), glm::vec2(f.u * back));
        packed.emplace_back(glm::vec2(f.v * back), static_cast<float>(lod.t), 0.0f);
        blending = blending || (lod.t > 0.0 && lod.t < 1.0);
    }
    // Only a frame with an object in a level-of-detail transition needs the two-layer program.
    // The paper effect on halftone and hatching needs the grain (paper always has it); a tone
    // reference, the program that reads it (a quarter of the fragment's time on llvmpipe when
    // built in and left unused).
    // The materials colour the paper here; a shaded surface has them from its reference.
    const int material = ps.surface == PatternSurface::Paper ? static_cast<int>(style.color) : 0;
    gl::Program& program = program_for(
        blending, kind_ != PatternKind::Paper && ps.paper_contrast > 0.0f, reference != 0,
        kind_ == PatternKind::Hatching ? static_cast<int>(ps.hatching.size()) : 0, material);
    program.use();
    if (material != 0)
        bind_materials(program, mesh, color::luminance(ps.paper.r, ps.paper.g, ps.paper.b));
    set_view_and_lights(program, cam, style, aspect);
    poses_.bind(program);
    const image::Image& ramp = ps.tone.ramp.empty() ? ToonShading::default_ramp() : ps.tone.ramp;
    // The table depends on the ramp, the gamma and the back light only: made again (and
    // uploaded) when one of them changes, not every frame.
    if (!ramp_ || !tone_key_.same(ramp, ps)) {
        tone_table(ramp, ps, tone_);
        gl::upload_image(ramp_, tone_);
        tone_key_ = ToneKey{ramp, ps.tone_gamma, ps.backlight_power, ps.backlight_strength};
    }
    ramp_->bind(0);
    program.set("u_ramp", 0);
    const bool textured = !ps.paper_texture.empty();
    if (textured && (!grain_ || grain_source_ != &ps.paper_texture)) {
        grain_ = std::make_unique<gl::Texture2D>(ps.paper_texture, gl::Texture2D::Filter::Linear,
                                                 gl::Texture2D::Wrap::Repeat);
        grain_source_ = &ps.paper_texture;
    }
    if (textured) grain_->bind(1);
    program.set("u_grain", 1);
    program.set("u_use_grain", textured ? 1 : 0);
    if (halftone_lut_) halftone_lut_->bind(2);
    program.set("u_halftone_lut", 2);
    if (frames_buffer_ == 0) glCreateBuffers(1, &frames_buffer_);
    glNamedBufferData(frames_buffer_, static_cast<GLsizeiptr>(packed.size() * sizeof(glm::vec4)),
                      packed.data(), GL_DYNAMIC_DRAW);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, frames_buffer_);
    program.set("u_frame_count", static_cast<int>(count));
    program.set("u_height", static_cast<float>(height));
    program.set("u_ink", ps.ink);
    program.set("u_paper", ps.paper);
    program.set("u_edge", ps.edge);
    // Hatching layers: per layer the lines' normal in uv and 1 / spacing, the width, the tones
    // (begin, and the gain 1 / (begin − full)) and the ink, premultiplied.
    std::vector<glm::vec4> dir, tone, ink;
    for (const HatchLayer& h : ps.hatching) {
        // Exact zeros at multiples of 90° (lines of constant u or v, as the legacy layers).
        const double a = glm::radians(static_cast<double>(h.angle_deg));
        auto exact = [](double x) { return static_cast<float>(std::abs(x) < 1e-9 ? 0.0 : x); };
        dir.emplace_back(exact(-std::sin(a)), exact(std::cos(a)), 1.0f / h.spacing, h.width);
        tone.emplace_back(h.tone_begin, 1.0f / (h.tone_begin - h.tone_full), 0.0f, 0.0f);
        ink.emplace_back(glm::vec3(h.ink) * h.ink.a, h.ink.a);
    }
    if (!ps.hatching.empty()) {
        program.set_array("u_hatch_dir", dir);
        program.set_array("u_hatch_tone", tone);
        program.set_array("u_hatch_ink", ink);
    }
    program.set("u_paper_contrast", ps.paper_contrast);
    if (reference != 0) glBindTextureUnit(3, reference);
    program.set("u_reference", 3);
    program.set("u_tone_source", ps.shading ? 1 : 0);
    // The reference's background as its target holds it (the clear colour).
    program.set("u_reference_background", ps.shading ? ps.shading->background : style.background);
    program.set("u_surface_shading", ps.surface == PatternSurface::Shading ? 1 : 0);
    program.set("u_multiply", ps.blend == InkBlend::Multiply ? 1 : 0);
    program.set("u_tone_gamma", ps.tone_gamma);
    program.set("u_backlight", glm::vec2(ps.backlight_power, ps.backlight_strength));
    program.set("u_grain_scale",
                ps.kind == PatternKind::Paper ? 1.0f : ps.period / ps.grain_period);
    mesh.draw();
    frame_.end();
}

}  // namespace depict::render
