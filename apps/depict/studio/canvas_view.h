#pragma once
//! \file The canvas in the window: strokes drawn with Dear ImGui's draw lists (the input and
//! the simplified result side by side or overlaid, coloured by cluster, category or nature),
//! pan and zoom, over-sketching with the mouse; its panel; and its script commands.

#include <imgui.h>

#include <string>
#include <vector>

#include "canvas.h"
#include "draw_list_texture.h"
#include "script.h"

namespace depict::studio {

struct CanvasView {
    std::string color_by = "cluster";  //!< cluster, category, nature or none (the strokes' own)
    std::string layout = "side";       //!< side, overlay, input or result
    float zoom = 1.0f;
    glm::vec2 pan{0.0f};
    float pen_width = 2.0f;
    std::vector<glm::vec2> pen;  //!< the stroke being drawn (canvas units)
    std::string save_as = "simplified.svg";
    std::string message;
    //! The window's frame times while a simplification ran on the worker (the report's
    //! busy_frame_ms: the window must stay live).
    std::vector<double> busy_frame_ms;
    //! What the canvas's picture shows: it is drawn again when any of it changes.
    struct Drawn {
        int drawing = -1, shown = -1;
        std::string layout, color_by;
        float zoom = 0.0f;
        glm::vec2 pan{0.0f};
        int width = 0, height = 0;
        bool operator==(const Drawn&) const = default;
    };
    Drawn drawn;
    DrawListTexture picture;  //!< the paper and the strokes of the input and the result
};

//! \brief Whether `name` is a canvas command (load, epsilon, option, lod, level, stroke,
//! undo, redo, color-by, view, save, save-drawing, save-report).
bool is_canvas_command(const std::string& name);
//! \brief Run one canvas command. A refused edit (ε ≤ 0, a one-point stroke) warns and
//! changes nothing; a file that cannot be written throws InputError.
void execute_canvas(Canvas& canvas, CanvasView& view, const Command& c);

//! \brief Draw the canvas into `area` (window pixels) and handle the mouse there: left drag
//! draws a stroke (merged on release), right or middle drag pans, the wheel zooms.
void draw_canvas(Canvas& canvas, CanvasView& view, ImDrawList* list, ImVec2 area_min,
                 ImVec2 area_max, bool mouse_free);
//! \brief The canvas's controls; `timings`: show the simplification's time (off for
//! screenshots whose bytes must not depend on the machine).
void canvas_panel(Canvas& canvas, CanvasView& view, bool timings);

}  // namespace depict::studio
