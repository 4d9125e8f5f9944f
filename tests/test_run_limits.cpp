// Runs that cannot give a solution are refused or marked, never returned as if they had
// (issue 11): rk4 beyond its stability limit, a state that is no longer finite, an energy
// balance error above the thresholds, and a run stopped from outside.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/drop/drop_problem.hpp"
#include "core/drop/drop_simulation.hpp"
#include "core/drop/integration_limits.hpp"
#include "core/error.hpp"
#include "core/structure/modal_analysis.hpp"
#include "core/structure/structural_system.hpp"

namespace dropgrid {
namespace {

// n equal masses m in a line joined by n - 1 springs k (w DOFs only, all massed): a free-free
// chain, whose ω² are 4 k / m sin²(j π / (2 n)), j = 0 .. n - 1 (closed form of the chain's
// tridiagonal matrix).
Model spring_chain(int n, double k, double m) {
  Model model;
  model.units = UnitSystem::ips;
  model.gravity = standard_gravity(model.units);
  for (int i = 0; i < n; ++i) model.nodes.push_back({i + 1, 10.0 * i, 0.0});
  model.index_nodes();
  for (int i = 0; i + 1 < n; ++i) model.springs.push_back({i, i + 1, k});
  for (int i = 0; i < n; ++i) model.masses.push_back({i, m, 0, 0, false});
  model.output_nodes = {0};
  model.analysis.given = true;
  model.analysis.t_end = 0.01;
  model.analysis.output_interval = 1e-3;
  model.drop.given = true;
  model.drop.velocity = -100;
  return model;
}

double chain_omega2_max(int n, double k, double m) {
  const double s = std::sin((n - 1) * std::numbers::pi / (2.0 * n));
  return 4 * k / m * s * s;
}

// The highest frequency against the chain's closed form: dense below 200 massed DOFs, Lanczos
// above (its tolerance is 1e-6 relative; a Ritz value is a lower bound, hence the one-sided
// margin).
TEST(StepLimit, HighestFrequencyOfASpringChainIsItsClosedForm) {
  for (int n : {2, 7, 150, 600}) {
    StructuralSystem s(spring_chain(n, 2500.0, 0.05));
    const double exact = chain_omega2_max(n, 2500.0, 0.05);
    const double got = highest_omega2(s);
    EXPECT_NEAR(got / exact, 1.0, n <= 200 ? 1e-12 : 2e-6) << n << " masses";
  }
}

// A pad's elastic line adds k/m to ω² at its massed node: a single mass on an elastic pad
// (no structure at all) has exactly ω² = E A / (t m).
TEST(StepLimit, ElasticPadOnAMassIsItsOwnFrequency) {
  Model model = spring_chain(1, 0, 0.05);
  model.cushion_materials.push_back({"foam", 30.0, 1500.0, std::nullopt, {}});
  Cushion c;
  c.node = 0;
  c.material = 0;
  c.area = 4.0;
  c.thickness = 2.0;
  c.law = CushionLaw::elastic_plastic;
  model.cushions.push_back(c);
  StructuralSystem s(model);
  DropProblem p(s);
  const StepLimit limit = rk4_step_limit(p);
  EXPECT_NEAR(limit.lambda, std::sqrt(1500.0 * 4.0 / 2.0 / 0.05), 1e-9 * limit.lambda);
}

// rk4 with h just above the limit is refused at analysis.h; just below it runs and its energy
// balance stays small (the mode at the limit is barely damped by the method; at 1.3 times the
// limit it would grow by |R(i ω h)| > 1 every step).
TEST(StepLimit, Rk4BeyondTheLimitIsRefusedAndBelowItRuns) {
  Model model = spring_chain(7, 2500.0, 0.05);
  model.analysis.integrator = Integrator::rk4;
  model.analysis.h = 1e-6;
  StructuralSystem s(model);
  DropProblem p(s);
  const double h_max = kRk4StabilityLimit / std::sqrt(chain_omega2_max(7, 2500.0, 0.05));
  EXPECT_NEAR(rk4_step_limit(p).h_max, h_max, 1e-12 * h_max);

  model.analysis.h = 1.01 * h_max;
  StructuralSystem above_system(model);
  DropProblem above(above_system);
  try {
    simulate(above, {});
    FAIL() << "rk4 above its stability limit ran";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.key(), "analysis.h");
    EXPECT_NE(e.message().find("is unstable on this model"), std::string::npos) << e.message();
  }

