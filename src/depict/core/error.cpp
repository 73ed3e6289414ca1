#include "depict/core/error.h"

#include <fmt/format.h>

namespace depict {

std::string InputError::format(const std::string& file, int line, const std::string& reason) {
    if (file.empty()) return reason;
    if (line > 0) return fmt::format("{}:{}: {}", file, line, reason);
    return fmt::format("{}: {}", file, reason);
}

}  // namespace depict
