// depict.Drawing and depict.Stroke (strokes as numpy arrays), their files (SVG, .scap, Hershey),
// and the acquisition verbs over them: simplify, oversketch (ch. 7), analyze, synth (ch. 8).
#include <fmt/format.h>

#include <chrono>
#include <filesystem>

#include "../../apps/depict/cli.h"
#include "bind.h"
#include "depict/color/spaces.h"
#include "depict/core/file.h"
#include "depict/drawing/drawing.h"
#include "depict/drawing/hershey.h"
#include "depict/drawing/raster.h"
#include "depict/drawing/scap.h"
#include "depict/drawing/svg.h"
#include "depict/simplify/scale.h"
#include "depict/simplify/simplify.h"
#include "depict/synth/analysis.h"
#include "depict/synth/statistics.h"
#include "depict/synth/synthesis.h"

namespace depict::python {
namespace {

using drawing::Drawing;
using drawing::Nature;
using drawing::Stroke;

Nature parse_nature(const std::string& s) {
    for (auto n : {Nature::Silhouette, Nature::Crease, Nature::Border, Nature::Suggestive,
                   Nature::Hatching, Nature::User})
        if (drawing::nature_name(n) == s) return n;
    throw InputError(
        "nature must be silhouette, crease, border, suggestive, hatching or user, got '" + s + "'");
}

// A per-sample column: a scalar broadcast to n samples, or n values (`cols` per sample).
std::vector<double> column(const py::object& o, std::size_t n, int cols, const char* what) {
    auto a = as_doubles(o, what);
    check_finite(a.data(), static_cast<std::size_t>(a.size()), what);
    std::vector<double> out(n * static_cast<std::size_t>(cols));
    if (a.size() == cols) {
        for (std::size_t i = 0; i < n; ++i)
            for (int c = 0; c < cols; ++c)
                out[i * static_cast<std::size_t>(cols) + static_cast<std::size_t>(c)] = a.data()[c];
        return out;
    }
    if (static_cast<std::size_t>(a.size()) != n * static_cast<std::size_t>(cols))
        throw InputError(
            fmt::format("{}: expected {} value(s) per sample for {} samples, got shape {}", what,
                        cols, n, shape_of(a)));
    std::copy(a.data(), a.data() + a.size(), out.begin());
    return out;
}

Stroke make_stroke(const py::object& points, const py::object& widths, const py::object& pressures,
                   const py::object& colors, const std::string& category, const std::string& nature,
                   bool closed, int id, int cluster) {
    auto p = as_doubles(points, "Stroke: points");
    if (p.ndim() != 2 || p.shape(1) != 2)
        throw InputError("Stroke: points must have shape (N, 2), got " + shape_of(p));
    check_finite(p.data(), static_cast<std::size_t>(p.size()), "Stroke: points");
    const auto n = static_cast<std::size_t>(p.shape(0));
    const auto w = column(widths, n, 1, "Stroke: widths");
    for (double v : w)
        if (!(v >= 0.0)) throw InputError("Stroke: widths must be ≥ 0");
    const auto pr = column(pressures, n, 1, "Stroke: pressures");
    const auto c = column(colors, n, 4, "Stroke: colors");
    Stroke s;
    s.samples.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        auto& q = s.samples[i];
        q.position = glm::vec2(p.at(i, 0), p.at(i, 1));
        q.width = static_cast<float>(w[i]);
        q.pressure = static_cast<float>(pr[i]);
        q.color = glm::vec4(c[4 * i], c[4 * i + 1], c[4 * i + 2], c[4 * i + 3]);
    }
    s.category = category;
    s.nature = parse_nature(nature);
    s.closed = closed;
    s.id = id;
    s.cluster = cluster;
    return s;
}

template <class F>
py::array_t<float> sample_column(const Stroke& s, int cols, F get) {
    std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(s.samples.size())};
    if (cols > 1) shape.push_back(cols);
    py::array_t<float> out(shape);
    float* o = out.mutable_data();
    for (std::size_t i = 0; i < s.samples.size(); ++i)
        get(s.samples[i], o + i * static_cast<std::size_t>(cols));
    return out;
}

