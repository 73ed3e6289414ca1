#pragma once
//! \file A progress bar on stderr for long work, shown only when stderr is a terminal and the
//! log level is not quiet. Thread-safe: parallel loops may call advance().

#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace depict {

class Progress {
  public:
    //! \brief Start a bar labelled `label` for `total` units of work.
    Progress(std::string label, std::size_t total);
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    void advance(std::size_t n = 1);
    //! \brief Complete the bar and move to a new line (called by the destructor too).
    void finish();
    bool enabled() const { return enabled_; }
    //! \brief The units of work advanced so far.
    std::size_t done() const { return done_.load(); }

    //! \brief Force the bar on or off regardless of the terminal (tests, `--progress`).
    static void set_forced(int mode);  // -1 auto, 0 off, 1 on

  private:
    void draw(std::size_t done);
    std::string label_;
    std::size_t total_;
    std::atomic<std::size_t> done_{0};
    bool enabled_ = false;
    bool finished_ = false;
    std::mutex mutex_;
    std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace depict
