// Drop-run benchmarks (issue 3): the M37 model for each integrator (target: under 2 ms wall on
// one core for bdf and erk, 60 ms of impact), and a 100 x 40 grid (12,000 DOFs) with a pad at
// every fourth node, 20 ms of impact with bdf (target: under 10 s). Results are discarded;
// counters report steps and events. The M37 runs are repeated at three relative tolerances
// (the spec's default 1e-8, 1e-6, 1e-5): the step count, not the cost of a step, decides there.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "core/drop/drop_simulation.hpp"
#include "core/generators/grid_generator.hpp"
#include "io/model_reader.hpp"

namespace dropgrid {
namespace {

void run_model(benchmark::State& state, Model& m) {
  StructuralSystem s(m);
  DropResult r;
  for (auto _ : state) {
    DropProblem p(s);
    r = simulate(p, {});
    if (!r.complete) state.SkipWithError(r.failure.c_str());
  }
  state.counters["steps"] = static_cast<double>(r.stats.steps);
  state.counters["rhs"] = static_cast<double>(r.stats.rhs_evals);
  state.counters["events"] = static_cast<double>(r.events_count);
  state.counters["dofs"] = s.dofs().n_active();
  state.counters["massed"] = s.n_massed();
  if (r.stats.propagators > 0) state.counters["propagators"] = static_cast<double>(r.stats.propagators);
  // Time per event (exact: its cost is the propagators and the root searches at events).
  if (r.events_count > 0)
    state.counters["s_per_event"] = benchmark::Counter(static_cast<double>(r.events_count), benchmark::Counter::kIsIterationInvariantRate |
                                                                                        benchmark::Counter::kInvert);
}

// Argument: -log10(rtol) (atol stays the spec's 1e-10 in). 8 is the spec's default.
void BM_M37(benchmark::State& state, Integrator integrator) {
  LoadedModel l = read_model_file(std::string(DROPGRID_SOURCE_DIR) + "/examples/m37/m37.yaml");
  l.model.analysis.integrator = integrator;
  l.model.analysis.t_end = 0.06;
  l.model.analysis.h = 2e-6;
  l.model.analysis.rtol = std::pow(10.0, -static_cast<double>(state.range(0)));
  run_model(state, l.model);
}
void tolerances(benchmark::internal::Benchmark* b) {
  b->ArgName("rtol_exp")->Arg(8)->Arg(6)->Arg(5)->Unit(benchmark::kMillisecond)->UseRealTime();
}
BENCHMARK_CAPTURE(BM_M37, bdf, Integrator::bdf)->Apply(tolerances);
BENCHMARK_CAPTURE(BM_M37, adams, Integrator::adams)->Apply(tolerances);
BENCHMARK_CAPTURE(BM_M37, erk, Integrator::erk)->Apply(tolerances);
BENCHMARK_CAPTURE(BM_M37, rk4, Integrator::rk4)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();
// exact (issue 16): target under 0.5 ms, and at least 10x faster than erk at rtol 1e-8 in the
// same run (its rtol plays no part).
BENCHMARK_CAPTURE(BM_M37, exact, Integrator::exact)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();

// A grid of nx x ny nodes (argument: nx = ny) with a pad at every fourth node, 20 ms, with
// exact and the SUNDIALS integrators side by side: the size up to which exact pays
// (ExactIntegrator::kMaxDofs).
void BM_GridExact(benchmark::State& state, Integrator integrator) {
  const int n = static_cast<int>(state.range(0));
  Model m = make_grid_model({.nx = n, .ny = n, .pad_every = 4});
  m.analysis.given = true;
  m.analysis.t_end = 0.02;
  m.analysis.output_interval = 1e-3;
  m.analysis.integrator = integrator;
  m.output_nodes = {0};
  run_model(state, m);
}
void grid_sizes(benchmark::internal::Benchmark* b) {
  b->ArgName("n")->Arg(10)->Arg(20)->Arg(30)->Arg(40)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
}
BENCHMARK_CAPTURE(BM_GridExact, exact, Integrator::exact)->Apply(grid_sizes);
BENCHMARK_CAPTURE(BM_GridExact, bdf, Integrator::bdf)->Apply(grid_sizes);
BENCHMARK_CAPTURE(BM_GridExact, erk, Integrator::erk)->Apply(grid_sizes);

void BM_GridDrop(benchmark::State& state) {
  Model m = make_grid_model({.nx = 100, .ny = 40, .pad_every = 4});
  m.analysis.given = true;
  m.analysis.t_end = 0.02;
  m.analysis.output_interval = 1e-3;
  m.analysis.integrator = Integrator::bdf;
  m.output_nodes = {0};
  run_model(state, m);
}
BENCHMARK(BM_GridDrop)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace dropgrid
