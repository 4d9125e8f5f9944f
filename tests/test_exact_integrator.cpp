// The exact integrator's parts against solutions it does not compute itself: the modal
// equation against the textbook forms of each damping regime (in long double), a piece against
// the matrix exponential of its first-order system (Eigen's MatrixFunctions, Pade with scaling
// and squaring), the damping's work against a quadrature of its power.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/error.hpp"
#include "core/ode/damped_mode.hpp"
#include "core/ode/piece_propagator.hpp"
#include "core/structure/dense_condensation.hpp"
#include "core/structure/structural_system.hpp"
#include "tests/model_builders.hpp"

namespace dropgrid {
namespace {

using ld = long double;

// x'' + c x' + k x = p from (x0, v0), by the characteristic roots (the form of any textbook),
// in long double.
void textbook(ld k, ld c, ld p, ld x0, ld v0, ld t, ld& x, ld& v) {
  if (k == 0) {
    if (c == 0) {
      x = x0 + v0 * t + p * t * t / 2;
      v = v0 + p * t;
    } else {
      const ld e = std::exp(-c * t);
      v = v0 * e + p / c * (1 - e);
      x = x0 + (v0 - p / c) * (1 - e) / c + p * t / c;
    }
    return;
  }
  const ld xs = p / k, y0 = x0 - xs, s = c / 2, d = s * s - k;
  if (d < 0) {
    const ld w = std::sqrt(-d), a = y0, b = (v0 + s * y0) / w, e = std::exp(-s * t);
    x = xs + e * (a * std::cos(w * t) + b * std::sin(w * t));
    v = e * (-s * (a * std::cos(w * t) + b * std::sin(w * t)) + w * (-a * std::sin(w * t) + b * std::cos(w * t)));
  } else if (d == 0) {
    const ld a = y0, b = v0 + s * y0, e = std::exp(-s * t);
    x = xs + (a + b * t) * e;
    v = (b - s * (a + b * t)) * e;
  } else {
    const ld r1 = -s + std::sqrt(d), r2 = -s - std::sqrt(d);
    const ld b = (v0 - r1 * y0) / (r2 - r1), a = y0 - b;  // y = a e^(r1 t) + b e^(r2 t)
    x = xs + a * std::exp(r1 * t) + b * std::exp(r2 * t);
    v = a * r1 * std::exp(r1 * t) + b * r2 * std::exp(r2 * t);
  }
}

TEST(DampedMode, EveryRegimeMatchesTheTextbookSolution) {
  // Each regime at times across the switch between the Taylor series ((|c| + sqrt|k|) t <= 1/2)
  // and the closed forms, up to 200 periods. Tolerance: a few ulps of the motion's scale (the
  // amplitude plus the static offset), 1e-13 of it, as the phases w t up to ~1e3 rad carry
  // about 1e3 ulps of absolute phase error in double.
  struct Case {
    double k, c;
  };
  const Case cases[] = {{4e4, 0},      {4e4, 20},  {4e4, 400},  {4e4, 400.0000001}, {4e4, 2000}, {0, 0},
                        {0, 30},       {-900, 0},  {-900, 50},  {1e-3, 0},          {2.5e9, 0},  {2.5e9, 1e3}};
  const double x0 = 0.3, v0 = -120, p = -386;
  for (const Case& cs : cases) {
    const DampedMode mode(cs.k, cs.c);
    for (double t : {1e-9, 1e-6, 1e-4, 2.4e-3, 2.6e-3, 1e-2, 0.1, 3.0}) {
      if (cs.k < 0 && t > 0.1) continue;  // unstable: e^(30 t) grows past any useful scale
      double x, v;
      mode.response(t, x0, v0, p, x, v);
      ld xr, vr;
      textbook(cs.k, cs.c, p, x0, v0, t, xr, vr);
      const double scale_x = std::abs(x0) + std::abs(v0) * t + std::abs(p) * t * t + std::abs(static_cast<double>(xr)) +
                             (cs.k != 0 ? std::abs(p / cs.k) : 0.0);
      const double scale_v = std::abs(v0) + std::abs(p) * t + std::abs(static_cast<double>(vr)) +
                             std::sqrt(std::abs(cs.k)) * scale_x;
      EXPECT_NEAR(x, static_cast<double>(xr), 1e-13 * scale_x) << "k " << cs.k << " c " << cs.c << " t " << t;
      EXPECT_NEAR(v, static_cast<double>(vr), 1e-13 * scale_v) << "k " << cs.k << " c " << cs.c << " t " << t;
    }
  }
}

TEST(DampedMode, EnergyFallIsTheDampingWork) {
  // 1/2 v² + 1/2 k x² - p x falls by c times the integral of v² (Simpson's rule on 20000
  // intervals of a 12-period span: its error ~ (w h)^4 / 180 ~ 1e-12 of the work).
  const double k = 4e4, c = 12, p = -386, x0 = 0.01, v0 = -150, T = 12 * 2 * M_PI / 200;
  const DampedMode mode(k, c);
  const int n = 20000;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    double x, v;
    mode.response(T * i / n, x0, v0, p, x, v);
    sum += (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2)) * v * v;
  }
  const double work = c * sum * T / n / 3;
  double x, v;
  mode.response(T, x0, v0, p, x, v);
  EXPECT_NEAR(mode.energy(x0, v0, p) - mode.energy(x, v, p), work, 1e-10 * work);
}