Drawing read_drawing(const py::object& path_obj, const std::string& fills, double tolerance,
                     const py::object& text, float text_size) {
    const InputsScope inputs;  // this call's inputs, released when it returns
    const std::string path = fspath(path_obj);
    const std::string ext = std::filesystem::path(path).extension().string();
    if (fills != "skip" && fills != "outline")
        throw InputError("fills must be skip or outline, got '" + fills + "'");
    if (!(tolerance > 0.0 && tolerance < 1e6)) throw InputError("tolerance must be in (0, 1e6)");
    py::gil_scoped_release release;
    if (ext == ".svg") {
        drawing::SvgReadOptions so;
        so.tolerance = tolerance;
        so.fills = fills == "outline" ? drawing::FillRule::Outline : drawing::FillRule::Skip;
        return drawing::read_svg(path, so);
    }
    if (ext == ".scap") return drawing::read_scap(path);
    if (ext == ".jhf") {
        if (text.is_none()) throw InputError(path, 0, "a Hershey font needs text= to lay out");
        std::string t;
        {
            py::gil_scoped_acquire gil;
            t = text.cast<std::string>();
        }
        if (!(text_size > 0.0f && text_size < 10000.0f))
            throw InputError("text_size must be in (0, 10000)");
        return drawing::layout_text(drawing::read_jhf(path), t, text_size);
    }
    throw InputError(path, 0, "unsupported drawing format '" + ext + "' (reads .svg, .scap, .jhf)");
}

drawing::WidthStyle width_style(const std::string& s) {
    if (s == "stroke") return drawing::WidthStyle::Stroke;
    if (s == "outline") return drawing::WidthStyle::Outline;
    throw InputError("width_style must be stroke or outline, got '" + s + "'");
}

drawing::RasterOptions raster_options(const py::object& size, const std::string& background,
                                      float width_scale) {
    drawing::RasterOptions r;
    if (!size.is_none()) {
        const auto s = size.cast<std::pair<int, int>>();
        std::tie(r.width, r.height) =
            cli::parse_size(std::to_string(s.first) + "x" + std::to_string(s.second), "size");
    }
    const glm::dvec3 bg = color::srgb_to_linear(color::parse_hex(background));
    r.background = glm::vec4(glm::vec3(bg), 1.0f);
    if (!(width_scale > 0.0f && width_scale < 1000.0f))
        throw InputError("width_scale must be in (0, 1000)");
    r.width_scale = width_scale;
    return r;
}

// The keywords of `depict simplify`, shared by simplify and oversketch.
simplify::SimplifyOptions simplify_options(
    float eps, const std::string& strategy, const std::string& category_by,
    const std::string& attribute, float color_range, float junction_turn, float overlap_turn,
    float corner_angle, float crossing_angle, float cover_angle, bool width_from_hull, int smooth,
    const std::string& significance, const py::object& eps_for, const py::object& strategy_for,
    const py::object& categories, const py::object& priority) {
    simplify::SimplifyOptions so;
    so.eps = eps;
    so.strategy = simplify::parse_strategy(strategy);
    so.category_by = simplify::parse_category_by(category_by);
    so.attribute = simplify::parse_attribute(attribute);
    if (!(color_range > 0.0f)) throw InputError("color_range must be > 0");
    so.color_range = color_range;
    so.width_from_hull = width_from_hull;
    so.junction_turn = junction_turn;
    so.overlap_turn = overlap_turn;
    so.corner_angle = corner_angle;
    so.crossing_angle = crossing_angle;
    so.cover_angle = cover_angle;
    if (smooth < 0 || smooth > 100) throw InputError("smooth must be in [0, 100]");
    so.smooth = smooth;
    so.significance = simplify::parse_significance(significance);
    try {
        if (!categories.is_none())
            for (auto [name, ids] : categories.cast<py::dict>())
                for (auto id : ids) so.category_list[id.cast<int>()] = py::str(name);
        if (!priority.is_none())
            for (auto [id, p] : priority.cast<py::dict>())
                so.priority[id.cast<int>()] = p.cast<float>();
        if (!eps_for.is_none())
            for (auto [cat, e] : eps_for.cast<py::dict>())
                so.eps_for[py::str(cat)] = e.cast<float>();
        if (!strategy_for.is_none())
            for (auto [cat, s] : strategy_for.cast<py::dict>())
                so.strategy_for[py::str(cat)] = simplify::parse_strategy(s.cast<std::string>());
    } catch (const py::cast_error& e) {
        throw InputError(std::string("categories {NAME: [stroke ids]}, priority {ID: p}, "
                                     "epsilon_for {CATEGORY: ε}, strategy_for {CATEGORY: name}: ") +
                         e.what());
    }
    if (category_by == "none" && !so.category_list.empty())
        so.category_by = simplify::CategoryBy::List;
    return so;
}

