// Stepper: what a drop run asks of a time integrator, whichever it is. Two implement it:
// TimeIntegrator (the SUNDIALS methods, core/ode/time_integrator.hpp) and ExactIntegrator (the
// piecewise-exact solution of a piecewise linear system, core/ode/exact_integrator.hpp).
//
// A step ends at the end of the stepper's own step, at the first root inside it (a root
// function rising through zero: its end is just past the crossing) or at the stop time. dense()
// evaluates the solution anywhere inside the last step; after a change of the right-hand side
// (an event) the caller restarts the stepper with reinit().
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "core/linalg/sparse_types.hpp"

namespace dropgrid {

struct IntegratorStats {
  long steps = 0, rhs_evals = 0, newton_setups = 0;
  long iterative_solves = 0;  // Newton systems the OdeSystem solved without the matrix
  long linear_iterations = 0;  // their iterations in all (filled in by the problem's owner)
  long recoverable_failures = 0;  // callbacks that threw RecoverableError (each cost a retry)
  long propagators = 0;  // exact: the linear pieces whose propagator was built (the rest reused)
};

enum class StepResult { step, root, stop };

class Stepper {
 public:
  virtual ~Stepper() = default;
  /// Restarts at (t, y) after a change of the right-hand side (an event).
  virtual void reinit(double t, const Vector& y) = 0;
  /// Takes one step; t and y become its end, or the root, or the stop time. Throws SolverError
  /// with the reason when the step fails.
  virtual StepResult step(double& t, Vector& y) = 0;
  /// The state at t1 integrated from (t0, y0) by the method itself, for a root at t1 found inside
  /// a step from (t0, y0), where the method's dense output is of lower order than its steps;
  /// returns false, touching nothing, where it is not (see TimeIntegrator).
  virtual bool integrate_to(double t0, const Vector& y0, double t1, Vector& y) = 0;
  /// Whether integrate_to refines the states at roots.
  virtual bool refines_roots() const = 0;
  /// Whether the stepper finds the roots that rise through zero and fall back inside a step
  /// itself (the drop run looks for them otherwise).
  virtual bool finds_grazes() const { return false; }
  /// k-th derivative (k = 0, 1) of the solution at t inside the last step.
  virtual void dense(double t, int k, Vector& out) = 0;
  /// Which root functions crossed at the last root (+1 rising, -1 falling, 0 none).
  virtual std::vector<int> roots_found() = 0;
  /// Never step past t (until the next call; at most the options' t_stop).
  virtual void set_stop_time(double t) = 0;
  /// The end of the last step (after a root it may be ahead of the root).
  virtual double internal_time() const = 0;
  virtual IntegratorStats stats() const = 0;
  /// The motion of every second-order DOF over the last step [t0, t1] as series about tm: row
  /// i holds DOF i's Taylor coefficients c_j (q_i(tm + s) = sum_j c_j s^j), valid until the
  /// next step; null where the stepper has none.
  virtual const Eigen::MatrixXd* exact_series(double /*t0*/, double /*t1*/, double& /*tm*/) { return nullptr; }
};

}  // namespace dropgrid
