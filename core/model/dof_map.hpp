// DofMap: numbering of the active degrees of freedom of a structure.
//
// A nodal DOF is active when some element gives it a non-zero diagonal stiffness or mass, or a
// non-zero load (model-format.md, "Conventions"); inactive DOFs get no equation. Active DOFs are
// numbered massed first (positive diagonal mass: integrated in time), then massless (condensed),
// each group in node order then w, rx, ry. Global equation i < n_massed() is massed; i >=
// n_massed() is massless DOF i - n_massed() of the condensed block.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/model/element_list.hpp"

namespace dropgrid {

class DofMap {
 public:
  /// Numbers the DOFs of `n_nodes` nodes from the elements' contributions. Parallel (OpenMP)
  /// and independent of the thread count.
  static DofMap build(const ElementList& elements, int n_nodes);

  int n_nodes() const { return static_cast<int>(index_.size() / kDofsPerNode); }
  int n_active() const { return static_cast<int>(dofs_.size()); }
  int n_massed() const { return n_massed_; }
  int n_massless() const { return n_active() - n_massed_; }

  /// Global equation number of a nodal DOF, or -1 when it is inactive.
  int index(int node, Dof d) const { return index_[static_cast<std::size_t>(node) * kDofsPerNode + static_cast<int>(d)]; }
  bool is_active(int node, Dof d) const { return index(node, d) >= 0; }
  bool is_massed(int node, Dof d) const {
    const int i = index(node, d);
    return i >= 0 && i < n_massed_;
  }
  /// The nodal DOF of global equation i.
  NodeDof dof(int i) const { return dofs_[static_cast<std::size_t>(i)]; }

  /// Global equation numbers of an element's DOFs (-1 for inactive ones), into `out`.
  void gather(const Element& e, std::span<int> out) const;

 private:
  std::vector<std::int32_t> index_;  // per node and DOF kind
  std::vector<NodeDof> dofs_;        // per equation
  int n_massed_ = 0;
};

}  // namespace dropgrid
