#pragma once
//! \file The pictures people judge palettes by (thesis ch. 11.3–11.4):
//!  - the swatch (Fig. 11.9b): one disc per prototype, its colour varying across the disc along
//!    the prototype's two largest principal axes (±2 standard deviations at the rim), on a
//!    neutral grey (L* = 50) as in the thesis; a bar under each disc shows its share;
//!  - the segmentation (Fig. 11.6b, 11.20): each pixel painted with its prototype's mean;
//!  - the colour-space scatter (Figs. 11.7–11.8): pixels (dimmed when outside the regions of
//!    interest), region modes (squares) and prototypes (2σ ellipses) in three planes of the
//!    palette space: (a, b) seen from above, (a, L) and (b, L).

#include <string>

#include "depict/image/image.h"
#include "depict/palette/palette.h"

namespace depict::palette {

struct SwatchOptions {
    int disc = 112;       //!< diameter, pixels
    int columns = 6;      //!< discs per row (fewer when there are fewer prototypes)
    double spread = 2.0;  //!< standard deviations at the rim
};
image::Image swatch_image(const Palette& p, const SwatchOptions& o = {});
//! \brief The swatch as SVG: discs of small cells, with each prototype's hex, term and share.
std::string swatch_svg(const Palette& p, const SwatchOptions& o = {});

//! \brief Segmentation at the analysed size; background pixels transparent.
image::Image segmentation_image(const Extraction& ex);

//! \brief Scatter chart: three square panels of `panel` pixels side by side.
image::Image scatter_image(const Extraction& ex, int panel = 400);

}  // namespace depict::palette
