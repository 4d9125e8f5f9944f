// TimeIntegrator: the one adapter between dropgrid and SUNDIALS 6.4 (CVODE, ARKODE). It
// integrates an OdeSystem step by step with root-finding (every root function rising through
// zero), dense output inside the last step, and re-initialisation after events.
//
//   bdf    CVODE BDF, Newton iteration; its linear solver is a matrix-embedded SUNLinearSolver
//          that calls OdeSystem::newton_setup / newton_solve (CHOLMOD in DropProblem), after
//          offering each system to OdeSystem::newton_solve_iterative.
//   adams  CVODE Adams-Moulton with the same Newton solver.
//   erk    ARKODE ERKStep, adaptive, Dormand-Prince 5(4), cubic Hermite dense output.
//   rk4    ARKODE ERKStep with the classical Runge-Kutta table and a fixed step h.
//
// The state vector carries dropgrid's vector kernels (core/ode/sundials/vector_kernels.hpp): the
// Debian build of SUNDIALS's own serial kernels is unoptimised.
//
// Exceptions thrown by the OdeSystem never cross into C. A RecoverableError (core/error.hpp)
// of rhs() or of a Newton solve returns SUNDIALS's recoverable code (+1, SUNLS_PACKAGE_FAIL_REC):
// CVODE then retries the step smaller, and only when it gives up does step() throw a
// SolverError (naming the last recoverable failure). Any other exception is stored, SUNDIALS
// gets its unrecoverable code, and the call that returned rethrows it. Every SUNDIALS call's
// return is checked; a failure is a SolverError naming the call and the flag (CV_TOO_MUCH_WORK).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/linalg/sparse_types.hpp"
#include "core/model/model.hpp"
#include "core/ode/ode_system.hpp"
#include "core/ode/stepper.hpp"

namespace dropgrid {

struct IntegratorOptions {
  Integrator method = Integrator::bdf;
  double rtol = 1e-8, atol = 1e-10;
  // Fixed step: rk4's step; for bdf and adams, steps of exactly h without error control (for
  // convergence studies; the contract's analysis.h is rk4's only).
  std::optional<double> h;
  int max_order = 0;        // bdf, adams: highest order used (0: CVODE's, 5 and 12)
  double t_stop = 0;        // never step past this time
  double max_step = 0;      // exact: the step between two looks at the roots of a piece that does not oscillate (0 = none)
  long max_steps = 0;       // steps allowed in all, over every restart (0 = no limit)
  bool iterative_newton = true;  // ask OdeSystem::newton_solve_iterative first (bdf, adams)
};

class TimeIntegrator final : public Stepper {
 public:
  TimeIntegrator(OdeSystem& system, const IntegratorOptions& options, double t0, const Vector& y0);
  ~TimeIntegrator() override;
  TimeIntegrator(const TimeIntegrator&) = delete;
  TimeIntegrator& operator=(const TimeIntegrator&) = delete;

  /// Restarts at (t, y) after a change of the right-hand side (an event).
  void reinit(double t, const Vector& y) override;
  /// Takes one internal step; t and y become its end, or the root, or t_stop. Throws SolverError
  /// with SUNDIALS's reason when the step fails.
  StepResult step(double& t, Vector& y) override;
  /// The state at t1 integrated from (t0, y0) with the method itself, without root-finding,
  /// for a root at t1 found inside a step from (t0, y0): `erk`'s dense output is a cubic, of
  /// lower order than its steps, and a restart from the cubic's state at a root carries the
  /// cubic's error into the rest of the run (random model seed 374: its energy balance 3.5e-6
  /// against 3e-8). Returns false, touching nothing, for the other methods (CVODE's
  /// interpolant is of the order of its steps; rk4 keeps its fixed step). The caller restarts
  /// at (t1, y) with reinit.
  bool integrate_to(double t0, const Vector& y0, double t1, Vector& y) override;
  /// Whether integrate_to refines the states at roots (adaptive erk).
  bool refines_roots() const override;
  /// k-th derivative (k = 0, 1) of the interpolant at t inside the last step.
  void dense(double t, int k, Vector& out) override;
  /// Which root functions crossed at the last root (+1 rising, -1 falling, 0 none).
  std::vector<int> roots_found() override;
  /// Never step past t (until the next call; at most options.t_stop). t must not be behind
  /// internal_time().
  void set_stop_time(double t) override;
  /// The end of the last internal step (after a root it is ahead of the root).
  double internal_time() const override;
  IntegratorStats stats() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dropgrid
