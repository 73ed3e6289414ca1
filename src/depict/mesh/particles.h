#pragma once
//! \file The particles of painterly rendering (thesis ch. 3.4): one particle per triangle,
//! slightly jittered, in an octree refined until one particle per leaf; each inner node takes
//! the child particle closest to its cell's centre and every cell is refitted to its subtree's
//! bounding box. Each frame a level-order traversal cuts the tree where the projected size of a
//! subtree falls under k·ε, and triangles still too large are subdivided on the fly, so the
//! strokes cover the picture at any zoom. Particle ids are stable from frame to frame.

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <vector>

#include "depict/mesh/mesh.h"

namespace depict::mesh {

//! \brief A particle chosen for this frame: where a stroke is anchored.
struct Anchor {
    //! Stable id: triangle + 1 in the low 32 bits; a runtime subdivision adds its path (2 bits a
    //! level under a leading 1) in the high bits.
    std::uint64_t id = 0;
    glm::vec3 position{0.0f}, normal{0.0f, 0.0f, 1.0f};
    std::uint32_t object = 0;
};

struct SelectionStats {
    std::size_t visited = 0, selected = 0, subdivided = 0;
    //! The anchor budget ran out: refinement stopped early in some part of the tree.
    bool truncated = false;
};

class ParticleTree {
  public:
    //! \brief Build the tree over the triangles of `object` (−1: all); `jitter` moves each
    //! particle from its triangle's centroid by up to this fraction toward the corners
    //! (barycentric), seeded by `seed`. Ids use the mesh's own triangle numbers, so the trees of
    //! several objects of one mesh never share an id. \throw InputError when there is no
    //! triangle.
    explicit ParticleTree(const TriangleMesh& mesh, std::uint64_t seed = 1, float jitter = 0.2f,
                          int object = -1);

    //! \brief The anchors for a camera: `view_proj` world to clip, a width×height picture,
    //! `min_size` = k·ε in pixels. A node's children are visited when its subtree's projected
    //! size (for an inner node the diameter of its box's bounding sphere at the centre's depth;
    //! for a triangle its longest edge on the screen) exceeds min_size
    //! times the node's own factor, drawn once in [½, 1] (log-uniform) — so on an evenly
    //! tessellated surface the nodes of one level do not all refine at the same zoom, and the
    //! density of anchors in the picture changes smoothly, while every node still refines once
    //! it exceeds min_size (the coverage guarantee);
    //! a leaf that does is subdivided (its triangle split 4 ways, recursively, at most 12
    //! levels). Nodes wholly behind the eye or off screen (by more than `margin` pixels) are not
    //! refined. `out` is cleared; ids are unique. Runs on several threads; the result does not
    //! depend on how many.
    //! `max_anchors` bounds the work (a camera an inch from a large triangle would otherwise
    //! split it 4¹² ways): each share of the tree gets its part of the budget and stops
    //! refining when it is spent (SelectionStats::truncated), so the result stays the same
    //! whatever the threads.
    void select(const glm::mat4& view_proj, int width, int height, float min_size,
                std::vector<Anchor>& out, SelectionStats* stats = nullptr, float margin = 32.0f,
                std::size_t max_anchors = 8u << 20) const;

    //! \brief The same tree on the same triangles moved (a deforming mesh's frame: `mesh` has
    //! the tree's mesh's triangles with other vertices): each particle where its barycentric
    //! place is now, the boxes refitted; the hierarchy, the ids and the particles each node
    //! takes stay, so strokes anchored on them ride the surface as it bends.
    void refit(const std::vector<glm::uvec3>& triangles, const std::vector<glm::vec3>& positions,
               const std::vector<glm::vec3>& normals);

    std::size_t particle_count() const { return global_.size(); }
    std::size_t node_count() const { return cut_nodes_.size(); }
    //! \brief The depth of the tree (1 for a single leaf).
    int depth() const { return depth_; }

  private:
    struct Node {
        glm::vec3 lo{0.0f}, hi{0.0f};   //!< the subtree's bounding box (its triangles)
        std::uint32_t particle = 0;     //!< the triangle (local number) whose particle it has
        std::uint32_t first_child = 0;  //!< a leaf: the index of its corners in corners_
        std::uint16_t child_count = 0;
        std::uint16_t parents_particle = 0;  //!< 1: the parent took this node's particle
        float threshold = 1.0f;              //!< this node's share of min_size, in [½, 1]
    };
    void build(std::uint32_t node, std::vector<std::uint32_t>& items, std::size_t begin,
               std::size_t end, glm::vec3 cell_lo, glm::vec3 cell_hi, int level);
    struct View;  // the camera and the budget of one share of the tree
    //! One node of the cut: emit its particle (unless its parent has it), and queue its
    //! children on `pending` (or subdivide its triangle) when it is too large on the screen.
    void visit(const View& v, std::uint32_t id, std::vector<Anchor>& out,
               std::vector<std::uint32_t>& pending, SelectionStats& st) const;
    void subdivide(const View& v, std::uint32_t tri, const glm::vec3 bary[3], std::uint64_t path,
                   int level, std::vector<Anchor>& out, SelectionStats& st) const;
    Anchor at(std::uint32_t tri, glm::vec3 bary, std::uint64_t id) const;

    // Per triangle of the tree (local numbers): its number in the mesh, object, corners and
    // corner normals (three each).
    std::vector<std::uint32_t> global_, tri_object_;
    std::vector<glm::vec3> positions_, normals_;
    std::vector<Anchor> particles_;  //!< per triangle, while building (node_particles_ after)
    std::vector<Node> nodes_;        //!< while building (cut_nodes_ after)
    //! What the cut reads of a node, 32 bytes (two to a cache line): its box as the sphere the
    //! cut projects, computed once here instead of at every visit.
    struct CutNode {
        glm::vec3 centre{0.0f};
        float radius = 0.0f;
        std::uint32_t first_child = 0;
        std::uint16_t child_count = 0;
        std::uint16_t parents_particle = 0;
        float threshold = 1.0f;
        std::uint32_t particle = 0;
    };
    std::vector<CutNode> cut_nodes_;
    std::vector<Anchor> node_particles_;  //!< particles_[nodes_[i].particle], in node order
    std::vector<glm::vec3> corners_;      //!< the leaves' triangles, three corners each, in order
    int depth_ = 0;
    float jitter_ = 0.2f;     //!< the particles' jitter, for the ones run-time subdivision makes
    std::uint64_t seed_ = 1;  //!< the particles' seed (refit places them again)
};

}  // namespace depict::mesh
