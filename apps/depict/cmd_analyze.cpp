// depict analyze REF.svg|REF.scap --scale E -o OUT.svg|OUT.png: the elements of a stroke
// pattern and their neighbourhoods drawn over it (thesis ch. 8.1, Fig. 8.1b), to choose ε by eye.
#include <fmt/format.h>

#include <cmath>
#include <memory>

#include "cli.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/log.h"
#include "depict/synth/analysis.h"
#include "depict/synth/statistics.h"

namespace depict::cli {
namespace {

struct AnalyzeCmd {
    std::string input, output, fit = "skeleton";
    double scale = 0;
    int dimension = 2;
};

synth::Fit parse_fit(const std::string& f) {
    if (f == "skeleton") return synth::Fit::Skeleton;
    if (f == "outline") return synth::Fit::Outline;
    throw InputError("--fit must be skeleton or outline, got '" + f + "'");
}

int run_analyze(const AnalyzeCmd& c, const Common& common) {
    check_drawing_output(c.output);
    synth::AnalysisOptions o;
    o.scale = c.scale;
    o.fit = parse_fit(c.fit);
    o.dimension = c.dimension;
    if (!(c.scale > 0) || !std::isfinite(c.scale))
        throw InputError("--scale (-e) must be > 0, got " + std::to_string(c.scale));
    if (c.dimension != 1 && c.dimension != 2) throw InputError("--dimension must be 1 or 2");
    const drawing::Drawing d = read_drawing_input(c.input);
    check_not_input(c.output);
    const synth::Analysis a = synth::analyze(d, o);
    write_drawing(c.output, synth::analysis_drawing(a));
    if (common.json) {
        nlohmann::json report = synth::analysis_report(a);
        report["verb"] = "analyze";
        report["input"] = c.input;
        report["output"] = c.output;
        report["scale"] = c.scale;
        report["strokes"] = d.strokes.size();
        print_json(report);
    } else {
        log::info(
            "{}: {} strokes, {} elements at ε = {} (mean length {:.3g}, spacing {:.3g}); "
            "wrote {}",
            c.input, d.strokes.size(), a.elements.size(), c.scale, a.mean_length, a.mean_spacing,
            c.output);
    }
    return 0;
}

}  // namespace

Verb add_analyze(CLI::App& app, Common& common) {
    auto c = std::make_shared<AnalyzeCmd>();
    CLI::App* sub = app.add_subcommand(
        "analyze", "Find the elements of a stroke pattern and their neighbourhoods (ch. 8.1)");
    sub->add_option("input", c->input, "Reference pattern: .svg or .scap")->required();
    sub->add_option("-o,--output", c->output,
                    "Picture of the analysis: .svg (layers reference, elements, neighbourhoods) "
                    "or .png")
        ->required();
    sub->add_option("-e,--scale", c->scale,
                    "ε: the distance below which strokes are seen as one element, canvas units")
        ->required();
    sub->add_option("--fit", c->fit,
                    "skeleton (the drawn points) or outline (the stroke's width counts)")
        ->capture_default_str();
    sub->add_option("--dimension", c->dimension, "1: a pattern along a path; 2: in a region")
        ->capture_default_str();
    add_common(*sub, common);
    return {sub, [c, &common]() { return run_analyze(*c, common); }};
}

}  // namespace depict::cli
