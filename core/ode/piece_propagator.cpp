#include "core/ode/piece_propagator.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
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

PiecePropagator::PiecePropagator(const Vector& m, const Eigen::MatrixXd& c, const Eigen::MatrixXd& k, double k_scale)
    : m_(m) {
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
  const double kmax = std::max(kj.cwiseAbs().maxCoeff(), k_scale);
  for (int j = 0; j < n; ++j)
    if (std::abs(kj(j)) <= kRigid * kmax) kj(j) = 0;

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
  // The fastest rate of any mode: |lambda| <= sqrt|k| + c (an oscillation, a growth, or the fast
  // decay of an overdamped mode).
  for (const DampedMode& mode : modes_) omega_max_ = std::max(omega_max_, std::sqrt(std::abs(mode.stiffness())) + std::abs(mode.damping()));
  if (classical) return;

  // Coupled. Rigid-body modes the damping does not touch (C phi = 0) move freely; the rest of
  // the rigid subspace is rotated so that they are separate modes: Phi_R Q, Q the eigenvectors
  // the right singular vectors of G = (Phi' C Phi)(:, R), its zero singular values the untouched
  // directions.
  std::vector<int> rigid, flexible;
  for (int j = 0; j < n; ++j) (kj(j) == 0 ? rigid : flexible).push_back(j);
  std::vector<int> held;  // rigid modes the damping holds
  if (!rigid.empty()) {
    const int nr = static_cast<int>(rigid.size());
    Eigen::MatrixXd g(n, nr), pr(n, nr);
    for (int a = 0; a < nr; ++a) {
      g.col(a) = cm_.col(rigid[static_cast<std::size_t>(a)]);
      pr.col(a) = phi_.col(rigid[static_cast<std::size_t>(a)]);
    }
    // The right singular vectors of G (not the eigenvectors of G'G, which would square the
    // round-off of its zero directions up to 1e-13 of its norm).
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(g, Eigen::ComputeFullV);
    const Eigen::MatrixXd rotated = pr * svd.matrixV();
    const double untouched = kUncoupled * cmax;  // |C phi| of round-off
    for (int a = 0; a < nr; ++a) {
      const int j = rigid[static_cast<std::size_t>(a)];
      phi_.col(j) = rotated.col(a);
      if (a < svd.singularValues().size() && svd.singularValues()(a) > untouched) held.push_back(j);
    }
    cm_ = phi_.transpose() * c * phi_;
    for (int j : rigid) modes_[static_cast<std::size_t>(j)] = DampedMode(0, 0);
  }
  // The block: w = [eta_F, eta_F', u_H] (u = eta_H' for the held rigid modes, whose
  // displacements are the integrals of u), w' = B w + r, nonsingular (eta_F by k_F, u_H by
  // the damping that holds them).
  flexible_ = flexible;
  held_ = held;
  const int nf = static_cast<int>(flexible.size()), nh = static_cast<int>(held.size()), nw = 2 * nf + nh;
  std::vector<int> vel(flexible);  // the modes whose velocities are states: F then H
  vel.insert(vel.end(), held.begin(), held.end());
  b_ = Eigen::MatrixXd::Zero(nw, nw);
  for (int a = 0; a < nf; ++a) {
    b_(a, nf + a) = 1;
    b_(nf + a, a) = -kj(flexible[static_cast<std::size_t>(a)]);
  }
  for (int a = 0; a < nf + nh; ++a)
    for (int e = 0; e < nf + nh; ++e) b_(nf + a, nf + e) = -cm_(vel[static_cast<std::size_t>(a)], vel[static_cast<std::size_t>(e)]);
  Eigen::EigenSolver<Eigen::MatrixXd> es(b_);
  if (es.info() != Eigen::Success) throw SolverError("exact: the eigen-decomposition of a damped piece did not converge");
  v_ = es.eigenvectors();
  lambda_ = es.eigenvalues();
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu(v_);
  v_inv_ = lu.inverse();
  const double cond = v_.cwiseAbs().colwise().sum().maxCoeff() * v_inv_.cwiseAbs().colwise().sum().maxCoeff();
  if (!(cond < kMaxCondition))
    throw SolverError("exact: a damped piece is too close to critical damping in coupled modes to be decomposed (condition " +
                      std::to_string(cond) + "); use bdf or erk");
  coupled_ = vel;
  in_block_.assign(static_cast<std::size_t>(n), 0);
  for (int j : vel) in_block_[static_cast<std::size_t>(j)] = 1;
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
  if (!piece.coupled_.empty()) {
    const int nf = static_cast<int>(piece.flexible_.size()), nv = static_cast<int>(piece.coupled_.size());
    Eigen::VectorXd w0(nf + nv), r = Eigen::VectorXd::Zero(nf + nv);
    for (int a = 0; a < nf; ++a) w0(a) = eta0_(piece.flexible_[static_cast<std::size_t>(a)]);
    for (int a = 0; a < nv; ++a) {
      const int j = piece.coupled_[static_cast<std::size_t>(a)];
      w0(nf + a) = deta0_(j);
      r(nf + a) = p_(j);
    }
    w0_ = w0;
    a_ = piece.v_inv_ * (piece.b_ * w0 + r).cast<std::complex<double>>();
  }
  h0_ = piece.energy(eta0_, deta0_, p_);
  eta_.resize(n);
  deta_.resize(n);
}

