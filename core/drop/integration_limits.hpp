// Integration settings that cannot give a solution on the model at hand, refused before a run
// (ModelError at their key, so that a file's error names its line).
//
//   rk4: a fixed step beyond the method's stability limit grows the highest mode without bound
//   (peaks of 1e71 g and an exit 0 before this check). The limit is |λ| h ≤ 2.78, the smallest
//   extent of RK4's stability region (2.785 on the negative real axis, 2√2 on the imaginary).
//   |λ| is estimated from the free structure's highest natural frequency ω (Lanczos on the
//   condensed system), with the Rayleigh damping at ω (an overdamped mode's fast root
//   ω (ζ + √(ζ² − 1))) and the stiffest elastic pad on a massed node (ω² ≤ ω_s² + max k/m).
//   Dashpots and pads on massless nodes are not in the estimate.
#pragma once

#include "core/drop/drop_problem.hpp"

namespace dropgrid {

inline constexpr double kRk4StabilityLimit = 2.78;

struct StepLimit {
  double omega_structure = 0;  // rad/s, the free structure's highest
  double omega = 0;            // rad/s, with the stiffest pad on a massed node
  double zeta = 0;             // the Rayleigh damping ratio at omega
  double lambda = 0;           // 1/s, the estimate of the largest |λ| with pads and damping
  double h_max = 0;            // s, kRk4StabilityLimit / lambda
};

/// The estimate of rk4's largest stable step on this drop, with the highest frequency to
/// `tolerance` (highest_omega2; a rough one serves integrator auto's choice).
StepLimit rk4_step_limit(DropProblem& problem, double tolerance = 1e-6);

/// Throws ModelError("analysis.h") when integrator rk4's h is beyond rk4_step_limit.
void check_integration_settings(DropProblem& problem);

}  // namespace dropgrid
