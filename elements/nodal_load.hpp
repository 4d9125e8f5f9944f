// NodalLoad: a constant vertical force on the w of one node (force units, positive up).
#pragma once

#include <array>

#include "elements/element.hpp"

namespace dropgrid {

class NodalLoad final : public Element {
 public:
  NodalLoad(int node, double force) : dofs_{{{node, Dof::w}}}, force_(force) {}

  std::span<const NodeDof> dofs() const override { return dofs_; }
  unsigned contributions() const override { return static_cast<unsigned>(Contribution::load); }
  ElementVector load() const override;
  ElementVector nodal_forces(const ElementVector& u) const override { return ElementVector::Zero(u.size()); }

 private:
  std::array<NodeDof, 1> dofs_;
  double force_;
};

}  // namespace dropgrid
