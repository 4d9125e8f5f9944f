// Memory bandwidth of this machine, STREAM's "triad" a[i] = b[i] + s c[i] over arrays far larger
// than the caches, with every OpenMP thread; the rate counts the 3 x 8 bytes each element moves
// (like STREAM, not counting the write-allocate read). Best of `repetitions`, as STREAM reports.
#pragma once

#include <cstddef>

namespace dropgrid::bench {

/// Bytes per second.
double triad_bandwidth(std::size_t elements = 40'000'000, int repetitions = 5);

}  // namespace dropgrid::bench
