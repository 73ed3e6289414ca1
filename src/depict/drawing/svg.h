#pragma once
//! \file SVG drawings: reading SVG 1.1 into strokes and writing clean SVG 1.1.
//!
//! Reading: `path` (every command), `line`, `polyline`, `polygon`, `rect` (rounded corners
//! too), `circle`, `ellipse`, nested `g`/`svg`/`a`/`switch`, `use` of an element or `symbol`;
//! `transform` lists; presentation attributes, `style="…"` properties and simple `<style>`
//! rules (`tag`, `.class`, `#id`, comma lists); inherited stroke, stroke-width, stroke-opacity,
//! fill, fill-opacity, color, visibility; opacity multiplied down the tree; display:none
//! subtrees skipped; `viewBox` (its origin becomes the canvas origin, its size the canvas
//! size); Inkscape layers become categories ("outer/inner" when nested). Curves are flattened
//! within a tolerance in canvas units.
//!
//! The rule for fills: stroked geometry becomes strokes (one per subpath); geometry that is
//! only filled is skipped and counted in the report, unless `fills = Outline`, which turns its
//! outline into a stroke of the fill colour. `text` and `image` are skipped and counted.
//!
//! Writing: one `path` per stroke with its colour, width and opacity, round caps and joins,
//! categories as Inkscape layers, viewBox = canvas. depict's own attributes (`data-nature`,
//! `data-cluster`, `data-widths`, `data-pressures`, `data-centerline`) make a written file read
//! back as the same drawing, including per-sample widths and outlined strokes.

#include <filesystem>
#include <string>
#include <string_view>

#include "depict/drawing/drawing.h"

namespace depict::drawing {

enum class FillRule { Skip, Outline };

struct SvgReadOptions {
    double tolerance = 0.1;  //!< flattening tolerance, canvas units (> 0)
    FillRule fills = FillRule::Skip;
    float outline_width = 1.0f;  //!< stroke width of outlined fills, canvas units
};

struct SvgReport {
    int strokes = 0;
    int fill_only_skipped = 0;    //!< shapes with a fill and no stroke (FillRule::Skip)
    int invisible_skipped = 0;    //!< no stroke and no fill, display:none, visibility:hidden
    int unsupported_skipped = 0;  //!< text, image, foreignObject
};

//! \brief Parse SVG text; `name` for messages. \throw InputError naming file, line and reason.
Drawing parse_svg(std::string_view text, const std::string& name,
                  const SvgReadOptions& options = {}, SvgReport* report = nullptr);
Drawing read_svg(const std::filesystem::path& path, const SvgReadOptions& options = {},
                 SvgReport* report = nullptr);

enum class WidthStyle {
    Stroke,   //!< a stroked path of the stroke's mean width (per-sample widths kept as data)
    Outline,  //!< a filled outline following the per-sample widths (calligraphic strokes)
};

//! \brief The drawing as SVG text.
std::string write_svg(const Drawing& d, WidthStyle style = WidthStyle::Stroke);

//! \brief The outline of a variable-width stroke: left side forward, round cap, right side
//! back, round cap; a closed stroke gives its outer boundary then its inner one.
std::vector<std::vector<glm::vec2>> stroke_outline(const Stroke& s);

}  // namespace depict::drawing
