#include "core/drop/drop_simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "core/drop/event_window.hpp"
#include "core/number_text.hpp"
#include "core/drop/integration_limits.hpp"
#include "core/error.hpp"
#include "core/ode/exact_integrator.hpp"
#include "core/ode/regula_falsi.hpp"

namespace dropgrid {

std::vector<std::string> member_columns(const Model& model) {
  std::vector<std::string> c;
  for (int i : model.output_members) {
    const Member& e = model.members[static_cast<std::size_t>(i)];
    const std::string ab = std::to_string(model.nodes[static_cast<std::size_t>(e.a)].id) + "_" +
                           std::to_string(model.nodes[static_cast<std::size_t>(e.b)].id);
    c.push_back("moment_a_" + ab);
    c.push_back("moment_b_" + ab);
    c.push_back("torque_" + ab);
  }
  return c;
}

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
  if (model.output_rotations)
    for (int n : model.output_nodes) {
      const std::string id = std::to_string(model.nodes[static_cast<std::size_t>(n)].id);
      c.push_back("rx_" + id);
      c.push_back("ry_" + id);
    }
  return c;
}

namespace {


// The history rows' times: exact multiples of the output interval, the last one t_end.
class RowClock {
 public:
  explicit RowClock(const Analysis& an)
      : interval_(an.output_interval), t_end_(an.t_end),
        last_(static_cast<long>(std::floor(an.t_end / an.output_interval * (1 + 1e-12)))) {}
  /// Whether a row is due at or before t.
  bool due(double t, double eps) const { return next_ <= last_ && time() <= t + eps; }
  double time() const {
    return next_ == last_ && std::abs(next_ * interval_ - t_end_) < 1e-9 * t_end_ ? t_end_ : next_ * interval_;
  }
  long index() const { return next_; }
  void advance() { ++next_; }

 private:
  double interval_, t_end_;
  long last_;
  long next_ = 0;
};

IntegratorOptions integrator_options(const Analysis& an) {
  IntegratorOptions io;
  io.method = an.integrator;
  io.rtol = an.rtol;
  io.atol = an.atol;
  if (an.integrator == Integrator::rk4) io.h = an.h;  // the contract's h is rk4's step only
  io.t_stop = an.t_end;
  // exact: a piece that does not oscillate (free flight) still looks at its roots once per row.
  if (an.integrator == Integrator::exact) io.max_step = an.output_interval;
  io.max_steps = an.max_steps;
  io.iterative_newton = an.newton_solver == NewtonSolver::automatic;
  return io;
}

// The model's analysis with its integrator as chosen (auto resolved).
Analysis analysis_to_run(DropProblem& problem) {
  Analysis an = problem.system().model().analysis;
  an.integrator = problem.integrator_choice().method;
  return an;
}

// One drop run, from impact to t_end: each part of the loop a named piece.
class DropRun {
 public:
  DropRun(DropProblem& problem, const DropObserver& observer)
      : problem_(problem), observer_(observer), an_(analysis_to_run(problem)), track_(problem), clock_(an_),
        eps_t_(1e-12 * an_.t_end) {}

  DropResult run() {
    const auto wall_start = std::chrono::steady_clock::now();
    check_integration_settings(problem_);
    result_.integrator = problem_.integrator_choice();
    start();
    std::unique_ptr<Stepper> stepper;
    try {
      stepper = make_stepper();
      EventWindow window(problem_, *stepper, an_.event_window, an_.t_end);
      while (t_ < an_.t_end - eps_t_) {
        advance(*stepper, window);
        if (observer_.stop && observer_.stop()) {
          result_.complete = false;
          result_.interrupted = true;
          result_.failure = "interrupted at t = " + std::to_string(t_) + " s";
          break;
        }
      }
      result_.stops_delayed = window.delayed();
      result_.stop_groups = window.groups();
      result_.largest_stop_delay = window.largest_delay();
    } catch (const SolverError& e) {
      result_.complete = false;
      result_.failure = "at t = " + std::to_string(t_) + " s: " + e.what();
    }
    result_.t_reached = t_;
    if (stepper) result_.stats = stepper->stats();
    result_.stats.linear_iterations = problem_.cg_iterations();
    finish();
    result_.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return std::move(result_);
  }

