#pragma once
//! \file Logging to stderr with three verbosity levels (`--quiet`, default, `--verbose`).

#include <fmt/format.h>

#include <string_view>

namespace depict::log {

enum class Level { Quiet = 0, Normal = 1, Verbose = 2 };

void set_level(Level level);
Level level();

void write(Level at_least, std::string_view prefix, std::string_view message);

//! \brief A line for the user (suppressed by --quiet).
template <typename... Args>
void info(fmt::format_string<Args...> f, Args&&... args) {
    if (level() >= Level::Normal)
        write(Level::Normal, "", fmt::format(f, std::forward<Args>(args)...));
}
//! \brief Detail only shown with --verbose.
template <typename... Args>
void verbose(fmt::format_string<Args...> f, Args&&... args) {
    if (level() >= Level::Verbose)
        write(Level::Verbose, "", fmt::format(f, std::forward<Args>(args)...));
}
//! \brief Something the user should know even when it is not fatal (shown unless --quiet).
template <typename... Args>
void warn(fmt::format_string<Args...> f, Args&&... args) {
    if (level() >= Level::Normal)
        write(Level::Normal, "depict: warning: ", fmt::format(f, std::forward<Args>(args)...));
}

}  // namespace depict::log
