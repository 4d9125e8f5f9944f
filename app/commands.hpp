// Sub-commands of the dropgrid program. Each returns the process exit status; errors are thrown
// and reported by main() as one line.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace dropgrid::app {

/// Exit statuses: 0 done; 1 any other error (an output folder or file that cannot be written,
/// a full disk, an internal error); 2 bad input (a model file, a run folder, an option value),
/// reported on one line; 3 the solver: a run that did not complete (a solver failure,
/// max_steps, a state no longer finite, an energy balance error above 1e-2), its results
/// written up to there, or a solver that failed before a run; 130 a run stopped by SIGINT or
/// SIGTERM, its results written up to there. A bad command line (an unknown command or
/// option, a value out of range) is bad input too: 2, with one "dropgrid: error:" line.
inline constexpr int kExitError = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitSolver = 3;
inline constexpr int kExitInterrupted = 130;

struct ModesArgs {
  std::string model;
  int count = 12;
  std::string out = ".";
  std::string method = "auto";
  std::string ordering = "amd";
  double shift_hz = 0;  // 0 = default shift
  std::vector<std::string> settings;  // --set KEY=VALUE
};

int run_modes(const ModesArgs& args);

}  // namespace dropgrid::app

namespace dropgrid::app {

struct RunArgs {
  std::string model;
  std::string out;
  std::string ordering = "amd";
  bool quiet = false;
  bool vtk = false;    // ParaView series in out/vtk
  long vtk_every = 1;  // every n-th history row goes into the series
  std::vector<std::string> settings;  // --set KEY=VALUE
  std::string filter = "CFC180";       // the class of summary.json's filtered peaks; "none": none
};

int run_drop(const RunArgs& args);

struct DesignArgs {
  std::string model;
  std::string out;
  double g = 0;                         // the deceleration the main masses may not exceed
  std::string material;                 // a cushion material of the model; empty: its only one
  std::string stacks;                   // auto, given or a file of node ids; empty: given where the model has pads, else auto
  std::optional<double> height;         // the drop height (replaces the model's drop)
  std::optional<double> max_thickness;  // the height there is for a stack
  double band = 0.05;
  std::string rule = "tributary";       // tributary or stiffness
  bool quiet = false;
  std::vector<std::string> settings;    // --set KEY=VALUE
};

struct ImportArgs {
  std::string input;   // the other program's file
  std::string output;  // the model file to write
  int structure = 1, run = 1;  // deck1970: which structure of the deck, and which of its runs
};

/// An input deck of the 1970 program as a model file.
int run_import_deck1970(const ImportArgs& args);

struct ExportArgs {
  std::string model;
  std::string output;
  int modes = 10;  // of the *FREQUENCY step
  std::string step = "frequency";  // or dynamic: the drop too
  std::string sections = "equivalent";  // every section as the rectangle of its EI and GJ; or native: shapes as ccx's own
  std::optional<double> t_end, increment;  // of the *DYNAMIC step
  std::vector<std::string> settings;  // --set KEY=VALUE
};

/// A model as a CalculiX input file with a *FREQUENCY step, and with --step dynamic the drop as
/// a *DYNAMIC step up to the first pad's stop (found by running the drop).
int run_export_inp(const ExportArgs& args);

/// 0 when the design meets its target, 3 when it does not (its files written all the same).
int run_design(const DesignArgs& args);

struct SweepArgs {
  std::string file;  // the sweep file
  std::string out;
  int jobs = 1;      // cases at once, each on one thread
  bool keep = false;  // every case's run folder in out/runs/case_N
  long first = 0;     // > 0: only the first N cases (a trial of the sweep; a later run does the rest)
};

/// The cases of a sweep; 3 when a case failed (recorded, the others run), 130 interrupted.
int run_sweep(const SweepArgs& args);

}  // namespace dropgrid::app

namespace dropgrid::app {

struct PlotArgs {
  std::vector<std::string> runs;  // run folders
  std::vector<int> nodes;
  std::string quantity = "a";
  std::string out;  // default: FIRST_RUN/plot_<quantity>.png
  std::string size = "1000x560";  // pixels, WIDTHxHEIGHT
  std::string y_range;            // MIN:MAX, empty: from the data
  std::string filter;             // CFC60, CFC180, CFC600, CFC1000; empty: none
};

int run_plot(const PlotArgs& args);

struct ReportArgs {
  std::string run;
  std::string out;  // default: RUN/report.html
  double limit_g = 0;  // 0: no limit
  std::string filter;  // the acceleration chart through this CFC; empty: none
};

int run_report(const ReportArgs& args);

struct ShowArgs {
  std::string model;
  std::string out;  // the plan view, .png or .svg; empty: the text only
  std::string size;  // WIDTHxHEIGHT; empty: 1000 wide, as high as the plan needs
  std::vector<std::string> settings;  // --set KEY=VALUE
};

int run_show(const ShowArgs& args);

}  // namespace dropgrid::app

#include "core/generators/grid_generator.hpp"
#include "core/generators/ladder_generator.hpp"
#include "core/generators/platform_generator.hpp"

namespace dropgrid::app {

struct GenerateArgs {
  GridSpec grid;
  LadderSpec ladder;
  PlatformSpec platform;
  std::string out;
  std::string name;
  double t_end = 0;                // 0: 1.5 x the rigid-body stop time on the pads, in whole ms
  double output_interval = 1e-4;  // 10 kHz rows: the ringing of the examples is below 1 kHz
  std::string integrator = "auto";
  std::string law = "report";
  bool all_outputs = false;  // grid: every node's history (default: corners and centre)
};

int run_generate_grid(const GenerateArgs& args);
int run_generate_ladder(const GenerateArgs& args);
int run_generate_platform(const GenerateArgs& args);

}  // namespace dropgrid::app
