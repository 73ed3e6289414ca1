#include "depict/core/progress.h"

#include <gtest/gtest.h>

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
