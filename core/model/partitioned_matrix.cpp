#include "core/model/partitioned_matrix.hpp"

#include <stdexcept>

#include "core/error.hpp"
#include "core/model/assembly.hpp"

namespace dropgrid {

PartitionedMatrix PartitionedMatrix::split(const SparseMatrix& lower, int n1) {
  const auto n = static_cast<int>(lower.rows());
  if (n1 < 0 || n1 > n) throw UsageError("PartitionedMatrix::split: bad block size");
  const int n2 = n - n1;
  PartitionedMatrix p;
  // In a lower triangle, columns >= n1 hold only rows >= n1: K22 is exactly those columns.
  p.k11 = symmetric_from_lower(SparseMatrix(lower.topLeftCorner(n1, n1)));
  p.k21 = lower.block(n1, 0, n2, n1);
  p.k12 = p.k21.transpose();
  p.k22_lower = lower.bottomRightCorner(n2, n2);
  p.k11.makeCompressed();
  p.k21.makeCompressed();
  p.k12.makeCompressed();
  p.k22_lower.makeCompressed();
  return p;
}

}  // namespace dropgrid
