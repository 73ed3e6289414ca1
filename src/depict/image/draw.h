#pragma once
//! \file Small antialiased drawing primitives on an Image (discs, rectangles, lines), blended
//! "over" in linear light: the charts and swatches of the palette pictures, without a
//! dependency on cairo or on the drawing module. Coverage is the exact area for rectangles and
//! an analytic estimate (signed distance, one-pixel ramp) for discs and lines.

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "depict/image/image.h"

namespace depict::image {

//! \brief Blend `color` (straight alpha) over pixel (x, y) with extra coverage in [0, 1];
//! pixels outside the image are ignored.
void blend_pixel(Image& img, int x, int y, const glm::vec4& color, float coverage = 1.0f);
//! \brief Blend every pixel of `src` over `dst` (same size).
void composite_over(Image& dst, const Image& src);
//! \brief A straight-alpha picture premultiplied by its alpha (a compositing layer).
Image premultiplied(const Image& img);
//! \brief Premultiplied colour back to straight alpha, in place (pixels of alpha 0 kept).
void unpremultiply(Image& img);
//! \brief Disc of centre `c` and radius `r` (pixel centres at integer + 0.5).
void fill_disc(Image& img, glm::vec2 c, float r, const glm::vec4& color);
//! \brief Axis-aligned rectangle [x0, x1) × [y0, y1) in pixel units.
void fill_rect(Image& img, glm::vec2 p0, glm::vec2 p1, const glm::vec4& color);
//! \brief Segment of the given width with round caps.
void draw_line(Image& img, glm::vec2 a, glm::vec2 b, float width, const glm::vec4& color);
//! \brief Open or closed polyline.
void draw_polyline(Image& img, const std::vector<glm::vec2>& pts, float width,
                   const glm::vec4& color, bool closed = false);

}  // namespace depict::image
