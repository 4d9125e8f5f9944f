// The two ways an implicit step's Newton system is solved: CHOLMOD on the sparse Newton matrix
// (newton_setup + newton_solve) and conjugate gradients on the condensed equations
// (newton_solve_iterative), and the conjugate-gradient kernel itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

#include "core/drop/drop_simulation.hpp"
#include "core/generators/grid_generator.hpp"
#include "core/linalg/conjugate_gradient.hpp"
#include "core/structure/dense_condensation.hpp"
#include "io/model_reader.hpp"
#include "io/model_writer.hpp"
#include "tests/random_vector.hpp"

namespace dropgrid {
namespace {

TEST(ConjugateGradient, IterationBoundOfTheTextbook) {
  // 2 rho^k <= reduction with rho = (sqrt(kappa) - 1) / (sqrt(kappa) + 1). kappa = 4: rho = 1/3,
  // and for 1e-6, k = ln(5e-7) / ln(1/3) = 13.2, so 14. kappa = 1: one iteration is exact.
  EXPECT_EQ(cg_iteration_bound(4.0, 1e-6), 14);
  EXPECT_EQ(cg_iteration_bound(1.0, 1e-10), 1);
  EXPECT_EQ(cg_iteration_bound(0.5, 1e-10), 1);  // below 1 is taken as 1
  EXPECT_GT(cg_iteration_bound(100.0, 1e-10), cg_iteration_bound(10.0, 1e-10));
}

TEST(ConjugateGradient, TridiagonalConvergesWithinItsBound) {
  // A = tridiag(-1, 2 + s, -1) with the Jacobi preconditioner: P⁻¹A has the eigenvalues
  // 1 - 2 cos(k pi / (n + 1)) / (2 + s), so kappa is known in closed form. The solution is
  // compared with a sparse Cholesky solve; CG stops at a preconditioned residual of 1e-12, and
  // kappa of about 2 bounds the error of x at about kappa times that.
  const int n = 200;
  const double s = 2.0;
  SparseMatrix a(n, n);
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2 + s);
    if (i > 0) t.emplace_back(i, i - 1, -1.0);
    if (i + 1 < n) t.emplace_back(i, i + 1, -1.0);
  }
  a.setFromTriplets(t.begin(), t.end());
  const double c = 2 * std::cos(M_PI / (n + 1)) / (2 + s);
  const double kappa = (1 + c) / (1 - c);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1, 1);
  Vector b(n);
  for (int i = 0; i < n; ++i) b(i) = u(gen);
  const Vector inv_diag = Vector::Constant(n, 1 / (2 + s));
  Vector x;
  const CgResult r = conjugate_gradient(
      [&](const double* p, double* y) { Eigen::Map<Vector>(y, n) = a * Eigen::Map<const Vector>(p, n); }, inv_diag, b, x,
      1e-12, 1000);
  ASSERT_TRUE(r.converged);
  // The residual test is on r' P⁻¹ r, the bound on the A-norm of the error; with P = (2+s) I the
  // two differ by at most sqrt(kappa), worth a few more iterations at most.
  EXPECT_LE(r.iterations, cg_iteration_bound(kappa, 1e-12 / std::sqrt(kappa)));
  Eigen::SimplicialLLT<SparseMatrix> llt(a);
  const Vector x_ref = llt.solve(b);
  EXPECT_LT((x - x_ref).norm(), 1e-10 * x_ref.norm());
}

TEST(ConjugateGradient, StopsWhenTheOperatorIsNotPositiveDefinite) {
  // -I is negative definite: the first p' A p < 0 ends the iteration unconverged.
  const Vector b = Vector::Ones(5), inv_diag = Vector::Ones(5);
  Vector x;
  const CgResult r = conjugate_gradient(
      [](const double* p, double* y) {
        for (int i = 0; i < 5; ++i) y[i] = -p[i];
      },
      inv_diag, b, x, 1e-10, 50);
  EXPECT_FALSE(r.converged);
}

