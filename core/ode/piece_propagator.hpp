// PiecePropagator: the exact solution of one linear piece M q'' + C q' + K q = f (M diagonal,
// C and K symmetric, f constant), from any start, at any time.
//
// The modes of (K, M) decouple it: q = Phi eta with Phi M-orthonormal, Phi' K Phi = diag(k_j)
// (k_j = omega_j²). Where Phi' C Phi is diagonal too (no damping, Rayleigh damping of the same
// K, or dashpots that happen to be proportional) each mode is one DampedMode, solved in closed
// form. Otherwise (dashpots, or Rayleigh's beta with pads that stiffen K) the flexible modes
// stay coupled through the damping and are solved as the first-order system
//
//   z' = B z + r,  z = [eta; eta'],  B = [0 I; -diag(k) -Phi' C Phi],  r = [0; Phi' f],
//
// by its complex eigen-decomposition B = V diag(lambda) V^-1 (the exponential of the
// first-order matrix): z(t) = z0 + Re(V t phi1(lambda t) V^-1 (B z0 + r)), phi1(x) =
// (e^x - 1)/x, which needs no steady state B^-1 r (none exists for a singular B, and a nearly
// singular one would leave the motion as the small difference of two large terms). Rigid-body
// modes (k_j within kRigid of the stiffness scale, so zero to the eigensolver's round-off) that
// the damping does not touch move freely (DampedMode with k = c = 0); those it holds (a dashpot
// across a mechanism, or to the ground) join the block by their velocities u only, and their
// displacements are the integrals: eta_H(t) = eta_H(0) + t u(0) + Re(V_H t² phi2(lambda t) V^-1
// (B z0 + r)), phi2(x) = (e^x - 1 - x)/x².
//
// The damping's work is exact too: with H = sum_j 1/2 eta_j'² + 1/2 k_j eta_j² - p_j eta_j,
// H' = -eta' (Phi' C Phi) eta' = -v' C v along the solution, so the work over an interval is
// H's fall over it.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <limits>
#include <vector>

#include "core/linalg/sparse_types.hpp"
#include "core/ode/damped_mode.hpp"

namespace dropgrid {

class PiecePropagator {
 public:
  /// k_j within this fraction of the stiffness scale are rigid-body modes (k = 0).
  static constexpr double kRigid = 1e-10;

  /// Decomposes the piece (O(n³)). k_scale bounds K's eigenvalues relative to M (0: K's own
  /// largest; PiecewiseLinearSystem::stiffness_scale). Throws SolverError where the
  /// first-order matrix of coupled modes is too close to defective to be decomposed.
  PiecePropagator(const Vector& m, const Eigen::MatrixXd& c, const Eigen::MatrixXd& k, double k_scale = 0);

  int size() const { return static_cast<int>(m_.size()); }
  /// Whether the modes are uncoupled (every mode a DampedMode).
  bool classical() const { return coupled_.empty(); }
  /// The fastest rate of the piece: the largest sqrt|k_j| + c_j (|lambda| where coupled).
  double highest_frequency() const { return omega_max_; }
  const Eigen::MatrixXd& modes() const { return phi_; }
  const std::vector<DampedMode>& modal_equations() const { return modes_; }

  /// The solution of this piece from (q0, v0) at time 0 under the load f.
  class Trajectory {
   public:
    Trajectory() = default;
    Trajectory(const PiecePropagator& piece, const double* q0, const double* v0, const Vector& f);
    /// q and v (n each) at time tau after the start, and (where work is given) the damping's
    /// work from the start to tau.
    void at(double tau, double* q, double* v, double* work = nullptr) const;
    /// DOF i's displacement, velocity, acceleration and jerk at tau: out[0..3].
    void motion(double tau, int i, double* out) const;
    /// The modal derivatives eta^(j)(tau), j = 0 .. order, as the columns of d (n x order+1),
    /// by the modal equations' recurrence eta^(j+2) = [j = 0] p - (Phi' C Phi) eta^(j+1) -
    /// k eta^(j).
    void derivatives(double tau, int order, Eigen::MatrixXd& d) const;
    bool empty() const { return piece_ == nullptr; }

   private:
    void modal_at(double tau, Vector& eta, Vector& deta) const;
    // The modal state and its second and third derivatives at tau, into eta_, deta_, d2_, d3_
    // (kept: the drop run asks for many DOFs at the same times).
    void evaluate(double tau) const;
    const PiecePropagator* piece_ = nullptr;
    Vector eta0_, deta0_, p_;
    Eigen::VectorXd w0_;  // the block's state at the start
    Eigen::VectorXcd a_;  // V^-1 (B w0 + r)
    double h0_ = 0;       // H at the start
    mutable Vector eta_, deta_, d2_, d3_;
    mutable double cached_tau_ = std::numeric_limits<double>::quiet_NaN();
  };

 private:
  friend class Trajectory;
  double energy(const Vector& eta, const Vector& deta, const Vector& p) const;

  Vector m_;
  Eigen::MatrixXd cm_;              // Phi' C Phi
  Eigen::MatrixXd phi_;             // modes, M-orthonormal (columns)
  std::vector<DampedMode> modes_;   // per mode (the coupled ones with their k only)
  std::vector<int> coupled_;        // modes whose velocities are in the first-order block (empty: classical)
  std::vector<int> flexible_, held_;  // of those, the flexible modes, then the rigid ones the damping holds
  std::vector<char> in_block_;      // by mode: whether the block solves it
  Eigen::MatrixXd b_;               // the block's matrix, w = [eta_F, eta_F', eta_H']
  Eigen::MatrixXcd v_, v_inv_;      // its eigenvectors and their inverse
  Eigen::VectorXcd lambda_;
  double omega_max_ = 0;
};

}  // namespace dropgrid
