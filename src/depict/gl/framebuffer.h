#pragma once
//! \file Framebuffers with several colour targets (the G-buffer) and a depth buffer,
//! optionally multisampled, with readback to Image.

#include <cstdint>
#include <vector>

#include "depict/gl/texture.h"
#include "depict/image/image.h"

namespace depict::gl {

class Framebuffer {
  public:
    //! \brief `formats` lists the colour targets' sized formats (GL_RGBA32F, GL_RGBA16F, GL_R32F,
    //! …), bound to fragment outputs 0, 1, … in order. samples > 1 makes a multisampled
    //! framebuffer (resolve() it into a single-sampled one to read it).
    Framebuffer(int width, int height, const std::vector<unsigned>& formats, bool depth = true,
                int samples = 1);
    ~Framebuffer();
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;

    //! \brief Bind for drawing, set the viewport, enable every colour target.
    void bind();
    //! \brief Clear colour target `index` to `value` (the depth buffer: clear_depth).
    void clear(int index, const glm::vec4& value);
    void clear_depth(float depth = 1.0f);
    //! \brief Resolve every colour target into `dst` (same size, single-sampled).
    void resolve(Framebuffer& dst) const;
    //! \brief Read colour target `index` into an image (top row first, y down).
    image::Image read(int index = 0) const;
    //! \brief The same into `img`, reusing its pixels when it has the size (no allocation:
    //! frame after frame of large pictures).
    void read_into(int index, image::Image& img) const;
    //! \brief Read the depth buffer (window depth in [0, 1], top row first). Single-sampled only.
    std::vector<float> read_depth() const;

    int width() const { return width_; }
    int height() const { return height_; }
    int samples() const { return samples_; }
    std::size_t target_count() const { return colors_.size(); }
    unsigned id() const { return fbo_; }
    //! \brief The texture of colour target `index` (single-sampled framebuffers only).
    unsigned texture(int index) const { return colors_[static_cast<std::size_t>(index)]; }

  private:
    int width_, height_, samples_;
    unsigned fbo_ = 0, depth_ = 0;
    std::vector<unsigned> colors_;
    std::vector<unsigned> formats_;
    // Readback staging, kept between reads (a large picture's pages are not zeroed anew).
    mutable std::vector<std::uint16_t> staging16_;
    mutable std::vector<glm::vec4> staging32_;
};

}  // namespace depict::gl