//! One simplification: the result and its input; the report is made when asked for.
struct Simplified {
    simplify::SimplifyResult result;
    Drawing input;
    float eps = 0;
    double seconds = 0;
    bool ground_truth = false;
    nlohmann::json epsilon_auto;  //!< how an automatic ε was chosen (null: ε was given)
    nlohmann::json report() const {
        nlohmann::json j = simplify::summary_json(input, result, eps, ground_truth);
        j["seconds"] = seconds;
        if (!epsilon_auto.is_null()) j["epsilon_auto"] = epsilon_auto;
        return j;
    }
};

Simplified make_simplified(Drawing in, simplify::SimplifyResult r, float eps, double seconds,
                           bool ground_truth) {
    Simplified s;
    s.result = std::move(r);
    s.input = std::move(in);
    s.eps = eps, s.seconds = seconds, s.ground_truth = ground_truth;
    return s;
}

#define DEPICT_SIMPLIFY_ARGS                                                                   \
    const std::string &strategy, const std::string &category_by, const std::string &attribute, \
        float color_range, float junction_turn, float overlap_turn, float corner_angle,        \
        float crossing_angle, float cover_angle, bool width_from_hull, int smooth,             \
        const std::string &significance, const py::object &eps_for,                            \
        const py::object &strategy_for, const py::object &categories, const py::object &priority
// Their Python keywords and defaults (the CLI's).
#define DEPICT_SIMPLIFY_KEYWORDS                                                                   \
    py::arg("strategy") = "average", py::arg("category_by") = "none",                              \
    py::arg("attribute") = "color", py::arg("color_range") = 50.0f,                                \
    py::arg("junction_turn") = 20.0f,                                                              \
    py::arg("overlap_turn") = simplify::SimplifyOptions{}.overlap_turn,                            \
    py::arg("corner_angle") = simplify::SimplifyOptions{}.corner_angle,                            \
    py::arg("crossing_angle") = simplify::SimplifyOptions{}.crossing_angle,                        \
    py::arg("cover_angle") = simplify::SimplifyOptions{}.cover_angle,                              \
    py::arg("width_from_hull") = false, py::arg("smooth") = 0, py::arg("significance") = "nature", \
    py::arg("epsilon_for") = py::none(), py::arg("strategy_for") = py::none(),                     \
    py::arg("categories") = py::none(), py::arg("priority") = py::none()
#define DEPICT_SIMPLIFY_PASS                                                                       \
    strategy, category_by, attribute, color_range, junction_turn, overlap_turn, corner_angle,      \
        crossing_angle, cover_angle, width_from_hull, smooth, significance, eps_for, strategy_for, \
        categories, priority

