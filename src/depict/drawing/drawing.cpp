#include "depict/drawing/drawing.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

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

float Stroke::arc_length() const {
    float len = 0.0f;
    for (std::size_t i = 1; i < samples.size(); ++i)
        len += glm::distance(samples[i - 1].position, samples[i].position);
    if (closed && samples.size() > 2)
        len += glm::distance(samples.back().position, samples.front().position);
    return len;
}

std::size_t Drawing::sample_count() const {
    std::size_t n = 0;
    for (const auto& s : strokes) n += s.samples.size();
    return n;
}

Bounds2 Drawing::bounds() const {
    Bounds2 b;
    for (const auto& s : strokes)
        for (const auto& p : s.samples) {
            if (b.empty) b.min = b.max = p.position, b.empty = false;
            b.min = glm::min(b.min, p.position);
            b.max = glm::max(b.max, p.position);
        }
    return b;
}

}  // namespace depict::drawing
