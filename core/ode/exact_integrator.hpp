// ExactIntegrator: analysis.integrator `exact` (model-format.md, "Integrator `exact`"). Between
// two events a PiecewiseLinearSystem is linear with constant forces, and its solution is known
// in closed form (PiecePropagator): the state is advanced on it, history rows and peaks are read
// from it where they are, and events are located on its root functions.
//
// Steps are only where the root functions are looked at: an eighth of the period of the piece's
// fastest rate (kStepsPerPeriod; output_interval where nothing oscillates), so that a root
// function, made of the modes' motions, crosses zero at most once between two looks unless it
// grazes zero and falls back: for those, the middle of the step is looked at too, and where the
// parabola through the three values comes near zero its top is searched for (graze()). A root
// function that crossed is located by regula falsi (Illinois) on the exact solution, to a few
// ulps of the time, and so is any other that crossed before it: the step ends just past the
// first crossing. At a restart, a root function whose value is round-off is judged by its value
// just after. rtol and atol play no part: nothing is approximated.
//
// Inside a step, each DOF's motion is also its Taylor series about the step's middle
// (exact_series: the modal equations' own derivatives, to round-off over the step), on which
// the drop run finds the exact extrema of displacements, accelerations and crushes.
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
  /// combination of pad stiffnesses and every look O(n²): measured (bench_drop BM_GridExact,
  /// 20 ms drops of grids on report pads, one propagator), exact takes 0.024 s at 100 massed
  /// DOFs against 0.034 (erk) and 0.059 (bdf), 0.30 at 400 against 0.16 and 0.32, 1.65 at 900
  /// against 0.22 and 0.50. Above, the SUNDIALS methods are the tool.
  static constexpr int kMaxDofs = 1000;
  /// Looks at the root functions per period of the fastest rate. Measured on random seeds
  /// 1-3000: with 4, two grazes were missed (seeds 1252 and 1824), with 8 none; M37 takes 179
  /// and 353 steps.
  static constexpr double kStepsPerPeriod = 8;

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
  /// Terms of the series of exact_series: over an eighth of the fastest period (|lambda| s <=
  /// pi/8 from the middle) the remainder is below (pi/8)^25 / 25! ~ 1e-35 of the motion.
  static constexpr int kSeriesOrder = 24;
  bool exact_series(double t0, double t1, int i, const Vector* g, MotionSeries& out) override;

 private:
  // The state y at time t of the current piece.
  void state_at(double t, Vector& y) const;
  // Root functions below zero at both ends of the step [t0, t1] (g1 at its end) that rise to
  // zero inside it and fall back (a graze): looked at in the middle, and where the parabola
  // through the three values comes near zero, searched for their largest value. Appends them
  // to `grazed`; returns the earliest time where one of them is at or above zero (t1: none).
  double graze(double t0, double t1, const std::vector<double>& g1, std::vector<std::size_t>& grazed);
  // The first crossing of root functions `crossed` in [t0, t1] (below zero at t0, one of them
  // at or above zero at t1 with y, g there), to a few ulps; leaves y and g at it.
  double locate(double t0, double t1, const std::vector<std::size_t>& crossed, Vector& y, std::vector<double>& g);
  // The largest of root functions `which` at t (g: scratch).
  double largest_root(double t, const std::vector<std::size_t>& which, Vector& y, std::vector<double>& g);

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
  std::vector<double> g_;  // root functions at t_
  std::vector<int> found_;
  IntegratorStats stats_;
  mutable Vector scratch_;
  double end_t_ = std::numeric_limits<double>::quiet_NaN();  // the last step's end, and the state there
  Vector end_y_;
  Eigen::MatrixXd series_d_;  // the modal Taylor coefficients at series_t_ (exact_series)
  Vector series_row_;
  double series_t_ = std::numeric_limits<double>::quiet_NaN();
  const PiecePropagator* series_piece_ = nullptr;
};

}  // namespace dropgrid