py::object simplify_fn(const Drawing& d, const py::object& epsilon, DEPICT_SIMPLIFY_ARGS,
                       const py::object& progress) {
    const bool automatic = py::isinstance<py::str>(epsilon);
    const bool series =
        !automatic && !py::isinstance<py::float_>(epsilon) && !py::isinstance<py::int_>(epsilon);
    std::vector<float> levels;
    nlohmann::json how;
    if (automatic) {
        if (epsilon.cast<std::string>() != "auto")
            throw InputError("epsilon: '" + epsilon.cast<std::string>() +
                             "' is not a scale (a number, a list of numbers, or 'auto')");
        const simplify::AutoScale a = simplify::auto_scale(d);
        levels.push_back(a.epsilon);
        how = simplify::auto_scale_json(a);
    } else if (series) {
        for (auto e : epsilon) levels.push_back(e.cast<float>());
        if (levels.empty()) throw InputError("epsilon: an empty list of scales");
        for (std::size_t i = 1; i < levels.size(); ++i)
            if (!(levels[i] > levels[i - 1]))
                throw InputError("epsilon: the scales of a level-of-detail series must increase");
    } else {
        levels.push_back(epsilon.cast<float>());
    }
    simplify::SimplifyOptions so = simplify_options(levels[0], DEPICT_SIMPLIFY_PASS);
    std::vector<Simplified> out;
    run_long(progress, [&] {
        if (!series) {  // one scale: the call itself, nothing around it
            const auto t0 = std::chrono::steady_clock::now();
            auto r = simplify::simplify(d, so);
            const auto t1 = std::chrono::steady_clock::now();
            out.push_back(make_simplified(d, std::move(r), levels[0],
                                          std::chrono::duration<double>(t1 - t0).count(), true));
            out.back().epsilon_auto = how;
            return;
        }
        Progress bar("simplify", levels.size());
        auto ts = std::chrono::steady_clock::now();
        simplify::simplify_levels(
            d, levels, so,
            [&](std::size_t i, const Drawing& in, const simplify::SimplifyResult& r) {
                const auto now = std::chrono::steady_clock::now();
                out.push_back(make_simplified(
                    in, r, levels[i], std::chrono::duration<double>(now - ts).count(), i == 0));
                bar.advance();
                ts = std::chrono::steady_clock::now();
            });
    });
    if (!series) return py::cast(std::move(out.front()));
    py::list l;
    for (auto& s : out) l.append(py::cast(std::move(s)));
    return l;
}

Simplified oversketch_fn(const Drawing& base, const Drawing& sketch, float eps, float sketch_weight,
                         DEPICT_SIMPLIFY_ARGS) {
    if (!(sketch_weight > 0.0f)) throw InputError("sketch_weight must be > 0");
    simplify::SimplifyOptions so = simplify_options(eps, DEPICT_SIMPLIFY_PASS);
    py::gil_scoped_release release;
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = simplify::oversketch(base, sketch, so, sketch_weight);
    Drawing level_in = base;
    for (const auto& s : sketch.strokes) level_in.strokes.push_back(s);
    return make_simplified(
        std::move(level_in), r, eps,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), false);
}

Simplified coarsen_fn(const Simplified& previous, float eps, DEPICT_SIMPLIFY_ARGS) {
    if (!(eps > previous.eps))
        throw InputError("epsilon: coarsen goes to a larger scale than the previous one (" +
                         std::to_string(previous.eps) + ")");
    simplify::SimplifyOptions so = simplify_options(eps, DEPICT_SIMPLIFY_PASS);
    py::gil_scoped_release release;
    const auto t0 = std::chrono::steady_clock::now();
    auto r = simplify::coarsen(previous.input, previous.result, so);
    return make_simplified(
        previous.input, std::move(r), eps,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
        previous.ground_truth);
}

synth::Fit parse_fit(const std::string& f) {
    if (f == "skeleton") return synth::Fit::Skeleton;
    if (f == "outline") return synth::Fit::Outline;
    throw InputError("fit must be skeleton or outline, got '" + f + "'");
}

synth::AnalysisOptions analysis_options(double scale, const std::string& fit, int dimension) {
    if (!(scale > 0) || !std::isfinite(scale))
        throw InputError("scale must be > 0, got " + std::to_string(scale));
    if (dimension != 1 && dimension != 2) throw InputError("dimension must be 1 or 2");
    synth::AnalysisOptions o;
    o.scale = scale;
    o.fit = parse_fit(fit);
    o.dimension = dimension;
    return o;
}

