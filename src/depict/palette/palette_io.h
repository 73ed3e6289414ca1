#pragma once
//! \file Palette files: JSON (everything, and read back for recolouring), GIMP .gpl and CSS
//! custom properties (the means, for other tools).
//!
//! JSON: {"format": "depict-palette", "version": 1, "space": "din99b", "prototypes": [{"hex",
//! "mean" (in the space), "lab", "covariance" (3×3 rows), "axes" (rows: unit principal axes,
//! largest first), "variances", "share", "pixels", "term", "membership", "terms"}, …], …}.
//! Reading needs "space" and per prototype "mean" (or "lab", or "hex") and "covariance" (or
//! "axes" with "variances"); when "hex" disagrees with "mean" the hex is taken as an edit.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "depict/palette/palette.h"

namespace depict::palette {

nlohmann::json prototype_json(const Prototype& p);
nlohmann::json palette_json(const Palette& p);
//! \brief The palette JSON plus the parameters and statistics of the extraction; `timings`
//! adds the seconds each stage took (the --json report; never the palette file, whose bytes
//! depend only on the inputs).
nlohmann::json extraction_json(const Extraction& ex, const std::string& input,
                               bool timings = false);

//! \brief GIMP palette text, `name` in its header.
std::string palette_gpl(const Palette& p, const std::string& name);
//! \brief `:root { --palette-1: #rrggbb; … }` with each prototype's term and share.
std::string palette_css(const Palette& p);

//! \brief Parse a palette JSON document; `name` is used in errors (which name the JSON path).
Palette parse_palette_json(const std::string& text, const std::string& name);
Palette read_palette(const std::filesystem::path& path);

//! \brief Write by the extension: .json, .gpl or .css (atomically). \throw InputError.
void write_palette(const std::filesystem::path& path, const Extraction& ex,
                   const std::string& input);

}  // namespace depict::palette
