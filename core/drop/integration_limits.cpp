#include "core/drop/integration_limits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/error.hpp"
#include "core/structure/modal_analysis.hpp"

namespace dropgrid {
namespace {

// The stiffest elastic line of a pad: ke = E A / t with E the larger of the modulus and the
// steepest segment of the crush curve (a pad unloads from its envelope along max(k, slope)).
double pad_stiffness(const Model& model, const Cushion& c) {
  if (c.material < 0 || !c.area || !c.thickness) return 0;  // a force pad: constant force, no stiffness
  if (c.law.value_or(model.analysis.cushion_law) != CushionLaw::elastic_plastic) return 0;
  const CushionMaterial& m = model.cushion_materials[static_cast<std::size_t>(c.material)];
  double e = m.modulus.value_or(0.0);
  for (std::size_t i = 1; i < m.curve.size(); ++i)
    e = std::max(e, (m.curve[i].second - m.curve[i - 1].second) / (m.curve[i].first - m.curve[i - 1].first));
  return e * *c.area / *c.thickness;
}

}  // namespace

StepLimit rk4_step_limit(DropProblem& problem, double tolerance) {
  StructuralSystem& system = problem.system();
  const Model& model = system.model();
  StepLimit limit;
  double omega2 = highest_omega2(system, tolerance);
  limit.omega_structure = std::sqrt(omega2);
  const Vector& m = system.condensed_mass();
  double pads = 0;
  for (std::size_t p = 0; p < model.cushions.size(); ++p) {
    const int eq = problem.pad_equation(static_cast<int>(p));
    if (eq < system.n_massed()) pads = std::max(pads, pad_stiffness(model, model.cushions[p]) / m(eq));
  }
  omega2 += pads;
  const double omega = std::sqrt(omega2);
  const double zeta = omega > 0 ? model.damping.alpha / (2 * omega) + model.damping.beta * omega / 2 : 0;
  limit.omega = omega;
  limit.zeta = zeta;
  limit.lambda = zeta > 1 ? omega * (zeta + std::sqrt(zeta * zeta - 1)) : omega;
  limit.h_max = limit.lambda > 0 ? kRk4StabilityLimit / limit.lambda : INFINITY;
  return limit;
}

void check_integration_settings(DropProblem& problem) {
  const Analysis& an = problem.system().model().analysis;
  if (an.integrator != Integrator::rk4 || !an.h) return;
  const StepLimit limit = rk4_step_limit(problem);
  if (*an.h <= limit.h_max) return;
  char message[400];
  std::snprintf(message, sizeof message,
                "rk4 with h = %.3g s is unstable on this model: its highest natural frequency is %.4g Hz "
                "(|lambda| = %.3g 1/s with pads and damping), so h must be at most %.3g s (%.3g / |lambda|); "
                "give a smaller h or use integrator erk",
                *an.h, limit.omega_structure / (2 * std::numbers::pi), limit.lambda, limit.h_max, kRk4StabilityLimit);
  throw ModelError("analysis.h", message);
}

}  // namespace dropgrid
