// The C boundary of the SUNDIALS adapter (core/ode/time_integrator.hpp), on y' = -y, whose
// solution e^-t is known in closed form: a callback's exception comes back to the caller intact;
// a RecoverableError makes CVODE retry the step (and the run still ends at e^-t within the
// tolerance), where any other failure ends it; SUNDIALS's failures name the call and the flag.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "core/linalg/block_cholesky.hpp"
#include "core/linalg/parallel.hpp"
#include "core/ode/time_integrator.hpp"

namespace dropgrid {
namespace {

// What the test systems share: no roots, and the gamma of the last Newton set-up.
class TestSystem : public OdeSystem {
 public:
  int root_count() const override { return 0; }
  void roots(double, const double*, double*) override {}
  bool newton_setup(double gamma) override {
    gamma_ = gamma;
    return true;
  }

 protected:
  double gamma_ = 0;
};

// y' = -y with exact Newton solves of (I + gamma) x = b. Failures are injected at the first call
// after t_fail (once, or on every call).
class Decay final : public TestSystem {
 public:
  enum class Fail { none, rhs_recoverable, rhs_fatal, newton_recoverable, newton_fatal, rhs_always_recoverable };
  Fail fail = Fail::none;
  double t_fail = 0.5;
  int failures = 0;
  int calls = 0;
  double t_last = 0;

  int size() const override { return 1; }
  void rhs(double t, const double* y, double* ydot) override {
    t_last = t;
    ++calls;
    // Always: every call after the first 20 (a time barrier would let CVODE creep up to it).
    if ((fail == Fail::rhs_always_recoverable && calls > 20) || (t > t_fail && failures == 0 && fail == Fail::rhs_recoverable)) {
      ++failures;
      throw RecoverableError("rhs cannot be evaluated at t = " + std::to_string(t));
    }
    if (t > t_fail && fail == Fail::rhs_fatal) throw std::runtime_error("broken right-hand side");
    ydot[0] = -y[0];
  }
  void newton_solve(const double* b, double* x) override {
    if (t_last > t_fail && failures == 0 && fail == Fail::newton_recoverable) {
      ++failures;
      throw RecoverableError("Newton solve failed once");
    }
    if (t_last > t_fail && fail == Fail::newton_fatal) throw std::runtime_error("broken Newton solve");
    x[0] = b[0] / (1 + gamma_);
  }
};

// Integrates to t = 1; returns y(1).
double run(Decay& p, Integrator method, IntegratorStats* stats = nullptr) {
  IntegratorOptions o;
  o.method = method;
  o.rtol = 1e-8;
  o.atol = 1e-12;
  o.t_stop = 1.0;
  o.iterative_newton = false;
  Vector y(1);
  y(0) = 1.0;
  TimeIntegrator integ(p, o, 0.0, y);
  double t = 0;
  while (t < 1.0) integ.step(t, y);
  if (stats) *stats = integ.stats();
  return y(0);
}

// Tolerance of the checks against e^-1: rtol 1e-8 per step, global error a few hundred times
// that over the run at most.
constexpr double kTol = 1e-6;

TEST(TimeIntegrator, RecoverableRightHandSideFailureIsRetriedByCvode) {
  for (Integrator m : {Integrator::bdf, Integrator::adams}) {
    Decay p;
    p.fail = Decay::Fail::rhs_recoverable;
    IntegratorStats s;
    const double y1 = run(p, m, &s);
    EXPECT_EQ(p.failures, 1);
    EXPECT_EQ(s.recoverable_failures, 1);
    EXPECT_NEAR(y1, std::exp(-1.0), kTol) << integrator_name(m);
  }
}

TEST(TimeIntegrator, RecoverableNewtonFailureIsRetriedByCvode) {
  Decay p;
  p.fail = Decay::Fail::newton_recoverable;
  IntegratorStats s;
  const double y1 = run(p, Integrator::bdf, &s);
  EXPECT_EQ(p.failures, 1);
  EXPECT_EQ(s.recoverable_failures, 1);
  EXPECT_NEAR(y1, std::exp(-1.0), kTol);
}

TEST(TimeIntegrator, FatalCallbackExceptionsComeBackIntact) {
  for (Integrator m : {Integrator::bdf, Integrator::erk}) {
    Decay p;
    p.fail = Decay::Fail::rhs_fatal;
    try {
      run(p, m);
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "broken right-hand side");  // the callback's own exception, not a SolverError
      EXPECT_EQ(dynamic_cast<const SolverError*>(&e), nullptr);
    }
  }
  Decay p;
  p.fail = Decay::Fail::newton_fatal;
  EXPECT_THROW(
      {
        try {
          run(p, Integrator::bdf);
        } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "broken Newton solve");
          throw;
        }
      },
      std::runtime_error);
}

