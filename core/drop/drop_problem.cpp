#include "core/drop/drop_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/linalg/conjugate_gradient.hpp"
#include "core/linalg/small_product.hpp"
#include "core/linalg/sparse_kernels.hpp"
#include "core/model/assembly.hpp"
#include "core/model/drop_attitude.hpp"
#include "core/ode/exact_integrator.hpp"

namespace dropgrid {

DropProblem::DropProblem(StructuralSystem& system)
    : system_(&system),
      cs_(&system.condensed()),
      n1_(system.n_massed()),
      n2_(system.n_massless()),
      m_(system.condensed_mass()),
      alpha_(system.model().damping.alpha),
      beta_(system.model().damping.beta),
      k22p_factor_(system.options().ordering),
      newton_factor_(system.options().ordering) {
  const Model& model = system.model();
  const DofMap& dofs = system.dofs();
  // Gravity on every massed w, plus the constant loads.
  f_const_ = system.loads();
  for (int i = 0; i < n1_; ++i)
    if (dofs.dof(i).dof == Dof::w) f_const_(i) -= m_(i) * model.gravity;

  c_d_ = symmetric_from_lower(SparseMatrix(system.damping_lower().topLeftCorner(n1_, n1_)));
  has_dashpots_ = c_d_.nonZeros() > 0 && c_d_.cwiseAbs().sum() > 0;

  const DropAttitude attitude(model);
  for (int p = 0; p < static_cast<int>(model.cushions.size()); ++p) {
    pads_.emplace_back(model, p, attitude.pad_gap(p));
    pad_eq_.push_back(dofs.index(pads_.back().node(), Dof::w));
  }
  for (std::size_t p = 0; p < pads_.size(); ++p) {
    if (pad_eq_[p] < n1_) continue;
    // A pad on a massless node is part of the static problem K22 q2 = f2 - K21 q: solved piece
    // by piece of its (hardening) law, each slope change an event.
    if (pads_[p].softening())
      throw ModelError("cushions[" + std::to_string(p) + "].material",
                       "the crush curve of the pad on massless node " + std::to_string(pads_[p].node_id()) +
                           " softens somewhere: the static problem would have no unique solution; give the node mass");
    massless_pads_.push_back(static_cast<int>(p));
  }
  if (model.analysis.integrator == Integrator::exact && n1_ > ExactIntegrator::kMaxDofs)  // auto never chooses it there
    throw ModelError("analysis.integrator", "exact solves models of up to " + std::to_string(ExactIntegrator::kMaxDofs) +
                                                " massed DOFs and this one has " + std::to_string(n1_) + ": use bdf or erk");
  const bool massless_pads = !massless_pads_.empty();
  piece_.assign(pads_.size(), {0.0, 0.0});
  factored_s_.assign(massless_pads_.size(), 0.0);
  // Contact points are met to a few ulps of the model's size.
  double extent = 0;
  for (const Node& node : model.nodes) extent = std::max({extent, std::abs(node.x), std::abs(node.y)});
  contact_tol_ = 1e-12 * std::max(extent, 1.0);
  const bool massless_loads = n2_ > 0 && f_const_.tail(n2_).cwiseAbs().maxCoeff() > 0;
  need_v2_ = n2_ > 0 && (beta_ != 0 || massless_pads || massless_loads);

  f_.resize(dofs.n_active());
  q2_ = Vector::Zero(n2_);
  v2_ = Vector::Zero(n2_);
  r1_.resize(n1_);
  kv_.resize(n1_);
  cv_.resize(n1_);
  x2_.resize(n2_, 2);
  newton_rhs_.resize(dofs.n_active());
  newton_kt_ = Vector::Zero(n1_);

  // Gershgorin bounds of M*^-1/2 X M*^-1/2 for X = K11 and C_d (both stored whole).
  auto gershgorin = [&](const SparseMatrix& x) {
    double g = 0;
    for (int j = 0; j < x.outerSize(); ++j) {
      double s = 0;
      for (SparseMatrix::InnerIterator it(x, j); it; ++it) s += std::abs(it.value()) / std::sqrt(m_(it.row()) * m_(j));
      g = std::max(g, s);
    }
    return g;
  };
  gershgorin_k_ = gershgorin(cs_->blocks().k11);

  // The rigid-body motions that strain nothing (strain_energy): a vertical translation, and the
  // rotations w = y, rx = +-1 and w = x, ry = +-1 (the sign the elements' convention makes
  // strain-free), each where K r = 0 to round-off (not with a spring to the ground).
  const int na = dofs.n_active();
  const SparseMatrix& kl = system.stiffness_lower();
  const double kmax = kl.size() > 0 ? kl.diagonal().cwiseAbs().maxCoeff() : 0.0;
  std::vector<Vector> rigid;
  auto candidate = [&](int kind, double sign) {
    Vector r = Vector::Zero(na);
    for (int i = 0; i < na; ++i) {
      const auto d = dofs.dof(i);
      const Node& node = model.nodes[static_cast<std::size_t>(d.node)];
      if (d.dof == Dof::w) r(i) = kind == 0 ? 1.0 : kind == 1 ? node.y : node.x;
      if ((kind == 1 && d.dof == Dof::rx) || (kind == 2 && d.dof == Dof::ry)) r(i) = sign;
    }
    return r;
  };
  for (int kind = 0; kind < 3; ++kind) {
    Vector best;
    double best_norm = std::numeric_limits<double>::infinity();
    for (double sign : {1.0, -1.0}) {
      const Vector r = candidate(kind, sign);
      if (r.cwiseAbs().maxCoeff() == 0) continue;
      const double k_r = (kl.selfadjointView<Eigen::Lower>() * r).cwiseAbs().maxCoeff() / r.cwiseAbs().maxCoeff();
      if (k_r < best_norm) {
        best_norm = k_r;
        best = r;
      }
    }
    if (best.size() > 0 && best_norm <= 1e-12 * kmax) rigid.push_back(best);
  }
  rigid_.resize(na, static_cast<Eigen::Index>(rigid.size()));
  for (std::size_t c = 0; c < rigid.size(); ++c) rigid_.col(static_cast<Eigen::Index>(c)) = rigid[c];
  if (!rigid.empty()) rigid_qr_ = Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(rigid_);
  if (has_dashpots_) gershgorin_c_ = gershgorin(c_d_);
}

void DropProblem::total_force(const double* q, Vector& f) const {
  f = f_const_;
  for (std::size_t p = 0; p < pads_.size(); ++p) {
    const int eq = pad_eq_[p];
    if (eq < n1_) {
      f(eq) += pads_[p].force(pads_[p].compression(q[eq]));
    } else {
      // F = A + s delta = (A - s gap) - s w: the constant part here, the stiffness s in K22'.
      f(eq) += piece_[p].first - piece_[p].second * pads_[p].gap();
    }
  }
}

BlockCholesky& DropProblem::massless_factor() {
  return pads_stiffen_ ? k22p_factor_ : const_cast<BlockCholesky&>(cs_->k22_factor());
}

bool DropProblem::dense_recovery(const Vector& f) {
  if (n2_ == 0 || static_cast<double>(n1_) * static_cast<double>(n2_) > kDenseRecovery) return false;
  if (recovery_version_ != massless_factor_version_) {
    recovery_ = Eigen::MatrixXd(cs_->blocks().k12.transpose());  // K21
    massless_factor().solve(recovery_.data(), recovery_.data(), n1_);
    recovery_version_ = massless_factor_version_;
    recovery_f2_.resize(0);
  }
  if (recovery_f2_.size() != n2_ || recovery_f2_ != f.tail(n2_)) {
    recovery_f2_ = f.tail(n2_);
    recovery_rhs_ = recovery_f2_;
    massless_factor().solve(recovery_rhs_.data(), recovery_rhs_.data(), 1);
  }
  return true;
}

void DropProblem::massless(const double* q, const double* v, const Vector& f, bool want_v2) {
  if (n2_ == 0) return;
  if (dense_recovery(f)) {
    q2_ = recovery_rhs_;
    q2_.noalias() -= recovery_ * Eigen::Map<const Vector>(q, n1_);
    if (want_v2) v2_.noalias() = -(recovery_ * Eigen::Map<const Vector>(v, n1_));
    return;
  }
  const PartitionedMatrix& b = cs_->blocks();
  // Column 0: f2 - K21 q; column 1: -K21 v.
  multiply_transposed(b.k12, q, x2_.col(0).data(), -1.0, 0.0);
  x2_.col(0) += f.tail(n2_);
  const int cols = want_v2 ? 2 : 1;
  if (want_v2) multiply_transposed(b.k12, v, x2_.col(1).data(), -1.0, 0.0);  // v may be null otherwise
  massless_factor().solve(x2_.data(), x2_.data(), cols);
  q2_ = x2_.col(0);
  if (want_v2) v2_ = x2_.col(1);
}

void DropProblem::rhs(double /*t*/, const double* y, double* ydot) {
  const double* q = y;
  const double* v = y + n1_;
  const PartitionedMatrix& b = cs_->blocks();
  total_force(q, f_);
  massless(q, v, f_, need_v2_);

  // r1 = f1 - K11 q - K12 q2
  multiply_transposed(b.k11, q, r1_.data(), -1.0, 0.0);
  r1_ += f_.head(n1_);
  if (n2_ > 0) multiply_transposed(b.k21, q2_.data(), r1_.data(), -1.0, 1.0);

  // Damping force C* v = alpha M v + beta K* v + C_d v.
  cv_ = alpha_ * m_.cwiseProduct(Eigen::Map<const Vector>(v, n1_));
  if (beta_ != 0) {
    multiply_transposed(b.k11, v, kv_.data());
    if (n2_ > 0) {
      if (!pads_stiffen_) {
        multiply_transposed(b.k21, v2_.data(), kv_.data(), 1.0, 1.0);
      } else {  // Rayleigh's K* excludes the pads: its own massless velocities
        Vector v2_free(n2_);
        multiply_transposed(b.k12, v, v2_free.data(), -1.0, 0.0);
        const_cast<BlockCholesky&>(cs_->k22_factor()).solve(v2_free.data(), v2_free.data());
        multiply_transposed(b.k21, v2_free.data(), kv_.data(), 1.0, 1.0);
      }
    }
    cv_ += beta_ * kv_;
  }
  if (has_dashpots_) multiply_transposed(c_d_, v, cv_.data(), 1.0, 1.0);

  double check_sum = 0;  // NaN or infinite if any acceleration is
  for (int i = 0; i < n1_; ++i) {
    ydot[i] = v[i];
    ydot[n1_ + i] = (r1_(i) - cv_(i)) / m_(i);
    check_sum += ydot[n1_ + i];
  }
  // A trial state of the integrator that overflows is its problem, not the model's: CVODE
  // retries the step smaller (core/error.hpp, RecoverableError).
  if (!std::isfinite(check_sum)) throw RecoverableError("the accelerations are not finite at this trial state");
  // The powers of damping and of the nodes on their pads.
  ydot[damping_index()] = Eigen::Map<const Vector>(v, n1_).dot(cv_);
  for (std::size_t p = 0; p < pads_.size(); ++p) {
    const int eq = pad_eq_[p];
    const double vn = eq < n1_ ? v[eq] : v2_(eq - n1_);
    ydot[pad_power_index(static_cast<int>(p))] = -pads_[p].force(pads_[p].compression(eq < n1_ ? q[eq] : q2_(eq - n1_))) * vn;
  }
}

void DropProblem::roots(double /*t*/, const double* y, double* g) {
  const double* q = y;
  const double* v = y + n1_;
  bool solved = false;
  for (std::size_t p = 0; p < pads_.size(); ++p) {
    const int eq = pad_eq_[p];
    double w, vn;
    if (eq < n1_) {
      w = q[eq];
      vn = v[eq];
    } else {
      if (!solved) {
        total_force(q, f_);
        massless(q, v, f_, true);
        solved = true;
      }
      w = q2_(eq - n1_);
      vn = v2_(eq - n1_);
    }
    pads_[p].roots(w, vn, g + p * CushionPad::kRootsPerPad);
  }
}

void DropProblem::root_probes(Eigen::MatrixXd& g, Vector& c) {
  const auto np = static_cast<Eigen::Index>(pads_.size());
  g = Eigen::MatrixXd::Zero(n1_, np);
  c = Vector::Zero(np);
  Vector row;
  for (Eigen::Index p = 0; p < np; ++p) {
    const int eq = pad_eq_[static_cast<std::size_t>(p)];
    if (eq < n1_) {
      g(eq, p) = 1;
    } else {
      massless_row(eq - n1_, row, c(p));
      g.col(p) = row;
    }
  }
}

void DropProblem::roots_of_probes(const double* z, const double* zdot, double* g) const {
  for (std::size_t p = 0; p < pads_.size(); ++p) pads_[p].roots(z[p], zdot[p], g + p * CushionPad::kRootsPerPad);
}

Vector DropProblem::start(std::vector<PadEvent>& events) {
  const Model& model = system_->model();
  const DofMap& dofs = system_->dofs();
  Vector y = Vector::Zero(size());
  const DropAttitude attitude(model);  // every w at the impact velocity, unless the drop turns
  for (int i = 0; i < n1_; ++i) y(n1_ + i) = attitude.velocity(dofs.dof(i).node, dofs.dof(i).dof);
  initial_kinetic_ = kinetic_energy(y.data());
  // Pads on massed nodes in contact at impact. A pad touching a node at rest decides by the
  // node's acceleration with every pad free.
  Vector free_accel;
  const bool touching_at_rest = model.drop.velocity == 0 && model.drop.rate_rx == 0 && model.drop.rate_ry == 0 &&
                                std::any_of(pads_.begin(), pads_.end(), [](const CushionPad& p) { return p.gap() == 0; });
  if (touching_at_rest) {
    Vector ydot(size());
    rhs(0.0, y.data(), ydot.data());
    free_accel = kinematics(y.data(), ydot.data()).a;
  }
  for (std::size_t p = 0; p < pads_.size(); ++p) {
    const int eq = pad_eq_[p];
    if (eq >= n1_) continue;  // massless: the resolver decides, on the equilibrium at 0+
    const double v = y(n1_ + eq);
    const double a = free_accel.size() > 0 ? free_accel(eq) : 0.0;
    if (auto change = pads_[p].start(0.0, v, a)) events.push_back({0.0, pads_[p].node_id(), change->first, change->second});
  }
  // Massless DOFs jump at 0+ to the equilibrium under their forces, ramped from 0 (so the work
  // is 1/2 F+ dw); the states of the pads on them are chosen together on that equilibrium.
  if (n2_ > 0) {
    const Vector a2 = free_accel.size() > 0 ? Vector(free_accel.tail(n2_)) : Vector();
    resolve_massless(0.0, y.data(), y.data() + n1_, Vector::Zero(n2_), free_accel.size() > 0 ? &a2 : nullptr, nullptr, events);
    total_force(y.data(), f_);  // q2 (the resolver leaves it too, but there may be no massless pads)
    massless(y.data(), y.data() + n1_, f_, false);
    start_ramp_work_ = 0.5 * f_const_.tail(n2_).dot(q2_);
    for (std::size_t p = 0; p < pads_.size(); ++p)
      if (pad_eq_[p] >= n1_) {
        CushionPad& pad = pads_[p];
        const double w = q2_(pad_eq_[p] - n1_), delta = pad.compression(w);
        pad.set_work(0.5 * pad.force(delta) * (delta - pad.compression(0.0)), delta);
      }
  }
  return y;
}

DropProblem::BeforeEvent DropProblem::state_before_event(const double* q, const double* v) {
  BeforeEvent before;
  if (n2_ > 0) {
    total_force(q, f_);
    massless(q, v, f_, true);
    before.q2 = q2_;
    before.f2 = f_.tail(n2_);
  }
  before.pad_force.resize(pads_.size());
  before.pad_work.resize(pads_.size());
  for (std::size_t p = 0; p < pads_.size(); ++p) {
    const int eq = pad_eq_[p];
    const double delta = pads_[p].compression(eq < n1_ ? q[eq] : before.q2(eq - n1_));
    before.pad_force[p] = pads_[p].force(delta);
    before.pad_work[p] = pads_[p].work(delta);
  }
  return before;
}

std::vector<PadEvent> DropProblem::apply_pad_roots(double t, const double* q, const double* v, const BeforeEvent& before,
                                                   const int* roots_found) {
  std::vector<PadEvent> events;
  for (std::size_t p = 0; p < pads_.size(); ++p) {
    const int eq = pad_eq_[p];
    const double w = eq < n1_ ? q[eq] : before.q2(eq - n1_);
    const double vn = eq < n1_ ? v[eq] : v2_(eq - n1_);  // v2_ of state_before_event
    for (int s = 0; s < CushionPad::kRootsPerPad; ++s) {
      if (roots_found[p * CushionPad::kRootsPerPad + s] <= 0) continue;  // only rising crossings
      if (auto change = pads_[p].on_root(s, t, w, vn)) events.push_back({t, pads_[p].node_id(), change->first, change->second});
    }
  }
  return events;
}

void DropProblem::book_massless_jump(const double* q, const double* v, const BeforeEvent& before) {
  total_force(q, f_);
  massless(q, v, f_, false);
  for (std::size_t p = 0; p < pads_.size(); ++p) {
    const int eq = pad_eq_[p];
    if (eq < n1_) continue;
    CushionPad& pad = pads_[p];
    pad.set_work(before.pad_work[p] + jump_work_[p], pad.compression(q2_(eq - n1_)));
  }
}

std::vector<PadEvent> DropProblem::handle_roots(double t, const double* y, const int* roots_found) {
  const double* q = y;
  const double* v = y + n1_;
  const BeforeEvent before = state_before_event(q, v);
  std::vector<PadEvent> events = apply_pad_roots(t, q, v, before, roots_found);
  // Every root (also a change of slope without an event) re-resolves the massless pads together.
  if (n2_ > 0) resolve_massless(t, q, v, before.q2, nullptr, &before.pad_force, events);
  // Jumps of massless DOFs where their forces stepped: work on the quasi-static path.
  if (n2_ > 0 && !events.empty()) book_massless_jump(q, v, before);
  return events;
}

const Kinematics& DropProblem::kinematics(const double* y, const double* ydot) {
  const int n = system_->dofs().n_active();
  Kinematics& k = kinematics_;
  k.u.resize(n);
  k.v.resize(n);
  k.a.resize(n);
  k.u.head(n1_) = Eigen::Map<const Vector>(y, n1_);
  k.v.head(n1_) = Eigen::Map<const Vector>(y + n1_, n1_);
  k.a.head(n1_) = Eigen::Map<const Vector>(ydot + n1_, n1_);
  if (n2_ > 0 && (total_force(y, f_), dense_recovery(f_))) {
    k.u.tail(n2_) = recovery_rhs_;
    k.u.tail(n2_).noalias() -= recovery_ * k.u.head(n1_);
    k.v.tail(n2_).noalias() = -(recovery_ * k.v.head(n1_));
    k.a.tail(n2_).noalias() = -(recovery_ * k.a.head(n1_));
  } else if (n2_ > 0) {
    Eigen::MatrixXd& x = x3_;
    x.resize(n2_, 3);
    const PartitionedMatrix& b = cs_->blocks();
    multiply_transposed(b.k12, y, x.col(0).data(), -1.0, 0.0);
    x.col(0) += f_.tail(n2_);
    multiply_transposed(b.k12, y + n1_, x.col(1).data(), -1.0, 0.0);
    multiply_transposed(b.k12, ydot + n1_, x.col(2).data(), -1.0, 0.0);
    massless_factor().solve(x.data(), x.data(), 3);
    k.u.tail(n2_) = x.col(0);
    k.v.tail(n2_) = x.col(1);
    k.a.tail(n2_) = x.col(2);
  }
  return k;
}

void DropProblem::massless_displacements(const double* const* y, int count, Eigen::MatrixXd& out) {
  out.resize(n2_, count);
  if (n2_ == 0 || count == 0) return;
  total_force(y[0], f_);  // its massless part is the same for every state: loads and pieces
  if (dense_recovery(f_)) {
    for (int k = 0; k < count; ++k) {
      out.col(k) = recovery_rhs_;
      out.col(k).noalias() -= recovery_ * Eigen::Map<const Vector>(y[k], n1_);
    }
    return;
  }
  const PartitionedMatrix& b = cs_->blocks();
  for (int k = 0; k < count; ++k) {
    multiply_transposed(b.k12, y[k], out.col(k).data(), -1.0, 0.0);
    out.col(k) += f_.tail(n2_);
  }
  massless_factor().solve(out.data(), out.data(), count);
}

void DropProblem::massless_series(const Eigen::MatrixXd& q1, Eigen::MatrixXd& q2) {
  const auto m = static_cast<int>(q1.cols());
  q2.resize(n2_, m);
  if (n2_ == 0 || m == 0) return;
  const std::vector<double> zero(static_cast<std::size_t>(n1_), 0.0);
  total_force(zero.data(), f_);
  if (dense_recovery(f_)) {
    small_product(recovery_, q1, q2);
    q2 = -q2;
    q2.col(0) += recovery_rhs_;
    return;
  }
  const PartitionedMatrix& b = cs_->blocks();
  for (int j = 0; j < m; ++j) multiply_transposed(b.k12, q1.col(j).data(), q2.col(j).data(), -1.0, 0.0);
  q2.col(0) += f_.tail(n2_);
  massless_factor().solve(q2.data(), q2.data(), m);
}

void DropProblem::massless_row(int e2, Vector& g, double& c) {
  // q2 = K22'⁻¹ (f2 - K21 q): row e2 of K22'⁻¹ is x = K22'⁻¹ e (symmetric), so g = -K12 x and
  // c = x' f2.
  Vector e = Vector::Zero(n2_);
  e(e2) = 1;
  const Vector x = massless_factor().solve(e);
  const std::vector<double> zero(static_cast<std::size_t>(n1_), 0.0);
  total_force(zero.data(), f_);
  g = -(cs_->blocks().k12 * x);
  c = x.dot(f_.tail(n2_));
}

Eigen::MatrixXd DropProblem::dense_condensed(BlockCholesky& factor, bool with_pads) const {
  const PartitionedMatrix& b = cs_->blocks();
  Eigen::MatrixXd k = Eigen::MatrixXd(b.k11);
  if (n2_ > 0) {
    const Eigen::MatrixXd k21 = Eigen::MatrixXd(b.k21);
    Eigen::MatrixXd x = k21;
    factor.solve(x.data(), x.data(), n1_);
    // One step of iterative refinement: X = K22'⁻¹ K21 to the accuracy of its residual.
    Eigen::MatrixXd r = k21;
    r.noalias() -= b.k22_lower.selfadjointView<Eigen::Lower>() * x;
    if (with_pads)
      for (int p : massless_pads_) r.row(pad_eq_[static_cast<std::size_t>(p)] - n1_) -= piece_[static_cast<std::size_t>(p)].second * x.row(pad_eq_[static_cast<std::size_t>(p)] - n1_);
    factor.solve(r.data(), r.data(), n1_);
    x += r;
    k.noalias() -= b.k12 * x;
  }
  return 0.5 * (k + k.transpose());
}

Eigen::MatrixXd DropProblem::damping_matrix() {
  Eigen::MatrixXd c = Eigen::MatrixXd(c_d_);
  c.diagonal() += alpha_ * m_;
  if (beta_ != 0) c += beta_ * dense_condensed(const_cast<BlockCholesky&>(cs_->k22_factor()), false);
  return c;
}

std::vector<double> DropProblem::stiffness_key() {
  std::vector<double> key(pads_.size());
  for (std::size_t p = 0; p < pads_.size(); ++p) key[p] = pad_eq_[p] < n1_ ? pads_[p].tangent() : piece_[p].second;
  return key;
}

Eigen::MatrixXd DropProblem::piece_stiffness() {
  Eigen::MatrixXd k = dense_condensed(massless_factor(), pads_stiffen_);
  for (std::size_t p = 0; p < pads_.size(); ++p)
    if (pad_eq_[p] < n1_) k(pad_eq_[p], pad_eq_[p]) += pads_[p].tangent();
  return k;
}

double DropProblem::stiffness_scale() {
  const SparseMatrix& k11 = cs_->blocks().k11;
  double s = 0;
  for (int i = 0; i < n1_; ++i) s = std::max(s, k11.coeff(i, i) / m_(i));
  for (std::size_t p = 0; p < pads_.size(); ++p)
    if (pad_eq_[p] < n1_) s = std::max(s, std::abs(pads_[p].tangent()) / m_(pad_eq_[p]));
  return s;
}

Vector DropProblem::piece_force() {
  // f* = f1 - K12 K22'⁻¹ f2 with the pads' constants (total_force at q = 0), the solve refined
  // once as in dense_condensed.
  const std::vector<double> zero(static_cast<std::size_t>(n1_), 0.0);
  total_force(zero.data(), f_);
  Vector f = f_.head(n1_);
  if (n2_ > 0) {
    const PartitionedMatrix& b = cs_->blocks();
    BlockCholesky& factor = massless_factor();
    const Vector f2 = f_.tail(n2_);
    Vector x = factor.solve(f2);
    Vector r = f2 - b.k22_lower.selfadjointView<Eigen::Lower>() * x;
    if (pads_stiffen_)
      for (int p : massless_pads_) r(pad_eq_[static_cast<std::size_t>(p)] - n1_) -= piece_[static_cast<std::size_t>(p)].second * x(pad_eq_[static_cast<std::size_t>(p)] - n1_);
    x += factor.solve(r);
    f.noalias() -= b.k12 * x;
  }
  return f;
}

double DropProblem::kinetic_energy(const double* y) const {
  const Eigen::Map<const Vector> v(y + n1_, n1_);
  return 0.5 * v.dot(m_.cwiseProduct(v));
}

double DropProblem::external_work(const Vector& u) const { return f_const_.dot(u) - start_ramp_work_; }

double DropProblem::pad_work(int p, const Vector& u) const {
  const CushionPad& pad = pads_[static_cast<std::size_t>(p)];
  return pad.work(pad.compression(u(pad_eq_[static_cast<std::size_t>(p)])));
}

double DropProblem::strain_energy(const Vector& u) const {
  const SparseMatrix& k = system_->stiffness_lower();
  // uᵀ K u from the lower triangle: 2 * sum of off-diagonal products + diagonal ones, of the
  // displacements less their least-squares rigid-body motion (which strains nothing): a drop
  // moves the structure far more than it deforms it, and ½ uᵀ K u of the whole motion is the
  // small difference of large terms (on M37, 1e-12 of the initial energy in round-off; on a
  // random plate in free flight, spinning, 3e-12).
  Vector d = u;
  if (rigid_.cols() > 0) d -= rigid_ * rigid_qr_.solve(u);
  double s = 0;
  for (int j = 0; j < k.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(k, j); it; ++it)
      s += (it.row() == j ? 1.0 : 2.0) * it.value() * d(it.row()) * d(j);
  return 0.5 * s;
}

void DropProblem::pad_tangents(Vector& kt) const {
  kt.setZero(n1_);
  for (std::size_t p = 0; p < pads_.size(); ++p)
    if (pad_eq_[p] < n1_) kt(pad_eq_[p]) += pads_[p].tangent();
}

void DropProblem::apply_condensed(const double* x, double* y) {
  const PartitionedMatrix& b = cs_->blocks();
  multiply_transposed(b.k11, x, y);
  if (n2_ == 0) return;
  cg_t2_.resize(n2_);
  multiply_transposed(b.k12, x, cg_t2_.data());  // K21 x
  massless_factor().solve(cg_t2_.data(), cg_t2_.data());
  multiply_transposed(b.k21, cg_t2_.data(), y, -1.0, 1.0);
}

DropProblem::NewtonCoefficients DropProblem::newton_coefficients(double gamma) const {
  return {1 + gamma * alpha_, gamma * beta_ + gamma * gamma};
}

void DropProblem::newton_solution(double gamma, const double* b, const double* xv, double* x) const {
  for (int i = 0; i < n1_; ++i) {
    x[n1_ + i] = xv[i];
    x[i] = b[i] + gamma * xv[i];
  }
  for (int k = 2 * n1_; k < size(); ++k) x[k] = b[k];  // the energy states have no Jacobian
}

double DropProblem::newton_condition_bound(double gamma) const {
  const auto [a, c] = newton_coefficients(gamma);
  double kt_max = 0;
  for (std::size_t p = 0; p < pads_.size(); ++p)
    if (pad_eq_[p] < n1_) kt_max = std::max(kt_max, pads_[p].tangent() / m_(pad_eq_[p]));
  return 1 + (c * gershgorin_k_ + gamma * gershgorin_c_ + gamma * gamma * kt_max) / a;
}

void DropProblem::iterative_rhs(double gamma, const double* b) {
  const Eigen::Map<const Vector> bq(b, n1_), bv(b + n1_, n1_);
  // S x_v = M b_v - gamma (K* + Kt) b_q; the b_q part vanishes once Newton has met q' = v.
  cg_rhs_ = m_.cwiseProduct(bv);
  if (n1_ > 0 && bq.cwiseAbs().maxCoeff() > 0) {
    cg_x_.resize(n1_);
    apply_condensed(b, cg_x_.data());
    cg_rhs_ -= gamma * (cg_x_ + cg_kt_.cwiseProduct(bq));
  }
}

void DropProblem::apply_newton_operator(double gamma, const double* p, double* y) {
  const auto [a, c] = newton_coefficients(gamma);
  apply_condensed(p, y);
  const Eigen::Map<const Vector> pv(p, n1_);
  Eigen::Map<Vector> yv(y, n1_);
  // Rayleigh's beta K* is the pad-free one: with stiff massless pads it is a product of its own.
  if (beta_ != 0 && pads_stiffen_) {
    cs_->apply(p, cg_kv_.data());
    yv = gamma * gamma * yv + gamma * beta_ * cg_kv_;
  } else {
    yv *= c;
  }
  yv += (a * m_ + gamma * gamma * cg_kt_).cwiseProduct(pv);
  if (has_dashpots_) multiply_transposed(c_d_, p, y, gamma, 1.0);
}

bool DropProblem::newton_solve_iterative(double gamma, const double* b, double* x) {
  if (cg_iteration_bound(newton_condition_bound(gamma), kIterativeTolerance) > kIterativeMaxIterations) return false;
  pad_tangents(cg_kt_);
  cg_kv_.resize(n1_);
  iterative_rhs(gamma, b);
  const Vector inv_diag = (newton_coefficients(gamma).a * m_).cwiseInverse();
  auto apply = [&](const double* p, double* y) { apply_newton_operator(gamma, p, y); };
  const CgResult r = conjugate_gradient(apply, inv_diag, cg_rhs_, cg_x_, kIterativeTolerance, kIterativeMaxIterations + 4);
  cg_iterations_ += r.iterations;
  if (!r.converged) return false;
  newton_solution(gamma, b, cg_x_.data(), x);
  return true;
}

bool DropProblem::newton_setup(double gamma) {
  const auto [a, c] = newton_coefficients(gamma);
  SparseMatrix m = a * system_->mass_lower() + gamma * system_->damping_lower() + c * system_->stiffness_lower();
  m.makeCompressed();
  // Pads stiffen the massed DOF they sit on by their tangent dF/d(delta) (delta = -w).
  pad_tangents(newton_kt_);
  for (int i = 0; i < n1_; ++i)
    if (newton_kt_(i) != 0) m.coeffRef(i, i) += gamma * gamma * newton_kt_(i);
  for (int p : massless_pads_) {
    const int eq = pad_eq_[static_cast<std::size_t>(p)];
    const double kt = piece_[static_cast<std::size_t>(p)].second;
    if (kt != 0) m.coeffRef(eq, eq) += gamma * gamma * kt;
  }
  if (!newton_analyzed_) {
    newton_factor_.analyze(m);
    newton_analyzed_ = true;
  }
  gamma_ = gamma;
  return newton_factor_.factorize(m).ok();
}

void DropProblem::newton_solve(const double* b, double* x) {
  const PartitionedMatrix& blk = cs_->blocks();
  const double* bq = b;
  const double* bv = b + n1_;
  // r1 = M b_v - gamma K11 b_q;  r2 = -gamma K21 b_q
  multiply_transposed(blk.k11, bq, newton_rhs_.data(), -gamma_, 0.0);
  for (int i = 0; i < n1_; ++i) newton_rhs_(i) += m_(i) * bv[i] - gamma_ * newton_kt_(i) * bq[i];
  if (n2_ > 0) multiply_transposed(blk.k12, bq, newton_rhs_.data() + n1_, -gamma_, 0.0);
  newton_factor_.solve(newton_rhs_.data(), newton_rhs_.data());
  newton_solution(gamma_, b, newton_rhs_.data(), x);
}

}  // namespace dropgrid
