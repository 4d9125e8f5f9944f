// `dropgrid design`: honeycomb stacks for a model, a drop and a deceleration, proved by
// simulation (core/design/cushion_design.hpp); writes DIR/model.yaml, DIR/design.csv and
// DIR/report.html.
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/commands.hpp"
#include "core/error.hpp"
#include "core/number_text.hpp"
#include "io/atomic_file.hpp"
#include "io/design_output.hpp"
#include "io/gnuplot_chart.hpp"
#include "io/input_error.hpp"
#include "io/model_reader.hpp"
#include "io/model_writer.hpp"
#include "io/output_error.hpp"
#include "io/plan_view.hpp"
#include "io/printable.hpp"
#include "io/scratch_folder.hpp"
#include "io/text_file.hpp"

namespace dropgrid::app {
namespace {

namespace fs = std::filesystem;

// Node ids from a stacks file: separated by blanks, commas or lines; '#' starts a comment.
std::vector<int> read_stacks_file(const std::string& path, const Model& model) {
  const std::string text = read_text_file(path, "stacks file");
  std::istringstream lines(text);
  std::string line;
  std::vector<int> nodes;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (const std::size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream words(line);
    std::string word;
    while (words >> word) {
      std::size_t used = 0;
      int id = 0;
      try {
        id = std::stoi(word, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != word.size()) throw InputError(path + ":" + std::to_string(number) + ": '" + printable(word) + "' is not a node id");
      const int node = model.node_index(id);
      if (node < 0) throw InputError(path + ":" + std::to_string(number) + ": node " + std::to_string(id) + " is not in the model");
      nodes.push_back(node);
    }
  }
  if (nodes.empty()) throw InputError(path + ": no node ids (one or more per line, '#' comments)");
  return nodes;
}

int honeycomb_index(const LoadedModel& loaded, const std::string& name, const std::string& model_file) {
  const Model& m = loaded.model;
  if (!name.empty()) {
    for (std::size_t i = 0; i < m.cushion_materials.size(); ++i)
      if (m.cushion_materials[i].name == name) return static_cast<int>(i);
    throw InputError("--material: '" + printable(name) + "' is not one of " + model_file + "'s cushion_materials");
  }
  if (m.cushion_materials.size() == 1) return 0;
  if (m.cushion_materials.empty())
    throw InputError(model_file + ": the design needs a honeycomb under cushion_materials (stress, densification_strain; "
                     "layer optional), e.g. --set 'cushion_materials={paper: {stress: 27.8, densification_strain: 0.7}}'");
  throw InputError("--material: " + model_file + " has " + std::to_string(m.cushion_materials.size()) + " cushion materials; name one");
}

}  // namespace

int run_design(const DesignArgs& args) {
  std::vector<std::string> settings = args.settings;
  if (args.height) settings.push_back("drop.height=" + exact_number(*args.height));
  const LoadedModel loaded = read_model_file(args.model, settings);
  const Model& model = loaded.model;
  if (!model.analysis.given) throw loaded.sources.error("analysis", "a design runs the drop: it needs analysis with t_end and output_interval");

  DesignTarget target;
  target.g = args.g;
  target.band = args.band;
  target.max_thickness = args.max_thickness;
  target.rule = args.rule == "stiffness" ? DistributionRule::stiffness : DistributionRule::tributary;
  target.material = honeycomb_index(loaded, args.material, args.model);
  std::string stacks = args.stacks;
  if (stacks.empty()) stacks = model.cushions.empty() ? "auto" : "given";
  if (stacks == "auto") {
    target.pad_nodes = weight_carrying_nodes(model, kMainShare);
  } else if (stacks == "given") {
    if (model.cushions.empty()) throw InputError("--stacks given: " + args.model + " has no cushions to take the positions from");
    for (const Cushion& c : model.cushions) target.pad_nodes.push_back(c.node);
  } else {
    target.pad_nodes = read_stacks_file(stacks, model);
  }

  if (!args.quiet)
    std::printf("design %s: %zu stacks (%s), %s rule, at most %.4g g, band %.4g %%\n", printable(args.model).c_str(), target.pad_nodes.size(),
                stacks == "auto" || stacks == "given" ? stacks.c_str() : printable(stacks).c_str(), distribution_rule_name(target.rule), target.g,
                100 * target.band);
  int run_number = 0;
  CushionDesign design;
  try {
    design = design_cushions(model, target, [&](const DesignRun& r) {
      ++run_number;
      if (args.quiet) return;
      std::printf("  run %d: areas x %.5g, mean %.4g g, peak %.4g g (node %d), %d bottomed%s, %ld steps, %.3g s\n", run_number, r.scale, r.mean_g,
                  r.peak_g, model.nodes[static_cast<std::size_t>(r.peak_node)].id, r.bottomed,
                  r.min_margin ? (", smallest margin " + short_number(*r.min_margin)).c_str() : "", r.steps, r.wall_time_s);
      std::fflush(stdout);
    });
  } catch (const ModelError& e) {
    if (e.key().empty() || stacks != "given") throw InputError(args.model + ": design: " + e.message());
    throw loaded.sources.error(e);
  } catch (const MechanismError& e) {
    throw loaded.sources.error(e);
  }

  // The results, each written whole under its name.
  std::error_code ec;
  fs::create_directories(args.out, ec);
  if (ec) throw OutputError(args.out + ": cannot create the design's folder: " + ec.message());
  const CushionMaterial& hc = model.cushion_materials[static_cast<std::size_t>(target.material)];
  std::ostringstream comment;
  comment << "Designed by `dropgrid design " << args.model << " --g " << exact_number(target.g) << "`: " << design.pads.size()
          << " stacks of " << hc.name << ", " << distribution_rule_name(target.rule) << " rule, "
          << (design.met ? "met" : "NOT met") << " after " << design.runs.size() << " run(s) (peak "
          << short_number(design.runs.back().peak_g) << " g).";
  const fs::path out(args.out);
  write_file_atomically((out / "model.yaml").string(), model_yaml(design.model, comment.str()));
  write_file_atomically((out / "design.csv").string(), design_csv(design, design.model));
  std::optional<ReportPlot> plan;
  try {
    ScratchFolder scratch("design");
    const fs::path file = scratch.path() / "plan.svg";
    render_gnuplot([&](ChartFormat f, const std::string& to) { return plan_view_script(design.model, f, to, 960, plan_view_height(design.model, 960)); },
                   file.string());
    plan = ReportPlot{"The designed model in plan: stacks drawn to their area, masses by weight, the centre of mass.",
                      read_text_file(file.string(), "plan view")};
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dropgrid: warning: no plan view in the report: %s\n", printable(e.what()).c_str());
  }
  write_file_atomically((out / "report.html").string(), design_report_html(design, target, design.model, args.model, plan));

  if (!args.quiet) {
    std::printf("%s\n", design.met ? "design met" : "design NOT met:");
    for (const std::string& u : design.unmet) std::printf("  %s\n", printable(u).c_str());
    std::printf("wrote %s/model.yaml, design.csv, report.html\n", printable(args.out).c_str());
  }
  if (!design.met) {
    std::fprintf(stderr, "dropgrid: design not met: %s\n", printable(design.unmet.front()).c_str());
    return kExitSolver;
  }
  return 0;
}

}  // namespace dropgrid::app
