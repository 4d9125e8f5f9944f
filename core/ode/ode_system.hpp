// OdeSystem: the contract between a first-order problem y' = f(t, y) and a time integrator.
//
// All callbacks may throw; integrator adapters catch, return SUNDIALS's failure code and rethrow
// after the integrator returns. Newton support (for implicit methods) solves
// (I - gamma J) x = b with the problem's own factorization: newton_setup() is called when the
// integrator wants a new matrix, newton_solve() for each Newton iteration. A problem may also
// offer newton_solve_iterative(), which solves at the integrator's current gamma without any
// matrix; the integrator asks it first and uses the matrix only where it declines.
#pragma once

namespace dropgrid {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual int size() const = 0;
  virtual void rhs(double t, const double* y, double* ydot) = 0;
  virtual int root_count() const = 0;
  /// Root functions; a state change happens where one rises through zero.
  virtual void roots(double t, const double* y, double* g) = 0;
  /// Returns false when the matrix could not be factored (the integrator retries smaller).
  virtual bool newton_setup(double gamma) = 0;
  virtual void newton_solve(const double* b, double* x) = 0;
  /// Solves (I - gamma J) x = b without newton_setup's matrix, or returns false (x untouched)
  /// when that would not pay at this gamma.
  virtual bool newton_solve_iterative(double /*gamma*/, const double* /*b*/, double* /*x*/) { return false; }
  /// Component i's relative tolerance as a multiple of the integrator's rtol (1: the same). A
  /// problem whose states include integrals it checks itself against (energy ledgers) may ask
  /// for those to be kept tighter.
  virtual double tolerance_factor(int /*i*/) const { return 1.0; }
};

}  // namespace dropgrid
