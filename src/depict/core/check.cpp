#include "depict/core/check.h"

namespace depict::detail {

void check_failed(const char* expr, const char* file, int line, const std::string& msg) {
    std::string s = std::string(file) + ":" + std::to_string(line) + ": check failed: " + expr;
    if (!msg.empty()) s += " (" + msg + ")";
    throw InternalError(s);
}

}  // namespace depict::detail
