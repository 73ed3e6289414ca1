#pragma once
//! \file The studio's style panel, built from the style schema (scene/style_schema.h): every
//! parameter the current renderer reads is a widget of its type, with the schema's range and
//! doc line as its tooltip, grouped as docs/style-reference.md groups them. An edit is a
//! Session::set, the same call as the script's `set`.

#include <string>

#include "session.h"

namespace depict::studio {

//! \brief What the panel keeps between frames (text being typed, the open file picker).
struct PanelState {
    std::string save_as = "style.json";
    std::string message;  //!< the last save's outcome
};

//! \brief Draw the presets list, the renderer, every parameter and "save style as" inside the
//! current ImGui window.
void style_panel(Session& session, PanelState& state);

//! \brief Linear RGB(A) as "#rrggbb" (or "#rrggbbaa" when not opaque): the colour notation the
//! panel writes.
std::string hex_of(const float rgba_srgb[4]);

}  // namespace depict::studio
