// ExactIntegrator: analysis.integrator `exact` (model-format.md, "Integrator `exact`"). Between
// two events a PiecewiseLinearSystem is linear with constant forces, and its solution is known
// in closed form (PiecePropagator): the state is advanced on it, history rows and peaks are read
// from it where they are, and events are located on its root functions.
//
// Steps are only where the root functions are looked at: an eighth of the period of the piece's
// highest frequency (kStepsPerPeriod), so that a root function, made of the modes' motions,
// cannot cross zero and come back between two looks unseen unless it only grazes zero (the drop
// run looks at the middle of every step for those too). A root function that crossed inside a
// step is located by regula falsi (Illinois) on the exact solution, to a few ulps of the time:
// its step ends just past the crossing. rtol and atol play no part: nothing is approximated.
//
// Propagators are kept per stiffness of the piece (PiecewiseLinearSystem::stiffness_key): a
// run that comes back to a combination of pad pieces, and every piece that differs only in its
// forces (a permanent set, a crush force), reuses the decomposition.
#pragma once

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
  /// The largest model solved exactly, in massed DOFs (docs/model-format-extensions.md: a
  /// propagator costs O(n³) per combination of pad pieces and every look O(n²)).
  static constexpr int kMaxDofs = 2000;
  /// Looks at the root functions per period of the highest frequency.
  static constexpr double kStepsPerPeriod = 8;

  ExactIntegrator(PiecewiseLinearSystem& system, const IntegratorOptions& options, double t0, const Vector& y0);

  void reinit(double t, const Vector& y) override;
  StepResult step(double& t, Vector& y) override;
  bool integrate_to(double, const Vector&, double, Vector&) override { return false; }
  bool refines_roots() const override { return false; }
  void dense(double t, int k, Vector& out) override;
  std::vector<int> roots_found() override { return found_; }
  void set_stop_time(double t) override;
  double internal_time() const override { return t_; }
  IntegratorStats stats() const override { return stats_; }
  bool exact_motion(double t, int i, double* out) const override {
    trajectory_.motion(t - t_piece_, i, out);
    return true;
  }
  bool exact_motion_of(double t, const Vector& g, double* out) const override {
    trajectory_.motion_of(t - t_piece_, g, out);
    return true;
  }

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
};

}  // namespace dropgrid