 private:
  std::unique_ptr<Stepper> make_stepper() {
    if (an_.integrator == Integrator::exact) return std::make_unique<ExactIntegrator>(problem_, integrator_options(an_), 0.0, y_);
    return std::make_unique<TimeIntegrator>(problem_, integrator_options(an_), 0.0, y_);
  }

  // The state at t = 0, its events and the first history row.
  void start() {
    std::vector<PadEvent> events;
    y_ = problem_.start(events);
    for (const PadEvent& e : events) report(e);
    const int n = problem_.size();
    ydot_.resize(n);
    ys_.resize(n);
    yds_.resize(n);
    y0_.resize(n);
    yd0_.resize(n);
    problem_.rhs(0.0, y_.data(), ydot_.data());
    emit(0.0, y_.data(), ydot_.data());
  }

  // One integrator step: the rows inside it, its peaks, and the events at its end.
  void advance(Stepper& integ, EventWindow& window) {
    const double t_prev = t_;
    y0_ = y_;
    yd0_ = ydot_;
    const StepResult r = integ.step(t_, y_);
    if (!y_.allFinite())
      throw SolverError("the solution is no longer finite (NaN or infinite values): the integration is unstable");
    std::vector<int> found = window.roots_to_apply(r, t_);
    bool inside = r == StepResult::root;  // a root inside the step: t_hi brackets it
    double t_hi = inside ? integ.internal_time() : t_;
    if (found.empty() && r == StepResult::step && !integ.finds_grazes() && find_graze(integ, t_prev, found, t_hi)) inside = true;
    const bool change = !found.empty();
    const bool series = step_series(integ, t_prev) != nullptr;
    emit_rows_inside(integ, t_prev, change, series);
    sample_step(integ, t_prev, series);
    if (observer_.step) observer_.step(t_, integ.stats().steps);
    if (change) {
      g_end_valid_ = false;
      restart_at_event(integ, inside && integ.refines_roots() ? refine_root(integ, t_prev, t_hi, found) : found);
    }
  }

  // The largest of root functions `which` at (t, y); g is scratch of root_count().
  double largest_root(double t, const Vector& y, const std::vector<std::size_t>& which, std::vector<double>& g) {
    problem_.roots(t, y.data(), g.data());
    double m = -std::numeric_limits<double>::infinity();
    for (std::size_t k : which) m = std::max(m, g[k]);
    return m;
  }

  // A root function that rises through zero and falls back inside one step changes sign twice
  // between the integrator's root checks, which see only the ends of steps: a graze (a pad's
  // elastic line touching its envelope and leaving it again within an adams step, random seed
  // 162). The root functions are looked at in the middle of the step too: one below zero at
  // both ends and at or above it there crossed inside. Its first crossing is located on the
  // dense output by bisection and is the step's end and its root, as if the integrator had
  // found it (t_hi: the bracket's end). Returns whether there was one.
  bool find_graze(Stepper& integ, double t_prev, std::vector<int>& found, double& t_hi) {
    const auto n = static_cast<std::size_t>(problem_.root_count());
    if (n == 0 || !(t_ - t_prev > 1e-6 * an_.output_interval)) return false;
    if (!g_end_valid_ || g_end_t_ != t_prev) {
      g_start_.resize(n);
      problem_.roots(t_prev, y0_.data(), g_start_.data());
    } else {
      g_start_ = g_end_;
    }
    g_end_.resize(n);
    problem_.roots(t_, y_.data(), g_end_.data());
    g_end_valid_ = true;
    g_end_t_ = t_;
    const double tm = 0.5 * (t_prev + t_);
    integ.dense(tm, 0, ys_);
    std::vector<double> g(n);
    problem_.roots(tm, ys_.data(), g.data());
    std::vector<std::size_t> grazed;
    for (std::size_t k = 0; k < n; ++k)
      if (g_start_[k] < 0 && g_end_[k] < 0 && g[k] >= 0) grazed.push_back(k);
    if (grazed.empty()) return false;
    auto largest = [&](double t) {
      integ.dense(t, 0, ys_);
      return largest_root(t, ys_, grazed, g);
    };
    const double tol = 100 * std::numeric_limits<double>::epsilon() * (std::abs(t_) + (t_ - t_prev));
    double a = t_prev, b = tm;
    while (b - a > tol) {
      const double c = 0.5 * (a + b);
      (largest(c) >= 0 ? b : a) = c;
    }
    integ.dense(b, 0, y_);
    problem_.roots(b, y_.data(), g.data());
    found.assign(n, 0);
    for (std::size_t k = 0; k < n; ++k) found[k] = g_start_[k] < 0 && g[k] >= 0 ? 1 : 0;
    t_hi = tm;
    t_ = b;
    g_end_valid_ = false;
    return true;
  }

