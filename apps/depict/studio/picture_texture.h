#pragma once
//! \file A picture as an 8-bit sRGB OpenGL texture for Dear ImGui to draw (the same encoding as
//! the PNG the CLI writes): the 3D view's frame, the palette tool's pictures.

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "depict/image/image.h"
#include "depict/image/io.h"

namespace depict::studio {

class PictureTexture {
  public:
    PictureTexture() = default;
    PictureTexture(const PictureTexture&) = delete;
    PictureTexture& operator=(const PictureTexture&) = delete;
    ~PictureTexture() {
        if (id_) glDeleteTextures(1, &id_);
    }
    void upload(const image::Image& img) {
        const int w = img.width(), h = img.height();
        bytes_.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
        for (std::size_t i = 0; i < img.pixels().size(); ++i) {
            const glm::vec4& p = img.pixels()[i];
            bytes_[4 * i + 0] = image::linear_to_srgb8(p.r);
            bytes_[4 * i + 1] = image::linear_to_srgb8(p.g);
            bytes_[4 * i + 2] = image::linear_to_srgb8(p.b);
            bytes_[4 * i + 3] =
                static_cast<unsigned char>(std::lround(std::clamp(p.a, 0.0f, 1.0f) * 255.0f));
        }
        if (!id_ || w != w_ || h != h_) {
            if (id_) glDeleteTextures(1, &id_);
            glCreateTextures(GL_TEXTURE_2D, 1, &id_);
            glTextureStorage2D(id_, 1, GL_RGBA8, w, h);
            glTextureParameteri(id_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glTextureParameteri(id_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            w_ = w;
            h_ = h;
        }
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTextureSubImage2D(id_, 0, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bytes_.data());
    }
    unsigned id() const { return id_; }
    int width() const { return w_; }
    int height() const { return h_; }
    //! \brief For ImGui's AddImage / Image.
    void* im_id() const { return reinterpret_cast<void*>(static_cast<std::intptr_t>(id_)); }

  private:
    unsigned id_ = 0;
    int w_ = 0, h_ = 0;
    std::vector<unsigned char> bytes_;
};

}  // namespace depict::studio
