// depict simplify IN -o OUT.svg --epsilon E: line-drawing simplification by geometric
// clustering (thesis ch. 7); depict oversketch BASE STROKE -o OUT.svg --epsilon E.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "cli.h"
#include "depict/core/error.h"
#include "depict/core/file.h"
#include "depict/core/log.h"
#include "depict/core/progress.h"
#include "depict/drawing/hershey.h"
#include "depict/drawing/raster.h"
#include "depict/drawing/scap.h"
#include "depict/drawing/svg.h"
#include "depict/image/io.h"
#include "depict/simplify/scale.h"
#include "depict/simplify/simplify.h"

namespace depict::cli {
namespace fs = std::filesystem;
namespace {

struct SimplifyCli {
    std::string input, sketch, output, strategy = "average", category_by = "none",
                                       attribute = "color", lod, clusters, report,
                                       significance = "nature", categories;
    std::vector<std::string> eps_for, strategy_for;
    std::string eps = "auto";  // a number, or auto (simplify::auto_scale)
    float color_range = 50.0f, sketch_weight = 2.0f, junction_turn = 20.0f,
          corner_angle = simplify::SimplifyOptions{}.corner_angle,
          crossing_angle = simplify::SimplifyOptions{}.crossing_angle,
          cover_angle = simplify::SimplifyOptions{}.cover_angle,
          overlap_turn = simplify::SimplifyOptions{}.overlap_turn;
    bool width_from_hull = false;
    int smooth = 0;
    CLI::Option* eps_option = nullptr;
};

drawing::Drawing read_drawing(const std::string& path) {
    const std::string ext = fs::path(path).extension().string();
    if (ext == ".svg") return drawing::read_svg(path);
    if (ext == ".scap") return drawing::read_scap(path);
    throw InputError(path, 0, "unsupported drawing format '" + ext + "' (reads .svg and .scap)");
}

// "CATEGORY=VALUE" pairs.
template <class F>
void parse_pairs(const std::vector<std::string>& items, const char* option, F set) {
    for (const auto& it : items) {
        auto eq = it.rfind('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError(std::string(option) + ": expected CATEGORY=VALUE, got '" + it + "'");
        set(it.substr(0, eq), it.substr(eq + 1));
    }
}

simplify::SimplifyOptions options_from(const SimplifyCli& o) {
    simplify::SimplifyOptions so;
    so.strategy = simplify::parse_strategy(o.strategy);
    so.category_by = simplify::parse_category_by(o.category_by);
    so.attribute = simplify::parse_attribute(o.attribute);
    if (!(o.color_range > 0.0f)) throw InputError("--color-range must be > 0");
    so.color_range = o.color_range;
    so.width_from_hull = o.width_from_hull;
    so.junction_turn = o.junction_turn;
    so.corner_angle = o.corner_angle;
    so.crossing_angle = o.crossing_angle;
    so.cover_angle = o.cover_angle;
    so.overlap_turn = o.overlap_turn;
    if (o.smooth < 0 || o.smooth > 100) throw InputError("--smooth must be in [0, 100]");
    so.smooth = o.smooth;
    so.significance = simplify::parse_significance(o.significance);
    if (!o.categories.empty()) {
        // {"categories": {"NAME": [ids…]}, "priority": {"ID": p, …}}: the user's lists.
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(read_file(o.categories));
        } catch (const nlohmann::json::parse_error& e) {
            throw InputError(o.categories, 0, std::string("malformed JSON: ") + e.what());
        }
        try {
            if (j.contains("categories"))
                for (const auto& [name, ids] : j.at("categories").items())
                    for (const auto& id : ids) so.category_list[id.get<int>()] = name;
            if (j.contains("priority"))
                for (const auto& [id, p] : j.at("priority").items())
                    so.priority[std::stoi(id)] = p.get<float>();
        } catch (const std::exception& e) {
            throw InputError(o.categories, 0,
                             std::string("expected {\"categories\": {NAME: [stroke ids]}, "
                                         "\"priority\": {ID: number}}: ") +
                                 e.what());
        }
        if (o.category_by == "none" && !so.category_list.empty())
            so.category_by = simplify::CategoryBy::List;
    }
    parse_pairs(o.eps_for, "--epsilon-for", [&](const std::string& cat, const std::string& v) {
        try {
            std::size_t used = 0;
            float e = std::stof(v, &used);
            if (used != v.size()) throw std::invalid_argument(v);
            so.eps_for[cat] = e;
        } catch (const std::exception&) {
            throw InputError("--epsilon-for: '" + v + "' is not a number");
        }
    });
    parse_pairs(o.strategy_for, "--strategy-for",
                [&](const std::string& cat, const std::string& v) {
                    so.strategy_for[cat] = simplify::parse_strategy(v);
                });
    return so;
}

std::vector<float> parse_lod(const std::string& s) {
    std::vector<float> out;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ',')) {
        try {
            std::size_t used = 0;
            float e = std::stof(item, &used);
            if (used != item.size()) throw std::invalid_argument(item);
            if (!out.empty() && !(e > out.back()))
                throw InputError("--lod: scales must increase, got " + s);
            out.push_back(e);
        } catch (const InputError&) {
            throw;
        } catch (const std::exception&) {
            throw InputError("--lod: expected E1,E2,… (increasing scales), got '" + s + "'");
        }
    }
    if (out.empty()) throw InputError("--lod: expected E1,E2,…");
    return out;
}

