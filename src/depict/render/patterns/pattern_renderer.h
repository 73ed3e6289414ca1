#pragma once
//! \file Dynamic 2D patterns rendered (thesis ch. 4.3): halftone, parallel hatching and paper
//! over the toon tone, in a pattern frame per object that follows the object's apparent motion
//! (pattern_frame.h), with the level-of-detail blend and a virtual back light.
//!
//! Style: {"renderer": "halftone"|"hatching"|"paper", "toon": {…the tone…}, "pattern": {
//!   "period": 8 (pixels), "angle": 0 (degrees), "ink": "#1a1a1a", "paper": "#ffffff",
//!   "edge": 0.1 (halftone antialiasing e), "layers": 1|2 (hatching), "paper_contrast": 0.5,
//!   "tone_gamma": 1, "backlight": {"power": 3, "strength": 0.8}, "lod": {"s0": 1.3, "s1": 1.7},
//!   "samples": 300 (surface samples per object), "tracking": "similarity"|"no-scale"|"screen",
//!   "weights": "none"|"facing"|"projected-area" (how the fit weighs the samples),
//!   "paper_contrast": the paper effect (paper: 0.5 by default; halftone and hatching: their
//!   marks' opacity remapped by the grain, 0 to 1, default 0),
//!   "texture": "grain.png" (the grain from a picture's luminance, one tile per period),
//!   "lines": {"kinds": "silhouette", "width": 1.5, "color": "#1a1a1a"}} — lines extracted from
//!   the mesh (render/lines) drawn over the pattern as strokes.

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "depict/gl/mesh_buffer.h"
#include "depict/gl/program.h"
#include "depict/gl/texture.h"
#include "depict/image/image.h"
#include "depict/render/frame.h"
#include "depict/render/patterns/pattern_frame.h"
#include "depict/render/toon/toon_renderer.h"
#include "depict/render/toon/xtoon.h"

namespace depict::render {

enum class PatternKind { Halftone, Hatching, Paper };
//! What lies under the marks: the paper's flat colour, or the tone reference's colours (the
//! shaded object, ink over it).
enum class PatternSurface { Paper, Shading };
//! How the ink lies on that surface: over it (its own colour), or multiplied with it.
enum class InkBlend { Normal, Multiply };
enum class Tracking { Similarity, NoScale, Screen };

//! \brief One layer of hatching lines (thesis ch. 4.3.2): lines at `angle_deg` in the pattern
//! frame (0: lines of constant v, along u), `spacing` periods apart, in `ink`; a line's width
//! grows from nothing at tone `tone_begin` to `width` of the spacing at `tone_full`.
struct HatchLayer {
    float angle_deg = 0.0f, spacing = 1.0f, width = 1.0f;
    float tone_begin = 1.0f, tone_full = 0.0f;
    glm::vec4 ink{0.02f, 0.02f, 0.02f, 1.0f};
};

struct PatternStyle {
    PatternKind kind = PatternKind::Halftone;
    ToonShading tone;  //!< the tone reference: the toon shading's luminance
    float period = 8.0f, angle_deg = 0.0f;
    glm::vec4 ink{0.02f, 0.02f, 0.02f, 1.0f}, paper{1.0f};
    float edge = 0.1f, backlight_power = 3.0f, backlight_strength = 0.8f;
    int layers = 1;
    //! Hatching: the layers, in drawing order ("hatching": [...], or `layers` 1 — one layer —
    //! and 2 — a crossing layer in the dark half of the tones).
    std::vector<HatchLayer> hatching;
    float paper_contrast = 0.5f, tone_gamma = 1.0f;
    float grain_period = 48.0f;  //!< halftone, hatching: the paper effect's grain, pixels
    //! The tone reference (ch. 4.3: "a simple grey-scale rendering of the scene produced in an
    //! initial rendering pass"): `pattern.shading`, a toon, lambert, phong or xtoon style drawn
    //! first each frame, its luminance the tone. Empty: the style's own toon section, looked up
    //! per fragment (the same tone, no extra draw).
    std::optional<scene::Style> shading;
    ToonShading shading_toon;  //!< its shading, when it is a toon, lambert or phong style
    PatternSurface surface = PatternSurface::Paper;
    InkBlend blend = InkBlend::Normal;
    //! Whether the marks need the reference drawn first (a shading, or its colours under them).
    bool needs_reference() const { return shading || surface == PatternSurface::Shading; }
    double lod_s0 = 1.3, lod_s1 = 1.7;
    int samples = 300;
    Tracking tracking = Tracking::Similarity;
    SampleWeights weights = SampleWeights::None;  //!< "weights": "none"|"facing"|"projected-area"
    //! Lines drawn over the pattern ("lines": {"kinds": "silhouette", "width": 1.5, "color"}):
    //! 0 for none, else a mask of render/lines kinds.
    image::Image paper_texture;  //!< paper: a grain from a PNG (luminance), tiled in uv; empty:
                                 //!< the procedural grain
    unsigned line_kinds = 0;
    float line_width = 1.5f;
    glm::vec4 line_color{0.02f, 0.02f, 0.02f, 1.0f};
};

//! \throw InputError with the JSON path of a bad value.
PatternStyle pattern_from_style(const scene::Style& style);
bool is_pattern_renderer(const std::string& shading);

//! \brief Per-object pattern frames along an animation.
class PatternAnimator {
  public:
    //! `first_models`: the objects' model matrices in the first frame (empty: none).
    PatternAnimator(const mesh::TriangleMesh& m, const PatternStyle& s, const scene::Camera& first,
                    int width, int height, std::uint64_t seed = 1,
                    const std::vector<glm::mat4>& first_models = {});
    //! \brief Move the frames from `prev` to `cur`; returns, per object, the sliding of the
    //! pattern as tracked, and of the two baselines (a screen-fixed pattern, a fit without
    //! scale) for the report.
    struct Step {
        std::vector<Sliding> tracked, screen, no_scale;
        std::vector<int> used;
    };
    //! `prev_models` and `cur_models`: per object its model matrix in each frame (objects
    //! moving on their own); empty: the objects stay.
    Step advance(const scene::Camera& prev, const scene::Camera& cur,
                 const std::vector<glm::mat4>& prev_models = {},
                 const std::vector<glm::mat4>& cur_models = {});
    const std::vector<PatternFrame>& frames() const { return frames_; }
    //! \brief Put the frames where a saved state had them. \throw InputError (the count).
    void restore(std::vector<PatternFrame> frames);
    std::size_t sample_count() const { return samples_.size(); }

