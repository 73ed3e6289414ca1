#pragma once
//! \file .scap sketches (StrokeStrip's study inputs, shared/data/sketches/README.md):
//!   #W H        canvas size
//!   @T          default thickness
//!   {           a stroke
//!     #SID CID  stroke id, ground-truth cluster id
//!     @T        (optional) this stroke's thickness
//!     x y p     one sample per line: position and pressure
//!   }
//!   #S [b, e) --> #R   after the strokes, optional: samples [b, e) of stroke S became stroke R
//! Any other '#' line (after the canvas size and a stroke's id) is a comment.

#include <filesystem>
#include <string>

#include "depict/drawing/drawing.h"

namespace depict::drawing {

//! \brief Parse .scap text; `name` for messages. \throw InputError with the line and reason.
Drawing parse_scap(const std::string& text, const std::string& name);
Drawing read_scap(const std::filesystem::path& path);

}  // namespace depict::drawing