py::tuple synth_fn(const Drawing& reference, double scale, const py::object& rect,
                   const py::object& region, const py::object& path, int rings, double variation,
                   std::uint64_t seed, bool orient, const std::string& fit) {
    const int targets =
        (rect.is_none() ? 0 : 1) + (region.is_none() ? 0 : 1) + (path.is_none() ? 0 : 1);
    if (targets != 1) throw InputError("give exactly one of rect=, region= or path=");
    synth::AnalysisOptions ao = analysis_options(scale, fit, 2);
    synth::Target t;
    if (!rect.is_none()) {
        const auto s = rect.cast<std::pair<int, int>>();
        const auto [w, h] =
            cli::parse_size(std::to_string(s.first) + "x" + std::to_string(s.second), "rect");
        t = synth::rect_target(w, h);
    } else if (!region.is_none()) {
        t = synth::region_target(region.cast<const Drawing&>(), "region");
    } else {
        t = synth::path_target(path.cast<const Drawing&>(), "path");
    }
    ao.dimension = t.dimension;
    synth::SynthesisOptions so;
    so.rings = rings;
    so.variation = variation;
    so.seed = seed;
    so.orient = orient;
    nlohmann::json rep;
    Drawing result;
    {
        py::gil_scoped_release release;
        const auto t0 = std::chrono::steady_clock::now();
        const synth::Analysis a = synth::analyze(reference, ao);
        const auto t1 = std::chrono::steady_clock::now();
        const synth::Synthesis s = synth::synthesize(a, t, so);
        const auto t2 = std::chrono::steady_clock::now();
        rep = synth::compare_statistics(synth::reference_statistics(a),
                                        synth::result_statistics(a, s), t.dimension);
        rep["parameters"] = {
            {"scale", scale},           {"rings", rings}, {"variation", variation}, {"seed", seed},
            {"dimension", t.dimension}, {"fit", fit},     {"orient", orient}};
        rep["elements"] = {{"reference", a.elements.size()},
                           {"result", s.seeds.size()},
                           {"unmatched", s.unmatched}};
        rep["seconds"] = {{"analysis", std::chrono::duration<double>(t1 - t0).count()},
                          {"synthesis", std::chrono::duration<double>(t2 - t1).count()}};
        result = s.drawing;
    }
    return py::make_tuple(py::cast(std::move(result)), to_python(rep));
}

}  // namespace

