// depict draw IN.svg|IN.scap|FONT.jhf -o OUT.png|OUT.svg: rasterise (cairo) or convert a vector
// drawing.
#include <fmt/format.h>

#include <filesystem>
#include <glm/common.hpp>
#include <memory>

#include "cli.h"
#include "depict/color/spaces.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/log.h"
#include "depict/drawing/hershey.h"
#include "depict/drawing/raster.h"
#include "depict/drawing/scap.h"
#include "depict/drawing/svg.h"
#include "depict/image/io.h"

namespace depict::cli {
namespace fs = std::filesystem;
namespace {

struct DrawOptions {
    std::string input, output, size, background = "#ffffff", color_by = "none", text;
    float text_size = 32.0f;
    float width_scale = 1.0f;
    std::string width_style = "stroke", fills = "skip";
    double tolerance = 0.1;
};

int run_draw(const DrawOptions& o, const Common& common) {
    fs::path out(o.output);
    const std::string ext = out.extension().string();
    if (ext != ".png" && ext != ".svg")
        throw InputError(o.output, 0, "output must be .png or .svg");
    check_output_folder(o.output);
    if (o.color_by != "none" && o.color_by != "cluster" && o.color_by != "stroke")
        throw InputError("--color-by must be none, cluster or stroke, got '" + o.color_by + "'");
    if (!(o.width_scale > 0.0f && o.width_scale < 1000.0f))
        throw InputError("--width-scale must be in (0, 1000)");
    const std::string in_ext = fs::path(o.input).extension().string();
    if (in_ext != ".scap" && in_ext != ".jhf" && in_ext != ".svg")
        throw InputError(o.input, 0,
                         "unsupported drawing format '" + in_ext + "' (reads .svg, .scap, .jhf)");
    if (o.width_style != "stroke" && o.width_style != "outline")
        throw InputError("--width-style must be stroke or outline, got '" + o.width_style + "'");
    if (o.fills != "skip" && o.fills != "outline")
        throw InputError("--fills must be skip or outline, got '" + o.fills + "'");
    if (!(o.tolerance > 0.0 && o.tolerance < 1e6))
        throw InputError("--tolerance must be in (0, 1e6)");
    if (in_ext == ".jhf" && o.text.empty())
        throw InputError("a Hershey font needs --text to lay out");
    if (!(o.text_size > 0.0f && o.text_size < 10000.0f))
        throw InputError("--text-size must be in (0, 10000)");
    drawing::SvgReport report;
    drawing::Drawing d;
    if (in_ext == ".jhf") {
        d = drawing::layout_text(drawing::read_jhf(o.input), o.text, o.text_size);
    } else if (in_ext == ".svg") {
        drawing::SvgReadOptions so;
        so.tolerance = o.tolerance;
        so.fills = o.fills == "outline" ? drawing::FillRule::Outline : drawing::FillRule::Skip;
        d = drawing::read_svg(o.input, so, &report);
        if (report.fill_only_skipped > 0)
            log::info("{}: skipped {} fill-only shapes (--fills outline keeps their outlines)",
                      o.input, report.fill_only_skipped);
    } else {
        d = drawing::read_scap(o.input);
    }
    check_not_input(out);
    if (o.color_by != "none")
        for (auto& s : d.strokes) {
            glm::vec4 c = drawing::id_color(o.color_by == "cluster" ? s.cluster : s.id);
            for (auto& p : s.samples) p.color = c;
        }
    drawing::RasterOptions r;  // read only for PNG output
    if (ext == ".png") {
        if (!o.size.empty()) std::tie(r.width, r.height) = parse_size(o.size);
        glm::dvec3 bg = color::srgb_to_linear(color::parse_hex(o.background));
        r.background = glm::vec4(glm::vec3(bg), 1.0f);
        r.width_scale = o.width_scale;
    }
    write_drawing(
        o.output, d,
        o.width_style == "outline" ? drawing::WidthStyle::Outline : drawing::WidthStyle::Stroke, r);
    if (common.json)
        print_json({{"verb", "draw"},
                    {"input", o.input},
                    {"output", o.output},
                    {"strokes", d.strokes.size()},
                    {"samples", d.sample_count()},
                    {"fill_only_skipped", report.fill_only_skipped},
                    {"invisible_skipped", report.invisible_skipped},
                    {"unsupported_skipped", report.unsupported_skipped},
                    {"canvas", {d.width, d.height}}});
    else
        log::info("wrote {} ({} strokes, {} samples)", o.output, d.strokes.size(),
                  d.sample_count());
    return 0;
}

}  // namespace

Verb add_draw(CLI::App& app, Common& common) {
    auto o = std::make_shared<DrawOptions>();
    CLI::App* sub =
        app.add_subcommand("draw", "Rasterise a vector drawing (cairo) or write it as SVG");
    sub->add_option("input", o->input,
                    "Drawing: .svg, a .scap sketch, or a Hershey .jhf font with --text")
        ->required();
    sub->add_option("--text", o->text,
                    "Text to lay out with a .jhf font ('\\n' in the shell's $'...' for lines)");
    sub->add_option("--text-size", o->text_size, "Em size of the text, canvas units")
        ->capture_default_str();
    sub->add_option("-o,--output", o->output, "Output .png (rasterised) or .svg")->required();
    sub->add_option("--size", o->size, "Raster size WIDTHxHEIGHT (default: the canvas size)");
    sub->add_option("--background", o->background, "Background colour, #rrggbb")
        ->capture_default_str();
    sub->add_option("--color-by", o->color_by, "none, cluster (ground-truth clusters) or stroke")
        ->capture_default_str();
    sub->add_option("--width-scale", o->width_scale, "Multiply stroke widths")
        ->capture_default_str();
    sub->add_option("--width-style", o->width_style,
                    "SVG output: stroke (stroked paths) or outline (filled outlines that follow "
                    "per-sample widths, for calligraphic strokes)")
        ->capture_default_str();
    sub->add_option("--fills", o->fills,
                    "SVG input: skip fill-only shapes, or outline them as strokes")
        ->capture_default_str();
    sub->add_option("--tolerance", o->tolerance,
                    "SVG input: curve flattening tolerance, canvas units")
        ->capture_default_str();
    add_common(*sub, common);
    return {sub, [o, &common]() { return run_draw(*o, common); }};
}

}  // namespace depict::cli
