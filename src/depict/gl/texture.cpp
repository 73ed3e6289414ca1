#include "depict/gl/texture.h"

#include <epoxy/gl.h>

#include <utility>

#include "depict/core/error.h"
#include "depict/gl/context.h"

namespace depict::gl {

Texture2D::Texture2D(int width, int height, unsigned internal_format)
    : width_(width), height_(height) {
    if (width <= 0 || height <= 0) throw GlError("texture size must be positive");
    glCreateTextures(GL_TEXTURE_2D, 1, &id_);
    glTextureStorage2D(id_, 1, internal_format, width, height);
    set_filter(Filter::Linear);
    set_wrap(Wrap::Clamp);
    check_error("allocating a texture");
}

Texture2D::Texture2D(const image::Image& img, Filter f, Wrap w)
    : Texture2D(img.width(), img.height(), GL_RGBA32F) {
    glTextureSubImage2D(id_, 0, 0, 0, width_, height_, GL_RGBA, GL_FLOAT, img.data());
    set_filter(f);
    set_wrap(w);
    check_error("uploading a texture");
}

Texture2D::~Texture2D() {
    if (id_) glDeleteTextures(1, &id_);
}
Texture2D::Texture2D(Texture2D&& o) noexcept
    : id_(std::exchange(o.id_, 0)), width_(o.width_), height_(o.height_) {}
Texture2D& Texture2D::operator=(Texture2D&& o) noexcept {
    if (this != &o) {
        if (id_) glDeleteTextures(1, &id_);
        id_ = std::exchange(o.id_, 0);
        width_ = o.width_;
        height_ = o.height_;
    }
    return *this;
}

void Texture2D::set_filter(Filter f) {
    GLint v = f == Filter::Linear ? GL_LINEAR : GL_NEAREST;
    glTextureParameteri(id_, GL_TEXTURE_MIN_FILTER, v);
    glTextureParameteri(id_, GL_TEXTURE_MAG_FILTER, v);
}
void Texture2D::set_wrap(Wrap w) {
    GLint v = w == Wrap::Repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
    glTextureParameteri(id_, GL_TEXTURE_WRAP_S, v);
    glTextureParameteri(id_, GL_TEXTURE_WRAP_T, v);
}
void Texture2D::bind(unsigned unit) const { glBindTextureUnit(unit, id_); }

image::Image Texture2D::read() const {
    image::Image img(width_, height_);
    glGetTextureImage(id_, 0, GL_RGBA, GL_FLOAT,
                      static_cast<GLsizei>(img.pixel_count() * sizeof(glm::vec4)), img.data());
    check_error("reading a texture back");
    return img;
}

void upload_image(std::unique_ptr<Texture2D>& tex, const image::Image& img) {
    if (!tex || tex->width() != img.width() || tex->height() != img.height()) {
        tex = std::make_unique<Texture2D>(img);
        return;
    }
    glTextureSubImage2D(tex->id(), 0, 0, 0, img.width(), img.height(), GL_RGBA, GL_FLOAT,
                        img.data());
}

}  // namespace depict::gl
