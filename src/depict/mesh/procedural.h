#pragma once
//! \file Procedural meshes for embedded defaults, tests and benchmarks.

#include <cstdint>
#include <string>

#include "depict/mesh/mesh.h"

namespace depict::mesh {

//! \brief UV sphere of `radius` centred at the origin (`rings` ≥ 2, `segments` ≥ 3).
TriangleMesh make_sphere(float radius = 1.0f, int rings = 48, int segments = 96);
//! \brief Torus around the y axis: ring radius R, tube radius r.
TriangleMesh make_torus(float R = 1.0f, float r = 0.35f, int ring_segments = 96,
                        int tube_segments = 48);
//! \brief Height field over [-1, 1]² (y up) from seeded fractal value noise:
//! 2·cells² triangles.
TriangleMesh make_terrain(int cells = 256, std::uint64_t seed = 1, float height = 0.35f);
//! \brief Axis-aligned cube of half-size `h` with flat faces (vertices not shared between faces).
TriangleMesh make_cube(float h = 1.0f);

//! \brief Two objects side by side: a torus (object 0, "torus", centred at x = −1.4, its ring
//! facing +z) and a unit sphere (object 1, "sphere", at x = +1.4), for objects moving on
//! their own.
TriangleMesh make_pair();

//! \brief A built-in mesh by name: sphere, torus, terrain[:CELLS], cube, pair.
//! \throw InputError for an unknown name.
TriangleMesh builtin_mesh(const std::string& name);

}  // namespace depict::mesh
