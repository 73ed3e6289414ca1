#include "depict/scene/camera.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace depict::scene {

glm::vec3 Camera::focal_axis() const { return glm::normalize(target - eye); }

glm::mat4 Camera::view() const {
    glm::vec3 axis = focal_axis();
    glm::vec3 u = up;
    if (std::abs(glm::dot(glm::normalize(u), axis)) > 0.999f)  // looking along up: pick another
        u = std::abs(axis.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
    glm::mat4 v = glm::lookAt(eye, target, u);
    if (roll_deg != 0.0f)
        v = glm::rotate(glm::mat4(1.0f), glm::radians(roll_deg), glm::vec3(0, 0, 1)) * v;
    return v;
}

glm::mat4 Camera::projection(float aspect) const {
    return glm::perspective(glm::radians(fov_y_deg), aspect, near_plane, far_plane);
}

float Camera::depth(const glm::vec3& p) const { return glm::dot(p - eye, focal_axis()); }

void fit_clip_planes(Camera& cam, const glm::vec3& center, float radius) {
    float d = cam.depth(center);
    cam.far_plane = d + radius * 1.05f;
    cam.near_plane = std::max(cam.far_plane * 1e-4f, d - radius * 1.05f);
}

Camera frame_model(const mesh::TriangleMesh& mesh, float aspect, glm::vec3 direction,
                   float fov_y_deg, float margin) {
    Camera cam;
    cam.fov_y_deg = fov_y_deg;
    const glm::vec3 c = mesh.bounds().center();
    const float r = std::max(mesh.bounding_radius(), 1e-6f);
    // The sphere fits when its angular radius is below the smaller half field of view.
    float half_v = glm::radians(fov_y_deg) * 0.5f;
    float half_h = std::atan(std::tan(half_v) * aspect);
    float half = std::min(half_v, half_h);
    float dist = margin * r / std::sin(half);
    cam.target = c;
    cam.eye = c - glm::normalize(direction) * dist;
    fit_clip_planes(cam, c, r);
    return cam;
}

}  // namespace depict::scene
