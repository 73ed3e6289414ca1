#pragma once
//! \file A progress bar on stderr for long work, shown only when stderr is a terminal and the
//! log level is not quiet. Thread-safe: parallel loops may call advance().

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <mutex>
#include <string>

namespace depict {

//! \brief Told of a bar's progress (label, done, total) at its start, at its steps and at its
//! end, serially (never two calls at once for one bar: a step that finds the observer busy on
//! another thread is skipped, the end never is). It should be quick (throttle what it does). It
//! may throw depict::Cancelled to stop the work: the call that advanced the bar throws it, and
//! every later advance() of the bar too.
using ProgressObserver =
    std::function<void(const std::string& label, std::size_t done, std::size_t total)>;

class Progress {
  public:
    //! \brief Start a bar labelled `label` for `total` units of work.
    Progress(std::string label, std::size_t total);
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    //! \brief Count n more units done. advance(0) moves nothing but gives the observer its
    //! chance to stop long work between steps.
    void advance(std::size_t n = 1);
    //! \brief Complete the bar and move to a new line (called by the destructor too).
    void finish();
    bool enabled() const { return enabled_; }
    //! \brief The units of work advanced so far.
    std::size_t done() const { return done_.load(); }

    //! \brief Force the bar on or off regardless of the terminal (tests, `--progress`).
    static void set_forced(int mode);  // -1 auto, 0 off, 1 on

    //! \brief While a Scope lives, the bars its thread creates report to `observer` (the
    //! Python package's progress callback and Ctrl-C); scopes nest, the innermost wins.
    class Scope {
      public:
        explicit Scope(ProgressObserver observer);
        ~Scope();
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;

      private:
        ProgressObserver previous_;
    };

  private:
    void draw(std::size_t done);
    void notify(std::size_t done, bool last);
    std::string label_;
    std::atomic<bool> cancelled_{false};
    std::mutex observer_mutex_;
    std::size_t total_;
    ProgressObserver observer_;
    std::atomic<std::size_t> done_{0};
    bool enabled_ = false;
    bool finished_ = false;
    std::mutex mutex_;
    std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace depict
