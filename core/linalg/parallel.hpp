// OpenMP helpers. Thread count comes from OMP_NUM_THREADS (OpenMP's own rule). Loops below
// kParallelThreshold items run serially: for small models a parallel region costs more than it
// saves. Every parallel loop in dropgrid gives results independent of the thread count.
#pragma once

#include <cstddef>

namespace dropgrid {

inline constexpr std::ptrdiff_t kParallelThreshold = 20000;

/// Number of threads an OpenMP parallel region would use (1 without OpenMP).
int max_threads();

}  // namespace dropgrid
