// The same results on any number of threads (issue 11): every kernel that runs on threads, and a
// whole drop, bit for bit from 1 to 2 threads. The 60 x 60 grid is where every parallel path
// runs with the production thresholds (10,800 DOFs; vectors of 7,201 entries and products of
// 40,000 non-zeros, above kParallelThreshold = 20,000 where it counts). Before the fix every
// result file differed (up to 1e-7 of a column's maximum, 5 against 6 restarts).
#include <gtest/gtest.h>
#include <omp.h>


#include "core/drop/drop_problem.hpp"
#include "core/drop/drop_simulation.hpp"
#include "core/generators/grid_generator.hpp"
#include "core/structure/structural_system.hpp"
#include "tests/random_vector.hpp"

namespace dropgrid {
namespace {

// Runs f with `threads` OpenMP threads.
template <typename F>
auto with_threads(int threads, F&& f) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  auto r = f();
  omp_set_num_threads(before);
  return r;
}

Model grid60() {
  Model m = make_grid_model({.nx = 60, .ny = 60});
  m.analysis.t_end = 0.01;
  return m;
}

bool bitwise_equal(const Vector& a, const Vector& b) {
  return a.size() == b.size() && std::equal(a.data(), a.data() + a.size(), b.data());
}

TEST(Threads, KernelsGiveTheSameBitsOnOneAndTwoThreads) {
  if (omp_get_num_procs() < 2) GTEST_SKIP() << "one processor: OpenMP would not use a second thread";
  const Model model = grid60();
  auto kernels = [&] {
    StructuralSystem s(model);
    DropProblem p(s);
    std::vector<PadEvent> events;
    Vector y = p.start(events);
    y.head(2 * s.n_massed()) += 1e-3 * testing::random_vector(2 * s.n_massed(), 1);
    std::vector<Vector> out;
    out.push_back(s.condensed().apply(testing::random_vector(s.n_massed(), 2)));
    Vector ydot(y.size());
    p.rhs(0.0, y.data(), ydot.data());
    out.push_back(ydot);
    const Vector b = testing::random_vector(p.size(), 3);
    Vector x(p.size());
    EXPECT_TRUE(p.newton_setup(1e-5));
    p.newton_solve(b.data(), x.data());
    out.push_back(x);
    Vector xi(p.size());
    EXPECT_TRUE(p.newton_solve_iterative(1e-5, b.data(), xi.data()));
    out.push_back(xi);
    return out;
  };
  const auto one = with_threads(1, kernels), two = with_threads(2, kernels);
  const char* names[] = {"K* x", "rhs", "direct Newton solve", "iterative Newton solve"};
  for (std::size_t k = 0; k < one.size(); ++k) EXPECT_TRUE(bitwise_equal(one[k], two[k])) << names[k] << " differs";
}

TEST(Threads, ADropGivesTheSameResultsOnOneAndTwoThreads) {
  if (omp_get_num_procs() < 2) GTEST_SKIP() << "one processor: OpenMP would not use a second thread";
  const Model model = grid60();
  auto drop = [&] {
    StructuralSystem s(model);
    DropProblem p(s);
    std::vector<double> rows;
    DropObserver obs;
    obs.row = [&](double t, const std::vector<double>& row) {
      rows.push_back(t);
      rows.insert(rows.end(), row.begin(), row.end());
    };
    const DropResult r = simulate(p, obs);
    EXPECT_TRUE(r.complete) << r.failure;
    rows.push_back(static_cast<double>(r.stats.steps));
    rows.push_back(static_cast<double>(r.restarts));
    rows.push_back(r.energy.balance_error);
    return rows;
  };
  const std::vector<double> one = with_threads(1, drop), two = with_threads(2, drop);
  ASSERT_EQ(one.size(), two.size()) << "different row counts or steps";
  std::size_t first = one.size();
  for (std::size_t i = 0; i < one.size() && first == one.size(); ++i)
    if (one[i] != two[i]) first = i;
  EXPECT_EQ(first, one.size()) << "first difference at value " << first << ": " << one[first] << " against " << two[first];
}

}  // namespace
}  // namespace dropgrid
