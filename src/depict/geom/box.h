#pragma once
//! \file Oriented boxes fitted to point sets by PCA (thesis ch. 8.1.1): the eigenvectors of the
//! points' covariance give the axes A (largest spread) and B, the points' projections the extents
//! and the centre. Distances between boxes treat them as filled rectangles.

#include <array>
#include <glm/vec2.hpp>
#include <vector>

namespace depict::geom {

struct Box {
    glm::dvec2 centre{0.0};
    glm::dvec2 axis{1.0, 0.0};  //!< unit principal axis A; B is its left normal (−A.y, A.x)
    double half_a = 0.0;        //!< half extent along A (≥ half_b)
    double half_b = 0.0;        //!< half extent along B

    glm::dvec2 normal() const { return {-axis.y, axis.x}; }
    double length() const { return 2.0 * half_a; }     //!< |A|
    double thickness() const { return 2.0 * half_b; }  //!< |B|
    double area() const { return 4.0 * half_a * half_b; }
    //! \brief Angle of A in [0, π) (axes have no direction).
    double angle() const;
    std::array<glm::dvec2, 4> corners() const;
    //! \brief Distance from a point to the filled box (0 inside).
    double distance(glm::dvec2 p) const;
};

//! \brief Fit to points (one point: a zero-size box; collinear points: zero thickness). The
//! sign of the axis is fixed (x > 0, or y > 0 when x = 0) so the same points give the same box.
Box fit_box(const std::vector<glm::dvec2>& points);

//! \brief Directed Hausdorff distance between filled boxes: max over a's points of the distance
//! to b (attained at a corner, the distance to a convex set being convex).
double directed_hausdorff(const Box& a, const Box& b);
//! \brief Symmetric Hausdorff distance between the two boxes moved to a common centre (the shape
//! measure of ch. 8.2.1).
double centred_hausdorff(const Box& a, const Box& b);
//! \brief Unsigned angle between the principal axes, in [0, π/2].
double axis_angle(const Box& a, const Box& b);

}  // namespace depict::geom