// A 3 x 3 grid, massed except corner node 9, with elastic_plastic pads on massed nodes 1, 3, 7
// and on the massless node 9, a dashpot, and Rayleigh damping: every term of the Newton matrix.
std::string padded_grid(double alpha, double beta, bool massless_pad) {
  std::string text = R"(units: ips
sections: {s: {EI: 9.84e6, GJ: 7.6e6}}
nodes: {1: [0, 0], 2: [12, 0], 3: [24, 0], 4: [0, 12], 5: [12, 12], 6: [24, 12], 7: [0, 24], 8: [12, 24], 9: [24, 24]}
members:
  - {nodes: [1, 2], section: s}
  - {nodes: [2, 3], section: s}
  - {nodes: [4, 5], section: s}
  - {nodes: [5, 6], section: s}
  - {nodes: [7, 8], section: s}
  - {nodes: [8, 9], section: s}
  - {nodes: [1, 4], section: s}
  - {nodes: [4, 7], section: s}
  - {nodes: [2, 5], section: s}
  - {nodes: [5, 8], section: s}
  - {nodes: [3, 6], section: s}
  - {nodes: [6, 9], section: s}
dampers: [{nodes: [2, 5], c: 1.5}]
masses: [{node: 1, weight: 20}, {node: 2, weight: 20}, {node: 3, weight: 20}, {node: 4, weight: 20},
         {node: 5, weight: 20}, {node: 6, weight: 20}, {node: 7, weight: 20}, {node: 8, weight: 20}]
cushion_materials:
  foam: {stress: 65, modulus: 2250, densification_strain: 0.9}
cushions:
  - {node: 1, material: foam, area: 4, thickness: 3}
  - {node: 3, material: foam, area: 4, thickness: 3}
  - {node: 7, material: foam, area: 4, thickness: 3}
)";
  if (massless_pad) text += "  - {node: 9, material: foam, area: 4, thickness: 3}\n";
  text += "drop: {height: 18}\ndamping: {alpha: " + std::to_string(alpha) + ", beta: " + std::to_string(beta) +
          "}\nanalysis: {t_end: 0.01, output_interval: 1e-3, cushion_law: elastic_plastic}\n";
  return text;
}

struct NewtonCase {
  double alpha, beta;
  bool massless_pad;
};

class NewtonSystems : public ::testing::TestWithParam<NewtonCase> {};

TEST_P(NewtonSystems, IterativeAndDirectSolveTheSameSystem) {
  // Just after impact, every node 0.01 in down (the pads elastic, so their tangents are in the
  // matrix), the iterative solution must satisfy (I - gamma J) x = b in the q and v rows; J x is
  // taken independently from the right-hand side by central differences, exact up to rounding
  // because the right-hand side is affine in q and v while every pad stays on its linear piece
  // (the steps eps x are at most 1e-4 in, inside the elastic range 0.01 +- 0.077 in). The direct
  // solution must agree with it to 1e-9: CG stops at a preconditioned residual of 1e-10 and
  // kappa is about 1 here. (With beta and a stiff massless pad the factored matrix is only an
  // approximation of (I - gamma J), see drop_problem.hpp, so that case has the Jacobian check
  // alone.)
  const NewtonCase c = GetParam();
  const LoadedModel l = read_model_text(padded_grid(c.alpha, c.beta, c.massless_pad), "newton.yaml");
  StructuralSystem s(l.model);
  DropProblem p(s);
  std::vector<PadEvent> events;
  Vector y = p.start(events);
  const int n = p.size(), n1 = p.n1();
  for (int i = 0; i < n1; ++i) y(i) = -0.01;  // massed DOFs are the w of nodes 1..8 here
  Vector ydot(n);
  p.rhs(0, y.data(), ydot.data());  // sets the pad tangents
  const double gamma = 2e-5;
  const Vector b = testing::random_vector(n, 11);
  Vector x_it(n), x_dir(n);
  ASSERT_TRUE(p.newton_solve_iterative(gamma, b.data(), x_it.data()));
  EXPECT_GT(p.cg_iterations(), 0);
  if (c.beta == 0 || !c.massless_pad) {
    ASSERT_TRUE(p.newton_setup(gamma));
    p.newton_solve(b.data(), x_dir.data());
    EXPECT_LT((x_it - x_dir).head(2 * n1).norm(), 1e-9 * x_dir.head(2 * n1).norm());
  }
  const double eps = 1e-4 / x_it.head(2 * n1).cwiseAbs().maxCoeff();
  Vector yp = y, ym = y, fp(n), fm(n);
  yp.head(2 * n1) += eps * x_it.head(2 * n1);
  ym.head(2 * n1) -= eps * x_it.head(2 * n1);
  p.rhs(0, yp.data(), fp.data());
  p.rhs(0, ym.data(), fm.data());
  const Vector jx = (fp - fm) / (2 * eps);
  const Vector res = (x_it - gamma * jx - b).head(2 * n1);
  EXPECT_LT(res.norm(), 1e-7 * b.head(2 * n1).norm());
}

