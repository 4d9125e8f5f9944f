#include "core/drop/run_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/ode/regula_falsi.hpp"

namespace dropgrid {
namespace {

// Extreme value of the parabola through (-1, f0), (0, fm), (1, f1) on [-1, 1]; fm when its
// vertex lies outside. Its error is O((omega h)^3) of the amplitude, where the middle sample
// alone misses a peak by up to (omega h)^2 / 32.
double vertex(double f0, double fm, double f1) {
  const double curvature = f0 - 2 * fm + f1;
  if (curvature == 0) return fm;
  const double s = (f0 - f1) / (2 * curvature);
  if (!(std::abs(s) < 1)) return fm;
  return fm + 0.5 * s * (f1 - f0) + 0.5 * s * s * curvature;
}

}  // namespace

std::vector<std::size_t> members_by_margin(const std::vector<MemberPeaks>& members) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < members.size(); ++i)
    if (members[i].margin) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return *members[a].margin < *members[b].margin; });
  return order;
}

RunTracker::RunTracker(DropProblem& problem)
    : p_(problem), model_(problem.system().model()), dofs_(problem.system().dofs()) {
  for (int n : model_.output_nodes) nodes_.push_back({model_.nodes[static_cast<std::size_t>(n)].id, 0, 0, 0, 0, std::nullopt, std::nullopt});
  for (std::size_t i = 0; i < model_.cushions.size(); ++i) pads_.push_back({p_.pads()[i].node_id(), 0, std::nullopt, false, 0});
  for (const Member& m : model_.members)
    members_.push_back({model_.nodes[static_cast<std::size_t>(m.a)].id, model_.nodes[static_cast<std::size_t>(m.b)].id, 0, 0});
  const ElementList& els = p_.system().elements();
  for (std::size_t i = 0; i < model_.members.size(); ++i) member_elements_.push_back(static_cast<const GridMember*>(els[i].get()));
  end_forces_.resize(members_.size());
  for (const Member& m : model_.members) member_stress_.push_back(stress_moduli(model_, m));
  // The quantities of exact_peaks_in_step as columns over the DOFs: each output node's w, each
  // pad's w, each member's end moments and torque.
  std::vector<Eigen::Triplet<double, int>> entries;
  int nq = 0;
  for (int n : model_.output_nodes) {
    const int eq = dofs_.index(n, Dof::w);
    node_q_.push_back(eq >= 0 ? nq : -1);
    if (eq >= 0) entries.emplace_back(eq, nq++, 1.0);
  }
  for (std::size_t i = 0; i < pads_.size(); ++i) {
    pad_q_.push_back(nq);
    entries.emplace_back(p_.pad_equation(static_cast<int>(i)), nq++, 1.0);
  }
  // A member's end moments (a, b) and torque (a) over its end DOFs: end_forces is linear, so
  // its response to each unit end displacement is a column.
  for (const GridMember* m : member_elements_) {
    std::array<int, 3> q{-1, -1, -1};
    const auto dofs = m->dofs();
    for (int j = 0; j < 6; ++j) {
      const int eq = dofs_.index(dofs[static_cast<std::size_t>(j)].node, dofs[static_cast<std::size_t>(j)].dof);
      if (eq < 0) continue;
      ElementVector unit = ElementVector::Zero(6);
      unit(j) = 1;
      const MemberEndForces f = m->end_forces(unit);
      const double rows[3] = {f.moment_a, f.moment_b, f.torque_a};
      for (int row = 0; row < 3; ++row) {
        if (rows[row] == 0) continue;
        int& column = q[static_cast<std::size_t>(row)];
        if (column < 0) column = nq++;
        entries.emplace_back(eq, column, rows[row]);
      }
    }
    member_q_.push_back(q);
  }
  quantity_rows_.resize(dofs_.n_active(), nq);
  quantity_rows_.setFromTriplets(entries.begin(), entries.end());
  for (const auto& e : entries) needs_massless_ = needs_massless_ || e.row() >= p_.n1();
  pad_force_.assign(pads_.size(), 0.0);
  pad_crush_.assign(pads_.size(), 0.0);
}

Snapshot RunTracker::snapshot(double t, long row) const {
  return {t, row, *last_kinematics_, end_forces_, pad_force_, pad_crush_};
}

void RunTracker::sample(double t, const double* y, const double* ydot, std::vector<double>* row) {
  sample_kinematics(t, p_.kinematics(y, ydot), row);
}

void RunTracker::begin_exact_step(const Eigen::MatrixXd& q1, double tm) {
  q1_series_ = &q1;
  series_tm_ = tm;
  q2_made_ = false;
}

