// depict synth REF.svg -o OUT.svg --scale E (--path PATH.svg | --region REGION.svg | --rect WxH):
// fill a path or a region with a stroke pattern like the reference (thesis ch. 8.2).
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "cli.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/log.h"
#include "depict/drawing/svg.h"
#include "depict/synth/statistics.h"
#include "depict/synth/synthesis.h"

namespace depict::cli {
namespace fs = std::filesystem;
namespace {

struct SynthCmd {
    std::string input, output, path, region, rect, report, fit = "skeleton";
    double scale = 0, variation = 0;
    int rings = 2;
    bool orient = false;
};

drawing::Drawing read_shape(const std::string& file) {
    if (fs::path(file).extension() != ".svg") throw InputError(file, 0, "must be an .svg file");
    drawing::SvgReadOptions so;
    so.fills = drawing::FillRule::Outline;
    return drawing::read_svg(file, so);
}

int run_synth(const SynthCmd& c, const Common& common) {
    check_drawing_output(c.output);
    check_output(c.report, {".json"}, "--report");
    const int targets =
        (c.path.empty() ? 0 : 1) + (c.region.empty() ? 0 : 1) + (c.rect.empty() ? 0 : 1);
    if (targets != 1) throw InputError("give exactly one of --path, --region or --rect");
    if (!(c.scale > 0) || !std::isfinite(c.scale))
        throw InputError("--scale (-e) must be > 0, got " + std::to_string(c.scale));
    synth::AnalysisOptions ao;
    ao.scale = c.scale;
    ao.fit = c.fit == "outline" ? synth::Fit::Outline : synth::Fit::Skeleton;
    if (c.fit != "outline" && c.fit != "skeleton")
        throw InputError("--fit must be skeleton or outline, got '" + c.fit + "'");
    synth::Target t;
    if (!c.rect.empty()) {
        const auto [w, h] = parse_size(c.rect, "--rect");
        t = synth::rect_target(w, h);
    } else if (!c.region.empty()) {
        t = synth::region_target(read_shape(c.region), c.region);
    } else {
        t = synth::path_target(read_shape(c.path), c.path);
    }
    ao.dimension = t.dimension;
    synth::SynthesisOptions so;
    so.rings = c.rings;
    so.variation = c.variation;
    so.seed = common.seed;
    so.orient = c.orient;
    const drawing::Drawing ref = read_drawing_input(c.input);
    check_not_input(c.output);
    if (!c.report.empty()) check_not_input(c.report);
    const auto t0 = std::chrono::steady_clock::now();
    const synth::Analysis a = synth::analyze(ref, ao);
    const auto t1 = std::chrono::steady_clock::now();
    const synth::Synthesis s = synth::synthesize(a, t, so);
    const auto t2 = std::chrono::steady_clock::now();
    nlohmann::json rep = synth::compare_statistics(synth::reference_statistics(a),
                                                   synth::result_statistics(a, s), t.dimension);
    rep["parameters"] = {{"scale", c.scale},         {"rings", c.rings},
                         {"variation", c.variation}, {"seed", common.seed},
                         {"dimension", t.dimension}, {"fit", c.fit},
                         {"orient", c.orient}};
    rep["elements"] = {
        {"reference", a.elements.size()}, {"result", s.seeds.size()}, {"unmatched", s.unmatched}};
    rep["seconds"] = {{"analysis", std::chrono::duration<double>(t1 - t0).count()},
                      {"synthesis", std::chrono::duration<double>(t2 - t1).count()}};
    write_drawing(c.output, s.drawing);
    if (!c.report.empty()) write_file_atomic(c.report, rep.dump(2) + "\n");
    if (common.json) {
        rep["verb"] = "synth";
        rep["output"] = c.output;
        print_json(rep);
    } else {
        log::info("{}: {} elements -> {} elements ({}D, {} rings, variation {}); wrote {}", c.input,
                  a.elements.size(), s.seeds.size(), t.dimension, c.rings, c.variation, c.output);
    }
    return 0;
}

}  // namespace

Verb add_synth(CLI::App& app, Common& common) {
    auto c = std::make_shared<SynthCmd>();
    CLI::App* sub = app.add_subcommand(
        "synth", "Fill a path or a region with a stroke pattern like a reference (ch. 8.2)");
    sub->add_option("input", c->input, "Reference pattern: .svg or .scap")->required();
    sub->add_option("-o,--output", c->output, "Result: .svg or .png")->required();
    sub->add_option("-e,--scale", c->scale, "ε of the analysis (see depict analyze)")->required();
    sub->add_option("--path", c->path, "1D: along the first path of this SVG");
    sub->add_option("--region", c->region,
                    "2D: inside the closed shapes of this SVG (even-odd: inner shapes are holes)");
    sub->add_option("--rect", c->rect, "2D: a WIDTHxHEIGHT rectangle");
    sub->add_option("--rings", c->rings, "Neighbourhood size compared, 1 to 5 rings")
        ->capture_default_str();
    sub->add_option("--variation", c->variation,
                    "0 to 1: exchange parameters with similar reference elements and bring back "
                    "the reference's position jitter")
        ->capture_default_str();
    sub->add_flag("--orient", c->orient, "1D: turn the elements with the path's direction");
    sub->add_option("--fit", c->fit, "skeleton or outline (see depict analyze)")
        ->capture_default_str();
    sub->add_option("--report", c->report,
                    "Statistics of the reference and the result and their distances (.json)");
    add_common(*sub, common, true);
    return {sub, [c, &common]() { return run_synth(*c, common); }};
}

}  // namespace depict::cli
