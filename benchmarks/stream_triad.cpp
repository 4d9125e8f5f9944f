#include "benchmarks/stream_triad.hpp"

#include <algorithm>
#include <chrono>
#include <memory>

namespace dropgrid::bench {

double triad_bandwidth(std::size_t n, int repetitions) {
  std::unique_ptr<double[]> a(new double[n]), b(new double[n]), c(new double[n]);
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < count; ++i) {  // first touch by the threads that use the pages
    a[i] = 0.0;
    b[i] = 1.0;
    c[i] = 2.0;
  }
  double best = 1e300;
  const double s = 3.0;
  for (int r = 0; r < repetitions; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < count; ++i) a[i] = b[i] + s * c[i];
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  volatile double sink = a[n / 2];  // keep the loop
  (void)sink;
  return 3.0 * sizeof(double) * static_cast<double>(n) / best;
}

}  // namespace dropgrid::bench
