#pragma once
//! \file The studio's background work (a palette recomputed, a pattern synthesised, a drawing
//! simplified) runs in a oneTBB arena one thread smaller than the machine, so the window's
//! thread keeps a core and its frames stay short; the results do not depend on the thread count.

#include <tbb/task_arena.h>

#include <algorithm>
#include <thread>

namespace depict::studio {

template <class Work>
auto leave_a_core(Work&& work) {
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    tbb::task_arena arena(std::max(1, cores - 1));
    return arena.execute(std::forward<Work>(work));
}

}  // namespace depict::studio
