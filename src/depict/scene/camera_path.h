#pragma once
//! \file Camera paths: how the camera moves over the frames of an animation.
//!
//! A path is a list of moves joined by '+', each `kind:args`, all applied together over the
//! normalised time t = frame / (frames − 1) (t = 0 for a single frame):
//!   orbit:DEG[,ELEVATION_DEG]  turn around the target about the up axis
//!   pan:DX,DY                  move eye and target sideways, in units of the framing radius
//!   zoom:FACTOR                narrow the field of view (orthographic: its height) by FACTOR
//!   dolly:FACTOR               multiply the eye-target distance (orthographic: the height) by
//!   FACTOR roll:DEG                   rotate about the focal axis keyframes:FILE.json
//!   [{"t":0,"eye":[x,y,z],"target":[...],"fov":35}, ...], linear
//! Example: `orbit:360`, `orbit:90+dolly:0.6`.

#include <string>
#include <vector>

#include "depict/scene/camera.h"

namespace depict::scene {

struct CameraKey {
    float t = 0.0f;
    glm::vec3 eye{0.0f}, target{0.0f};
    float fov_y_deg = 35.0f;
    float roll_deg = 0.0f;
};

struct CameraMove {
    enum class Kind { Orbit, Pan, Zoom, Dolly, Roll, Keyframes } kind = Kind::Orbit;
    float a = 0.0f, b = 0.0f;
    std::vector<CameraKey> keys;
};

//! \brief A finite number written as the whole of `token`; \throw InputError "`context`: 'TOKEN'
//! is not a number" otherwise (context names the part of a description being read).
float parse_number(const std::string& token, const std::string& context);

class CameraPath {
  public:
    CameraPath() = default;
    //! \brief Parse a path description (see the file comment). `radius` scales pans.
    //! \throw InputError naming the bad part.
    static CameraPath parse(const std::string& spec);

    //! \brief The camera at normalised time t ∈ [0, 1], starting from `base`; `radius` is the
    //! framed model's radius (for pans and clip planes).
    Camera at(const Camera& base, float t, float radius) const;
    //! \brief Time of frame i of n.
    static float frame_time(int i, int n) { return n <= 1 ? 0.0f : float(i) / float(n - 1); }
    bool empty() const { return moves_.empty(); }
    const std::vector<CameraMove>& moves() const { return moves_; }

  private:
    std::vector<CameraMove> moves_;
};

}  // namespace depict::scene
