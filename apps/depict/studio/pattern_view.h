#pragma once
//! \file The stroke-pattern tool in the window: the reference with its analysed elements
//! (left), the target with the synthesised pattern (right); left drag on the reference draws a
//! reference stroke, on the target a region ring (closed on release; shift: a path). Its panel
//! and its script commands:
//!
//!   reference F           a reference pattern (.svg, .scap)
//!   ref-stroke X,Y X,Y …  draw a reference stroke
//!   pattern NAME VALUE    scale (ε of the analysis), fit, rings, variation, seed, orient
//!   region X,Y X,Y …      add a ring to the region (one inside another is a hole)
//!   path X,Y X,Y …        the target is a path;  rect WxH  a rectangle;  clear-target
//!   save-pattern F.svg|.png   save-analysis F.svg|.png   save-pattern-report F.json
//!   save-reference F.svg
//!   undo | redo           (while the pattern tool is shown)

#include <imgui.h>

#include <string>
#include <vector>

#include "pattern_tool.h"
#include "script.h"

namespace depict::studio {

struct PatternView {
    float pen_width = 1.5f;
    std::vector<glm::vec2> pen;  //!< the line being drawn (canvas units)
    int pen_pane = -1;           //!< 0 the reference, 1 the target
    std::string save_as = "pattern.svg", message;
};

bool is_pattern_command(const std::string& name);
//! \brief Run one pattern command; a refused change warns and changes nothing; a file that
//! cannot be written throws InputError.
void execute_pattern(PatternTool& tool, PatternView& view, const Command& c);
void draw_pattern(PatternTool& tool, PatternView& view, ImDrawList* list, ImVec2 area_min,
                  ImVec2 area_max, bool mouse_free);
void pattern_panel(PatternTool& tool, PatternView& view, bool timings);

}  // namespace depict::studio