  // A root found inside an erk step: its state is taken from the method's own steps from the
  // step's start (TimeIntegrator::integrate_to), not from the cubic dense output, and its time
  // is located again on them, so that the roots found are just past zero there as they were on
  // the interpolant (a state a little before the crossing would apply a change too early: a
  // pad would unload still moving down and yield again at once). Regula falsi (Illinois) on
  // the largest of the roots found, bracketed by the step's start and end, to ARKODE's own
  // root tolerance; each evaluation is one step. Returns the roots that crossed by the time
  // found: those below zero at the step's start and at or above it there (another root may
  // cross first on the steps than on the interpolant, or later), and those given that did not
  // start the step below zero (an event window's pending ones).
  std::vector<int> refine_root(Stepper& integ, double t_prev, double t_end, const std::vector<int>& found) {
    std::vector<double> g(static_cast<std::size_t>(problem_.root_count()));
    problem_.roots(t_prev, y0_.data(), g.data());
    const std::vector<double> g0 = g;
    std::vector<std::size_t> watch;
    for (std::size_t k = 0; k < found.size(); ++k)
      if (found[k] > 0 && g[k] < 0) watch.push_back(k);
    auto largest = [&](double t, const Vector& y) { return largest_root(t, y, watch, g); };
    Vector yb(y_.size());
    integ.dense(t_end, 0, yb);  // the step's end, exact (before integrate_to restarts)
    double a = t_prev, b = t_end, ga = largest(t_prev, y0_), gb = largest(t_end, yb);
    if (watch.empty() || !(ga < 0) || !(gb >= 0)) {  // nothing to bracket: the state alone
      integ.integrate_to(t_prev, y0_, t_, y_);
      problem_.rhs(t_, y_.data(), ydot_.data());
      return found;
    }
    const double tol = 100 * std::numeric_limits<double>::epsilon() * (std::abs(t_end) + (t_end - t_prev));
    Vector ym(y_.size());
    bool b_stepped = false;  // whether yb is from the method's steps
    auto stepped = [&](double t) {  // the method's own state at t: each trial one integration
      integ.integrate_to(t_prev, y0_, t, ym);
      const double gm = largest(t, ym);
      if (gm >= 0) {  // the bracket's new end b
        yb = ym;
        b_stepped = true;
      }
      return gm;
    };
    // The root on the interpolant, t_, is the first trial.
    b = illinois(stepped, a, ga, b, gb, tol, 30, std::clamp(t_, a + 0.5 * tol, b - 0.5 * tol));
    if (!b_stepped) integ.integrate_to(t_prev, y0_, b, yb);
    t_ = b;
    y_ = yb;
    problem_.rhs(t_, y_.data(), ydot_.data());
    problem_.roots(t_, y_.data(), g.data());
    std::vector<int> crossed(found.size(), 0);
    for (std::size_t k = 0; k < found.size(); ++k) crossed[k] = g0[k] < 0 ? (g[k] >= 0 ? 1 : 0) : found[k];
    return crossed;
  }

  // The exact integrator's series over the step (null for the others, and for a step so short
  // that the rows and peaks come from its ends).
  const Eigen::MatrixXd* step_series(Stepper& integ, double t_prev) {
    if (!(t_ - t_prev > 1e-6 * an_.output_interval)) return nullptr;
    double about = 0;
    const Eigen::MatrixXd* q = integ.exact_series(t_prev, t_, about);
    if (q) track_.begin_exact_step(*q, about);
    return q;
  }

