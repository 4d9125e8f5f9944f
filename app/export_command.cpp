// `dropgrid export inp`: a model as a CalculiX input file (io/calculix_writer.hpp,
// docs/calculix.md). With --step dynamic its step is the drop instead of the modes: a *DYNAMIC step of the pads'
// constant crush forces; those hold until the first pad stops, which this command finds by
// running the drop itself.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/commands.hpp"
#include "core/drop/drop_problem.hpp"
#include "core/drop/drop_simulation.hpp"
#include "core/error.hpp"
#include "core/number_text.hpp"
#include "core/structure/structural_system.hpp"
#include "io/atomic_file.hpp"
#include "io/calculix_writer.hpp"
#include "io/model_reader.hpp"
#include "io/printable.hpp"

namespace dropgrid::app {
namespace {

constexpr double kIncrementsPerStep = 1000;  // the default increment: about 1/1000 of the step

// The time of the first pad stop (law `report`: the only change of a pad's force after contact),
// or nothing when none stops within the model's t_end.
std::optional<double> first_stop(const Model& model) {
  StructuralSystem system(model);
  DropProblem problem(system);
  std::optional<double> stop;
  DropObserver observer;
  observer.event = [&](const PadEvent& e) {
    if (e.to == PadState::off && !stop) stop = e.t;
  };
  observer.stop = [&] { return stop.has_value(); };
  const DropResult r = simulate(problem, observer);
  if (!r.complete && !stop) throw ModelError("analysis", "the drop did not run to its end: " + r.failure);
  return stop;
}

}  // namespace

int run_export_inp(const ExportArgs& args) {
  const LoadedModel loaded = read_model_file(args.model, args.settings);
  const Model& model = loaded.model;
  CalculixOptions options;
  options.modes = args.modes;
  options.native_shapes = args.sections == "native";
  CalculixExport e;
  try {
    if (args.step == "dynamic") {
      check_calculix_drop(model);
      CalculixDrop drop;
      std::string why;
      if (args.t_end) {
        drop.t_end = *args.t_end;
        why = "as asked";
      } else if (model.cushions.empty()) {
        drop.t_end = model.analysis.t_end;
        why = "analysis.t_end: the model has no pads";
      } else {
        std::printf("running the drop to find when the first pad stops\n");
        std::fflush(stdout);
        const std::optional<double> stop = first_stop(model);
        drop.t_end = stop.value_or(model.analysis.t_end);
        why = stop ? "the first pad's stop in the drop run by dropgrid" : "analysis.t_end: no pad stops before it";
      }
      // Increments that divide the output interval, so that every print is an output time of
      // `dropgrid run`.
      const double interval = model.analysis.output_interval;
      const double wanted = args.increment.value_or(drop.t_end / kIncrementsPerStep);
      drop.print_every = std::max(1, static_cast<int>(std::ceil(interval / wanted * (1 - 1e-12))));
      drop.increment = args.increment ? *args.increment : interval / drop.print_every;
      if (args.increment) drop.print_every = std::max(1, static_cast<int>(std::lround(interval / *args.increment)));
      std::printf("the *DYNAMIC step ends at t = %s s (%s)\n", short_number(drop.t_end, 7).c_str(), why.c_str());
      options.drop = drop;
    }
    e = calculix_inp(model, options);
  } catch (const ModelError& err) {
    throw loaded.sources.error(err);
  }
  write_file_atomically(args.output, e.inp);
  for (const std::string& n : e.notes) std::printf("note: %s\n", printable(n).c_str());
  const std::string step = options.drop ? "the drop as a *DYNAMIC step" : "a *FREQUENCY step of " + std::to_string(args.modes) + " modes";
  std::printf("wrote %s: %s; largest shear parameter of the bricks' beams %.3g\n", printable(args.output).c_str(), step.c_str(),
              e.max_shear_parameter);
  return 0;
}

}  // namespace dropgrid::app
