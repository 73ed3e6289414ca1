// depict.color: conversions and colour differences over arrays of shape (..., 3), in parallel,
// each value through the same functions as `depict color`.
#include <array>
#include <cstring>

#include "bind.h"
#include "depict/color/difference.h"
#include "depict/color/spaces.h"
#include "depict/core/parallel.h"

namespace depict::python {
namespace {

using color::dvec3;

// Rows of three in a C-contiguous (..., 3) array. \throw InputError for another shape.
std::size_t rows_of(const py::array& a, const char* what) {
    if (a.ndim() < 1 || a.shape(a.ndim() - 1) != 3)
        throw InputError(std::string(what) + ": expected an array of shape (..., 3), got shape " +
                         shape_of(a));
    return static_cast<std::size_t>(a.size() / 3);
}

// The sRGB input scale: uint8 arrays are 0–255, uint16 0–65535, floats 0–1.
double srgb_scale(const py::array& a) {
    if (a.dtype().kind() == 'u' && a.itemsize() == 1) return 1.0 / 255.0;
    if (a.dtype().kind() == 'u' && a.itemsize() == 2) return 1.0 / 65535.0;
    return 1.0;
}

py::array_t<double> convert(const py::object& values, const std::string& from,
                            const std::string& to) {
    const color::Space f = color::parse_space(from), t = color::parse_space(to);
    py::array raw = py::array::ensure(values);
    const double scale = raw ? (f == color::Space::Srgb ? srgb_scale(raw) : 1.0) : 1.0;
    const bool lut = raw && f == color::Space::Srgb && raw.dtype().kind() == 'u' &&
                     raw.itemsize() == 1 && t != color::Space::Srgb;
    auto in = as_doubles(values, "convert");
    const std::size_t n = rows_of(in, "convert");
    check_finite(in.data(), 3 * n, "convert");
    std::vector<py::ssize_t> shape(in.shape(), in.shape() + in.ndim());
    py::array_t<double> out(shape);
    const double* src = in.data();
    double* dst = out.mutable_data();
    // 8-bit sRGB: the 256 codes decoded once (the same double arithmetic), then from linear.
    std::array<double, 256> table{};
    if (lut)
        for (std::size_t i = 0; i < 256; ++i)
            table[i] = color::srgb_to_linear(static_cast<double>(i) / 255.0);
    {
        py::gil_scoped_release release;
        constexpr std::size_t kChunk = 4096;
        parallel_for(0, (n + kChunk - 1) / kChunk, [&](std::size_t c) {
            const std::size_t end = std::min(n, (c + 1) * kChunk);
            for (std::size_t i = c * kChunk; i < end; ++i) {
                const double* p = src + 3 * i;
                dvec3 r;
                if (lut) {
                    const dvec3 lin(table[static_cast<std::size_t>(p[0])],
                                    table[static_cast<std::size_t>(p[1])],
                                    table[static_cast<std::size_t>(p[2])]);
                    r = color::convert(lin, color::Space::Linear, t);
                } else {
                    r = color::convert(dvec3(p[0], p[1], p[2]) * scale, f, t);
                }
                double* o = dst + 3 * i;
                o[0] = r.x, o[1] = r.y, o[2] = r.z;
            }
        });
    }
    return out;
}

py::array_t<double> delta_e(const py::object& a_obj, const py::object& b_obj,
                            const std::string& metric, double kL, double kC, double kH, double kE,
                            double kCH, const std::string& application) {
    const color::Metric mt = color::parse_metric(metric);
    for (double k : {kL, kC, kH, kE, kCH})
        if (!(k > 0.0))
            throw InputError("delta_e: parametric factors (kL kC kH kE kCH) must be > 0");
    color::DeltaParams prm;
    prm.kL = kL, prm.kC = kC, prm.kH = kH, prm.kE = kE, prm.kCH = kCH;
    if (application == "graphic-arts")
        prm.application = color::Cie94Application::GraphicArts;
    else if (application == "textiles")
        prm.application = color::Cie94Application::Textiles;
    else
        throw InputError("delta_e: application must be graphic-arts or textiles, got '" +
                         application + "'");
    // Broadcast like numpy over the leading axes (numpy's own rules, then one C++ loop).
    py::module_ np = py::module_::import("numpy");
    auto a0 = as_doubles(a_obj, "delta_e (first colours)");
    auto b0 = as_doubles(b_obj, "delta_e (second colours)");
    rows_of(a0, "delta_e (first colours)");
    rows_of(b0, "delta_e (second colours)");
    py::array a = a0, b = b0;
    if (a0.ndim() != b0.ndim() || !std::equal(a0.shape(), a0.shape() + a0.ndim(), b0.shape())) {
        py::tuple both;
        try {
            both = np.attr("broadcast_arrays")(a0, b0);
        } catch (py::error_already_set&) {
            throw InputError("delta_e: shapes " + shape_of(a0) + " and " + shape_of(b0) +
                             " do not broadcast");
        }
        a = np.attr("ascontiguousarray")(both[0]);
        b = np.attr("ascontiguousarray")(both[1]);
    }
    auto ad = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
    auto bd = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(b);
    const std::size_t n = static_cast<std::size_t>(ad.size() / 3);
    check_finite(ad.data(), 3 * n, "delta_e (first colours)");
    check_finite(bd.data(), 3 * n, "delta_e (second colours)");
    std::vector<py::ssize_t> shape(ad.shape(), ad.shape() + ad.ndim() - 1);
    py::array_t<double> out(shape);
    const double *pa = ad.data(), *pb = bd.data();
    double* o = out.mutable_data();
    {
        py::gil_scoped_release release;
        constexpr std::size_t kChunk = 4096;
        parallel_for(0, (n + kChunk - 1) / kChunk, [&](std::size_t c) {
            const std::size_t end = std::min(n, (c + 1) * kChunk);
            for (std::size_t i = c * kChunk; i < end; ++i)
                o[i] = color::delta_e(mt, dvec3(pa[3 * i], pa[3 * i + 1], pa[3 * i + 2]),
                                      dvec3(pb[3 * i], pb[3 * i + 1], pb[3 * i + 2]), prm);
        });
    }
    return out;
}

}  // namespace

void bind_color(py::module_& root) {
    py::module_ m = root.def_submodule(
        "color",
        "Colour spaces and perceptual colour differences over numpy arrays (thesis ch. 12).");
    m.def("convert", &convert, py::arg("values"), py::arg("source"), py::arg("target"),
          R"doc(Convert colours between spaces, over an array of shape (..., 3).

Spaces: 'srgb', 'linear' (linear-light sRGB), 'xyz', 'lab', 'lch', 'din99', 'din99b', 'din99c',
'din99d', 'din99o' (D65 white). sRGB input is 0..1 for floats, 0..255 for uint8 and 0..65535
for uint16; sRGB output is float 0..1. Returns a new float64 array of the same shape.
Raises depict.InputError for another shape, a non-numeric dtype, NaN or an unknown space.

>>> depict.color.convert([1.0, 0.0, 0.0], "srgb", "lab")   # about [53.24, 80.09, 67.20]
)doc");
    m.def("delta_e", &delta_e, py::arg("a"), py::arg("b"), py::arg("metric") = "ciede2000",
          py::kw_only(), py::arg("kL") = 1.0, py::arg("kC") = 1.0, py::arg("kH") = 1.0,
          py::arg("kE") = 1.0, py::arg("kCH") = 1.0, py::arg("application") = "graphic-arts",
          R"doc(Colour difference between CIELAB colours a and b, arrays of shape (..., 3).

The leading axes broadcast like numpy's; the result has the broadcast shape without the last
axis. Metrics: 'cie76', 'cie94', 'ciede2000' (default; kL, kC, kH), 'din99', 'din99b',
'din99c', 'din99d', 'din99o' (kE, kCH). application: CIE94's 'graphic-arts' or 'textiles'.

>>> depict.color.delta_e([50, 2.6772, -79.7751], [50, 0, -82.7485])   # 2.0425 (Sharma 1)
)doc");
    m.def(
        "space_names",
        []() {
            std::vector<std::string> out;
            for (auto s :
                 {color::Space::Srgb, color::Space::Linear, color::Space::Xyz, color::Space::Lab,
                  color::Space::Lch, color::Space::Din99, color::Space::Din99b,
                  color::Space::Din99c, color::Space::Din99d, color::Space::Din99o})
                out.push_back(color::space_name(s));
            return out;
        },
        "The names convert() accepts.");
}

}  // namespace depict::python
