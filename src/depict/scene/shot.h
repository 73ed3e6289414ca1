#pragma once
//! \file A shot: what an animation of `frames` frames shows at each of them — the camera along
//! its path, the objects moving on their own, the lights turning — so that frame i is the same
//! whoever renders it (`depict render`, a shard of a sequence on another machine, the studio,
//! the Python package).

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <memory>
#include <optional>
#include <vector>

#include "depict/scene/animation.h"
#include "depict/scene/camera.h"
#include "depict/scene/camera_path.h"
#include "depict/scene/object_motion.h"
#include "depict/scene/style.h"

namespace depict::scene {

struct Shot {
    int frames = 1;
    CameraPath path;
    Camera base;          //!< the camera at time 0, before the path moves it
    float radius = 1.0f;  //!< the framed model's bounding radius (pans, clip planes, moves)
    ObjectMotion motion;
    std::vector<glm::vec3> centres;  //!< per object, its bounding-box centre (motion pivots)
    float light_orbit_deg = 0.0f;    //!< how far the lights turn about the up axis by the end
    //! The file's keyframe animation played over the frames (null: none): it moves the objects
    //! (before `motion`) and, when the base camera is the file's `file_camera`, the camera.
    std::shared_ptr<const FileAnimation> animation;
    std::optional<mesh::FileCamera> file_camera;
    glm::vec3 model_centre{0.0f};  //!< the model's centre (a moving file camera's target)

    float time(int i) const { return CameraPath::frame_time(i, frames); }
    //! \brief The camera at frame i before the path moves it: the base, or the file camera
    //! where the animation puts it.
    Camera base_at(int i) const;
    //! \brief The camera at frame i: base_at(i) moved along the path.
    Camera camera(int i) const { return path.at(base_at(i), time(i), radius); }
    //! \brief The objects' model matrices at frame i (empty when nothing moves).
    std::vector<glm::mat4> models(int i) const;
    //! \brief A deforming mesh's vertices at frame i, each object's in the frame its model
    //! matrix moves (FileAnimation::deformed); null when nothing deforms.
    std::shared_ptr<const DeformedPose> deformed(int i) const;
    //! \brief `mesh` where frame i puts it: deformed, then placed by models(i).
    mesh::TriangleMesh posed(const mesh::TriangleMesh& mesh, int i) const;
    //! \brief `style` with its lights where they are at frame i.
    Style lights(const Style& style, int i) const;
    //! \brief A hash of every camera, model matrix and light turn of the shot's frames: two
    //! shots with the same fingerprint show the same frames.
    std::uint64_t fingerprint() const;
};

//! \brief The objects' model matrices at frame i of n: the file animation's (if any), then the
//! motion's (if any) after it; empty when nothing moves.
std::vector<glm::mat4> object_models(const ObjectMotion& motion,
                                     const std::vector<glm::vec3>& centres, float radius,
                                     const FileAnimation* animation, int i, int n);

}  // namespace depict::scene
