// LumpedMass: a point mass m on w and rotary inertias Ix on rx, Iy on ry of one node (any of them
// may be 0). Units: mass in force·time²/length; inertia in force·length·time².
#pragma once

#include <array>

#include "elements/element.hpp"

namespace dropgrid {

class LumpedMass final : public Element {
 public:
  LumpedMass(int node, double m, double Ix, double Iy)
      : dofs_{{{node, Dof::w}, {node, Dof::rx}, {node, Dof::ry}}}, m_(m), Ix_(Ix), Iy_(Iy) {}

  std::span<const NodeDof> dofs() const override { return dofs_; }
  unsigned contributions() const override { return static_cast<unsigned>(Contribution::mass); }
  ElementMatrix mass() const override;
  ElementVector nodal_forces(const ElementVector& u) const override { return ElementVector::Zero(u.size()); }

 private:
  std::array<NodeDof, 3> dofs_;
  double m_, Ix_, Iy_;
};

}  // namespace dropgrid
