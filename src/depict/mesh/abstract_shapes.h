#pragma once
//! \file Abstracted shapes for X-Toon's shape detail (thesis §2.3): per-vertex normals of a
//! simpler shape in one-to-one correspondence with the mesh — a smoothed copy of the mesh, an
//! enclosing ellipsoid (from the bounding box or a PCA-oriented box), a cylinder along the
//! principal elongation, a sphere. Positions never move, so silhouettes stay exact; only the
//! normals used for shading change. Every returned normal is unit length and finite.

#include <string>
#include <vector>

#include "depict/mesh/mesh.h"

namespace depict::mesh {

enum class Abstraction { None, Smoothed, Ellipsoid, EllipsoidPca, Cylinder, Sphere };

//! \brief Parse "none", "smoothed", "ellipsoid", "ellipsoid-pca", "cylinder", "sphere".
//! \throw InputError listing the names.
Abstraction parse_abstraction(const std::string& name);

//! \brief Smoothed normals: `iterations` rounds of moving each normal toward the mean of its
//! neighbours' by `strength` ∈ [0, 1] (iterated neighbourhood averaging), renormalised.
std::vector<glm::vec3> smoothed_normals(const TriangleMesh& mesh, int iterations, float strength);

//! \brief Principal frame of the vertices: centroid and axes sorted by decreasing variance.
struct PrincipalFrame {
    glm::vec3 center{0.0f};
    glm::vec3 axis[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    glm::vec3 half_extent{1.0f};  //!< of the vertices along each axis
};
PrincipalFrame principal_frame(const TriangleMesh& mesh);

//! \brief Normals of the abstracted shape at every vertex. Where the analytic normal is
//! undefined (a vertex at the centre, or on the cylinder's axis), the mesh normal is projected
//! onto what is defined, or used as it is, so no normal degenerates.
std::vector<glm::vec3> abstract_normals(const TriangleMesh& mesh, Abstraction a,
                                        int iterations = 20, float strength = 0.5f);

}  // namespace depict::mesh
