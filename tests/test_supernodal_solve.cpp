// dropgrid's supernodal triangular solves with CHOLMOD's factor: the residual of A x = b for a
// matrix whose factor has large supernodes (a 2D five-point Laplacian plus a shift), for 1, 2, 3
// and 5 right-hand sides (the fixed-width and the general code paths).
#include <gtest/gtest.h>

#include "core/linalg/sparse_cholesky.hpp"

namespace dropgrid {
namespace {

SparseMatrix laplacian_lower(int m) {
  std::vector<Eigen::Triplet<double>> t;
  auto id = [m](int i, int j) { return i + m * j; };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      t.emplace_back(id(i, j), id(i, j), 4.01);
      if (i + 1 < m) t.emplace_back(id(i + 1, j), id(i, j), -1.0);
      if (j + 1 < m) t.emplace_back(id(i, j + 1), id(i, j), -1.0);
    }
  SparseMatrix a(m * m, m * m);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  return a;
}

TEST(SupernodalSolve, ResidualIsAtRoundingLevelForAnyNumberOfRightHandSides) {
  const SparseMatrix a = laplacian_lower(120);  // 14,400 unknowns, separators give wide supernodes
  SparseCholesky f;
  ASSERT_TRUE(f.factorize(a).ok());
  ASSERT_GT(f.factor_nonzeros(), 10u * static_cast<std::size_t>(a.nonZeros()));  // real fill: big supernodes
  const Eigen::SparseMatrix<double> full = a.selfadjointView<Eigen::Lower>();
  for (int ncols : {1, 2, 3, 5}) {
    const Eigen::MatrixXd b = Eigen::MatrixXd::Random(a.rows(), ncols);
    Eigen::MatrixXd x(a.rows(), ncols);
    f.solve(b.data(), x.data(), ncols);
    // Backward stable solve: residual ~ eps ||A|| ||x||, with ||A|| <= 8 and cond(A) ~ 400 here.
    for (int c = 0; c < ncols; ++c) {
      const double r = (full * x.col(c) - b.col(c)).cwiseAbs().maxCoeff();
      EXPECT_LT(r, 1e-13 * 8 * x.col(c).cwiseAbs().maxCoeff()) << ncols << " columns, column " << c;
    }
    // Each column solved alone gives the same numbers: the columns do not mix.
    Eigen::VectorXd alone(a.rows());
    f.solve(b.col(ncols - 1).data(), alone.data(), 1);
    EXPECT_EQ((alone - x.col(ncols - 1)).cwiseAbs().maxCoeff(), 0.0);
  }
}

}  // namespace
}  // namespace dropgrid
