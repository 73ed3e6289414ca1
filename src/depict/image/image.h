#pragma once
//! \file The Image type: float RGBA in linear light, origin top-left, y down, straight
//! (not premultiplied) alpha. I/O converts to and from sRGB (image/io.h).

#include <cstddef>
#include <glm/vec4.hpp>
#include <vector>

#include "depict/core/memory.h"

namespace depict::image {

class Image {
  public:
    Image() = default;
    Image(int width, int height, glm::vec4 fill = glm::vec4(0, 0, 0, 1));

    int width() const { return width_; }
    int height() const { return height_; }
    bool empty() const { return width_ == 0 || height_ == 0; }
    std::size_t pixel_count() const { return pixels_.size(); }

    glm::vec4& at(int x, int y) { return pixels_[index(x, y)]; }
    const glm::vec4& at(int x, int y) const { return pixels_[index(x, y)]; }
    //! \brief Pixel with coordinates clamped to the image (edge extension).
    const glm::vec4& clamped(int x, int y) const;

    glm::vec4* data() { return pixels_.data(); }
    const glm::vec4* data() const { return pixels_.data(); }
    LargeVector<glm::vec4>& pixels() { return pixels_; }
    const LargeVector<glm::vec4>& pixels() const { return pixels_; }

    //! \brief Channels the source file had (1 grey, 2 grey+alpha, 3 RGB, 4 RGBA); 4 otherwise.
    int source_channels() const { return source_channels_; }
    void set_source_channels(int c) { source_channels_ = c; }
    //! \brief Bits per channel of the source file (8 or 16); 8 otherwise.
    int source_bits() const { return source_bits_; }
    void set_source_bits(int b) { source_bits_ = b; }

  private:
    std::size_t index(int x, int y) const {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
               static_cast<std::size_t>(x);
    }
    int width_ = 0, height_ = 0;
    int source_channels_ = 4, source_bits_ = 8;
    LargeVector<glm::vec4> pixels_;  // huge pages for large pictures (core/memory.h)
};

}  // namespace depict::image
