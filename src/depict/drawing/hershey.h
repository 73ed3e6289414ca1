#pragma once
//! \file Hershey fonts (.jhf, Debian's hershey-fonts-data): text laid out as strokes, a source
//! of clean line drawings (the triplex faces draw thick lines as parallel strokes).
//!
//! A glyph line: columns 1-5 the glyph number, 6-8 the vertex count (the margins included),
//! then character pairs, each coordinate the character's code minus 'R': first the left and
//! right margins, then the vertices; " R" lifts the pen. Long glyphs continue on the next line.
//! Glyphs are in ASCII order from the space (32). The y axis points down, as in SVG.

#include <filesystem>
#include <string>
#include <vector>

#include "depict/drawing/drawing.h"

namespace depict::drawing {

struct HersheyGlyph {
    int number = 0;
    int left = 0, right = 0;  //!< margins: the advance is right − left
    std::vector<std::vector<glm::ivec2>> strokes;
};

struct HersheyFont {
    std::vector<HersheyGlyph> glyphs;  //!< glyphs[i] is character 32 + i
};

//! \brief \throw InputError naming the line of a malformed glyph.
HersheyFont parse_jhf(const std::string& text, const std::string& name);
HersheyFont read_jhf(const std::filesystem::path& path);

//! \brief Lay out `text` (lines split at '\\n') with glyphs scaled so the font's 32-unit em is
//! `size` canvas units. Characters outside the font are skipped.
Drawing layout_text(const HersheyFont& font, const std::string& text, float size = 32.0f,
                    float line_width = 1.0f);

}  // namespace depict::drawing
