#include "depict/core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

namespace depict {
namespace {

TEST(ParallelFor, VisitsEveryIndexOnce) {
    std::vector<std::atomic<int>> hits(100000);
    parallel_for(
        0, hits.size(), [&](std::size_t i) { hits[i]++; }, 64);
    for (const auto& h : hits) ASSERT_EQ(h.load(), 1);
}

TEST(ParallelFor, EmptyAndReversedRangesDoNothing) {
    int calls = 0;
    parallel_for(5, 5, [&](std::size_t) { ++calls; });
    parallel_for(7, 3, [&](std::size_t) { ++calls; });
    EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace depict
