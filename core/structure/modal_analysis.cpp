#include "core/structure/modal_analysis.hpp"

#include <Spectra/SymEigsShiftSolver.h>
#include <Spectra/SymEigsSolver.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/linalg/sparse_cholesky.hpp"
#include "core/structure/dense_condensation.hpp"

namespace dropgrid {

double ModalResult::frequency_hz(int i) const { return std::sqrt(std::max(omega2(i), 0.0)) / (2 * std::numbers::pi); }

namespace {

double stiffness_scale(StructuralSystem& system) {
  const SparseMatrix& k11 = system.condensed().blocks().k11;
  const Vector& m = system.condensed_mass();
  double scale = 0;
  for (int i = 0; i < k11.cols(); ++i) scale = std::max(scale, k11.coeff(i, i) / m(i));
  return scale > 0 ? scale : 1.0;
}

// Shift-inverted, mass-scaled operator y = M^1/2 (K* - σM*)⁻¹ M^1/2 x for Spectra.
class ShiftInvertOperator {
 public:
  using Scalar = double;

  ShiftInvertOperator(const StructuralSystem& system, const Vector& sqrt_m)
      : k_lower_(system.stiffness_lower()), m_lower_(system.mass_lower()), sqrt_m_(sqrt_m),
        n1_(static_cast<int>(sqrt_m.size())), factor_(system.options().ordering), work_(Vector::Zero(k_lower_.rows())) {}

  Eigen::Index rows() const { return n1_; }
  Eigen::Index cols() const { return n1_; }

  void set_shift(double sigma) {
    SparseMatrix a = k_lower_ - sigma * m_lower_;
    a.makeCompressed();
    factor_.analyze(a);
    const FactorResult r = factor_.factorize(a);
    if (!r.ok()) throw SolverError("modes: K - sigma M is not positive definite for the Lanczos shift; give --shift");
  }

  void perform_op(const double* x, double* y) const {
    work_.setZero();
    for (int i = 0; i < n1_; ++i) work_(i) = sqrt_m_(i) * x[i];
    factor_.solve(work_.data(), work_.data());
    for (int i = 0; i < n1_; ++i) y[i] = sqrt_m_(i) * work_(i);
    ++applications_;
  }

  int applications() const { return applications_; }

 private:
  const SparseMatrix& k_lower_;
  const SparseMatrix& m_lower_;
  const Vector& sqrt_m_;
  int n1_;
  mutable SparseCholesky factor_;
  mutable Vector work_;
  mutable int applications_ = 0;
};

void finish(StructuralSystem& system, const Vector& lambda, const Eigen::MatrixXd& phi1, double scale, ModalResult& r) {
  const int m = static_cast<int>(lambda.size());
  r.omega2 = lambda;
  r.rigid_modes = 0;
  for (int i = 0; i < m; ++i)
    if (r.omega2(i) < kRigidTolerance * scale) {
      r.omega2(i) = 0;
      ++r.rigid_modes;
    }
  const int n1 = system.n_massed();
  r.shapes.resize(system.dofs().n_active(), m);
  r.shapes.topRows(n1) = phi1;
  if (system.n_massless() > 0) r.shapes.bottomRows(system.n_massless()) = system.condensed().recover(phi1);
}

}  // namespace

ModalResult compute_modes(StructuralSystem& system, const ModalOptions& options) {
  const int n1 = system.n_massed();
  if (options.count < 1) throw UsageError("modes: the number of modes must be at least 1");
  const int count = std::min(options.count, n1);
  const Vector& m = system.condensed_mass();
  const Vector sqrt_m = m.cwiseSqrt();
  const Vector inv_sqrt_m = sqrt_m.cwiseInverse();
  const double scale = stiffness_scale(system);

  ModalMethod method = options.method;
  if (method == ModalMethod::automatic) method = n1 <= options.dense_limit ? ModalMethod::dense : ModalMethod::lanczos;
  // Lanczos needs count < ncv <= n1; tiny problems go dense.
  if (method == ModalMethod::lanczos && count + 1 >= n1) method = ModalMethod::dense;

  ModalResult r;
  if (method == ModalMethod::dense) {
    r.method = "dense";
    const Eigen::MatrixXd kstar = dense_condensed_stiffness(system.condensed().blocks());
    const Eigen::MatrixXd c = inv_sqrt_m.asDiagonal() * kstar * inv_sqrt_m.asDiagonal();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(c);
    if (eig.info() != Eigen::Success) throw SolverError("modes: dense eigen-solver did not converge");
    const Eigen::MatrixXd phi = inv_sqrt_m.asDiagonal() * eig.eigenvectors().leftCols(count);
    finish(system, eig.eigenvalues().head(count), phi, scale, r);
    return r;
  }

  r.method = "lanczos";
  const double sigma = options.shift.value_or(-1e-10 * scale);
  if (!(sigma < 0)) throw UsageError("modes: the Lanczos shift must be negative");
  ShiftInvertOperator op(system, sqrt_m);
  const Eigen::Index ncv = std::min<Eigen::Index>(n1, std::max(2 * count + 1, 20));
  Spectra::SymEigsShiftSolver<ShiftInvertOperator> eigs(op, count, ncv, sigma);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestMagn, 1000, options.tolerance, Spectra::SortRule::SmallestAlge);
  if (eigs.info() != Spectra::CompInfo::Successful)
    throw SolverError("modes: Lanczos did not converge for " + std::to_string(count) + " modes");
  const Vector lambda = eigs.eigenvalues();
  const Eigen::MatrixXd phi = inv_sqrt_m.asDiagonal() * eigs.eigenvectors();
  r.operator_applications = op.applications();
  finish(system, lambda, phi, scale, r);
  return r;
}

