#pragma once
//! \file Rasterising drawings with cairo: antialiased, round caps and joins, per-sample width.

#include "depict/drawing/drawing.h"
#include "depict/image/image.h"

namespace depict::drawing {

struct RasterOptions {
    int width = 0, height = 0;  //!< 0: the canvas size (aspect kept when one is 0)
    glm::vec4 background{1.0f, 1.0f, 1.0f, 1.0f};  //!< linear RGBA
    float width_scale = 1.0f;                      //!< multiplies every stroke width
};

//! \brief Draw `d` scaled from its canvas to the output size. Strokes of constant width are
//! one cairo path; varying widths are drawn segment by segment with the mean width of each.
image::Image rasterize(const Drawing& d, const RasterOptions& options = {});

}  // namespace depict::drawing
