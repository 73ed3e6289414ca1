#include "depict/scene/light.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "depict/core/error.h"

namespace depict::scene {

glm::vec4 view_space(const Light& light, const Camera& cam) {
    float w = light.type == Light::Type::Directional ? 0.0f : 1.0f;
    glm::vec3 v = light.vector;
    if (w == 0.0f) v = glm::normalize(v);
    if (light.space == Light::Space::Camera) return glm::vec4(v, w);
    glm::vec4 out = cam.view() * glm::vec4(v, w);
    if (w == 0.0f) out = glm::vec4(glm::normalize(glm::vec3(out)), 0.0f);
    return out;
}

std::vector<Light> lights_from_file(const mesh::TriangleMesh& mesh) {
    if (mesh.lights.empty())
        throw InputError(
            "--lights file: the mesh file defines no light (directional, point or "
            "spot)");
    float brightest = 0.0f;
    for (const auto& fl : mesh.lights)
        brightest = std::max({brightest, fl.color.r, fl.color.g, fl.color.b});
    std::vector<Light> out;
    for (const auto& fl : mesh.lights) {
        Light l;
        l.space = Light::Space::World;
        l.intensity = 1.0f;
        l.color = brightest > 0.0f ? fl.color / brightest : glm::vec3(0.0f);
        if (fl.type == mesh::FileLight::Type::Directional) {
            l.type = Light::Type::Directional;
            l.vector = -fl.direction;  // toward the light
        } else {
            l.type =
                fl.type == mesh::FileLight::Type::Spot ? Light::Type::Spot : Light::Type::Point;
            l.vector = fl.position;
            l.aim = fl.direction;
            l.cone_deg = fl.outer_cone_deg;
            l.cone_blend = std::clamp(1.0f - fl.inner_cone_deg / fl.outer_cone_deg, 0.0f, 1.0f);
        }
        out.push_back(l);
        if (out.size() == 8) break;  // the shaders' most
    }
    return out;
}

nlohmann::json light_document(const Light& l) {
    // Each float as its shortest decimal (89.9f is 89.9, not 89.9000015 as a double): what
    // parses back to the same float and within the schema's ranges.
    auto num = [](float f) { return std::stod(fmt::format("{}", f)); };
    auto v3 = [&](const glm::vec3& v) {
        return nlohmann::json::array({num(v.x), num(v.y), num(v.z)});
    };
    nlohmann::json j;
    j["type"] = l.type == Light::Type::Directional ? "directional"
                : l.type == Light::Type::Spot      ? "spot"
                                                   : "point";
    j["space"] = l.space == Light::Space::World ? "world" : "camera";
    j[l.type == Light::Type::Directional ? "direction" : "position"] = v3(l.vector);
    if (l.type == Light::Type::Spot) {
        j["aim"] = v3(l.aim);
        j["cone"] = num(l.cone_deg);
        j["cone_blend"] = num(l.cone_blend);
    }
    j["color"] = v3(glm::clamp(l.color, glm::vec3(0.0f), glm::vec3(1.0f)));
    j["intensity"] = num(l.intensity);
    return j;
}

glm::vec4 view_space_spot(const Light& light, const Camera& cam, float* inner_cos) {
    if (light.type != Light::Type::Spot) {
        *inner_cos = 0.0f;
        return glm::vec4(0.0f, 0.0f, 0.0f, -2.0f);
    }
    glm::vec3 aim = glm::normalize(light.aim);
    if (light.space == Light::Space::World)
        aim = glm::normalize(glm::vec3(cam.view() * glm::vec4(aim, 0.0f)));
    const float outer = glm::radians(light.cone_deg);
    *inner_cos = std::cos(outer * (1.0f - light.cone_blend));
    return glm::vec4(aim, std::cos(outer));
}

}  // namespace depict::scene
