#include "depict/drawing/drawing.h"

#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "depict/color/spaces.h"

namespace depict::drawing {

std::string nature_name(Nature n) {
    switch (n) {
        case Nature::Silhouette:
            return "silhouette";
        case Nature::Crease:
            return "crease";
        case Nature::Border:
            return "border";
        case Nature::Suggestive:
            return "suggestive";
        case Nature::Hatching:
            return "hatching";
        case Nature::User:
            return "user";
    }
    return "user";
}

glm::vec4 id_color(int id) {
    const double h = std::fmod(137.50776 * static_cast<double>(id < 0 ? 0 : id), 360.0);
    const color::dvec3 srgb =
        glm::clamp(color::lab_to_srgb(color::lch_to_lab({55.0, 60.0, h})), 0.0, 1.0);
    return glm::vec4(glm::vec3(color::srgb_to_linear(srgb)), 1.0f);
}

float Stroke::arc_length() const {
    float len = 0.0f;
    for (std::size_t i = 1; i < samples.size(); ++i)
        len += glm::distance(samples[i - 1].position, samples[i].position);
    if (closed && samples.size() > 2)
        len += glm::distance(samples.back().position, samples.front().position);
    return len;
}

void Bounds2::add(glm::vec2 p) {
    if (empty) min = max = p, empty = false;
    min = glm::min(min, p);
    max = glm::max(max, p);
}

Bounds2 Stroke::bounds() const {
    Bounds2 b;
    for (const auto& p : samples) b.add(p.position);
    return b;
}

std::vector<glm::vec2> Stroke::polyline() const {
    std::vector<glm::vec2> p;
    p.reserve(samples.size() + 1);
    for (const auto& s : samples) p.push_back(s.position);
    if (closed && samples.size() > 2) p.push_back(samples.front().position);
    return p;
}

std::size_t Drawing::sample_count() const {
    std::size_t n = 0;
    for (const auto& s : strokes) n += s.samples.size();
    return n;
}

Bounds2 Drawing::bounds() const {
    Bounds2 b;
    for (const auto& s : strokes)
        for (const auto& p : s.samples) b.add(p.position);
    return b;
}

}  // namespace depict::drawing
