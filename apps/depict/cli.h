#pragma once
//! \file Shared pieces of the `depict` command line: the verb registry, option helpers, the
//! error-to-exit-code mapping, and the --json report.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace depict::cli {

//! \brief Options every verb has.
struct Common {
    bool quiet = false, verbose = false, json = false;
    std::uint64_t seed = 1;
};

//! \brief A verb adds its sub-command to `app` and returns the function that runs it after
//! parsing (one file per verb: cmd_<verb>.cpp).
using Runner = std::function<int()>;
struct Verb {
    CLI::App* sub;
    Runner run;
};

Verb add_color(CLI::App& app, Common& common);
Verb add_render(CLI::App& app, Common& common);
Verb add_demo(CLI::App& app, Common& common);
Verb add_toon_texture(CLI::App& app, Common& common);
Verb add_draw(CLI::App& app, Common& common);
Verb add_lines(CLI::App& app, Common& common);
Verb add_simplify(CLI::App& app, Common& common);
Verb add_oversketch(CLI::App& app, Common& common);

//! \brief Run the command line `args` (without the program name). Returns the exit code:
//! 0 ok, 2 bad input or usage, 1 internal error. Prints errors as
//! `depict: error: FILE:LINE: reason`.
int run(const std::vector<std::string>& args);

//! \brief Parse "WxH" (each 1..16384). \throw InputError.
std::pair<int, int> parse_size(const std::string& s, const char* option = "--size");

//! \brief OUT.png for one frame, OUT_0000.png … for several.
std::string frame_path(const std::filesystem::path& out, int i, int n);

//! \brief Parse --view X,Y,Z (a direction toward the model). \throw InputError.
glm::vec3 parse_view(const std::string& s);

//! \brief Add --quiet, --verbose, --json, --seed to a sub-command.
void add_common(CLI::App& sub, Common& common, bool with_seed = false);

//! \brief Print the machine-readable report on stdout.
void print_json(const nlohmann::json& report);

//! \brief Quote a command-line argument for display (shell-safe).
std::string shell_quote(const std::string& s);
std::string command_line(const std::vector<std::string>& args);

}  // namespace depict::cli
