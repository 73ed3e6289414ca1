#pragma once
//! \file Studio script commands: what a test or a user types instead of using the mouse. Each
//! GUI action is one of these (the panel calls the same Session functions).
//!
//!   set PATH VALUE      a style parameter (VALUE: JSON, or a bare word taken as a string)
//!   unset PATH          back to the default
//!   renderer NAME       switch renderer (the keys only the old one reads are dropped)
//!   load-style STYLE    a preset or a JSON file (hot-reloaded from then on)
//!   edit-style NAME     a scene document's style the commands above edit from now on
//!   save-style F.json   the style as a file `depict render --style` reads back identically
//!   camera MOVE...      orbit:YAW[,PITCH] pan:DX,DY dolly:F roll:DEG reset (relative)
//!   light X,Y,Z         the key light's direction (camera space)
//!   frame N             show frame N of --frames (stateful renderers replay from frame 0)
//!   play | pause | step [N]
//!   wait-frames N       let N window frames pass (the watcher and the timeline run meanwhile)
//!   wait-reload [MS]    wait until the style file changes and is read again (default 5000)
//!   screenshot F.png [ui]   the picture (exactly `depict render`'s), or the whole window
//!   record PREFIX N     N frames from here along the timeline: PREFIX_0000.png …
//!   report F.json       the live figures, the style's last error, the frame
//!   bench N F.json      N redraws: the engine's frame time beside the whole window frame's
//!   show PART on|off    the panel (ui) or one of its sections: style, camera, timeline,
//!                       figures, capture
//!   quit
//!
//! The canvas (a drawing opened, or the 3D view's lines sent to it):
//!   load F              a drawing (.svg, .scap, .jhf)
//!   epsilon E           the scale ε (simplified again at once)
//!   option NAME VALUE   strategy, attribute, category-by, significance, junction-turn,
//!                       color-range, smooth, sketch-weight (as depict simplify's options)
//!   lod E1,E2,… | off   a level-of-detail series;  level K  the level shown
//!   stroke X,Y X,Y …    over-sketch a stroke (merged at ε, as depict oversketch)
//!   undo | redo
//!   color-by cluster|category|nature|none;  view side|overlay|input|result
//!   save F.svg|.png     the simplified drawing;  save-drawing F.svg  the drawing itself
//!   save-report F.json
//!   send-lines [KINDS]  the 3D view's lines (silhouette,crease,…) into the canvas
//!   mode 3d|canvas|palette|pattern
//!
//! The palette tool (a picture opened): picture, palette, edit, transfer, palette-view,
//! save-palette, save-target, save-recolored, save-swatch, save-segmentation, save-scatter
//! (palette_view.h); undo and redo act on it while it is shown.
//! The pattern tool (mode pattern, or reference F): reference, ref-stroke, pattern, region,
//! path, rect, clear-target, save-pattern, save-analysis, save-pattern-report, save-reference
//! (pattern_view.h); undo and redo act on it while it is shown.
//!
//! Blank lines and lines starting with # are skipped; `--exec "a; b"` separates commands by ';'.

#include <glm/vec2.hpp>
#include <string>
#include <vector>

namespace depict::studio {

struct Command {
    std::string source;  //!< the script file, or "--exec"
    int line = 0;        //!< 1-based
    std::string name;
    std::vector<std::string> args;  //!< set: {PATH, VALUE}, VALUE the rest of the line
    std::string where() const { return source + ":" + std::to_string(line); }
};

//! \brief The arguments X,Y X,Y … of `c` as points. \throw InputError naming its line.
std::vector<glm::vec2> parse_points(const Command& c);

//! \brief Parse and check every command (names, argument counts, numbers) before any runs.
//! \throw InputError naming the source, the line and the reason.
std::vector<Command> parse_script(const std::string& text, const std::string& source);
//! \brief `--exec` text: commands separated by ';' (line = the command's position).
std::vector<Command> parse_exec(const std::string& text);

}  // namespace depict::studio
