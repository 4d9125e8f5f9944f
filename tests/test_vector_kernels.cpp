// dropgrid's N_Vector kernels against SUNDIALS's own serial implementations (an independent
// implementation of the same operations), and their independence of the thread count.
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <omp.h>
#include <sundials/sundials_context.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "core/linalg/parallel.hpp"
#include "core/ode/sundials/vector_kernels.hpp"

namespace dropgrid {
namespace {

class VectorKernels : public ::testing::TestWithParam<long> {
 protected:
  void SetUp() override {
    ASSERT_EQ(SUNContext_Create(nullptr, &ctx_), 0);
    n_ = GetParam();
    for (int k = 0; k < 4; ++k) {
      stock_.push_back(N_VNew_Serial(n_, ctx_));
      ours_.push_back(N_VNew_Serial(n_, ctx_));
      install_vector_kernels(ours_.back());
    }
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int k = 0; k < 4; ++k)
      for (long i = 0; i < n_; ++i) {
        double v = u(gen);
        if (k == 2 && i % 5 == 0) v = -v;  // a mask-like vector with both signs
        NV_Ith_S(stock_[k], i) = NV_Ith_S(ours_[k], i) = v;
      }
  }
  void TearDown() override {
    for (N_Vector v : stock_) N_VDestroy(v);
    for (N_Vector v : ours_) N_VDestroy(v);
    SUNContext_Free(&ctx_);
  }
  // Element-wise results must be identical: each entry is the same floating-point expression.
  void expect_same(int k) const {
    for (long i = 0; i < n_; ++i) ASSERT_EQ(NV_Ith_S(ours_[k], i), NV_Ith_S(stock_[k], i)) << "entry " << i;
  }
  SUNContext ctx_ = nullptr;
  long n_ = 0;
  std::vector<N_Vector> stock_, ours_;
};

TEST_P(VectorKernels, ElementWiseOperationsEqualSundialsSerial) {
  N_VLinearSum_Serial(1.5, stock_[0], -0.25, stock_[1], stock_[3]);
  N_VLinearSum(1.5, ours_[0], -0.25, ours_[1], ours_[3]);
  expect_same(3);
  N_VProd_Serial(stock_[0], stock_[1], stock_[3]);
  N_VProd(ours_[0], ours_[1], ours_[3]);
  expect_same(3);
  N_VDiv_Serial(stock_[0], stock_[1], stock_[3]);
  N_VDiv(ours_[0], ours_[1], ours_[3]);
  expect_same(3);
  N_VScale_Serial(-3.0, stock_[1], stock_[3]);
  N_VScale(-3.0, ours_[1], ours_[3]);
  expect_same(3);
  N_VAbs_Serial(stock_[2], stock_[3]);
  N_VAbs(ours_[2], ours_[3]);
  expect_same(3);
  N_VInv_Serial(stock_[2], stock_[3]);
  N_VInv(ours_[2], ours_[3]);
  expect_same(3);
  N_VAddConst_Serial(stock_[2], 0.75, stock_[3]);
  N_VAddConst(ours_[2], 0.75, ours_[3]);
  expect_same(3);
  N_VCompare_Serial(1.0, stock_[2], stock_[3]);
  N_VCompare(1.0, ours_[2], ours_[3]);
  expect_same(3);
  N_VConst_Serial(4.5, stock_[3]);
  N_VConst(4.5, ours_[3]);
  expect_same(3);
}

TEST_P(VectorKernels, FusedOperationsEqualRepeatedLinearSums) {
  // Reference: the fused operations written as the linear sums they stand for, with stock ops.
  double c[3] = {0.5, -2.0, 3.0};
  N_VScale_Serial(c[0], stock_[0], stock_[3]);
  N_VLinearSum_Serial(1.0, stock_[3], c[1], stock_[1], stock_[3]);
  N_VLinearSum_Serial(1.0, stock_[3], c[2], stock_[2], stock_[3]);
  N_Vector xs[3] = {ours_[0], ours_[1], ours_[2]};
  ASSERT_EQ(N_VLinearCombination(3, c, xs, ours_[3]), 0);
  expect_same(3);

  // z = c0 z + c1 x: the output aliases the first input, as CVODE uses it.
  N_VLinearSum_Serial(c[0], stock_[0], c[1], stock_[1], stock_[0]);
  N_Vector alias[2] = {ours_[0], ours_[1]};
  ASSERT_EQ(N_VLinearCombination(2, c, alias, ours_[0]), 0);
  expect_same(0);

  double a[2] = {0.25, -1.5};
  N_VLinearSum_Serial(a[0], stock_[1], 1.0, stock_[2], stock_[3]);
  N_Vector ys[2] = {ours_[2], ours_[0]}, zs[2] = {ours_[3], ours_[0]};
  ASSERT_EQ(N_VScaleAddMulti(2, a, ours_[1], ys, zs), 0);
  expect_same(3);
}

TEST_P(VectorKernels, ReductionsAgreeWithSundialsSerial) {
  // Reductions sum in another order: agreement to a few ulps of the sum of magnitudes.
  const double tol = 1e-14 * static_cast<double>(n_);
  auto near = [&](double ours, double stock, double scale) { EXPECT_NEAR(ours, stock, tol * scale); };
  near(N_VDotProd(ours_[0], ours_[1]), N_VDotProd_Serial(stock_[0], stock_[1]), 4.0);
  near(N_VWrmsNorm(ours_[0], ours_[1]), N_VWrmsNorm_Serial(stock_[0], stock_[1]), 4.0);
  near(N_VWrmsNormMask(ours_[0], ours_[1], ours_[2]), N_VWrmsNormMask_Serial(stock_[0], stock_[1], stock_[2]), 4.0);
  near(N_VWL2Norm(ours_[0], ours_[1]), N_VWL2Norm_Serial(stock_[0], stock_[1]), 4.0 * std::sqrt(n_));
  near(N_VL1Norm(ours_[0]), N_VL1Norm_Serial(stock_[0]), 2.0);
  EXPECT_EQ(N_VMaxNorm(ours_[0]), N_VMaxNorm_Serial(stock_[0]));
  EXPECT_EQ(N_VMin(ours_[0]), N_VMin_Serial(stock_[0]));

  NV_Ith_S(stock_[2], n_ / 2) = NV_Ith_S(ours_[2], n_ / 2) = 0.0;
  EXPECT_EQ(N_VInvTest(ours_[2], ours_[3]), N_VInvTest_Serial(stock_[2], stock_[3]));
  EXPECT_FALSE(N_VInvTest(ours_[2], ours_[3]));
}

TEST_P(VectorKernels, ClonesInheritTheKernels) {
  N_Vector clone = N_VClone(ours_[0]);
  EXPECT_EQ(clone->ops->nvlinearcombination, ours_[0]->ops->nvlinearcombination);
  EXPECT_NE(clone->ops->nvlinearsum, stock_[0]->ops->nvlinearsum);
  N_VDestroy(clone);
}

TEST_P(VectorKernels, ResultsDoNotDependOnTheThreadCount) {
  const int saved = omp_get_max_threads();
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    std::vector<double> r;
    r.push_back(N_VWrmsNorm(ours_[0], ours_[1]));
    r.push_back(N_VDotProd(ours_[0], ours_[2]));
    r.push_back(N_VL1Norm(ours_[1]));
    N_VLinearSum(0.5, ours_[0], 2.0, ours_[1], ours_[3]);
    r.push_back(N_VMaxNorm(ours_[3]));
    return r;
  };
  const std::vector<double> one = run(1), two = run(2);
  omp_set_num_threads(saved);
  EXPECT_EQ(one, two);
}

// 25 entries (the M37 state), one reduction block plus a few, and a vector long enough for the
// threaded path (kParallelThreshold) with a partial last block.
INSTANTIATE_TEST_SUITE_P(Lengths, VectorKernels,
                         ::testing::Values(25L, kReductionBlock + 3, 3 * kParallelThreshold + 17));

}  // namespace
}  // namespace dropgrid
