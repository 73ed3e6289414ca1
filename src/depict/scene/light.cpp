#include "depict/scene/light.h"

#include <glm/geometric.hpp>

namespace depict::scene {

glm::vec4 view_space(const Light& light, const Camera& cam) {
    float w = light.type == Light::Type::Point ? 1.0f : 0.0f;
    glm::vec3 v = light.vector;
    if (w == 0.0f) v = glm::normalize(v);
    if (light.space == Light::Space::Camera) return glm::vec4(v, w);
    glm::vec4 out = cam.view() * glm::vec4(v, w);
    if (w == 0.0f) out = glm::vec4(glm::normalize(glm::vec3(out)), 0.0f);
    return out;
}

}  // namespace depict::scene
