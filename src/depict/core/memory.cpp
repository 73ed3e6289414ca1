#include "depict/core/memory.h"

#include <cstdlib>
#include <mutex>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace depict::detail {
namespace {
constexpr std::size_t kHuge = std::size_t{2} << 20;  // 2 MiB
constexpr std::size_t kLarge = std::size_t{4} << 20;
// The blocks kept for reuse: a few frames' pictures and passes at 1080p (33 MB each).
constexpr std::size_t kCacheBlocks = 8;
constexpr std::size_t kCacheBytes = std::size_t{256} << 20;

// Freed large blocks kept for the next allocation of the same rounded size (a picture of the
// same size, frame after frame): their pages stay mapped, so the kernel neither faults them in
// nor zeroes them again (glibc returns blocks over 32 MB to the kernel at once, and a 1080p
// float picture is 33 MB). The oldest is freed when the cache is full. Never destroyed: images
// freed by other static destructors at exit still find it (and what it holds stays reachable).
struct BlockCache {
    BlockCache() { blocks.reserve(kCacheBlocks + 1); }  // remembering a block never allocates
    std::mutex mutex;
    std::vector<std::pair<void*, std::size_t>> blocks;  // oldest first
    std::size_t bytes = 0;
};
BlockCache& cache() {
    static BlockCache* c = new BlockCache;
    return *c;
}
std::size_t rounded(std::size_t bytes) { return (bytes + kHuge - 1) / kHuge * kHuge; }
}  // namespace

void* allocate_large(std::size_t bytes) {
    if (bytes < kLarge) return ::operator new(bytes);
    const std::size_t size = rounded(bytes);
    {
        BlockCache& c = cache();
        std::lock_guard<std::mutex> lock(c.mutex);
        for (auto it = c.blocks.rbegin(); it != c.blocks.rend(); ++it)
            if (it->second == size) {
                void* p = it->first;
                c.bytes -= size;
                c.blocks.erase(std::next(it).base());
                return p;
            }
    }
    void* p = std::aligned_alloc(kHuge, size);
    if (p == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    ::madvise(p, size, MADV_HUGEPAGE);  // advice only: failure changes nothing
#endif
    return p;
}

void deallocate_large(void* p, std::size_t bytes) noexcept {
    if (bytes < kLarge) {
        ::operator delete(p);
        return;
    }
    const std::size_t size = rounded(bytes);
    if (size > kCacheBytes) {
        std::free(p);
        return;
    }
    // The blocks pushed out to make room, freed once the lock is released (munmap is slow).
    // Kept blocks are at most kCacheBlocks and the new one stays, so that many at most.
    void* freed[kCacheBlocks];
    std::size_t n_freed = 0;
    {
        BlockCache& c = cache();
        std::lock_guard<std::mutex> lock(c.mutex);
        c.blocks.emplace_back(p, size);  // within the reserved capacity
        c.bytes += size;
        while (c.blocks.size() > kCacheBlocks || c.bytes > kCacheBytes) {
            freed[n_freed++] = c.blocks.front().first;
            c.bytes -= c.blocks.front().second;
            c.blocks.erase(c.blocks.begin());
        }
    }
    for (std::size_t i = 0; i < n_freed; ++i) std::free(freed[i]);
}

std::size_t cached_large_bytes() {
    BlockCache& c = cache();
    std::lock_guard<std::mutex> lock(c.mutex);
    return c.bytes;
}

}  // namespace depict::detail
