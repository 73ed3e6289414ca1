#pragma once
//! \file 2D textures (DSA, OpenGL 4.5).

#include <memory>

#include "depict/image/image.h"

namespace depict::gl {

class Texture2D {
  public:
    enum class Filter { Nearest, Linear };
    enum class Wrap { Clamp, Repeat };

    Texture2D() = default;
    //! \brief Allocate width×height with a sized internal format (GL_RGBA32F, GL_RGBA16F, …).
    Texture2D(int width, int height, unsigned internal_format);
    //! \brief Upload an image (linear RGBA float) as GL_RGBA32F. Row 0 of the image is the
    //! texture's t = 0 row, so texture(tex, vec2(x, 0)) reads the image's top row.
    explicit Texture2D(const image::Image& img, Filter f = Filter::Linear, Wrap w = Wrap::Clamp);
    ~Texture2D();
    Texture2D(Texture2D&& o) noexcept;
    Texture2D& operator=(Texture2D&& o) noexcept;
    Texture2D(const Texture2D&) = delete;
    Texture2D& operator=(const Texture2D&) = delete;

    void set_filter(Filter f);
    void set_wrap(Wrap w);
    void bind(unsigned unit) const;
    //! \brief Read the whole level 0 back as an image (top row = t = 0).
    image::Image read() const;

    unsigned id() const { return id_; }
    int width() const { return width_; }
    int height() const { return height_; }

  private:
    unsigned id_ = 0;
    int width_ = 0, height_ = 0;
};

//! \brief Upload `img` into `tex`, reusing the texture when its size matches (re-creating
//! textures every frame stalls the pipeline) and creating it otherwise.
void upload_image(std::unique_ptr<Texture2D>& tex, const image::Image& img);

}  // namespace depict::gl
