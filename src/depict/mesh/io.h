#pragma once
//! \file Loading meshes: OBJ, PLY, STL, OFF, glTF/GLB, FBX, DAE and the other formats assimp
//! reads, plus the npm `bunny` package's format (`exports.positions=[...]; exports.cells=[...]`,
//! or the same two arrays as JSON). Every object of a file lands in one TriangleMesh with its
//! object id; positions are welded and normals recomputed (angle-weighted).

#include <filesystem>
#include <string>

#include "depict/mesh/mesh.h"

namespace depict::mesh {

//! \brief Load a mesh file, or a built-in one named `builtin:sphere`, `builtin:torus`,
//! `builtin:terrain` (procedural.h).
//! \throw InputError for a missing, unreadable, empty, degenerate or non-finite mesh.
TriangleMesh load_mesh(const std::string& path_or_builtin);

//! \brief Parse the npm bunny format from text; `name` is used in error messages.
TriangleMesh parse_positions_cells(const std::string& text, const std::string& name);

}  // namespace depict::mesh