namespace {

// C x = M*^-1/2 K* M*^-1/2 x for Spectra, K* applied by the condensation.
class CondensedOperator {
 public:
  using Scalar = double;
  CondensedOperator(CondensedStiffness& k, const Vector& inv_sqrt_m) : k_(&k), inv_sqrt_m_(inv_sqrt_m), work_(inv_sqrt_m.size()) {}
  Eigen::Index rows() const { return inv_sqrt_m_.size(); }
  Eigen::Index cols() const { return inv_sqrt_m_.size(); }
  void perform_op(const double* x, double* y) const {
    for (Eigen::Index i = 0; i < work_.size(); ++i) work_(i) = inv_sqrt_m_(i) * x[i];
    k_->apply(work_.data(), y);
    for (Eigen::Index i = 0; i < work_.size(); ++i) y[i] *= inv_sqrt_m_(i);
  }

 private:
  CondensedStiffness* k_;
  const Vector& inv_sqrt_m_;
  mutable Vector work_;
};

}  // namespace

double highest_omega2(StructuralSystem& system, double tolerance) {
  const Vector inv_sqrt_m = system.condensed_mass().cwiseSqrt().cwiseInverse();
  const auto n1 = static_cast<Eigen::Index>(inv_sqrt_m.size());
  if (n1 == 0) return 0;
  if (n1 <= 200) {
    const Eigen::MatrixXd kstar = dense_condensed_stiffness(system.condensed().blocks());
    const Eigen::MatrixXd c = inv_sqrt_m.asDiagonal() * kstar * inv_sqrt_m.asDiagonal();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(c, Eigen::EigenvaluesOnly);
    if (eig.info() != Eigen::Success) throw SolverError("the dense eigen-solver did not converge for the highest frequency");
    return std::max(0.0, eig.eigenvalues()(n1 - 1));
  }
  CondensedOperator op(system.condensed(), inv_sqrt_m);
  Spectra::SymEigsSolver<CondensedOperator> eigs(op, 1, std::min<Eigen::Index>(n1, 20));
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestAlge, 1000, tolerance);
  if (eigs.info() != Spectra::CompInfo::Successful) throw SolverError("Lanczos did not converge for the highest frequency");
  return std::max(0.0, eigs.eigenvalues()(0));
}

}  // namespace dropgrid
