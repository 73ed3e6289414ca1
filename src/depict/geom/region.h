#pragma once
//! \file Planar regions bounded by closed polylines, filled by the even-odd rule (holes are
//! rings inside rings; a self-intersecting ring fills as SVG's fill-rule="evenodd" draws it),
//! their area, point membership, and evenly spread points inside them by Lloyd relaxation
//! (thesis ch. 8.2.2).

#include <glm/vec2.hpp>
#include <vector>

#include "depict/core/rng.h"

namespace depict::geom {

struct Region {
    std::vector<std::vector<glm::dvec2>> rings;  //!< each implicitly closed

    static Region rectangle(double x, double y, double w, double h);
    bool empty() const;
    //! \brief Bounding box (min, max).
    std::pair<glm::dvec2, glm::dvec2> bounds() const;
    //! \brief Even-odd membership.
    bool contains(glm::dvec2 p) const;
    //! \brief Area of the even-odd fill (exact for polygons: scanlines at every vertex height).
    double area() const;
};

//! \brief `n` points spread evenly inside the region: a discrete Lloyd relaxation (k-means on a
//! fine uniform sampling of the region, about `samples_per_point` samples each), started from
//! a seeded random subset of the samples, `iterations` rounds. Converges toward a centroidal
//! Voronoi tessellation; points stay on samples of the region.
std::vector<glm::dvec2> lloyd_points(const Region& r, int n, Rng& rng, int iterations = 30,
                                     int samples_per_point = 16);

//! \brief `n` points evenly spread along an open polyline of arc length L, at (i + ½) L / n:
//! the centroidal Voronoi tessellation of a segment (the fixed point of 1D Lloyd).
//! `tangents` (when not null) receives the unit tangent at each point.
std::vector<glm::dvec2> points_along(const std::vector<glm::dvec2>& path, int n,
                                     std::vector<glm::dvec2>* tangents = nullptr);
double path_length(const std::vector<glm::dvec2>& path);

}  // namespace depict::geom
