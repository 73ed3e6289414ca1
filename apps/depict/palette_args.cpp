#include "palette_args.h"

#include "depict/color/spaces.h"
#include "depict/core/error.h"
#include "depict/core/progress.h"

namespace depict::cli {

void PaletteArgs::add_to(CLI::App& sub) {
    sub.add_option("--tolerance,-t", tolerance,
                   "Tolerance t: colour-space bandwidth that merges region modes into prototypes "
                   "(ΔE; larger, fewer prototypes)")
        ->capture_default_str();
    sub.add_option("--sigma-d", sigma_d,
                   "Spatial bandwidth σd and smallest region width kept, pixels")
        ->capture_default_str();
    sub.add_option("--sigma-r", sigma_r,
                   "Range bandwidth σr of the segmentation (ΔE; 3 is just noticeable)")
        ->capture_default_str();
    sub.add_option("--metric", metric,
                   "Colour space of the Euclidean metric: lab (ΔE76), din99, din99b, din99c, "
                   "din99d, din99o")
        ->capture_default_str();
    sub.add_option("--kernel", kernel, "Mean-shift kernel: flat or epanechnikov")
        ->capture_default_str();
    sub.add_option("--speedup", speedup,
                   "none (exact) or trajectory (adopt the mode of converged pixels met on the "
                   "way; faster, approximate)")
        ->capture_default_str();
    sub.add_option("--merge-fraction", merge_fraction,
                   "Touching pixels form a region when their modes are within this fraction of σr")
        ->capture_default_str();
    sub.add_option("--max-colors", max_colors,
                   "N colours (0: as many as the tolerance gives; see --max-colors-by)")
        ->capture_default_str();
    sub.add_option("--max-colors-by", max_colors_by,
                   "How --max-colors gets its N: fit (the N colours that stand best for the "
                   "picture) or tolerance (raise t until at most N prototypes remain, the thesis)")
        ->capture_default_str();
    sub.add_flag("--keep-terms-apart", keep_terms_apart,
                 "Never merge modes of different basic colour terms: modes merge only when their "
                 "term similarity S (fuzzy, Seaborn et al.) is at least --term-similarity");
    sub.add_option("--term-similarity", term_similarity,
                   "With --keep-terms-apart: the S in [0, 1] at which two modes may merge")
        ->capture_default_str();
    sub.add_option("--background", background,
                   "Pixels to ignore: 'alpha' (transparent ones) or a colour #rrggbb as well")
        ->capture_default_str();
    sub.add_option("--background-tolerance", background_tolerance,
                   "ΔE around the --background colour that is ignored")
        ->capture_default_str();
    sub.add_option("--max-pixels", max_pixels,
                   "Pictures larger than this many pixels are downscaled before the analysis")
        ->capture_default_str();
}

palette::PaletteOptions PaletteArgs::options() const {
    palette::PaletteOptions o;
    o.space = palette::parse_palette_space(metric);
    o.tolerance = tolerance;
    o.mean_shift.sigma_d = sigma_d;
    o.mean_shift.sigma_r = sigma_r;
    o.mean_shift.merge_fraction = merge_fraction;
    if (kernel == "flat")
        o.mean_shift.kernel = palette::Kernel::Flat;
    else if (kernel == "epanechnikov")
        o.mean_shift.kernel = palette::Kernel::Epanechnikov;
    else
        throw InputError("--kernel must be flat or epanechnikov, got '" + kernel + "'");
    if (speedup == "none")
        o.mean_shift.speedup = palette::Speedup::None;
    else if (speedup == "trajectory")
        o.mean_shift.speedup = palette::Speedup::Trajectory;
    else
        throw InputError("--speedup must be none or trajectory, got '" + speedup + "'");
    o.max_colors = max_colors;
    if (max_colors < 0) throw InputError("--max-colors must be ≥ 0");
    if (max_colors_by != "fit" && max_colors_by != "tolerance")
        throw InputError("--max-colors-by must be fit or tolerance, got '" + max_colors_by + "'");
    o.fit_max_colors = max_colors_by == "fit";
    o.keep_terms_apart = keep_terms_apart;
    o.term_similarity = term_similarity;
    if (background != "alpha") o.background = color::parse_hex(background);
    o.background_tolerance = background_tolerance;
    o.max_pixels = max_pixels;
    return o;
}

palette::Extraction extract_with_progress(const image::Image& img, const palette::PaletteOptions& o,
                                          const char* label) {
    const int rows = palette::analysed_size(img.width(), img.height(), o.max_pixels).second;
    Progress bar(label, static_cast<std::size_t>(rows));
    return palette::extract_palette(img, o, &bar);
}

}  // namespace depict::cli
