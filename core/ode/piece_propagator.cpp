#include "core/ode/piece_propagator.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace dropgrid {

namespace {
// Off-diagonal terms of Phi' C Phi within this fraction of its largest term are round-off.
constexpr double kUncoupled = 1e-11;
// The eigenvectors of a coupled piece are rejected beyond this condition number.
constexpr double kMaxCondition = 1e10;
}  // namespace

PiecePropagator::PiecePropagator(const Vector& m, const Eigen::MatrixXd& c, const Eigen::MatrixXd& k) : m_(m) {
  const int n = static_cast<int>(m.size());
  if (c.rows() != n || c.cols() != n || k.rows() != n || k.cols() != n)
    throw UsageError("PiecePropagator: M, C and K differ in size");
  const Vector d = m.cwiseSqrt().cwiseInverse();
  Eigen::MatrixXd kt = d.asDiagonal() * k * d.asDiagonal();
  kt = 0.5 * (kt + kt.transpose()).eval();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(kt);
  if (eig.info() != Eigen::Success) throw SolverError("exact: the eigen-decomposition of a piece did not converge");
  phi_ = d.asDiagonal() * eig.eigenvectors();
  Vector kj = eig.eigenvalues();
  const double kmax = kj.cwiseAbs().maxCoeff();
  for (int j = 0; j < n; ++j)
    if (std::abs(kj(j)) <= kRigid * kmax) kj(j) = 0;
  omega_max_ = std::sqrt(std::max(0.0, kj.maxCoeff()));

  cm_ = phi_.transpose() * c * phi_;
  const Eigen::MatrixXd& cm = cm_;
  const double cmax = cm.cwiseAbs().maxCoeff();
  auto coupling = [&](int i, int j) { return i != j && std::abs(cm(i, j)) > kUncoupled * cmax; };
  bool classical = true;
  for (int j = 0; j < n && classical; ++j)
    for (int i = 0; i < n; ++i)
      if (coupling(i, j)) {
        classical = false;
        break;
      }
  modes_.reserve(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) modes_.emplace_back(kj(j), cmax > 0 ? cm(j, j) : 0.0);
  if (classical) return;

  for (int j = 0; j < n; ++j)
    if (kj(j) != 0) coupled_.push_back(j);
  for (int j = 0; j < n; ++j) {
    if (kj(j) != 0) continue;
    for (int i = 0; i < n; ++i)
      if (coupling(i, j))
        throw SolverError("exact: the damping couples a rigid-body mode of a piece to its other modes (a dashpot between "
                          "nodes that no stiffness joins?); use bdf or erk");
  }
  const int nf = static_cast<int>(coupled_.size());
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(2 * nf, 2 * nf);
  for (int a = 0; a < nf; ++a) {
    b(a, nf + a) = 1;
    b(nf + a, a) = -kj(coupled_[static_cast<std::size_t>(a)]);
    for (int e = 0; e < nf; ++e) b(nf + a, nf + e) = -cm(coupled_[static_cast<std::size_t>(a)], coupled_[static_cast<std::size_t>(e)]);
  }
  Eigen::EigenSolver<Eigen::MatrixXd> es(b);
  if (es.info() != Eigen::Success) throw SolverError("exact: the eigen-decomposition of a damped piece did not converge");
  v_ = es.eigenvectors();
  lambda_ = es.eigenvalues();
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu(v_);
  v_inv_ = lu.inverse();
  const double cond = v_.cwiseAbs().colwise().sum().maxCoeff() * v_inv_.cwiseAbs().colwise().sum().maxCoeff();
  if (!(cond < kMaxCondition))
    throw SolverError("exact: a damped piece is too close to critical damping in coupled modes to be decomposed (condition " +
                      std::to_string(cond) + "); use bdf or erk");
  omega_max_ = std::max(omega_max_, lambda_.cwiseAbs().maxCoeff());
}

double PiecePropagator::energy(const Vector& eta, const Vector& deta, const Vector& p) const {
  double h = 0;
  for (std::size_t j = 0; j < modes_.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    h += modes_[j].energy(eta(i), deta(i), p(i));
  }
  return h;
}

