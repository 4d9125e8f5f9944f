// SparseCholesky: dropgrid's interface to CHOLMOD's supernodal sparse Cholesky factorization
// A = P' L L' P of a symmetric positive definite matrix given by its lower triangle.
//
// analyze() runs the fill-reducing ordering and symbolic analysis once per sparsity pattern;
// factorize() may then be called many times for matrices of that pattern (numeric
// refactorization only). A non-positive-definite matrix is a recoverable status
// (FactorStatus::not_positive_definite, with the failing column), never an exception; a fatal
// CHOLMOD failure (out of memory, invalid input) throws SolverError. CHOLMOD prints nothing.
// A sparse factor is never turned into an explicit inverse.
//
// Matrices of at most kDenseLimit rows are factored densely instead (same interface and
// statuses): CHOLMOD's fixed cost per call dominates there (the M37 model's K22 is 8 x 8). Their
// solves multiply by the inverse formed from the dense factor: at this size a product is several
// times faster than two substitutions, and its forward error is of the same order, cond(A) eps.
//
// Solves with a supernodal factor use dropgrid's own substitutions (core/linalg/supernodal_solve.hpp),
// which read L once per direction for all right-hand sides; CHOLMOD's solve serves the rest.
//
// Not thread-safe: solve() reuses workspace owned by the object.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/linalg/sparse_types.hpp"

namespace dropgrid {

enum class Ordering {
  automatic,  // CHOLMOD's default: AMD, then METIS if AMD's fill is poor
  amd,        // approximate minimum degree
  metis,      // METIS nested dissection
  nesdis,     // CHOLMOD's nested dissection (METIS + constrained minimum degree)
};

/// Parses "auto", "amd", "metis", "nesdis"; throws UsageError otherwise.
Ordering parse_ordering(const std::string& name);
const char* ordering_name(Ordering ordering);

enum class FactorStatus { ok, not_positive_definite };

struct FactorResult {
  FactorStatus status = FactorStatus::ok;
  int column = -1;  // original (unpermuted) column where positive definiteness failed
  bool ok() const { return status == FactorStatus::ok; }
};

/// Smallest ratio L_jj² / A_jj over the columns, and where it occurs: 1 for a diagonal matrix,
/// about eps for a matrix that is singular in exact arithmetic (a mechanism).
struct PivotReport {
  double min_ratio = 1;
  int column = -1;  // original column index
};

class SparseCholesky {
 public:
  static constexpr int kDenseLimit = 64;

  explicit SparseCholesky(Ordering ordering = Ordering::amd);
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;
  SparseCholesky(SparseCholesky&&) noexcept;
  SparseCholesky& operator=(SparseCholesky&&) noexcept;

  /// Symbolic analysis of the pattern of `lower` (square, lower triangle, compressed).
  void analyze(const SparseMatrix& lower);
  /// Numeric factorization of `lower`, which must have the analysed pattern.
  FactorResult factorize(const SparseMatrix& lower);

  /// x = A⁻¹ b for `ncols` right-hand sides stored column after column (length n each).
  /// b and x may be the same array.
  void solve(const double* b, double* x, int ncols = 1);
  Vector solve(const Vector& b);

  /// Pivot growth check of the last successful factorization of `lower`.
  PivotReport pivot_report(const SparseMatrix& lower) const;

  int rows() const { return n_; }
  bool analyzed() const;
  bool factorized() const { return factorized_; }
  /// Non-zeros of L (supernodal storage, including the zeros that amalgamation adds).
  std::size_t factor_nonzeros() const;
  /// Floating-point operations of one factorization, as CHOLMOD estimates them.
  double factor_flops() const;
  /// Bytes of the numeric factor (values and integer pattern).
  std::size_t factor_bytes() const;
  /// Ordering CHOLMOD used (after `automatic`, the one it selected).
  std::string ordering_used() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int n_ = 0;
  bool factorized_ = false;
  bool dense_ = false;
  Eigen::MatrixXd dense_l_;        // dense path: L (lower triangle) of A = L Lᵀ
  Eigen::MatrixXd dense_inverse_;  // and A⁻¹, which the solves apply
  std::vector<double> dense_work_; // solve scratch for x == b
  std::vector<double> solve_work_;  // supernodal solve scratch
};

}  // namespace dropgrid
