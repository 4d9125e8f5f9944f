// StructuralSystem: a model turned into numbers. Elements, DOF numbering, the global sparse
// stiffness, mass and damping matrices (lower triangles, DofMap numbering: massed DOFs first),
// the constant loads, and the condensed stiffness operator on the massed DOFs.
//
// Building checks what only the assembled structure can tell (and throws ModelError with the
// key path of the offending entry, or MechanismError naming node and DOF):
//   - the model has translational or rotary mass somewhere;
//   - both nodes of every dashpot carry translational mass;
//   - the w of every cushioned node has stiffness or mass (a pad alone cannot hold a node);
//   - the massless DOFs are held by stiffness (K22 positive definite).
#pragma once

#include <memory>
#include <string>

#include "core/model/dof_map.hpp"
#include "core/model/element_list.hpp"
#include "core/model/model.hpp"
#include "core/structure/condensed_stiffness.hpp"

namespace dropgrid {

struct SystemOptions {
  // Fill-reducing ordering of every CHOLMOD factorization. AMD analyses a 2D grid about 10x
  // faster than METIS for ~20% more fill and the same solve time (bench_foundation).
  Ordering ordering = Ordering::amd;
};

class StructuralSystem {
 public:
  explicit StructuralSystem(const Model& model, SystemOptions options = {});

  const Model& model() const { return *model_; }
  const ElementList& elements() const { return elements_; }
  const DofMap& dofs() const { return dofs_; }
  int n_massed() const { return dofs_.n_massed(); }
  int n_massless() const { return dofs_.n_massless(); }

  const SparseMatrix& stiffness_lower() const { return k_lower_; }
  const SparseMatrix& mass_lower() const { return m_lower_; }
  const SparseMatrix& damping_lower() const { return c_lower_; }
  /// Diagonal of M* (the massed block of the lumped mass matrix), length n_massed.
  const Vector& condensed_mass() const { return m_star_; }
  /// Constant nodal loads in DofMap numbering (gravity not included).
  const Vector& loads() const { return loads_; }

  CondensedStiffness& condensed() { return *condensed_; }
  const SystemOptions& options() const { return options_; }

  /// "node 12, rx" for a global equation number.
  std::string describe(int equation) const;

 private:
  const Model* model_;
  SystemOptions options_;
  ElementList elements_;
  DofMap dofs_;
  SparseMatrix k_lower_, m_lower_, c_lower_;
  Vector m_star_, loads_;
  std::unique_ptr<CondensedStiffness> condensed_;
};

}  // namespace dropgrid