PiecePropagator::Trajectory::Trajectory(const PiecePropagator& piece, const double* q0, const double* v0, const Vector& f)
    : piece_(&piece) {
  const int n = piece.size();
  const Eigen::Map<const Vector> q(q0, n), v(v0, n);
  eta0_ = piece.phi_.transpose() * piece.m_.cwiseProduct(q);
  deta0_ = piece.phi_.transpose() * piece.m_.cwiseProduct(v);
  p_ = piece.phi_.transpose() * f;
  const int nf = static_cast<int>(piece.coupled_.size());
  if (nf > 0) {
    Eigen::VectorXcd z(2 * nf);
    for (int a = 0; a < nf; ++a) {
      const int j = piece.coupled_[static_cast<std::size_t>(a)];
      z(a) = eta0_(j) - p_(j) / piece.modes_[static_cast<std::size_t>(j)].stiffness();
      z(nf + a) = deta0_(j);
    }
    a_ = piece.v_inv_ * z;
  }
  h0_ = piece.energy(eta0_, deta0_, p_);
  eta_.resize(n);
  deta_.resize(n);
}

void PiecePropagator::Trajectory::modal_at(double tau, Vector& eta, Vector& deta) const {
  const PiecePropagator& pc = *piece_;
  const int n = pc.size();
  const int nf = static_cast<int>(pc.coupled_.size());
  if (nf == 0) {
    for (int j = 0; j < n; ++j) pc.modes_[static_cast<std::size_t>(j)].response(tau, eta0_(j), deta0_(j), p_(j), eta(j), deta(j));
    return;
  }
  for (int j = 0; j < n; ++j)  // the rigid-body modes
    if (pc.modes_[static_cast<std::size_t>(j)].stiffness() == 0)
      pc.modes_[static_cast<std::size_t>(j)].response(tau, eta0_(j), deta0_(j), p_(j), eta(j), deta(j));
  const Eigen::VectorXcd e = (pc.lambda_ * tau).array().exp() * a_.array();
  const Eigen::VectorXd z = (pc.v_ * e).real();
  for (int a = 0; a < nf; ++a) {
    const int j = pc.coupled_[static_cast<std::size_t>(a)];
    eta(j) = p_(j) / pc.modes_[static_cast<std::size_t>(j)].stiffness() + z(a);
    deta(j) = z(nf + a);
  }
}

void PiecePropagator::Trajectory::motion(double tau, int i, double* out) const {
  modal_at(tau, eta_, deta_);
  const PiecePropagator& pc = *piece_;
  // From the modal equations: the second derivative p - (Phi' C Phi) eta' - k eta, the third
  // -(Phi' C Phi) eta'' - k eta'.
  const int n = pc.size();
  d2_.resize(n);
  d3_.resize(n);
  for (int j = 0; j < n; ++j) {
    const double k = pc.modes_[static_cast<std::size_t>(j)].stiffness();
    d2_(j) = p_(j) - k * eta_(j);
    d3_(j) = -k * deta_(j);
  }
  if (pc.classical()) {
    d2_ -= pc.cm_.diagonal().cwiseProduct(deta_);
    d3_ -= pc.cm_.diagonal().cwiseProduct(d2_);
  } else {
    d2_.noalias() -= pc.cm_ * deta_;
    d3_.noalias() -= pc.cm_ * d2_;
  }
  const auto row = pc.phi_.row(i);
  out[0] = row.dot(eta_);
  out[1] = row.dot(deta_);
  out[2] = row.dot(d2_);
  out[3] = row.dot(d3_);
}

void PiecePropagator::Trajectory::at(double tau, double* q, double* v, double* work) const {
  modal_at(tau, eta_, deta_);
  const int n = piece_->size();
  Eigen::Map<Vector>(q, n).noalias() = piece_->phi_ * eta_;
  Eigen::Map<Vector>(v, n).noalias() = piece_->phi_ * deta_;
  if (work) *work = h0_ - piece_->energy(eta_, deta_, p_);
}

}  // namespace dropgrid
