// depict palette IMAGE -o OUT.json|.gpl|.css: the colour palette of a picture (thesis ch. 11),
// with its swatch, segmentation and colour-space scatter.
#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "cli.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/log.h"
#include "depict/image/io.h"
#include "depict/palette/palette_io.h"
#include "depict/palette/pictures.h"
#include "palette_args.h"

namespace depict::cli {
namespace fs = std::filesystem;
namespace {

struct PaletteCmd {
    std::string input, output, swatch, segmentation, scatter;
    PaletteArgs args;
};

int run_palette(const PaletteCmd& c, const Common& common) {
    check_output(c.output, {".json", ".gpl", ".css"}, "the palette output");
    check_output(c.swatch, {".png", ".svg"}, "--swatch");
    check_output(c.segmentation, {".png"}, "--segmentation");
    check_output(c.scatter, {".png"}, "--scatter");
    if (c.output.empty() && c.swatch.empty() && c.segmentation.empty() && c.scatter.empty() &&
        !common.json)
        throw InputError(
            "nothing to write: give -o OUT.json|.gpl|.css, --swatch, --segmentation, "
            "--scatter or --json");
    const palette::PaletteOptions o = c.args.options();
    const image::Image img = image::read_image(c.input);
    for (const auto* p : {&c.output, &c.swatch, &c.segmentation, &c.scatter})
        if (!p->empty()) check_not_input(*p);
    const palette::Extraction ex = extract_with_progress(img, o, "mean shift");
    if (!c.output.empty()) palette::write_palette(c.output, ex, c.input);
    if (!c.swatch.empty()) {
        if (fs::path(c.swatch).extension() == ".svg")
            write_file_atomic(c.swatch, palette::swatch_svg(ex.palette));
        else
            image::write_png(c.swatch, palette::swatch_image(ex.palette));
    }
    if (!c.segmentation.empty()) image::write_png(c.segmentation, palette::segmentation_image(ex));
    if (!c.scatter.empty()) image::write_png(c.scatter, palette::scatter_image(ex));
    if (common.json) {
        print_json(palette::extraction_json(ex, c.input, true));
        return 0;
    }
    log::info(
        "{}: {} prototypes (t = {:.3g}, {}), {} regions of interest of {}, {:.1f}% of the "
        "pixels; mean ΔE to the prototype {:.2f} (ΔE2000 {:.2f})",
        c.input, ex.palette.prototypes.size(), ex.tolerance_used,
        palette::palette_space_name(o.space), ex.kept_regions, ex.regions,
        100.0 * static_cast<double>(ex.kept_pixels) / static_cast<double>(ex.valid_pixels),
        ex.mean_delta_e, ex.mean_delta_e2000);
    int i = 1;
    for (const auto& p : ex.palette.prototypes)
        log::info("  {:3d}  {}  {:5.1f}%  {} ({:.2f})", i++, color::to_hex(p.srgb), 100 * p.share,
                  color::term_name(p.term), p.membership);
    return 0;
}

}  // namespace

Verb add_palette(CLI::App& app, Common& common) {
    auto c = std::make_shared<PaletteCmd>();
    CLI::App* sub = app.add_subcommand(
        "palette", "Extract a picture's colour palette: mean-shift regions, prototypes (ch. 11)");
    sub->add_option("input", c->input, "Picture: PNG or JPEG (8 or 16 bits, grey or colour)")
        ->required();
    sub->add_option("-o,--output", c->output, "Palette: .json (everything), .gpl (GIMP), .css");
    sub->add_option("--swatch", c->swatch,
                    "Swatch picture (.png or .svg): each prototype a disc showing its spread");
    sub->add_option("--segmentation", c->segmentation,
                    "Segmentation .png: every pixel painted with its prototype");
    sub->add_option("--scatter", c->scatter,
                    "Colour-space scatter .png: pixels, region modes and prototypes in the "
                    "(a,b), (a,L), (b,L) planes");
    c->args.add_to(*sub);
    add_common(*sub, common);
    return {sub, [c, &common]() { return run_palette(*c, common); }};
}

}  // namespace depict::cli
