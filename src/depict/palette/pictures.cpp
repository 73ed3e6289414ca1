#include "depict/palette/pictures.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "depict/color/spaces.h"
#include "depict/image/draw.h"

namespace depict::palette {
namespace {

// Neutral grey of L* = 50 (linear 0.1842), the thesis' swatch background.
const glm::vec4 kGrey(0.18419f, 0.18419f, 0.18419f, 1.0f);

glm::vec4 linear4(const glm::dvec3& v) { return glm::vec4(glm::vec3(v), 1.0f); }

// Colour of the swatch disc of prototype p at (u, v) in the unit disc.
glm::dvec3 disc_color(const Prototype& p, color::Space space, double u, double v, double spread) {
    const glm::dvec3 c = p.mean + spread * (u * std::sqrt(p.variances[0]) * p.axes[0] +
                                            v * std::sqrt(p.variances[1]) * p.axes[1]);
    return space_to_linear(c, space);
}

struct Layout {
    int cols, rows, cell, margin, w, h;
};
Layout layout(std::size_t n, const SwatchOptions& o) {
    Layout l;
    l.cols = static_cast<int>(std::max<std::size_t>(
        1, std::min<std::size_t>(n, static_cast<std::size_t>(std::max(1, o.columns)))));
    l.rows = static_cast<int>((n + static_cast<std::size_t>(l.cols) - 1) /
                              static_cast<std::size_t>(l.cols));
    l.margin = std::max(8, o.disc / 6);
    l.cell = o.disc + l.margin;
    l.w = l.cols * l.cell + l.margin;
    l.h = std::max(1, l.rows) * (l.cell + l.margin / 2) + l.margin;
    return l;
}

}  // namespace

image::Image swatch_image(const Palette& p, const SwatchOptions& o) {
    const Layout l = layout(p.prototypes.size(), o);
    image::Image img(l.w, l.h, kGrey);
    const double r = 0.5 * o.disc;
    for (std::size_t k = 0; k < p.prototypes.size(); ++k) {
        const Prototype& q = p.prototypes[k];
        const int col = static_cast<int>(k) % l.cols, row = static_cast<int>(k) / l.cols;
        const double x0 = l.margin + col * l.cell, y0 = l.margin + row * (l.cell + l.margin / 2);
        const double cx = x0 + r, cy = y0 + r;
        for (int y = static_cast<int>(y0); y < static_cast<int>(y0 + o.disc); ++y)
            for (int x = static_cast<int>(x0); x < static_cast<int>(x0 + o.disc); ++x) {
                // One sample for pixels wholly inside, 4×4 on the rim (antialiased).
                const double fx = std::max(std::abs(x - cx), std::abs(x + 1 - cx));
                const double fy = std::max(std::abs(y - cy), std::abs(y + 1 - cy));
                if (fx * fx + fy * fy < r * r) {
                    img.at(x, y) = linear4(
                        disc_color(q, p.space, (x + 0.5 - cx) / r, -(y + 0.5 - cy) / r, o.spread));
                    continue;
                }
                glm::dvec3 sum(0);
                int inside = 0;
                for (int sy = 0; sy < 4; ++sy)
                    for (int sx = 0; sx < 4; ++sx) {
                        const double u = (x + (sx + 0.5) / 4.0 - cx) / r;
                        const double v = -(y + (sy + 0.5) / 4.0 - cy) / r;
                        if (u * u + v * v > 1.0) continue;
                        sum += disc_color(q, p.space, u, v, o.spread);
                        ++inside;
                    }
                if (inside > 0)
                    image::blend_pixel(img, x, y, linear4(sum / static_cast<double>(inside)),
                                       static_cast<float>(inside) / 16.0f);
            }
        // Share bar: full cell width for the largest share.
        const double bar = std::max(1.0, o.disc * q.share / std::max(1e-9, p.prototypes[0].share));
        image::fill_rect(img, glm::vec2(x0, y0 + o.disc + 4), glm::vec2(x0 + bar, y0 + o.disc + 8),
                         glm::vec4(0.9f, 0.9f, 0.9f, 1.0f));
    }
    return img;
}

std::string swatch_svg(const Palette& p, const SwatchOptions& o) {
    const Layout l = layout(p.prototypes.size(), o);
    const int text_h = 30;
    const int h = l.h + std::max(1, l.rows) * text_h;
    std::string s = fmt::format(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
        "width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\">\n<rect width=\"100%\" height=\"100%\" "
        "fill=\"#777777\"/>\n",
        l.w, h, l.w, h);
    const int cells = 16;
    const double r = 0.5 * o.disc, cs = o.disc / static_cast<double>(cells);
    for (std::size_t k = 0; k < p.prototypes.size(); ++k) {
        const Prototype& q = p.prototypes[k];
        const int col = static_cast<int>(k) % l.cols, row = static_cast<int>(k) / l.cols;
        const double x0 = l.margin + col * l.cell;
        const double y0 = l.margin + row * (l.cell + l.margin / 2 + text_h);
        s += fmt::format(
            "<clipPath id=\"p{}\"><circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\"/></clipPath>\n",
            k, x0 + r, y0 + r, r);
        s += fmt::format("<g clip-path=\"url(#p{})\"><title>{} {} {:.1f}%</title>\n", k,
                         color::to_hex(q.srgb), color::term_name(q.term), 100 * q.share);
        for (int j = 0; j < cells; ++j)
            for (int i = 0; i < cells; ++i) {
                const double u = ((i + 0.5) * cs - r) / r, v = -((j + 0.5) * cs - r) / r;
                const glm::dvec3 lin = disc_color(q, p.space, u, v, o.spread);
                s += fmt::format(
                    "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" "
                    "fill=\"{}\"/>",
                    x0 + i * cs, y0 + j * cs, cs + 0.05, cs + 0.05,
                    color::to_hex(color::linear_to_srgb(lin)));
            }
        s += "\n</g>\n";
        s += fmt::format(
            "<text x=\"{:.1f}\" y=\"{:.1f}\" font-family=\"sans-serif\" font-size=\"12\" "
            "text-anchor=\"middle\" fill=\"#ffffff\">{} {:.1f}%</text>\n<text x=\"{:.1f}\" "
            "y=\"{:.1f}\" font-family=\"sans-serif\" font-size=\"11\" text-anchor=\"middle\" "
            "fill=\"#eeeeee\">{} ({:.0f}%)</text>\n",
            x0 + r, y0 + o.disc + 14, color::to_hex(q.srgb), 100 * q.share, x0 + r,
            y0 + o.disc + 28, color::term_name(q.term), 100 * q.membership);
    }
    return s + "</svg>\n";
}

image::Image segmentation_image(const Extraction& ex) {
    const int w = ex.features.width, h = ex.features.height;
    image::Image img(w, h, glm::vec4(0));
    std::vector<glm::vec4> colors;
    for (const auto& q : ex.palette.prototypes)
        colors.push_back(linear4(color::srgb_to_linear(q.srgb)));
    for (std::size_t i = 0; i < img.pixel_count(); ++i) {
        const int p = ex.pixel_prototype[i];
        if (p >= 0) img.pixels()[i] = colors[static_cast<std::size_t>(p)];
    }
    return img;
}

image::Image scatter_image(const Extraction& ex, int panel) {
    const auto& f = ex.features;
    const auto& seg = ex.segmentation;
    const color::Space space = ex.palette.space;
    const int gap = 8;
    image::Image img(3 * panel + 4 * gap, panel + 2 * gap, glm::vec4(0.08f, 0.08f, 0.08f, 1.0f));
    // Extent of the chromatic axes, from the data (symmetric, rounded up to 10).
    double extent = 10;
    for (std::size_t i = 0; i < f.size(); ++i)
        if (f.valid[i])
            extent = std::max({extent, std::abs(static_cast<double>(f.c1[i])),
                               std::abs(static_cast<double>(f.c2[i]))});
    extent = std::ceil(extent * 1.05 / 10.0) * 10.0;
    const double lmax = 100.0;
    // Panel k maps (channel hx, channel vy) to pixels.
    struct Plane {
        int hx, vy;
    };
    const Plane planes[3] = {{1, 2}, {1, 0}, {2, 0}};
    auto range = [&](int ch) {
        return ch == 0 ? glm::dvec2(0, lmax) : glm::dvec2(-extent, extent);
    };
    auto to_px = [&](int k, const glm::dvec3& c) {
        const Plane pl = planes[k];
        const glm::dvec2 rx = range(pl.hx), ry = range(pl.vy);
        const double u = (c[pl.hx] - rx.x) / (rx.y - rx.x), v = (c[pl.vy] - ry.x) / (ry.y - ry.x);
        return glm::vec2(static_cast<float>(gap + k * (panel + gap) + u * panel),
                         static_cast<float>(gap + (1.0 - v) * panel));
    };
    for (int k = 0; k < 3; ++k) {
        const float x0 = static_cast<float>(gap + k * (panel + gap));
        image::fill_rect(img, glm::vec2(x0, gap), glm::vec2(x0 + panel, gap + panel), kGrey);
        // Axes through zero (chromatic) or at mid lightness.
        const glm::vec4 axis(0.35f, 0.35f, 0.35f, 1.0f);
        const glm::vec2 o = to_px(k, glm::dvec3(50, 0, 0));
        image::draw_line(img, glm::vec2(x0, o.y), glm::vec2(x0 + panel, o.y), 1.0f, axis);
        image::draw_line(img, glm::vec2(o.x, gap), glm::vec2(o.x, gap + panel), 1.0f, axis);
    }
    // Pixels: at most ~60 000, a fixed stride (deterministic).
    std::size_t valid = 0;
    for (auto v : f.valid) valid += v;
    const std::size_t stride = std::max<std::size_t>(1, valid / 60000);
    std::size_t seen = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
        if (!f.valid[i]) continue;
        if (seen++ % stride != 0) continue;
        const glm::dvec3 c(f.color(i));
        const bool kept =
            seg.label[i] >= 0 && seg.region_kept[static_cast<std::size_t>(seg.label[i])];
        glm::vec4 col = linear4(space_to_linear(c, space));
        col.a = kept ? 0.9f : 0.25f;
        for (int k = 0; k < 3; ++k) image::fill_disc(img, to_px(k, c), kept ? 1.2f : 0.9f, col);
    }
    // Region modes of the regions of interest: squares sized by the log of the region size.
    for (std::size_t r = 0; r < seg.region_mode.size(); ++r) {
        if (!seg.region_kept[r]) continue;
        const glm::dvec3 m = seg.region_mode[r];
        const float s = 1.5f + 0.6f * static_cast<float>(std::log10(1.0 + seg.region_size[r]));
        const glm::vec4 col = linear4(space_to_linear(m, space));
        for (int k = 0; k < 3; ++k) {
            const glm::vec2 p = to_px(k, m);
            image::fill_rect(img, p - glm::vec2(s + 1), p + glm::vec2(s + 1),
                             glm::vec4(0, 0, 0, 1));
            image::fill_rect(img, p - glm::vec2(s), p + glm::vec2(s), col);
        }
    }
    // Prototypes: 2σ ellipses of the covariance projected on each plane.
    for (const auto& q : ex.palette.prototypes)
        for (int k = 0; k < 3; ++k) {
            const Plane pl = planes[k];
            const double sxx = q.covariance[pl.hx][pl.hx], syy = q.covariance[pl.vy][pl.vy];
            const double sxy = q.covariance[pl.vy][pl.hx];
            const double tr = sxx + syy, det = sxx * syy - sxy * sxy;
            const double disc = std::sqrt(std::max(0.0, tr * tr / 4 - det));
            const double l1 = std::max(1e-6, tr / 2 + disc), l2 = std::max(1e-6, tr / 2 - disc);
            const double ang = 0.5 * std::atan2(2 * sxy, sxx - syy);
            std::vector<glm::vec2> pts;
            for (int i = 0; i < 48; ++i) {
                const double t = 2 * 3.14159265358979 * i / 48.0;
                const double eu = 2 * std::sqrt(l1) * std::cos(t),
                             ev = 2 * std::sqrt(l2) * std::sin(t);
                glm::dvec3 c = q.mean;
                c[pl.hx] += eu * std::cos(ang) - ev * std::sin(ang);
                c[pl.vy] += eu * std::sin(ang) + ev * std::cos(ang);
                pts.push_back(to_px(k, c));
            }
            image::draw_polyline(img, pts, 2.5f, glm::vec4(0, 0, 0, 1), true);
            image::draw_polyline(img, pts, 1.2f, glm::vec4(1, 1, 1, 1), true);
            const glm::vec2 c = to_px(k, q.mean);
            image::fill_disc(img, c, 3.5f, glm::vec4(0, 0, 0, 1));
            image::fill_disc(img, c, 2.5f, linear4(color::srgb_to_linear(q.srgb)));
        }
    return img;
}

}  // namespace depict::palette
