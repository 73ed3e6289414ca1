// SVG writer (drawing/svg.h).
#include <fmt/format.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <map>

#include "depict/color/spaces.h"
#include "depict/drawing/svg.h"

namespace depict::drawing {
namespace {
constexpr float kPi = 3.14159265358979f;

std::string escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '&')
            o += "&amp;";
        else if (c == '<')
            o += "&lt;";
        else if (c == '>')
            o += "&gt;";
        else if (c == '"')
            o += "&quot;";
        else
            o += c;
    }
    return o;
}

std::string path_data(const std::vector<glm::vec2>& pts, bool closed) {
    std::string d;
    for (std::size_t i = 0; i < pts.size(); ++i)
        d += fmt::format("{}{} {}", i == 0 ? "M" : " L", pts[i].x, pts[i].y);
    if (closed) d += " Z";
    return d;
}

// Values only when they vary along the stroke (a constant is the attribute itself).
template <class F>
std::string per_sample(const Stroke& s, F get) {
    bool varies = false;
    for (const auto& p : s.samples) varies = varies || get(p) != get(s.samples[0]);
    if (!varies) return {};
    std::string out;
    for (std::size_t i = 0; i < s.samples.size(); ++i)
        out += fmt::format("{}{}", i ? " " : "", get(s.samples[i]));
    return out;
}

glm::vec2 left_normal(glm::vec2 a, glm::vec2 b) {
    glm::vec2 d = b - a;
    float len = glm::length(d);
    return len > 0.0f ? glm::vec2(-d.y, d.x) / len : glm::vec2(0.0f);
}

// Half-disc from direction `from` turning through `via` (unit vectors), radius r around c.
void cap(std::vector<glm::vec2>& out, glm::vec2 c, glm::vec2 from, glm::vec2 via, float r) {
    constexpr int kSteps = 8;
    for (int i = 1; i < kSteps; ++i) {
        float t = kPi * static_cast<float>(i) / kSteps;
        out.push_back(c + r * (std::cos(t) * from + std::sin(t) * via));
    }
}

}  // namespace

std::vector<std::vector<glm::vec2>> stroke_outline(const Stroke& s) {
    // Drop repeated points: they have no direction.
    std::vector<glm::vec2> p;
    std::vector<float> w;
    for (const auto& q : s.samples)
        if (p.empty() || q.position != p.back()) p.push_back(q.position), w.push_back(q.width);
    const std::size_t n = p.size();
    std::vector<std::vector<glm::vec2>> rings;
    if (n == 0) return rings;
    if (n == 1) {  // a dot
        std::vector<glm::vec2> dot;
        for (int i = 0; i < 16; ++i) {
            float t = 2.0f * kPi * static_cast<float>(i) / 16.0f;
            dot.push_back(p[0] + 0.5f * w[0] * glm::vec2(std::cos(t), std::sin(t)));
        }
        rings.push_back(dot);
        return rings;
    }
    const bool closed = s.closed && n > 2;
    // Offset direction at each vertex: the mean of the adjacent segments' normals, lengthened
    // to keep the width on both (a miter, limited to 2×).
    std::vector<glm::vec2> off(n);
    for (std::size_t i = 0; i < n; ++i) {
        bool has_prev = i > 0 || closed, has_next = i + 1 < n || closed;
        glm::vec2 a = has_prev ? left_normal(p[(i + n - 1) % n], p[i]) : glm::vec2(0.0f);
        glm::vec2 b = has_next ? left_normal(p[i], p[(i + 1) % n]) : glm::vec2(0.0f);
        glm::vec2 m = a + b;
        float len = glm::length(m);
        if (len < 1e-6f) m = has_next ? b : a, len = 1.0f;
        m /= len;
        float c = has_prev && has_next ? glm::dot(m, b) : 1.0f;
        off[i] = m * (0.5f * w[i] / std::max(c, 0.5f));
    }
    std::vector<glm::vec2> left, right;
    for (std::size_t i = 0; i < n; ++i) left.push_back(p[i] + off[i]);
    for (std::size_t i = n; i-- > 0;) right.push_back(p[i] - off[i]);
    if (closed) {
        rings.push_back(left);
        rings.push_back(right);  // opposite orientation: a hole under the nonzero rule
        return rings;
    }
    std::vector<glm::vec2> ring = left;
    glm::vec2 t1 = glm::normalize(p[n - 1] - p[n - 2]);
    glm::vec2 n1(-t1.y, t1.x);
    cap(ring, p[n - 1], n1, t1, 0.5f * w[n - 1]);
    ring.insert(ring.end(), right.begin(), right.end());
    glm::vec2 t0 = glm::normalize(p[1] - p[0]);
    glm::vec2 n0(-t0.y, t0.x);
    cap(ring, p[0], -n0, -t0, 0.5f * w[0]);
    rings.push_back(ring);
    return rings;
}