const Eigen::MatrixXd& RunTracker::massless_step_series() {
  if (!q2_made_) {
    p_.massless_series(*q1_series_, q2_series_);
    q2_made_ = true;
  }
  return q2_series_;
}

void RunTracker::sample_series(double t, std::vector<double>* row) {
  const double s = t - series_tm_;
  Kinematics& k = series_kinematics_;
  const int n1 = p_.n1(), n = dofs_.n_active();
  k.u.resize(n);
  k.v.resize(n);
  k.a.resize(n);
  // Horner's scheme for the value and its first two derivatives (a = 2 d2), a column (one
  // power of s) at a time over all rows.
  auto horner = [s](const Eigen::MatrixXd& q, double* __restrict u, double* __restrict v, double* __restrict a) {
    const Eigen::Index rows = q.rows();
    std::fill(u, u + rows, 0.0);
    std::fill(v, v + rows, 0.0);
    std::fill(a, a + rows, 0.0);
    for (Eigen::Index j = q.cols(); j-- > 0;) {
      const double* c = q.data() + j * rows;
      for (Eigen::Index e = 0; e < rows; ++e) {
        a[e] = a[e] * s + v[e];
        v[e] = v[e] * s + u[e];
        u[e] = u[e] * s + c[e];
      }
    }
    for (Eigen::Index e = 0; e < rows; ++e) a[e] *= 2;
  };
  horner(*q1_series_, k.u.data(), k.v.data(), k.a.data());
  if (n > n1) horner(massless_step_series(), k.u.data() + n1, k.v.data() + n1, k.a.data() + n1);
  sample_kinematics(t, k, row);
}

void RunTracker::sample_kinematics(double t, const Kinematics& k, std::vector<double>* row) {
  last_kinematics_ = &k;
  sample_nodes(k, row);
  sample_pads(k, row);
  if (row && model_.output_rotations)
    for (int n : model_.output_nodes)
      for (Dof d : {Dof::rx, Dof::ry}) {
        const int eq = dofs_.index(n, d);
        row->push_back(eq >= 0 ? k.u(eq) : 0.0);
      }
  sample_members(t, k.u, true);
  last_u_ = k.u;
}

void RunTracker::note_largest_moment(double t) {
  int best = -1;
  double largest = shape_.moment;
  for (std::size_t i = 0; i < end_forces_.size(); ++i)
    if (const double m = end_forces_[i].max_abs_moment(); m > largest) {
      largest = m;
      best = static_cast<int>(i);
    }
  if (best < 0) return;
  shape_.t = t;
  shape_.member = best;
  shape_.moment = largest;
  shape_.w.resize(model_.nodes.size());
  for (std::size_t n = 0; n < model_.nodes.size(); ++n) {
    const int eq = dofs_.index(static_cast<int>(n), Dof::w);
    shape_.w[n] = eq >= 0 ? last_u_(eq) : 0.0;
  }
}

void RunTracker::sample_nodes(const Kinematics& k, std::vector<double>* row) {
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const int eq = dofs_.index(model_.output_nodes[i], Dof::w);
    const double w = eq >= 0 ? k.u(eq) : 0.0, v = eq >= 0 ? k.v(eq) : 0.0, a = eq >= 0 ? k.a(eq) : 0.0;
    peak(nodes_[i], w, a);
    if (row) {
      row->push_back(w);
      row->push_back(v);
      row->push_back(a);
    }
  }
  started_ = true;
}

void RunTracker::sample_pads(const Kinematics& k, std::vector<double>* row) {
  for (std::size_t i = 0; i < pads_.size(); ++i) {
    const double w = k.u(p_.pad_equation(static_cast<int>(i)));
    const double crush = p_.pads()[i].crush(w);
    pads_[i].max_crush = std::max(pads_[i].max_crush, crush);
    if (row) {
      pad_force_[i] = p_.pad_force(static_cast<int>(i), w);
      pad_crush_[i] = crush;
      row->push_back(pad_force_[i]);
      row->push_back(crush);
    }
  }
}

void RunTracker::stress(std::size_t i, double t, double moment_a, double moment_b, double torque) {
  const StressModuli& map = member_stress_[i];
  const double s = member_stress(map, moment_a, moment_b, torque);
  MemberPeaks& p = members_[i];
  if (!p.max_stress || s > *p.max_stress) {
    p.max_stress = s;
    p.max_stress_time = t;
  }
  if (map.yield > 0 && !p.first_yield_time && s >= map.yield) p.first_yield_time = t;
}

