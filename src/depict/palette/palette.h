#pragma once
//! \file Colour palette extraction (thesis ch. 11.3): a picture's colours described by a few
//! prototypes, each a Gaussian in a perceptual colour space.
//!
//!  1. mean-shift segmentation in the joint domain (mean_shift.h), regions of similar modes;
//!  2. de-noising: only regions that hold a disc of diameter σd are regions of interest;
//!  3. mean shift on the modes of those regions in colour space alone, weighted by region size,
//!     with the user's tolerance t: modes that converge together make one prototype;
//!  4. PCA over each prototype's pixels: mean, covariance, principal axes.
//!
//! Colour spaces (the metric is the Euclidean distance in them): CIELAB (ΔE76), DIN99, DIN99b
//! (the thesis' choice for its results, the default), DIN99c, DIN99d, DIN99o — the same
//! conversions as `depict color`.

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "depict/color/spaces.h"
#include "depict/color/terms.h"
#include "depict/image/image.h"
#include "depict/palette/mean_shift.h"

namespace depict {
class Progress;
}

namespace depict::palette {

//! \brief "lab" (or "cie76"), "din99", "din99b", "din99c", "din99d", "din99o".
//! \throw InputError for another name (ΔE94 and ΔE2000 are not distances in a space).
color::Space parse_palette_space(const std::string& name);
std::string palette_space_name(color::Space s);
//! \brief Linear RGB → the palette space, and back through CIELAB.
glm::dvec3 linear_to_space(const glm::dvec3& linear, color::Space s);
glm::dvec3 space_to_lab(const glm::dvec3& v, color::Space s);
glm::dvec3 lab_to_space(const glm::dvec3& lab, color::Space s);
//! \brief The palette space → linear RGB, clamped to [0, 1].
glm::dvec3 space_to_linear(const glm::dvec3& v, color::Space s);

struct PaletteOptions {
    color::Space space = color::Space::Din99b;
    double tolerance = 3.0;       //!< t, the colour-space bandwidth of stage 3
    MeanShiftOptions mean_shift;  //!< σd, σr, kernel, … of stage 1 (σd also sets stage 2)
    int max_colors = 0;           //!< > 0: raise t until at most this many prototypes remain
    //! With max_colors: then complete and refine them to the N colours that stand best for the
    //! picture (fit_palette_size); false keeps the prototypes of the raised t (the thesis').
    bool fit_max_colors = true;
    //! Never merge modes whose basic-colour-term similarity S is below term_similarity.
    bool keep_terms_apart = false;
    double term_similarity = 0.5;            //!< S in [0, 1]
    double alpha_threshold = 0.5;            //!< pixels less opaque than this are background
    std::optional<glm::dvec3> background;    //!< sRGB colour to ignore too
    double background_tolerance = 3.0;       //!< ΔE around `background` that is ignored
    long long max_pixels = 2048LL * 2048LL;  //!< larger pictures are downscaled first
};

//! \brief One prototype: a Gaussian in the palette space.
struct Prototype {
    glm::dvec3 mean{0};        //!< in the palette space
    glm::dvec3 lab{0};         //!< the mean in CIELAB
    glm::dvec3 srgb{0};        //!< the mean in sRGB [0, 1], clamped to the gamut
    glm::dmat3 covariance{0};  //!< in the palette space
    glm::dvec3 variances{0};   //!< eigenvalues of the covariance, decreasing
    glm::dmat3 axes{1};        //!< columns: the unit principal axes, in the same order
    glm::dvec3 mode{0};        //!< the colour-space mode stage 3 converged to
    long long pixels = 0;
    double share = 0;        //!< of the regions of interest; the shares sum to 1
    glm::dvec2 centroid{0};  //!< mean pixel position (in the analysed picture)
    color::BasicTerm term = color::BasicTerm::Grey;
    double membership = 0;  //!< of `term`
    color::TermMemberships memberships{};
};

struct Palette {
    color::Space space = color::Space::Din99b;
    std::vector<Prototype> prototypes;
};

//! \brief The palette and everything the pictures and reports need.
struct Extraction {
    Palette palette;
    PaletteOptions options;
    double tolerance_used = 0;  //!< t after --max-colors
    bool max_colors_reached = true;
    int input_width = 0, input_height = 0;
    FeatureImage features;  //!< the analysed (possibly downscaled) picture
    Segmentation segmentation;
    std::vector<int> region_prototype;  //!< per region, −1 when not a region of interest
    LargeVector<int> pixel_prototype;   //!< per pixel: its prototype (nearest one for pixels
                                        //!< outside the regions of interest), −1 background
    long long valid_pixels = 0, kept_pixels = 0;
    int regions = 0, kept_regions = 0;
    double mean_delta_e = 0;  //!< kept pixels to their prototype's mean, in the space
    double mean_delta_e2000 =
        0;  //!< the same in CIEDE2000 (over about 2^16 pixels, regular stride)
    double seconds_features = 0, seconds_segment = 0, seconds_denoise = 0, seconds_cluster = 0,
           seconds_pca = 0, seconds_fit = 0;
};

//! \brief The size a width×height picture is analysed at: itself, or scaled down (aspect kept)
//! to at most `max_pixels` pixels.
std::pair<int, int> analysed_size(int width, int height, long long max_pixels);

//! \brief The picture's colours in the palette space; background pixels marked invalid.
//! \throw InputError when no pixel is left.
FeatureImage to_features(const image::Image& img, const PaletteOptions& o);

//! \brief \throw InputError for options out of range (the messages of depict palette).
void validate_options(const PaletteOptions& o);

//! \brief Run the four stages. \throw InputError for options out of range, a picture with no
//! visible pixel, or one where no region is wide enough for σd (naming the remedy).
Extraction extract_palette(const image::Image& img, const PaletteOptions& o,
                           Progress* progress = nullptr);

//! \brief The palette at a given size n (--max-colors): the prototypes completed to n colours
//! (each time the picture's colour farthest from the palette, weighted by its pixels) and
//! refined by weighted k-means in the palette space over a histogram of the visible pixels'
//! colours (bins of 1 unit; about 2^18 pixels at a regular stride in large pictures), kept when
//! that lowers the mean CIEDE2000 from the pixels to their nearest colour. Each prototype's
//! statistics, share and term then come from the visible pixels nearest to it, every pixel is
//! painted with its nearest prototype, and mean_delta_e2000 is that mean. Returns false (nothing
//! changed) when the prototypes were already the better palette.
bool fit_palette_size(Extraction& ex, int n, const PaletteOptions& o);

//! \brief Prototype from the pixels' colours (in `space`): mean, covariance, axes, terms.
Prototype make_prototype(const glm::dvec3& sum, const glm::dmat3& sum_outer, long long count,
                         color::Space space);
//! \brief Recompute lab, srgb, term and memberships from `mean`, and axes and variances from
//! `covariance`.
void refresh_prototype(Prototype& p, color::Space space);

}  // namespace depict::palette
