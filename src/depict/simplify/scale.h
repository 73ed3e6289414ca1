#pragma once
//! \file The automatic scale ε of a line drawing (`depict simplify --epsilon auto`): how far
//! apart the strokes that draw the same line lie, measured on the drawing itself.

#include <cstddef>
#include <nlohmann/json.hpp>

#include "depict/drawing/drawing.h"

namespace depict::simplify {

//! The automatic ε and what it was chosen from.
struct AutoScale {
    //! kAutoScaleFactor · diameter^0.45 · spacing^0.15 · stroke_length^0.4
    float epsilon = 0.0f;
    //! Median distance to the nearest near-parallel sample of another stroke (at least step).
    float spacing = 0.0f;
    float diameter = 0.0f;       //!< the largest distance between two points of the drawing
    float stroke_length = 0.0f;  //!< the median arc length of the strokes
    float step = 0.0f;           //!< the sampling step of the measure
    std::size_t samples = 0;     //!< samples measured
    std::size_t paired = 0;      //!< of which had a near-parallel neighbour within kAutoScaleReach
};

//! ε = kAutoScaleFactor · diameter^kAutoScaleSizeWeight · spacing^kAutoScaleSpacingWeight ·
//! stroke_length^(1 − both weights), fitted on the shared sketches (docs/simplify.md).
constexpr float kAutoScaleFactor = 0.1108f;
constexpr float kAutoScaleSizeWeight = 0.45f;
constexpr float kAutoScaleSpacingWeight = 0.15f;
//! Neighbours farther than this fraction of the diameter are not over-drawn copies.
constexpr float kAutoScaleReach = 0.05f;

//! \brief The scale of `d`: the strokes are sampled every diameter / 1000 (coarser when that
//! would exceed 100 000 samples); for each sample, the nearest sample of another stroke whose
//! direction is within 25.8° (|cos| > 0.9) and that lies within kAutoScaleReach · diameter; the
//! spacing is the median of those distances (the sampling step when no sample has such a
//! neighbour: one stroke, strokes far apart; never below it). ε is a weighted geometric mean
//! of the diameter, the spacing and the median stroke length, kept within [diameter / 400,
//! diameter / 10]. Invariant under similarity (a drawing scaled ×2 gets ε ×2). \throw InputError
//! when the drawing has no extent.
AutoScale auto_scale(const drawing::Drawing& d);

//! \brief What the reports say of an automatic ε: spacing, factor, diameter, samples.
nlohmann::json auto_scale_json(const AutoScale& s);

}  // namespace depict::simplify
