#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>

#include "app/commands.hpp"
#include "core/drop/drop_simulation.hpp"
#include "core/error.hpp"
#include "io/input_error.hpp"
#include "io/model_reader.hpp"
#include "io/results_writer.hpp"
#include "io/vtk_series_writer.hpp"

namespace dropgrid::app {
namespace {

// Tables on the terminal stop after this many rows; summary.json has them all.
constexpr std::size_t kMaxRows = 20;

void print_more(std::size_t total) {
  if (total > kMaxRows) std::printf("%8s (%zu more in summary.json)\n", "...", total - kMaxRows);
}

void print_summary(const Model& model, const StructuralSystem& system, const DropResult& r, const std::string& out) {
  std::printf("%s: %d active DOFs (%d massed, %d condensed), integrator %s\n",
              model.name.empty() ? "model" : model.name.c_str(), system.dofs().n_active(), system.n_massed(),
              system.n_massless(), integrator_name(model.analysis.integrator));
  std::printf("%8s %12s %12s %12s\n", "node", "peak g", "min g", "min w");
  for (std::size_t i = 0; i < std::min(kMaxRows, r.nodes.size()); ++i) {
    const NodePeaks& n = r.nodes[i];
    std::printf("%8d %12.4g %12.4g %12.4g\n", n.node_id, n.peak_accel_g, n.min_accel_g, n.min_w);
  }
  print_more(r.nodes.size());
  if (!r.pads.empty()) {
    std::printf("%8s %12s %12s %9s\n", "pad", "max crush", "stop time", "bottomed");
    for (std::size_t i = 0; i < std::min(kMaxRows, r.pads.size()); ++i) {
      const PadSummary& p = r.pads[i];
      char stop[32] = "-";
      if (p.stop_time) std::snprintf(stop, sizeof stop, "%.6g", *p.stop_time);
      std::printf("%8d %12.4g %12s %9s\n", p.node_id, p.max_crush, stop, p.bottomed ? "yes" : "no");
    }
    print_more(r.pads.size());
  }
  std::printf("energy balance error %.3g; %ld steps, %ld rhs evaluations, %zu events, %.3g s\n", r.energy.balance_error,
              r.stats.steps, r.stats.rhs_evals, r.events_count, r.wall_time_s);
  std::printf("wrote %s/history.csv, events.csv, summary.json\n", out.c_str());
}

// A progress bar on the terminal (stderr), shown once a run has lasted a second.
class ProgressBar {
 public:
  explicit ProgressBar(double t_end) : t_end_(t_end), enabled_(isatty(STDERR_FILENO)), start_(Clock::now()) {}
  ~ProgressBar() {
    if (shown_) std::fputs("\r\033[K", stderr);
  }
  void update(double t) {
    if (!enabled_) return;
    const auto now = Clock::now();
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    shown_ = true;
    const double f = std::min(1.0, t / t_end_);
    const int width = 40, done = static_cast<int>(f * width);
    std::fprintf(stderr, "\r[%.*s%*s] %3.0f%%  t = %.4g s\033[K", done, "########################################", width - done, "",
                 100 * f, t);
    std::fflush(stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  double t_end_;
  bool enabled_, shown_ = false;
  Clock::time_point start_, last_;
};

}  // namespace

int run_drop(const RunArgs& args) {
  LoadedModel loaded = read_model_file(args.model);
  const Model& model = loaded.model;
  if (!model.analysis.given) throw InputError(loaded.sources.format("analysis", "a run needs analysis with t_end and output_interval"));

  std::optional<StructuralSystem> system;
  std::optional<DropProblem> problem;
  try {
    system.emplace(model, SystemOptions{parse_ordering(args.ordering)});
    problem.emplace(*system);
  } catch (const ModelError& e) {
    throw InputError(loaded.sources.format(e));
  } catch (const MechanismError& e) {
    throw InputError(loaded.sources.format(e));
  }

  make_output_dir(args.out);
  HistoryWriter history(args.out, history_columns(model));
  std::vector<PadEvent> events;
  DropObserver observer;
  observer.row = [&](double t, const std::vector<double>& row) { history.row(t, row); };
  observer.event = [&](const PadEvent& e) { events.push_back(e); };
  std::optional<VtkSeriesWriter> vtk;
  if (args.vtk) {
    vtk.emplace(args.out, *system);
    observer.snapshot = [&](const Snapshot& s) { vtk->write(s); };
    observer.snapshot_every = args.vtk_every;
  }
  std::optional<ProgressBar> progress;
  if (!args.quiet) {
    progress.emplace(model.analysis.t_end);
    observer.step = [&](double t) { progress->update(t); };
  }
  const DropResult result = simulate(*problem, observer);
  progress.reset();
  history.finish();
  write_events_csv(args.out, events);
  write_summary_json(args.out, *system, result);
  if (vtk) vtk->finish();
  if (!args.quiet) {
    print_summary(model, *system, result, args.out);
    if (vtk) std::printf("wrote %s/vtk/drop.pvd: %zu frames, %.3g MiB\n", args.out.c_str(), vtk->frames(), vtk->bytes_written() / 1048576.0);
  }
  if (!result.complete) {
    std::fprintf(stderr, "dropgrid: solver failure %s (results up to there are written, summary marked incomplete)\n",
                 result.failure.c_str());
    return 1;
  }
  return 0;
}

}  // namespace dropgrid::app
