#pragma once
//! \file The keyframe animations of a mesh file (glTF animations, Collada clips, FBX takes, 3DS
//! tracks through assimp), played: each node's translation, rotation and scale at a time
//! (linear between keys, rotations along the shorter arc, the first and last keys held outside
//! them), composed down the hierarchy; what they do to each object as a model matrix from its
//! rest pose (where its vertices are stored) and to the file's cameras.

#include <glm/mat4x4.hpp>
#include <memory>
#include <string>
#include <vector>

#include "depict/mesh/mesh.h"

namespace depict::scene {

class FileAnimation {
  public:
    //! \brief Animation `index` of `graph`, played at `fps` output frames a second from its
    //! time `start` (seconds, or the file's frames when it states no rate) at output frame 0.
    FileAnimation(std::shared_ptr<const mesh::NodeGraph> graph, std::size_t index, double fps,
                  double start = 0.0);

    const mesh::NodeAnimation& animation() const { return graph_->animations[index_]; }
    //! \brief The animation's time at output frame i: start + i / fps seconds, or the file's
    //! frame start + i when it states no rate (mesh::NodeAnimation::in_frames).
    double time(int frame) const;
    //! \brief Output frames from the start to the last key, both included (at least one).
    int frame_count() const;
    //! \brief Every node's world transform at time t.
    std::vector<glm::mat4> node_worlds(double t) const;
    //! \brief Per object, the model matrix taking its rest-pose vertices to time t (identity
    //! for an object no key moves).
    std::vector<glm::mat4> object_models(double t) const;
    //! \brief The file camera `c` where its node is at time t (itself when it has no node).
    mesh::FileCamera camera(const mesh::FileCamera& c, double t) const;

  private:
    std::shared_ptr<const mesh::NodeGraph> graph_;
    std::size_t index_;
    double fps_, start_;
    std::vector<int> keyed_;               //!< per node, its channel in the animation (-1: none)
    std::vector<glm::mat4> rest_inverse_;  //!< per node, its rest world transform, inverted
};

//! \brief The animation `which` (a name or an index) of `mesh`. \throw InputError when the
//! file has none or not that one (the message lists them).
std::size_t find_animation(const mesh::TriangleMesh& mesh, const std::string& which);

//! \brief "0 'walk' 2.50 s, 3 nodes": an animation as --animation's messages and --list show it.
std::string describe_animation(const mesh::NodeAnimation& a, std::size_t index);

}  // namespace depict::scene
