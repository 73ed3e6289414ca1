// Large per-pixel storage (core/memory.h): a freed large block is reused by the next vector of
// its size (the same pages, no new ones) and that vector is still all zeros; the blocks kept
// are bounded; small vectors do not go through the cache.
#include "depict/core/memory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace depict {
namespace {

constexpr std::size_t kMiB = std::size_t{1} << 20;

TEST(LargeVector, AFreedBlockIsReusedForTheNextOfItsSizeAndStillZeroed) {
    const std::size_t n = 9 * kMiB / sizeof(float);  // 9 MiB: above the large threshold
    const void* first = nullptr;
    {
        LargeVector<float> a(n, 7.0f);
        first = a.data();
    }
    EXPECT_GE(detail::cached_large_bytes(), 9 * kMiB);
    LargeVector<float> b(n);  // value-initialised, whatever the reused block held
    EXPECT_EQ(static_cast<const void*>(b.data()), first);
    EXPECT_TRUE(std::all_of(b.begin(), b.end(), [](float v) { return v == 0.0f; }));
    // A block of another size is not given for this one.
    LargeVector<float> c(n / 2 + kMiB);
    EXPECT_NE(static_cast<const void*>(c.data()), first);
}

TEST(LargeVector, TheBlocksKeptAreBounded) {
    {
        std::vector<LargeVector<std::uint8_t>> many;
        for (std::size_t k = 0; k < 40; ++k) many.emplace_back().reserve((6 + 2 * k) * kMiB);
    }  // 40 blocks of 6 to 84 MiB (reserved, never touched) freed at once: a few are kept
    EXPECT_LE(detail::cached_large_bytes(), 256 * kMiB);
    // One block larger than the whole cache is given back at once.
    const std::size_t before = detail::cached_large_bytes();
    {
        LargeVector<std::uint8_t> huge;
        huge.reserve(300 * kMiB);
    }
    EXPECT_EQ(detail::cached_large_bytes(), before);
}

TEST(LargeVector, SmallVectorsDoNotGoThroughTheCache) {
    const std::size_t before = detail::cached_large_bytes();
    { LargeVector<float> small(1000, 1.0f); }
    EXPECT_EQ(detail::cached_large_bytes(), before);
}

}  // namespace
}  // namespace depict