  // Rows strictly inside the step (and at its end unless an event happens there: those rows
  // show the state after it), from the integrator's dense output, or the exact step's series.
  void emit_rows_inside(Stepper& integ, double t_prev, bool change, bool series) {
    while (clock_.due(t_, eps_t_)) {
      const double tr = clock_.time();
      if (change && tr >= t_ - eps_t_) break;
      const double te = std::clamp(tr, t_prev, t_);  // a fixed step's end may miss tr by rounding
      if (series) {
        if (observer_.energy) integ.dense(te, 0, ys_);
        row_.clear();
        track_.sample_series(te, &row_);
        finish_row(tr, ys_.data());
        continue;
      }
      integ.dense(te, 0, ys_);
      integ.dense(te, 1, yds_);
      emit(tr, ys_.data(), yds_.data());
    }
  }

  // Peaks inside the step (the interpolant's derivative is not used inside steps so short that
  // its differences would be rounding) and at its end.
  void sample_step(Stepper& integ, double t_prev, bool series) {
    if (series) {  // the end included; y' is not kept (the next step and a restart do without)
      track_.exact_peaks_in_step(t_prev, t_);
      return;
    }
    integ.dense(t_, 1, ydot_);
    if (t_ - t_prev > 1e-6 * an_.output_interval) {
      const double tm = 0.5 * (t_prev + t_);
      integ.dense(tm, 0, ys_);
      integ.dense(tm, 1, yds_);
      track_.peaks_in_step(y0_.data(), yd0_.data(), ys_.data(), yds_.data(), y_.data(), ydot_.data());
    }
    track_.sample(t_, y_.data(), ydot_.data(), nullptr);
  }

  // Applies the roots at t, restarts the integrator there, samples the state just after the
  // event and writes the rows due at t.
  void restart_at_event(Stepper& integ, const std::vector<int>& found) {
    for (const PadEvent& e : problem_.handle_roots(t_, y_.data(), found.data())) report(e);
    integ.reinit(t_, y_);
    ++result_.restarts;
    problem_.rhs(t_, y_.data(), ydot_.data());
    track_.sample(t_, y_.data(), ydot_.data(), nullptr);
    while (clock_.due(t_, eps_t_)) emit(clock_.time(), y_.data(), ydot_.data());
  }

  void report(const PadEvent& e) {
    ++result_.events_count;
    track_.on_event(e);
    if (observer_.event) observer_.event(e);
  }

  // A history row at t from the state (y, y').
  void emit(double t, const double* y, const double* yd) {
    row_.clear();
    track_.sample(t, y, yd, &row_);
    finish_row(t, y);
  }

  // The rest of the history row at t whose values track_ has just sampled into row_ (y: the
  // state, read only by the energy observer).
  void finish_row(double t, const double* y) {
    track_.note_largest_moment(t);
    if (observer_.row) observer_.row(t, row_);
    if (observer_.energy) observer_.energy(t, energy_of(y, nullptr));
    if (observer_.members && !problem_.system().model().output_members.empty()) {
      member_row_.clear();
      for (int i : problem_.system().model().output_members) {
        const MemberEndForces& f = track_.end_forces()[static_cast<std::size_t>(i)];
        member_row_.push_back(f.moment_a);
        member_row_.push_back(f.moment_b);
        member_row_.push_back(f.torque_a);
      }
      observer_.members(t, member_row_);
    }
    const long k = clock_.index();
    if (observer_.snapshot && k % std::max(1L, observer_.snapshot_every) == 0) observer_.snapshot(track_.snapshot(t, k));
    clock_.advance();
  }

