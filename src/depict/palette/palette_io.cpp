#include "depict/palette/palette_io.h"

#include <fmt/format.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "depict/core/error.h"
#include "depict/core/file.h"

namespace depict::palette {
namespace {

using nlohmann::json;

json vec(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

const char* kernel_name(Kernel k) { return k == Kernel::Flat ? "flat" : "epanechnikov"; }

// Reading helpers: every error names the file and the JSON path.
struct Reader {
    const std::string& name;
    [[noreturn]] void fail(const std::string& path, const std::string& why) const {
        throw InputError(name, 0, path + ": " + why);
    }
    glm::dvec3 vec3(const json& j, const std::string& path) const {
        if (!j.is_array() || j.size() != 3) fail(path, "must be an array of 3 numbers");
        glm::dvec3 v;
        for (int k = 0; k < 3; ++k) {
            if (!j[k].is_number()) fail(path, "must be an array of 3 numbers");
            v[k] = j[k].get<double>();
            if (!std::isfinite(v[k]) || std::abs(v[k]) > 1e6) fail(path, "out of range");
        }
        return v;
    }
    glm::dmat3 rows3(const json& j, const std::string& path) const {
        if (!j.is_array() || j.size() != 3) fail(path, "must be 3 rows of 3 numbers");
        glm::dmat3 m(0);
        for (int r = 0; r < 3; ++r) {
            const glm::dvec3 row = vec3(j[r], fmt::format("{}[{}]", path, r));
            for (int k = 0; k < 3; ++k) m[k][r] = row[k];
        }
        return m;
    }
};

}  // namespace

json prototype_json(const Prototype& p) {
    json terms = json::object();
    for (int i = 0; i < color::kBasicTermCount; ++i)
        terms[color::term_name(static_cast<color::BasicTerm>(i))] = p.memberships[i];
    json cov = json::array(), axes = json::array();
    for (int r = 0; r < 3; ++r) {
        cov.push_back(json::array({p.covariance[0][r], p.covariance[1][r], p.covariance[2][r]}));
        axes.push_back(vec(p.axes[r]));
    }
    return {{"hex", color::to_hex(p.srgb)},
            {"mean", vec(p.mean)},
            {"lab", vec(p.lab)},
            {"covariance", cov},
            {"axes", axes},
            {"variances", vec(p.variances)},
            {"share", p.share},
            {"pixels", p.pixels},
            {"mode", vec(p.mode)},
            {"centroid", json::array({p.centroid.x, p.centroid.y})},
            {"term", color::term_name(p.term)},
            {"membership", p.membership},
            {"terms", terms}};
}

json palette_json(const Palette& p) {
    json protos = json::array();
    for (const auto& q : p.prototypes) protos.push_back(prototype_json(q));
    return {{"format", "depict-palette"},
            {"version", 1},
            {"space", palette_space_name(p.space)},
            {"prototypes", protos}};
}

json extraction_json(const Extraction& ex, const std::string& input, bool timings) {
    json j = palette_json(ex.palette);
    const auto& o = ex.options;
    j["input"] = input;
    j["parameters"] = {{"metric", palette_space_name(o.space)},
                       {"tolerance", o.tolerance},
                       {"tolerance_used", ex.tolerance_used},
                       {"sigma_d", o.mean_shift.sigma_d},
                       {"sigma_r", o.mean_shift.sigma_r},
                       {"kernel", kernel_name(o.mean_shift.kernel)},
                       {"speedup", o.mean_shift.speedup == Speedup::None ? "none" : "trajectory"},
                       {"merge_fraction", o.mean_shift.merge_fraction},
                       {"max_colors", o.max_colors},
                       {"max_colors_by", o.fit_max_colors ? "fit" : "tolerance"},
                       {"max_colors_reached", ex.max_colors_reached},
                       {"keep_terms_apart", o.keep_terms_apart},
                       {"max_pixels", o.max_pixels}};
    if (o.background) j["parameters"]["background"] = color::to_hex(*o.background);
    if (o.keep_terms_apart) j["parameters"]["term_similarity"] = o.term_similarity;
    j["statistics"] = {{"input_size", {ex.input_width, ex.input_height}},
                       {"analysed_size", {ex.features.width, ex.features.height}},
                       {"visible_pixels", ex.valid_pixels},
                       {"kept_pixels", ex.kept_pixels},
                       {"coverage", ex.valid_pixels > 0 ? static_cast<double>(ex.kept_pixels) /
                                                              static_cast<double>(ex.valid_pixels)
                                                        : 0.0},
                       {"regions", ex.regions},
                       {"regions_of_interest", ex.kept_regions},
                       {"prototypes", ex.palette.prototypes.size()},
                       {"mean_delta_e", ex.mean_delta_e},
                       {"mean_delta_e2000", ex.mean_delta_e2000},
                       {"mean_shift_iterations", ex.segmentation.mean_iterations}};
    if (timings)
        j["statistics"]["seconds"] = {
            {"features", ex.seconds_features}, {"segment", ex.seconds_segment},
            {"denoise", ex.seconds_denoise},   {"cluster", ex.seconds_cluster},
            {"pca", ex.seconds_pca},           {"fit", ex.seconds_fit}};
    return j;
}

std::string palette_gpl(const Palette& p, const std::string& name) {
    std::string out = "GIMP Palette\nName: " + name + "\nColumns: 8\n#\n";
    int i = 1;
    for (const auto& q : p.prototypes) {
        const std::string hex = color::to_hex(q.srgb);
        const int r = std::stoi(hex.substr(1, 2), nullptr, 16);
        const int g = std::stoi(hex.substr(3, 2), nullptr, 16);
        const int b = std::stoi(hex.substr(5, 2), nullptr, 16);
        out += fmt::format("{:3d} {:3d} {:3d}\t{} {} {:.1f}%\n", r, g, b, i++,
                           color::term_name(q.term), 100.0 * q.share);
    }
    return out;
}

std::string palette_css(const Palette& p) {
    std::string out = ":root {\n";
    int i = 1;
    for (const auto& q : p.prototypes)
        out += fmt::format("  --palette-{}: {}; /* {}, {:.1f}% */\n", i++, color::to_hex(q.srgb),
                           color::term_name(q.term), 100.0 * q.share);
    return out + "}\n";
}

Palette parse_palette_json(const std::string& text, const std::string& name) {
    json j;
    try {
        j = json::parse(text);
    } catch (const json::parse_error& e) {
        throw InputError(name, 0, std::string("not JSON: ") + e.what());
    } catch (const json::exception& e) {  // e.g. a number too large for a double
        throw InputError(name, 0, std::string("not readable JSON: ") + e.what());
    }
    Reader rd{name};
    if (!j.is_object()) rd.fail("$", "must be an object");
    if (!j.contains("space") || !j["space"].is_string()) rd.fail("space", "missing (a string)");
    Palette p;
    try {
        p.space = parse_palette_space(j["space"].get<std::string>());
    } catch (const InputError& e) {
        rd.fail("space", e.reason());
    }
    if (!j.contains("prototypes") || !j["prototypes"].is_array() || j["prototypes"].empty())
        rd.fail("prototypes", "missing or empty (an array of prototypes)");
    const json& arr = j["prototypes"];
    if (arr.size() > 100000) rd.fail("prototypes", "too many");
    for (std::size_t i = 0; i < arr.size(); ++i) {
        const std::string at = fmt::format("prototypes[{}]", i);
        const json& q = arr[i];
        if (!q.is_object()) rd.fail(at, "must be an object");
        Prototype proto;
        bool have_mean = false;
        if (q.contains("mean")) {
            proto.mean = rd.vec3(q["mean"], at + ".mean");
            have_mean = true;
        } else if (q.contains("lab")) {
            proto.mean = lab_to_space(rd.vec3(q["lab"], at + ".lab"), p.space);
            have_mean = true;
        }
        if (q.contains("hex")) {
            if (!q["hex"].is_string()) rd.fail(at + ".hex", "must be a string #rrggbb");
            glm::dvec3 srgb;
            try {
                srgb = color::parse_hex(q["hex"].get<std::string>());
            } catch (const InputError& e) {
                rd.fail(at + ".hex", e.reason());
            }
            const bool differs =
                !have_mean ||
                color::to_hex(glm::clamp(color::lab_to_srgb(space_to_lab(proto.mean, p.space)),
                                         glm::dvec3(0), glm::dvec3(1))) != color::to_hex(srgb);
            if (differs) proto.mean = lab_to_space(color::srgb_to_lab(srgb), p.space);
            have_mean = true;
        }
        if (!have_mean) rd.fail(at, "needs a mean, lab or hex colour");
        if (q.contains("covariance")) {
            proto.covariance = rd.rows3(q["covariance"], at + ".covariance");
        } else if (q.contains("axes") && q.contains("variances")) {
            const glm::dmat3 rows = rd.rows3(q["axes"], at + ".axes");
            const glm::dvec3 var = rd.vec3(q["variances"], at + ".variances");
            glm::dmat3 c(0);
            for (int k = 0; k < 3; ++k) {
                glm::dvec3 a(rows[0][k], rows[1][k], rows[2][k]);
                const double len = glm::length(a);
                if (len < 1e-9) rd.fail(fmt::format("{}.axes[{}]", at, k), "is a zero vector");
                a /= len;
                if (var[k] < 0) rd.fail(at + ".variances", "must not be negative");
                c += var[k] * glm::outerProduct(a, a);
            }
            proto.covariance = c;
        } else {
            proto.covariance = glm::dmat3(1.0);  // a unit spread when none is given
        }
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                if (std::abs(proto.covariance[a][b] - proto.covariance[b][a]) >
                    1e-6 * (1 + std::abs(proto.covariance[a][b])))
                    rd.fail(at + ".covariance", "must be symmetric");
        if (q.contains("share")) {
            if (!q["share"].is_number() || !(q["share"].get<double>() >= 0))
                rd.fail(at + ".share", "must be a number ≥ 0");
            proto.share = q["share"].get<double>();
        } else {
            proto.share = 1.0 / static_cast<double>(arr.size());
        }
        refresh_prototype(proto, p.space);
        if (proto.variances.z < -1e-9)
            rd.fail(at + ".covariance", "must be positive semi-definite");
        proto.mode = proto.mean;
        p.prototypes.push_back(proto);
    }
    return p;
}

Palette read_palette(const std::filesystem::path& path) {
    return parse_palette_json(read_file(path), path.string());
}

void write_palette(const std::filesystem::path& path, const Extraction& ex,
                   const std::string& input) {
    const std::string ext = path.extension().string();
    std::string text;
    if (ext == ".json")
        text = extraction_json(ex, input).dump(2) + "\n";
    else if (ext == ".gpl")
        text = palette_gpl(ex.palette, std::filesystem::path(input).stem().string());
    else if (ext == ".css")
        text = palette_css(ex.palette);
    else
        throw InputError(path.string(), 0, "palette output must be .json, .gpl or .css");
    write_file_atomic(path, text);
}

}  // namespace depict::palette
