#pragma once
//! \file The palette tool in the window: the picture and its recolouring (side by side, or one
//! of them, the swatch, the segmentation or the (a,b) scatter), the extraction's sliders with a
//! progress bar while the mean shift runs (off the UI thread), the prototypes as swatches to
//! pick and edit (lightness, chroma, hue, spread), transfer from another picture, exports; and
//! its script commands.
//!
//!   picture F           open a picture (PNG or JPEG)
//!   palette NAME VALUE  an extraction option (tolerance, sigma-d, sigma-r, metric, kernel,
//!                       speedup, merge-fraction, max-colors, keep-terms-apart, background, …)
//!   edit K NAME VALUE   prototype K (a number, or a basic colour term): hex, lightness, chroma,
//!                       hue, scale, shift — `edit 2 hue +20` is depict recolor's --edit 2:hue=+20
//!   transfer F | off    the colours of another picture (depict recolor --like)
//!   palette-view side|picture|recolored|swatch|segmentation|scatter
//!   save-palette F.json|.gpl|.css   save-target F.json   save-recolored F.png
//!   save-swatch F.png|.svg   save-segmentation F.png   save-scatter F.png
//!   undo | redo         (while the palette tool is shown)

#include <imgui.h>

#include <map>
#include <memory>
#include <string>

#include "palette_tool.h"
#include "picture_texture.h"
#include "script.h"

namespace depict::studio {

struct PaletteView {
    std::string layout = "side";  //!< side, picture, recolored, swatch, segmentation, scatter
    int selected = 0;             //!< the prototype the edit sliders act on (0-based)
    float lightness = 0, chroma = 1, hue = 0, spread = 1;  //!< the sliders, before release
    std::string transfer_path, save_as = "palette.json", message;
    // Textures of the shown result (uploaded when the result changes).
    std::map<std::string, std::unique_ptr<PictureTexture>> textures;
    int uploaded = -1;  //!< the result serial and layout the textures show
    std::string uploaded_layout;
    //! Frame times while the palette was being recomputed (the benchmark's figure).
    std::vector<double> busy_frame_ms;
};

//! \brief Whether `name` is a palette-tool command (picture, palette, edit, transfer,
//! palette-view, save-palette, save-target, save-recolored, save-swatch, save-segmentation,
//! save-scatter).
bool is_palette_command(const std::string& name);
//! \brief Run one palette command. A refused change (a bad value, an edit of a prototype that
//! does not exist, an unreadable picture to transfer from) warns and changes nothing; a file
//! that cannot be written throws InputError.
void execute_palette(PaletteTool& tool, PaletteView& view, const Command& c);
//! \brief Draw the tool's pictures into `area` (window pixels).
void draw_palette(PaletteTool& tool, PaletteView& view, ImDrawList* list, ImVec2 area_min,
                  ImVec2 area_max);
//! \brief The tool's controls; `timings`: show the recomputation's time.
void palette_panel(PaletteTool& tool, PaletteView& view, bool timings);

}  // namespace depict::studio
