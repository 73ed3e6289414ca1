// depict._depict: the library's Python face (the package depict re-exports it, python/depict/).
#include <cmath>

#include <tbb/global_control.h>

#include <memory>
#include <string>

#include "bind.h"
#include "depict/core/log.h"
#include "depict/core/progress.h"

namespace depict::python {

py::object to_python(const nlohmann::json& j) {
    return py::module_::import("json").attr("loads")(j.dump());
}

nlohmann::json from_python(const py::handle& o, const std::string& what) {
    py::object dumps = py::module_::import("json").attr("dumps");
    std::string text;
    try {
        text = py::str(dumps(o, py::arg("allow_nan") = false));
    } catch (py::error_already_set& e) {
        throw InputError(what + ": not a JSON document (" + std::string(e.what()) + ")");
    }
    return nlohmann::json::parse(text);
}

std::string fspath(const py::handle& o) {
    return py::str(py::module_::import("os").attr("fspath")(o));
}

bool is_path(const py::handle& o) {
    return py::isinstance<py::str>(o) || py::hasattr(o, "__fspath__");
}

std::string shape_of(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
    return s + (a.ndim() == 1 ? ",)" : ")");
}

py::array_t<double, py::array::c_style> as_doubles(const py::handle& o, const char* what) {
    py::array a = py::array::ensure(o);
    if (!a) throw InputError(std::string(what) + ": expected an array of numbers");
    const char kind = a.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b')
        throw InputError(std::string(what) + ": expected an array of numbers, got dtype " +
                         std::string(py::str(a.dtype())));
    return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
}

namespace {
py::object* g_default_progress = nullptr;  // never destroyed (it outlives static destructors)
}

void set_default_progress(py::object factory) {
    if (!g_default_progress) g_default_progress = new py::object();
    *g_default_progress = std::move(factory);
}

py::object progress_callback(const py::object& progress) {
    if (progress.is_none()) {
        if (!g_default_progress || g_default_progress->is_none()) return py::none();
        return (*g_default_progress)();
    }
    if (py::isinstance<py::bool_>(progress)) {
        if (progress.cast<bool>())
            throw InputError("progress: expected a callable(label, done, total), None or False");
        return py::none();
    }
    if (!PyCallable_Check(progress.ptr()))
        throw InputError("progress: expected a callable(label, done, total), None or False");
    return progress;
}

void check_finite(const double* v, std::size_t n, const char* what) {
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(v[i]))
            throw InputError(std::string(what) + ": value " + std::to_string(i) +
                             " is not finite (NaN or infinity)");
}

}  // namespace depict::python

PYBIND11_MODULE(_depict, m) {
    namespace py = pybind11;
    using namespace depict::python;
    m.doc() =
        "depict: expressive rendering and style acquisition (the C++ library's bindings; use the "
        "package 'depict')";
    m.attr("__version__") = DEPICT_VERSION;
    // Errors: the CLI's messages, as Python exceptions. InputError is a ValueError (bad data or
    // arguments), IoError an OSError, the rest RuntimeError.
    // Never destroyed: they live as long as the interpreter, which outlives static destructors.
    static auto& error = *new py::exception<depict::Error>(m, "Error", PyExc_RuntimeError);
    static auto& input_error =
        *new py::exception<depict::InputError>(m, "InputError", PyExc_ValueError);
    static auto& io_error = *new py::exception<depict::IoError>(m, "IoError", PyExc_OSError);
    static auto& gl_error = *new py::exception<depict::GlError>(m, "GlError", error.ptr());
    error.attr("__doc__") = "Base of the errors depict raises on purpose (a RuntimeError).";
    input_error.attr("__doc__") =
        "Bad user data or arguments: a file that does not parse, a value out of range, an array "
        "of the wrong shape. A ValueError; the message is the depict CLI's (FILE:LINE: reason).";
    io_error.attr("__doc__") =
        "Reading or writing a file failed for a reason outside the data (permissions, disk). An "
        "OSError.";
    gl_error.attr("__doc__") =
        "OpenGL could not be initialised (no EGL device), or a shader or framebuffer failed.";
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const depict::InputError& e) {
            input_error(e.what());
        } catch (const depict::IoError& e) {
            io_error(e.what());
        } catch (const depict::GlError& e) {
            gl_error(e.what());
        } catch (const depict::Error& e) {
            error(e.what());
        }
    });
    // The library's warnings go to stderr as in the CLI. Progress goes to the callback (or
    // tqdm), never to the C++ bar on stderr.
    m.def(
        "set_log_level",
        [](const std::string& level) {
            using depict::log::Level;
            if (level == "quiet")
                depict::log::set_level(Level::Quiet);
            else if (level == "normal")
                depict::log::set_level(Level::Normal);
            else if (level == "verbose")
                depict::log::set_level(Level::Verbose);
            else
                throw depict::InputError("log level must be quiet, normal or verbose, got '" +
                                         level + "'");
        },
        py::arg("level"), "Set what depict prints on stderr: 'quiet', 'normal' or 'verbose'.");
    m.def(
        "set_threads",
        [](int n) {
            // One control for the process (tbb::global_control), as the CLI's --threads.
            static std::unique_ptr<tbb::global_control> control;
            if (n < 0 || n > 1024)
                throw depict::InputError("threads must be in [0, 1024], got " +
                                         std::to_string(n));
            control.reset();
            if (n > 0)
                control = std::make_unique<tbb::global_control>(
                    tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(n));
        },
        py::arg("n"),
        "Use at most n threads in depict's parallel work (0: every core, the default); a Dask "
        "worker sets its own thread count (depict.dask).");
    depict::Progress::set_forced(0);
    m.def("_set_default_progress", &set_default_progress, py::arg("factory"),
          "The factory progress=None calls for each long call (depict/__init__.py: a tqdm bar).");
    bind_color(m);
    bind_image(m);
    bind_scene(m);
    bind_drawing(m);
    bind_palette(m);
}
