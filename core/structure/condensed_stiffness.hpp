// CondensedStiffness: the static condensation of TR 70-55-AD eq. (11)-(14) as an operator,
//     K* = K11 - K12 K22⁻¹ K21,
// applied to vectors without ever forming K*. K22 (massless DOFs) is factored once by CHOLMOD
// (supernodal, fill-reducing ordering); each application costs one pair of triangular solves
// and three sparse products. The same factor condenses forces that act on massless DOFs and
// recovers the massless displacements (and, since the map is linear, velocities):
//     F* = f1 - K12 K22⁻¹ f2,           q2 = K22⁻¹ (f2 - K21 q1).
// A massless block that is not positive definite (a mechanism) throws SingularMasslessBlock with
// the failing massless index; StructuralSystem turns that into a MechanismError naming the node.
//
// Not thread-safe (the factor's solve workspace is reused).
#pragma once

#include <stdexcept>

#include "core/linalg/block_cholesky.hpp"
#include "core/model/partitioned_matrix.hpp"

namespace dropgrid {

class SingularMasslessBlock : public std::runtime_error {
 public:
  SingularMasslessBlock(int index, double pivot_ratio)
      : std::runtime_error("massless stiffness block is singular"), index_(index), pivot_ratio_(pivot_ratio) {}
  int index() const { return index_; }  // massless DOF index (0 .. n2-1)
  double pivot_ratio() const { return pivot_ratio_; }

 private:
  int index_;
  double pivot_ratio_;
};

class CondensedStiffness {
 public:
  /// Pivot ratio L_jj²/K22_jj below which K22 is taken as singular: about 1e6 times the rounding
  /// error of an exactly singular block, and far below the 1/(n+1) of a legitimate chain of n
  /// members held at one end.
  static constexpr double kSingularPivotRatio = 1e-10;

  /// Splits `lower` (lower triangle in DofMap numbering) at n1 and factors K22.
  CondensedStiffness(const SparseMatrix& lower, int n1, Ordering ordering = Ordering::amd);

  int n1() const { return blocks_.n1(); }
  int n2() const { return blocks_.n2(); }
  const PartitionedMatrix& blocks() const { return blocks_; }
  const BlockCholesky& k22_factor() const { return k22_; }

  /// y = K* x (x, y of length n1; must not alias).
  void apply(const double* x, double* y);
  Vector apply(const Vector& x);

  /// F* = f1 - K12 K22⁻¹ f2 for a force vector in DofMap numbering (length n1 + n2).
  Vector condense(const Vector& f);
  /// q2 = K22⁻¹ (f2 - K21 q1): massless displacements from the massed ones and the forces on
  /// massless DOFs (f2 of length n2, may be empty for no force).
  Vector recover(const Vector& q1, const Vector& f2);
  /// The same for the columns of a matrix of massed vectors (no force on massless DOFs).
  Eigen::MatrixXd recover(const Eigen::MatrixXd& q1);

 private:
  PartitionedMatrix blocks_;
  BlockCholesky k22_;
  Vector t2_;  // scratch of length n2
};

}  // namespace dropgrid
