#pragma once
//! \file Hausdorff distances between polylines, exact for the continuous curves (every point of
//! every segment counts, not only the vertices).
//!
//! The directed distance h(A, B) = max over points a of A of d(a, B). Along one segment of A,
//! d(a(t), B) is the lower envelope of the distances to B's segments; each of those is convex in
//! t (distance to a convex set along a line), so the maximum lies at a segment end or where two
//! of them are equal. Squared, each is a piecewise quadratic in t (closest to one end, to the
//! interior, to the other end), so those points are roots of quadratics, found in closed form.
//! Segments of B that cannot be nearest anywhere on the A segment are pruned first.

#include "depict/geom/polyline.h"

namespace depict::geom {

//! \brief max over a ∈ A of min over b ∈ B of |a − b|, for A and B as continuous polylines
//! (a single vertex is a point). A closed polyline includes its closing segment.
//! Returns +inf when B is empty, 0 when A is.
double directed_hausdorff(const Polyline& a, const Polyline& b, bool a_closed = false,
                          bool b_closed = false);

//! \brief max(h(A, B), h(B, A)).
double hausdorff(const Polyline& a, const Polyline& b, bool a_closed = false,
                 bool b_closed = false);

//! \brief Distance from q to the polyline (continuous), +inf when it is empty.
double distance_to_polyline(glm::dvec2 q, const Polyline& p, bool closed = false);

}  // namespace depict::geom
