#pragma once
//! \file Stroke-pattern analysis (thesis ch. 8.1): elements — clusters of strokes perceived as
//! one feature at the user's scale ε — and their distribution.
//!
//!  - Fitting: an oriented box from the PCA of the stroke's points: its skeleton (the samples)
//!    or its outline (the samples offset by half their width, when width and style count).
//!  - Clustering, greedy in drawing order with the queue of ch. 8.1.2: two elements merge when
//!    they are close (proximity: min of the two directed Hausdorff distances between the filled
//!    boxes < ε) or continue each other (for any of the four axis configurations: every corner of
//!    one within ε/2 of the other's axis line, and a gap < ε between their projections on it).
//!    A merged element is refitted to all its strokes' points.
//!  - Distribution: 1D, a chain of the elements following the drawing's own curve (the longest
//!    path of the centres' minimum spanning tree, the others inserted where they lengthen it
//!    least; run along the centres' principal axis), each element with the chain's tangent as
//!    its local frame, so curved and looping references work; 2D, the Delaunay triangulation of the
//!    centres keeping the edges of triangles with no angle above 2π/3. Per element the shift vector
//!    S = centre − barycentre of its neighbours.

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "depict/drawing/drawing.h"
#include "depict/geom/box.h"

namespace depict::synth {

enum class Fit { Skeleton, Outline };

//! \brief The colour measure of ch. 8.2.1, d_RGB: the Euclidean distance of two sRGB colours in
//! [0, 1]³, compared with σcol = 0.15 as in the thesis (not normalised by √3: a full step of one
//! channel is 1).
inline float d_rgb(const glm::vec3& a, const glm::vec3& b) { return glm::length(a - b); }

struct Element {
    std::vector<int> strokes;  //!< indices into the analysed drawing, in drawing order
    geom::Box box;
    glm::vec3 color{0.0f};  //!< mean sRGB colour of its samples, [0, 1]
};

struct AnalysisOptions {
    double scale = 10.0;  //!< ε, canvas units
    Fit fit = Fit::Skeleton;
    int dimension = 2;  //!< 1: a chain along a path; 2: a triangulated region
};

struct Analysis {
    drawing::Drawing drawing;  //!< the reference
    AnalysisOptions options;
    std::vector<Element> elements;
    std::vector<std::vector<int>> neighbours;  //!< per element, sorted
    std::vector<glm::dvec2> shift;             //!< S_ref per element (0 without neighbours)
    std::vector<double> neighbourhood_area;    //!< area of each element's neighbourhood
    glm::dvec2 chain_direction{1.0, 0.0};      //!< 1D: the centres' principal axis
    std::vector<int> chain;                    //!< 1D: the elements in chain order
    std::vector<glm::dvec2> chain_tangent;     //!< 1D: per element, the chain's unit tangent
    //! 1D: per element, S in its chain frame (along, across), the chain's own bend taken out.
    std::vector<glm::dvec2> chain_shift;
    double mean_length = 0;   //!< L, the mean element length
    double mean_spacing = 0;  //!< mean distance between neighbours
    double area = 0;          //!< 2D: the area the elements cover; 1D: length
};

//! \brief Points an element is fitted to, for one stroke.
std::vector<glm::dvec2> fit_points(const drawing::Stroke& s, Fit fit);

//! \brief Cluster strokes into elements (ch. 8.1.1–8.1.2).
std::vector<Element> cluster_elements(const drawing::Drawing& d, const AnalysisOptions& o);

//! \brief The whole analysis. \throw InputError for ε ≤ 0, a reference without strokes, or one
//! with fewer than two elements (no distribution to learn).
Analysis analyze(const drawing::Drawing& d, const AnalysisOptions& o);

//! \brief The elements within `rings` graph steps of `e` (without e), nearest rings first.
std::vector<int> ring_neighbourhood(const std::vector<std::vector<int>>& graph, int e, int rings);

//! \brief The Fig. 8.1b picture: the reference in grey, each element's box in its own colour,
//! the neighbourhood graph in black.
drawing::Drawing analysis_drawing(const Analysis& a);

}  // namespace depict::synth
