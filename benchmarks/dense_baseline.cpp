#include "benchmarks/dense_baseline.hpp"

#include <chrono>
#include <stdexcept>

#include "core/error.hpp"
#include "core/ode/time_integrator.hpp"

namespace dropgrid::bench {

DenseGridDrop::DenseGridDrop(StructuralSystem& system) : n1_(system.n_massed()) {
  const auto t0 = std::chrono::steady_clock::now();
  const Model& model = system.model();
  const DofMap& dofs = system.dofs();
  const PartitionedMatrix& b = system.condensed().blocks();
  m_ = system.condensed_mass();
  f_const_ = system.loads().head(n1_);
  for (int i = 0; i < n1_; ++i)
    if (dofs.dof(i).dof == Dof::w) f_const_(i) -= m_(i) * model.gravity;
  if (system.n_massless() > 0 && system.loads().tail(system.n_massless()).cwiseAbs().maxCoeff() > 0)
    throw UsageError("dense baseline: loads on massless DOFs are not supported");
  // K22⁻¹ explicitly, as the report did, then K* = K11 - K12 (K22⁻¹ K21).
  const Eigen::MatrixXd k22 = Eigen::MatrixXd(b.k22_lower).selfadjointView<Eigen::Lower>();
  const Eigen::MatrixXd k22_inverse = k22.llt().solve(Eigen::MatrixXd::Identity(k22.rows(), k22.cols()));
  const Eigen::MatrixXd r = k22_inverse * b.k21;  // n2 x n1
  kstar_ = Eigen::MatrixXd(b.k11) - b.k12 * r;
  for (std::size_t p = 0; p < model.cushions.size(); ++p) {
    const Cushion& c = model.cushions[p];
    const int eq = dofs.index(c.node, Dof::w);
    if (eq < 0 || eq >= n1_ || !c.force) throw UsageError("dense baseline: force pads on massed nodes only");
    pad_eq_.push_back(eq);
    pad_force_.push_back(*c.force);
  }
  active_.assign(pad_eq_.size(), 1);
  velocity_ = model.drop.velocity;
  work_.resize(n1_);
  setup_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Eigen::VectorXd DenseGridDrop::start() const {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(2 * n1_);
  for (std::size_t p = 0; p < pad_eq_.size(); ++p) y(n1_ + pad_eq_[p]) = velocity_;
  for (int i = 0; i < n1_; ++i)
    if (m_(i) > 0 && f_const_(i) != 0) y(n1_ + i) = velocity_;  // every w with mass moves at impact
  return y;
}

void DenseGridDrop::rhs(double, const double* y, double* ydot) {
  const Eigen::Map<const Eigen::VectorXd> q(y, n1_), v(y + n1_, n1_);
  work_.noalias() = f_const_ - kstar_ * q;
  for (std::size_t p = 0; p < pad_eq_.size(); ++p)
    if (active_[p]) work_(pad_eq_[p]) += pad_force_[p];
  Eigen::Map<Eigen::VectorXd>(ydot, n1_) = v;
  Eigen::Map<Eigen::VectorXd>(ydot + n1_, n1_) = work_.cwiseQuotient(m_);
}

void DenseGridDrop::roots(double, const double* y, double* g) {
  // An active pad stops when its node's velocity rises through zero.
  for (std::size_t p = 0; p < pad_eq_.size(); ++p) g[p] = active_[p] ? y[n1_ + pad_eq_[p]] : -1.0;
}

int DenseGridDrop::stop_pads(const int* found) {
  int n = 0;
  for (std::size_t p = 0; p < pad_eq_.size(); ++p)
    if (found[p] > 0 && active_[p]) {
      active_[p] = 0;
      ++n;
    }
  return n;
}

bool DenseGridDrop::newton_setup(double gamma) {
  gamma_ = gamma;
  Eigen::MatrixXd a = gamma * gamma * kstar_;
  a.diagonal() += m_;
  newton_.compute(a);
  return newton_.info() == Eigen::Success;
}

void DenseGridDrop::newton_solve(const double* b, double* x) {
  // (M + gamma² K*) x_v = M b_v - gamma K* b_q,  x_q = b_q + gamma x_v.
  const Eigen::Map<const Eigen::VectorXd> bq(b, n1_), bv(b + n1_, n1_);
  work_.noalias() = -gamma_ * (kstar_ * bq);
  work_ += m_.cwiseProduct(bv);
  const Eigen::VectorXd xv = newton_.solve(work_);
  Eigen::Map<Eigen::VectorXd>(x + n1_, n1_) = xv;
  Eigen::Map<Eigen::VectorXd>(x, n1_) = bq + gamma_ * xv;
}

DenseRunResult run_dense_drop(StructuralSystem& system, Integrator integrator) {
  const auto t0 = std::chrono::steady_clock::now();
  DenseGridDrop p(system);
  const Analysis& an = system.model().analysis;
  IntegratorOptions o;
  o.method = integrator;
  o.rtol = an.rtol;
  o.atol = an.atol;
  o.t_stop = an.t_end;
  Eigen::VectorXd y = p.start();
  TimeIntegrator integ(p, o, 0.0, y);
  DenseRunResult r;
  double t = 0;
  while (t < an.t_end * (1 - 1e-12)) {
    if (integ.step(t, y) == StepResult::root) {
      const std::vector<int> found = integ.roots_found();
      if (p.stop_pads(found.data()) > 0) ++r.events;
      integ.reinit(t, y);
    }
  }
  const IntegratorStats s = integ.stats();
  r.steps = s.steps;
  r.newton_setups = s.newton_setups;
  r.setup_seconds = p.setup_seconds();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace dropgrid::bench
