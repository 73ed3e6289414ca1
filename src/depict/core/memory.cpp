#include "depict/core/memory.h"

#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace depict::detail {
namespace {
constexpr std::size_t kHuge = std::size_t{2} << 20;  // 2 MiB
constexpr std::size_t kLarge = std::size_t{4} << 20;
}  // namespace

void* allocate_large(std::size_t bytes) {
    if (bytes < kLarge) return ::operator new(bytes);
    const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
    void* p = std::aligned_alloc(kHuge, rounded);
    if (p == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    ::madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure changes nothing
#endif
    return p;
}

void deallocate_large(void* p, std::size_t bytes) noexcept {
    if (bytes < kLarge)
        ::operator delete(p);
    else
        std::free(p);
}

}  // namespace depict::detail