void RunTracker::sample_members(double t, const Vector& u, bool store) {
  ElementVector ue(6);
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const GridMember& m = *member_elements_[i];
    const auto dofs = m.dofs();
    for (int j = 0; j < 6; ++j) {
      const int eq = dofs_.index(dofs[j].node, dofs[j].dof);
      ue(j) = eq >= 0 ? u(eq) : 0.0;
    }
    const MemberEndForces f = m.end_forces(ue);
    if (store) end_forces_[i] = f;
    members_[i].max_moment = std::max(members_[i].max_moment, f.max_abs_moment());
    members_[i].max_torque = std::max(members_[i].max_torque, f.max_abs_torque());
    if (member_stress_[i].any()) stress(i, t, f.moment_a, f.moment_b, f.torque_a);
  }
}

void RunTracker::peaks_in_step(const double* y0, const double* yd0, const double* ym, const double* ydm, const double* y1,
                               const double* yd1) {
  const int n1 = p_.n1();
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const int eq = dofs_.index(model_.output_nodes[i], Dof::w);
    if (eq < 0 || eq >= n1) continue;
    const double w = vertex(y0[eq], ym[eq], y1[eq]);
    const double a = vertex(yd0[n1 + eq], ydm[n1 + eq], yd1[n1 + eq]);
    peak(nodes_[i], ym[eq], ydm[n1 + eq]);
    peak(nodes_[i], w, a);
  }
  // The pads' largest crush inside the step (the state does not change inside a step: events are
  // at step ends). On massless nodes the displacements come from one solve of three columns.
  bool massless_pads = false;
  for (std::size_t i = 0; i < pads_.size(); ++i) {
    const int eq = p_.pad_equation(static_cast<int>(i));
    if (eq >= n1) {
      massless_pads = true;
      continue;
    }
    const CushionPad& pad = p_.pads()[i];
    pads_[i].max_crush = std::max({pads_[i].max_crush, pad.crush(ym[eq]), pad.crush(vertex(y0[eq], ym[eq], y1[eq]))});
  }
  if (!massless_pads) return;
  const double* states[3] = {y0, ym, y1};
  p_.massless_displacements(states, 3, q2_steps_);
  for (std::size_t i = 0; i < pads_.size(); ++i) {
    const int e2 = p_.pad_equation(static_cast<int>(i)) - n1;
    if (e2 < 0) continue;
    const CushionPad& pad = p_.pads()[i];
    const double w0 = q2_steps_(e2, 0), wm = q2_steps_(e2, 1), w1 = q2_steps_(e2, 2);
    pads_[i].max_crush = std::max({pads_[i].max_crush, pad.crush(wm), pad.crush(vertex(w0, wm, w1))});
  }
}

namespace {

// One quantity's motion over a step as its Taylor polynomial about tm, x(tm + s) = sum_j c_j
// s^j (a column of RunTracker's series of the quantities).
struct SeriesView {
  double tm = 0;
  const double* c = nullptr;
  int n = 0;
  /// The value and its first three derivatives at t (out[0..3]), by one Horner pass.
  void at(double t, double* out) const {
    const double s = t - tm;
    double d0 = 0, d1 = 0, d2 = 0, d3 = 0;
    for (int j = n; j-- > 0;) {
      d3 = d3 * s + d2;
      d2 = d2 * s + d1;
      d1 = d1 * s + d0;
      d0 = d0 * s + c[j];
    }
    out[0] = d0;
    out[1] = d1;
    out[2] = 2 * d2;
    out[3] = 6 * d3;
  }
};

// Where derivative k (1 or 3) of series x changes sign inside [a, b], whose ends have the
// opposite signs fa, fb of it: regula falsi (Illinois) to tol; s gets x's motion there.
double sign_change(const SeriesView& x, int k, double a, double fa, double b, double fb, double tol, double* s) {
  const double sign = fa < 0 ? 1.0 : -1.0;  // rising through zero
  const double t = illinois(
      [&](double u) {
        x.at(u, s);
        return sign * s[k];
      },
      a, sign * fa, b, sign * fb, tol, 100);
  x.at(t, s);
  return t;
}

// Calls at(t, s) with the time and x's motion at the step's end t1 (where a value that moves
// one way through the step peaks), and at every zero inside [t0, t1] of each derivative k of
// turns[0 .. count) (1: the velocity, 3: the jerk), looked for between the ends and the middle:
// a step is at most a quarter of the fastest period, so each half holds one turn of it at most.
template <class At>
void scan(const SeriesView& x, const int* turns, int count, double t0, double t1, double tol, At at) {
  const double times[3] = {t0, 0.5 * (t0 + t1), t1};
  double ends[3][4], s[4];
  x.at(t1, ends[2]);
  at(t1, ends[2]);
  if (count == 0) return;
  for (int h = 0; h < 2; ++h) x.at(times[h], ends[h]);
  for (int i = 0; i < count; ++i) {
    const int k = turns[i];
    for (int h = 0; h < 2; ++h) {
      const double fa = ends[h][k], fb = ends[h + 1][k];
      if (!((fa < 0 && fb > 0) || (fa > 0 && fb < 0))) continue;
      const double t = sign_change(x, k, times[h], fa, times[h + 1], fb, tol, s);
      at(t, s);
    }
  }
}

}  // namespace

