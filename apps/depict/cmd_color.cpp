// depict color convert | delta | name: check colours by hand; the palette work builds on the
// same code.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>
#include <memory>

#include "cli.h"
#include "depict/color/difference.h"
#include "depict/color/spaces.h"
#include "depict/color/terms.h"
#include "depict/core/error.h"
#include "depict/core/log.h"

namespace depict::cli {
namespace {

struct ColorOptions {
    std::string from, to, metric = "ciede2000", application = "graphic-arts";
    std::vector<std::string> values;
    double kL = 1, kC = 1, kH = 1, kE = 1, kCH = 1;
    bool terms = false;
};

bool is_hex_token(const std::string& t) {
    if (!t.empty() && t[0] == '#') return true;
    if (t.size() != 3 && t.size() != 6) return false;
    bool letter = false;
    for (char c : t) {
        if (!std::isxdigit(static_cast<unsigned char>(c))) return false;
        letter = letter || std::isalpha(static_cast<unsigned char>(c));
    }
    return letter;
}

double parse_number(const std::string& t) {
    try {
        std::size_t used = 0;
        double v = std::stod(t, &used);
        if (used != t.size() || !std::isfinite(v)) throw std::invalid_argument(t);
        return v;
    } catch (const std::exception&) {
        throw InputError("'" + t + "' is neither a number nor a hex colour");
    }
}

// Tokens → colours in `space`: a hex token is one sRGB colour (converted to `space`), numbers
// come in threes. sRGB numbers are on the 0–255 scale.
std::vector<color::dvec3> parse_colors(const std::vector<std::string>& tokens, color::Space space) {
    std::vector<color::dvec3> out;
    std::vector<double> pending;
    for (const auto& t : tokens) {
        if (is_hex_token(t)) {
            if (!pending.empty())
                throw InputError("a hex colour '" + t +
                                 "' follows an incomplete triple of numbers");
            out.push_back(color::convert(color::parse_hex(t), color::Space::Srgb, space));
            continue;
        }
        pending.push_back(parse_number(t));
        if (pending.size() == 3) {
            color::dvec3 c(pending[0], pending[1], pending[2]);
            if (space == color::Space::Srgb) c /= 255.0;
            out.push_back(c);
            pending.clear();
        }
    }
    if (!pending.empty())
        throw InputError("colour values come in threes; " + std::to_string(pending.size()) +
                         " number(s) left over");
    if (out.empty()) throw InputError("no colour given");
    return out;
}

int run_convert(const ColorOptions& o, const Common& common) {
    color::Space from = color::parse_space(o.from), to = color::parse_space(o.to);
    auto colors = parse_colors(o.values, from);
    nlohmann::json report = nlohmann::json::array();
    for (const auto& c : colors) {
        color::dvec3 r = color::convert(c, from, to);
        color::dvec3 shown = to == color::Space::Srgb ? r * 255.0 : r;
        std::string line = fmt::format("{} {} {}", shown.x, shown.y, shown.z);
        color::dvec3 srgb = color::convert(c, from, color::Space::Srgb);
        bool gamut = color::in_gamut(srgb, 1e-7);
        if (to == color::Space::Srgb) line += " " + color::to_hex(r);
        if (!gamut)
            log::warn("{} is outside the sRGB gamut", fmt::format("{} {} {}", c.x, c.y, c.z));
        if (common.json) {
            report.push_back({{"from", color::space_name(from)},
                              {"to", color::space_name(to)},
                              {"input", {c.x, c.y, c.z}},
                              {"output", {shown.x, shown.y, shown.z}},
                              {"hex", color::to_hex(srgb)},
                              {"in_srgb_gamut", gamut}});
        } else {
            std::cout << line << "\n";
        }
    }
    if (common.json) print_json(report);
    return 0;
}

int run_delta(const ColorOptions& o, const Common& common) {
    color::Metric metric = color::parse_metric(o.metric);
    auto labs = parse_colors(o.values, color::Space::Lab);
    if (labs.size() != 2)
        throw InputError(
            "color delta needs exactly two colours (L1 a1 b1 L2 a2 b2, or two hex "
            "colours), got " +
            std::to_string(labs.size()));
    if (o.application != "graphic-arts" && o.application != "textiles")
        throw InputError("--application must be graphic-arts or textiles, got '" + o.application +
                         "'");
    for (double k : {o.kL, o.kC, o.kH, o.kE, o.kCH})
        if (!(k > 0.0))
            throw InputError("parametric factors (--kl --kc --kh --ke --kch) must be > 0");
    const auto& a = labs[0];
    const auto& b = labs[1];
    color::DeltaParams params;
    params.kL = o.kL, params.kC = o.kC, params.kH = o.kH, params.kE = o.kE, params.kCH = o.kCH;
    params.application = o.application == "textiles" ? color::Cie94Application::Textiles
                                                     : color::Cie94Application::GraphicArts;
    const double d = color::delta_e(metric, a, b, params);
    color::Ciede2000Terms t;
    if (metric == color::Metric::Ciede2000) t = color::ciede2000_terms(a, b, o.kL, o.kC, o.kH);
    // In the order of Sharma, Wu & Dalal's table.
    std::vector<std::pair<const char*, double>> named;
    if (metric == color::Metric::Ciede2000)
        named = {{"G", t.G},     {"a1'", t.a1p}, {"a2'", t.a2p},      {"C1'", t.C1p},
                 {"C2'", t.C2p}, {"h1'", t.h1p}, {"h2'", t.h2p},      {"dL'", t.dLp},
                 {"dC'", t.dCp}, {"dH'", t.dHp}, {"hbar'", t.hbar_p}, {"T", t.T},
                 {"SL", t.SL},   {"SC", t.SC},   {"SH", t.SH},        {"RT", t.RT}};
    nlohmann::json terms;
    for (const auto& [k, v] : named) terms[k] = v;
    if (common.json) {
        nlohmann::json r = {{"metric", color::metric_name(metric)},
                            {"lab1", {a.x, a.y, a.z}},
                            {"lab2", {b.x, b.y, b.z}},
                            {"delta_e", d}};
        if (!terms.is_null()) r["terms"] = terms;
        print_json(r);
        return 0;
    }
    std::cout << fmt::format("{}", d) << "\n";
    if (o.terms)
        for (const auto& [k, v] : named) std::cout << fmt::format("{} {}", k, v) << "\n";
    return 0;
}

// The basic colour term of each colour and its fuzzy memberships (ch. 11.2.3, 12.1), largest
// first; with two colours also Seaborn's similarity S of the pair.
int run_name(const ColorOptions& o, const Common& common) {
    const color::Space from = color::parse_space(o.from);
    const auto colors = parse_colors(o.values, from);
    nlohmann::json report = nlohmann::json::array();
    std::vector<color::TermMemberships> all;
    for (const auto& c : colors) {
        const color::dvec3 lab = color::convert(c, from, color::Space::Lab);
        const color::TermMemberships mu = color::term_memberships(lab);
        all.push_back(mu);
        std::vector<int> order(color::kBasicTermCount);
        for (int i = 0; i < color::kBasicTermCount; ++i) order[static_cast<std::size_t>(i)] = i;
        std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
            return mu[static_cast<std::size_t>(a)] > mu[static_cast<std::size_t>(b)];
        });
        const std::string hex = color::to_hex(color::convert(c, from, color::Space::Srgb));
        const std::string term = color::term_name(color::dominant_term(mu));
        if (common.json) {
            nlohmann::json m = nlohmann::json::object();
            for (int i : order)
                m[color::term_name(static_cast<color::BasicTerm>(i))] =
                    mu[static_cast<std::size_t>(i)];
            report.push_back({{"hex", hex}, {"term", term}, {"memberships", m}});
        } else {
            std::string line = hex + " " + term;
            for (int k = 0; k < 3; ++k) {
                const int i = order[static_cast<std::size_t>(k)];
                line +=
                    fmt::format(" {}={:.3f}", color::term_name(static_cast<color::BasicTerm>(i)),
                                mu[static_cast<std::size_t>(i)]);
            }
            std::cout << line << "\n";
        }
    }
    if (all.size() == 2) {
        const double s = color::term_similarity(all[0], all[1]);
        if (common.json)
            report = {{"colors", report}, {"similarity", s}};
        else
            std::cout << fmt::format("similarity {:.4f}", s) << "\n";
    }
    if (common.json) print_json(report);
    return 0;
}

}  // namespace

