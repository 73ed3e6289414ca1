#pragma once
//! \file What every renderer's frame needs, written once: the colour/depth targets (multisampled
//! when the style asks, resolved for reading) and the camera and light uniforms of
//! shaders/mesh.vert-style programs with shaders/common/lighting.glsl.

#include <memory>

#include "depict/gl/framebuffer.h"
#include "depict/gl/program.h"
#include "depict/scene/camera.h"
#include "depict/scene/style.h"

namespace depict::render {

class FrameTargets {
  public:
    //! \brief Bind a width×height target with `samples` MSAA samples (reallocated only when
    //! these change), cleared to `background` and depth 1, depth test on, culling off.
    gl::Framebuffer& begin(int width, int height, int samples, const glm::vec4& background);
    //! \brief Resolve the multisampled target into resolved() and unbind.
    void end();
    //! \brief The single-sampled RGBA16F target holding the last frame.
    gl::Framebuffer& resolved() { return *resolved_; }

  private:
    std::unique_ptr<gl::Framebuffer> msaa_, resolved_;
    int samples_ = 0;
};

//! \brief Set u_model_view, u_normal_matrix, u_projection and the lights (u_light_count,
//! u_light[], u_light_color[], view space, at most 8) for `cam` and `style`.
void set_view_and_lights(gl::Program& program, const scene::Camera& cam, const scene::Style& style,
                         float aspect);

}  // namespace depict::render