std::string write_svg(const Drawing& d, WidthStyle style) {
    std::string out = fmt::format(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<svg xmlns=\"http://www.w3.org/2000/svg\" "
        "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" version=\"1.1\" "
        "width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\">\n",
        d.width, d.height);
    // Categories become layers, in order of first appearance; strokes keep their order inside.
    std::vector<std::string> order;
    std::map<std::string, std::vector<const Stroke*>> groups;
    for (const auto& s : d.strokes) {
        if (!groups.count(s.category)) order.push_back(s.category);
        groups[s.category].push_back(&s);
    }
    for (const auto& cat : order) {
        const bool layer = !cat.empty();
        if (layer)
            out += fmt::format(
                "  <g inkscape:groupmode=\"layer\" inkscape:label=\"{0}\" id=\"{0}\">\n",
                escape(cat));
        for (const Stroke* s : groups[cat]) {
            if (s->samples.empty()) continue;
            float w = 0.0f;
            for (const auto& p : s->samples) w += p.width;
            w /= static_cast<float>(s->samples.size());
            const glm::vec4 col = s->samples[0].color;
            std::vector<glm::vec2> pts;
            for (const auto& p : s->samples) pts.push_back(p.position);
            const std::string centre = path_data(pts, s->closed);
            std::string extra = fmt::format(" data-nature=\"{}\"", nature_name(s->nature));
            if (s->cluster >= 0) extra += fmt::format(" data-cluster=\"{}\"", s->cluster);
            const std::string widths = per_sample(*s, [](const Sample& p) { return p.width; });
            const std::string pressures =
                per_sample(*s, [](const Sample& p) { return p.pressure; });
            if (style == WidthStyle::Outline || !widths.empty())
                extra += fmt::format(" data-widths=\"{}\"",
                                     widths.empty() ? fmt::format("{}", w) : widths);
            if (!pressures.empty())
                extra += fmt::format(" data-pressures=\"{}\"", pressures);
            else if (s->samples[0].pressure != 0.0f)
                extra += fmt::format(" data-pressures=\"{}\"", s->samples[0].pressure);
            const std::string hex = color::to_hex(color::linear_to_srgb(color::dvec3(col)));
            const char* indent = layer ? "    " : "  ";
            if (style == WidthStyle::Outline) {
                std::string outline;
                for (const auto& ring : stroke_outline(*s))
                    outline += (outline.empty() ? "" : " ") + path_data(ring, true);
                out += fmt::format(
                    "{}<path d=\"{}\" fill=\"{}\" fill-opacity=\"{}\" stroke=\"none\" "
                    "data-centerline=\"{}\"{}/>\n",
                    indent, outline, hex, col.a, centre, extra);
            } else {
                out += fmt::format(
                    "{}<path d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-opacity=\"{}\" "
                    "stroke-width=\"{}\" stroke-linecap=\"round\" stroke-linejoin=\"round\"{}/>\n",
                    indent, centre, hex, col.a, w, extra);
            }
        }
        if (layer) out += "  </g>\n";
    }
    out += "</svg>\n";
    return out;
}

}  // namespace depict::drawing
