#include "depict/drawing/raster.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "depict/color/spaces.h"
#include "depict/core/error.h"
#include "depict/image/io.h"

namespace depict::drawing {

image::Image rasterize(const Drawing& d, const RasterOptions& o) {
    if (!(d.width > 0 && d.height > 0)) throw InputError("drawing has no canvas size");
    int w = o.width, h = o.height;
    if (w <= 0 && h <= 0)
        w = static_cast<int>(std::ceil(d.width)), h = static_cast<int>(std::ceil(d.height));
    else if (w <= 0)
        w = std::max(1, static_cast<int>(std::lround(h * d.width / d.height)));
    else if (h <= 0)
        h = std::max(1, static_cast<int>(std::lround(w * d.height / d.width)));
    if (w > 16384 || h > 16384) throw InputError("raster size over 16384 pixels");
    std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> surface(
        cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h), cairo_surface_destroy);
    std::unique_ptr<cairo_t, void (*)(cairo_t*)> cr(cairo_create(surface.get()), cairo_destroy);
    cairo_t* c = cr.get();
    // cairo composites in 8-bit sRGB, as vector editors do: colours go in sRGB-encoded.
    auto srgb = [](const glm::vec4& lin) {
        return glm::dvec4(color::linear_to_srgb(color::dvec3(lin)), lin.a);
    };
    glm::dvec4 bg = srgb(o.background);
    cairo_set_operator(c, CAIRO_OPERATOR_SOURCE);
    cairo_set_source_rgba(c, bg.r, bg.g, bg.b, bg.a);
    cairo_paint(c);
    cairo_set_operator(c, CAIRO_OPERATOR_OVER);
    cairo_scale(c, w / static_cast<double>(d.width), h / static_cast<double>(d.height));
    cairo_set_line_cap(c, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(c, CAIRO_LINE_JOIN_ROUND);
    for (const auto& s : d.strokes) {
        if (s.samples.empty()) continue;
        bool uniform = true;
        for (const auto& p : s.samples)
            uniform = uniform && p.width == s.samples[0].width && p.color == s.samples[0].color;
        if (uniform || s.samples.size() == 1) {
            glm::dvec4 col = srgb(s.samples[0].color);
            cairo_set_source_rgba(c, col.r, col.g, col.b, col.a);
            cairo_set_line_width(c, s.samples[0].width * o.width_scale);
            cairo_move_to(c, s.samples[0].position.x, s.samples[0].position.y);
            if (s.samples.size() == 1)
                cairo_line_to(c, s.samples[0].position.x, s.samples[0].position.y);
            for (std::size_t i = 1; i < s.samples.size(); ++i)
                cairo_line_to(c, s.samples[i].position.x, s.samples[i].position.y);
            if (s.closed) cairo_close_path(c);
            cairo_stroke(c);
            continue;
        }
        for (std::size_t i = 1; i < s.samples.size(); ++i) {
            const Sample &a = s.samples[i - 1], &b = s.samples[i];
            glm::dvec4 col = srgb(0.5f * (a.color + b.color));
            cairo_set_source_rgba(c, col.r, col.g, col.b, col.a);
            cairo_set_line_width(c, 0.5 * (a.width + b.width) * o.width_scale);
            cairo_move_to(c, a.position.x, a.position.y);
            cairo_line_to(c, b.position.x, b.position.y);
            cairo_stroke(c);
        }
    }
    cairo_surface_flush(surface.get());
    if (cairo_status(c) != CAIRO_STATUS_SUCCESS)
        throw IoError(std::string("cairo: ") + cairo_status_to_string(cairo_status(c)));
    image::Image img(w, h);
    const unsigned char* data = cairo_image_surface_get_data(surface.get());
    const int stride = cairo_image_surface_get_stride(surface.get());
    for (int y = 0; y < h; ++y) {
        const auto* row =
            reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
        for (int x = 0; x < w; ++x) {
            std::uint32_t px = row[x];  // premultiplied ARGB, native endian
            float a = static_cast<float>((px >> 24) & 0xFF) / 255.0f;
            auto un = [&](int shift) {
                float v = static_cast<float>((px >> shift) & 0xFF) / 255.0f;
                return a > 0.0f ? std::min(1.0f, v / a) : 0.0f;
            };
            img.at(x, y) = glm::vec4(static_cast<float>(color::srgb_to_linear(un(16))),
                                     static_cast<float>(color::srgb_to_linear(un(8))),
                                     static_cast<float>(color::srgb_to_linear(un(0))), a);
        }
    }
    return img;
}

}  // namespace depict::drawing
