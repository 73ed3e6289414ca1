#include "depict/core/log.h"

#include <atomic>
#include <cstdio>
#include <mutex>

namespace depict::log {
namespace {
std::atomic<Level> g_level{Level::Normal};
std::mutex g_mutex;
}  // namespace

void set_level(Level level) { g_level = level; }
Level level() { return g_level; }

void write(Level at_least, std::string_view prefix, std::string_view message) {
    if (g_level.load() < at_least) return;
    std::lock_guard lock(g_mutex);
    std::fprintf(stderr, "%.*s%.*s\n", static_cast<int>(prefix.size()), prefix.data(),
                 static_cast<int>(message.size()), message.data());
}

}  // namespace depict::log
