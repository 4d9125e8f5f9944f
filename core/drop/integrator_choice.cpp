#include "core/drop/integrator_choice.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/drop/drop_problem.hpp"
#include "core/drop/integration_limits.hpp"
#include "core/error.hpp"

namespace dropgrid {
namespace {

// The fastest rate a dashpot gives a massed node it joins: c / m at each massed end.
double dashpot_rate(const StructuralSystem& system) {
  const Model& model = system.model();
  const Vector& m = system.condensed_mass();
  double rate = 0;
  for (const Damper& d : model.dampers) {
    double r = 0;
    for (int node : {d.a, d.b}) {
      const int i = system.dofs().index(node, Dof::w);
      if (i >= 0 && i < system.n_massed()) r += d.c / m(i);
    }
    rate = std::max(rate, r);
  }
  return rate;
}

std::string text(const char* format, double a, double b) {
  char line[240];
  std::snprintf(line, sizeof line, format, a, b);
  return line;
}

}  // namespace

IntegratorChoice choose_integrator(DropProblem& problem) {
  StructuralSystem& system = problem.system();
  const Analysis& an = system.model().analysis;
  IntegratorChoice choice;
  if (an.integrator != Integrator::automatic) {
    choice.method = an.integrator;
    return choice;
  }
  choice.automatic = true;
  const int n1 = system.n_massed();
  if (n1 <= kAutoExactDofs) {
    choice.method = Integrator::exact;
    choice.reason = std::to_string(n1) + " massed DOFs, at most " + std::to_string(kAutoExactDofs) + ": exact is the fastest and exact to round-off";
    return choice;
  }
  StepLimit limit;
  double dashpots = 0;
  try {
    limit = rk4_step_limit(problem, kChoiceTolerance);
    dashpots = dashpot_rate(system);
  } catch (const SolverError& e) {
    choice.method = Integrator::bdf;
    choice.reason = std::string("its fastest rate could not be estimated (") + e.what() + "): bdf, which any stiffness allows";
    return choice;
  }
  const double t_end = an.t_end, lambda = std::max(limit.lambda, dashpots);
  const bool damped_out = limit.zeta >= 1 || limit.zeta * limit.omega * t_end >= kDampedOutFolds || dashpots > limit.omega;
  const double hz = limit.omega / (2 * std::numbers::pi);
  if (!damped_out) {
    choice.method = Integrator::erk;
    choice.reason = text("its fastest modes (%.3g Hz, damping ratio %.2g) ring through the run: every integrator follows them, erk the cheapest per step",
                         hz, limit.zeta);
  } else if (lambda / kErkStability <= kErkStepsPerSecond) {  // erk's stable steps a second
    choice.method = Integrator::erk;
    choice.reason = text("its fastest rate (%.3g 1/s) is damped out but allows erk steps of %.3g s", lambda, kErkStability / lambda);
  } else {
    choice.method = Integrator::bdf;
    choice.reason = text("its fastest rate (%.3g 1/s) is damped out, and would hold erk to steps of %.3g s: bdf steps over it", lambda,
                         kErkStability / lambda);
  }
  return choice;
}

const IntegratorChoice& DropProblem::integrator_choice() {
  if (!integrator_choice_) integrator_choice_ = choose_integrator(*this);
  return *integrator_choice_;
}

}  // namespace dropgrid
