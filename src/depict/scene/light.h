#pragma once
//! \file Lights: directional, point and spot, placed in world space or relative to the camera
//! (camera space: x right, y up, z toward the viewer, so a light follows an orbiting camera).

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <vector>

#include "depict/scene/camera.h"

namespace depict::scene {

struct Light {
    enum class Type { Directional, Point, Spot } type = Type::Directional;
    enum class Space { Camera, World } space = Space::Camera;
    //! Directional: the direction the light comes from (toward the light). Point, spot: where
    //! it is.
    glm::vec3 vector{-0.4f, 0.6f, 0.7f};
    glm::vec3 color{1.0f};  //!< linear RGB
    float intensity = 1.0f;
    //! Spot: the direction it points along (from the light), the cone's half-angle, and the
    //! share of the cone over which the light fades out toward its edge.
    glm::vec3 aim{0.0f, 0.0f, -1.0f};
    float cone_deg = 30.0f;
    float cone_blend = 0.15f;
};

//! \brief The light's vector in view space: a direction (w = 0) or a position (w = 1).
glm::vec4 view_space(const Light& light, const Camera& cam);

//! \brief What the shaders need of a spot (common/lighting.glsl u_light_spot): its aim in view
//! space and the cosine of its cone's half-angle, then the cosine where the fade ends (inside).
//! A light that is no spot gives (0, 0, 0, -2) and 0.
glm::vec4 view_space_spot(const Light& light, const Camera& cam, float* inner_cos);

//! \brief The mesh file's lights as depict lights, in world space and the file's order (the
//! first is the key light toon shading uses): directional ones toward where the light comes
//! from, point and spot ones where they are, spots aimed as the file aims them with its outer
//! cone and the fade from the inner cone. The colours keep their ratios, scaled so the
//! brightest channel of all is 1 (files state watts, candela or none; a style's tones want
//! light near 1). \throw InputError when the file defines none.
std::vector<Light> lights_from_file(const mesh::TriangleMesh& mesh);

//! \brief A light as a style document's "lights" entry (docs/style-reference.md): parsing it
//! gives the light back (the studio keeps the file's lights in its style document this way).
nlohmann::json light_document(const Light& light);

}  // namespace depict::scene
