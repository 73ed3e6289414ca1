#include "depict/scene/camera.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "depict/core/error.h"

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
    if (orthographic)
        return glm::ortho(-half_height * aspect, half_height * aspect, -half_height, half_height,
                          near_plane, far_plane);
    return glm::perspective(glm::radians(fov_y_deg), aspect, near_plane, far_plane);
}

float Camera::depth(const glm::vec3& p) const { return glm::dot(p - eye, focal_axis()); }

glm::vec3 Camera::toward_viewer(const glm::vec3& p) const {
    return orthographic ? -focal_axis() : glm::normalize(eye - p);
}

void fit_clip_planes(Camera& cam, const glm::vec3& center, float radius) {
    float d = cam.depth(center);
    cam.far_plane = d + radius * 1.05f;
    cam.near_plane = std::max(cam.far_plane * 1e-4f, d - radius * 1.05f);
}

namespace {
// Largest |x| and |y| in normalised device coordinates over the vertices (≥ 1 when some
// vertex is behind the eye or outside the view).
float ndc_extent(const mesh::TriangleMesh& mesh, const Camera& cam, float aspect) {
    const glm::mat4 pv = cam.projection(aspect) * cam.view();
    float m = 0.0f;
    for (const auto& p : mesh.positions) {
        glm::vec4 c = pv * glm::vec4(p, 1.0f);
        if (c.w <= 1e-6f) return 1e9f;
        m = std::max(m, std::max(std::abs(c.x), std::abs(c.y)) / c.w);
    }
    return m;
}
}  // namespace

Camera frame_model(const mesh::TriangleMesh& mesh, float aspect, glm::vec3 direction,
                   float fov_y_deg, float margin, bool orthographic) {
    Camera cam;
    cam.fov_y_deg = fov_y_deg;
    const glm::vec3 c = mesh.bounds().center();
    const float r = std::max(mesh.bounding_radius(), 1e-6f);
    const glm::vec3 dir = glm::normalize(direction);
    cam.target = c;
    if (orthographic) {
        // The projection is linear: the extent at half height 1, times the margin, is the one.
        cam.orthographic = true;
        cam.eye = c - dir * (3.0f * r);
        cam.half_height = 1.0f;
        fit_clip_planes(cam, c, r);
        cam.half_height = std::max(ndc_extent(mesh, cam, aspect) * margin, 1e-6f * r);
        return cam;
    }
    // Far enough for the bounding sphere to fit: a safe start.
    float half_v = glm::radians(fov_y_deg) * 0.5f;
    float half = std::min(half_v, std::atan(std::tan(half_v) * aspect));
    float far_d = margin * r / std::sin(half);
    // Then move in until the model's own outline fills the view up to the margin: the
    // projected extent shrinks as the distance grows, so bisect on the distance.
    float near_d = std::min(far_d, r * 1.001f);
    for (int i = 0; i < 40 && far_d - near_d > 1e-5f * far_d; ++i) {
        float d = 0.5f * (near_d + far_d);
        cam.eye = c - dir * d;
        (ndc_extent(mesh, cam, aspect) * margin > 1.0f ? near_d : far_d) = d;
    }
    cam.eye = c - dir * far_d;
    fit_clip_planes(cam, c, r);
    return cam;
}

Camera camera_from_file(const mesh::FileCamera& fc, const mesh::TriangleMesh& mesh) {
    return camera_from_file(fc, mesh.bounds().center(), std::max(mesh.bounding_radius(), 1e-6f));
}

Camera camera_from_file(const mesh::FileCamera& fc, const glm::vec3& centre, float radius) {
    if (fc.orthographic && !(fc.half_height > 0.0f))
        throw InputError("it is orthographic with no height");
    if (!fc.orthographic && !(fc.fov_y_deg > 1.0f && fc.fov_y_deg < 170.0f))
        throw InputError(
            fmt::format("its field of view, {:.2f}°, is outside (1°, 170°)", fc.fov_y_deg));
    Camera cam;
    cam.eye = fc.eye;
    cam.up = fc.up;
    if (fc.orthographic) {
        cam.orthographic = true;
        cam.half_height = fc.half_height;
    } else {
        cam.fov_y_deg = fc.fov_y_deg;
    }
    const float ahead = std::max(glm::dot(centre - fc.eye, fc.direction), 1e-3f * radius);
    cam.target = fc.eye + fc.direction * ahead;
    fit_clip_planes(cam, centre, radius);
    if (fc.near_plane > 0.0f) cam.near_plane = fc.near_plane;
    if (fc.far_plane > cam.near_plane) cam.far_plane = fc.far_plane;
    return cam;
}

}  // namespace depict::scene
