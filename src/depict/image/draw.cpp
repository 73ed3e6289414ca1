#include "depict/image/draw.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace depict::image {

void blend_pixel(Image& img, int x, int y, const glm::vec4& color, float coverage) {
    if (x < 0 || y < 0 || x >= img.width() || y >= img.height()) return;
    const float a = std::clamp(color.a * coverage, 0.0f, 1.0f);
    if (a <= 0.0f) return;
    glm::vec4& d = img.at(x, y);
    const float out_a = a + d.a * (1.0f - a);
    if (out_a <= 0.0f) return;
    const glm::vec3 rgb = (glm::vec3(color) * a + glm::vec3(d) * d.a * (1.0f - a)) / out_a;
    d = glm::vec4(rgb, out_a);
}

Image premultiplied(const Image& img) {
    Image out = img;
    for (glm::vec4& p : out.pixels()) p = glm::vec4(glm::vec3(p) * p.a, p.a);
    return out;
}

void unpremultiply(Image& img) {
    for (glm::vec4& p : img.pixels())
        if (p.a > 0.0f) p = glm::vec4(glm::vec3(p) / p.a, p.a);
}

void composite_over(Image& dst, const Image& src) {
    for (int y = 0; y < std::min(dst.height(), src.height()); ++y)
        for (int x = 0; x < std::min(dst.width(), src.width()); ++x)
            blend_pixel(dst, x, y, src.at(x, y));
}

void fill_disc(Image& img, glm::vec2 c, float r, const glm::vec4& color) {
    if (!(r > 0)) return;
    const int x0 = static_cast<int>(std::floor(c.x - r - 1)),
              x1 = static_cast<int>(std::ceil(c.x + r + 1));
    const int y0 = static_cast<int>(std::floor(c.y - r - 1)),
              y1 = static_cast<int>(std::ceil(c.y + r + 1));
    for (int y = std::max(0, y0); y <= std::min(img.height() - 1, y1); ++y)
        for (int x = std::max(0, x0); x <= std::min(img.width() - 1, x1); ++x) {
            const float d = glm::length(glm::vec2(x + 0.5f, y + 0.5f) - c);
            // Small discs: the coverage ramp would overshoot the disc's own area.
            const float cov =
                std::clamp(r + 0.5f - d, 0.0f, 1.0f) * std::min(1.0f, r * r * 3.14159265f);
            if (cov > 0) blend_pixel(img, x, y, color, cov);
        }
}

void fill_rect(Image& img, glm::vec2 p0, glm::vec2 p1, const glm::vec4& color) {
    const glm::vec2 lo = glm::min(p0, p1), hi = glm::max(p0, p1);
    for (int y = std::max(0, static_cast<int>(std::floor(lo.y)));
         y < std::min(img.height(), static_cast<int>(std::ceil(hi.y))); ++y) {
        const float cy = std::min(hi.y, y + 1.0f) - std::max(lo.y, static_cast<float>(y));
        for (int x = std::max(0, static_cast<int>(std::floor(lo.x)));
             x < std::min(img.width(), static_cast<int>(std::ceil(hi.x))); ++x) {
            const float cx = std::min(hi.x, x + 1.0f) - std::max(lo.x, static_cast<float>(x));
            blend_pixel(img, x, y, color, std::clamp(cx * cy, 0.0f, 1.0f));
        }
    }
}

void draw_line(Image& img, glm::vec2 a, glm::vec2 b, float width, const glm::vec4& color) {
    const float h = 0.5f * width;
    const glm::vec2 lo = glm::min(a, b) - glm::vec2(h + 1), hi = glm::max(a, b) + glm::vec2(h + 1);
    const glm::vec2 ab = b - a;
    const float len2 = glm::dot(ab, ab);
    for (int y = std::max(0, static_cast<int>(std::floor(lo.y)));
         y <= std::min(img.height() - 1, static_cast<int>(std::ceil(hi.y))); ++y)
        for (int x = std::max(0, static_cast<int>(std::floor(lo.x)));
             x <= std::min(img.width() - 1, static_cast<int>(std::ceil(hi.x))); ++x) {
            const glm::vec2 p(x + 0.5f, y + 0.5f);
            const float t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
            const float d = glm::length(p - (a + t * ab));
            const float cov = std::clamp(h + 0.5f - d, 0.0f, 1.0f) * std::min(1.0f, width);
            if (cov > 0) blend_pixel(img, x, y, color, cov);
        }
}

void draw_polyline(Image& img, const std::vector<glm::vec2>& pts, float width,
                   const glm::vec4& color, bool closed) {
    // One coverage per pixel (the nearest segment), so joints are not blended twice.
    if (pts.size() < 2) return;
    glm::vec2 lo = pts[0], hi = pts[0];
    for (const auto& p : pts) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const float h = 0.5f * width;
    const int x0 = std::max(0, static_cast<int>(std::floor(lo.x - h - 1)));
    const int y0 = std::max(0, static_cast<int>(std::floor(lo.y - h - 1)));
    const int x1 = std::min(img.width() - 1, static_cast<int>(std::ceil(hi.x + h + 1)));
    const int y1 = std::min(img.height() - 1, static_cast<int>(std::ceil(hi.y + h + 1)));
    const std::size_t n = pts.size(), segs = closed ? n : n - 1;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const glm::vec2 p(x + 0.5f, y + 0.5f);
            float best = 1e30f;
            for (std::size_t i = 0; i < segs; ++i) {
                const glm::vec2 a = pts[i], ab = pts[(i + 1) % n] - a;
                const float len2 = glm::dot(ab, ab);
                const float t =
                    len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
                best = std::min(best, glm::length(p - (a + t * ab)));
            }
            const float cov = std::clamp(h + 0.5f - best, 0.0f, 1.0f) * std::min(1.0f, width);
            if (cov > 0) blend_pixel(img, x, y, color, cov);
        }
}

}  // namespace depict::image
