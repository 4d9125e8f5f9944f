// ExactIntegrator: analysis.integrator `exact` (model-format.md, "Integrator `exact`"). Between
// two events a PiecewiseLinearSystem is linear with constant forces, and its solution is known
// in closed form (PiecePropagator): the state is advanced on it, history rows and peaks are read
// from it where they are, and events are located on its root functions.
//
// Each step spans a quarter of the period of the piece's fastest rate (kStepsPerPeriod;
// output_interval where nothing oscillates), and on it the motion is its Taylor series about the
// step's middle (the modal equations' own derivatives, to round-off over the step). The root
// functions depend on the state through a few probes (a pad's node: PiecewiseLinearSystem::
// root_probes), whose series are formed once a step; the root functions are looked at on them
// eight times a step, so that one, made of the modes' motions, crosses zero at most once
// between two looks unless it grazes zero and falls back: where the parabola through three
// looks comes near zero, its top is searched for (graze()). A root function that crossed is
// located by regula falsi (Illinois) on the series, and so is any other that crossed before it,
// then on the closed form itself to a few ulps of the time (polish()): the step ends just past
// the first crossing. At a restart, a root function whose value is round-off is judged by its
// value just after. rtol and atol play no part: nothing is approximated.
//
// The same series give the drop run each DOF's motion over the step (exact_series), on which it
// finds the exact extrema of displacements, accelerations, crushes and member forces.
//
// Propagators are kept per stiffness of the piece (PiecewiseLinearSystem::stiffness_key): a
// run that comes back to a combination of pad pieces, and every piece that differs only in its
// forces (a permanent set, a crush force), reuses the decomposition.
#pragma once

#include <limits>
#include <map>
#include <memory>
#include <vector>

#include "core/ode/piece_propagator.hpp"
#include "core/ode/piecewise_linear_system.hpp"
#include "core/ode/stepper.hpp"
#include "core/ode/time_integrator.hpp"

namespace dropgrid {

class ExactIntegrator final : public Stepper {
 public:
  /// The largest model solved exactly, in massed DOFs. A propagator costs O(n³) per
  /// combination of pad stiffnesses and every step O(n²): measured (bench_drop BM_GridExact,
  /// 20 ms drops of grids on report pads, one propagator, one run), exact takes 0.016 s at 100
  /// massed DOFs against 0.024 (erk) and 0.041 (bdf), 0.18 at 400 against 0.13 and 0.21, 1.03
  /// at 900 against 0.21 and 0.39. Above, the SUNDIALS methods are the tool.
  static constexpr int kMaxDofs = 1000;
  /// Steps per period of the fastest rate: the series of a step spans a quarter period.
  static constexpr double kStepsPerPeriod = 4;
  /// Looks at the root functions per step (16 a period of the fastest rate), on the step's
  /// series. Measured on random seeds 1-3000: with 16 looks a period, no graze missed; with 8,
  /// two were (seeds 1252 and 1824).
  static constexpr int kLooksPerStep = 4;
  /// Terms of the series: over a quarter of the fastest period (|lambda| s <= pi/4 from the
  /// middle) the remainder is below (pi/4)^17 / 17! ~ 5e-17 of the motion, its round-off.
  /// (24 terms, a remainder of 1e-28, cost 14 % more time on M37 for no digit.)
  static constexpr int kSeriesOrder = 16;

  ExactIntegrator(PiecewiseLinearSystem& system, const IntegratorOptions& options, double t0, const Vector& y0);

  void reinit(double t, const Vector& y) override;
  StepResult step(double& t, Vector& y) override;
  bool integrate_to(double, const Vector&, double, Vector&) override { return false; }
  bool refines_roots() const override { return false; }
  bool finds_grazes() const override { return true; }
  void dense(double t, int k, Vector& out) override;
  std::vector<int> roots_found() override { return found_; }
  void set_stop_time(double t) override;
  double internal_time() const override { return t_; }
  IntegratorStats stats() const override { return stats_; }
  /// The series about the middle of the last step (its Taylor coefficients at series_t_), valid
  /// over the whole step.
  const Eigen::MatrixXd* exact_series(double t0, double t1, double& tm) override;

 private:
  // The state y at time t of the current piece, in closed form.
  void state_at(double t, Vector& y) const;
  // The series of the motion and of the probes about the middle of [t0, t1].
  void expand(double t0, double t1);
  // The root functions at t from the probes' series (inside the expanded step).
  void series_roots(double t, std::vector<double>& g);
  // Where root function k, below zero at lo and hi, is at or above zero between them, by a
  // golden-section search for its largest value (NaN: nowhere).
  double graze(double lo, double hi, std::size_t k);
  // The first crossing of the root functions `set` in [a, b] (below zero at a, with values
  // ga_all there; one of them at or above zero at b, with values g), to a few ulps; leaves g
  // at it.
  double locate(double a, double b, const std::vector<std::size_t>& set, const std::vector<double>& ga_all, std::vector<double>& g);

  // The root of the set located on the series at tr (after lo, where the set is below zero), on
  // the closed form: the state itself, as the system's event handlers read it (the series holds
  // a root function to the round-off of its largest terms: 1e-12 s of a root where it rises
  // slowly, random seed 633, 2.5e-10 s in a slow approach, seed 1394). Leaves the state y and
  // the root functions g there.
  double polish(double lo, double tr, const std::vector<std::size_t>& set, Vector& y, std::vector<double>& g);

  PiecewiseLinearSystem& system_;
  IntegratorOptions options_;
  int n_;
  Vector m_;
  Eigen::MatrixXd c_;
  bool damped_;
  int damping_index_;
  std::map<std::vector<double>, std::unique_ptr<PiecePropagator>> cache_;
  const PiecePropagator* piece_ = nullptr;
  PiecePropagator::Trajectory trajectory_;
  double t_piece_ = 0;  // where the current piece started, and its state there
  Vector y_piece_;
  double t_ = 0, t_stop_;
  double h_ = 0;  // the step of the current piece
  std::vector<double> g_;  // root functions at t_ (at a restart, those of round-off judged just after)
  std::vector<double> g_aligned_;  // the values at t_ that the next step's series agree with
  std::vector<double> offset_;  // what the step's series of each root function is shifted by
  std::vector<int> found_;
  IntegratorStats stats_;
  mutable Vector scratch_;
  double end_t_ = std::numeric_limits<double>::quiet_NaN();  // the last step's end, and the state there
  Vector end_y_;
  // The probes of the root functions (PiecewiseLinearSystem::root_probes) on the current piece,
  // z = c + G' q: G's modal rows Phi' G, and c.
  Eigen::MatrixXd probe_gm_;
  Vector probe_c_, probe_z_, probe_zd_;
  // The step's series: the modal Taylor coefficients about series_t_ (n x order+1), and the
  // probes' (p x order+1), valid on [series_t0_, series_t1_] of series_piece_.
  Eigen::MatrixXd series_d_, probe_series_;
  double series_t_ = 0, series_t0_ = 0, series_t1_ = -1;
  const PiecePropagator* series_piece_ = nullptr;
  Eigen::MatrixXd series_q_;  // the physical series Phi * series_d_ (exact_series), made when asked
  bool series_q_made_ = false;
  std::vector<double> look_t_;  // the times the step looked at the root functions, and their values
  std::vector<std::vector<double>> looks_;
  std::vector<double> scratch_g_;
};

}  // namespace dropgrid
