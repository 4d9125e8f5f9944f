// Vertical two-node links acting on the w of two nodes: a linear spring (stiffness k) and a
// linear dashpot (damping c). Both have the 2x2 matrix value * [[1, -1], [-1, 1]].
#pragma once

#include <array>

#include "elements/element.hpp"

namespace dropgrid {

class VerticalLink : public Element {
 public:
  std::span<const NodeDof> dofs() const override { return dofs_; }

 protected:
  VerticalLink(int a, int b, double value) : dofs_{{{a, Dof::w}, {b, Dof::w}}}, value_(value) {}
  ElementMatrix link_matrix() const;

 private:
  std::array<NodeDof, 2> dofs_;
  double value_;
};

/// Spring between the w of nodes a and b, k > 0 (force / length).
class VerticalSpring final : public VerticalLink {
 public:
  VerticalSpring(int a, int b, double k) : VerticalLink(a, b, k) {}
  unsigned contributions() const override { return static_cast<unsigned>(Contribution::stiffness); }
  ElementMatrix stiffness() const override { return link_matrix(); }
};

/// Dashpot between the w of nodes a and b, c > 0 (force · time / length).
class VerticalDashpot final : public VerticalLink {
 public:
  VerticalDashpot(int a, int b, double c) : VerticalLink(a, b, c) {}
  unsigned contributions() const override { return static_cast<unsigned>(Contribution::damping); }
  ElementMatrix damping() const override { return link_matrix(); }
  /// A dashpot exerts no force for a displacement; its force is c (v_b - v_a) (see damping()).
  ElementVector nodal_forces(const ElementVector& u) const override { return ElementVector::Zero(u.size()); }
};

}  // namespace dropgrid
