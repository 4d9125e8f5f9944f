#include "core/structure/condensed_stiffness.hpp"

#include "core/linalg/sparse_kernels.hpp"

namespace dropgrid {

CondensedStiffness::CondensedStiffness(const SparseMatrix& lower, int n1, Ordering ordering)
    : blocks_(PartitionedMatrix::split(lower, n1)), k22_(ordering), t2_(Vector::Zero(blocks_.n2())) {
  if (n2() == 0) return;
  k22_.analyze(blocks_.k22_lower);
  const FactorResult r = k22_.factorize(blocks_.k22_lower);
  if (!r.ok()) throw SingularMasslessBlock(r.column, 0.0);
  const PivotReport pivots = k22_.pivot_report(blocks_.k22_lower);
  if (pivots.min_ratio < kSingularPivotRatio) throw SingularMasslessBlock(pivots.column, pivots.min_ratio);
}

void CondensedStiffness::apply(const double* x, double* y) {
  multiply_transposed(blocks_.k11, x, y);  // K11 is symmetric: K11ᵀ x = K11 x
  if (n2() == 0) return;
  multiply_transposed(blocks_.k12, x, t2_.data());  // t = K21 x
  k22_.solve(t2_.data(), t2_.data());                // t = K22⁻¹ K21 x
  multiply_transposed(blocks_.k21, t2_.data(), y, -1.0, 1.0);  // y -= K12 t
}

Vector CondensedStiffness::apply(const Vector& x) {
  Vector y(n1());
  apply(x.data(), y.data());
  return y;
}

Vector CondensedStiffness::condense(const Vector& f) {
  Vector fstar = f.head(n1());
  if (n2() == 0) return fstar;
  Vector t = k22_.solve(Vector(f.tail(n2())));
  multiply_transposed(blocks_.k21, t.data(), fstar.data(), -1.0, 1.0);
  return fstar;
}

Vector CondensedStiffness::recover(const Vector& q1, const Vector& f2) {
  Vector rhs(n2());
  if (n2() == 0) return rhs;
  multiply_transposed(blocks_.k12, q1.data(), rhs.data(), -1.0, 0.0);  // -K21 q1
  if (f2.size() == n2()) rhs += f2;
  k22_.solve(rhs.data(), rhs.data());
  return rhs;
}

Eigen::MatrixXd CondensedStiffness::recover(const Eigen::MatrixXd& q1) {
  Eigen::MatrixXd q2(n2(), q1.cols());
  if (n2() == 0) return q2;
  for (Eigen::Index c = 0; c < q1.cols(); ++c)
    multiply_transposed(blocks_.k12, q1.col(c).data(), q2.col(c).data(), -1.0, 0.0);
  k22_.solve(q2.data(), q2.data(), static_cast<int>(q2.cols()));
  return q2;
}

}  // namespace dropgrid
