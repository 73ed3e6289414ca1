#pragma once
//! \file What every renderer's frame needs, written once: the colour/depth targets (multisampled
//! when the style asks, resolved for reading) and the camera and light uniforms of
//! shaders/mesh.vert-style programs with shaders/common/lighting.glsl.

#include <memory>
#include <vector>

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
    //! \brief Passes (render/passes.h): `count` more RGBA16F targets after the picture's, for
    //! the shaders' outputs 1, 2, …, cleared to transparent black (0: none, as by default).
    void set_extra_targets(int count);
    int extra_targets() const { return extra_; }
    //! \brief Between begin() and end(): resolve and read target `index` into `into`, clear it
    //! to transparent black and bind the frame again (a layer drawn alone, then the next).
    void read_and_clear(int index, image::Image& into);

  private:
    std::unique_ptr<gl::Framebuffer> msaa_, resolved_;
    int samples_ = 0, extra_ = 0;
};

//! \brief Objects moving on their own (scene/object_motion.h) for programs that include
//! shaders/common/objects.glsl: per object this frame's and the previous frame's model matrix,
//! in a shader storage buffer (binding 1). Empty: every object stays where the mesh has it.
class ObjectPoses {
  public:
    ObjectPoses() = default;
    ~ObjectPoses();
    ObjectPoses(const ObjectPoses&) = delete;
    ObjectPoses& operator=(const ObjectPoses&) = delete;
    //! \brief This frame's models and the previous frame's (the same count, or `previous`
    //! empty: no motion since then). Both empty: no poses.
    void set(const std::vector<glm::mat4>& current, const std::vector<glm::mat4>& previous = {});
    void clear() { count_ = 0; }
    bool empty() const { return count_ == 0; }
    //! \brief Set u_object_count on the (used) program and bind the buffer.
    void bind(gl::Program& program) const;

  private:
    unsigned buffer_ = 0;
    int count_ = 0;
};

//! \brief Set u_model_view, u_normal_matrix, u_projection and the lights (u_light_count,
//! u_light[], u_light_color[], view space, at most 8) for `cam` and `style`.
void set_view_and_lights(gl::Program& program, const scene::Camera& cam, const scene::Style& style,
                         float aspect);

}  // namespace depict::render
