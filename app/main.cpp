// dropgrid: command-line program. `dropgrid --help` lists the sub-commands.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "core/error.hpp"
#include "core/huge_pages.hpp"
#include "io/input_error.hpp"

int main(int argc, char** argv) {
  using namespace dropgrid;
  enable_huge_pages(argc, argv);
  CLI::App cli{"dropgrid: airdrop impact of lumped-mass grid structures on crushable cushions"};
  cli.set_version_flag("--version", "dropgrid 0.1.0");
  cli.require_subcommand(1);

  app::ModesArgs modes;
  CLI::App* modes_cmd = cli.add_subcommand("modes", "natural frequencies and mode shapes of the free structure");
  modes_cmd->add_option("model", modes.model, "model file (YAML or JSON)")->required();
  modes_cmd->add_option("-n,--count", modes.count, "number of lowest modes (default 12)")->check(CLI::PositiveNumber);
  modes_cmd->add_option("--out", modes.out, "folder for modes.json (default: current folder)");
  modes_cmd->add_option("--method", modes.method, "eigen-solver: auto, dense or lanczos")
      ->check(CLI::IsMember({"auto", "dense", "lanczos"}));
  modes_cmd->add_option("--ordering", modes.ordering, "fill-reducing ordering of CHOLMOD: amd (default), metis, nesdis or auto")
      ->check(CLI::IsMember({"auto", "amd", "metis", "nesdis"}));
  modes_cmd->add_option("--shift-hz", modes.shift_hz, "Lanczos shift as a frequency in Hz (sigma = -(2 pi f)^2)")
      ->check(CLI::PositiveNumber);

  app::RunArgs run;
  CLI::App* run_cmd = cli.add_subcommand("run", "simulate the drop: history.csv, events.csv and summary.json in --out");
  run_cmd->add_option("model", run.model, "model file (YAML or JSON)")->required();
  run_cmd->add_option("--out", run.out, "folder for the result files")->required();
  run_cmd->add_option("--ordering", run.ordering, "fill-reducing ordering of CHOLMOD: amd (default), metis, nesdis or auto")
      ->check(CLI::IsMember({"auto", "amd", "metis", "nesdis"}));
  run_cmd->add_flag("-q,--quiet", run.quiet, "print nothing but errors");
  run_cmd->add_flag("--vtk", run.vtk, "also write a ParaView time series (binary VTK XML) to OUT/vtk/drop.pvd");
  run_cmd->add_option("--vtk-every", run.vtk_every, "put every N-th history row into the ParaView series (default 1)")
      ->check(CLI::PositiveNumber);

  app::PlotArgs plot;
  CLI::App* plot_cmd = cli.add_subcommand("plot", "plot histories of one run, or overlay several runs (gnuplot; PNG or SVG)");
  plot_cmd->add_option("runs", plot.runs, "run folders (the --out of dropgrid run); several are overlaid")->required();
  plot_cmd->add_option("--nodes", plot.nodes, "node ids (pads' nodes for force and crush), comma-separated; "
                                              "default: the first 10 of the history")
      ->delimiter(',');
  plot_cmd->add_option("--quantity", plot.quantity, "w (displacement), v (velocity), a (acceleration in g, default), "
                                                    "force or crush (pads)");
  plot_cmd->add_option("-o,--output", plot.out, "picture file, .png or .svg (default: RUN/plot_QUANTITY.png)");
  plot_cmd->add_option("--size", plot.size, "picture size in pixels, WIDTHxHEIGHT (default 1000x560)");

  app::ReportArgs report;
  CLI::App* report_cmd = cli.add_subcommand("report", "one self-contained HTML page of a run: tables, plots, energy, warnings");
  report_cmd->add_option("run", report.run, "run folder (the --out of dropgrid run)")->required();
  report_cmd->add_option("-o,--output", report.out, "HTML file (default: RUN/report.html)");
  report_cmd->add_option("--limit-g", report.limit_g, "warn where a node's peak acceleration exceeds this many g")
      ->check(CLI::PositiveNumber);

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }

  try {
    if (*modes_cmd) return app::run_modes(modes);
    if (*run_cmd) return app::run_drop(run);
    if (*plot_cmd) return app::run_plot(plot);
    if (*report_cmd) return app::run_report(report);
  } catch (const InputError& e) {
    std::fprintf(stderr, "dropgrid: error: %s\n", e.what());
    return 1;
  } catch (const SolverError& e) {
    std::fprintf(stderr, "dropgrid: solver error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dropgrid: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
