// Regula falsi with the Illinois modification: the bracketing root search of the event and
// extremum locators (ExactIntegrator, RunTracker). Each trial keeps the sign change bracketed;
// where the same end is kept twice, the other end's value is halved, so the bracket shrinks
// from both sides (superlinearly, against the linear crawl of plain regula falsi on a convex
// function).
#pragma once

#include <limits>

namespace dropgrid {

/// Narrows [a, b], where f(a) = fa < 0 <= fb = f(b), until b - a <= tol (or max_iter trials),
/// and returns its end b: the earliest time tried at which f is at or above zero. A trial that
/// falls outside the bracket (round-off) is its middle instead. `first`, where inside the
/// bracket, is the first trial (a guess of the root from elsewhere).
template <class F>
double illinois(F&& f, double a, double fa, double b, double fb, double tol, int max_iter = 200,
                double first = std::numeric_limits<double>::quiet_NaN()) {
  int side = 0;  // which end was kept at the last trial
  for (int iter = 0; iter < max_iter && b - a > tol; ++iter) {
    double t = iter == 0 && first > a && first < b ? first : b - fb * (b - a) / (fb - fa);
    if (!(t > a && t < b)) t = 0.5 * (a + b);
    const double ft = f(t);
    if (ft >= 0) {
      b = t;
      fb = ft;
      if (side == -1) fa *= 0.5;
      side = -1;
    } else {
      a = t;
      fa = ft;
      if (side == 1) fb *= 0.5;
      side = 1;
    }
  }
  return b;
}

}  // namespace dropgrid
