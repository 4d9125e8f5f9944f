// Assembly of global matrices and load vectors from an ElementList in DofMap numbering.
//
// One loop gathers each element's equation numbers and scatters its matrix; it knows no element
// type. Element matrices are evaluated in parallel (OpenMP) in fixed blocks of elements, and the
// entries are summed in element order, so the result is bit-for-bit the same for any thread count.
#pragma once

#include "core/linalg/sparse_types.hpp"
#include "core/model/dof_map.hpp"
#include "core/model/element_list.hpp"

namespace dropgrid {

/// Lower triangle (with the diagonal) of the global stiffness, mass or damping matrix,
/// n_active x n_active. Every active DOF's diagonal entry is stored, even when it is zero, so
/// that a combination a*M + c*K of matrices of one structure has a complete diagonal.
SparseMatrix assemble_lower(const ElementList& elements, const DofMap& dofs, Contribution kind);

/// Global constant load vector (length n_active).
Vector assemble_load(const ElementList& elements, const DofMap& dofs);

/// Symmetric matrix with both triangles from its lower triangle.
SparseMatrix symmetric_from_lower(const SparseMatrix& lower);

}  // namespace dropgrid
