#pragma once
//! \file Parallel loops over index ranges (oneTBB). Each index must be independent of the
//! others, which keeps results deterministic whatever the scheduling.

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstddef>

namespace depict {

//! \brief Call fn(i) for every i in [begin, end), in parallel, in chunks of at least `grain`.
template <typename Fn>
void parallel_for(std::size_t begin, std::size_t end, Fn&& fn, std::size_t grain = 1) {
    if (end <= begin) return;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, grain),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t i = r.begin(); i != r.end(); ++i) fn(i);
                      });
}

}  // namespace depict