nlohmann::json report_of(const drawing::Drawing& in, const simplify::SimplifyResult& r, float eps,
                         double seconds, bool ground_truth) {
    nlohmann::json j = simplify::summary_json(in, r, eps, ground_truth);
    j["seconds"] = seconds;
    return j;
}

int run_simplify(const SimplifyCli& o, const Common& common, bool over) {
    const auto t0 = std::chrono::steady_clock::now();
    check_drawing_output(o.output);
    if (!o.clusters.empty()) check_drawing_output(o.clusters, "--clusters");
    if (!o.report.empty() && fs::path(o.report).extension() != ".json")
        throw InputError(o.report, 0, "--report must be a .json file");
    simplify::SimplifyOptions so = options_from(o);
    if (!o.lod.empty() && o.eps_option->count() > 0)
        throw InputError("give either --epsilon or --lod, not both");
    const bool automatic = o.lod.empty() && o.eps == "auto";
    std::vector<float> levels;
    if (!o.lod.empty()) {
        levels = parse_lod(o.lod);
    } else if (!automatic) {
        std::size_t used = 0;
        float e = 0.0f;
        try {
            e = std::stof(o.eps, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0 || used != o.eps.size())
            throw InputError("--epsilon: '" + o.eps + "' is not a number (or auto)");
        levels = {e};
    }
    if (over && levels.size() > 1) throw InputError("oversketch takes one --epsilon, not --lod");
    drawing::Drawing in = read_drawing(o.input);
    drawing::Drawing sketch;
    if (over) sketch = read_drawing(o.sketch);
    // The automatic scale of everything that will be clustered (with the new strokes).
    simplify::AutoScale scale;
    if (automatic) {
        drawing::Drawing all = in;
        for (const auto& s : sketch.strokes) all.strokes.push_back(s);
        scale = simplify::auto_scale(all);
        levels = {scale.epsilon};
    }
    std::vector<std::string> outputs;
    for (std::size_t i = 0; i < levels.size(); ++i)
        outputs.push_back(
            frame_path(o.output, static_cast<int>(i), static_cast<int>(levels.size())));
    for (const auto& p : outputs) check_not_input(p);
    if (!o.clusters.empty()) check_not_input(o.clusters);
    if (!o.report.empty()) check_not_input(o.report);

    nlohmann::json reports = nlohmann::json::array();
    Progress progress(over ? "oversketch" : "simplify", levels.size());
    auto ts = std::chrono::steady_clock::now();
    // Each level: its picture or SVG, its report, and for the first the clusters.
    auto level_done = [&](std::size_t i, const drawing::Drawing& level_in,
                          const simplify::SimplifyResult& r) {
        const auto now = std::chrono::steady_clock::now();
        const double secs = std::chrono::duration<double>(now - ts).count();
        write_drawing(outputs[i], r.drawing);
        nlohmann::json rep = report_of(level_in, r, levels[i], secs, !over && i == 0);
        rep["output"] = outputs[i];
        if (automatic) rep["epsilon_auto"] = simplify::auto_scale_json(scale);
        reports.push_back(rep);
        if (i == 0 && !o.clusters.empty())
            write_drawing(o.clusters, simplify::color_by_cluster(level_in, r.stroke_cluster));
        progress.advance();
        ts = std::chrono::steady_clock::now();
    };
    if (over) {
        so.eps = levels[0];
        drawing::Drawing level_in = in;
        for (const auto& s : sketch.strokes) level_in.strokes.push_back(s);
        level_done(0, level_in, simplify::oversketch(in, sketch, so, o.sketch_weight));
    } else {
        // Each level from the previous one (ch. 7.4, Fig. 7.11), lists and priorities kept.
        simplify::simplify_levels(in, levels, so, level_done);
    }
    progress.finish();
    nlohmann::json report = {
        {"verb", over ? "oversketch" : "simplify"},
        {"input", o.input},
        {"levels", reports},
        {"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
    if (over) report["sketch"] = o.sketch;
    if (!o.report.empty()) write_file_atomic(o.report, report.dump(2) + "\n");
    if (common.json) {
        print_json(report);
    } else {
        for (const auto& r : reports)
            log::info(
                "wrote {} (ε = {}{}: {} lines → {}{})", r["output"].get<std::string>(),
                r["epsilon"].get<float>(), r.contains("epsilon_auto") ? ", automatic" : "",
                r["input_lines"].get<std::size_t>(), r["output_lines"].get<std::size_t>(),
                r.contains("adjusted_rand_index")
                    ? fmt::format(", adjusted Rand index {:.3f} against the artist's clusters",
                                  r["adjusted_rand_index"].get<double>())
                    : "");
    }
    return 0;
}

void add_shared(CLI::App* sub, SimplifyCli& o) {
    sub->add_option("-o,--output", o.output,
                    "Output .svg (or .png); OUT_0000.svg … for several --lod levels")
        ->required();
    o.eps_option =
        sub->add_option(
               "--epsilon,-e", o.eps,
               "The scale ε: lines closer than ε may merge (canvas units), or auto: "
               "from the drawing's size and the spacing of its near-parallel strokes (the default; "
               "docs/simplify.md)")
            ->capture_default_str();
    sub->add_option("--strategy", o.strategy,
                    "New line per cluster: average (interpolates the cluster's lines) or longest "
                    "(its most significant line: nature priority, then length)")
        ->capture_default_str();
    sub->add_option("--category-by", o.category_by,
                    "Cluster only within categories: none, layer, color, nature, or list "
                    "(from --categories)")
        ->capture_default_str();
    sub->add_option("--categories", o.categories,
                    "JSON of the user's lists: {\"categories\": {NAME: [stroke ids]}, "
                    "\"priority\": {ID: number}}");
    sub->add_option("--significance", o.significance,
                    "The most significant line (--strategy longest): by nature, length, or "
                    "priority (from --categories)")
        ->capture_default_str();
    sub->add_option("--epsilon-for", o.eps_for, "A category's own ε: CATEGORY=E (repeatable)");
    sub->add_option("--strategy-for", o.strategy_for,
                    "A category's own strategy: CATEGORY=average|longest (repeatable)");
    sub->add_option("--attribute", o.attribute, "Attribute error: color (CIELAB), width or none")
        ->capture_default_str();
    sub->add_option("--color-range", o.color_range,
                    "ΔE76 at which colours count as completely different")
        ->capture_default_str();
    sub->add_option("--junction-turn", o.junction_turn,
                    "Lines that meet end to end merge when the second turns by at most this "
                    "(degrees; 180: every end-to-end path, as the thesis)")
        ->capture_default_str();
    sub->add_option("--overlap-turn", o.overlap_turn,
                    "Lines overlapping end to end merge when they run within this many degrees "
                    "of each other at the ends of the overlap (180: every such path, as the "
                    "thesis)")
        ->capture_default_str();
    sub->add_option(
           "--corner-angle", o.corner_angle,
           "Cut the input lines where they turn by more than this over 1.2 ε of arc "
           "(degrees; 85 by default, chosen on the shared sketches), so an outline's sides "
           "cluster apart; 180 keeps every corner, "
           "as the thesis")
        ->capture_default_str();
    sub->add_option("--crossing-angle", o.crossing_angle,
                    "A line may cross itself where its branches meet at more than this "
                    "(degrees, in [0, 90]): a loop or a figure of eight drawn in pieces becomes "
                    "one line; 90 takes every return within ε as a fold, as the thesis")
        ->capture_default_str();
    sub->add_option("--cover-angle", o.cover_angle,
                    "After the merges, a line within ε of a longer one over its whole length, "
                    "running within this many degrees of it, joins its cluster: an over-drawn "
                    "copy the merge left is not a line of its own (degrees, in [0, 90]; 0: "
                    "never, as the thesis)")
        ->capture_default_str();
    sub->add_flag("--width-from-hull", o.width_from_hull,
                  "Draw each new line as wide as its cluster's mean hull thickness");
    sub->add_option("--smooth", o.smooth, "Laplacian smoothing passes on the new lines")
        ->capture_default_str();
    sub->add_option("--clusters", o.clusters,
                    "Also write the input coloured by cluster (.svg/.png)");
    sub->add_option("--report", o.report,
                    "Also write a JSON report: line counts, lengths, input ids per new line, and "
                    "for .scap input the agreement with the ground-truth clusters");
}

}  // namespace

Verb add_simplify(CLI::App& app, Common& common) {
    auto o = std::make_shared<SimplifyCli>();
    CLI::App* sub = app.add_subcommand(
        "simplify", "Simplify a line drawing by geometric clustering at a scale ε (thesis ch. 7)");
    sub->add_option("input", o->input, "Drawing: .svg or .scap")->required();
    add_shared(sub, *o);
    sub->add_option("--lod", o->lod,
                    "A level-of-detail series: increasing scales E1,E2,…, each level simplified "
                    "from the previous one (replaces --epsilon)");
    add_common(*sub, common);
    return {sub, [o, &common]() { return run_simplify(*o, common, false); }};
}

Verb add_oversketch(CLI::App& app, Common& common) {
    auto o = std::make_shared<SimplifyCli>();
    CLI::App* sub = app.add_subcommand(
        "oversketch",
        "Merge new strokes into a drawing at a scale ε (progressive drawing, thesis Fig. 7.12)");
    sub->add_option("base", o->input, "The drawing so far: .svg or .scap")->required();
    sub->add_option("sketch", o->sketch, "The new strokes: .svg or .scap")->required();
    add_shared(sub, *o);
    sub->add_option("--sketch-weight", o->sketch_weight,
                    "How much more the new strokes count than the old lines")
        ->capture_default_str();
    add_common(*sub, common);
    return {sub, [o, &common]() { return run_simplify(*o, common, true); }};
}

}  // namespace depict::cli
