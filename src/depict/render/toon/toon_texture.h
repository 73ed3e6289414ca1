#pragma once
//! \file 2D toon textures for X-Toon (thesis §2.2).
//!
//! Convention, used everywhere in depict: x is the tone t = n·l ∈ [0, 1] (column 0 darkest);
//! y is the detail D: image row 0 (the top) is D = 1, full detail, and the bottom row is D = 0,
//! the coarsest. A shader reads texture(tex, vec2(t, 1 − D)). Alpha is the shading's opacity.
//!
//! A texture is built from a 1D ramp (the D = 1 row) by operators applied progressively down
//! the detail axis, each restricted to a tone range (Fig. 2.7: dark, middle, light tones):
//!
//!   {"width": 256, "height": 64,
//!    "base": {"ramp": ["#223", "#889", "#eef"], "thresholds": [0.3, 0.7]} | "file.png",
//!    "operators": [{"op": "blur", "amount": 0.15, "tones": "middle", "from": 1, "to": 0}, …]}
//!
//! Every operator has `amount`, `tones` ("dark", "middle", "light", "all" or [lo, hi], with a
//! `feather`), and `from`/`to`: the detail where it starts and where it is at full strength
//! (numbers, or [at dark tones, at light tones] pairs so one tone range changes before another).
//!   blur        gaussian along tone, sigma = amount (in tone units)
//!   shift       colours slide toward the dark end by amount (receding shadows), `lighten` too
//!   ramps       interpolate several 1D ramps down the axis, "transition": linear|smooth|stepped
//!   desaturate  toward the colour's luminance
//!   hue         toward the (a, b) of `color` in CIELAB, lightness kept
//!   contrast    toward the base row's mean colour
//!   tint        toward `color` (default white): back-lights, highlights
//!   alpha       opacity multiplied by 1 − amount

#include "depict/image/image.h"
#include "depict/scene/style.h"

namespace depict::render {

//! \brief Build a texture from a spec object (see the file comment); file paths in it are
//! relative to the reader's file. \throw InputError naming the JSON path of a bad value.
image::Image build_toon_texture(const scene::StyleReader& spec);

//! \brief Build from a spec document's text (`depict toon-texture`).
image::Image build_toon_texture_file(const std::string& text, const std::string& file);

//! \brief The built-in texture specs of data/toon/ (embedded), by file name ("receding.json").
const std::map<std::string, std::string>& builtin_toon_texture_specs();

//! \brief A 2D texture from a PNG file, a built-in spec name ("receding"), or a path whose file
//! stem names a built-in (so "data/toon/receding.png" works from any folder).
image::Image load_toon_texture(const std::string& name_or_file, const scene::StyleReader& at);

}  // namespace depict::render
