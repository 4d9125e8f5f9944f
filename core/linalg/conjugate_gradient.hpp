// Conjugate gradients with a diagonal (Jacobi) preconditioner, for symmetric positive definite
// operators given as a function y = A x.
//
// Used by DropProblem for the Newton systems of small implicit steps, a M + c K* + ..., where the
// mass diagonal is so close to the whole matrix that a few K* applications replace a sparse
// factorization. The number of iterations is known in advance from a bound kappa on the
// condition number of P⁻¹A: the A-norm of the error falls at least as 2 rho^k,
// rho = (sqrt(kappa) - 1) / (sqrt(kappa) + 1) (e.g. Saad, Iterative Methods for Sparse Linear
// Systems, 2nd ed., Theorem 6.29).
#pragma once

#include <functional>

#include "core/linalg/sparse_types.hpp"

namespace dropgrid {

struct CgResult {
  int iterations = 0;
  bool converged = false;
  double relative_residual = 0;  // sqrt(r' P⁻¹ r / b' P⁻¹ b) at the end
};

/// Iterations after which 2 rho^k <= reduction for condition number kappa >= 1.
int cg_iteration_bound(double kappa, double reduction);

/// Solves A x = b from x = 0 until the preconditioned residual norm is at most tol times that of
/// b, or max_iterations have run. inv_diag is P⁻¹ (entry-wise).
CgResult conjugate_gradient(const std::function<void(const double*, double*)>& apply, const Vector& inv_diag,
                            const Vector& b, Vector& x, double tol, int max_iterations);

}  // namespace dropgrid
