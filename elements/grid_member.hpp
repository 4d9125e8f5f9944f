// GridMember: a massless two-node grid beam in the horizontal x-y plane, as in TR 70-55-AD but
// oriented anywhere in the plane. Euler-Bernoulli bending in the member's vertical plane (EI) and
// St Venant torsion about its axis (GJ, may be 0). DOFs per node: w, rx, ry (global).
//
// Local axes: x' from node a to node b, y' = z × x' in the plane. Local rotations
//   t  (twist, about x')  =  c rx + s ry
//   b  (bending, about y') = -s rx + c ry     with c, s the direction cosines of x'.
// A rotation b > 0 about y' lowers points ahead on x' (b = -dw/dx').
#pragma once

#include <array>

#include "elements/element.hpp"

namespace dropgrid {

/// End forces of a grid member in its local axes: what the nodes exert on the member.
struct MemberEndForces {
  double shear_a = 0, torque_a = 0, moment_a = 0;  // at node a: force along z, moment about x', about y'
  double shear_b = 0, torque_b = 0, moment_b = 0;  // at node b
  double max_abs_moment() const;
  double max_abs_torque() const;
};

class GridMember final : public Element {
 public:
  /// a, b: internal node indices; (xa, ya), (xb, yb): their coordinates. Requires EI > 0,
  /// GJ >= 0 and a non-zero length (checked by the model reader; asserted here).
  GridMember(int a, int b, double xa, double ya, double xb, double yb, double EI, double GJ);

  std::span<const NodeDof> dofs() const override { return dofs_; }
  unsigned contributions() const override { return static_cast<unsigned>(Contribution::stiffness); }
  ElementMatrix stiffness() const override;

  /// Local stiffness matrix in the order [w_a, t_a, b_a, w_b, t_b, b_b].
  ElementMatrix local_stiffness() const;
  /// Global-to-local transformation (6x6, orthogonal).
  ElementMatrix transformation() const;
  /// End forces from the global nodal displacements u (element DOF order).
  MemberEndForces end_forces(const ElementVector& u) const;

  double length() const { return length_; }

 private:
  std::array<NodeDof, 6> dofs_;
  double length_, c_, s_, EI_, GJ_;
};

}  // namespace dropgrid
