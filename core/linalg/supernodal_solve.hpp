// Triangular solves with a supernodal Cholesky factor L (L Lᵀ = P A Pᵀ) in CHOLMOD's layout,
// written for the condensed operator's repeated solves. CHOLMOD's own solve makes a few BLAS-2
// calls per supernode; on the many small supernodes of a grid's factor it reads L at a quarter
// of one core's memory bandwidth (measured: 8 of 32 GB/s on the 577 x 577 grid). Here each
// supernode is one pass over its columns, and several right-hand sides share that pass, so L is
// read once per solve direction whatever their number.
#pragma once

#include <vector>

namespace dropgrid {

/// CHOLMOD's supernodal factor arrays (cholmod_factor with is_super, LL').
struct SupernodalView {
  int n = 0;
  int nsuper = 0;
  const int* super = nullptr;    // first column of each supernode (nsuper + 1)
  const int* pi = nullptr;       // start of each supernode's row indices in s (nsuper + 1)
  const int* px = nullptr;       // start of each supernode's values in x (nsuper + 1)
  const int* s = nullptr;        // row indices
  const double* x = nullptr;     // values, each supernode column-major (its rows x its columns)
  const int* perm = nullptr;     // fill-reducing permutation (null: identity)
  int max_offdiag = 0;           // largest number of rows below a supernode's diagonal block
  std::vector<double> inv_diag;  // 1 / L's diagonal (each substitution multiplies by it)
};

/// The view of CHOLMOD's supernodal factor arrays (taken by SparseCholesky after each
/// factorization; the arguments are the cholmod_factor's fields).
SupernodalView supernodal_view(int n, int nsuper, const int* super, const int* pi, const int* px, const int* s,
                               const double* x, const int* perm);

/// x = A⁻¹ b in place for `ncols` columns of length n, column after column. `work` is scratch.
void supernodal_solve(const SupernodalView& f, double* x, int ncols, std::vector<double>& work);

}  // namespace dropgrid
