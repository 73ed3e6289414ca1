#include "depict/render/toon/toon_ramp.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>

#include "depict/core/error.h"
#include "depict/image/filter.h"

namespace depict::render {

std::vector<float> equal_thresholds(int bands) {
    std::vector<float> t;
    for (int i = 1; i < bands; ++i) t.push_back(static_cast<float>(i) / static_cast<float>(bands));
    return t;
}

image::Image make_banded_ramp(const std::vector<glm::vec4>& colors,
                              const std::vector<float>& thresholds, float smooth, int resolution) {
    if (colors.empty()) throw InputError("a toon ramp needs at least one colour");
    if (thresholds.size() + 1 != colors.size())
        throw InputError("a toon ramp with " + std::to_string(colors.size()) + " colours needs " +
                         std::to_string(colors.size() - 1) + " thresholds, got " +
                         std::to_string(thresholds.size()));
    for (std::size_t i = 0; i < thresholds.size(); ++i) {
        if (!(thresholds[i] > 0.0f && thresholds[i] < 1.0f))
            throw InputError("toon ramp thresholds must lie in (0, 1)");
        if (i > 0 && !(thresholds[i] > thresholds[i - 1]))
            throw InputError("toon ramp thresholds must increase");
    }
    if (!(smooth >= 0.0f && smooth <= 1.0f))
        throw InputError("toon ramp smoothness must be in [0, 1]");
    image::Image ramp(resolution, 1);
    for (int x = 0; x < resolution; ++x) {
        // Texel centres sample tone t; texture(u_ramp, t) then hits this texel's value.
        float t = (static_cast<float>(x) + 0.5f) / static_cast<float>(resolution);
        glm::vec4 c = colors[0];
        for (std::size_t i = 0; i < thresholds.size(); ++i) {
            float w = smooth > 0.0f ? glm::smoothstep(thresholds[i] - 0.5f * smooth,
                                                      thresholds[i] + 0.5f * smooth, t)
                                    : (t >= thresholds[i] ? 1.0f : 0.0f);
            c = glm::mix(c, colors[i + 1], w);
        }
        ramp.at(x, 0) = c;
    }
    return ramp;
}

image::Image ramp_from_style(const scene::StyleReader& r, int resolution) {
    const auto& ramp = r.array("ramp");
    if (ramp.empty() || ramp.size() > 64) r.fail(r.path_of("ramp"), "needs 1 to 64 colours");
    std::vector<glm::vec4> colors;
    for (std::size_t i = 0; i < ramp.size(); ++i)
        colors.push_back(r.color_at(ramp[i], r.path_of("ramp") + "[" + std::to_string(i) + "]"));
    std::vector<float> thresholds = equal_thresholds(static_cast<int>(colors.size()));
    if (r.has("thresholds")) {
        const auto& t = r.array("thresholds");
        thresholds.clear();
        for (std::size_t i = 0; i < t.size(); ++i) {
            std::string p = r.path_of("thresholds") + "[" + std::to_string(i) + "]";
            if (!t[i].is_number() || !(t[i].get<double>() > 0.0 && t[i].get<double>() < 1.0))
                r.fail(p, "must be a number in (0, 1)");
            if (i > 0 && !(t[i].get<double>() > t[i - 1].get<double>()))
                r.fail(p, "thresholds must increase");
            thresholds.push_back(t[i].get<float>());
        }
        if (thresholds.size() + 1 != colors.size())
            r.fail(r.path_of("thresholds"), "needs " + std::to_string(colors.size() - 1) +
                                                " values for " + std::to_string(colors.size()) +
                                                " colours, got " +
                                                std::to_string(thresholds.size()));
    }
    float smooth = static_cast<float>(r.number("smooth"));
    return make_banded_ramp(colors, thresholds, smooth, resolution);
}

image::Image ramp_from_image(const image::Image& img, int resolution) {
    if (img.empty()) throw InputError("empty toon texture");
    image::Image row(img.width(), 1);
    for (int x = 0; x < img.width(); ++x) row.at(x, 0) = img.at(x, 0);
    return image::resize(row, resolution, 1, image::ResampleFilter::Triangle);
}

}  // namespace depict::render
