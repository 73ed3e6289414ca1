#pragma once
//! \file Loading meshes: OBJ, PLY, STL, OFF, glTF/GLB, FBX, DAE and the other formats assimp
//! reads, plus the npm `bunny` package's format (`exports.positions=[...]; exports.cells=[...]`,
//! or the same two arrays as JSON). Every object of a file lands in one TriangleMesh with its
//! object id; positions are welded and normals recomputed (angle-weighted).

#include <cstddef>
#include <filesystem>
#include <string>

#include "depict/mesh/mesh.h"

namespace depict::mesh {

//! \brief What a mesh file may cost to read. The importer (assimp) runs in a child process
//! under these limits, so a damaged file that makes it loop, exhaust memory or abort ends as an
//! InputError ("FILE: not a readable mesh: reason"), never a hang or a crash of depict.
struct MeshLimits {
    //! Largest mesh accepted (triangles after triangulation), checked before it is copied.
    std::size_t max_triangles = 50'000'000;
    //! Time to read a file, per 100 MB started (a 5 MB file has 10 s, a 250 MB one 30 s).
    double seconds_per_100mb = 10.0;
    //! Address space of the reading process (0: the default, 3/4 of the physical memory,
    //! at least 2 GiB; no limit in sanitizer builds, whose shadow memory needs the space).
    std::size_t memory_bytes = 0;
};

//! \brief Load a mesh file, or a built-in one named `builtin:sphere`, `builtin:torus`,
//! `builtin:terrain` (procedural.h).
//! \throw InputError for a missing, unreadable, empty, degenerate, non-finite or too large
//! mesh, and for a file the importer cannot read within `limits`.
TriangleMesh load_mesh(const std::string& path_or_builtin, const MeshLimits& limits = {});

//! \brief Parse the npm bunny format from text; `name` is used in error messages.
TriangleMesh parse_positions_cells(const std::string& text, const std::string& name);

}  // namespace depict::mesh