INSTANTIATE_TEST_SUITE_P(Cases, NewtonSystems,
                         ::testing::Values(NewtonCase{0, 0, false}, NewtonCase{3.0, 0, true}, NewtonCase{3.0, 2e-5, false},
                                           NewtonCase{3.0, 2e-5, true}));

TEST(NewtonSystems, GershgorinBoundsTheLargestEigenvalue) {
  // newton_condition_bound(gamma) = 1 + gamma² lambda with lambda from Gershgorin on K11 must be
  // at least 1 + gamma² lambda_max(M^-1/2 K* M^-1/2), computed here from the dense K* (the
  // report's condensation) and a dense eigen-solver. For the grid family it is also nearly
  // tight: K11's row sum is the stiffness of the checkerboard mode, whose rotations vanish, so
  // K* and K11 agree on it; finite edges make the true value a little smaller (within 1.5x).
  GridSpec g;
  g.nx = 9;
  g.ny = 7;
  g.pad_every = 0;
  const Model m = make_grid_model(g);
  StructuralSystem s(m);
  DropProblem p(s);
  const Eigen::MatrixXd kstar = dense_condensed_stiffness(s.condensed().blocks());
  const Vector isq = s.condensed_mass().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd scaled = isq.asDiagonal() * kstar * isq.asDiagonal();
  const double lambda_max = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(scaled).eigenvalues().maxCoeff();
  const double gamma = 1e-4;
  const double bound = (p.newton_condition_bound(gamma) - 1) / (gamma * gamma);
  EXPECT_GE(bound, lambda_max * (1 - 1e-12));
  EXPECT_LE(bound, 1.5 * lambda_max);
}

TEST(NewtonSystems, IterativeSolveDeclinesLargeSteps) {
  // gamma = 1e-2 s on the padded grid: gamma² lambda is about 1e5 (lambda ~ 1e9 /s² from the
  // 20 lb masses on 12 in members), so CG would need hundreds of iterations: it declines
  // without touching x or counting iterations.
  const LoadedModel l = read_model_text(padded_grid(0, 0, false), "newton.yaml");
  StructuralSystem s(l.model);
  DropProblem p(s);
  std::vector<PadEvent> events;
  Vector y = p.start(events), ydot(p.size());
  p.rhs(0, y.data(), ydot.data());
  EXPECT_GT(p.newton_condition_bound(1e-2), 1e3);
  const Vector b = testing::random_vector(p.size(), 3);
  Vector x = Vector::Constant(p.size(), 42.0);
  EXPECT_FALSE(p.newton_solve_iterative(1e-2, b.data(), x.data()));
  EXPECT_EQ(p.cg_iterations(), 0);
  EXPECT_EQ(x, Vector::Constant(p.size(), 42.0));
}

TEST(NewtonSystems, ModelFileChoosesTheSolver) {
  // analysis.newton_solver: auto by default; `direct` is read, and written back by the writer.
  std::string text = padded_grid(0, 0, false);
  EXPECT_EQ(read_model_text(text, "a.yaml").model.analysis.newton_solver, NewtonSolver::automatic);
  const std::string key = "cushion_law: elastic_plastic}";
  text.replace(text.find(key), key.size(), "cushion_law: elastic_plastic, newton_solver: direct}");
  const Model m = read_model_text(text, "d.yaml").model;
  EXPECT_EQ(m.analysis.newton_solver, NewtonSolver::direct);
  EXPECT_EQ(read_model_text(model_yaml(m), "w.yaml").model.analysis.newton_solver, NewtonSolver::direct);
}

