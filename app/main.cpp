// dropgrid: command-line program. `dropgrid --help` lists the sub-commands.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "app/process_start.hpp"
#include "core/error.hpp"
#include "io/input_error.hpp"
#include "io/output_error.hpp"
#include "io/printable.hpp"
#include "io/run_metadata.hpp"

int main(int argc, char** argv) {
  using namespace dropgrid;
  prepare_process(argc, argv, true);
  CLI::App cli{"dropgrid: airdrop impact of lumped-mass grid structures on crushable cushions"};
  cli.set_version_flag("--version", std::string("dropgrid ") + dropgrid_version());
  cli.require_subcommand(1);

  const char* const kSetHelp =
      "change one value of the model before it is read, KEY=VALUE: a key path (drop.velocity, cushions[3].gap, "
      "materials.steel.E, nodes.3) and a YAML value (0.05, [0, 12]); repeat for more; recorded in summary.json";
  app::ModesArgs modes;
  CLI::App* modes_cmd = cli.add_subcommand("modes", "natural frequencies and mode shapes of the free structure");
  modes_cmd->add_option("model", modes.model, "model file (YAML or JSON)")->required();
  modes_cmd->add_option("-n,--count", modes.count, "number of lowest modes (default 12)")->check(app::kPositive);
  modes_cmd->add_option("--out", modes.out, "folder for modes.json (default: current folder)");
  modes_cmd->add_option("--method", modes.method, "eigen-solver: auto, dense or lanczos")
      ->check(CLI::IsMember({"auto", "dense", "lanczos"}));
  modes_cmd->add_option("--ordering", modes.ordering, "fill-reducing ordering of CHOLMOD: amd (default), metis, nesdis or auto")
      ->check(CLI::IsMember({"auto", "amd", "metis", "nesdis"}));
  modes_cmd->add_option("--set", modes.settings, kSetHelp)->allow_extra_args(false);
  modes_cmd->add_option("--shift-hz", modes.shift_hz, "Lanczos shift as a frequency in Hz (sigma = -(2 pi f)^2)")
      ->check(app::kPositive);

  app::RunArgs run;
  CLI::App* run_cmd = cli.add_subcommand("run", "simulate the drop: history.csv, events.csv and summary.json in --out");
  run_cmd->add_option("model", run.model, "model file (YAML or JSON)")->required();
  run_cmd->add_option("--out", run.out, "folder for the result files")->required();
  run_cmd->add_option("--ordering", run.ordering, "fill-reducing ordering of CHOLMOD: amd (default), metis, nesdis or auto")
      ->check(CLI::IsMember({"auto", "amd", "metis", "nesdis"}));
  run_cmd->add_option("--set", run.settings, kSetHelp)->allow_extra_args(false);
  run_cmd->add_option("--filter", run.filter, "the SAE J211 class of the filtered peaks in summary.json: CFC60, CFC180 "
                                              "(default), CFC600, CFC1000 or none")
      ->check(CLI::IsMember({"CFC60", "CFC180", "CFC600", "CFC1000", "none"}));
  run_cmd->add_flag("-q,--quiet", run.quiet, "print nothing but errors");
  run_cmd->add_flag("--vtk", run.vtk, "also write a ParaView time series (binary VTK XML) to OUT/vtk/drop.pvd");
  run_cmd->add_option("--vtk-every", run.vtk_every, "put every N-th history row into the ParaView series (default 1)")
      ->check(app::kPositive);

  app::DesignArgs design;
  CLI::App* design_cmd = cli.add_subcommand("design", "size honeycomb stacks for a deceleration and prove them by simulation: "
                                                      "model.yaml, design.csv and report.html in --out");
  design_cmd->add_option("model", design.model, "model file (YAML or JSON) with masses and members; pads optional")->required();
  design_cmd->add_option("--g", design.g, "the peak deceleration the main masses may not exceed, in g")->required()->check(app::kPositive);
  design_cmd->add_option("--out", design.out, "folder for the design's files")->required();
  design_cmd->add_option("--material", design.material, "the honeycomb: a cushion material of the model (default: its only one)");
  design_cmd->add_option("--stacks", design.stacks, "where the stacks go: auto (under every node with at least 10 % of the heaviest "
                                                    "node's weight), given (the model's pads) or a file of node ids (default: given "
                                                    "where the model has pads, else auto)");
  design_cmd->add_option("--height", design.height, "drop height (replaces the model's drop)")->check(app::kNonNegative);
  design_cmd->add_option("--max-thickness", design.max_thickness, "the height there is for a stack (default: no limit)")->check(app::kPositive);
  design_cmd->add_option("--band", design.band, "accepted: the largest peak between (1 - band) G and G (default 0.05)")
      ->check(CLI::Range(0.001, 0.5));
  design_cmd->add_option("--rule", design.rule, "how the weight goes to the stacks: tributary (the report's free bodies, default) "
                                                "or stiffness (least bending)")
      ->check(CLI::IsMember({"tributary", "stiffness"}));
  design_cmd->add_option("--set", design.settings, kSetHelp)->allow_extra_args(false);
  design_cmd->add_flag("-q,--quiet", design.quiet, "print nothing but errors");

  app::ImportArgs import_args;
  CLI::App* import_cmd = cli.add_subcommand("import", "write a model file from another program's input");
  import_cmd->require_subcommand(1);
  CLI::App* deck_cmd = import_cmd->add_subcommand("deck1970", "an input deck of the report's 1970 program (docs/deck1970.md)");
  deck_cmd->add_option("deck", import_args.input, "the deck: one card per line, the program's fixed columns")->required();
  deck_cmd->add_option("-o,--out", import_args.output, "the model file to write")->required();
  deck_cmd->add_option("--structure", import_args.structure, "which structure of the deck (default 1)")->check(app::kPositive);
  deck_cmd->add_option("--run", import_args.run, "which run card of that structure (default 1)")->check(app::kPositive);

  app::ExportArgs export_args;
  CLI::App* export_cmd = cli.add_subcommand("export", "write another program's input from a model file");
  export_cmd->require_subcommand(1);
  CLI::App* inp_cmd = export_cmd->add_subcommand("inp", "a CalculiX/Abaqus input file with a *FREQUENCY step, or the drop as a *DYNAMIC step (docs/calculix.md)");
  inp_cmd->add_option("model", export_args.model, "model file (YAML or JSON)")->required();
  inp_cmd->add_option("-o,--out", export_args.output, "the .inp file to write")->required();
  inp_cmd->add_option("--modes", export_args.modes, "modes of the *FREQUENCY step (default 10)")->check(CLI::Range(1, 10000));
  inp_cmd->add_option("--sections", export_args.sections, "equivalent (default: every section as the rectangle of its EI and GJ) "
                                                          "or native (rectangle, tube and pipe shapes as CalculiX's RECT, BOX and PIPE "
                                                          "of their material; docs/calculix.md says what that changes)")
      ->check(CLI::IsMember({"equivalent", "native"}));
  inp_cmd->add_option("--step", export_args.step, "frequency (default: the modes) or dynamic (the drop as a *DYNAMIC step of the "
                                                  "pads' constant crush forces, up to the first pad's stop)")
      ->check(CLI::IsMember({"frequency", "dynamic"}));
  inp_cmd->add_option("--t-end", export_args.t_end, "end of the *DYNAMIC step (default: when the first pad stops, or analysis.t_end)")
      ->check(app::kPositive);
  inp_cmd->add_option("--increment", export_args.increment, "the *DYNAMIC step's fixed increment (default: about 1/1000 of the step, "
                                                            "whole fractions of analysis.output_interval)")
      ->check(app::kPositive);
  inp_cmd->add_option("--set", export_args.settings, kSetHelp)->allow_extra_args(false);

  app::PlotArgs plot;
  CLI::App* plot_cmd = cli.add_subcommand("plot", "plot histories of one run, or overlay several runs (gnuplot; PNG or SVG)");
  plot_cmd->add_option("runs", plot.runs, "run folders (the --out of dropgrid run); several are overlaid")->required();
  plot_cmd->add_option("--nodes", plot.nodes, "node ids (pads' nodes for force and crush), comma-separated; "
                                              "default: the 10 worst of the first run (largest |a|, |w|, crush or work)")
      ->delimiter(',');
  plot_cmd->add_option("--quantity", plot.quantity, "w (displacement), v (velocity), a (acceleration in g, default), "
                                                    "force or crush (pads), force-crush (pads, with their laws), energy (the terms of the energy balance), "
                                                    "moment or torque (output.members)");
  plot_cmd->add_option("-o,--output", plot.out, "picture file, .png or .svg (default: RUN/plot_QUANTITY.png)");
  plot_cmd->add_option("--size", plot.size, "picture size in pixels, WIDTHxHEIGHT (default 1000x560)");
  plot_cmd->add_option("--y-range", plot.y_range, "the y axis from MIN to MAX, MIN:MAX (one side may be empty: -50:)");
  plot_cmd->add_option("--filter", plot.filter, "every line through an SAE J211 channel frequency class filter: CFC60, CFC180, "
                                                "CFC600 or CFC1000")
      ->check(CLI::IsMember({"CFC60", "CFC180", "CFC600", "CFC1000"}));

  app::ReportArgs report;
  CLI::App* report_cmd = cli.add_subcommand("report", "one self-contained HTML page of a run: tables, plots, energy, warnings");
  report_cmd->add_option("run", report.run, "run folder (the --out of dropgrid run)")->required();
  report_cmd->add_option("-o,--output", report.out, "HTML file (default: RUN/report.html)");
  report_cmd->add_option("--filter", report.filter, "the acceleration chart through an SAE J211 filter: CFC60, CFC180, CFC600 or CFC1000")
      ->check(CLI::IsMember({"CFC60", "CFC180", "CFC600", "CFC1000"}));
  report_cmd->add_option("--limit-g", report.limit_g, "warn where a node's peak acceleration exceeds this many g")
      ->check(app::kPositive);

  app::ShowArgs show;
  CLI::App* show_cmd = cli.add_subcommand("show", "the model before a run: weights, centre of gravity, pads and the stroke a drop "
                                                  "needs; with -o its plan view");
  show_cmd->add_option("model", show.model, "model file (YAML or JSON)")->required();
  show_cmd->add_option("-o,--output", show.out, "the plan view, .png or .svg");
  show_cmd->add_option("--size", show.size, "picture size in pixels, WIDTHxHEIGHT (default: 1000 wide, as high as the plan needs)");
  show_cmd->add_option("--set", show.settings, kSetHelp)->allow_extra_args(false);

  app::GenerateArgs gen;
  app::SweepArgs sweep;
  CLI::App* sweep_cmd = cli.add_subcommand("sweep", "run a model many times over varied and random parameters: cases.csv and "
                                                     "sweep.json in --out");
  sweep_cmd->add_option("sweep", sweep.file, "sweep file (YAML)")->required();
  sweep_cmd->add_option("--out", sweep.out, "folder for the results (a rerun into it runs only the missing cases)")->required();
  sweep_cmd->add_option("--jobs", sweep.jobs, "cases at once, each on one thread (default 1)")->check(CLI::Range(1, 64));
  sweep_cmd->add_flag("--keep", sweep.keep, "keep every case's run folder in OUT/runs/case_N");
  sweep_cmd->add_option("--first", sweep.first, "run only the first N cases (a trial; a later run into OUT does the rest)")
      ->check(CLI::PositiveNumber);

  CLI::App* generate_cmd = cli.add_subcommand("generate", "write a model file: the benchmark grid or a truck ladder frame");
  generate_cmd->require_subcommand(1);
  auto common = [&](CLI::App* c) {
    c->add_option("-o,--output", gen.out, "model file to write (YAML)")->required();
    c->add_option("--name", gen.name, "model name");
    c->add_option("--t-end", gen.t_end, "simulated time in s (default: 1.5 x the stop time of the model as a rigid body on its pads' "
                                            "crush forces, in whole ms; 0.02 where they would not stop it)")->check(app::kPositive);
    c->add_option("--output-interval", gen.output_interval, "history interval in s (default 1e-4)")->check(app::kPositive);
    c->add_option("--integrator", gen.integrator, "auto (default: chosen per model), bdf, adams, erk, rk4 or exact");
    c->add_option("--law", gen.law, "cushion law: report (default) or elastic_plastic");
  };
  CLI::App* grid_cmd = generate_cmd->add_subcommand(
      "grid", "NX x NY nodes SPACING apart, members between neighbours, a weight at every node, report pads at every k-th node");
  common(grid_cmd);
  grid_cmd->add_option("--nx", gen.grid.nx, "nodes in x")->required()->check(app::kPositive);
  grid_cmd->add_option("--ny", gen.grid.ny, "nodes in y")->required()->check(app::kPositive);
  grid_cmd->add_option("--spacing", gen.grid.spacing, "node spacing in in (default 12)")->check(app::kPositive);
  grid_cmd->add_option("--E", gen.grid.E, "Young's modulus in psi (default 29e6)")->check(app::kPositive);
  grid_cmd->add_option("--G", gen.grid.G, "shear modulus in psi (default 11.2e6)")->check(app::kPositive);
  grid_cmd->add_option("--I", gen.grid.I, "members' second moment of area in in^4 (default 0.3393)")->check(app::kPositive);
  grid_cmd->add_option("--J", gen.grid.J, "members' torsion constant in in^4 (default 0.6786; 0: none)")->check(app::kNonNegative);
  grid_cmd->add_option("--node-weight", gen.grid.node_weight, "weight lumped at every node in lbf (default 10)")->check(app::kPositive);
  grid_cmd->add_option("--pad-every", gen.grid.pad_every, "a pad at every k-th node in x and y (default 4; 0: none)")->check(app::kNonNegative);
  grid_cmd->add_option("--pad-g", gen.grid.pad_g, "pad force / tributary weight (default 12)")->check(app::kPositive);
  grid_cmd->add_option("--drop-height", gen.grid.drop_height, "free-fall height in in (default 18)")->check(app::kNonNegative);
  grid_cmd->add_flag("--all-outputs", gen.all_outputs, "histories of every node (default: the corners and the centre)");

  CLI::App* ladder_cmd = generate_cmd->add_subcommand(
      "ladder", "a truck ladder frame: two rails, cross members, engine, cab and cargo weights, axles with wheels on "
                "springs, pads under the rails sized by the report's rule F = W (G + 1)");
  common(ladder_cmd);
  // The vehicle of `generate ladder` and `generate platform`.
  auto vehicle_options = [](CLI::App* c, LadderSpec& L) {
    c->add_option("--length", L.length, "rail length in in (default 170)")->check(app::kPositive);
    c->add_option("--width", L.width, "distance between the rails in in (default 34)")->check(app::kPositive);
    c->add_option("--node-spacing", L.node_spacing, "rail node spacing in in (default 10)")->check(app::kPositive);
    c->add_option("--rail-I", L.rail_I, "rail I in in^4 (default 11)")->check(app::kPositive);
    c->add_option("--rail-J", L.rail_J, "rail J in in^4 (default 0.08)")->check(app::kNonNegative);
    c->add_option("--cross-I", L.cross_I, "cross member I in in^4 (default 2)")->check(app::kPositive);
    c->add_option("--cross-J", L.cross_J, "cross member J in in^4 (default 0.05)")->check(app::kNonNegative);
    c->add_option("--rail-weight", L.rail_weight_per_in, "weight of each rail per in, lbf/in (default 0.75)")->check(app::kNonNegative);
    c->add_option("--cross-stations", L.cross_stations, "x of the cross members, comma-separated (default: ends, axles, mid)")
        ->delimiter(',');
    c->add_option("--engine", L.engine_weight, "engine and transmission weight in lbf (default 1100)")->check(app::kNonNegative);
    c->add_option("--engine-from", L.engine_from, "engine span start x in in (default 10)");
    c->add_option("--engine-to", L.engine_to, "engine span end x in in (default 50)");
    c->add_option("--cab", L.cab_weight, "cab weight in lbf (default 800)")->check(app::kNonNegative);
    c->add_option("--cab-from", L.cab_from, "cab span start x in in (default 50)");
    c->add_option("--cab-to", L.cab_to, "cab span end x in in (default 90)");
    c->add_option("--cargo", L.cargo_weight, "body and payload weight in lbf (default 2100)")->check(app::kNonNegative);
    c->add_option("--cargo-from", L.cargo_from, "cargo span start x in in (default 95)");
    c->add_option("--cargo-to", L.cargo_to, "cargo span end x in in (default 170)");
    c->add_option("--front-axle", L.front_axle, "front axle x in in (default 24)");
    c->add_option("--rear-axle", L.rear_axle, "rear axle x in in (default 136)");
    c->add_option("--front-axle-weight", L.front_axle_weight, "front axle with wheels, lbf (default 450)")->check(app::kPositive);
    c->add_option("--rear-axle-weight", L.rear_axle_weight, "rear axle with wheels, lbf (default 550)")->check(app::kPositive);
    c->add_option("--wheel-spring", L.wheel_spring, "spring rate per wheel (suspension and tyre), lbf/in (default 400)")
        ->check(app::kPositive);
    auto channel = [&](const char* name, LadderSpec::Channel& ch, const char* what) {
      c->add_option_function<std::vector<double>>(
           name,
           [&ch](const std::vector<double>& v) {
             if (v.size() != 4) throw CLI::ValidationError("expected DEPTH,WIDTH,WEB,FLANGE (four values)");
             ch = {v[0], v[1], v[2], v[3]};
           },
           std::string(what) + " as a channel DEPTH,WIDTH,WEB,FLANGE in in (its A, I, J, S, St replace the I and J options)")
          ->delimiter(',')
          ->check(app::kPositive);
    };
    channel("--rail-channel", L.rail_channel, "the rails");
    channel("--cross-channel", L.cross_channel, "the cross members");
    c->add_option("--density", L.density, "the members' density (ips: lbf s^2/in^4; steel 7.34e-4): they weigh density x A x L "
                                          "(needs both channels; replaces --rail-weight)")->check(app::kPositive);
    c->add_option("--yield", L.yield, "yield stress of the frame steel in psi: margins of safety")->check(app::kPositive);
    c->add_option("--cross-joint-bending", L.cross_joint_bending,
                  "riveted cross-member ends: rotational spring for bending, lbf in/rad (default rigid)")->check(app::kPositive);
    c->add_option("--cross-joint-torsion", L.cross_joint_torsion,
                  "riveted cross-member ends: rotational spring for torsion, lbf in/rad (default rigid)")->check(app::kPositive);
  };
  vehicle_options(ladder_cmd, gen.ladder);
  {
    LadderSpec& L = gen.ladder;
    ladder_cmd->add_option("--pad-every", L.pad_every, "a pad under every k-th rail node, ends included (default 1)")->check(app::kPositive);
    ladder_cmd->add_option("--design-g", L.design_g, "design deceleration G of the report's rule (default 12)")->check(app::kPositive);
    ladder_cmd->add_flag("--wheel-pads,!--no-wheel-pads", L.wheel_pads, "pads under the wheels too (default; --no-wheel-pads: "
                                                                       "the wheels' weight goes to the rail pad at the axle)");
    ladder_cmd->add_option("--honeycomb-stress", L.honeycomb_stress, "honeycomb stacks of this plateau stress in psi (default: constant-force pads)")
        ->check(app::kPositive);
    ladder_cmd->add_option("--honeycomb-modulus", L.honeycomb_modulus, "honeycomb modulus in psi (default 1500)")->check(app::kPositive);
    ladder_cmd->add_option("--pad-thickness", L.pad_thickness, "honeycomb thickness in in (default 3)")->check(app::kPositive);
    ladder_cmd->add_option("--drop-height", L.drop_height, "free-fall height in in (default 18)")->check(app::kNonNegative);
  }

  CLI::App* platform_cmd = generate_cmd->add_subcommand(
      "platform", "a ladder-frame vehicle on an airdrop platform (a grid of its own), joined by tie-down springs and its tyres; "
                  "pads under the platform sized by the report's rule F = W (G + 1)");
  common(platform_cmd);
  vehicle_options(platform_cmd, gen.platform.vehicle);
  PlatformSpec& P = gen.platform;
  platform_cmd->add_option("--platform-length", P.length, "platform length in in (default 216)")->check(app::kPositive);
  platform_cmd->add_option("--platform-width", P.width, "platform width in in (default 108)")->check(app::kPositive);
  platform_cmd->add_option("--platform-spacing", P.spacing, "platform node spacing in in (default 12)")->check(app::kPositive);
  platform_cmd->add_option("--platform-E", P.E, "platform Young's modulus in psi (default 10e6, aluminium)")->check(app::kPositive);
  platform_cmd->add_option("--platform-G", P.G, "platform shear modulus in psi (default 3.8e6)")->check(app::kPositive);
  platform_cmd->add_option("--platform-I", P.I, "platform members' I in in^4 (default 4)")->check(app::kPositive);
  platform_cmd->add_option("--platform-J", P.J, "platform members' J in in^4 (default 2)")->check(app::kNonNegative);
  platform_cmd->add_option("--platform-node-weight", P.node_weight, "platform weight at every node in lbf (default 15)")->check(app::kPositive);
  platform_cmd->add_option("--tie-down-k", P.tie_down_k, "stiffness of each tie-down in lbf/in (default 20000)")->check(app::kPositive);
  platform_cmd->add_option("--tie-down-stations", P.tie_down_stations, "x on the rails of the tie-downs, comma-separated "
                                                                        "(default: the rail ends and both axles)")
      ->delimiter(',');
  platform_cmd->add_option("--tyre-k", P.tyre_k, "stiffness of each tyre on the platform in lbf/in (default 1500)")->check(app::kPositive);
  platform_cmd->add_option("--pad-every", P.pad_every, "a pad under every k-th platform node in x and y (default 3)")->check(app::kPositive);
  platform_cmd->add_option("--design-g", P.design_g, "design deceleration G of the report's rule (default 12)")->check(app::kPositive);
  platform_cmd->add_option("--drop-height", P.drop_height, "free-fall height in in (default 18)")->check(app::kNonNegative);
  platform_cmd->add_option("--honeycomb-stress", P.honeycomb_stress, "honeycomb stacks of this plateau stress in psi (default: constant-force pads)")
      ->check(app::kPositive);
  platform_cmd->add_option("--honeycomb-modulus", P.honeycomb_modulus, "honeycomb modulus in psi (default 1500)")->check(app::kPositive);
  platform_cmd->add_option("--pad-thickness", P.pad_thickness, "honeycomb thickness in in (default 3)")->check(app::kPositive);

  cli.add_subcommand("help", "describe the commands, or one command: dropgrid help [COMMAND [SUBCOMMAND]]")
      ->allow_extras();

  if (const std::string unknown = app::unknown_command(cli, argc, argv); !unknown.empty()) {
    std::fprintf(stderr, "dropgrid: error: %s\n", printable(unknown).c_str());
    return app::kExitBadInput;
  }
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "dropgrid: error: %s\n", printable(app::parse_error_line(cli, e)).c_str());
    return app::kExitBadInput;
  }
  if (CLI::App* help = cli.get_subcommand("help"); *help) return app::print_help(cli, help->remaining());

  try {
    if (*modes_cmd) return app::run_modes(modes);
    if (*run_cmd) return app::run_drop(run);
    if (*design_cmd) return app::run_design(design);
    if (*deck_cmd) return app::run_import_deck1970(import_args);
    if (*inp_cmd) return app::run_export_inp(export_args);
    if (*sweep_cmd) return app::run_sweep(sweep);
    if (*plot_cmd) return app::run_plot(plot);
    if (*report_cmd) return app::run_report(report);
    if (*show_cmd) return app::run_show(show);
    if (*grid_cmd) return app::run_generate_grid(gen);
    if (*ladder_cmd) return app::run_generate_ladder(gen);
    if (*platform_cmd) return app::run_generate_platform(gen);
  } catch (const InputError& e) {
    std::fprintf(stderr, "dropgrid: error: %s\n", printable(e.what()).c_str());
    return app::kExitBadInput;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "dropgrid: error: %s\n", printable(e.what()).c_str());
    return app::kExitError;
  } catch (const SolverError& e) {
    std::fprintf(stderr, "dropgrid: solver error: %s\n", printable(e.what()).c_str());
    return app::kExitSolver;
  } catch (const std::exception& e) {  // a UsageError or std::bad_alloc: dropgrid's fault or the machine's
    std::fprintf(stderr, "dropgrid: internal error: %s\n", printable(e.what()).c_str());
    return app::kExitError;
  }
  return 0;
}
