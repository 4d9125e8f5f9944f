// out = a b for dense matrices, by Eigen's coefficient-based product where the product is small
// (the exact integrator's series: 8 x 8 times 8 x 17 on M37), whose blocked GEMM path costs
// more in packing and set-up than in arithmetic there.
#pragma once

#include <Eigen/Dense>

namespace dropgrid {

/// Below this many multiply-adds the coefficient-based product is used.
inline constexpr double kSmallProduct = 1 << 15;

template <class A, class B>
void small_product(const A& a, const B& b, Eigen::MatrixXd& out) {
  if (static_cast<double>(a.rows()) * static_cast<double>(a.cols()) * static_cast<double>(b.cols()) < kSmallProduct)
    out.noalias() = a.lazyProduct(b);
  else
    out.noalias() = a * b;
}

}  // namespace dropgrid
