// The design loop of `dropgrid design` (issue 15) on the examples: the distribution, the sizing
// and every verification run, in one thread. Counters: the runs it took, their integrator steps in
// all, the time per run, the last peak, and whether the design was met.
//   ./benchmarks/bench_design --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "core/design/cushion_design.hpp"
#include "io/model_reader.hpp"

namespace dropgrid {
namespace {

void design(benchmark::State& state, const std::string& file, const std::vector<std::string>& settings, double g, DistributionRule rule) {
  const LoadedModel l = read_model_file(std::string(DROPGRID_SOURCE_DIR) + "/examples/" + file, settings);
  DesignTarget t;
  t.g = g;
  t.material = 0;
  t.rule = rule;
  for (const Cushion& c : l.model.cushions) t.pad_nodes.push_back(c.node);
  CushionDesign d;
  for (auto _ : state) {
    d = design_cushions(l.model, t);
    benchmark::DoNotOptimize(d.pads.data());
  }
  state.counters["runs"] = static_cast<double>(d.runs.size());
  long steps = 0;
  for (const DesignRun& r : d.runs) steps += r.steps;
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["met"] = d.met ? 1 : 0;
  state.counters["pads"] = static_cast<double>(d.pads.size());
  state.counters["peak_g"] = d.runs.back().peak_g;
  state.counters["s_per_run"] = benchmark::Counter(static_cast<double>(d.runs.size()), benchmark::Counter::kIsIterationInvariantRate |
                                                                                         benchmark::Counter::kInvert);
}

void BM_DesignTruck(benchmark::State& state, DistributionRule rule) { design(state, "truck/truck.yaml", {}, 12, rule); }
void BM_DesignM37(benchmark::State& state) {
  design(state, "m37/m37.yaml", {"cushion_materials={paper: {stress: 27.7778, densification_strain: 0.7, layer: 0.5}}"}, 11,
         DistributionRule::tributary);
}

BENCHMARK_CAPTURE(BM_DesignTruck, tributary, DistributionRule::tributary)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_DesignTruck, stiffness, DistributionRule::stiffness)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DesignM37)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace dropgrid
