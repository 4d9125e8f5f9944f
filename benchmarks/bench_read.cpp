// Reading model files (issue 11): the generated N x N grid written as YAML, then read and
// validated by read_model_file, as `dropgrid run` and `dropgrid modes` begin. 577 x 577 is the
// 10⁶-DOF model (332,929 nodes, 998,787 DOFs, 664,704 members, a 48 MB file).
//   ./benchmarks/bench_read --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
// Counters: file_MB, nodes, and read_peak_MiB: the peak resident memory of a child process that
// only reads the file (fork + wait4), so each size's memory is its own.
// Target: the 10⁶-DOF model read in under 5 s with a peak under 1 GiB.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "core/generators/grid_generator.hpp"
#include "io/model_reader.hpp"
#include "io/model_writer.hpp"

namespace dropgrid {
namespace {

// The grid model of size n written once to a temporary file, removed at exit.
class GridFile {
 public:
  explicit GridFile(int n) {
    path_ = (std::filesystem::temp_directory_path() / ("dropgrid_bench_read_" + std::to_string(getpid()) + "_" +
                                                        std::to_string(n) + ".yaml"))
                .string();
    write_model_file(path_, make_grid_model({.nx = n, .ny = n}));
    bytes_ = static_cast<double>(std::filesystem::file_size(path_));
  }
  ~GridFile() { std::remove(path_.c_str()); }
  GridFile(const GridFile&) = delete;
  GridFile& operator=(const GridFile&) = delete;
  const std::string& path() const { return path_; }
  double bytes() const { return bytes_; }

 private:
  std::string path_;
  double bytes_ = 0;
};

// Peak RSS in MiB of a child that reads `path` and exits; -1 if the child failed.
double child_read_peak_mib(const std::string& path) {
  const pid_t pid = fork();
  if (pid == 0) {
    try {
      const LoadedModel m = read_model_file(path);
      _exit(m.model.nodes.empty() ? 2 : 0);
    } catch (...) {
      _exit(1);
    }
  }
  int status = 0;
  rusage usage{};
  if (pid < 0 || wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

void BM_ReadModel(benchmark::State& state) {
  const GridFile file(static_cast<int>(state.range(0)));
  std::size_t nodes = 0;
  for (auto _ : state) {
    const LoadedModel m = read_model_file(file.path());
    nodes = m.model.nodes.size();
  }
  state.counters["file_MB"] = file.bytes() / 1e6;
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["read_peak_MiB"] = child_read_peak_mib(file.path());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * file.bytes()));
}
BENCHMARK(BM_ReadModel)->Arg(100)->Arg(300)->Arg(577)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace dropgrid
