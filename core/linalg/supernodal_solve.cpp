#include "core/linalg/supernodal_solve.hpp"

#include <algorithm>
#include <cstddef>

namespace dropgrid {
namespace {

// Forward substitution L y = w and backward substitution Lᵀ z = y, supernode by supernode, for
// `nc` columns of w (leading dimension n). t is scratch of at least (largest off-diagonal row
// count) x nc.
template <int NC>
void sweep(const SupernodalView& f, double* w, int nc_runtime, double* t) {
  const int nc = NC > 0 ? NC : nc_runtime;
  const std::ptrdiff_t n = f.n;
  for (int sn = 0; sn < f.nsuper; ++sn) {  // L y = w
    const int k1 = f.super[sn], nscol = f.super[sn + 1] - k1;
    const int nsrow = f.pi[sn + 1] - f.pi[sn], m = nsrow - nscol;
    const int* rows = f.s + f.pi[sn] + nscol;
    const double* lx = f.x + f.px[sn];
    std::fill(t, t + static_cast<std::ptrdiff_t>(m) * nc, 0.0);
    for (int j = 0; j < nscol; ++j) {
      const double* col = lx + static_cast<std::ptrdiff_t>(j) * nsrow;
      const double inv = f.inv_diag[static_cast<std::size_t>(k1 + j)];
      for (int c = 0; c < nc; ++c) {
        double* xd = w + c * n + k1;
        const double v = xd[j] * inv;
        xd[j] = v;
        for (int i = j + 1; i < nscol; ++i) xd[i] -= col[i] * v;
        double* tc = t + static_cast<std::ptrdiff_t>(c) * m;
        const double* off = col + nscol;
        for (int r = 0; r < m; ++r) tc[r] += off[r] * v;
      }
    }
    for (int c = 0; c < nc; ++c) {
      double* wc = w + c * n;
      const double* tc = t + static_cast<std::ptrdiff_t>(c) * m;
      for (int r = 0; r < m; ++r) wc[rows[r]] -= tc[r];
    }
  }
  for (int sn = f.nsuper - 1; sn >= 0; --sn) {  // Lᵀ z = y
    const int k1 = f.super[sn], nscol = f.super[sn + 1] - k1;
    const int nsrow = f.pi[sn + 1] - f.pi[sn], m = nsrow - nscol;
    const int* rows = f.s + f.pi[sn] + nscol;
    const double* lx = f.x + f.px[sn];
    for (int c = 0; c < nc; ++c) {
      const double* wc = w + c * n;
      double* tc = t + static_cast<std::ptrdiff_t>(c) * m;
      for (int r = 0; r < m; ++r) tc[r] = wc[rows[r]];
    }
    for (int j = nscol - 1; j >= 0; --j) {
      const double* col = lx + static_cast<std::ptrdiff_t>(j) * nsrow;
      const double* off = col + nscol;
      for (int c = 0; c < nc; ++c) {
        double* xd = w + c * n + k1;
        const double* tc = t + static_cast<std::ptrdiff_t>(c) * m;
        // The dot product in four partial sums (a single sum is one dependent chain of
        // additions, which the compiler may not reorder).
        double v0 = xd[j], v1 = 0, v2 = 0, v3 = 0;
        int r = 0;
        for (; r + 4 <= m; r += 4) {
          v0 -= off[r] * tc[r];
          v1 -= off[r + 1] * tc[r + 1];
          v2 -= off[r + 2] * tc[r + 2];
          v3 -= off[r + 3] * tc[r + 3];
        }
        for (; r < m; ++r) v0 -= off[r] * tc[r];
        double v = (v0 + v1) + (v2 + v3);
        for (int i = j + 1; i < nscol; ++i) v -= col[i] * xd[i];
        xd[j] = v * f.inv_diag[static_cast<std::size_t>(k1 + j)];
      }
    }
  }
}

}  // namespace

SupernodalView supernodal_view(int n, int nsuper, const int* super, const int* pi, const int* px, const int* s,
                               const double* x, const int* perm) {
  SupernodalView v{n, nsuper, super, pi, px, s, x, perm, 0, std::vector<double>(static_cast<std::size_t>(n))};
  for (int sn = 0; sn < nsuper; ++sn) {
    const int k1 = super[sn], nscol = super[sn + 1] - k1, nsrow = pi[sn + 1] - pi[sn];
    v.max_offdiag = std::max(v.max_offdiag, nsrow - nscol);
    for (int j = 0; j < nscol; ++j) v.inv_diag[static_cast<std::size_t>(k1 + j)] = 1.0 / x[px[sn] + static_cast<std::ptrdiff_t>(j) * nsrow + j];
  }
  return v;
}

void supernodal_solve(const SupernodalView& f, double* x, int ncols, std::vector<double>& work) {
  const std::ptrdiff_t n = f.n;
  work.resize(static_cast<std::size_t>(n * ncols + static_cast<std::ptrdiff_t>(f.max_offdiag) * ncols));
  double* w = work.data();
  double* t = w + n * ncols;
  for (int c = 0; c < ncols; ++c)  // w = P b
    for (std::ptrdiff_t k = 0; k < n; ++k) w[c * n + k] = x[c * n + (f.perm ? f.perm[k] : k)];
  switch (ncols) {
    case 1: sweep<1>(f, w, 1, t); break;
    case 2: sweep<2>(f, w, 2, t); break;
    case 3: sweep<3>(f, w, 3, t); break;
    default: sweep<0>(f, w, ncols, t); break;
  }
  for (int c = 0; c < ncols; ++c)  // x = Pᵀ z
    for (std::ptrdiff_t k = 0; k < n; ++k) x[c * n + (f.perm ? f.perm[k] : k)] = w[c * n + k];
}

}  // namespace dropgrid
