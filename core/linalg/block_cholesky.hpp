// BlockCholesky: the Cholesky factorization of a symmetric positive definite matrix whose graph
// falls apart into independent blocks, block by block, with the blocks' solves running in
// parallel. The massless block K22 of a grid whose members run along x and y is such a matrix:
// its rx and ry rotations do not couple (assembly drops the exact zeros), and CHOLMOD, given the
// whole matrix, would solve both halves one after the other on one thread.
//
// The connected components of the matrix graph are packed into at most kMaxBlocks blocks of
// similar size, independently of the number of threads, so that results are the same for any
// thread count. Each block is a SparseCholesky (CHOLMOD, or dense when small). A matrix that does
// not split is one block, solved in place. Same interface as SparseCholesky.
#pragma once

#include <string>
#include <vector>

#include "core/linalg/sparse_cholesky.hpp"

namespace dropgrid {

class BlockCholesky {
 public:
  static constexpr int kMaxBlocks = 4;

  explicit BlockCholesky(Ordering ordering = Ordering::amd) : ordering_(ordering) {}

  void analyze(const SparseMatrix& lower);
  FactorResult factorize(const SparseMatrix& lower);
  void solve(const double* b, double* x, int ncols = 1);
  Vector solve(const Vector& b);
  PivotReport pivot_report(const SparseMatrix& lower) const;

  int rows() const { return n_; }
  int blocks() const { return static_cast<int>(parts_.size()); }
  bool analyzed() const { return !parts_.empty(); }
  bool factorized() const { return factorized_; }
  std::size_t factor_nonzeros() const;
  double factor_flops() const;
  std::size_t factor_bytes() const;
  std::string ordering_used() const;

 private:
  struct Part {
    SparseCholesky factor;
    std::vector<int> rows;       // global rows, ascending (empty: the whole matrix)
    SparseMatrix lower;          // the block's lower triangle
    std::vector<int> value_of;   // for each entry of `lower`, its index in the whole matrix's values
    std::vector<double> buffer;  // gathered right-hand sides
  };
  void load(Part& p, const SparseMatrix& lower) const;

  Ordering ordering_;
  int n_ = 0;
  std::vector<Part> parts_;
  bool factorized_ = false;
};

}  // namespace dropgrid
