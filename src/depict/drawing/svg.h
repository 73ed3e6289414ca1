#pragma once
//! \file SVG 1.1 output: one `path` per stroke with its colour, width and opacity, round caps
//! and joins, categories as groups (Inkscape layers), a viewBox equal to the canvas.

#include <string>

#include "depict/drawing/drawing.h"

namespace depict::drawing {

//! \brief The drawing as SVG text. A stroke's width is its samples' mean width.
std::string write_svg(const Drawing& d);

}  // namespace depict::drawing