  // The energy balance at the end (or where the run stopped), and the summaries.
  // The energy terms of state y, whose displacements track_ sampled last; with `pads`, each
  // pad's share too.
  EnergySummary energy_of(const double* y, std::vector<PadSummary>* pads) const {
    EnergySummary en;
    const Vector& u = track_.last_displacements();
    en.initial = problem_.initial_kinetic_energy();
    en.kinetic = problem_.kinetic_energy(y);
    en.strain = problem_.strain_energy(u);
    en.external_work = problem_.external_work(u);
    en.damping = y[problem_.damping_index()];
    for (std::size_t i = 0; i < problem_.pads().size(); ++i) {
      const CushionPad& pad = problem_.pads()[i];
      const double work = problem_.pad_work(static_cast<int>(i), u);
      const double stored = pad.stored_energy(pad.compression(u(problem_.pad_equation(static_cast<int>(i)))));
      en.cushion += work;
      en.cushion_stored += stored;
      en.cushion_dissipated += work - stored;
      if (pads) {
        (*pads)[i].energy = work;
        (*pads)[i].stored = stored;
        (*pads)[i].dissipated = work - stored;
      }
    }
    const double divisor = en.initial > 0 ? en.initial : std::abs(en.external_work);
    const double imbalance = en.initial + en.external_work - en.kinetic - en.strain - en.cushion - en.damping;
    en.balance_error = divisor > 0 ? std::abs(imbalance) / divisor : std::abs(imbalance);
    return en;
  }

  void finish() {
    problem_.rhs(t_, y_.data(), ydot_.data());
    track_.sample(t_, y_.data(), ydot_.data(), nullptr);
    std::vector<PadSummary>& pads = track_.pads();
    for (std::size_t i = 0; i < pads.size(); ++i) pads[i].stop_time = problem_.pads()[i].stop_time();
    result_.energy = energy_of(y_.data(), &pads);
    result_.largest_moment_shape = track_.largest_moment_shape();
    EnergySummary& en = result_.energy;
    if (!std::isfinite(en.balance_error) || en.balance_error > kEnergyFailure) {
      if (result_.complete) {
        result_.complete = false;
        result_.failure = "the energy balance error " + short_number(en.balance_error) + " is above " + short_number(kEnergyFailure) +
                          ": the motion was not resolved (tighten rtol and atol, or use integrator exact or erk)";
      }
    } else if (en.balance_error > kEnergyWarning) {
      result_.warnings.push_back("the energy balance error " + short_number(en.balance_error) + " is above " +
                                 short_number(kEnergyWarning) + ": the motion may not be resolved (tighten rtol and atol)");
    }
    result_.nodes = track_.nodes();
    result_.pads = pads;
    result_.members = track_.members();
    for (std::size_t i = 0; i < result_.members.size(); ++i) {
      MemberPeaks& mp = result_.members[i];
      const Model& model = problem_.system().model();
      const Section& sec = model.sections[static_cast<std::size_t>(model.members[i].section)];
      if (!mp.max_stress || sec.material < 0) continue;
      if (const auto yield = model.materials[static_cast<std::size_t>(sec.material)].yield)
        mp.margin = *mp.max_stress > 0 ? std::optional<double>(*yield / *mp.max_stress - 1) : std::nullopt;
    }
    for (std::size_t i : members_by_margin(result_.members)) {
      const MemberPeaks& mp = result_.members[i];
      if (*mp.margin >= 0) break;
      result_.warnings.push_back("member " + std::to_string(mp.a_id) + "-" + std::to_string(mp.b_id) + " yields: margin " +
                                 short_number(*mp.margin) + ", stress " + short_number(*mp.max_stress) + " at " +
                                 short_number(*mp.max_stress_time * 1e3) + " ms, first yield at " +
                                 short_number(*mp.first_yield_time * 1e3) + " ms");
    }
  }

  DropProblem& problem_;
  const DropObserver& observer_;
  const Analysis an_;  // the model's, with the integrator the run uses
  RunTracker track_;
  RowClock clock_;
  const double eps_t_;
  DropResult result_;
  double t_ = 0;
  Vector y_, ydot_, ys_, yds_, y0_, yd0_;  // state, and scratch for dense output and step starts
  // The root functions at the start and end of the last step (find_graze), the end's kept for
  // the next step while no event changed the state.
  std::vector<double> g_start_, g_end_;
  bool g_end_valid_ = false;
  double g_end_t_ = 0;
  std::vector<double> row_, member_row_;
};

}  // namespace

DropResult simulate(DropProblem& problem, const DropObserver& observer) { return DropRun(problem, observer).run(); }

}  // namespace dropgrid
