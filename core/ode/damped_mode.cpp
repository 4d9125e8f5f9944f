#include "core/ode/damped_mode.hpp"

#include <cmath>
#include <limits>

namespace dropgrid {

void DampedMode::series(double t, double x0, double v0, double p, double& x, double& v) const {
  // Derivatives at 0: d0 = x0, d1 = v0, d(j+2) = [j = 0] p - c d(j+1) - k dj. Terms of x are
  // dj t^j / j!, of v d(j+1) t^j / j!.
  double dj = x0, dj1 = v0;  // d_j, d_(j+1)
  double term = 1;           // t^j / j!
  x = 0;
  v = 0;
  const double eps = std::numeric_limits<double>::epsilon();
  for (int j = 0; j < 60; ++j) {
    const double tx = dj * term, tv = dj1 * term;
    x += tx;
    v += tv;
    if (j > 2 && std::abs(tx) <= eps * std::abs(x) * 1e-2 && std::abs(tv) <= eps * std::abs(v) * 1e-2) break;
    const double dj2 = (j == 0 ? p : 0.0) - c_ * dj1 - k_ * dj;
    dj = dj1;
    dj1 = dj2;
    term *= t / (j + 1);
  }
}

void DampedMode::response(double t, double x0, double v0, double p, double& x, double& v) const {
  if ((std::abs(c_) + std::sqrt(std::abs(k_))) * t <= 0.5) return series(t, x0, v0, p, x, v);
  if (k_ == 0) {  // rigid-body mode
    if (c_ == 0) {
      x = x0 + v0 * t + 0.5 * p * t * t;
      v = v0 + p * t;
      return;
    }
    const double s1 = -std::expm1(-c_ * t) / c_;  // the integral of e^(-c s) up to t; c t > 1/2 here
    v = v0 * std::exp(-c_ * t) + p * s1;
    x = x0 + v0 * s1 + p * (t - s1) / c_;
    return;
  }
  const double sigma = 0.5 * c_, d = sigma * sigma - k_;
  double ec, es;  // e^(-sigma t) C(t), e^(-sigma t) S(t)
  if (d < 0) {
    const double w = std::sqrt(-d), e = std::exp(-sigma * t);
    ec = e * std::cos(w * t);
    es = e * std::sin(w * t) / w;
  } else if (d == 0) {
    ec = std::exp(-sigma * t);
    es = t * ec;
  } else {
    const double m = std::sqrt(d);
    if (m * t < 1) {
      const double e = std::exp(-sigma * t);
      ec = e * std::cosh(m * t);
      es = e * std::sinh(m * t) / m;
    } else {  // as two exponentials, which neither overflow nor cancel here
      const double r1 = -k_ / (sigma + m), r2 = -(sigma + m);  // the roots, r1 without cancellation
      const double e1 = std::exp(r1 * t), e2 = std::exp(r2 * t);
      ec = 0.5 * (e1 + e2);
      es = 0.5 * (e1 - e2) / m;
    }
  }
  const double xs = p / k_, y0 = x0 - xs;
  x = xs + ec * y0 + es * (v0 + sigma * y0);
  v = ec * v0 - es * (k_ * y0 + sigma * v0);
}

}  // namespace dropgrid
