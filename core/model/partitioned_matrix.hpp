// PartitionedMatrix: the blocks of a symmetric matrix in DofMap numbering, split into massed
// (1, the first n1 equations) and massless (2, the other n2) DOFs:
//     [ K11  K12 ]
//     [ K21  K22 ]
// K11 is stored with both triangles, K22 as its lower triangle (for CHOLMOD), and both K21 and
// K12 = K21ᵀ so that every product with them is a parallel column-dot product.
#pragma once

#include "core/linalg/sparse_types.hpp"

namespace dropgrid {

struct PartitionedMatrix {
  SparseMatrix k11;        // n1 x n1, full
  SparseMatrix k21;        // n2 x n1
  SparseMatrix k12;        // n1 x n2
  SparseMatrix k22_lower;  // n2 x n2, lower triangle

  int n1() const { return static_cast<int>(k11.rows()); }
  int n2() const { return static_cast<int>(k22_lower.rows()); }

  /// Splits the lower triangle of an (n1 + n2) square matrix at n1.
  static PartitionedMatrix split(const SparseMatrix& lower, int n1);
};

}  // namespace dropgrid
