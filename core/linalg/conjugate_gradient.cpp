#include "core/linalg/conjugate_gradient.hpp"

#include <cmath>

namespace dropgrid {

int cg_iteration_bound(double kappa, double reduction) {
  if (!(kappa >= 1)) kappa = 1;
  const double s = std::sqrt(kappa);
  const double rho = (s - 1) / (s + 1);
  if (rho <= 0) return 1;
  const double k = std::log(reduction / 2) / std::log(rho);
  return k < 1 ? 1 : static_cast<int>(std::ceil(k));
}

CgResult conjugate_gradient(const std::function<void(const double*, double*)>& apply, const Vector& inv_diag,
                            const Vector& b, Vector& x, double tol, int max_iterations) {
  CgResult result;
  const Eigen::Index n = b.size();
  x.setZero(n);
  Vector r = b;
  Vector z = inv_diag.cwiseProduct(r);
  double rz = r.dot(z);
  const double rz0 = rz;
  if (rz0 == 0) {
    result.converged = true;
    return result;
  }
  Vector p = z, ap(n);
  while (result.iterations < max_iterations) {
    apply(p.data(), ap.data());
    const double pap = p.dot(ap);
    if (!(pap > 0)) break;  // not positive definite (or a NaN): give up
    const double alpha = rz / pap;
    x += alpha * p;
    r -= alpha * ap;
    ++result.iterations;
    z = inv_diag.cwiseProduct(r);
    const double rz_new = r.dot(z);
    result.relative_residual = std::sqrt(std::abs(rz_new / rz0));
    if (result.relative_residual <= tol) {
      result.converged = true;
      break;
    }
    p = z + (rz_new / rz) * p;
    rz = rz_new;
  }
  return result;
}

}  // namespace dropgrid
