#pragma once
//! \file Delaunay triangulation of 2D points, as the dual of Boost.Polygon's Voronoi diagram
//! (robust predicates on integer coordinates; points are snapped to a grid of 1/1024 of the
//! input's extent divided by 2^20, far below any drawing's precision). Used for the
//! neighbourhoods of stroke-pattern elements (thesis ch. 8.1.3).

#include <array>
#include <glm/vec2.hpp>
#include <utility>
#include <vector>

namespace depict::geom {

struct Triangulation {
    std::vector<std::array<int, 3>> triangles;  //!< counter-clockwise or not, vertex indices
    std::vector<std::pair<int, int>> edges;     //!< every Delaunay edge once, i < j
};

//! \brief Triangulate `points` (duplicates are merged onto their first occurrence: they get no
//! edge of their own).
Triangulation delaunay(const std::vector<glm::dvec2>& points);

//! \brief The edges of triangles with no angle above `max_angle` (2π/3 in ch. 8.1.3): the long
//! degenerate edges along the hull are dropped. Sorted, unique, i < j.
std::vector<std::pair<int, int>> unskewed_edges(const std::vector<glm::dvec2>& points,
                                                const Triangulation& t, double max_angle);

}  // namespace depict::geom
