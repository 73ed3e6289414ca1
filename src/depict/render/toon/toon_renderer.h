#pragma once
//! \file The first renderer: Lambert and classic toon shading of a mesh, per fragment.

#include <map>
#include <memory>

#include "depict/gl/framebuffer.h"
#include "depict/gl/mesh_buffer.h"
#include "depict/gl/program.h"
#include "depict/gl/texture.h"
#include "depict/image/image.h"
#include "depict/render/frame.h"
#include "depict/scene/camera.h"
#include "depict/scene/style.h"

namespace depict::render {

//! \brief Parameters of the `toon` and `lambert` sections of a style document.
struct ToonShading {
    enum class Mode { Lambert = 0, Toon = 1, Phong = 2 } mode = Mode::Toon;  //!< toon.frag's codes
    image::Image ramp;                             //!< 1D toon texture (N×1), linear RGBA
    glm::vec4 base_color{0.8f, 0.8f, 0.8f, 1.0f};  //!< Lambert albedo, linear
    float ambient = 0.1f;                          //!< Lambert ambient term in [0, 1]
    float specular = 0.5f;                         //!< Phong: the highlight's strength, [0, 4]
    float shininess = 32.0f;                       //!< Phong: the exponent of (r·v), [1, 1000]

    //! \brief The default cel ramp: three bands of one hue.
    static const image::Image& default_ramp();
};

//! \brief Read the shading parameters from a style: `shading`, and the sections
//!   "toon":    {"ramp": [colours], "thresholds": [...], "smooth": 0, "texture": "file.png"}
//!   "lambert": {"color": "#rrggbb", "ambient": 0.1}
//!   "phong":   {"color": "#rrggbb", "ambient": 0.1, "specular": 0.5, "shininess": 32} — Lambert
//!              plus Phong's highlight (r·v)^shininess, r the light reflected about n
//! \throw InputError with the JSON path of a bad value.
ToonShading toon_shading_from_style(const scene::Style& style);

//! \brief The style named at `key` of `r` (a preset or a file beside the document) as the
//! source of another renderer's colour or tone: a toon, lambert, phong or xtoon style (the
//! painterly strokes' colour, the dynamic patterns' tone reference). \throw InputError at the
//! key's JSON path.
scene::Style shading_style_at(const scene::StyleReader& r, const char* key);

//! \brief Bind `mesh`'s materials for `program` (common/material.glsl), `style_peak` the
//! luminance of the style's lightest colour (ColorSource::Material divides by it).
void bind_materials(gl::Program& program, const gl::MeshBuffer& mesh, float style_peak);
//! \brief The largest luminance of `img`'s pixels.
float luminance_peak(const image::Image& img);

class ToonRenderer {
  public:
    //! \brief Compile the toon program (the others when first drawn); a GL context must be
    //! current.
    ToonRenderer();

    //! \brief Render `mesh` seen by `cam` into a width×height image (linear RGBA).
    image::Image render(const gl::MeshBuffer& mesh, const scene::Camera& cam,
                        const scene::Style& style, const ToonShading& shading, int width,
                        int height);
    //! \brief Draw into the renderer's own framebuffer without reading it back (for the
    //! viewer and benchmarks); target() then holds the picture.
    void draw(const gl::MeshBuffer& mesh, const scene::Camera& cam, const scene::Style& style,
              const ToonShading& shading, int width, int height);
    //! \brief The single-sampled framebuffer of the last draw().
    gl::Framebuffer& target() { return frame_.resolved(); }
    //! \brief Objects moving on their own: set per frame (empty: none move).
    ObjectPoses& poses() { return poses_; }
    //! \brief Passes (render/passes.h): draw the surface over nothing beside the picture;
    //! read_pass(1, …) reads the last frame's (premultiplied).
    void set_passes(bool on) { frame_.set_extra_targets(on ? 1 : 0); }
    void read_pass(int k, image::Image& into) { frame_.resolved().read_into(k, into); }

  private:
    //! The program of a mode, compiled when first needed (toon's in the constructor).
    gl::Program& program_for(ToonShading::Mode mode, scene::ColorSource color, bool spots);
    std::map<int, gl::Program> programs_;
    FrameTargets frame_;
    ObjectPoses poses_;
    std::unique_ptr<gl::Texture2D> ramp_;  //!< reused: re-creating textures stalls the pipeline
};

}  // namespace depict::render
