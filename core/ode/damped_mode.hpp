// DampedMode: the exact solution of one modal equation with a constant load,
//
//   x'' + c x' + k x = p,   x(0) = x0, x'(0) = v0,
//
// for any k (positive: an oscillation; zero: a rigid-body mode; negative: an unstable one) and
// c >= 0. In terms of the deviation y = x - p/k from the static solution (k != 0), with
// sigma = c/2 and d = sigma² - k,
//
//   y(t)  = e^(-sigma t) [ y0 C(t) + (v0 + sigma y0) S(t) ]
//   x'(t) = e^(-sigma t) [ v0 C(t) - (k y0 + sigma v0) S(t) ]
//
// where C = cos(w t), S = sin(w t)/w with w² = -d when underdamped; C = 1, S = t when critical;
// C = cosh(m t), S = sinh(m t)/m with m² = d when overdamped (or k < 0); with k = 0,
// x' = v0 e^(-ct) + p (1 - e^(-ct))/c and x its integral (v0 t + p t²/2 when c = 0). These
// forms lose digits where their terms nearly cancel: for a short time (|c| + sqrt|k|) t <= 1/2
// the solution is instead the Taylor series of the equation itself, x_(j+2) = [j = 0] p -
// c x_(j+1) - k x_j, summed until its terms vanish (within 1/2^j / j! of the sum, so to
// round-off in at most 30 terms).
#pragma once

namespace dropgrid {

class DampedMode {
 public:
  DampedMode(double k, double c) : k_(k), c_(c) {}
  double stiffness() const { return k_; }
  double damping() const { return c_; }
  /// x(t) and x'(t) from (x0, v0) under the constant load p.
  void response(double t, double x0, double v0, double p, double& x, double& v) const;
  /// The mode's energy with the load's potential, 1/2 v² + 1/2 k x² - p x: its fall over an
  /// interval is the damping's work there, c times the integral of v² (multiply the equation
  /// by x' and integrate).
  double energy(double x, double v, double p) const { return 0.5 * v * v + 0.5 * k_ * x * x - p * x; }

 private:
  void series(double t, double x0, double v0, double p, double& x, double& v) const;
  double k_, c_;
};

}  // namespace dropgrid
