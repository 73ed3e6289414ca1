// depict.palette and depict.recolor (thesis ch. 11): a picture's palette with its prototypes,
// files (JSON, GIMP .gpl, CSS) and pictures, and recolouring by edits, a target palette or a
// reference picture — the functions `depict palette` and `depict recolor` call.
#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "../../apps/depict/palette_args.h"
#include "bind.h"
#include "depict/core/file.h"
#include "depict/image/io.h"
#include "depict/palette/palette_io.h"
#include "depict/palette/pictures.h"
#include "depict/palette/recolor.h"

namespace depict::python {
namespace {

using palette::Palette;
using palette::Prototype;

//! A palette, with the extraction that made it when there was one.
struct PyPalette {
    Palette palette;
    std::shared_ptr<const palette::Extraction> extraction;  //!< null for a palette read or edited
    std::string source;                                     //!< the picture's name ("" unknown)
};

template <int N>
py::array_t<double> vec(const glm::vec<N, double>& v) {
    py::array_t<double> out(N);
    for (int i = 0; i < N; ++i) out.mutable_data()[i] = v[i];
    return out;
}

py::array_t<double> mat_rows(const glm::dmat3& m) {  // rows: m[c][r] is column c, row r
    py::array_t<double> out({3, 3});
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out.mutable_data()[3 * r + c] = m[c][r];
    return out;
}

const image::Image& as_image(const py::object& o, std::unique_ptr<image::Image>& keep,
                             std::string& name) {
    if (py::isinstance<image::Image>(o)) return o.cast<const image::Image&>();
    if (is_path(o)) {
        name = fspath(o);
        py::gil_scoped_release release;
        keep = std::make_unique<image::Image>(image::read_image(name));
        return *keep;
    }
    if (py::isinstance<py::array>(o)) {
        py::object from_numpy =
            py::module_::import("depict._depict").attr("Image").attr("from_numpy");
        keep = std::make_unique<image::Image>(from_numpy(o).cast<image::Image>());
        return *keep;
    }
    throw InputError("expected a depict.Image, an sRGB array or a picture's path");
}

// palette() and recolor() keywords → the CLI's PaletteArgs (same checks, same messages).
cli::PaletteArgs palette_args(double tolerance, double sigma_d, double sigma_r,
                              const std::string& metric, const std::string& kernel,
                              const std::string& speedup, double merge_fraction, int max_colors,
                              const std::string& max_colors_by, bool keep_terms_apart,
                              double term_similarity, const std::string& background,
                              double background_tolerance, long long max_pixels) {
    cli::PaletteArgs a;
    a.tolerance = tolerance, a.sigma_d = sigma_d, a.sigma_r = sigma_r;
    a.metric = metric, a.kernel = kernel, a.speedup = speedup;
    a.merge_fraction = merge_fraction, a.max_colors = max_colors;
    a.max_colors_by = max_colors_by;
    a.keep_terms_apart = keep_terms_apart, a.term_similarity = term_similarity;
    a.background = background, a.background_tolerance = background_tolerance,
    a.max_pixels = max_pixels;
    return a;
}

#define DEPICT_PALETTE_ARGS                                                                 \
    double tolerance, double sigma_d, double sigma_r, const std::string &metric,            \
        const std::string &kernel, const std::string &speedup, double merge_fraction,       \
        int max_colors, const std::string &max_colors_by, bool keep_terms_apart,            \
        double term_similarity, const std::string &background, double background_tolerance, \
        long long max_pixels
#define DEPICT_PALETTE_PASS                                                                 \
    tolerance, sigma_d, sigma_r, metric, kernel, speedup, merge_fraction, max_colors,       \
        max_colors_by, keep_terms_apart, term_similarity, background, background_tolerance, \
        max_pixels

PyPalette extract(const py::object& image, DEPICT_PALETTE_ARGS, const py::object& progress) {
    const InputsScope inputs;  // this call's inputs, released when it returns
    const palette::PaletteOptions o = palette_args(DEPICT_PALETTE_PASS).options();
    std::unique_ptr<image::Image> keep;
    std::string name;
    const image::Image& img = as_image(image, keep, name);
    PyPalette p;
    p.source = name;
    auto ex = run_long(progress, [&] {
        const int rows = palette::analysed_size(img.width(), img.height(), o.max_pixels).second;
        Progress bar("mean shift", static_cast<std::size_t>(rows));
        return std::make_shared<const palette::Extraction>(palette::extract_palette(img, o, &bar));
    });
    p.palette = ex->palette;
    p.extraction = std::move(ex);
    return p;
}

std::string palette_text(const PyPalette& p, const std::string& format) {
    if (format == "json")
        return (p.extraction ? palette::extraction_json(*p.extraction, p.source)
                             : palette::palette_json(p.palette))
                   .dump(2) +
               "\n";
    if (format == "gpl")
        return palette::palette_gpl(p.palette, std::filesystem::path(p.source).stem().string());
    if (format == "css") return palette::palette_css(p.palette);
    throw InputError("palette format must be json, gpl or css, got '" + format + "'");
}

std::string swatch_html(const PyPalette& p) {
    std::string rows;
    int i = 1;
    for (const auto& q : p.palette.prototypes)
        rows += fmt::format(
            "<tr><td>{}</td><td style=\"background:{};width:3em\"></td><td>{}</td>"
            "<td>{:.1f}%</td><td>{}</td></tr>",
            i++, color::to_hex(q.srgb), color::to_hex(q.srgb), 100.0 * q.share,
            color::term_name(q.term));
    return "<div style=\"display:flex;gap:1em;align-items:flex-start\">" +
           palette::swatch_svg(p.palette) +
           "<table><tr><th>#</th><th></th><th>hex</th><th>share</th><th>term</th></tr>" + rows +
           "</table></div>";
}

image::Image recolor(const py::object& image, const py::object& source_palette,
                     const py::object& edits, const py::object& to, const py::object& like,
                     const std::string& association, const std::string& match, double softness,
                     double max_gain, double min_variance, DEPICT_PALETTE_ARGS,
                     const py::object& progress) {
    const InputsScope inputs;  // this call's inputs, released when it returns
    const int sources =
        (to.is_none() ? 0 : 1) + (like.is_none() ? 0 : 1) + (edits.is_none() ? 0 : 1);
    if (sources != 1) throw InputError("give exactly one of to=, like= or edits=");
    palette::RecolorOptions ro;
    if (association == "soft")
        ro.association = palette::Association::Soft;
    else if (association == "hard")
        ro.association = palette::Association::Hard;
    else
        throw InputError("association must be soft or hard, got '" + association + "'");
    if (match != "share" && match != "nearest")
        throw InputError("match must be share or nearest, got '" + match + "'");
    ro.softness = softness, ro.max_gain = max_gain, ro.min_variance = min_variance;
    const palette::PaletteOptions po = palette_args(DEPICT_PALETTE_PASS).options();
    std::vector<std::string> edit_list;
    if (!edits.is_none()) {
        if (py::isinstance<py::str>(edits))
            edit_list.push_back(edits.cast<std::string>());
        else
            edit_list = edits.cast<std::vector<std::string>>();
        if (edit_list.empty()) throw InputError("edits: an empty list");
    }
    std::unique_ptr<image::Image> keep, keep_ref;
    std::string name, ref_name;
    const image::Image& img = as_image(image, keep, name);
    const image::Image* ref = like.is_none() ? nullptr : &as_image(like, keep_ref, ref_name);
    std::optional<Palette> given, target;
    if (!source_palette.is_none()) given = source_palette.cast<const PyPalette&>().palette;
    if (!to.is_none()) target = to.cast<const PyPalette&>().palette;
    std::vector<std::string> warnings;
    auto out = run_long(progress, [&] {
        const Palette from = given ? *given : palette::extract_palette(img, po).palette;
        palette::RecolorPlan plan;
        if (target)
            plan = palette::plan_to(from, *target, ro, "to");
        else if (!edit_list.empty())
            plan = palette::plan_edits(from, edit_list, ro);
        else
            plan = palette::plan_like(
                from, palette::extract_palette(*ref, po).palette,
                match == "share" ? palette::Matching::Share : palette::Matching::Nearest, ro);
        warnings = plan.warnings;
        return palette::recolor(img, from, plan.maps, ro);
    });
    if (!warnings.empty()) {
        py::object warn = py::module_::import("warnings").attr("warn");
        for (const auto& w : warnings) warn(w);
    }
    return out;
}

}  // namespace

void bind_palette(py::module_& m) {
    py::class_<Prototype>(m, "Prototype",
                          "One colour of a palette: a Gaussian in the palette's space.")
        .def_property_readonly(
            "mean", [](const Prototype& p) { return vec(p.mean); }, "In the palette space.")
        .def_property_readonly("lab", [](const Prototype& p) { return vec(p.lab); })
        .def_property_readonly(
            "srgb", [](const Prototype& p) { return vec(p.srgb); }, "sRGB in [0, 1].")
        .def_property_readonly("hex", [](const Prototype& p) { return color::to_hex(p.srgb); })
        .def_property_readonly("covariance",
                               [](const Prototype& p) { return mat_rows(p.covariance); })
        .def_property_readonly("variances", [](const Prototype& p) { return vec(p.variances); })
        .def_property_readonly(
            "axes", [](const Prototype& p) { return mat_rows(glm::transpose(p.axes)); },
            "Rows: the unit principal axes, largest variance first.")
        .def_readonly("share", &Prototype::share)
        .def_readonly("pixels", &Prototype::pixels)
        .def_property_readonly(
            "term", [](const Prototype& p) { return color::term_name(p.term); },
            "Its basic colour term.")
        .def_readonly("membership", &Prototype::membership)
        .def("__repr__", [](const Prototype& p) {
            return fmt::format("<depict.Prototype {} {:.1f}% {}>", color::to_hex(p.srgb),
                               100.0 * p.share, color::term_name(p.term));
        });

    py::class_<PyPalette>(
        m, "Palette",
        R"doc(A picture's colour palette: prototypes with mean, covariance, share and basic colour term.

to_json() / to_gpl() / to_css() give the files `depict palette -o` writes; swatch() the picture;
Jupyter shows the swatch and a table.)doc")
        .def_static(
            "read",
            [](const std::string& path) {
                PyPalette p;
                p.palette = palette::read_palette(path);
                return p;
            },
            py::arg("path"), "Read a palette JSON (depict's format; a changed hex is an edit).")
        .def_static(
            "from_json",
            [](const std::string& text) {
                PyPalette p;
                p.palette = palette::parse_palette_json(text, "<palette JSON>");
                return p;
            },
            py::arg("text"))
        .def_property_readonly("prototypes",
                               [](const PyPalette& p) { return p.palette.prototypes; })
        .def_property_readonly(
            "space",
            [](const PyPalette& p) { return palette::palette_space_name(p.palette.space); })
        .def_property_readonly(
            "colors",
            [](const PyPalette& p) {
                py::array_t<double> out(
                    {static_cast<py::ssize_t>(p.palette.prototypes.size()), py::ssize_t{3}});
                for (std::size_t i = 0; i < p.palette.prototypes.size(); ++i)
                    for (int c = 0; c < 3; ++c)
                        out.mutable_data()[3 * i + static_cast<std::size_t>(c)] =
                            p.palette.prototypes[i].srgb[c];
                return out;
            },
            "K×3 sRGB [0, 1] means.")
        .def_property_readonly(
            "report",
            [](const PyPalette& p) -> py::object {
                if (!p.extraction) return py::none();
                return to_python(palette::extraction_json(*p.extraction, p.source, true));
            },
            "The extraction's parameters, statistics and timings (depict palette --json), or None.")
        .def("to_json", [](const PyPalette& p) { return palette_text(p, "json"); })
        .def("to_gpl", [](const PyPalette& p) { return palette_text(p, "gpl"); })
        .def("to_css", [](const PyPalette& p) { return palette_text(p, "css"); })
        .def(
            "write",
            [](const PyPalette& p, const std::string& path) {
                const std::string ext = std::filesystem::path(path).extension().string();
                if (ext != ".json" && ext != ".gpl" && ext != ".css")
                    throw InputError(path, 0, "palette output must be .json, .gpl or .css");
                write_file_atomic(path, palette_text(p, ext.substr(1)));
            },
            py::arg("path"), "Write .json, .gpl or .css by the extension, atomically.")
        .def(
            "swatch",
            [](const PyPalette& p, int disc, int columns) {
                if (disc < 8 || disc > 1024 || columns < 1 || columns > 64)
                    throw InputError("swatch: disc in [8, 1024] pixels, columns in [1, 64]");
                palette::SwatchOptions o;
                o.disc = disc, o.columns = columns;
                return palette::swatch_image(p.palette, o);
            },
            py::arg("disc") = 112, py::arg("columns") = 6,
            "The swatch picture: a disc per prototype showing its spread.")
        .def("swatch_svg", [](const PyPalette& p) { return palette::swatch_svg(p.palette); })
        .def(
            "segmentation",
            [](const PyPalette& p) {
                if (!p.extraction)
                    throw InputError("segmentation: this palette was not extracted here");
                return palette::segmentation_image(*p.extraction);
            },
            "Every pixel painted with its prototype (depict palette --segmentation).")
        .def(
            "scatter",
            [](const PyPalette& p) {
                if (!p.extraction) throw InputError("scatter: this palette was not extracted here");
                return palette::scatter_image(*p.extraction);
            },
            "Pixels, region modes and prototypes in colour space (depict palette --scatter).")
        .def("_repr_html_", &swatch_html)
        .def("__len__", [](const PyPalette& p) { return p.palette.prototypes.size(); })
        .def("__repr__", [](const PyPalette& p) {
            std::string hexes;
            for (const auto& q : p.palette.prototypes)
                hexes += (hexes.empty() ? "" : " ") + color::to_hex(q.srgb);
            return fmt::format("<depict.Palette {} prototypes in {}: {}>",
                               p.palette.prototypes.size(),
                               palette::palette_space_name(p.palette.space), hexes);
        });

    const cli::PaletteArgs d;
    m.def(
        "palette", &extract, py::arg("image"), py::kw_only(), py::arg("tolerance") = d.tolerance,
        py::arg("sigma_d") = d.sigma_d, py::arg("sigma_r") = d.sigma_r,
        py::arg("metric") = d.metric, py::arg("kernel") = d.kernel, py::arg("speedup") = d.speedup,
        py::arg("merge_fraction") = d.merge_fraction, py::arg("max_colors") = d.max_colors,
        py::arg("max_colors_by") = d.max_colors_by,
        py::arg("keep_terms_apart") = d.keep_terms_apart,
        py::arg("term_similarity") = d.term_similarity, py::arg("background") = d.background,
        py::arg("background_tolerance") = d.background_tolerance,
        py::arg("max_pixels") = d.max_pixels, py::arg("progress") = py::none(),
        R"doc(Extract a picture's colour palette (thesis ch. 11.3): mean-shift regions, then prototypes.

image: a depict.Image, an sRGB array (as Image.from_numpy takes) or a picture's path.
tolerance t: the colour-space bandwidth merging region modes (ΔE; larger, fewer prototypes).
sigma_d: spatial bandwidth and smallest region width (pixels); sigma_r: range bandwidth (ΔE).
metric: 'din99b' (default), 'lab', 'din99', 'din99c', 'din99d', 'din99o'. kernel: 'flat' or
'epanechnikov'. speedup: 'none' or 'trajectory'. max_colors: N colours; max_colors_by: 'fit'
(the N that stand best for the picture) or 'tolerance' (raise t until at most N remain).
keep_terms_apart: never merge modes of different basic colour terms (modes merge only when
their fuzzy term similarity S reaches term_similarity, 0.5). background: 'alpha' or
'#rrggbb' to ignore (within background_tolerance ΔE). max_pixels: larger pictures are
downscaled first. progress: callable(label, done, total); Ctrl-C stops the work.
The same options and messages as depict palette; returns a depict.Palette.)doc");
    m.def("recolor", &recolor, py::arg("image"), py::arg("palette") = py::none(), py::kw_only(),
          py::arg("edits") = py::none(), py::arg("to") = py::none(), py::arg("like") = py::none(),
          py::arg("association") = "soft", py::arg("match") = "share", py::arg("softness") = 1.0,
          py::arg("max_gain") = 4.0, py::arg("min_variance") = 1.0,
          py::arg("tolerance") = d.tolerance, py::arg("sigma_d") = d.sigma_d,
          py::arg("sigma_r") = d.sigma_r, py::arg("metric") = d.metric,
          py::arg("kernel") = d.kernel, py::arg("speedup") = d.speedup,
          py::arg("merge_fraction") = d.merge_fraction, py::arg("max_colors") = d.max_colors,
          py::arg("max_colors_by") = d.max_colors_by,
          py::arg("keep_terms_apart") = d.keep_terms_apart,
          py::arg("term_similarity") = d.term_similarity, py::arg("background") = d.background,
          py::arg("background_tolerance") = d.background_tolerance,
          py::arg("max_pixels") = d.max_pixels, py::arg("progress") = py::none(),
          R"doc(Recolour a picture through its palette (thesis ch. 11.5); returns a depict.Image.

palette: the picture's palette (extracted with the palette keywords when None). Give exactly
one of edits= (['K:NAME=VALUE', …], K a prototype number from 1 or a basic colour term, as
depict recolor --edit: K:hex=#rrggbb, K:lightness=+10, K:chroma=1.2, K:hue=+30, K:scale=1.5,
K:shift=dL,da,db), to= (a Palette with one target
per source prototype) or like= (a reference picture whose palette is transported, matched by
'share' or 'nearest'). association: 'soft' or 'hard'. The pixels depict recolor writes.)doc");
}

}  // namespace depict::python
