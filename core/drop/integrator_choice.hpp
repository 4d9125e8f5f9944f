// analysis.integrator `auto` (dropgrid's extension, docs/model-format-extensions.md): the
// integrator a model runs with when its file does not name one, chosen before the run from its
// size and its fastest rates (the estimate of integration_limits.hpp, with dashpots on massed
// nodes added):
//   - exact up to kAutoExactDofs massed DOFs: there it is the fastest (bench_drop BM_GridExact:
//     a 10 x 10 grid in 0.016 s against 0.024 erk and 0.041 bdf) and exact to round-off;
//   - above, erk where the fastest modes ring through the run: an impact excites them, and
//     every integrator then follows them to keep rtol (a grid with 1e4 times its rigidities,
//     undamped: bdf 15,099 steps and 10.7 s, erk 7,455 steps and 4.6 s), erk the cheapest per
//     step;
//   - bdf where they are damped out (Rayleigh damping of ratio zeta >= 1 at the fastest
//     frequency, or zeta omega t_end >= kDampedOutFolds, or a dashpot's rate c / m above it)
//     and erk's stability would hold it to more than kErkStepsPerSecond * t_end steps of
//     kErkStability / |λ|: bdf steps over them (the same grid damped: bdf 508 steps and
//     0.34 s, erk 9,412 steps and 9.0 s).
// The choice changes speed, not the accuracy asked for: each of them keeps rtol.
#pragma once

#include <string>

#include "core/model/model.hpp"

namespace dropgrid {

class DropProblem;

struct IntegratorChoice {
  Integrator method = Integrator::bdf;
  bool automatic = false;  // chosen by auto, not given
  std::string reason;      // one line: why (empty when given)
};

inline constexpr int kAutoExactDofs = 200;
inline constexpr double kErkStability = 2.5;
inline constexpr double kErkStepsPerSecond = 40000;
inline constexpr double kDampedOutFolds = 10;
/// The highest frequency to 1e-2 (a Ritz value from below): the rules above are factors of
/// several apart, and Lanczos to 1e-6 costs the 160 x 64 grid 0.31 s.
inline constexpr double kChoiceTolerance = 1e-2;

/// The integrator the drop runs with: the model's, or for `auto` the one chosen as above.
IntegratorChoice choose_integrator(DropProblem& problem);

}  // namespace dropgrid
