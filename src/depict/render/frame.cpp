#include "depict/render/frame.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <glm/gtc/matrix_inverse.hpp>

namespace depict::render {

gl::Framebuffer& FrameTargets::begin(int width, int height, int samples,
                                     const glm::vec4& background) {
    if (!resolved_ || resolved_->width() != width || resolved_->height() != height ||
        samples_ != samples) {
        samples_ = samples;
        msaa_.reset();
        // Half floats: linear light with 10 mantissa bits is finer than any 8-bit sRGB step, and
        // halves the memory traffic of the multisampled target.
        resolved_ =
            std::make_unique<gl::Framebuffer>(width, height, std::vector<unsigned>{GL_RGBA16F});
        if (samples > 1)
            msaa_ = std::make_unique<gl::Framebuffer>(
                width, height, std::vector<unsigned>{GL_RGBA16F}, true, samples);
    }
    gl::Framebuffer& target = msaa_ ? *msaa_ : *resolved_;
    target.bind();
    target.clear(0, background);
    target.clear_depth();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    if (msaa_) glEnable(GL_MULTISAMPLE);
    return target;
}

void FrameTargets::end() {
    if (msaa_) msaa_->resolve(*resolved_);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void set_view_and_lights(gl::Program& program, const scene::Camera& cam, const scene::Style& style,
                         float aspect) {
    const glm::mat4 view = cam.view();
    program.set("u_model_view", view);
    program.set("u_normal_matrix", glm::mat3(glm::inverseTranspose(view)));
    program.set("u_projection", cam.projection(aspect));
    const int count = static_cast<int>(std::min<std::size_t>(style.lights.size(), 8));
    std::vector<glm::vec4> lights, colors;
    for (int i = 0; i < count; ++i) {
        const auto& l = style.lights[static_cast<std::size_t>(i)];
        lights.push_back(scene::view_space(l, cam));
        colors.emplace_back(l.color * l.intensity, 1.0f);
    }
    program.set("u_light_count", count);
    program.set_array("u_light", lights);
    program.set_array("u_light_color", colors);
}

}  // namespace depict::render
