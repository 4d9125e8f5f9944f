#include "core/ode/sundials/vector_kernels.hpp"

#include <nvector/nvector_serial.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/linalg/parallel.hpp"

namespace dropgrid {
namespace {

using Index = sunindextype;

inline double* data(N_Vector v) { return NV_DATA_S(v); }
inline Index length(N_Vector v) { return NV_LENGTH_S(v); }

// f(i) for every i < n; threads for long vectors.
template <typename F>
void for_each(Index n, F&& f) {
  if (n >= parallel_threshold()) {
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) f(i);
  } else {
    for (Index i = 0; i < n; ++i) f(i);
  }
}

// Combines term(i) over i < n with op (associative, with identity init): each block of
// kReductionBlock entries serially, then the blocks in order, so that the result is the same
// for any number of threads.
template <typename Term, typename Op>
double reduce(Index n, double init, Term&& term, Op&& op) {
  auto block = [&](Index b) {
    double s = init;
    const Index end = std::min<Index>(n, (b + 1) * kReductionBlock);
    for (Index i = b * kReductionBlock; i < end; ++i) s = op(s, term(i));
    return s;
  };
  const Index blocks = (n + kReductionBlock - 1) / kReductionBlock;
  if (blocks <= 1) return blocks == 1 ? block(0) : init;
  std::vector<double> partial(static_cast<std::size_t>(blocks));
  if (n >= parallel_threshold()) {
#pragma omp parallel for schedule(static)
    for (Index b = 0; b < blocks; ++b) partial[static_cast<std::size_t>(b)] = block(b);
  } else {
    for (Index b = 0; b < blocks; ++b) partial[static_cast<std::size_t>(b)] = block(b);
  }
  double s = init;
  for (double p : partial) s = op(s, p);
  return s;
}

double sum(Index n, auto&& term) {
  return reduce(n, 0.0, term, [](double a, double b) { return a + b; });
}

// --- element-wise operations ------------------------------------------------------------------
void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  for_each(length(x), [=](Index i) { zd[i] = a * xd[i] + b * yd[i]; });
}
void constant(double c, N_Vector z) {
  double* zd = data(z);
  for_each(length(z), [=](Index i) { zd[i] = c; });
}
void product(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  for_each(length(x), [=](Index i) { zd[i] = xd[i] * yd[i]; });
}
void divide(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  for_each(length(x), [=](Index i) { zd[i] = xd[i] / yd[i]; });
}
void scale(double c, N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for_each(length(x), [=](Index i) { zd[i] = c * xd[i]; });
}
void absolute(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for_each(length(x), [=](Index i) { zd[i] = std::abs(xd[i]); });
}
void inverse(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for_each(length(x), [=](Index i) { zd[i] = 1.0 / xd[i]; });
}
void add_constant(N_Vector x, double b, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for_each(length(x), [=](Index i) { zd[i] = xd[i] + b; });
}
void compare(double c, N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for_each(length(x), [=](Index i) { zd[i] = std::abs(xd[i]) >= c ? 1.0 : 0.0; });
}

// --- reductions ---------------------------------------------------------------------------------
double dot(N_Vector x, N_Vector y) {
  const double *xd = data(x), *yd = data(y);
  return sum(length(x), [=](Index i) { return xd[i] * yd[i]; });
}
double max_norm(N_Vector x) {
  const double* xd = data(x);
  return reduce(length(x), 0.0, [=](Index i) { return std::abs(xd[i]); }, [](double a, double b) { return std::max(a, b); });
}
double minimum(N_Vector x) {
  const double* xd = data(x);
  return reduce(length(x), std::numeric_limits<double>::max(), [=](Index i) { return xd[i]; },
                [](double a, double b) { return std::min(a, b); });
}
double l1_norm(N_Vector x) {
  const double* xd = data(x);
  return sum(length(x), [=](Index i) { return std::abs(xd[i]); });
}
double weighted_square_sum(N_Vector x, N_Vector w) {
  const double *xd = data(x), *wd = data(w);
  return sum(length(x), [=](Index i) {
    const double s = xd[i] * wd[i];
    return s * s;
  });
}
double weighted_square_sum_masked(N_Vector x, N_Vector w, N_Vector id) {
  const double *xd = data(x), *wd = data(w), *md = data(id);
  return sum(length(x), [=](Index i) {
    const double s = md[i] > 0 ? xd[i] * wd[i] : 0.0;
    return s * s;
  });
}
double wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w) / static_cast<double>(length(x)));
}
double wrms_norm_masked(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(weighted_square_sum_masked(x, w, id) / static_cast<double>(length(x)));
}
double wl2_norm(N_Vector x, N_Vector w) { return std::sqrt(weighted_square_sum(x, w)); }
// z = 1/x where x != 0; false if some x is 0 (as SUNDIALS's serial vector does).
booleantype inverse_test(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  const double zeros = sum(length(x), [=](Index i) {
    if (xd[i] == 0.0) return 1.0;
    zd[i] = 1.0 / xd[i];
    return 0.0;
  });
  return zeros == 0.0 ? SUNTRUE : SUNFALSE;
}

// --- fused operations --------------------------------------------------------------------------
// z = sum_j c_j X_j (z may be X_0): z = c_0 X_0, then one pass per further vector, each a
// vectorisable loop.
int linear_combination(int nvec, double* c, N_Vector* X, N_Vector z) {
  const Index n = length(z);
  double* zd = data(z);
  const double* x0 = data(X[0]);
  const double c0 = c[0];
  for_each(n, [=](Index i) { zd[i] = c0 * x0[i]; });
  for (int j = 1; j < nvec; ++j) {
    const double* xj = data(X[j]);
    const double cj = c[j];
    for_each(n, [=](Index i) { zd[i] += cj * xj[i]; });
  }
  return 0;
}
// Z_j = a_j x + Y_j.
int scale_add_multi(int nvec, double* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  const double* xd = data(x);
  for (int j = 0; j < nvec; ++j) {
    const double* yd = data(Y[j]);
    double* zd = data(Z[j]);
    const double aj = a[j];
    for_each(length(x), [=](Index i) { zd[i] = aj * xd[i] + yd[i]; });
  }
  return 0;
}
int dot_multi(int nvec, N_Vector x, N_Vector* Y, double* d) {
  for (int j = 0; j < nvec; ++j) d[j] = dot(x, Y[j]);
  return 0;
}

}  // namespace

void install_vector_kernels(N_Vector v) {
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = linear_sum;
  o->nvconst = constant;
  o->nvprod = product;
  o->nvdiv = divide;
  o->nvscale = scale;
  o->nvabs = absolute;
  o->nvinv = inverse;
  o->nvaddconst = add_constant;
  o->nvcompare = compare;
  o->nvdotprod = dot;
  o->nvdotprodlocal = dot;
  o->nvmaxnorm = max_norm;
  o->nvmaxnormlocal = max_norm;
  o->nvmin = minimum;
  o->nvminlocal = minimum;
  o->nvl1norm = l1_norm;
  o->nvl1normlocal = l1_norm;
  o->nvwrmsnorm = wrms_norm;
  o->nvwrmsnormmask = wrms_norm_masked;
  o->nvwl2norm = wl2_norm;
  o->nvwsqrsumlocal = weighted_square_sum;
  o->nvwsqrsummasklocal = weighted_square_sum_masked;
  o->nvinvtest = inverse_test;
  o->nvinvtestlocal = inverse_test;
  o->nvlinearcombination = linear_combination;
  o->nvscaleaddmulti = scale_add_multi;
  o->nvdotprodmulti = dot_multi;
}

}  // namespace dropgrid
