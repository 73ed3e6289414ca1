#pragma once
//! \file Curvature of triangle meshes.
//!
//! - curvature_magnitude: a cheap per-vertex magnitude for X-Toon's detail maps, the mean over a
//!   vertex's edges of |n_i − n_j| / |x_i − x_j| (1/R on a sphere of radius R).
//! - estimate_curvatures: principal curvatures and directions and the derivative of curvature
//!   per vertex, after Rusinkiewicz 2004, "Estimating curvatures and their derivatives on
//!   triangle meshes": per face, least-squares fits of the second fundamental form to the
//!   normal differences along its edges, then of the curvature derivative tensor to the
//!   differences of the vertices' tensors; both are rotated into each vertex's tangent frame
//!   and averaged with the vertex's Voronoi area in the face (Meyer et al. 2003). Used by the
//!   line extractor (suggestive contours) and the painterly renderer (stroke orientation).
//!
//! Sign convention: the normal difference along an edge, dn ≈ II(e), so curvatures are
//! positive where the surface bends away from its normal: +1/R on a sphere of radius R with
//! outward normals, negative in saddle-free concave regions.

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "depict/mesh/mesh.h"

namespace depict::mesh {

//! \brief Curvature magnitude at every vertex (needs normals), in inverse model units.
std::vector<float> curvature_magnitude(const TriangleMesh& mesh);

struct Curvatures {
    std::vector<float> k1, k2;          //!< principal curvatures, |k1| ≥ |k2|
    std::vector<glm::vec3> dir1, dir2;  //!< unit principal directions; dir2 = n × dir1
    //! Derivative of curvature C = ∇II in the frame (dir1, dir2): C(e1,e1,e1), C(e1,e1,e2),
    //! C(e1,e2,e2), C(e2,e2,e2). C(a,b,c) is symmetric: the change of II(b, c) along a.
    std::vector<glm::vec4> dcurv;

    //! \brief II(a, a) at vertex i for a tangent vector a (normal curvature times |a|²).
    float normal_curvature(std::size_t i, glm::vec3 a) const;
    //! \brief C(a, b, c) at vertex i for tangent vectors a, b, c.
    float derivative(std::size_t i, glm::vec3 a, glm::vec3 b, glm::vec3 c) const;
};

//! \brief Rusinkiewicz's estimator at every vertex (needs unit vertex normals). Vertices of no
//! triangle get zero curvature and an arbitrary tangent frame.
Curvatures estimate_curvatures(const TriangleMesh& mesh);

}  // namespace depict::mesh
