// BlasThreadScope: runs a block with a given number of BLAS threads and restores the previous
// count afterwards. CHOLMOD's supernodal factorization gains from threaded BLAS-3 kernels, but
// its triangular solves are sequences of small BLAS-2 calls, for which threads only add
// synchronisation and leave spinning workers that compete with dropgrid's OpenMP loops. Works
// with OpenBLAS (found at run time); a no-op with any other BLAS.
#pragma once

namespace dropgrid {

class BlasThreadScope {
 public:
  explicit BlasThreadScope(int threads);
  ~BlasThreadScope();
  BlasThreadScope(const BlasThreadScope&) = delete;
  BlasThreadScope& operator=(const BlasThreadScope&) = delete;

 private:
  int previous_ = 0;  // 0 = nothing to restore
};

}  // namespace dropgrid