  private:
    PatternStyle style_;
    int width_, height_;
    std::size_t objects_;
    std::vector<SurfaceSample> samples_;
    std::vector<PatternFrame> frames_;
};

class PatternRenderer {
  public:
    explicit PatternRenderer(PatternKind kind);
    ~PatternRenderer();
    PatternRenderer(const PatternRenderer&) = delete;
    PatternRenderer& operator=(const PatternRenderer&) = delete;
    image::Image render(const gl::MeshBuffer& mesh, const scene::Camera& cam,
                        const scene::Style& style, const PatternStyle& ps,
                        const std::vector<PatternFrame>& frames, int width, int height);
    void draw(const gl::MeshBuffer& mesh, const scene::Camera& cam, const scene::Style& style,
              const PatternStyle& ps, const std::vector<PatternFrame>& frames, int width,
              int height);
    gl::Framebuffer& target() { return frame_.resolved(); }
    //! \brief Objects moving on their own: set per frame (empty: none move) — for the marks
    //! and the tone reference.
    void set_poses(const std::vector<glm::mat4>& current,
                   const std::vector<glm::mat4>& previous = {});
    //! \brief The mesh an X-Toon tone reference needs for its maps (ps.shading an xtoon
    //! style): call before the first draw. Toon, Lambert and Phong references need nothing.
    void set_reference_mesh(const mesh::TriangleMesh& mesh, const PatternStyle& ps);
    //! \brief Passes (render/passes.h): draw beside the picture the paper (1), the marks (2),
    //! both premultiplied, and the tone reference (3); read_pass(k, …) reads the last frame's.
    void set_passes(bool on) { frame_.set_extra_targets(on ? 3 : 0); }
    void read_pass(int k, image::Image& into) { frame_.resolved().read_into(k, into); }

  private:
    //! The program for a frame: in a level-of-detail transition or not, with the paper grain or
    //! not, reading a tone reference or not, the number of hatching layers (0 otherwise), and the
    //! paper's colour source (scene::ColorSource, 0 when the surface is not the paper).
    gl::Program& program_for(bool blend, bool grain, bool reference, int layers, int material);
    PatternKind kind_;
    std::map<int, gl::Program> programs_;
    ObjectPoses poses_;
    FrameTargets frame_;
    std::unique_ptr<gl::Texture2D> ramp_, grain_, halftone_lut_;
    image::Image tone_;  //!< the tone per ramp texel (uploaded as ramp_)
    //! What tone_ was made from: the ramp and the style's gamma and back light.
    struct ToneKey {
        image::Image ramp;
        float gamma = 0, power = 0, strength = 0;
        bool same(const image::Image& r, const PatternStyle& ps) const {
            return ramp.width() == r.width() && ramp.height() == r.height() &&
                   ramp.pixels() == r.pixels() && gamma == ps.tone_gamma &&
                   power == ps.backlight_power && strength == ps.backlight_strength;
        }
    };
    ToneKey tone_key_;
    const image::Image* grain_source_ = nullptr;
    unsigned frames_buffer_ = 0;  //!< the per-object frames (shader storage buffer)
    //! The tone reference's renderer (PatternStyle::needs_reference), made when first needed.
    unsigned draw_reference(const gl::MeshBuffer& mesh, const scene::Camera& cam,
                            const scene::Style& style, const PatternStyle& ps, int width,
                            int height);
    std::unique_ptr<ToonRenderer> ref_toon_;
    std::unique_ptr<XToonRenderer> ref_xtoon_;
    XToonStyle ref_xstyle_;
    std::optional<glm::mat4> ref_prev_vp_;  //!< X-Toon's motion map: last frame's projection
    std::vector<glm::mat4> models_, prev_models_;
};

}  // namespace depict::render
