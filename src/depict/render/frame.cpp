#include "depict/render/frame.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <glm/gtc/matrix_inverse.hpp>

#include "depict/core/check.h"

namespace depict::render {

gl::Framebuffer& FrameTargets::begin(int width, int height, int samples,
                                     const glm::vec4& background) {
    const auto targets = static_cast<std::size_t>(1 + extra_);
    if (!resolved_ || resolved_->width() != width || resolved_->height() != height ||
        samples_ != samples || resolved_->target_count() != targets) {
        samples_ = samples;
        msaa_.reset();
        // Half floats: linear light with 10 mantissa bits is finer than any 8-bit sRGB step, and
        // halves the memory traffic of the multisampled target.
        const std::vector<unsigned> formats(targets, GL_RGBA16F);
        resolved_ = std::make_unique<gl::Framebuffer>(width, height, formats);
        if (samples > 1)
            msaa_ = std::make_unique<gl::Framebuffer>(width, height, formats, true, samples);
    }
    gl::Framebuffer& target = msaa_ ? *msaa_ : *resolved_;
    target.bind();
    target.clear(0, background);
    for (int i = 1; i < 1 + extra_; ++i) target.clear(i, glm::vec4(0.0f));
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

void FrameTargets::set_extra_targets(int count) { extra_ = std::max(0, count); }

void FrameTargets::read_and_clear(int index, image::Image& into) {
    if (msaa_) msaa_->resolve(*resolved_);
    resolved_->read_into(index, into);
    gl::Framebuffer& target = msaa_ ? *msaa_ : *resolved_;
    target.clear(index, glm::vec4(0.0f));
    target.bind();
}

void set_view_and_lights(gl::Program& program, const scene::Camera& cam, const scene::Style& style,
                         float aspect) {
    const glm::mat4 view = cam.view();
    program.set("u_model_view", view);
    program.set("u_normal_matrix", glm::mat3(glm::inverseTranspose(view)));
    program.set("u_projection", cam.projection(aspect));
    const int count = static_cast<int>(std::min<std::size_t>(style.lights.size(), 8));
    std::vector<glm::vec4> lights, colors, spots;
    for (int i = 0; i < count; ++i) {
        const auto& l = style.lights[static_cast<std::size_t>(i)];
        lights.push_back(scene::view_space(l, cam));
        float inner = 0.0f;
        spots.push_back(scene::view_space_spot(l, cam, &inner));
        // The colour's alpha carries the spot's inner cosine (where its fade ends).
        colors.emplace_back(l.color * l.intensity, inner);
    }
    program.set("u_light_count", count);
    program.set_array("u_light", lights);
    program.set_array("u_light_color", colors);
    program.set_array("u_light_spot", spots);
}

ObjectPoses::~ObjectPoses() {
    if (buffer_ != 0) glDeleteBuffers(1, &buffer_);
}

void ObjectPoses::set(const std::vector<glm::mat4>& current,
                      const std::vector<glm::mat4>& previous) {
    DEPICT_CHECK(previous.empty() || previous.size() == current.size());
    count_ = static_cast<int>(current.size());
    if (count_ == 0) return;
    std::vector<glm::mat4> packed;
    packed.reserve(2 * current.size());
    for (std::size_t k = 0; k < current.size(); ++k) {
        packed.push_back(current[k]);
        packed.push_back(previous.empty() ? current[k] : previous[k]);
    }
    if (buffer_ == 0) glCreateBuffers(1, &buffer_);
    glNamedBufferData(buffer_, static_cast<GLsizeiptr>(packed.size() * sizeof(glm::mat4)),
                      packed.data(), GL_DYNAMIC_DRAW);
}

void ObjectPoses::bind(gl::Program& program) const {
    program.set("u_object_count", count_);
    if (count_ > 0) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, buffer_);
}

}  // namespace depict::render
