// main() of dropgrid's benchmark programs: huge pages as in the dropgrid program (see
// app/huge_pages.hpp), then Google Benchmark.
#include <benchmark/benchmark.h>

#include "app/huge_pages.hpp"

int main(int argc, char** argv) {
  dropgrid::enable_huge_pages(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