namespace {
// phi_1(x) = (e^x - 1) / x and phi_2(x) = (e^x - 1 - x) / x² for complex x, by their series
// sum x^k / (k + j)! where |x| <= 1 (to round-off in 20 terms), where the closed forms cancel.
std::complex<double> phi(int j, std::complex<double> x) {
  if (std::abs(x) > 1) return j == 1 ? (std::exp(x) - 1.0) / x : (std::exp(x) - 1.0 - x) / (x * x);
  std::complex<double> term = j == 1 ? 1.0 : 0.5, sum = term;
  for (int k = 1; k < 20; ++k) {
    term *= x / static_cast<double>(k + j);
    sum += term;
  }
  return sum;
}
}  // namespace

void PiecePropagator::Trajectory::modal_at(double tau, Vector& eta, Vector& deta) const {
  const PiecePropagator& pc = *piece_;
  const int n = pc.size();
  for (int j = 0; j < n; ++j)
    if (pc.coupled_.empty() || !pc.in_block_[static_cast<std::size_t>(j)])
      pc.modes_[static_cast<std::size_t>(j)].response(tau, eta0_(j), deta0_(j), p_(j), eta(j), deta(j));
  if (pc.coupled_.empty()) return;
  const int nf = static_cast<int>(pc.flexible_.size()), nv = static_cast<int>(pc.coupled_.size());
  Eigen::VectorXcd e(a_.size());
  for (Eigen::Index k = 0; k < a_.size(); ++k) e(k) = tau * phi(1, pc.lambda_(k) * tau) * a_(k);
  const Eigen::VectorXd w = w0_ + (pc.v_ * e).real();
  for (int a = 0; a < nf; ++a) eta(pc.flexible_[static_cast<std::size_t>(a)]) = w(a);
  for (int a = 0; a < nv; ++a) deta(pc.coupled_[static_cast<std::size_t>(a)]) = w(nf + a);
  if (pc.held_.empty()) return;
  Eigen::VectorXcd ie(a_.size());
  for (Eigen::Index k = 0; k < a_.size(); ++k) ie(k) = tau * tau * phi(2, pc.lambda_(k) * tau) * a_(k);
  const int nh = static_cast<int>(pc.held_.size());
  for (int a = 0; a < nh; ++a) {
    const int j = pc.held_[static_cast<std::size_t>(a)];
    const Eigen::Index row = 2 * nf + a;
    eta(j) = eta0_(j) + w0_(row) * tau + (pc.v_.row(row) * ie).real()(0);
  }
}

void PiecePropagator::Trajectory::evaluate(double tau) const {
  if (tau == cached_tau_) return;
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
  cached_tau_ = tau;
}

void PiecePropagator::Trajectory::derivatives(double tau, int order, Eigen::MatrixXd& d) const {
  evaluate(tau);
  const PiecePropagator& pc = *piece_;
  const int n = pc.size();
  d.resize(n, order + 1);
  d.col(0) = eta_;
  if (order >= 1) d.col(1) = deta_;
  Vector k(n);
  for (int j = 0; j < n; ++j) k(j) = pc.modes_[static_cast<std::size_t>(j)].stiffness();
  for (int j = 2; j <= order; ++j) {
    d.col(j) = -k.cwiseProduct(d.col(j - 2));
    if (j == 2) d.col(j) += p_;
    if (pc.classical())
      d.col(j) -= pc.cm_.diagonal().cwiseProduct(d.col(j - 1));
    else
      d.col(j).noalias() -= pc.cm_ * d.col(j - 1);
  }
}

void PiecePropagator::Trajectory::motion(double tau, int i, double* out) const {
  evaluate(tau);
  const auto row = piece_->phi_.row(i);
  out[0] = row.dot(eta_);
  out[1] = row.dot(deta_);
  out[2] = row.dot(d2_);
  out[3] = row.dot(d3_);
}

void PiecePropagator::Trajectory::at(double tau, double* q, double* v, double* work) const {
  evaluate(tau);
  const int n = piece_->size();
  Eigen::Map<Vector>(q, n).noalias() = piece_->phi_ * eta_;
  Eigen::Map<Vector>(v, n).noalias() = piece_->phi_ * deta_;
  if (work) *work = h0_ - piece_->energy(eta_, deta_, p_);
}

}  // namespace dropgrid
