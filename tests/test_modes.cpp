// Natural frequencies: a free-free uniform beam against Euler-Bernoulli theory, rigid-body mode
// counts, M*-orthonormal shapes, and the Lanczos path against the dense one.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/generators/grid_generator.hpp"
#include "core/structure/dense_condensation.hpp"
#include "core/structure/modal_analysis.hpp"
#include "tests/model_builders.hpp"

namespace dropgrid {
namespace {

// Free-free beam, total length Lt, mass per length rho_a, n elements with the mass lumped at the
// nodes (M/n inside, M/(2n) at the ends); rotations massless and condensed.
struct FreeBeam {
  double Lt = 120, EI = 9.84e6, rho_a = 0.001;
  ModalResult modes(int n) const {
    const double h = Lt / n;
    const Model m = testing::line_model(n, h, EI, 0, rho_a * h, /*half_ends=*/true);
    StructuralSystem s(m);
    ModalOptions o;
    o.count = 5;
    o.method = ModalMethod::dense;
    return compute_modes(s, o);
  }
  double exact_hz(double beta_l) const {
    return beta_l * beta_l * std::sqrt(EI / (rho_a * std::pow(Lt, 4))) / (2 * std::numbers::pi);
  }
};

// Roots of cos(bL) cosh(bL) = 1: free-free Euler-Bernoulli beam (to 10 digits).
constexpr double kBetaL[3] = {4.730040745, 7.853204624, 10.995607838};

TEST(Modes, FreeFreeBeamAgainstEulerBernoulli) {
  // Discretisation error. The condensed massless beam elements give the nodal stiffness exactly
  // (min strain energy for given nodal values = natural cubic spline, like the free mode with
  // zero end moment): their error is O(h⁴). The lumped masses (M/n inside, M/(2n) at the ends)
  // replace the kinetic energy integral of the mode phi by the trapezoidal rule, whose error is
  //     sum - integral = h²/12 [(phi²)'(L) - (phi²)'(0)] + O(h⁴).
  // With phi = cosh bx + cos bx - s_i (sinh bx + sin bx), s_i = (cosh bL - cos bL)/(sinh bL - sin bL):
  // phi(0) = 2, phi'(0) = -2 b s_i, phi symmetric or antisymmetric, and the integral of phi² is L.
  // The Rayleigh quotient then predicts the frequency to be low by
  //     e_i(n) = (omega - omega_h)/omega = (2/3) s_i (b_i L) / n²   + O(n⁻⁴).
  // The test checks the measured error against e_i(n) within the next-order relative term
  // (b_i L / n)², and that doubling the element count divides the error by 4 (second order).
  const FreeBeam beam;
  const ModalResult coarse = beam.modes(40);
  const ModalResult fine = beam.modes(80);
  ASSERT_EQ(coarse.rigid_modes, 2);  // translation and pitch; no torsion, so no roll DOF
  ASSERT_EQ(fine.rigid_modes, 2);
  for (int i = 0; i < 3; ++i) {
    const double bl = kBetaL[i];
    const double s = (std::cosh(bl) - std::cos(bl)) / (std::sinh(bl) - std::sin(bl));
    const double exact = beam.exact_hz(bl);
    const double e40 = (exact - coarse.frequency_hz(2 + i)) / exact;
    const double e80 = (exact - fine.frequency_hz(2 + i)) / exact;
    const double p40 = 2.0 / 3.0 * s * bl / (40.0 * 40.0), p80 = p40 / 4;
    EXPECT_NEAR(e40, p40, std::pow(bl / 40, 2) * p40) << "mode " << i + 1 << ": " << coarse.frequency_hz(2 + i) << " Hz vs " << exact;
    EXPECT_NEAR(e80, p80, std::pow(bl / 80, 2) * p80) << "mode " << i + 1 << ": " << fine.frequency_hz(2 + i) << " Hz vs " << exact;
    EXPECT_NEAR(e40 / e80, 4.0, 0.2) << "mode " << i + 1;
  }
}

TEST(Modes, FourByThreeGridHasThreeRigidModes) {
  const Model m = make_grid_model({.nx = 4, .ny = 3, .pad_every = 0});
  StructuralSystem s(m);
  const ModalResult r = compute_modes(s, {.count = 12, .method = ModalMethod::automatic});
  EXPECT_EQ(r.rigid_modes, 3);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(r.omega2(i), 0.0);
  EXPECT_GT(r.frequency_hz(3), 1.0);
}

TEST(Modes, StraightLineWithoutTorsionHasTwoRigidModes) {
  const Model m = testing::line_model(6, 12, 9.84e6, 0, 0.02);
  StructuralSystem s(m);
  const ModalResult r = compute_modes(s, {.count = 7, .method = ModalMethod::automatic});
  EXPECT_EQ(r.rigid_modes, 2);
}

TEST(Modes, ShapesAreMassOrthonormalEigenvectors) {
  const Model m = make_grid_model({.nx = 6, .ny = 5, .pad_every = 0});
  StructuralSystem s(m);
  const ModalResult r = compute_modes(s, {.count = 10, .method = ModalMethod::automatic});
  const Eigen::MatrixXd kd = dense_condensed_stiffness(s.condensed().blocks());
  const Vector& mass = s.condensed_mass();
  const Eigen::MatrixXd phi = r.shapes.topRows(s.n_massed());
  const Eigen::MatrixXd gram = phi.transpose() * mass.asDiagonal() * phi;
  EXPECT_LE((gram - Eigen::MatrixXd::Identity(10, 10)).cwiseAbs().maxCoeff(), 1e-10);
  for (int i = 3; i < 10; ++i) {
    const Vector res = kd * phi.col(i) - r.omega2(i) * mass.asDiagonal() * phi.col(i);
    EXPECT_LE(res.norm(), 1e-9 * r.omega2(i) * (mass.asDiagonal() * phi.col(i)).norm()) << i;
  }
}

TEST(Modes, LanczosAgreesWithDense) {
  // A 25 x 20 grid (500 massed DOFs): shift-invert Lanczos with its 1e-10 convergence tolerance
  // reproduces the dense solver's lowest 15 eigenvalues to 1e-8 relative; rigid modes counted alike.
  const Model m = make_grid_model({.nx = 25, .ny = 20, .pad_every = 0});
  StructuralSystem s(m);
  const ModalResult dense = compute_modes(s, {.count = 15, .method = ModalMethod::dense});
  const ModalResult lanczos = compute_modes(s, {.count = 15, .method = ModalMethod::lanczos});
  ASSERT_EQ(lanczos.omega2.size(), 15);
  EXPECT_EQ(lanczos.method, "lanczos");
  EXPECT_EQ(dense.rigid_modes, 3);
  EXPECT_EQ(lanczos.rigid_modes, 3);
  for (int i = 3; i < 15; ++i)
    EXPECT_NEAR(lanczos.omega2(i), dense.omega2(i), 1e-8 * dense.omega2(i)) << "mode " << i + 1;
}

}  // namespace
}  // namespace dropgrid
