#include "depict/core/progress.h"

#include <unistd.h>

#include <cstdio>
#include <exception>

#include "depict/core/error.h"
#include "depict/core/log.h"

namespace depict {
namespace {
std::atomic<int> g_forced{-1};
thread_local ProgressObserver t_observer;
}  // namespace

Progress::Scope::Scope(ProgressObserver observer) : previous_(std::move(t_observer)) {
    t_observer = std::move(observer);
}

Progress::Scope::~Scope() { t_observer = std::move(previous_); }

void Progress::set_forced(int mode) { g_forced = mode; }

Progress::Progress(std::string label, std::size_t total)
    : label_(std::move(label)), total_(total == 0 ? 1 : total), observer_(t_observer) {
    int forced = g_forced.load();
    enabled_ = forced == 1 || (forced == -1 && isatty(STDERR_FILENO) != 0);
    enabled_ = enabled_ && log::level() != log::Level::Quiet;
    start_ = last_draw_ = std::chrono::steady_clock::now();
    if (enabled_) draw(0);
    notify(0, false);
}

Progress::~Progress() {
    if (std::uncaught_exceptions() > 0) cancelled_ = true;  // failed work is not "done"
    try {
        finish();
    } catch (...) {  // an observer's Cancelled while unwinding: the work stops anyway
    }
}

void Progress::notify(std::size_t done, bool last) {
    if (!observer_) return;
    if (cancelled_) throw Cancelled();
    std::unique_lock lock(observer_mutex_, std::defer_lock);
    if (last)
        lock.lock();
    else
        (void)lock.try_lock();
    if (!lock.owns_lock()) return;  // another thread is telling it: this step is not needed
    try {
        observer_(label_, done > total_ ? total_ : done, total_);
    } catch (const Cancelled&) {
        cancelled_ = true;
        throw;
    }
}

void Progress::advance(std::size_t n) {
    std::size_t done = done_.fetch_add(n) + n;
    notify(done, false);
    if (!enabled_ || n == 0) return;  // advance(0): a chance to stop, nothing to draw
    auto now = std::chrono::steady_clock::now();
    std::unique_lock lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock() || finished_) return;
    if (now - last_draw_ < std::chrono::milliseconds(100) && done < total_) return;
    last_draw_ = now;
    draw(done);
}

void Progress::finish() {
    {
        std::lock_guard lock(mutex_);
        if (finished_) return;
        finished_ = true;
        if (enabled_) {
            draw(total_);
            std::fputc('\n', stderr);
        }
    }
    if (!cancelled_) notify(total_, true);
}

void Progress::draw(std::size_t done) {
    if (done > total_) done = total_;
    constexpr int width = 30;
    int filled = static_cast<int>(width * done / total_);
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(width - filled), '.');
    std::fprintf(stderr, "\r%-24.24s [%s] %3d%% %zu/%zu %.1fs", label_.c_str(), bar.c_str(),
                 static_cast<int>(100 * done / total_), done, total_, secs);
    std::fflush(stderr);
}

}  // namespace depict
