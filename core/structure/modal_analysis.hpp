// Natural frequencies of the free structure: K* φ = ω² M* φ on the massed DOFs (no pads, no
// damping). M* is the diagonal lumped mass, so the problem is solved in the symmetric form
// C y = ω² y with C = M*^-1/2 K* M*^-1/2 and φ = M*^-1/2 y (M*-normalised: φᵀ M* φ = 1).
//
//   dense:   K* formed explicitly (dense_condensed_stiffness), all modes; for small models.
//   lanczos: shift-invert Lanczos (Spectra) about σ < 0. (K* - σM*)⁻¹ is applied without K*:
//            it is the Schur complement of the sparse matrix K - σM, so one CHOLMOD
//            factorization of K - σM and the solve [K11-σM*, K12; K21, K22] [x; y] = [b; 0]
//            give x = (K* - σM*)⁻¹ b.
// Zero-frequency (rigid-body) modes are those with ω² below kRigidTolerance times the scale
// max_i K11_ii / M*_ii, and are reported as exactly 0.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Dense>

#include "core/structure/structural_system.hpp"

namespace dropgrid {

enum class ModalMethod { automatic, dense, lanczos };

struct ModalOptions {
  int count = 12;                            // lowest modes wanted
  ModalMethod method = ModalMethod::automatic;
  int dense_limit = 2000;                    // automatic: dense when n_massed <= this
  std::optional<double> shift = std::nullopt;  // Lanczos shift σ (ω² units, < 0); default from the scale
  double tolerance = 1e-10;                  // Lanczos convergence (relative, on the Ritz values)
};

struct ModalResult {
  Vector omega2;             // ascending; rigid-body modes set to 0
  Eigen::MatrixXd shapes;    // n_active x modes, every active DOF (massless ones recovered)
  int rigid_modes = 0;
  std::string method;        // "dense" or "lanczos"
  int operator_applications = 0;  // Lanczos solves (0 for dense)

  double frequency_hz(int i) const;
};

/// Relative threshold of rigid-body modes: ω² < kRigidTolerance * max_i K11_ii / M*_ii. Rounding
/// leaves rigid modes near 1e-16 of the scale; the lowest flexible mode of a 577 x 577 grid is
/// about 5e-11 of it.
inline constexpr double kRigidTolerance = 1e-12;

ModalResult compute_modes(StructuralSystem& system, const ModalOptions& options = {});

/// The largest ω² of K* φ = ω² M* φ: the free structure's highest natural frequency, squared
/// (rad²/s²). Dense for small models; above that Lanczos (Spectra) on C applied without K*
/// (K* x by the condensation), to `tolerance` relative: a Ritz value, from below.
double highest_omega2(StructuralSystem& system, double tolerance = 1e-6);

}  // namespace dropgrid
