#include "depict/core/progress.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <utility>
#include <vector>

#include "depict/core/error.h"
#include "depict/core/log.h"
#include "depict/core/parallel.h"

namespace depict {
namespace {

TEST(Progress, DrawsABarWhenEnabled) {
    Progress::set_forced(1);
    testing::internal::CaptureStderr();
    {
        Progress p("frames", 4);
        for (int i = 0; i < 4; ++i) p.advance();
    }
    std::string err = testing::internal::GetCapturedStderr();
    Progress::set_forced(-1);
    EXPECT_NE(err.find("frames"), std::string::npos);
    EXPECT_NE(err.find("100%"), std::string::npos);
    EXPECT_NE(err.find("4/4"), std::string::npos);
}

TEST(Progress, SilentWhenStderrIsNotATerminalOrQuiet) {
    testing::internal::CaptureStderr();
    {
        Progress::set_forced(0);
        Progress p("off", 10);
        p.advance(10);
    }
    {
        Progress::set_forced(1);
        log::set_level(log::Level::Quiet);
        Progress p("quiet", 10);
        p.advance(10);
        log::set_level(log::Level::Normal);
    }
    Progress::set_forced(-1);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(Progress, CountsFromParallelLoops) {
    Progress::set_forced(0);
    Progress p("parallel", 10000);
    parallel_for(0, 10000, [&](std::size_t i) { p.advance(i % 2 + 1); });
    // Every call counted, none lost to a race: 5000 ones and 5000 twos.
    EXPECT_EQ(p.done(), 15000u);
    p.finish();
    Progress::set_forced(-1);
}

TEST(Progress, ObserverSeesTheStartAndTheEndInOrder) {
    std::vector<std::pair<std::size_t, std::size_t>> seen;
    {
        Progress::Scope scope([&](const std::string& label, std::size_t done, std::size_t total) {
            EXPECT_EQ(label, "work");
            seen.emplace_back(done, total);
        });
        Progress p("work", 1000);
        parallel_for(0, 1000, [&](std::size_t) { p.advance(); });
    }
    ASSERT_GE(seen.size(), 2u);
    EXPECT_EQ(seen.front(), std::make_pair(std::size_t{0}, std::size_t{1000}));
    EXPECT_EQ(seen.back(), std::make_pair(std::size_t{1000}, std::size_t{1000}));
    // One call at a time: each sees at least the count of the one before it (a step whose
    // thread found the observer busy is skipped, never reordered).
    EXPECT_LE(seen.size(), 1002u);
    for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_LE(seen[i - 1].first, seen[i].first);
}

TEST(Progress, ObserverBelongsToItsScopeAndThread) {
    int calls = 0;
    {
        Progress::Scope scope([&](const std::string&, std::size_t, std::size_t) { ++calls; });
        Progress inside("inside", 1);
        inside.advance();
    }
    const int after_scope = calls;
    EXPECT_GE(after_scope, 2);
    Progress outside("outside", 1);  // made after the scope ended: no observer
    outside.advance();
    outside.finish();
    EXPECT_EQ(calls, after_scope);
}

TEST(Progress, CancelledFromTheObserverStopsAParallelLoop) {
    std::atomic<std::size_t> work{0};
    Progress::Scope scope([&](const std::string&, std::size_t done, std::size_t) {
        if (done > 0) throw Cancelled();
    });
    // 100 000 steps of 20 µs: 2 s of work, refused at the first step.
    Progress p("cancel", 100'000);
    EXPECT_THROW(parallel_for(0, 100'000,
                              [&](std::size_t) {
                                  work.fetch_add(1);
                                  std::this_thread::sleep_for(std::chrono::microseconds(20));
                                  p.advance();
                              }),
                 Cancelled);
    // Every advance after the first refusal throws too: the loop ends long before its end.
    EXPECT_LT(work.load(), 50'000u);
    EXPECT_THROW(p.advance(), Cancelled);
}

TEST(Log, QuietSuppressesInfoButNotErrorsOfTheCaller) {
    testing::internal::CaptureStderr();
    log::set_level(log::Level::Quiet);
    log::info("hidden {}", 1);
    log::warn("hidden too");
    log::set_level(log::Level::Normal);
    log::info("shown {}", 2);
    log::verbose("not at normal level");
    log::set_level(log::Level::Verbose);
    log::verbose("detail {}", 3);
    log::set_level(log::Level::Normal);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "shown 2\ndetail 3\n");
}

}  // namespace
}  // namespace depict
