#pragma once
//! \file Curvature magnitude per vertex, an attribute for X-Toon's detail maps: the mean over a
//! vertex's edges of the normal change per unit length, |n_i − n_j| / |x_i − x_j|, which is
//! 1/R on a sphere of radius R (and grows with |κ1| + |κ2| in general).

#include <vector>

#include "depict/mesh/mesh.h"

namespace depict::mesh {

//! \brief Curvature magnitude at every vertex (needs normals), in inverse model units.
std::vector<float> curvature_magnitude(const TriangleMesh& mesh);

}  // namespace depict::mesh
