// The element interface: a small object that knows which nodal DOFs it touches and computes its
// own matrices (global axes) and, from its nodal displacements, its nodal forces. Assembly works
// through this interface only and never knows an element type by name.
//
// Matrices are at most 6x6 and returned by value on the stack (fixed maximum size), so that
// elements can be evaluated concurrently without shared scratch space.
#pragma once

#include <span>

#include <Eigen/Core>

#include "elements/dof.hpp"

namespace dropgrid {

using ElementMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 6, 6>;
using ElementVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 6, 1>;

/// What an element adds to the global system; elements report only what they have.
enum class Contribution : unsigned { stiffness = 1u, mass = 2u, damping = 4u, load = 8u };

class Element {
 public:
  virtual ~Element() = default;

  /// The nodal DOFs the element's matrices refer to, in matrix row order.
  virtual std::span<const NodeDof> dofs() const = 0;

  /// Bit set of Contribution values.
  virtual unsigned contributions() const = 0;
  bool contributes(Contribution c) const { return (contributions() & static_cast<unsigned>(c)) != 0; }

  /// Symmetric element matrices in global axes; zero where the element has no such contribution.
  virtual ElementMatrix stiffness() const { return zero_matrix(); }
  virtual ElementMatrix mass() const { return zero_matrix(); }
  virtual ElementMatrix damping() const { return zero_matrix(); }

  /// Constant nodal load vector (force units, positive up for w).
  virtual ElementVector load() const { return ElementVector::Zero(size()); }

  /// Nodal forces the element exerts on its DOFs' conjugates for nodal displacements u
  /// (element DOF order): K u for an elastic element.
  virtual ElementVector nodal_forces(const ElementVector& u) const { return stiffness() * u; }

  int size() const { return static_cast<int>(dofs().size()); }

 protected:
  ElementMatrix zero_matrix() const { return ElementMatrix::Zero(size(), size()); }
};

}  // namespace dropgrid
