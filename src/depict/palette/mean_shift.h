#pragma once
//! \file Stages 1 to 3 of palette extraction (thesis ch. 11.3): mean-shift segmentation in the
//! joint image–colour domain, de-noising by the minimum region width, and mean shift on the
//! region modes in colour space alone.
//!
//! Kernels (Comaniciu & Meer, "Mean shift: a robust approach toward feature space analysis",
//! PAMI 24(5), 2002). Both are product kernels: a pixel q counts for the point (x, y, c) when
//! |q − (x, y)| ≤ σd and |col(q) − c| ≤ σr (Euclidean, colours in the chosen space).
//!  - Flat: every such neighbour weighs 1; the mean shift then climbs the density estimated with
//!    the Epanechnikov kernel (the flat kernel is its shadow). The default, as in EDISON.
//!  - Epanechnikov: a neighbour weighs (1 − ds²/σd²)(1 − dr²/σr²); the shift climbs the
//!    density of the biweight kernel, smoother near region borders.

#include <cstdint>
#include <functional>
#include <glm/vec3.hpp>
#include <vector>

#include "depict/color/terms.h"
#include "depict/core/memory.h"

namespace depict {
class Progress;
}

namespace depict::palette {

enum class Kernel { Flat, Epanechnikov };
//! \brief None: every pixel iterated to its own mode (exact). Trajectory: a pixel whose path
//! reaches an already converged pixel of similar colour (within σr/2) in the same band of 16
//! rows takes that pixel's mode (EDISON's speed-up idea; deterministic, its error is measured
//! by the benchmark).
enum class Speedup { None, Trajectory };

//! \brief A picture's colours in one colour space, one plane per channel (structure of arrays,
//! for the inner loops). Pixels with valid = 0 (background) are neither moved nor counted.
struct FeatureImage {
    int width = 0, height = 0;
    LargeVector<float> c0, c1, c2;
    LargeVector<std::uint8_t> valid;
    std::size_t size() const { return static_cast<std::size_t>(width) * height; }
    glm::vec3 color(std::size_t i) const { return {c0[i], c1[i], c2[i]}; }
};

struct MeanShiftOptions {
    double sigma_d = 3.0;  //!< spatial bandwidth, pixels (radius of the window)
    double sigma_r = 3.0;  //!< range bandwidth, colour-space units (ΔE)
    Kernel kernel = Kernel::Flat;
    double convergence = 0.1;  //!< stop when the shift is below this fraction of the bandwidths
    int max_iterations = 100;
    double merge_fraction = 0.5;  //!< touching pixels join a region when their modes are
                                  //!< within this fraction of σr of the region seed's mode
    Speedup speedup = Speedup::None;
};

//! \brief Regions of the joint-domain segmentation.
struct Segmentation {
    int width = 0, height = 0;
    LargeVector<glm::vec3> pixel_mode;      //!< colour of each pixel's mode
    LargeVector<int> label;                 //!< region of each pixel, −1 for background
    std::vector<glm::dvec3> region_mode;    //!< mean mode colour of each region
    std::vector<int> region_size;           //!< pixels
    std::vector<std::uint8_t> region_kept;  //!< after denoise(): 1 when a region of interest
    double mean_iterations = 0;             //!< per pixel, over the valid pixels
};

//! \brief Stage 1: iterate every valid pixel to its mode (in parallel over bands of rows;
//! deterministic), then grow regions of touching pixels (8-neighbourhood) with similar modes.
Segmentation mean_shift_segment(const FeatureImage& f, const MeanShiftOptions& o,
                                Progress* progress = nullptr);

//! \brief Which vector code the mean shift runs: −1 the fastest the processor has (default), 0
//! the portable SSE code, 1 AVX2 where available. Every path gives the same bits (tests).
void set_simd_path(int path);

//! \brief Stage 2: keep a region only when a disc of diameter `sigma_d` fits inside it: the
//! unit squares of its pixels cover the disc, centred on a pixel centre or a pixel corner.
//! Sets region_kept; returns the number of regions kept.
int denoise(Segmentation& s, double sigma_d);

//! \brief Stage 3: weighted mean shift of points in colour space with a flat kernel of radius
//! `bandwidth`, then grouping: in decreasing weight, each point not yet grouped starts a group
//! and gathers the others whose converged position lies within bandwidth/2 of its own.
//! `terms`, when given, restricts both the kernel and the grouping to pairs of points whose
//! basic-colour-term similarity S reaches its threshold (keeping colour terms apart, ch. 11.5:
//! fuzzy, not by hard term classes). Returns the group of each point.
struct ColorClusters {
    std::vector<int> group;             //!< per point
    std::vector<glm::dvec3> centre;     //!< per group: the converged mode of its seed
    std::vector<glm::dvec3> converged;  //!< per point
};
struct TermConstraint {
    std::vector<color::TermMemberships> memberships;  //!< per point
    double min_similarity = 0.5;                      //!< S at which two points may merge
};
//! `progress` (optional) is advanced by 0 as the modes converge: the bar does not move, but its
//! observer may stop the work (Progress::Scope).
ColorClusters color_mean_shift(const std::vector<glm::dvec3>& points,
                               const std::vector<double>& weights, double bandwidth,
                               const TermConstraint* terms = nullptr, Progress* progress = nullptr);

}  // namespace depict::palette
