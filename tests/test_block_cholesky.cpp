// BlockCholesky against one SparseCholesky of the whole matrix (an independent factorization
// of the same matrix): same solutions, blocks found, failures reported at the right column,
// results independent of the thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <random>

#include "core/linalg/block_cholesky.hpp"
#include "core/linalg/parallel.hpp"

namespace dropgrid {
namespace {

// Lower triangle of an SPD matrix of `parts` interleaved independent chains (row i belongs to
// chain i % parts; each chain a diagonally dominant tridiagonal matrix with random entries).
SparseMatrix interleaved_chains(int n, int parts, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 4.0 + u(gen));
    if (i + parts < n) t.emplace_back(i + parts, i, u(gen));
  }
  SparseMatrix a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  return a;
}

const int kRows = 2 * static_cast<int>(kParallelThreshold) + 17;  // above the size where blocks split

TEST(BlockCholesky, SolvesLikeOneFactorOfTheWholeMatrix) {
  const SparseMatrix a = interleaved_chains(kRows, 2, 3);
  BlockCholesky blocks;
  ASSERT_TRUE(blocks.factorize(a).ok());
  EXPECT_EQ(blocks.blocks(), 2);
  SparseCholesky whole;
  ASSERT_TRUE(whole.factorize(a).ok());
  Eigen::MatrixXd b = Eigen::MatrixXd::Random(kRows, 3), x1(kRows, 3), x2(kRows, 3);
  blocks.solve(b.data(), x1.data(), 3);
  whole.solve(b.data(), x2.data(), 3);
  // Both are backward stable solves of a matrix with condition number below 10: agreement to a
  // few ulps of the solution's size.
  EXPECT_LT((x1 - x2).cwiseAbs().maxCoeff(), 1e-13 * x2.cwiseAbs().maxCoeff());
  // In place.
  Eigen::MatrixXd inplace = b;
  blocks.solve(inplace.data(), inplace.data(), 3);
  EXPECT_EQ((inplace - x1).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(blocks.factor_nonzeros(), whole.factor_nonzeros());  // tridiagonal chains: no fill either way
}

TEST(BlockCholesky, PacksManyComponentsIntoAtMostFourBlocks) {
  const SparseMatrix a = interleaved_chains(kRows, 7, 5);
  BlockCholesky blocks;
  ASSERT_TRUE(blocks.factorize(a).ok());
  EXPECT_EQ(blocks.blocks(), BlockCholesky::kMaxBlocks);
  const Vector b = Vector::Random(kRows);
  const Vector x = blocks.solve(b);
  EXPECT_LT((a.selfadjointView<Eigen::Lower>() * x - b).cwiseAbs().maxCoeff(), 1e-13 * b.cwiseAbs().maxCoeff() * 10);
}

TEST(BlockCholesky, ReportsTheFailingColumnOfTheWholeMatrix) {
  SparseMatrix a = interleaved_chains(kRows, 2, 7);
  const int bad = 12345;  // in the second chain (odd rows)
  a.coeffRef(bad, bad) = -1.0;
  BlockCholesky blocks;
  const FactorResult r = blocks.factorize(a);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.column, bad);
}

TEST(BlockCholesky, ResultsDoNotDependOnTheThreadCount) {
  const SparseMatrix a = interleaved_chains(kRows, 2, 9);
  const Vector b = Vector::Random(kRows);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  BlockCholesky one;
  one.factorize(a);
  const Vector x1 = one.solve(b);
  omp_set_num_threads(2);
  BlockCholesky two;
  two.factorize(a);
  const Vector x2 = two.solve(b);
  omp_set_num_threads(saved);
  EXPECT_EQ(one.blocks(), two.blocks());
  EXPECT_EQ((x1 - x2).cwiseAbs().maxCoeff(), 0.0);
}

TEST(BlockCholesky, SmallOrConnectedMatricesStayOneBlock) {
  BlockCholesky small;
  ASSERT_TRUE(small.factorize(interleaved_chains(100, 2, 1)).ok());
  EXPECT_EQ(small.blocks(), 1);
  BlockCholesky connected;
  ASSERT_TRUE(connected.factorize(interleaved_chains(kRows, 1, 1)).ok());
  EXPECT_EQ(connected.blocks(), 1);
}

}  // namespace
}  // namespace dropgrid
