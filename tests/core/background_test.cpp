// BackgroundJob (core/background.h): jobs run one at a time, in the order given, beside the
// caller; a job's error reaches the caller at the next run or at wait, and the job after it is
// not started; the destructor waits for the job in hand.
#include "depict/core/background.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace depict {
namespace {

TEST(BackgroundJob, RunsJobsOneAtATimeInOrderBesideTheCaller) {
    std::vector<int> order;  // written by the jobs only, one at a time
    std::atomic<int> running{0}, most{0};
    const std::thread::id caller = std::this_thread::get_id();
    std::atomic<bool> elsewhere{true};
    {
        BackgroundJob job;
        for (int i = 0; i < 20; ++i)
            job.run([&, i] {
                const int now = ++running;
                most = std::max(most.load(), now);
                if (std::this_thread::get_id() == caller) elsewhere = false;
                std::this_thread::sleep_for(std::chrono::microseconds(200));
                order.push_back(i);
                --running;
            });
        job.wait();
        ASSERT_EQ(order.size(), 20u);
    }
    for (int i = 0; i < 20; ++i) EXPECT_EQ(order[static_cast<std::size_t>(i)], i);
    EXPECT_EQ(most.load(), 1) << "two jobs ran at once";
    EXPECT_TRUE(elsewhere.load()) << "a job ran on the caller's thread";
}

TEST(BackgroundJob, RunReturnsWhileTheJobWorks) {
    BackgroundJob job;
    std::atomic<bool> release{false}, finished{false};
    job.run([&] {
        while (!release) std::this_thread::sleep_for(std::chrono::microseconds(50));
        finished = true;
    });
    EXPECT_FALSE(finished.load());  // run returned before the job could end
    release = true;
    job.wait();
    EXPECT_TRUE(finished.load());
}

TEST(BackgroundJob, AnErrorReachesTheCallerAndStopsTheNextJob) {
    BackgroundJob job;
    bool second = false;
    job.run([] { throw std::runtime_error("disk full"); });
    try {
        job.run([&] { second = true; });
        FAIL() << "the first job's error was not thrown";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "disk full");
    }
    job.wait();  // nothing more to report: the error was given once
    EXPECT_FALSE(second);
    // The job goes on working after an error.
    bool third = false;
    job.run([&] { third = true; });
    job.wait();
    EXPECT_TRUE(third);
    job.run([] { throw std::runtime_error("late"); });
    EXPECT_THROW(job.wait(), std::runtime_error);
}

TEST(BackgroundJob, TheDestructorWaitsForTheJobInHand) {
    std::atomic<bool> done{false};
    {
        BackgroundJob job;
        job.run([&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            done = true;
        });
    }
    EXPECT_TRUE(done.load());
    BackgroundJob unused;  // no job: no thread to stop
}

}  // namespace
}  // namespace depict
