#pragma once
//! \file Storage for per-pixel arrays of large pictures. A vector of megabytes costs a page
//! fault per 4 KiB page on first touch, and on virtual machines those faults can cost more than
//! the work done on the data (a 2048² palette extraction spent a third of its time there).
//! LargeAllocator asks the kernel for transparent huge pages (madvise MADV_HUGEPAGE, 2 MiB
//! pages) for blocks of 4 MiB and more; smaller blocks come from operator new as usual. A few
//! freed large blocks (at most 8, 256 MiB in all) are kept for the next allocation of their
//! size, so a sequence's pictures, frame after frame, reuse pages already mapped instead of new
//! ones the kernel must zero. The memory and its contents are the same either way: only the
//! paging changes.

#include <cstddef>
#include <new>
#include <vector>

namespace depict {

namespace detail {
void* allocate_large(std::size_t bytes);
void deallocate_large(void* p, std::size_t bytes) noexcept;
//! The bytes of the freed large blocks kept for reuse.
std::size_t cached_large_bytes();
}  // namespace detail

template <class T>
struct LargeAllocator {
    using value_type = T;
    LargeAllocator() = default;
    template <class U>
    LargeAllocator(const LargeAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) {
        if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
        return static_cast<T*>(detail::allocate_large(n * sizeof(T)));
    }
    void deallocate(T* p, std::size_t n) noexcept { detail::deallocate_large(p, n * sizeof(T)); }
    template <class U>
    bool operator==(const LargeAllocator<U>&) const noexcept {
        return true;
    }
};

//! \brief A std::vector for per-pixel data.
template <class T>
using LargeVector = std::vector<T, LargeAllocator<T>>;

}  // namespace depict
