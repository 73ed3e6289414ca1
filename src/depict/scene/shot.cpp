#include "depict/scene/shot.h"

#include "depict/core/binary.h"

namespace depict::scene {

std::vector<glm::mat4> object_models(const ObjectMotion& motion,
                                     const std::vector<glm::vec3>& centres, float radius,
                                     const FileAnimation* animation, int i, int n) {
    std::vector<glm::mat4> keyed;
    if (animation) keyed = animation->object_models(animation->time(i));
    if (motion.empty()) return keyed;
    std::vector<glm::mat4> moved = motion.at(CameraPath::frame_time(i, n), centres, radius);
    for (std::size_t k = 0; k < moved.size() && k < keyed.size(); ++k)
        moved[k] = moved[k] * keyed[k];
    return moved;
}

std::vector<glm::mat4> Shot::models(int i) const {
    return object_models(motion, centres, radius, animation.get(), i, frames);
}

std::shared_ptr<const DeformedPose> Shot::deformed(int i) const {
    return animation ? animation->deformed(animation->time(i)) : nullptr;
}

mesh::TriangleMesh Shot::posed(const mesh::TriangleMesh& mesh, int i) const {
    const std::vector<glm::mat4> m = models(i);
    const auto d = deformed(i);
    if (!d || d->local.size() != mesh.positions.size())
        return m.empty() ? mesh : mesh::posed(mesh, m);
    mesh::TriangleMesh shape = mesh;
    shape.positions = d->local;
    shape.normals = d->local_normals;
    return m.empty() ? shape : mesh::posed(shape, m);
}

Camera Shot::base_at(int i) const {
    if (!animation || !file_camera || file_camera->node < 0) return base;
    const mesh::FileCamera fc = animation->camera(*file_camera, animation->time(i));
    return camera_from_file(fc, model_centre, radius);
}

Style Shot::lights(const Style& style, int i) const {
    return lights_turned(style, light_orbit_deg * time(i));
}

std::uint64_t Shot::fingerprint() const {
    // What the frames show, not how it was described: two descriptions of the same motion
    // (orbit:360 and keyframes along it) may share a fingerprint, which is what a render state
    // needs.
    Fnv1a h;
    h.add(frames);
    h.add(light_orbit_deg);
    for (int i = 0; i < frames; ++i) {
        const Camera c = camera(i);
        h.add(c.eye);
        h.add(c.target);
        h.add(c.up);
        h.add(c.fov_y_deg);
        h.add(c.near_plane);
        h.add(c.far_plane);
        h.add(c.roll_deg);
        if (c.orthographic) h.add(c.half_height);  // perspective shots keep their fingerprints
        h.add_all(models(i));
    }
    return h.value();
}

}  // namespace depict::scene
