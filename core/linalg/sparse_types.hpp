// Sparse matrix and vector types used throughout core/: Eigen column-major sparse storage with
// 32-bit indices (CHOLMOD's int interface reads it without copies).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace dropgrid {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Vector = Eigen::VectorXd;

}  // namespace dropgrid
