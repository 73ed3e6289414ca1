#pragma once
//! \file Invariant checks (pbrt's check.h). A failed check is a bug in depict: it throws
//! InternalError naming the source location, which the CLI reports with exit code 1.

#include <string>

#include "depict/core/error.h"

namespace depict::detail {
[[noreturn]] void check_failed(const char* expr, const char* file, int line,
                               const std::string& msg);
}  // namespace depict::detail

#define DEPICT_CHECK(cond)                                                          \
    do {                                                                            \
        if (!(cond)) ::depict::detail::check_failed(#cond, __FILE__, __LINE__, {}); \
    } while (0)

#define DEPICT_CHECK_MSG(cond, msg)                                                    \
    do {                                                                               \
        if (!(cond)) ::depict::detail::check_failed(#cond, __FILE__, __LINE__, (msg)); \
    } while (0)