// A state where the right-hand side never works: CVODE gives up after its retries, and the
// message names the flag and the last recoverable failure.
TEST(TimeIntegrator, RepeatedRecoverableFailuresEndInASolverErrorNamingTheFlag) {
  Decay p;
  p.fail = Decay::Fail::rhs_always_recoverable;
  try {
    run(p, Integrator::bdf);
    ADD_FAILURE() << "no exception";
  } catch (const SolverError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("CV_"), std::string::npos) << m;
    EXPECT_NE(m.find("rhs cannot be evaluated"), std::string::npos) << m;
  }
}

TEST(TimeIntegrator, SundialsFailuresNameTheCallAndTheFlag) {
  Decay p;
  IntegratorOptions o;
  o.t_stop = 1.0;
  Vector y(1);
  y(0) = 1.0;
  TimeIntegrator integ(p, o, 0.0, y);
  double t = 0;
  integ.step(t, y);
  Vector out(1);
  try {
    integ.dense(t + 10.0, 0, out);  // far outside the last step
    ADD_FAILURE() << "no exception";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("dense output failed (CV_BAD_T)"), std::string::npos) << e.what();
  }
}

// y'' = -omega² y, y(0) = 1, y'(0) = 0: y = cos(omega t). Newton systems solved exactly.
class Oscillator final : public TestSystem {
 public:
  static constexpr double kOmega = 2 * 3.141592653589793;
  int size() const override { return 2; }
  void rhs(double, const double* y, double* ydot) override {
    ydot[0] = y[1];
    ydot[1] = -kOmega * kOmega * y[0];
  }
  void newton_solve(const double* b, double* x) override {
    // (I - gamma J) x = b, J = [0 1; -w² 0]: [1, -g; g w², 1] x = b.
    const double g = gamma_, w2 = kOmega * kOmega, det = 1 + g * g * w2;
    x[0] = (b[0] + g * b[1]) / det;
    x[1] = (b[1] - g * w2 * b[0]) / det;
  }
};

// |y(1) - cos(omega)| with fixed steps h (t = 1 is a whole number of steps).
double fixed_step_error(Integrator method, int order, double h) {
  Oscillator osc;
  IntegratorOptions o;
  o.method = method;
  o.h = h;
  o.max_order = order;
  o.t_stop = 1.0;
  o.iterative_newton = false;
  Vector y(2);
  y << 1.0, 0.0;
  TimeIntegrator integ(osc, o, 0.0, y);
  double t = 0;
  while (t < 1.0 - 1e-12) integ.step(t, y);
  // Displacement and scaled velocity: at t = 1 (one period) the displacement alone sees only the
  // amplitude error, of an order higher than the phase error that the velocity shows.
  const double w = Oscillator::kOmega;
  return std::max(std::abs(y(0) - std::cos(w)), std::abs(y(1) + w * std::sin(w)) / w);
}

// Observed order p = log2(e(h) / e(h/2)) over two halvings. The theory: rk4 is of order 4, BDF at order 1
// (backward Euler) of order 1. Tolerance 0.15 on p: the steps are small enough (omega h <= 0.13)
// that the next term of the error expansion changes p by less than that (measured: 3.98-4.00 and
// 0.99-1.01). CVODE offers no fixed order above 1 at a fixed step: it changes the order only
// together with the step (when the step would grow by 1.5 or more), which hmin = hmax = h
// forbids, so it stays at its starting order 1 (measured: max order 2 or 3 still give order 1,
// with the error test loose or tight). Higher BDF orders are checked through their tolerance
// (M37 against its exact solution, the closed-form tests), not here.
TEST(TimeIntegrator, ObservedOrderUnderStepHalving) {
  struct Case { Integrator method; int order; double h; double expected; };
  for (const Case c : {Case{Integrator::rk4, 0, 1.0 / 50, 4.0}, Case{Integrator::bdf, 1, 1.0 / 400, 1.0}}) {
    const double e1 = fixed_step_error(c.method, c.order, c.h), e2 = fixed_step_error(c.method, c.order, c.h / 2),
                 e3 = fixed_step_error(c.method, c.order, c.h / 4);
    EXPECT_NEAR(std::log2(e1 / e2), c.expected, 0.15) << integrator_name(c.method) << " order " << c.order << ": " << e1 << ", " << e2;
    EXPECT_NEAR(std::log2(e2 / e3), c.expected, 0.15) << integrator_name(c.method) << " order " << c.order << ": " << e2 << ", " << e3;
  }
}

// An exception inside BlockCholesky's parallel solve (a block whose factorization failed) comes
// out of the OpenMP region as the exception; without the carrier the program would terminate.
TEST(TimeIntegrator, ExceptionsLeaveOpenMpRegionsAsExceptions) {
  const int n = 2 * static_cast<int>(kParallelThreshold) + 17;
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, i == n - 2 ? -1.0 : 4.0);  // the second chain is not positive definite
    if (i + 2 < n) t.emplace_back(i + 2, i, 1.0);
  }
  SparseMatrix a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  BlockCholesky blocks;
  ASSERT_FALSE(blocks.factorize(a).ok());
  ASSERT_EQ(blocks.blocks(), 2);
  EXPECT_THROW(blocks.solve(Vector::Ones(n)), UsageError);
}

}  // namespace
}  // namespace dropgrid
