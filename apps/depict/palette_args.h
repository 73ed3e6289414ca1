#pragma once
// The palette-extraction options shared by `depict palette` and `depict recolor` (which
// extracts the palettes it is not given).
#include <CLI/CLI.hpp>
#include <string>

#include "depict/palette/palette.h"

namespace depict::cli {

struct PaletteArgs {
    double tolerance = 3, sigma_d = 3, sigma_r = 3, merge_fraction = 0.5;
    double background_tolerance = 3;
    std::string metric = "din99b", kernel = "flat", speedup = "none", background = "alpha";
    std::string max_colors_by = "fit";  //!< fit or tolerance
    int max_colors = 0;
    bool keep_terms_apart = false;
    double term_similarity = 0.5;
    long long max_pixels = 2048LL * 2048LL;

    void add_to(CLI::App& sub);
    //! \throw InputError naming the option.
    palette::PaletteOptions options() const;
};

//! \brief extract_palette with a progress bar labelled `label` over the analysed rows.
palette::Extraction extract_with_progress(const image::Image& img, const palette::PaletteOptions& o,
                                          const char* label);

}  // namespace depict::cli
