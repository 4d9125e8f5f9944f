#include "core/linalg/sparse_kernels.hpp"

#include "core/linalg/parallel.hpp"

namespace dropgrid {

void multiply_transposed(const SparseMatrix& a, const double* x, double* y, double alpha, double beta) {
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* values = a.valuePtr();
  const std::ptrdiff_t cols = a.cols();
  auto column = [&](std::ptrdiff_t j) {
    double sum = 0;
    for (int p = outer[j]; p < outer[j + 1]; ++p) sum += values[p] * x[inner[p]];
    y[j] = (beta == 0 ? 0.0 : beta * y[j]) + alpha * sum;
  };
  // Small products run outside any OpenMP region: even a serialised region costs microseconds.
  if (a.nonZeros() <= 4 * parallel_threshold()) {
    for (std::ptrdiff_t j = 0; j < cols; ++j) column(j);
    return;
  }
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t j = 0; j < cols; ++j) column(j);
}

}  // namespace dropgrid