  model.analysis.h = 0.5 * h_max;
  StructuralSystem below_system(model);
  DropProblem below(below_system);
  const DropResult r = simulate(below, {});
  EXPECT_TRUE(r.complete) << r.failure;
  EXPECT_LT(r.energy.balance_error, 1e-3);
}

// A dashpot is not in the estimate: a stiff one makes rk4 unstable anyway (its root -c/m is far
// outside the stability region). The state grows without bound; the run must end incomplete,
// never with inf or NaN results called complete.
TEST(RunLimits, AStateThatIsNoLongerFiniteEndsTheRunIncomplete) {
  Model model = spring_chain(2, 10.0, 0.05);
  model.dampers.push_back({0, 1, 5e4});  // relative motion: λ = -c (1/m + 1/m) = -2e6 1/s; with h = 1e-5, λ h = -20
  model.loads.push_back({0, 10.0});      // sets the relative motion going
  model.analysis.integrator = Integrator::rk4;
  model.analysis.h = 1e-5;
  model.analysis.t_end = 0.05;
  StructuralSystem s(model);
  DropProblem p(s);
  const DropResult r = simulate(p, {});
  EXPECT_FALSE(r.complete);
  EXPECT_NE(r.failure.find("no longer finite"), std::string::npos) << r.failure;
  EXPECT_LT(r.t_reached, model.analysis.t_end);
}

// The energy balance error decides: above kEnergyWarning a warning (above kEnergyFailure the run
// is not complete, as the test above can end). bdf at the loosest tolerance allowed (1e-2) on a
// stiff chain leaves a balance error between the two; at the default tolerance none.
TEST(RunLimits, EnergyBalanceAboveTheThresholdsWarnsOrFails) {
  Model model = spring_chain(7, 2500.0, 0.05);
  model.analysis.t_end = 0.2;
  model.analysis.output_interval = 0.01;
  model.analysis.integrator = Integrator::bdf;
  model.analysis.rtol = 1e-2;
  model.analysis.atol = 1e-2;
  StructuralSystem loose_system(model);
  DropProblem loose(loose_system);
  const DropResult r = simulate(loose, {});
  // 1.7e-3 when written; the case must stay between the thresholds to test the warning.
  ASSERT_GT(r.energy.balance_error, kEnergyWarning) << "the case no longer shows a loose balance";
  ASSERT_LT(r.energy.balance_error, kEnergyFailure) << "the case no longer shows a loose balance";
  EXPECT_TRUE(r.complete);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("energy balance error"), std::string::npos) << r.warnings[0];

  model.analysis.rtol = Analysis{}.rtol;
  model.analysis.atol = Analysis{}.atol;
  StructuralSystem tight_system(model);
  DropProblem tight(tight_system);
  const DropResult ok = simulate(tight, {});
  EXPECT_TRUE(ok.complete);
  EXPECT_TRUE(ok.warnings.empty());
  EXPECT_LT(ok.energy.balance_error, kEnergyWarning);
}

// A stop asked by the observer (SIGINT in the program) ends the run after that step, marked.
TEST(RunLimits, AStopRequestEndsTheRunMarkedInterrupted) {
  Model model = spring_chain(7, 2500.0, 0.05);
  model.analysis.integrator = Integrator::bdf;  // many steps (auto's exact needs 3 for this run)
  StructuralSystem s(model);
  DropProblem p(s);
  DropObserver obs;
  int steps = 0;
  obs.step = [&](double, long) { ++steps; };
  obs.stop = [&] { return steps >= 5; };
  const DropResult r = simulate(p, obs);
  EXPECT_FALSE(r.complete);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(steps, 5);
  EXPECT_NE(r.failure.find("interrupted at t = "), std::string::npos) << r.failure;
  EXPECT_LT(r.t_reached, model.analysis.t_end);
}

}  // namespace
}  // namespace dropgrid