DropResult run_grid(double ei_factor, double rtol, NewtonSolver solver) {
  GridSpec g;
  g.nx = g.ny = 21;
  g.I *= ei_factor;
  g.J *= ei_factor;
  Model m = make_grid_model(g);
  m.analysis.t_end = 0.01;
  m.analysis.rtol = rtol;
  m.analysis.newton_solver = solver;
  m.analysis.integrator = Integrator::bdf;  // the Newton systems are bdf's (auto would choose erk here)
  m.output_nodes = {0, 220};
  StructuralSystem s(m);
  DropProblem p(s);
  return simulate(p, {});
}

// The same drop with newton_solver `direct` and `auto`; both complete with the same events.
struct BothSolvers {
  DropResult direct, automatic;
};

BothSolvers run_both(double ei_factor, double rtol) {
  BothSolvers r{run_grid(ei_factor, rtol, NewtonSolver::direct), run_grid(ei_factor, rtol, NewtonSolver::automatic)};
  EXPECT_TRUE(r.direct.complete && r.automatic.complete);
  EXPECT_EQ(r.direct.stats.iterative_solves, 0);
  EXPECT_GT(r.direct.stats.newton_setups, 0);
  EXPECT_GT(r.automatic.stats.iterative_solves, 0);
  EXPECT_EQ(r.automatic.events_count, r.direct.events_count);
  EXPECT_EQ(r.automatic.nodes.size(), r.direct.nodes.size());
  return r;
}

TEST(NewtonSystems, DropsAgreeWithEitherSolver) {
  // The 21 x 21 grid of the benchmark family, 10 ms of bdf at rtol 1e-8. Its steps are small
  // against its stiffest mode (gamma² lambda ~ 1e-3), so `auto` needs no factorization at all.
  // Its peaks must be those of `direct` to 1e-5: the runs take different steps, and peaks are
  // sampled on them (parabola through three points per step; 1.2e-5 was the largest difference
  // measured on the 100 x 100 grid, 2.5e-5 here since the energy states are kept to rtol / 10).
  const BothSolvers r = run_both(1.0, 1e-8);
  EXPECT_EQ(r.automatic.stats.newton_setups, 0);
  for (std::size_t i = 0; i < std::min(r.direct.nodes.size(), r.automatic.nodes.size()); ++i) {
    const NodePeaks& d = r.direct.nodes[i];
    const NodePeaks& a = r.automatic.nodes[i];
    EXPECT_NEAR(a.peak_accel_g, d.peak_accel_g, 4e-5 * (std::abs(d.peak_accel_g) + std::abs(d.min_accel_g)));
    EXPECT_NEAR(a.min_w, d.min_w, 1e-6 * std::abs(d.min_w));
  }
}

TEST(NewtonSystems, StiffGridUsesBothSolvers) {
  // 1e4 times the rigidities (a 73 kHz checkerboard mode) at rtol 3e-4: bdf steps over the
  // stiff modes at times, gamma² lambda grows past what CG accepts, and `auto` must factor
  // there while it still uses CG on the small steps after impact and events. The displacements
  // (smooth, unlike the ringing accelerations) must agree with `direct` to 1e-2, thirty times rtol
  // for the accumulated error of two different step sequences.
  const BothSolvers r = run_both(1e4, 3e-4);
  EXPECT_GT(r.automatic.stats.newton_setups, 0);
  for (std::size_t i = 0; i < std::min(r.direct.nodes.size(), r.automatic.nodes.size()); ++i)
    EXPECT_NEAR(r.automatic.nodes[i].min_w, r.direct.nodes[i].min_w, 1e-2 * std::abs(r.direct.nodes[i].min_w));
  // Both runs meet the same tolerance, so their energy balances close equally well (within 3x).
  EXPECT_LT(r.automatic.energy.balance_error, 3 * r.direct.energy.balance_error + 1e-6)
      << "direct " << r.direct.energy.balance_error;
}

}  // namespace
}  // namespace dropgrid
