// Dense static condensation K* = K11 - K12 K22⁻¹ K21 as an explicit matrix, the report's method
// (eq. 13-14) with a Cholesky solve instead of an inverse. For small models and as the
// independent check of CondensedStiffness in tests; O(n2³) time and O(n1² + n2²) memory.
#pragma once

#include <Eigen/Dense>

#include "core/model/partitioned_matrix.hpp"

namespace dropgrid {

/// Throws SingularMasslessBlock when K22 is not positive definite.
Eigen::MatrixXd dense_condensed_stiffness(const PartitionedMatrix& blocks);

}  // namespace dropgrid
