// PiecewiseLinearSystem: an OdeSystem whose motion between two events is linear with constant
// forces,
//
//   M q'' + C q' + K q = f,   y = [q (n), v = q' (n), further states],
//
// M diagonal and positive, C and K symmetric, C constant over the run, K and f constant
// between two events (the pieces of the pad laws in force). The exact integrator
// (core/ode/exact_integrator.hpp) solves it piece by piece in closed form; the problem tells it
// the matrices of the piece in force and which of its further states is the damping's work.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "core/linalg/sparse_types.hpp"
#include "core/ode/ode_system.hpp"

namespace dropgrid {

class PiecewiseLinearSystem : public OdeSystem {
 public:
  /// n, the number of second-order unknowns q.
  virtual int dof_count() const = 0;
  /// M's diagonal.
  virtual Vector mass_diagonal() const = 0;
  /// C, dense (the zero matrix when there is no damping).
  virtual Eigen::MatrixXd damping_matrix() = 0;
  /// What identifies the current piece's K: equal keys, equal matrices (a propagator is reused
  /// for every piece with the same key).
  virtual std::vector<double> stiffness_key() = 0;
  /// The current piece's K, dense.
  virtual Eigen::MatrixXd piece_stiffness() = 0;
  /// An upper bound of K's eigenvalues relative to M (max_i K_ii / m_i before any condensation):
  /// the scale against which a mode is rigid. A condensed K of a free structure has entries of
  /// the order of its round-off where it should be zero, so K itself cannot tell.
  virtual double stiffness_scale() = 0;
  /// The current piece's f.
  virtual Vector piece_force() = 0;
  /// The index in y of the state that integrates the damping's power v' C v (-1: none).
  virtual int damping_energy_index() const = 0;
  /// The root functions depend on the state only through a few probes z = c + G' q, with rates
  /// z' = G' v, G (n x p) and c constant on the current piece (a pad's node, massed or
  /// massless): the integrator follows the probes on its series of the motion.
  virtual void root_probes(Eigen::MatrixXd& g, Vector& c) = 0;
  /// The root functions (OdeSystem::roots) at the probes' values z and rates zdot.
  virtual void roots_of_probes(const double* z, const double* zdot, double* g) const = 0;
};

}  // namespace dropgrid