void RunTracker::quantity_series() {
  const Eigen::MatrixXd& q1 = *q1_series_;
  const int n1 = p_.n1();
  const auto terms = q1.cols();
  // The DOFs' series as columns (a DOF's coefficients contiguous), the massless ones' only
  // where a quantity needs them.
  dof_series_.resize(terms, dofs_.n_active());
  dof_series_.leftCols(n1) = q1.transpose();
  if (needs_massless_) dof_series_.rightCols(dofs_.n_active() - n1) = massless_step_series().transpose();
  quantity_series_.resize(terms, quantity_rows_.cols());
  for (Eigen::Index q = 0; q < quantity_rows_.cols(); ++q) {
    double* out = quantity_series_.col(q).data();
    std::fill(out, out + terms, 0.0);
    for (SparseMatrix::InnerIterator it(quantity_rows_, q); it; ++it) {
      const double* src = dof_series_.col(it.row()).data();
      const double a = it.value();
      for (Eigen::Index j = 0; j < terms; ++j) out[j] += a * src[j];
    }
  }
}

void RunTracker::exact_peaks_in_step(double t0, double t1) {
  const double tm = series_tm_;
  // The series are about tm, which may be another point than the step's middle (the
  // integrator's step, which an event cut short): their bounds are taken over the farther end.
  const double r = std::max(t1 - tm, tm - t0);
  // An extremum's value is flat in time: located to 1e-7 of the step (a quarter of a period at
  // most), it is off by ~(omega 1e-7 h)² / 2 ~ 1e-14 of the motion.
  const double tol = 1e-7 * (t1 - t0);
  quantity_series();
  const auto terms = static_cast<int>(quantity_series_.rows());
  // Bounds of a value and its first three derivatives (k = 0 .. 3) within r of the middle:
  // their values there, k! c_k, and how far each can move from it, the sum over j > k of
  // j!/(j-k)! |c_j| r^(j-k) (the weights, the same for every quantity of the step).
  weights_.setZero(terms, 4);
  std::vector<double>& power = powers_;  // r^i
  power.resize(static_cast<std::size_t>(terms));
  power[0] = 1;
  for (std::size_t i = 1; i < power.size(); ++i) power[i] = power[i - 1] * r;
  for (int j = 1; j < terms; ++j)
    for (int k = 0; k < 4 && k < j; ++k) {
      double w = 1;
      for (int i = 0; i < k; ++i) w *= j - i;
      weights_(j, k) = w * power[static_cast<std::size_t>(j - k)];
    }
  struct Bounds {
    double middle[4], spread[4];
  };
  auto series_of = [&](int q) { return SeriesView{tm, quantity_series_.col(q).data(), terms}; };
  auto bounds_of = [&](int q) {
    Bounds b;
    const double* c = quantity_series_.col(q).data();
    const double factorial[4] = {1, 1, 2, 6};
    for (int k = 0; k < 4; ++k) b.middle[k] = k < terms ? factorial[k] * c[k] : 0.0;
    // The four sums in one pass (weights_(j, k) is 0 for j <= k): four independent chains.
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    for (int j = 1; j < terms; ++j) {
      const double a = std::abs(c[j]);
      const double* w = weights_.data() + 4 * j;
      s0 += a * w[0];
      s1 += a * w[1];
      s2 += a * w[2];
      s3 += a * w[3];
    }
    b.spread[0] = s0;
    b.spread[1] = s1;
    b.spread[2] = s2;
    b.spread[3] = s3;
    return b;
  };
  // Only where a value could pass its running peak inside the step (its series' bounds) are its
  // turning points looked for: after the first peaks, most steps look for none.
  auto may_turn = [](const Bounds& b, int k) { return !(std::abs(b.middle[k + 1]) > b.spread[k + 1]); };  // derivative k + 1 may change sign
  auto passes = [](const Bounds& b, int k, double lo, double hi) { return b.middle[k] - b.spread[k] < lo || b.middle[k] + b.spread[k] > hi; };
  // The step's end is looked at too (scan), wherever a value could pass its peak: the drop run
  // samples no step end.
  const double g = model_.gravity > 0 ? model_.gravity : 1.0;
  // Output nodes: w's extrema where v is zero, a's where the jerk is.
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (node_q_[i] < 0) continue;
    NodePeaks& node = nodes_[i];
    const SeriesView x = series_of(node_q_[i]);
    const Bounds b = bounds_of(node_q_[i]);
    const bool w_passes = passes(b, 0, node.min_w, node.max_w), a_passes = passes(b, 2, node.min_accel_g * g, node.peak_accel_g * g);
    auto at = [&](double, const double* s) { peak(node, s[0], s[2]); };
    int turns[2], count = 0;
    if (w_passes && may_turn(b, 0)) turns[count++] = 1;
    if (a_passes && may_turn(b, 2)) turns[count++] = 3;
    if (w_passes || a_passes) scan(x, turns, count, t0, t1, tol, at);
  }
  // Pads: the crush does not grow with w, so its largest is at w's smallest.
  for (std::size_t i = 0; i < pads_.size(); ++i) {
    const CushionPad& pad = p_.pads()[i];
    const Bounds b = bounds_of(pad_q_[i]);
    if (!(pad.crush(b.middle[0] - b.spread[0]) > pads_[i].max_crush)) continue;
    const SeriesView x = series_of(pad_q_[i]);
    auto at = [&](double, const double* s) { pads_[i].max_crush = std::max(pads_[i].max_crush, pad.crush(s[0])); };
    const int velocity = 1;
    scan(x, &velocity, may_turn(b, 0) ? 1 : 0, t0, t1, tol, at);
  }
  // Members: their end moments and torque are linear in the end displacements, so each is a
  // series too, and its extrema are where its own derivative is zero. A member's stress is
  // evaluated at the turning points of all three where it could pass its running peak.
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const std::array<int, 3>& q = member_q_[i];
    const StressModuli& moduli = member_stress_[i];
    const bool stressed = moduli.any();
    std::array<Bounds, 3> b{};
    double largest[3] = {0, 0, 0};
    for (int row = 0; row < 3; ++row)
      if (q[static_cast<std::size_t>(row)] >= 0) {
        b[static_cast<std::size_t>(row)] = bounds_of(q[static_cast<std::size_t>(row)]);
        largest[row] = std::abs(b[static_cast<std::size_t>(row)].middle[0]) + b[static_cast<std::size_t>(row)].spread[0];
      }
    const bool stress_may_pass = stressed && member_stress(moduli, largest[0], largest[1], largest[2]) > members_[i].max_stress.value_or(0.0);
    auto stress_at = [&](double t) {
      double v[3] = {0, 0, 0}, s[4];
      for (int row = 0; row < 3; ++row)
        if (q[static_cast<std::size_t>(row)] >= 0) {
          series_of(q[static_cast<std::size_t>(row)]).at(t, s);
          v[row] = s[0];
        }
      stress(i, t, v[0], v[1], v[2]);
    };
    for (int row = 0; row < 3; ++row) {
      if (q[static_cast<std::size_t>(row)] < 0) continue;
      double& peak_value = row < 2 ? members_[i].max_moment : members_[i].max_torque;
      const Bounds& br = b[static_cast<std::size_t>(row)];
      if (!passes(br, 0, -peak_value, peak_value) && !stress_may_pass) continue;
      const SeriesView x = series_of(q[static_cast<std::size_t>(row)]);
      auto at = [&](double t, const double* s) {
        peak_value = std::max(peak_value, std::abs(s[0]));
        if (stressed) stress_at(t);
      };
      const int rate = 1;
      scan(x, &rate, may_turn(br, 0) ? 1 : 0, t0, t1, tol, at);
    }
  }
}

void RunTracker::on_event(const PadEvent& e) {
  if (e.to != PadState::bottomed) return;
  for (PadSummary& p : pads_)
    if (p.node_id == e.node_id) p.bottomed = true;
}

void RunTracker::peak(NodePeaks& n, double w, double a) {
  const double ag = model_.gravity > 0 ? a / model_.gravity : a;
  if (!started_) {
    n.peak_accel_g = n.min_accel_g = ag;
    n.min_w = n.max_w = w;
    return;
  }
  n.peak_accel_g = std::max(n.peak_accel_g, ag);
  n.min_accel_g = std::min(n.min_accel_g, ag);
  n.min_w = std::min(n.min_w, w);
  n.max_w = std::max(n.max_w, w);
}

}  // namespace dropgrid
