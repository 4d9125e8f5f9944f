#include "core/drop/run_tracker.hpp"

#include <algorithm>
#include <limits>
#include <cmath>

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

RunTracker::RunTracker(DropProblem& problem)
    : p_(problem), model_(problem.system().model()), dofs_(problem.system().dofs()) {
  for (int n : model_.output_nodes) nodes_.push_back({model_.nodes[static_cast<std::size_t>(n)].id, 0, 0, 0, 0});
  for (std::size_t i = 0; i < model_.cushions.size(); ++i) pads_.push_back({p_.pads()[i].node_id(), 0, std::nullopt, false, 0});
  for (const Member& m : model_.members)
    members_.push_back({model_.nodes[static_cast<std::size_t>(m.a)].id, model_.nodes[static_cast<std::size_t>(m.b)].id, 0, 0});
  const ElementList& els = p_.system().elements();
  for (std::size_t i = 0; i < model_.members.size(); ++i) member_elements_.push_back(static_cast<const GridMember*>(els[i].get()));
  end_forces_.resize(members_.size());
  pad_force_.assign(pads_.size(), 0.0);
  pad_crush_.assign(pads_.size(), 0.0);
}

Snapshot RunTracker::snapshot(double t, long row) const {
  return {t, row, p_.last_kinematics(), end_forces_, pad_force_, pad_crush_};
}

void RunTracker::sample(const double* y, const double* ydot, std::vector<double>* row) {
  const Kinematics& k = p_.kinematics(y, ydot);
  sample_nodes(k, row);
  sample_pads(k, row);
  sample_members(k.u, true);
  last_u_ = k.u;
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

void RunTracker::sample_member_peaks(const double* y) {
  const int n1 = p_.n1();
  const double* states[1] = {y};
  p_.massless_displacements(states, 1, q2_steps_);
  member_u_.resize(n1 + q2_steps_.rows());
  member_u_.head(n1) = Eigen::Map<const Vector>(y, n1);
  member_u_.tail(q2_steps_.rows()) = q2_steps_.col(0);
  sample_members(member_u_, false);
}

void RunTracker::sample_members(const Vector& u, bool store) {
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

void RunTracker::exact_peaks_in_step(double t0, double t1,
                                     const std::function<void(int, const Vector*, MotionSeries&)>& series) {
  const int n1 = p_.n1();
  const double tm = 0.5 * (t0 + t1);
  // An extremum's value is flat in time: located to 1e-7 of the step (an eighth of a period at
  // most), it is off by ~(omega 1e-7 h)² / 2 < 1e-15 of the motion.
  const double tol = 1e-7 * (t1 - t0);
  // A DOF's w, v, a and jerk at t from its series over the step: massed DOF eq itself,
  // massless DOF e2 as c + g' q.
  struct Target {
    int eq;
    MotionSeries w;
  };
  auto at = [&](const Target& x, double t, double* s) { x.w.at(t, s); };
  // The state where component k (1: v, 3: jerk) crosses zero inside [a, b], whose ends have
  // opposite signs fa, fb of it (Illinois).
  auto crossing = [&](const Target& x, int k, double a, double fa, double b, double fb, double* s) {
    int side = 0;
    for (int iter = 0; iter < 100 && b - a > tol; ++iter) {
      double t = b - fb * (b - a) / (fb - fa);
      if (!(t > a && t < b)) t = 0.5 * (a + b);
      at(x, t, s);
      if ((s[k] > 0) == (fb > 0)) {
        b = t;
        fb = s[k];
        if (side == -1) fa *= 0.5;
        side = -1;
      } else {
        a = t;
        fa = s[k];
        if (side == 1) fb *= 0.5;
        side = 1;
      }
    }
    at(x, 0.5 * (a + b), s);
  };
  auto each_pad_on = [&](int eq, double w) {
    for (std::size_t i = 0; i < pads_.size(); ++i)
      if (p_.pad_equation(static_cast<int>(i)) == eq) pads_[i].max_crush = std::max(pads_[i].max_crush, p_.pads()[i].crush(w));
  };
  // Extrema of a DOF: of w where v (k = 1) crosses zero, of a where the jerk (k = 3) does.
  auto extrema = [&](const Target& x, NodePeaks* node) {
    double s0[4], sm[4], s1[4], s[4];
    at(x, t0, s0);
    at(x, tm, sm);
    at(x, t1, s1);
    const double* ends[3] = {s0, sm, s1};
    const double times[3] = {t0, tm, t1};
    for (int k : {1, 3}) {
      if (k == 3 && !node) continue;
      for (int h = 0; h < 2; ++h) {
        const double fa = ends[h][k], fb = ends[h + 1][k];
        if (!((fa < 0 && fb > 0) || (fa > 0 && fb < 0))) continue;
        crossing(x, k, times[h], fa, times[h + 1], fb, s);
        if (node) peak(*node, s[0], s[2]);
        if (k == 1) each_pad_on(x.eq, s[0]);
      }
    }
  };
  auto target = [&](int eq) {
    Target x{eq, {}};
    if (eq < n1) {
      series(eq, nullptr, x.w);
    } else {
      auto it = massless_rows_.find(eq);
      if (it == massless_rows_.end()) {
        it = massless_rows_.emplace(eq, std::pair<Vector, double>()).first;
        p_.massless_row(eq - n1, it->second.first, it->second.second);
      }
      series(-1, &it->second.first, x.w);
      x.w.c[0] += it->second.second;
    }
    return x;
  };
  std::vector<char> done(static_cast<std::size_t>(p_.system().dofs().n_active()), 0);
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const int eq = dofs_.index(model_.output_nodes[i], Dof::w);
    if (eq < 0) continue;
    extrema(target(eq), &nodes_[i]);
    done[static_cast<std::size_t>(eq)] = 1;
  }
  for (std::size_t i = 0; i < pads_.size(); ++i) {
    const int eq = p_.pad_equation(static_cast<int>(i));
    if (done[static_cast<std::size_t>(eq)]) continue;
    extrema(target(eq), nullptr);
    done[static_cast<std::size_t>(eq)] = 1;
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
