// depict.Image ⇄ numpy: the library's image (float RGBA in linear light) as a zero-copy float32
// buffer, and conversions from and to the usual sRGB arrays (uint8, uint16, float).
#include <algorithm>
#include <cmath>

#include "bind.h"
#include "depict/color/spaces.h"
#include "depict/core/file.h"
#include "depict/core/parallel.h"
#include "depict/image/image.h"
#include "depict/image/io.h"

namespace depict::python {
namespace {

using image::Image;

// One channel value of `a` at flat index i, as a double in [0, 1] (integers scaled).
template <class T>
void fill_from(Image& img, const T* src, int channels, double scale, bool srgb) {
    const std::size_t w = static_cast<std::size_t>(img.width());
    parallel_for(0, static_cast<std::size_t>(img.height()), [&](std::size_t y) {
        for (std::size_t x = 0; x < w; ++x) {
            const T* p = src + (y * w + x) * static_cast<std::size_t>(channels);
            auto v = [&](int c) { return static_cast<double>(p[c]) * scale; };
            auto lin = [&](double c) {
                return static_cast<float>(srgb ? color::srgb_to_linear(c) : c);
            };
            glm::vec4 out(0, 0, 0, 1);
            if (channels <= 2) {
                const float g = lin(v(0));
                out = glm::vec4(g, g, g, channels == 2 ? static_cast<float>(v(1)) : 1.0f);
            } else {
                out = glm::vec4(lin(v(0)), lin(v(1)), lin(v(2)),
                                channels == 4 ? static_cast<float>(v(3)) : 1.0f);
            }
            img.at(static_cast<int>(x), static_cast<int>(y)) = out;
        }
    });
}

Image from_numpy(const py::array& arr_in, const std::string& space) {
    if (space != "srgb" && space != "linear")
        throw InputError("Image.from_numpy: space must be 'srgb' or 'linear', got '" + space + "'");
    const bool srgb = space == "srgb";
    py::array arr = arr_in;
    if (arr.ndim() != 2 && arr.ndim() != 3)
        throw InputError("Image.from_numpy: expected an array H×W or H×W×C, got shape " +
                         shape_of(arr));
    const int channels = arr.ndim() == 2 ? 1 : static_cast<int>(arr.shape(2));
    if (channels < 1 || channels > 4)
        throw InputError("Image.from_numpy: expected 1 to 4 channels, got shape " + shape_of(arr));
    const auto h = arr.shape(0), w = arr.shape(1);
    if (h < 1 || w < 1 || h > image::kMaxDimension || w > image::kMaxDimension ||
        static_cast<long long>(h) * w > image::kMaxPixels)
        throw InputError("Image.from_numpy: size " + std::to_string(w) + "×" + std::to_string(h) +
                         " is empty or larger than depict reads (" +
                         std::to_string(image::kMaxDimension) + " a side, " +
                         std::to_string(image::kMaxPixels) + " pixels)");
    Image img(static_cast<int>(w), static_cast<int>(h));
    img.set_source_channels(channels);
    const char kind = arr.dtype().kind();
    const auto size = arr.itemsize();
    if (kind == 'u' && size == 1) {
        auto a = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(arr);
        py::gil_scoped_release release;
        fill_from(img, a.data(), channels, 1.0 / 255.0, srgb);
    } else if (kind == 'u' && size == 2) {
        auto a = py::array_t<std::uint16_t, py::array::c_style | py::array::forcecast>::ensure(arr);
        img.set_source_bits(16);
        py::gil_scoped_release release;
        fill_from(img, a.data(), channels, 1.0 / 65535.0, srgb);
    } else if (kind == 'f' || kind == 'b') {
        auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(arr);
        check_finite(a.data(), static_cast<std::size_t>(a.size()), "Image.from_numpy");
        py::gil_scoped_release release;
        fill_from(img, a.data(), channels, 1.0, srgb);
    } else {
        throw InputError("Image.from_numpy: dtype " + std::string(py::str(arr.dtype())) +
                         " is not supported (uint8, uint16, float32, float64)");
    }
    return img;
}

py::array to_numpy(const Image& img, const std::string& dtype, const std::string& space) {
    if (space != "srgb" && space != "linear")
        throw InputError("Image.to_numpy: space must be 'srgb' or 'linear', got '" + space + "'");
    const bool srgb = space == "srgb";
    const auto h = static_cast<py::ssize_t>(img.height()),
               w = static_cast<py::ssize_t>(img.width());
    const std::size_t n = img.pixel_count();
    const glm::vec4* px = img.data();
    if (dtype == "uint8") {
        py::array_t<std::uint8_t> out({h, w, py::ssize_t{4}});
        std::uint8_t* o = out.mutable_data();
        py::gil_scoped_release release;
        // The PNG writer's rounding (image/io.h): these are the bytes a written file decodes to.
        parallel_for(
            0, n,
            [&](std::size_t i) {
                const glm::vec4& p = px[i];
                for (int c = 0; c < 3; ++c) {
                    const float v = p[c];
                    o[4 * i + static_cast<std::size_t>(c)] =
                        srgb ? image::linear_to_srgb8(v)
                             : static_cast<std::uint8_t>(std::lround(
                                   std::clamp(std::isnan(v) ? 0.0f : v, 0.0f, 1.0f) * 255.0f));
                }
                o[4 * i + 3] = static_cast<std::uint8_t>(
                    std::lround(std::clamp(std::isnan(p.a) ? 0.0f : p.a, 0.0f, 1.0f) * 255.0f));
            },
            4096);
        return out;
    }
    if (dtype == "float32") {
        py::array_t<float> out({h, w, py::ssize_t{4}});
        float* o = out.mutable_data();
        py::gil_scoped_release release;
        parallel_for(
            0, n,
            [&](std::size_t i) {
                for (int c = 0; c < 3; ++c)
                    o[4 * i + static_cast<std::size_t>(c)] =
                        srgb ? static_cast<float>(color::linear_to_srgb(px[i][c])) : px[i][c];
                o[4 * i + 3] = px[i].a;
            },
            4096);
        return out;
    }
    throw InputError("Image.to_numpy: dtype must be 'uint8' or 'float32', got '" + dtype + "'");
}

}  // namespace

void bind_image(py::module_& m) {
    py::class_<Image>(
        m, "Image", py::buffer_protocol(),
        R"doc(A picture: float RGBA in linear light, origin top-left, y down, straight alpha.

np.asarray(image) is a zero-copy float32 H×W×4 view of the linear pixels; to_numpy() gives
sRGB (or linear) uint8 / float32 arrays. Jupyter shows it as a PNG.)doc")
        .def(py::init([](int width, int height, std::array<float, 4> fill) {
                 if (width < 1 || height < 1 || width > image::kMaxDimension ||
                     height > image::kMaxDimension ||
                     static_cast<long long>(width) * height > image::kMaxPixels)
                     throw InputError("Image: size " + std::to_string(width) + "×" +
                                      std::to_string(height) + " is out of range");
                 return Image(width, height, glm::vec4(fill[0], fill[1], fill[2], fill[3]));
             }),
             py::arg("width"), py::arg("height"),
             py::arg("fill") = std::array<float, 4>{0, 0, 0, 1},
             "A width×height image filled with a linear RGBA colour.")
        .def_static(
            "from_numpy", &from_numpy, py::arg("array"), py::arg("space") = "srgb",
            R"doc(An image from an H×W (grey), H×W×2 (grey, alpha), H×W×3 (RGB) or H×W×4 (RGBA) array.

dtype uint8 (0..255), uint16 (0..65535) or float (0..1). space: 'srgb' (the values are sRGB
encoded, as in files and most arrays) or 'linear' (linear light). Alpha is never encoded.
Raises depict.InputError for another shape or dtype, or NaN.)doc")
        .def_static(
            "read",
            [](const std::string& path) {
                const InputsScope inputs;
                py::gil_scoped_release release;
                return image::read_image(path);
            },
            py::arg("path"),
            "Read a PNG or JPEG (8 or 16 bits, grey or colour, with alpha or not).")
        .def(
            "write",
            [](const Image& img, const std::string& path) {
                py::gil_scoped_release release;
                image::write_png(path, img);
            },
            py::arg("path"),
            "Write an 8-bit sRGB PNG, atomically (the bytes depict's verbs write for it).")
        .def(
            "to_png",
            [](const Image& img) {
                std::string bytes;
                {
                    py::gil_scoped_release release;
                    bytes = image::encode_png(img);
                }
                return py::bytes(bytes);
            },
            "The PNG file's bytes.")
        .def("_repr_png_", [](const Image& img) { return py::bytes(image::encode_png(img)); })
        .def(
            "to_numpy", &to_numpy, py::arg("dtype") = "uint8", py::arg("space") = "srgb",
            R"doc(An H×W×4 array: dtype 'uint8' (the PNG's values) or 'float32'; space 'srgb' or 'linear'.)doc")
        .def_property_readonly("width", &Image::width)
        .def_property_readonly("height", &Image::height)
        .def_property_readonly(
            "shape", [](const Image& i) { return py::make_tuple(i.height(), i.width(), 4); })
        .def_property_readonly("source_channels", &Image::source_channels,
                               "Channels of the file it was read from (4 otherwise).")
        .def_property_readonly("source_bits", &Image::source_bits,
                               "Bits per channel of the file it was read from (8 otherwise).")
        .def("__repr__",
             [](const Image& i) {
                 return "<depict.Image " + std::to_string(i.width()) + "×" +
                        std::to_string(i.height()) + " linear RGBA>";
             })
        .def_buffer([](Image& img) {
            return py::buffer_info(img.data(), sizeof(float),
                                   py::format_descriptor<float>::format(), 3,
                                   {static_cast<py::ssize_t>(img.height()),
                                    static_cast<py::ssize_t>(img.width()), py::ssize_t{4}},
                                   {static_cast<py::ssize_t>(sizeof(float) * 4 *
                                                             static_cast<std::size_t>(img.width())),
                                    static_cast<py::ssize_t>(sizeof(float) * 4),
                                    static_cast<py::ssize_t>(sizeof(float))});
        });
}

}  // namespace depict::python
