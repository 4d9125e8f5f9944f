// Foundation benchmarks (issue 2) for square grids of the "grid" family from 10x10 to 300x300
// nodes (3 DOFs per node: w massed, rx and ry condensed):
//   BM_Assemble       elements, DOF numbering, K lower triangle (+ M) and block split
//   BM_AnalyzeFactor  CHOLMOD symbolic analysis + numeric factorization of K22
//   BM_Setup          the two above together: what a run pays before integrating
//   BM_KStarApply     one application y = K* x
// Counters: dofs, nnz_L (factor non-zeros), factor_MiB, peak_rss_MiB (of the whole process so far:
// run one size alone, e.g. --benchmark_filter='/300$', for its own peak).
//   BM_LanczosModes   the lowest 20 natural frequencies by shift-invert Lanczos
// Targets (300x300, 270,000 DOFs, 2 cores): setup < 1.5 s, peak memory < 1 GiB, K* < 25 ms.
#include <benchmark/benchmark.h>

#include "benchmarks/peak_memory.hpp"
#include "core/generators/grid_generator.hpp"
#include "core/model/assembly.hpp"
#include "core/structure/condensed_stiffness.hpp"
#include "core/structure/modal_analysis.hpp"
#include "core/structure/structural_system.hpp"

namespace dropgrid {
namespace {

Model grid(int n) { return make_grid_model({.nx = n, .ny = n}); }

void report_factor(benchmark::State& state, const StructuralSystem& s) {
  const BlockCholesky& f = const_cast<StructuralSystem&>(s).condensed().k22_factor();
  state.counters["dofs"] = s.dofs().n_active();
  state.counters["nnz_L"] = static_cast<double>(f.factor_nonzeros());
  state.counters["factor_MiB"] = static_cast<double>(f.factor_bytes()) / (1024.0 * 1024.0);
  state.counters["peak_rss_MiB"] = bench::peak_rss_mib();
}

void BM_Assemble(benchmark::State& state) {
  const Model m = grid(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const ElementList e = build_elements(m);
    const DofMap d = DofMap::build(e, static_cast<int>(m.nodes.size()));
    SparseMatrix k = assemble_lower(e, d, Contribution::stiffness);
    SparseMatrix mass = assemble_lower(e, d, Contribution::mass);
    PartitionedMatrix p = PartitionedMatrix::split(k, d.n_massed());
    benchmark::DoNotOptimize(p.k22_lower.nonZeros());
    benchmark::DoNotOptimize(mass.nonZeros());
    state.counters["dofs"] = d.n_active();
    state.counters["nnz_K"] = static_cast<double>(k.nonZeros());
  }
}

void BM_AnalyzeFactor(benchmark::State& state) {
  const Model m = grid(static_cast<int>(state.range(0)));
  const ElementList e = build_elements(m);
  const DofMap d = DofMap::build(e, static_cast<int>(m.nodes.size()));
  const SparseMatrix k = assemble_lower(e, d, Contribution::stiffness);
  const PartitionedMatrix p = PartitionedMatrix::split(k, d.n_massed());
  std::size_t nnz = 0;
  for (auto _ : state) {
    SparseCholesky f;
    f.analyze(p.k22_lower);
    if (!f.factorize(p.k22_lower).ok()) state.SkipWithError("K22 not positive definite");
    nnz = f.factor_nonzeros();
  }
  state.counters["dofs"] = d.n_active();
  state.counters["nnz_L"] = static_cast<double>(nnz);
  state.counters["peak_rss_MiB"] = bench::peak_rss_mib();
}

void BM_Setup(benchmark::State& state) {
  const Model m = grid(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    StructuralSystem s(m);
    benchmark::DoNotOptimize(s.n_massed());
    state.PauseTiming();
    report_factor(state, s);
    state.ResumeTiming();
  }
}

void BM_KStarApply(benchmark::State& state) {
  const Model m = grid(static_cast<int>(state.range(0)));
  StructuralSystem s(m);
  Vector x = Vector::Random(s.n_massed()), y(s.n_massed());
  for (auto _ : state) {
    s.condensed().apply(x.data(), y.data());
    benchmark::DoNotOptimize(y.data());
  }
  report_factor(state, s);
}

// The lowest 20 modes by shift-invert Lanczos (one CHOLMOD factorization of K - sigma M, then
// one solve per Lanczos step). Target: seconds for a 100,000-node grid (316 x 316).
void BM_LanczosModes(benchmark::State& state) {
  const Model m = make_grid_model({.nx = static_cast<int>(state.range(0)), .ny = static_cast<int>(state.range(0)), .pad_every = 0});
  StructuralSystem s(m);
  int applications = 0;
  for (auto _ : state) {
    ModalOptions o;
    o.count = 20;
    o.method = ModalMethod::lanczos;
    const ModalResult r = compute_modes(s, o);
    applications = r.operator_applications;
    if (r.rigid_modes != 3) state.SkipWithError("expected 3 rigid-body modes");
  }
  state.counters["dofs"] = s.dofs().n_active();
  state.counters["solves"] = applications;
  state.counters["peak_rss_MiB"] = bench::peak_rss_mib();
}
BENCHMARK(BM_LanczosModes)->Arg(100)->Arg(316)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

#define DROPGRID_SIZES ->Arg(10)->Arg(30)->Arg(100)->Arg(200)->Arg(300)->Unit(benchmark::kMillisecond)->UseRealTime()
BENCHMARK(BM_Assemble) DROPGRID_SIZES;
BENCHMARK(BM_AnalyzeFactor) DROPGRID_SIZES;
BENCHMARK(BM_Setup) DROPGRID_SIZES;
BENCHMARK(BM_KStarApply) DROPGRID_SIZES;

}  // namespace
}  // namespace dropgrid
