#include "core/drop/drop_simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.hpp"
#include "elements/grid_member.hpp"

namespace dropgrid {

std::vector<std::string> history_columns(const Model& model) {
  std::vector<std::string> c;
  for (int n : model.output_nodes) {
    const std::string id = std::to_string(model.nodes[static_cast<std::size_t>(n)].id);
    c.push_back("w_" + id);
    c.push_back("v_" + id);
    c.push_back("a_" + id);
  }
  for (const Cushion& p : model.cushions) {
    const std::string id = std::to_string(model.nodes[static_cast<std::size_t>(p.node)].id);
    c.push_back("cushion_force_" + id);
    c.push_back("cushion_crush_" + id);
  }
  return c;
}

namespace {

// Everything the run tracks between outputs.
class Tracker {
 public:
  Tracker(DropProblem& problem) : p_(problem), model_(problem.system().model()), dofs_(problem.system().dofs()) {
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

  // The structure at the last full sample that made a history row.
  Snapshot snapshot(double t, long row) const {
    return {t, row, p_.last_kinematics(), end_forces_, pad_force_, pad_crush_};
  }

  // Full sample: output nodes, pads and members at (y, ydot); optionally a history row.
  void sample(const double* y, const double* ydot, std::vector<double>* row) {
    const Kinematics& k = p_.kinematics(y, ydot);
    update_nodes(k.u, k.v, k.a, row);
    for (std::size_t i = 0; i < pads_.size(); ++i) {
      const double w = k.u(p_.pad_equation(static_cast<int>(i)));
      const CushionPad& pad = p_.pads()[i];
      const double crush = pad.crush(w);
      pads_[i].max_crush = std::max(pads_[i].max_crush, crush);
      if (row) {
        pad_force_[i] = p_.pad_force(static_cast<int>(i), w);
        pad_crush_[i] = crush;
        row->push_back(pad_force_[i]);
        row->push_back(crush);
      }
    }
    for (std::size_t i = 0; i < members_.size(); ++i) {
      const GridMember& m = *member_elements_[i];
      ElementVector ue(6);
      const auto dofs = m.dofs();
      for (int j = 0; j < 6; ++j) {
        const int eq = dofs_.index(dofs[j].node, dofs[j].dof);
        ue(j) = eq >= 0 ? k.u(eq) : 0.0;
      }
      const MemberEndForces f = m.end_forces(ue);
      end_forces_[i] = f;
      members_[i].max_moment = std::max(members_[i].max_moment, f.max_abs_moment());
      members_[i].max_torque = std::max(members_[i].max_torque, f.max_abs_torque());
    }
    last_u_ = k.u;
  }

  // Peaks of massed output nodes inside a step, from their values at its start (0), middle (m)
  // and end (1): the vertex of the parabola through the three samples when it lies inside the
  // step. Its error is O((omega h)^3) of the amplitude, where the middle sample alone misses a
  // peak by up to (omega h)^2 / 32.
  void peaks_in_step(const double* y0, const double* yd0, const double* ym, const double* ydm, const double* y1,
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
  }

  void on_event(const PadEvent& e, int pad) {
    if (e.to == PadState::bottomed) pads_[static_cast<std::size_t>(pad)].bottomed = true;
  }

  std::vector<NodePeaks> nodes_;
  std::vector<PadSummary> pads_;
  std::vector<MemberPeaks> members_;
  Vector last_u_;
  std::vector<MemberEndForces> end_forces_;  // at the last sample
  std::vector<double> pad_force_, pad_crush_;  // at the last history row

 private:
  // Extreme value of the parabola through (-1, f0), (0, fm), (1, f1) on [-1, 1]; fm when its
  // vertex lies outside.
  static double vertex(double f0, double fm, double f1) {
    const double curvature = f0 - 2 * fm + f1;
    if (curvature == 0) return fm;
    const double s = (f0 - f1) / (2 * curvature);
    if (!(std::abs(s) < 1)) return fm;
    return fm + 0.5 * s * (f1 - f0) + 0.5 * s * s * curvature;
  }
  void peak(NodePeaks& n, double w, double a) {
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
  void update_nodes(const Vector& u, const Vector& v, const Vector& a, std::vector<double>* row) {
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const int eq = dofs_.index(model_.output_nodes[i], Dof::w);
      const double w = eq >= 0 ? u(eq) : 0.0, vv = eq >= 0 ? v(eq) : 0.0, aa = eq >= 0 ? a(eq) : 0.0;
      peak(nodes_[i], w, aa);
      if (row) {
        row->push_back(w);
        row->push_back(vv);
        row->push_back(aa);
      }
    }
    started_ = true;
  }

  DropProblem& p_;
  const Model& model_;
  const DofMap& dofs_;
  std::vector<const GridMember*> member_elements_;
  bool started_ = false;
};

int pad_index_of(const DropProblem& p, int node_id) {
  for (std::size_t i = 0; i < p.pads().size(); ++i)
    if (p.pads()[i].node_id() == node_id) return static_cast<int>(i);
  return -1;
}

}  // namespace

DropResult simulate(DropProblem& problem, const DropObserver& observer) {
  const auto wall_start = std::chrono::steady_clock::now();
  const Model& model = problem.system().model();
  const Analysis& an = model.analysis;
  DropResult result;
  Tracker track(problem);

  std::vector<PadEvent> events;
  Vector y = problem.start(events);
  auto report = [&](const PadEvent& e) {
    ++result.events_count;
    track.on_event(e, pad_index_of(problem, e.node_id));
    if (observer.event) observer.event(e);
  };
  for (const PadEvent& e : events) report(e);

  const int n = problem.size();
  Vector ydot(n), ys(n), yds(n), y0(n), yd0(n);
  std::vector<double> row;
  long row_index = 0;
  auto emit = [&](double t, const double* yy, const double* yd) {
    row.clear();
    track.sample(yy, yd, &row);
    if (observer.row) observer.row(t, row);
    if (observer.snapshot && row_index % std::max(1L, observer.snapshot_every) == 0)
      observer.snapshot(track.snapshot(t, row_index));
    ++row_index;
  };

  const double interval = an.output_interval;
  const long last_row = static_cast<long>(std::floor(an.t_end / interval * (1 + 1e-12)));
  auto row_time = [&](long k) { return k == last_row && std::abs(k * interval - an.t_end) < 1e-9 * an.t_end ? an.t_end : k * interval; };
  const double eps_t = 1e-12 * an.t_end;

  problem.rhs(0.0, y.data(), ydot.data());
  emit(0.0, y.data(), ydot.data());
  long next_row = 1;

  IntegratorOptions io;
  io.method = an.integrator;
  io.rtol = an.rtol;
  io.atol = an.atol;
  io.h = an.h;
  io.t_stop = an.t_end;
  io.max_steps = an.max_steps;
  io.iterative_newton = an.newton_solver == NewtonSolver::automatic;
  TimeIntegrator integ(problem, io, 0.0, y);
  // analysis.event_window: stops found within the window after a first one are applied together
  // at its end (one restart instead of one each); until then the pads keep their state. A window
  // that ends inside the step already taken cannot be stopped at: its stop is applied at once.
  std::vector<int> pending(static_cast<std::size_t>(problem.root_count()), 0);
  bool has_pending = false;
  double t = 0;
  try {
    while (t < an.t_end - eps_t) {
      const double t_prev = t;
      y0 = y;
      yd0 = ydot;
      const StepResult r = integ.step(t, y);
      // The roots to apply at t: all of them, or with a window, the stops only at its end.
      std::vector<int> found;
      if (r == StepResult::root) {
        found = integ.roots_found();
        if (an.event_window > 0) {
          bool stops = false, other = false;
          for (std::size_t k = 0; k < found.size(); ++k)
            if (found[k] > 0) (problem.stop_root(static_cast<int>(k)) ? stops : other) = true;
          // Only stops, and a window that can still be stopped at: they wait.
          if (stops && !other && (has_pending || t + an.event_window > integ.internal_time())) {
            for (std::size_t k = 0; k < found.size(); ++k)
              if (found[k] > 0) pending[k] = 1;
            if (!has_pending) integ.set_stop_time(t + an.event_window);
            has_pending = true;
            found.clear();
          }
        }
      } else if (r == StepResult::stop && has_pending) {
        found.assign(pending.size(), 0);
      }
      if (!found.empty() && has_pending) {  // the window ends here
        for (std::size_t k = 0; k < found.size(); ++k) found[k] = std::max(found[k], pending[k]);
        std::fill(pending.begin(), pending.end(), 0);
        has_pending = false;
        integ.set_stop_time(an.t_end);
      }
      const bool change = !found.empty();
      // Rows strictly inside the step (and at its end unless an event happens there).
      while (next_row <= last_row && row_time(next_row) <= t + eps_t) {
        const double tr = row_time(next_row);
        if (change && tr >= t - eps_t) break;  // shown after the event
        const double te = std::clamp(tr, t_prev, t);  // a fixed step's end may miss tr by rounding
        integ.dense(te, 0, ys);
        integ.dense(te, 1, yds);
        emit(tr, ys.data(), yds.data());
        ++next_row;
      }
      // Peaks inside the step (the interpolant's derivative is not used inside steps so short
      // that its differences would be rounding) and at its end.
      integ.dense(t, 1, ydot);
      if (t - t_prev > 1e-6 * interval) {
        const double tm = 0.5 * (t_prev + t);
        integ.dense(tm, 0, ys);
        integ.dense(tm, 1, yds);
        track.peaks_in_step(y0.data(), yd0.data(), ys.data(), yds.data(), y.data(), ydot.data());
      }
      track.sample(y.data(), ydot.data(), nullptr);

      if (observer.step) observer.step(t);
      if (change) {
        const std::vector<PadEvent> changes = problem.handle_roots(t, y.data(), found.data());
        for (const PadEvent& e : changes) report(e);
        integ.reinit(t, y);
        ++result.restarts;
        problem.rhs(t, y.data(), ydot.data());
        track.sample(y.data(), ydot.data(), nullptr);  // the state just after the event
        while (next_row <= last_row && row_time(next_row) <= t + eps_t) {
          emit(row_time(next_row), y.data(), ydot.data());
          ++next_row;
        }
      }
    }
  } catch (const SolverError& e) {
    result.complete = false;
    result.failure = "at t = " + std::to_string(t) + " s: " + e.what();
  }
  result.t_reached = t;
  result.stats = integ.stats();
  result.stats.linear_iterations = problem.cg_iterations();

  // Energy balance at the end (or where the run stopped).
  problem.rhs(t, y.data(), ydot.data());
  track.sample(y.data(), ydot.data(), nullptr);
  EnergySummary& en = result.energy;
  en.initial = problem.initial_kinetic_energy();
  en.kinetic = problem.kinetic_energy(y.data());
  en.strain = problem.strain_energy(track.last_u_);
  en.external_work = y(problem.external_work_index());
  en.damping = y(problem.damping_index());
  for (std::size_t i = 0; i < track.pads_.size(); ++i) {
    track.pads_[i].energy = y(problem.pad_energy_index(static_cast<int>(i)));
    en.cushion += track.pads_[i].energy;
  }
  const double divisor = en.initial > 0 ? en.initial : std::abs(en.external_work);
  const double imbalance = en.initial + en.external_work - en.kinetic - en.strain - en.cushion - en.damping;
  en.balance_error = divisor > 0 ? std::abs(imbalance) / divisor : std::abs(imbalance);

  for (std::size_t i = 0; i < track.pads_.size(); ++i) track.pads_[i].stop_time = problem.pads()[i].stop_time();
  result.nodes = track.nodes_;
  result.pads = track.pads_;
  result.members = track.members_;
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace dropgrid
