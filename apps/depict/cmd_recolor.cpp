// depict recolor IMAGE -o OUT.png (--to Q.json | --like REFERENCE.png | --edit K:OP): re-render a
// picture through its palette (thesis ch. 11.5): association, edited or transferred prototypes.
#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "cli.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/log.h"
#include "depict/image/io.h"
#include "depict/palette/palette_io.h"
#include "depict/palette/recolor.h"
#include "palette_args.h"

namespace depict::cli {
namespace fs = std::filesystem;
namespace {

struct RecolorCmd {
    std::string input, output, palette, to, like, association = "soft", match = "share", target_out;
    std::vector<std::string> edits;
    double softness = 1, max_gain = 4, min_variance = 1;
    PaletteArgs args;
};

int run_recolor(const RecolorCmd& c, const Common& common) {
    check_output(c.output, {".png"}, "the recoloured picture");
    check_output(c.target_out, {".json"}, "--target-palette");
    const int sources =
        (c.to.empty() ? 0 : 1) + (c.like.empty() ? 0 : 1) + (c.edits.empty() ? 0 : 1);
    if (sources != 1)
        throw InputError("give exactly one of --to Q.json, --like REFERENCE.png or --edit");
    palette::RecolorOptions ro;
    if (c.association == "soft")
        ro.association = palette::Association::Soft;
    else if (c.association == "hard")
        ro.association = palette::Association::Hard;
    else
        throw InputError("--association must be soft or hard, got '" + c.association + "'");
    if (c.match != "share" && c.match != "nearest")
        throw InputError("--match must be share or nearest, got '" + c.match + "'");
    ro.softness = c.softness;
    ro.max_gain = c.max_gain;
    ro.min_variance = c.min_variance;
    const palette::PaletteOptions po = c.args.options();

    const image::Image img = image::read_image(c.input);
    palette::Palette from = c.palette.empty() ? extract_with_progress(img, po, "palette").palette
                                              : palette::read_palette(c.palette);
    palette::RecolorPlan plan;
    if (!c.to.empty()) {
        plan = palette::plan_to(from, palette::read_palette(c.to), ro, c.to);
    } else if (!c.edits.empty()) {
        plan = palette::plan_edits(from, c.edits, ro);
    } else {
        const image::Image ref = image::read_image(c.like);
        const palette::Palette rp = extract_with_progress(ref, po, "reference palette").palette;
        plan = palette::plan_like(
            from, rp, c.match == "share" ? palette::Matching::Share : palette::Matching::Nearest,
            ro);
    }
    for (const auto& w : plan.warnings) log::warn("{}", w);
    const auto& maps = plan.maps;
    const auto& target = plan.target;
    check_not_input(c.output);
    if (!c.target_out.empty()) check_not_input(c.target_out);
    const image::Image out = palette::recolor(img, from, maps, ro);
    image::write_png(c.output, out);
    if (!c.target_out.empty())
        write_file_atomic(c.target_out, palette::palette_json(target).dump(2) + "\n");
    if (common.json) {
        print_json({{"verb", "recolor"},
                    {"input", c.input},
                    {"output", c.output},
                    {"source", palette::palette_json(from)},
                    {"target", palette::palette_json(target)}});
    } else {
        log::info("wrote {} ({} prototypes mapped)", c.output, maps.size());
        for (std::size_t i = 0; i < maps.size(); ++i)
            log::info("  {:3d}  {} -> {}", i + 1, color::to_hex(from.prototypes[i].srgb),
                      color::to_hex(target.prototypes[i].srgb));
    }
    return 0;
}

}  // namespace

Verb add_recolor(CLI::App& app, Common& common) {
    auto c = std::make_shared<RecolorCmd>();
    CLI::App* sub = app.add_subcommand(
        "recolor",
        "Re-render a picture through its palette: edit prototypes or transfer a palette");
    sub->add_option("input", c->input, "Picture: PNG or JPEG")->required();
    sub->add_option("-o,--output", c->output, "Recoloured picture, .png")->required();
    sub->add_option("--palette", c->palette,
                    "The picture's palette (.json from depict palette; extracted when omitted)");
    sub->add_option("--to", c->to,
                    "Target palette .json: one prototype per source prototype, same order "
                    "(an edited copy of the source palette)");
    sub->add_option("--like", c->like, "Transfer the palette of this reference picture");
    sub->add_option(
        "--edit", c->edits,
        "Edit prototype K (a number, or a basic colour term for all it names): K:hex=#rrggbb, "
        "K:lightness=+10, K:chroma=1.2, K:hue=+30, K:scale=1.5, K:shift=dL,da,db "
        "(repeatable)");
    sub->add_option("--association", c->association,
                    "soft (Gaussian-mixture weights from Mahalanobis distances) or hard (nearest "
                    "prototype)")
        ->capture_default_str();
    sub->add_option("--softness", c->softness, "Soft association: > 1 blends more")
        ->capture_default_str();
    sub->add_option("--match", c->match,
                    "--like: pair prototypes by lightness rank and share (share) or nearest colour")
        ->capture_default_str();
    sub->add_option("--max-gain", c->max_gain, "Largest stretch of a prototype map")
        ->capture_default_str();
    sub->add_option("--min-variance", c->min_variance, "Variance floor δ (ΔE²)")
        ->capture_default_str();
    sub->add_option("--target-palette", c->target_out, "Also write the target palette (.json)");
    c->args.add_to(*sub);
    add_common(*sub, common);
    return {sub, [c, &common]() { return run_recolor(*c, common); }};
}

}  // namespace depict::cli
