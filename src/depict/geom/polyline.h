#pragma once
//! \file Polyline utilities every drawing algorithm needs: arc length, resampling at a fixed
//! step, Catmull-Rom smoothing, and a uniform grid for nearest-sample queries (Hausdorff
//! distances: geom/hausdorff.h).

#include <cstdint>
#include <glm/vec2.hpp>
#include <utility>
#include <vector>

namespace depict::geom {

using Polyline = std::vector<glm::vec2>;

//! \brief Cumulative arc length at each vertex (0 at the first).
std::vector<float> cumulative_length(const Polyline& p);

//! \brief Points every `step` along the polyline, both ends kept (the last gap may be shorter).
//! \throw InputError when step is not > 0.
Polyline resample(const Polyline& p, float step);

//! \brief Centripetal Catmull-Rom spline through the vertices (Yuksel et al. 2011: no cusps or
//! self-intersections within a segment), `per_segment` points per input segment.
Polyline catmull_rom(const Polyline& p, int per_segment = 8);

//! \brief Points in cells of a fixed size for nearest-point and radius queries.
class UniformGrid {
  public:
    //! \brief Index `points` (kept by reference: they must outlive the grid) in cells of `cell`.
    UniformGrid(const std::vector<glm::vec2>& points, float cell);
    //! \brief Index of the nearest point and its distance (−1, inf when empty).
    std::pair<int, float> nearest(glm::vec2 q) const;
    //! \brief Indices of the points within `radius` of q, in increasing index order.
    std::vector<int> within(glm::vec2 q, float radius) const;

  private:
    std::int64_t key(int cx, int cy) const;
    glm::ivec2 cell_of(glm::vec2 p) const;
    const std::vector<glm::vec2>& points_;
    float cell_;
    glm::vec2 origin_{0.0f};
    int nx_ = 1, ny_ = 1;
    std::vector<std::uint32_t> start_, items_;  // CSR over cells
};

}  // namespace depict::geom
