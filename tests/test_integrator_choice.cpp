// analysis.integrator `auto` (core/drop/integrator_choice.hpp): which integrator it chooses, and
// that the premise of each choice holds on the model it was made for: exact where the model is
// small, erk where its steps are not held by stability (fewer steps than bdf at the same rtol;
// both cost about six K* applications a step), bdf where they are (erk then takes at least half
// the steps its stability estimate predicts, and more than bdf).
#include <gtest/gtest.h>

#include <numbers>

#include "core/drop/drop_problem.hpp"
#include "core/drop/drop_simulation.hpp"
#include "core/drop/integration_limits.hpp"
#include "core/generators/grid_generator.hpp"

namespace dropgrid {
namespace {

Model grid(int n, double rigidity_factor, double t_end) {
  GridSpec g;
  g.nx = g.ny = n;
  g.I *= rigidity_factor;
  g.J *= rigidity_factor;
  Model m = make_grid_model(g);
  m.analysis.t_end = t_end;
  m.analysis.output_interval = t_end / 10;
  m.output_nodes = {0};
  return m;
}

IntegratorChoice choice_for(const Model& m) {
  StructuralSystem s(m);
  DropProblem p(s);
  return p.integrator_choice();
}

DropResult run_with(Model m, Integrator integrator) {
  m.analysis.integrator = integrator;
  StructuralSystem s(m);
  DropProblem p(s);
  return simulate(p, {});
}

TEST(IntegratorChoice, AGivenIntegratorIsKept) {
  Model m = grid(5, 1, 0.002);
  m.analysis.integrator = Integrator::adams;
  const IntegratorChoice c = choice_for(m);
  EXPECT_EQ(c.method, Integrator::adams);
  EXPECT_FALSE(c.automatic);
  EXPECT_TRUE(c.reason.empty());
}

TEST(IntegratorChoice, AutoIsTheDefault) { EXPECT_EQ(Analysis{}.integrator, Integrator::automatic); }

TEST(IntegratorChoice, SmallModelsRunExact) {
  // 10 x 10 nodes: 100 massed DOFs, below kAutoExactDofs. The run says what it used and why.
  const Model m = grid(10, 1, 0.005);
  const DropResult r = run_with(m, Integrator::automatic);
  ASSERT_TRUE(r.complete) << r.failure;
  EXPECT_EQ(r.integrator.method, Integrator::exact);
  EXPECT_TRUE(r.integrator.automatic);
  EXPECT_NE(r.integrator.reason.find("100 massed DOFs"), std::string::npos) << r.integrator.reason;
  EXPECT_LT(r.energy.balance_error, 1e-11);  // exact's round-off (test_exact_integrator)
}

// auto chooses erk on m, and erk takes fewer steps than bdf there.
void expect_erk_in_fewer_steps(const Model& m) {
  const IntegratorChoice c = choice_for(m);
  EXPECT_EQ(c.method, Integrator::erk) << c.reason;
  const DropResult erk = run_with(m, Integrator::erk), bdf = run_with(m, Integrator::bdf);
  ASSERT_TRUE(erk.complete && bdf.complete);
  EXPECT_LT(erk.stats.steps, bdf.stats.steps);
}

// 15 x 15 nodes: 225 massed DOFs, above kAutoExactDofs.
TEST(IntegratorChoice, ANonStiffGridAboveTheLimitRunsErk) { expect_erk_in_fewer_steps(grid(15, 1, 0.004)); }

// 1e4 times the rigidities: a checkerboard mode of about 73 kHz (test_newton_solvers) that the
// impact sets ringing, undamped: bdf follows it as erk does, in more steps.
TEST(IntegratorChoice, AStiffUndampedGridRunsErk) { expect_erk_in_fewer_steps(grid(15, 1e4, 0.0005)); }

TEST(IntegratorChoice, AStiffDampedGridRunsBdfWhereErkIsHeldByStability) {
  // The same grid with 2 % Rayleigh damping at 20 and 400 Hz: at 73 kHz it is overdamped
  // (ratio about 3.5), so bdf steps over it once the impact's transient has died out (3 ms
  // here), and erk's steps are held by its fast root all the way.
  Model m = grid(15, 1e4, 0.003);
  const double w1 = 2 * std::numbers::pi * 20, w2 = 2 * std::numbers::pi * 400;
  m.damping.beta = 2 * 0.02 / (w1 + w2);
  m.damping.alpha = m.damping.beta * w1 * w2;
  const IntegratorChoice c = choice_for(m);
  EXPECT_EQ(c.method, Integrator::bdf) << c.reason;
  StructuralSystem s(m);
  DropProblem p(s);
  const StepLimit limit = rk4_step_limit(p);
  EXPECT_GT(limit.zeta, 1);
  const DropResult erk = run_with(m, Integrator::erk), bdf = run_with(m, Integrator::bdf);
  ASSERT_TRUE(erk.complete && bdf.complete);
  // The estimate is not pessimistic: erk really needs about t_end |λ| / kErkStability steps.
  EXPECT_GT(erk.stats.steps, 0.5 * m.analysis.t_end * limit.lambda / kErkStability);
  EXPECT_GT(erk.stats.steps, 3 * bdf.stats.steps);
}

TEST(IntegratorChoice, AStiffDashpotMakesAModelStiff) {
  // A dashpot between two neighbours of the grid: its rate c (1/m_a + 1/m_b) is far above the
  // structure's, and is in the estimate (unlike rk4's check, integration_limits.hpp).
  Model m = grid(15, 1, 0.002);
  const double mass = m.masses[0].m;
  m.dampers.push_back({0, 1, 1e3 * mass * 1e4});  // c / m = 1e7 1/s per end
  const IntegratorChoice c = choice_for(m);
  EXPECT_EQ(c.method, Integrator::bdf) << c.reason;
  EXPECT_NE(c.reason.find("2e+07"), std::string::npos) << c.reason;
}

}  // namespace
}  // namespace dropgrid
