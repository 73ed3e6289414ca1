#pragma once
//! \file The camera: look-at, a perspective (vertical field of view) or orthographic (half the
//! view's height) projection, near/far planes, and the focal axis (the viewing direction, along
//! which the thesis measures depth z for detail maps).

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "depict/mesh/mesh.h"

namespace depict::scene {

struct Camera {
    glm::vec3 eye{0.0f, 0.0f, 3.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fov_y_deg = 35.0f;  //!< vertical field of view
    float near_plane = 0.01f;
    float far_plane = 100.0f;
    float roll_deg = 0.0f;  //!< rotation about the focal axis
    //! Orthographic: parallel rays along the focal axis, `half_height` world units above and
    //! below it (the eye only places the near/far planes); otherwise perspective from the eye.
    bool orthographic = false;
    float half_height = 1.0f;

    //! \brief Unit vector from the eye toward the target.
    glm::vec3 focal_axis() const;
    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;
    //! \brief Depth of a world point along the focal axis (positive in front of the eye).
    float depth(const glm::vec3& p) const;
    //! \brief Unit vector from world point `p` toward the viewer: toward the eye in perspective,
    //! against the focal axis in orthographic views (the view vector of shading and silhouettes).
    glm::vec3 toward_viewer(const glm::vec3& p) const;
};

//! \brief A camera that frames the whole model, seen from `direction` (toward the model) and
//! aimed at the centre of its bounding box: it comes as close as it can while every vertex
//! stays inside the view shrunk by `margin`, and near/far hug the bounding sphere. An
//! orthographic framing instead takes the smallest half height that keeps every vertex inside.
Camera frame_model(const mesh::TriangleMesh& mesh, float aspect,
                   glm::vec3 direction = glm::vec3(-0.35f, -0.35f, -1.0f), float fov_y_deg = 35.0f,
                   float margin = 1.08f, bool orthographic = false);

//! \brief The camera a mesh file defines, looking at `mesh`: its eye, direction, up, vertical
//! field of view and clip planes (fitted to the model where the file states none); the target
//! (what camera paths orbit and zoom about) where the view ray passes nearest the model's centre.
//! The picture's aspect is the output's, the vertical field of view (or, orthographic, the half
//! height) the file's. \throw InputError for a field of view outside (1°, 170°) or an
//! orthographic view of no height.
Camera camera_from_file(const mesh::FileCamera& fc, const mesh::TriangleMesh& mesh);
//! \brief The same for a model of that centre and bounding radius.
Camera camera_from_file(const mesh::FileCamera& fc, const glm::vec3& centre, float radius);

//! \brief Tighten near/far around a sphere (centre, radius) seen by `cam`.
void fit_clip_planes(Camera& cam, const glm::vec3& center, float radius);

}  // namespace depict::scene
