// A vector of n numbers uniform in [-1, 1] from a fixed seed: right-hand sides and states for
// the tests of the solvers and the threads.
#pragma once

#include <random>

#include "core/linalg/sparse_types.hpp"

namespace dropgrid::testing {

inline Vector random_vector(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Vector v(n);
  for (int i = 0; i < n; ++i) v(i) = u(gen);
  return v;
}

}  // namespace dropgrid::testing