// The exact state of M q'' + C q' + K q = f at t by the exponential of the augmented
// first-order matrix [0 I 0; -M⁻¹K -M⁻¹C M⁻¹f; 0 0 0].
Eigen::VectorXd by_exponential(const Eigen::VectorXd& m, const Eigen::MatrixXd& c, const Eigen::MatrixXd& k,
                               const Eigen::VectorXd& f, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0, double t) {
  const int n = static_cast<int>(m.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n + 1, 2 * n + 1);
  a.block(0, n, n, n).setIdentity();
  a.block(n, 0, n, n) = -(m.cwiseInverse().asDiagonal() * k);
  a.block(n, n, n, n) = -(m.cwiseInverse().asDiagonal() * c);
  a.block(n, 2 * n, n, 1) = m.cwiseInverse().cwiseProduct(f);
  Eigen::VectorXd z(2 * n + 1);
  z << q0, v0, 1.0;
  // In long double: over hundreds of radians of an undamped mode the squarings of a double
  // exponential lose ~1e-10 (its energy drifts by 6e-13 where the modal solution keeps 7e-14).
  using MatrixL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  const MatrixL e = (a.cast<long double>() * static_cast<long double>(t)).exp();
  return (e * z.cast<long double>()).cast<double>();
}

// A free chain of three masses and two springs (one rigid-body mode), with a dashpot across the
// first spring only (coupling the flexible modes) or Rayleigh damping (not coupling them).
struct Chain {
  Eigen::VectorXd m{{2.0, 1.0, 3.0}}, f{{-10.0, 4.0, -2.0}}, q0{{0.1, -0.2, 0.05}}, v0{{-30.0, -25.0, -40.0}};
  Eigen::MatrixXd k{{3e4, -3e4, 0}, {-3e4, 5e4, -2e4}, {0, -2e4, 2e4}};
  Eigen::MatrixXd dashpot() const {
    Eigen::MatrixXd c = Eigen::MatrixXd::Zero(3, 3);
    c << 40, -40, 0, -40, 40, 0, 0, 0, 0;
    return c;
  }
  Eigen::MatrixXd rayleigh() const { return Eigen::MatrixXd(3.0 * m.asDiagonal()) + 2e-4 * k; }
};

void expect_matches_exponential(const Chain& ch, const Eigen::MatrixXd& c, bool classical) {
  const PiecePropagator piece(ch.m, c, ch.k);
  EXPECT_EQ(piece.classical(), classical);
  const PiecePropagator::Trajectory tr(piece, ch.q0.data(), ch.v0.data(), ch.f);
  for (double t : {1e-5, 3e-3, 0.05, 0.4}) {
    const Eigen::VectorXd ref = by_exponential(ch.m, c, ch.k, ch.f, ch.q0, ch.v0, t);
    Eigen::VectorXd q(3), v(3);
    tr.at(t, q.data(), v.data());
    // Tolerance: 1e-12 of the motion's scale for uncoupled modes, the modal solution's phase
    // error over ~100 rad (the long double exponential's is ~1e-15); 1e-10 where the damping
    // couples them, the round-off of the first-order eigenvectors times their condition (~1e3).
    const double tol = classical ? 1e-12 : 1e-10;
    const double sq = ref.head(3).cwiseAbs().maxCoeff() + 1, sv = ref.segment(3, 3).cwiseAbs().maxCoeff() + 1;
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(q(i), ref(i), tol * sq) << "t " << t << " q" << i;
      EXPECT_NEAR(v(i), ref(3 + i), tol * sv) << "t " << t << " v" << i;
    }
    // motion(): the same q, v and the equations' acceleration.
    double mo[4];
    tr.motion(t, 1, mo);
    EXPECT_NEAR(mo[0], q(1), tol * sq);
    EXPECT_NEAR(mo[1], v(1), tol * sv);
    const double a1 = (ch.f(1) - ch.k.row(1).dot(q) - c.row(1).dot(v)) / ch.m(1);
    EXPECT_NEAR(mo[2], a1, 1e-9 * (std::abs(a1) + 1));
  }
}

TEST(PiecePropagator, RayleighDampedChainMatchesTheMatrixExponential) { expect_matches_exponential(Chain{}, Chain{}.rayleigh(), true); }

