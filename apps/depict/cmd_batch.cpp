// depict batch MANIFEST: a job over a collection (a sharded sequence, palettes, simplification,
// lines) on a Dask cluster. A thin door to the Python package's depict.dask (python3 -m
// depict.dask), which does the work: Dask is a Python engine, and the jobs are the package's.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

#include "cli.h"
#include "depict/core/error.h"
#include "depict/core/log.h"

namespace depict::cli {
namespace fs = std::filesystem;
namespace {

struct BatchOptions {
    std::string manifest, scheduler;
    int workers = 0;
    bool no_progress = false;
};

int run_batch(const BatchOptions& o) {
    if (!fs::is_regular_file(o.manifest)) throw InputError(o.manifest, 0, "no such file");
    if (o.workers < 0) throw InputError("--workers must be at least 1");
    // The interpreter and the package: $DEPICT_PYTHON, else the build's (whose package sits in
    // the build tree), else python3 with depict installed (pip install .).
    std::string python = "python3", path_prefix;
#if defined(DEPICT_PYTHON_EXECUTABLE) && defined(DEPICT_PYTHON_DIR)
    python = DEPICT_PYTHON_EXECUTABLE;
    if (fs::exists(fs::path(DEPICT_PYTHON_DIR) / "depict" / "dask.py")) {
        const char* old = std::getenv("PYTHONPATH");
        path_prefix = "PYTHONPATH=" +
                      shell_quote(std::string(DEPICT_PYTHON_DIR) +
                                  (old && *old ? std::string(":") + old : "")) +
                      " ";
    }
#endif
    if (const char* p = std::getenv("DEPICT_PYTHON"); p && *p) python = p;
    std::string cmd =
        path_prefix + shell_quote(python) + " -m depict.dask " + shell_quote(o.manifest);
    if (!o.scheduler.empty()) cmd += " --scheduler " + shell_quote(o.scheduler);
    if (o.workers > 0) cmd += " --workers " + std::to_string(o.workers);
    if (o.no_progress) cmd += " --no-progress";
    log::verbose("batch: {}", cmd);
    const int status = std::system(cmd.c_str());
    if (status == -1 || !WIFEXITED(status))
        throw Error("batch: " + python + " -m depict.dask did not finish");
    const int code = WEXITSTATUS(status);
    if (code == 127)
        throw Error("batch: cannot run " + python +
                    " (set DEPICT_PYTHON to an interpreter "
                    "with depict, dask and distributed)");
    return code;  // 0 every item done, 1 some failed (the index says which), 2 a bad manifest
}

}  // namespace

Verb add_batch(CLI::App& app, Common& common) {
    auto o = std::make_shared<BatchOptions>();
    CLI::App* sub = app.add_subcommand(
        "batch",
        "Run a job over a collection on a Dask cluster (docs/scale.md): a sharded sequence, "
        "palettes, simplification or lines, one output per item and a JSON-lines index");
    sub->add_option("manifest", o->manifest,
                    "Job file (.json): {\"job\": \"render\"|\"palettes\"|\"simplify\"|\"lines\", "
                    "…}")
        ->required();
    sub->add_option("--scheduler", o->scheduler,
                    "A running Dask scheduler (tcp://HOST:8786 or tls://…); default: a local "
                    "cluster of worker processes bound to 127.0.0.1");
    sub->add_option("--workers", o->workers,
                    "Worker processes of the local cluster (default: "
                    "the cores)");
    sub->add_flag("--no-progress", o->no_progress, "No progress bar");
    add_common(*sub, common);
    return {sub, [o]() { return run_batch(*o); }};
}

}  // namespace depict::cli
