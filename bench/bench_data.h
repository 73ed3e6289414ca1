#pragma once
// Where the benchmarks find real inputs: the test-data cache of scripts/test-data.sh.
#include <cstdlib>
#include <filesystem>
#include <string>

namespace depict::bench {

inline std::filesystem::path data_file(const std::string& relative) {
    const char* env = std::getenv("DEPICT_TEST_DATA");
    const char* home = std::getenv("HOME");
    std::filesystem::path root =
        env && *env ? std::filesystem::path(env)
                    : std::filesystem::path(home ? home : "/") / ".cache/depict/test-data";
    std::filesystem::path p = root / relative;
    return std::filesystem::exists(p) ? p : std::filesystem::path();
}

}  // namespace depict::bench
