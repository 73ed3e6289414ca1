#include "depict/gl/framebuffer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <glm/gtc/packing.hpp>

#include "depict/core/error.h"
#include "depict/core/parallel.h"
#include "depict/gl/context.h"

namespace depict::gl {

Framebuffer::Framebuffer(int width, int height, const std::vector<unsigned>& formats, bool depth,
                         int samples)
    : width_(width), height_(height), samples_(std::max(1, samples)), formats_(formats) {
    GLint max_size = 0, max_samples = 0, max_targets = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    glGetIntegerv(GL_MAX_COLOR_ATTACHMENTS, &max_targets);
    if (width <= 0 || height <= 0 || width > max_size || height > max_size)
        throw GlError("framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
                      " is outside 1.." + std::to_string(max_size));
    if (formats.empty() || static_cast<GLint>(formats.size()) > max_targets)
        throw GlError("framebuffer needs 1.." + std::to_string(max_targets) + " colour targets");
    samples_ = std::min(samples_, std::max(1, static_cast<int>(max_samples)));
    glCreateFramebuffers(1, &fbo_);
    colors_.resize(formats.size());
    std::vector<GLenum> draw;
    for (std::size_t i = 0; i < formats.size(); ++i) {
        auto attach = static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + i);
        if (samples_ > 1) {
            glCreateRenderbuffers(1, &colors_[i]);
            glNamedRenderbufferStorageMultisample(colors_[i], samples_, formats[i], width, height);
            glNamedFramebufferRenderbuffer(fbo_, attach, GL_RENDERBUFFER, colors_[i]);
        } else {
            glCreateTextures(GL_TEXTURE_2D, 1, &colors_[i]);
            glTextureStorage2D(colors_[i], 1, formats[i], width, height);
            glTextureParameteri(colors_[i], GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTextureParameteri(colors_[i], GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glNamedFramebufferTexture(fbo_, attach, colors_[i], 0);
        }
        draw.push_back(attach);
    }
    glNamedFramebufferDrawBuffers(fbo_, static_cast<GLsizei>(draw.size()), draw.data());
    if (depth) {
        glCreateRenderbuffers(1, &depth_);
        if (samples_ > 1)
            glNamedRenderbufferStorageMultisample(depth_, samples_, GL_DEPTH_COMPONENT32F, width,
                                                  height);
        else
            glNamedRenderbufferStorage(depth_, GL_DEPTH_COMPONENT32F, width, height);
        glNamedFramebufferRenderbuffer(fbo_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    }
    GLenum status = glCheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw GlError("framebuffer incomplete (status 0x" + std::to_string(status) + ")");
    check_error("creating a framebuffer");
}

Framebuffer::~Framebuffer() {
    if (samples_ > 1)
        glDeleteRenderbuffers(static_cast<GLsizei>(colors_.size()), colors_.data());
    else
        glDeleteTextures(static_cast<GLsizei>(colors_.size()), colors_.data());
    if (depth_) glDeleteRenderbuffers(1, &depth_);
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
}

void Framebuffer::bind() {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, width_, height_);
}

void Framebuffer::clear(int index, const glm::vec4& value) {
    glClearNamedFramebufferfv(fbo_, GL_COLOR, index, &value.x);
}
void Framebuffer::clear_depth(float depth) {
    if (depth_) glClearNamedFramebufferfv(fbo_, GL_DEPTH, 0, &depth);
}

void Framebuffer::resolve(Framebuffer& dst) const {
    if (dst.width_ != width_ || dst.height_ != height_ || dst.colors_.size() != colors_.size())
        throw GlError("resolve: framebuffers differ in size or targets");
    for (std::size_t i = 0; i < colors_.size(); ++i) {
        glNamedFramebufferReadBuffer(fbo_, static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + i));
        GLenum d = static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + i);
        glNamedFramebufferDrawBuffers(dst.fbo_, 1, &d);
        GLbitfield mask = GL_COLOR_BUFFER_BIT;
        if (i == 0 && depth_ && dst.depth_) mask |= GL_DEPTH_BUFFER_BIT;
        glBlitNamedFramebuffer(fbo_, dst.fbo_, 0, 0, width_, height_, 0, 0, width_, height_, mask,
                               GL_NEAREST);
    }
    std::vector<GLenum> all;
    for (std::size_t i = 0; i < dst.colors_.size(); ++i)
        all.push_back(static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + i));
    glNamedFramebufferDrawBuffers(dst.fbo_, static_cast<GLsizei>(all.size()), all.data());
    check_error("resolving a multisampled framebuffer");
}

namespace {
// Every half-float bit pattern as a float: converting a read-back RGBA16F target is a lookup.
const std::array<float, 65536>& half_table() {
    static const std::array<float, 65536> t = [] {
        std::array<float, 65536> out{};
        for (std::uint32_t i = 0; i < 65536; ++i)
            out[i] = glm::unpackHalf1x16(static_cast<std::uint16_t>(i));
        return out;
    }();
    return t;
}
}  // namespace

image::Image Framebuffer::read(int index) const {
    image::Image img;
    read_into(index, img);
    return img;
}

void Framebuffer::read_into(int index, image::Image& img) const {
    if (samples_ > 1) throw GlError("read: resolve a multisampled framebuffer first");
    if (img.width() != width_ || img.height() != height_) img = image::Image(width_, height_);
    const auto w = static_cast<std::size_t>(width_);
    const auto h = static_cast<std::size_t>(height_);
    glNamedFramebufferReadBuffer(fbo_, static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + index));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    // Read in the target's own format (drivers convert formats slowly, llvmpipe very slowly),
    // then convert and flip: OpenGL's rows go bottom-up, Image is top-down.
    if (formats_[static_cast<std::size_t>(index)] == GL_RGBA16F) {
        std::vector<std::uint16_t>& rows = staging16_;
        rows.resize(4 * w * h);
        glReadPixels(0, 0, width_, height_, GL_RGBA, GL_HALF_FLOAT, rows.data());
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
        check_error("reading a framebuffer back");
        const auto& t = half_table();
        parallel_for(
            0, h,
            [&](std::size_t y) {
                const std::uint16_t* src = rows.data() + 4 * (h - 1 - y) * w;
                glm::vec4* dst = img.data() + y * w;
                for (std::size_t x = 0; x < w; ++x, src += 4)
                    dst[x] = glm::vec4(t[src[0]], t[src[1]], t[src[2]], t[src[3]]);
            },
            16);
        return;
    }
    std::vector<glm::vec4>& rows = staging32_;
    rows.resize(w * h);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, rows.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    check_error("reading a framebuffer back");
    parallel_for(
        0, h,
        [&](std::size_t y) { std::copy_n(rows.data() + (h - 1 - y) * w, w, img.data() + y * w); },
        16);
}

std::vector<float> Framebuffer::read_depth() const {
    if (samples_ > 1 || !depth_) throw GlError("read_depth: needs a single-sampled depth buffer");
    std::vector<float> rows(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_));
    std::vector<float> out(rows.size());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glReadPixels(0, 0, width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, rows.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    check_error("reading depth back");
    const auto w = static_cast<std::size_t>(width_);
    for (int y = 0; y < height_; ++y)
        std::copy_n(rows.data() + static_cast<std::size_t>(height_ - 1 - y) * w, w,
                    out.data() + static_cast<std::size_t>(y) * w);
    return out;
}

}  // namespace depict::gl
