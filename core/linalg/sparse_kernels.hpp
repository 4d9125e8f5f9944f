// Sparse matrix-vector kernels for the condensed operator. Column-major storage makes y = Aᵀx a
// set of independent column dot products, so it is run in parallel (OpenMP) with each output
// written by one thread: the result does not depend on the thread count. y = A x for a
// column-major A is obtained as (Aᵀ)ᵀ x by storing Aᵀ.
#pragma once

#include "core/linalg/sparse_types.hpp"

namespace dropgrid {

/// y = beta * y + alpha * Aᵀ x   (x has A.rows() entries, y has A.cols()).
void multiply_transposed(const SparseMatrix& a, const double* x, double* y, double alpha = 1.0, double beta = 0.0);

}  // namespace dropgrid