void bind_drawing(py::module_& m) {
    py::class_<Stroke>(
        m, "Stroke",
        R"doc(A polyline with per-sample width, pressure and colour (linear RGBA), and a stroke id,
category (layer), nature and closed flag. The array properties are copies.)doc")
        .def(py::init(&make_stroke), py::arg("points"), py::arg("widths") = 1.0,
             py::arg("pressures") = 0.0, py::arg("colors") = std::array<double, 4>{0, 0, 0, 1},
             py::arg("category") = "", py::arg("nature") = "user", py::arg("closed") = false,
             py::arg("id") = 0, py::arg("cluster") = -1,
             "points: N×2 (canvas units, y down); widths, pressures: a number or N values; "
             "colors: one linear RGBA or N×4.")
        .def_property_readonly("points",
                               [](const Stroke& s) {
                                   return sample_column(
                                       s, 2, [](const drawing::Sample& q, float* o) {
                                           o[0] = q.position.x, o[1] = q.position.y;
                                       });
                               })
        .def_property_readonly("widths",
                               [](const Stroke& s) {
                                   return sample_column(
                                       s, 1,
                                       [](const drawing::Sample& q, float* o) { o[0] = q.width; });
                               })
        .def_property_readonly(
            "pressures",
            [](const Stroke& s) {
                return sample_column(s, 1,
                                     [](const drawing::Sample& q, float* o) { o[0] = q.pressure; });
            })
        .def_property_readonly("colors",
                               [](const Stroke& s) {
                                   return sample_column(s, 4,
                                                        [](const drawing::Sample& q, float* o) {
                                                            for (int c = 0; c < 4; ++c)
                                                                o[c] = q.color[c];
                                                        });
                               })
        .def_readwrite("id", &Stroke::id)
        .def_readwrite("category", &Stroke::category)
        .def_property(
            "nature", [](const Stroke& s) { return drawing::nature_name(s.nature); },
            [](Stroke& s, const std::string& n) { s.nature = parse_nature(n); })
        .def_readwrite("closed", &Stroke::closed)
        .def_readwrite("cluster", &Stroke::cluster)
        .def_property_readonly("arc_length", &Stroke::arc_length)
        .def("__len__", [](const Stroke& s) { return s.samples.size(); })
        .def("__repr__", [](const Stroke& s) {
            return fmt::format("<depict.Stroke {} samples, {}{}>", s.samples.size(),
                               drawing::nature_name(s.nature),
                               s.category.empty() ? "" : ", category " + s.category);
        });

    py::class_<Drawing>(m, "Drawing",
                        R"doc(An ordered list of strokes on a canvas (SVG user units, y down).

Drawing.read(path) reads SVG, .scap or a Hershey .jhf font (with text=); to_svg() and write()
give the SVG (or a PNG) `depict draw` writes; Jupyter shows it as SVG. strokes is a list of copies:
change a drawing with append() or by building a new one.)doc")
        .def(py::init([](float width, float height, const std::vector<Stroke>& strokes) {
                 if (!(width >= 0.0f && height >= 0.0f && std::isfinite(width) &&
                       std::isfinite(height)))
                     throw InputError("Drawing: width and height must be finite and ≥ 0");
                 Drawing d;
                 d.width = width, d.height = height, d.strokes = strokes;
                 return d;
             }),
             py::arg("width") = 0.0f, py::arg("height") = 0.0f,
             py::arg("strokes") = std::vector<Stroke>{})
        .def_static("read", &read_drawing, py::arg("path"), py::arg("fills") = "skip",
                    py::arg("tolerance") = 0.1, py::arg("text") = py::none(),
                    py::arg("text_size") = 32.0f,
                    "Read .svg (fills: 'skip' fill-only shapes, or keep their 'outline'; "
                    "tolerance: curve flattening), .scap, or .jhf (lays out text= at text_size).")
        .def_static(
            "from_svg",
            [](const std::string& text, const std::string& fills) {
                drawing::SvgReadOptions so;
                if (fills != "skip" && fills != "outline")
                    throw InputError("fills must be skip or outline, got '" + fills + "'");
                so.fills =
                    fills == "outline" ? drawing::FillRule::Outline : drawing::FillRule::Skip;
                return drawing::parse_svg(text, "<svg text>", so);
            },
            py::arg("text"), py::arg("fills") = "skip", "Parse SVG text.")
        .def_static(
            "from_scap",
            [](const std::string& text) { return drawing::parse_scap(text, "<scap text>"); },
            py::arg("text"), "Parse .scap text.")
        .def(
            "to_svg",
            [](const Drawing& d, const std::string& ws) {
                return drawing::write_svg(d, width_style(ws));
            },
            py::arg("width_style") = "stroke",
            "SVG text: 'stroke' (a path of each stroke's mean width) or 'outline' (filled "
            "outlines following the widths).")
        .def("_repr_svg_", [](const Drawing& d) { return drawing::write_svg(d); })
        .def(
            "rasterize",
            [](const Drawing& d, const py::object& size, const std::string& background,
               float width_scale) {
                const auto r = raster_options(size, background, width_scale);
                py::gil_scoped_release release;
                return drawing::rasterize(d, r);
            },
            py::arg("size") = py::none(), py::arg("background") = "#ffffff",
            py::arg("width_scale") = 1.0f, "The drawing as an Image (cairo), as depict draw's PNG.")
        .def(
            "write",
            [](const Drawing& d, const py::object& path_obj, const std::string& ws,
               const py::object& size, const std::string& background, float width_scale) {
                const std::string path = fspath(path_obj);
                const std::string ext = std::filesystem::path(path).extension().string();
                if (ext != ".svg" && ext != ".png")
                    throw InputError(path, 0, "output must be .png or .svg");
                const auto style = width_style(ws);
                const auto r = raster_options(size, background, width_scale);
                py::gil_scoped_release release;
                cli::write_drawing(path, d, style, r);
            },
            py::arg("path"), py::arg("width_style") = "stroke", py::arg("size") = py::none(),
            py::arg("background") = "#ffffff", py::arg("width_scale") = 1.0f,
            "Write .svg or .png, atomically.")
        .def(
            "append", [](Drawing& d, const Stroke& s) { d.strokes.push_back(s); },
            py::arg("stroke"))
        .def_property_readonly("strokes", [](const Drawing& d) { return d.strokes; })
        .def("__len__", [](const Drawing& d) { return d.strokes.size(); })
        .def("__getitem__",
             [](const Drawing& d, py::ssize_t i) {
                 const auto n = static_cast<py::ssize_t>(d.strokes.size());
                 if (i < 0) i += n;
                 if (i < 0 || i >= n) throw py::index_error("stroke index out of range");
                 return d.strokes[static_cast<std::size_t>(i)];
             })
        .def_readwrite("width", &Drawing::width)
        .def_readwrite("height", &Drawing::height)
        .def_property_readonly("sample_count", &Drawing::sample_count)
        .def("__repr__", [](const Drawing& d) {
            return fmt::format("<depict.Drawing {}×{}, {} strokes, {} samples>", d.width, d.height,
                               d.strokes.size(), d.sample_count());
        });

    py::class_<Simplified>(m, "Simplified", "A simplified drawing, with its clusters and report.")
        .def_property_readonly(
            "drawing", [](const Simplified& s) { return s.result.drawing; },
            "The new lines, one stroke per cluster.")
        .def_readonly("input", &Simplified::input, "The drawing this level simplified.")
        .def_property_readonly(
            "stroke_cluster",
            [](const Simplified& s) {
                return py::array_t<int>(static_cast<py::ssize_t>(s.result.stroke_cluster.size()),
                                        s.result.stroke_cluster.data());
            },
            "Per input stroke, its cluster.")
        .def_property_readonly(
            "report", [](const Simplified& s) { return to_python(s.report()); },
            "depict simplify's report for this level (a dict; the adjusted Rand index and "
            "purity against the artist's clusters when the input has them).")
        .def(
            "clusters",
            [](const Simplified& s) {
                return simplify::color_by_cluster(s.input, s.result.stroke_cluster);
            },
            "The input coloured by cluster (depict simplify --clusters).")
        .def("_repr_svg_", [](const Simplified& s) { return drawing::write_svg(s.result.drawing); })
        .def("__repr__", [](const Simplified& s) {
            return fmt::format("<depict.Simplified {} → {} lines>", s.input.strokes.size(),
                               s.result.drawing.strokes.size());
        });

    m.def("simplify", &simplify_fn, py::arg("drawing"), py::arg("epsilon") = "auto", py::kw_only(),
          DEPICT_SIMPLIFY_KEYWORDS, py::arg("progress") = py::none(),
          R"doc(Simplify a line drawing by geometric clustering at scale epsilon (thesis ch. 7).

epsilon: a scale in canvas units, 'auto' (the default: chosen from the drawing's spacing of
near-parallel strokes, as `depict simplify`; .report['epsilon_auto'] says how), or an
increasing list of scales (a level-of-detail series, each level from the previous one;
returns a list). corner_angle: cut lines at turns sharper than this (degrees; 180 keeps them);
crossing_angle: a line may cross itself where its branches meet at more than this (degrees;
90: every return within epsilon is a fold, as the thesis); cover_angle: after the merges, a
line within epsilon of a longer one over its whole length, running within this of it, joins
its cluster (degrees; 0: never, as the thesis);
overlap_turn: lines overlapping end to end merge only when they run within this of each other. strategy: 'average' or 'longest'.
category_by: 'none', 'layer', 'color', 'nature' (or categories={NAME: [stroke ids]}).
attribute: 'color', 'width', 'none', …; epsilon_for / strategy_for: per category.
Returns depict.Simplified: .drawing, .stroke_cluster, .report, .clusters() — what
`depict simplify` writes for the same arguments.)doc");
    m.def("oversketch", &oversketch_fn, py::arg("base"), py::arg("sketch"), py::arg("epsilon"),
          py::kw_only(), py::arg("sketch_weight") = 2.0f, DEPICT_SIMPLIFY_KEYWORDS,
          "Merge the strokes of `sketch` into `base` at epsilon, the new strokes weighing "
          "sketch_weight (ch. 7.4, depict oversketch). Returns depict.Simplified.");

    m.def("coarsen", &coarsen_fn, py::arg("previous"), py::arg("epsilon"), py::kw_only(),
          DEPICT_SIMPLIFY_KEYWORDS,
          R"doc(The previous level's work reused: `previous` (a depict.Simplified) simplified again
at the larger epsilon, as a level-of-detail series goes from one level to the next, its clusters
given in the original strokes. An approximation of depict.simplify(previous's input, epsilon) that
clusters tens of lines instead of hundreds of strokes (the studio canvas's preview while the
exact result is computed). Returns depict.Simplified.)doc");

    // The benchmark of the call overhead (bench/python_bench.py): the same simplify, n times in
    // C++, the mean seconds per call.
    m.def(
        "_simplify_native_seconds",
        [](const Drawing& d, float eps, int n) {
            simplify::SimplifyOptions so;
            so.eps = eps;
            py::gil_scoped_release release;
            std::size_t lines = 0;
            const auto t0 = std::chrono::steady_clock::now();
            for (int i = 0; i < n; ++i) lines += simplify::simplify(d, so).drawing.strokes.size();
            const double s =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            return lines > 0 ? s / n : -1.0;
        },
        py::arg("drawing"), py::arg("epsilon"), py::arg("n"));

    py::class_<synth::Analysis>(m, "Analysis",
                                "A stroke pattern's elements and neighbourhoods (thesis ch. 8.1).")
        .def_property_readonly(
            "report", [](const synth::Analysis& a) { return to_python(synth::analysis_report(a)); },
            "Elements (strokes, centre, angle, length, thickness), mean length and "
            "spacing, area, colour alternation: depict analyze --json.")
        .def_property_readonly("element_count",
                               [](const synth::Analysis& a) { return a.elements.size(); })
        .def_readonly("mean_length", &synth::Analysis::mean_length)
        .def_readonly("mean_spacing", &synth::Analysis::mean_spacing)
        .def_readonly("area", &synth::Analysis::area)
        .def(
            "drawing", [](const synth::Analysis& a) { return synth::analysis_drawing(a); },
            "The elements drawn: boxes over the reference (depict analyze's picture).")
        .def("_repr_svg_", [](const synth::Analysis& a) {
            return drawing::write_svg(synth::analysis_drawing(a));
        });

    m.def(
        "analyze",
        [](const Drawing& d, double scale, const std::string& fit, int dimension) {
            const auto o = analysis_options(scale, fit, dimension);
            py::gil_scoped_release release;
            return synth::analyze(d, o);
        },
        py::arg("drawing"), py::arg("scale"), py::kw_only(), py::arg("fit") = "skeleton",
        py::arg("dimension") = 2,
        "Analyse a stroke pattern at scale ε (canvas units): its elements (strokes grouped by "
        "proximity) and their neighbourhoods, as depict analyze. fit: 'skeleton' or 'outline'; "
        "dimension: 2 (a region) or 1 (a chain along a path).");
    m.def("synth", &synth_fn, py::arg("reference"), py::arg("scale"), py::kw_only(),
          py::arg("rect") = py::none(), py::arg("region") = py::none(),
          py::arg("path") = py::none(), py::arg("rings") = 2, py::arg("variation") = 0.0,
          py::arg("seed") = 1, py::arg("orient") = false, py::arg("fit") = "skeleton",
          R"doc(Synthesise a stroke pattern like `reference` (ch. 8.2); returns (drawing, report).

Give exactly one target: rect=(width, height), region=a Drawing of closed shapes, or path=a
Drawing whose first stroke is the path. rings: neighbourhood rings (1 to 5); variation: V in
[0, 1]; seed: same seed, same strokes; orient: turn elements along a path. As depict synth.)doc");
}

}  // namespace depict::python
