#pragma once
//! \file Shared pieces of the Python bindings (python/src/*.cpp): argument checks that raise
//! depict.InputError, JSON ⇄ Python, and long work run with the GIL released, its progress going
//! to a Python callback and Ctrl-C stopping it.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>

#include "depict/core/error.h"
#include "depict/core/progress.h"

namespace depict::python {
namespace py = pybind11;

void bind_color(py::module_& m);
void bind_image(py::module_& m);
void bind_scene(py::module_& m);
void bind_drawing(py::module_& m);
void bind_palette(py::module_& m);

//! \brief nlohmann::json → a Python object (dict, list, str, …) and back.
py::object to_python(const nlohmann::json& j);
nlohmann::json from_python(const py::handle& o, const std::string& what);

//! \brief A path argument (str or os.PathLike) as a string.
std::string fspath(const py::handle& o);
//! \brief Whether `o` is a path argument (str or os.PathLike).
bool is_path(const py::handle& o);

//! \brief The shape of `a` as "(2, 3)" for messages.
std::string shape_of(const py::array& a);

//! \brief What a long call's progress observer shares with the call (made and released with the
//! GIL held; copied without it).
struct ProgressState {
    py::object callback;                           //!< callable(label, done, total) or None
    std::unique_ptr<py::error_already_set> error;  //!< KeyboardInterrupt or the callback's error
    std::atomic<long long> last_check{0}, last_told{0};  //!< steady_clock nanoseconds
};

//! \brief The callback of a `progress=` argument: a callable as given; None, the default (a
//! tqdm bar per call when depict/__init__.py set a factory and tqdm is installed); False, none.
//! \throw InputError for anything else.
py::object progress_callback(const py::object& progress);
//! \brief Set the factory progress=None calls (None: no default bar).
void set_default_progress(py::object factory);

//! \brief Run `work` with the GIL released; the progress bars it creates report to `progress`
//! (a callable or None; depict/__init__.py passes a tqdm bar's updater when tqdm is there), and
//! Ctrl-C (or an exception in the callback) stops it at its next progress step and is raised.
template <class Work>
auto run_long(const py::object& progress, Work&& work) {
    auto state = std::make_shared<ProgressState>();
    state->callback = progress_callback(progress);
    const bool has_callback = !state->callback.is_none();
    const auto caller = std::this_thread::get_id();  // the Python thread that called
    // The default bar (made per call) is closed however the call ends.
    struct Close {
        const py::object& cb;
        bool own;
        ~Close() {
            if (own && !cb.is_none() && py::hasattr(cb, "close")) {
                try {
                    cb.attr("close")();
                } catch (py::error_already_set&) {  // a bar that fails to close: no matter
                }
            }
        }
    } close{state->callback, progress.is_none()};
    ProgressObserver observer = [state, has_callback, caller](const std::string& label,
                                                              std::size_t done, std::size_t total) {
        // Called at every step, from any thread (one at a time). The caller's thread looks for
        // Ctrl-C every 20 ms (Python handles signals on its main thread only); the callback is
        // told at the start, the end, and every 50 ms between. Nothing else takes the GIL, so
        // short calls stay cheap.
        using namespace std::chrono;
        const long long now =
            duration_cast<nanoseconds>(steady_clock::now().time_since_epoch()).count();
        const bool check =
            std::this_thread::get_id() == caller && now - state->last_check >= 20'000'000;
        const bool tell =
            has_callback && (done == 0 || done >= total || now - state->last_told >= 50'000'000);
        if (!check && !tell) return;
        py::gil_scoped_acquire gil;
        if (state->error) throw Cancelled();
        if (check) {
            state->last_check = now;
            if (PyErr_CheckSignals() != 0) {  // KeyboardInterrupt is now set
                state->error = std::make_unique<py::error_already_set>();
                throw Cancelled();
            }
        }
        if (tell) {
            state->last_told = now;
            try {
                state->callback(label, done, total);
            } catch (py::error_already_set& e) {
                state->error = std::make_unique<py::error_already_set>(std::move(e));
                throw Cancelled();
            }
        }
    };
    // After the work (or its Cancelled): the callback's error, or a Ctrl-C that came after the
    // last progress step, is raised now rather than at some later Python line.
    auto raise_pending = [&state] {
        if (state->error) throw py::error_already_set(std::move(*state->error));
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    };
    try {
        auto run = [&] {
            py::gil_scoped_release release;
            Progress::Scope scope(std::move(observer));
            return work();
        };
        if constexpr (std::is_void_v<decltype(work())>) {
            run();
            raise_pending();
        } else {
            auto result = run();
            raise_pending();
            return result;
        }
    } catch (const Cancelled&) {
        raise_pending();
        throw;
    }
}

//! \brief A C-contiguous float64 view of `o` (a copy only when its layout or type needs one).
//! \throw InputError naming `what` for a non-numeric array.
py::array_t<double, py::array::c_style> as_doubles(const py::handle& o, const char* what);

//! \brief \throw InputError unless every value is finite.
void check_finite(const double* v, std::size_t n, const char* what);

}  // namespace depict::python