Verb add_color(CLI::App& app, Common& common) {
    auto o = std::make_shared<ColorOptions>();
    CLI::App* color = app.add_subcommand("color", "Convert colours and measure colour differences");
    color->require_subcommand(1);

    CLI::App* conv = color->add_subcommand(
        "convert",
        "Convert colours between spaces.\nSpaces: srgb (hex or 0-255 triple), linear, xyz (Y=1 "
        "white), lab, lch, din99, din99b, din99c, din99d, din99o. White: D65.");
    conv->add_option("--from", o->from, "Space of the input values")->required();
    conv->add_option("--to", o->to, "Space to convert to")->required();
    conv->add_option("values", o->values, "Colours: three numbers each, or #rrggbb for srgb")
        ->required();
    add_common(*conv, common);

    CLI::App* delta = color->add_subcommand("delta",
                                            "Colour difference between two CIELAB colours (L1 a1 "
                                            "b1 L2 a2 b2) or two hex sRGB colours.");
    delta
        ->add_option("--metric", o->metric,
                     "cie76, cie94, ciede2000, din99, din99b, din99c, din99d, din99o")
        ->capture_default_str();
    delta->add_option("--application", o->application, "CIE94 weights: graphic-arts or textiles")
        ->capture_default_str();
    delta->add_option("--kl", o->kL, "CIEDE2000 lightness factor kL")->capture_default_str();
    delta->add_option("--kc", o->kC, "CIEDE2000 chroma factor kC")->capture_default_str();
    delta->add_option("--kh", o->kH, "CIEDE2000 hue factor kH")->capture_default_str();
    delta->add_option("--ke", o->kE, "DIN99 factor kE")->capture_default_str();
    delta->add_option("--kch", o->kCH, "DIN99 factor kCH")->capture_default_str();
    delta->add_flag("--terms", o->terms, "Also print the CIEDE2000 intermediate values");
    delta->add_option("values", o->values, "Two colours")->required();
    add_common(*delta, common);

    CLI::App* name = color->add_subcommand(
        "name",
        "The basic colour term of each colour (black, white, grey, red, green, yellow, blue, "
        "brown, orange, pink, purple) and its three largest fuzzy memberships; for two colours "
        "also their term similarity S (Seaborn et al. 1999) in [0, 1].");
    name->add_option("--from", o->from, "Space of the input values (default: srgb)")
        ->default_val("srgb");
    name->add_option("values", o->values, "Colours: #rrggbb, or three numbers each")->required();
    add_common(*name, common);

    return {color, [o, conv, name, &common]() {
                if (conv->parsed()) return run_convert(*o, common);
                if (name->parsed()) return run_name(*o, common);
                return run_delta(*o, common);
            }};
}

}  // namespace depict::cli