TEST(PiecePropagator, DashpotCoupledChainMatchesTheMatrixExponential) { expect_matches_exponential(Chain{}, Chain{}.dashpot(), false); }

TEST(PiecePropagator, UndampedChainMatchesTheMatrixExponential) {
  expect_matches_exponential(Chain{}, Eigen::MatrixXd::Zero(3, 3), true);
}

TEST(PiecePropagator, DampingWorkIsTheIntegralOfItsPower) {
  // The coupled case: H's fall against Simpson's rule on v' C v (4000 intervals over 0.1 s,
  // w h <= 0.006: error ~1e-12 of the work).
  const Chain ch;
  const Eigen::MatrixXd c = ch.dashpot();
  const PiecePropagator piece(ch.m, c, ch.k);
  const PiecePropagator::Trajectory tr(piece, ch.q0.data(), ch.v0.data(), ch.f);
  const int n = 4000;
  const double T = 0.1;
  double sum = 0;
  Eigen::VectorXd q(3), v(3);
  for (int i = 0; i <= n; ++i) {
    tr.at(T * i / n, q.data(), v.data());
    sum += (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2)) * v.dot(c * v);
  }
  const double quadrature = sum * T / n / 3;
  double work = 0;
  tr.at(T, q.data(), v.data(), &work);
  EXPECT_NEAR(work, quadrature, 1e-9 * quadrature);
}

TEST(PiecePropagator, DashpotHoldingTheRigidBodyModeMatchesTheMatrixExponential) {
  // A dashpot from mass 0 to the ground damps the chain's rigid-body mode and couples it to
  // the others: the held rigid mode joins the first-order block by its velocity.
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(3, 3);
  c(0, 0) = 50;
  expect_matches_exponential(Chain{}, c, false);
}

TEST(PiecePropagator, TwoRigidModesOneHeldByADashpot) {
  // Two free masses joined by nothing but a dashpot, and a third on a spring to the second: two
  // rigid-body modes, of which the damping holds one (their relative motion) and not the other
  // (the common translation).
  Chain ch;
  ch.k << 0, 0, 0, 0, 2e4, -2e4, 0, -2e4, 2e4;
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(3, 3);
  c << 30, -30, 0, -30, 30, 0, 0, 0, 0;
  expect_matches_exponential(ch, c, false);
}

TEST(PiecePropagator, FreeFreeBeamVibratesAtTheEulerBernoulliFrequency) {
  // A free-free uniform beam, 60 members of 1 in with EI = 1e6 lb in² and 0.001 lb s²/in at
  // each node (half at the ends), started at rest in the first Euler-Bernoulli free-free mode
  // shape: its motion is q0 cos(w1 t) with w1 = (4.7300408)² sqrt(EI / (mu L^4)) (mu the mass
  // per length). Measured as the projection q(t)' M q0 / q0' M q0 against cos(w1 t) over one
  // period: the lumped discretization moves w1 by ~(beta h)²/... ~1e-4 and the shape's other
  // modes are ~1e-3 of it; 5e-3 allows both.
  const int n = 60;
  const double L = n * 1.0, EI = 1e6, m = 0.001, mu = m / 1.0;
  const Model model = testing::line_model(n, 1.0, EI, 0, m, true);
  StructuralSystem system(model);
  const Eigen::MatrixXd k = dense_condensed_stiffness(system.condensed().blocks());
  const Vector mass = system.condensed_mass();
  ASSERT_EQ(mass.size(), n + 1);  // the w of every node; the rotations are condensed
  const double bl = 4.730040744862704, b = bl / L;
  const double sigma = (std::cosh(bl) - std::cos(bl)) / (std::sinh(bl) - std::sin(bl));
  Vector q0(n + 1);
  for (int i = 0; i <= n; ++i) {
    const double x = i * 1.0;
    q0(i) = 1e-3 * (std::cosh(b * x) + std::cos(b * x) - sigma * (std::sinh(b * x) + std::sin(b * x)));
  }
  const Vector v0 = Vector::Zero(n + 1), f = Vector::Zero(n + 1);
  const PiecePropagator piece(mass, Eigen::MatrixXd::Zero(n + 1, n + 1), k);
  const PiecePropagator::Trajectory tr(piece, q0.data(), v0.data(), f);
  const double w1 = bl * bl * std::sqrt(EI / (mu * L * L * L * L));
  const double norm = q0.dot(mass.cwiseProduct(q0));
  Vector q(n + 1), v(n + 1);
  for (int i = 1; i <= 16; ++i) {
    const double t = i * (2 * M_PI / w1) / 16;
    tr.at(t, q.data(), v.data());
    EXPECT_NEAR(q.dot(mass.cwiseProduct(q0)) / norm, std::cos(w1 * t), 5e-3) << "t = " << t;
  }
}

}  // namespace
}  // namespace dropgrid
