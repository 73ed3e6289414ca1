#pragma once
//! \file Stroke-pattern synthesis by example (thesis ch. 8.2).
//!
//!  - Seeds: N_tar = N_ref · A_tar / A_ref points, spread by Lloyd relaxation inside the target
//!    region (2D) or evenly along the target path (1D, the 1D Lloyd fixed point); linked as in
//!    the analysis (Delaunay, unskewed triangles; or the chain).
//!  - Growth outward from the seed nearest the centre (which copies the reference element
//!    nearest the reference's centre, so smooth variations extend both ways). For each seed, its
//!    already synthesised neighbours within `rings` graph steps are compared with the rings of
//!    every reference element: pairs of mutually nearest neighbours (offsets in the local frame:
//!    canvas axes in 2D; in 1D (along, across) the reference's chain at each element — its own
//!    curve — and the path at each seed), then the measures — shape
//!    (symmetric Hausdorff of the centred boxes), parallelism (axis angle), overlap (ratio of
//!    lengths), superimposition (difference of thicknesses), colour (d_RGB against σcol) —
//!    averaged over the pairs. A reference element is a candidate when
//!    col ∧ (shape ∨ (par ∧ ov ∧ sup)) against the thresholds; one candidate is drawn with the
//!    seeded generator, or, when none passes, the one with the smallest normalised error (colour
//!    over its threshold plus the better of shape and geometry over theirs).
//!  - The chosen element's strokes are copied to the seed (1D with `orient`: turned from its
//!    chain tangent to the path's, and compared and exchanged in those frames, so an element
//!    square to a curved reference stays square to the path), keeping their colours and widths.
//!  - Variation V ∈ [0, 1] (ch. 8.2.3): each parameter (orientation, length, thickness, colour)
//!    of each element is, with probability V, exchanged for the value of a similar reference
//!    element; then elements with at least k neighbours (2 in 1D, 4 in 2D) move to their
//!    neighbours' barycentre plus V · S_tar, S_tar = S_ref · A(E_tar) / (n · A(E_ref)) (in 1D,
//!    S_ref in the chain's frame without the chain's own bend, turned into the path's).

#include <cstdint>
#include <vector>

#include "depict/drawing/drawing.h"
#include "depict/geom/region.h"
#include "depict/synth/analysis.h"

namespace depict::synth {

struct Target {
    int dimension = 2;
    geom::Region region;           //!< 2D
    std::vector<glm::dvec2> path;  //!< 1D
    float width = 0, height = 0;   //!< canvas of the result
};

struct SynthesisOptions {
    int rings = 2;           //!< 1 to 5
    double variation = 0.0;  //!< V in [0, 1]
    std::uint64_t seed = 1;
    bool orient = false;                     //!< 1D: turn elements with the path
    double sigma_shape = 0.1;                //!< × L
    double sigma_par = 0.15707963267948966;  //!< π/20
    double sigma_ov = 1.5;
    double sigma_sup = 0.1;  //!< × L
    double sigma_col = 0.15;
    int lloyd_iterations = 30;
};

struct Synthesis {
    drawing::Drawing drawing;
    std::vector<glm::dvec2> seeds;
    std::vector<std::vector<int>> neighbours;
    std::vector<int> source;   //!< reference element copied at each seed
    std::vector<double> turn;  //!< 1D with orient: the rotation applied at each seed
    std::vector<std::vector<int>> element_strokes;  //!< strokes of the result per seed
    std::vector<geom::Box> boxes;                   //!< the result's elements, refitted
    std::vector<glm::vec3> colors;                  //!< their mean sRGB colours
    double target_area = 0;                         //!< 2D area or 1D length
    int unmatched = 0;  //!< seeds where no candidate passed the thresholds
};

//! \brief \throw InputError for an empty target, one too small for a single element, rings
//! outside 1..5, a variation outside [0, 1], or a dimension that differs from the analysis'.
Synthesis synthesize(const Analysis& ref, const Target& target, const SynthesisOptions& o);

//! \brief Targets as `depict synth --rect/--region/--path` make them: a w×h rectangle; the
//! closed shapes of `shape` (each stroke of three points or more a ring; `name` in errors); the
//! first stroke of two points or more of `shape` as a path (closed strokes closed).
//! \throw InputError when `shape` has no ring or no path.
Target rect_target(int width, int height);
Target region_target(const drawing::Drawing& shape, const std::string& name);
Target path_target(const drawing::Drawing& shape, const std::string& name);

}  // namespace depict::synth
