#pragma once
//! \file Lights: directional and point, placed in world space or relative to the camera
//! (camera space: x right, y up, z toward the viewer, so a light follows an orbiting camera).

#include <glm/vec3.hpp>

#include "depict/scene/camera.h"

namespace depict::scene {

struct Light {
    enum class Type { Directional, Point } type = Type::Directional;
    enum class Space { Camera, World } space = Space::Camera;
    //! Directional: the direction the light comes from (toward the light). Point: position.
    glm::vec3 vector{-0.4f, 0.6f, 0.7f};
    glm::vec3 color{1.0f};  //!< linear RGB
    float intensity = 1.0f;
};

//! \brief The light's vector in view space: a direction (w = 0) or a position (w = 1).
glm::vec4 view_space(const Light& light, const Camera& cam);

}  // namespace depict::scene
