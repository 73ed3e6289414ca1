#pragma once
//! \file The keyframe animations of a mesh file (glTF animations, Collada clips, FBX takes, 3DS
//! tracks through assimp), played: each node's translation, rotation and scale at a time
//! (linear between keys, rotations along the shorter arc, the first and last keys held outside
//! them), composed down the hierarchy; what they do to each object as a model matrix from its
//! rest pose (where its vertices are stored) and to the file's cameras.

#include <glm/mat4x4.hpp>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "depict/mesh/mesh.h"

namespace depict::scene {

//! \brief A deforming mesh at one time (FileAnimation::deformed): its vertices in the world,
//! and for each object that deforms the similarity that best fits its motion (Umeyama's least
//! squares) with its vertices and normals in that similarity's frame — so a renderer drawing
//! `local` with `fits` as the object's model matrix draws the deformation exactly, while all
//! that follows an object's model (pattern tracking, painterly strokes, motion vectors) follows
//! its fitted similarity.
struct DeformedPose {
    std::vector<glm::vec3> world;  //!< every vertex (a rigid object's: as stored, unmoved)
    std::vector<glm::vec3> local, local_normals;  //!< per vertex, in its object's fitted frame
    std::vector<glm::mat4> fits;                  //!< per object (identity where it is rigid)
    std::vector<char> deforms;                    //!< per object
};

class FileAnimation {
  public:
    //! \brief Animation `index` of `graph`, played at `fps` output frames a second from its
    //! time `start` (seconds, or the file's frames when it states no rate) at output frame 0.
    //! With `deforming` (a mesh with a mesh::Deformation, at rest) the animation also skins and
    //! morphs its vertices (deformed()).
    FileAnimation(std::shared_ptr<const mesh::NodeGraph> graph, std::size_t index, double fps,
                  double start = 0.0,
                  std::shared_ptr<const mesh::TriangleMesh> deforming = nullptr);

    const mesh::NodeAnimation& animation() const { return graph_->animations[index_]; }
    //! \brief The animation's time at output frame i: start + i / fps seconds, or the file's
    //! frame start + i when it states no rate (mesh::NodeAnimation::in_frames).
    double time(int frame) const;
    //! \brief Output frames from the start to the last key, both included (at least one).
    int frame_count() const;
    //! \brief Every node's world transform at time t.
    std::vector<glm::mat4> node_worlds(double t) const;
    //! \brief Per object, the model matrix taking its rest-pose vertices to time t (identity
    //! for an object no key moves; a deforming object's fitted similarity, DeformedPose).
    std::vector<glm::mat4> object_models(double t) const;
    //! \brief The same animation skinning and morphing `mesh` (a copy is kept), or itself when
    //! `mesh` has no deformation.
    std::shared_ptr<const FileAnimation> deforming(const mesh::TriangleMesh& mesh) const;
    //! \brief Whether the mesh deforms (bones or morph targets).
    bool deforms() const { return deforming_ != nullptr; }
    //! \brief The deforming mesh at time t: morph targets blended by their weights at t (the
    //! file's own weights where no key sets them), then each skinned vertex moved by its bones'
    //! nodes (linear blend skinning), a morphed but unskinned object by its node; normals
    //! blended alike (recomputed where targets move vertices). Null when nothing deforms. The
    //! last time's is kept, so that the renderers of one frame share it.
    std::shared_ptr<const DeformedPose> deformed(double t) const;
    //! \brief The weight of target `index` of `object` at time t.
    float morph_weight(std::size_t object, std::uint32_t index, float rest, double t) const;
    //! \brief The file camera `c` where its node is at time t (itself when it has no node).
    mesh::FileCamera camera(const mesh::FileCamera& c, double t) const;

  private:
    std::shared_ptr<const mesh::NodeGraph> graph_;
    std::size_t index_;
    double fps_, start_;
    std::vector<int> keyed_;               //!< per node, its channel in the animation (-1: none)
    std::vector<glm::mat4> rest_inverse_;  //!< per node, its rest world transform, inverted
    //! Per object, its node's motion from rest, from the nodes' world transforms.
    std::vector<glm::mat4> rigid_models(const std::vector<glm::mat4>& node_worlds) const;
    std::shared_ptr<const DeformedPose> compute(double t) const;
    std::shared_ptr<const mesh::TriangleMesh> deforming_;
    std::vector<char> object_deforms_;
    std::vector<std::vector<std::uint32_t>> object_vertices_;  //!< per object
    std::vector<std::vector<std::uint32_t>> target_vertices_;  //!< per target, where it moves
    mutable std::mutex cache_mutex_;
    mutable double cached_t_ = 0.0;
    mutable std::shared_ptr<const DeformedPose> cached_;
};

//! \brief The animation `which` (a name or an index) of `mesh`. \throw InputError when the
//! file has none or not that one (the message lists them).
std::size_t find_animation(const mesh::TriangleMesh& mesh, const std::string& which);

//! \brief "0 'walk' 2.50 s, 3 nodes": an animation as --animation's messages and --list show it.
std::string describe_animation(const mesh::NodeAnimation& a, std::size_t index);

}  // namespace depict::scene
