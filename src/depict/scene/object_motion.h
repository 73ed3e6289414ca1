#pragma once
//! \file Objects moving on their own over an animation, beside the camera's path: each object
//! of a mesh (its object id) can spin about an axis through its centre, translate and scale,
//! all as rigid (similarity) motions, so silhouettes stay exact and the renderers only need one
//! model matrix per object.
//!
//! A description is a list of moves joined by '+', each `OBJECT:kind:args`, applied together
//! over the normalised time t ∈ [0, 1]; OBJECT is an object id or `*` for all:
//!   K:spin:DEG[,AXIS]     turn DEG degrees about an axis through the object's centre; AXIS is
//!                         x, y, z (world axes, default y) or three numbers ax,ay,az
//!   K:move:DX,DY,DZ       translate, in units of the framed model's radius
//!   K:scale:FACTOR        scale about the centre, FACTOR at the end (> 0)
//! Example: `0:spin:90,y+1:spin:60,x+1:move:0.3,0,0`.

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace depict::scene {

struct ObjectMove {
    enum class Kind { Spin, Move, Scale } kind = Kind::Spin;
    //! The object id it moves; kAll for every object.
    std::uint32_t object = 0;
    static constexpr std::uint32_t kAll = 0xffffffffu;
    float amount = 0.0f;                 //!< spin: degrees; scale: the factor at t = 1
    glm::vec3 vector{0.0f, 1.0f, 0.0f};  //!< spin: the unit axis; move: the offset (radii)
};

class ObjectMotion {
  public:
    ObjectMotion() = default;
    //! \brief Parse a description (see the file comment); `object_count` bounds the ids.
    //! \throw InputError naming the bad part.
    static ObjectMotion parse(const std::string& spec, std::size_t object_count);
    bool empty() const { return moves_.empty(); }
    const std::vector<ObjectMove>& moves() const { return moves_; }

    //! \brief The model matrix of every object at time t: `centres[k]` is object k's centre
    //! (the pivot of spins and scales), `radius` the unit of moves. Objects without a move get
    //! the identity. Moves of one object compose in the order written (each about the centre
    //! as moved by the moves before it).
    std::vector<glm::mat4> at(float t, const std::vector<glm::vec3>& centres, float radius) const;

  private:
    std::vector<ObjectMove> moves_;
};

}  // namespace depict::scene
