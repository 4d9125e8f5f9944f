#include "core/design/cushion_design.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/drop/drop_problem.hpp"
#include "core/error.hpp"
#include "core/number_text.hpp"
#include "core/model/rigid_drop.hpp"
#include "core/structure/structural_system.hpp"

namespace dropgrid {
namespace {

std::string id_of(const Model& model, int node) { return std::to_string(model.nodes[static_cast<std::size_t>(node)].id); }

// A stack that crushes `crush` at strain eps: its thickness, up to whole layers where given.
double stack_thickness(double crush, double eps, const std::optional<double>& layer, int& layers) {
  double t = crush / eps;
  layers = 0;
  if (layer) {
    layers = std::max(1, static_cast<int>(std::ceil(t / *layer * (1 - 1e-12))));
    t = layers * *layer;
  }
  return t;
}

struct Honeycomb {
  double stress = 0, eps = 0;
  std::optional<double> layer;
};

Honeycomb honeycomb_of(const Model& model, int material) {
  if (material < 0 || material >= static_cast<int>(model.cushion_materials.size()))
    throw ModelError("cushion_materials", "the design needs a honeycomb material of the model");
  const CushionMaterial& c = model.cushion_materials[static_cast<std::size_t>(material)];
  const std::string key = "cushion_materials." + c.name;
  if (!c.stress) throw ModelError(key, "the design needs the material's plateau crush stress (stress)");
  if (!c.densification_strain) throw ModelError(key, "the design needs the material's densification strain (densification_strain)");
  return {*c.stress, *c.densification_strain, c.layer};
}

}  // namespace

double impact_speed(const Model& model) { return std::abs(model.drop.velocity); }

double crush_needed(const Model& model, double speed, double g) { return speed * speed / (2 * model_gravity(model) * g); }

CushionDesign design_cushions(const Model& model, const DesignTarget& target, const std::function<void(const DesignRun&)>& on_run) {
  if (!(target.g > 0)) throw ModelError("", "the design deceleration must be positive");
  if (!(target.band > 0 && target.band < 1)) throw ModelError("", "the band must be between 0 and 1");
  const Honeycomb hc = honeycomb_of(model, target.material);
  const double speed = impact_speed(model);
  if (!(speed > 0)) throw ModelError("drop", "the design needs a drop: a height or a downward velocity");
  const std::string& length = model.units == UnitSystem::si ? "m" : "in";

  CushionDesign d;
  d.distribution = distribute_weight(model, target.pad_nodes, target.g, target.rule);
  d.main_nodes = weight_carrying_nodes(model, kMainShare);

  // The stack a crush needs (sized to use kStrokeSizing of its stroke), and whether there is
  // room for it; `hint`: say the least deceleration that fits (the crush is the rigid body's).
  auto stack_for = [&](double crush, int& layers) { return stack_thickness(crush / kStrokeSizing, hc.eps, hc.layer, layers); };
  auto check_room = [&](double thickness, const std::string& what, bool hint) {
    if (!target.max_thickness || thickness <= *target.max_thickness * (1 + 1e-12)) return;
    std::string message = what + " needs " + short_number(thickness, 4) + " " + length + " of honeycomb; the stacks may be " +
                          short_number(*target.max_thickness, 4) + " " + length + " high";
    if (hint) {
      const double usable = hc.layer ? std::floor(*target.max_thickness / *hc.layer + 1e-12) * *hc.layer : *target.max_thickness;
      const double g_min = speed * speed / (2 * model_gravity(model) * hc.eps * kStrokeSizing * usable);
      message += usable > 0 ? ": the deceleration must be at least " + short_number(std::ceil(g_min * 100) / 100, 4) + " g from this drop"
                            : ": not even one layer fits";
    }
    throw ModelError("", message);
  };
  int layers = 0;  // the thickness before the runs is only checked: each run sizes its own
  const double first_crush = crush_needed(model, speed, target.g);
  const double first_thickness = stack_for(first_crush, layers);
  check_room(first_thickness, "stopping from " + short_number(speed, 4) + " " + length + "/s at " + short_number(target.g, 4) + " g (crush " +
                                  short_number(first_crush, 4) + " " + length + ", strain " + short_number(hc.eps, 4) + ", " +
                                  short_number(100 * (1 - kStrokeSizing), 4) + " % of the stroke to spare)", true);

  const std::size_t np = target.pad_nodes.size();
  d.pads.resize(np);
  double total_force = 0;
  for (std::size_t j = 0; j < np; ++j) {
    DesignedPad& p = d.pads[j];
    p.node = target.pad_nodes[j];
    p.tributary_weight = d.distribution.tributary_weight[j];
    total_force += d.distribution.force[j];
  }

  // The model with the stacks: gaps and laws of pads it had on those nodes stay.
  Model m = model;
  m.cushions.clear();
  for (std::size_t j = 0; j < np; ++j) {
    Cushion c;
    c.node = d.pads[j].node;
    for (const Cushion& g : model.cushions)
      if (g.node == c.node) c.gap = g.gap, c.law = g.law;
    c.material = target.material;
    m.cushions.push_back(c);
  }
  const RigidDrop rigid = rigid_drop(m);
  // The areas' scale that gives the rigid body a mean deceleration of `mean_g`.
  auto scale_for = [&](double mean_g) { return (mean_g * rigid.weight + rigid.weight) / total_force; };
  const double min_scale = scale_for(0.05 * target.g);
  const double aim = target.g * (1 - 0.5 * target.band);

  double scale = 1;
  std::optional<std::pair<double, double>> last, above, below;  // (scale, peak) of the last run, of the bracket's ends
  bool same_side = false;
  std::vector<double> crush_ratio(np, 1.0);      // per stack: its crush in the last run over the rigid body's
  for (int run = 0; run < target.max_runs; ++run) {
    DesignRun r;
    r.scale = scale;
    r.mean_g = (scale * total_force - rigid.weight) / rigid.weight;
    // Each stack as thick as the rigid body's crush at this mean deceleration needs, times what
    // that stack crushed beyond it in the last run (kThickenStep more where it bottomed).
    const double rigid_crush = crush_needed(model, speed, r.mean_g);
    for (std::size_t j = 0; j < np; ++j) {
      DesignedPad& p = d.pads[j];
      const double crush = rigid_crush * std::max(1.0, crush_ratio[j]);
      p.thickness = stack_for(crush, p.layers);
      check_room(p.thickness, crush_ratio[j] > 1 ? "the stack on node " + id_of(model, p.node) + " (it crushes " + short_number(crush_ratio[j], 4) +
                                                       " times the rigid body's " + short_number(rigid_crush, 4) + " " + length + ")"
                                                 : "stopping at the mean " + short_number(r.mean_g, 4) + " g that keeps the peaks below " +
                                                       short_number(target.g, 4) + " g",
                 crush_ratio[j] <= 1);
      p.force = scale * d.distribution.force[j];
      p.area = p.force / hc.stress;
      p.stroke = p.thickness * hc.eps;
      m.cushions[j].area = p.area;
      m.cushions[j].thickness = p.thickness;
    }
    Model run_model = m;
    run_model.output_nodes = d.main_nodes;
    run_model.analysis.t_end = std::max(model.analysis.t_end, suggested_t_end(run_model, model.analysis.t_end));
    m.analysis.t_end = run_model.analysis.t_end;

    const auto start = std::chrono::steady_clock::now();
    StructuralSystem system(run_model);
    DropProblem problem(system);
    d.verification = simulate(problem, DropObserver{});
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.steps = d.verification.stats.steps;
    if (!d.verification.complete) {
      d.runs.push_back(r);
      d.unmet.push_back("the verification run did not complete: " + d.verification.failure);
      break;
    }
    r.peak_g = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < d.verification.nodes.size(); ++i)
      if (d.verification.nodes[i].peak_accel_g > r.peak_g) r.peak_g = d.verification.nodes[i].peak_accel_g, r.peak_node = d.main_nodes[i];
    const MemberPeaks* weakest = nullptr;
    for (const MemberPeaks& mp : d.verification.members)
      if (mp.margin && (!weakest || *mp.margin < *weakest->margin)) weakest = &mp;
    if (weakest) r.min_margin = weakest->margin;

    // Stacks that bottomed or came near it: thicker in the next run.
    bool thickened = false;
    for (std::size_t j = 0; j < np; ++j) {
      DesignedPad& p = d.pads[j];
      const PadSummary& s = d.verification.pads[j];
      p.stroke_used = s.max_crush;
      p.bottomed = s.bottomed;
      r.bottomed += s.bottomed ? 1 : 0;
      crush_ratio[j] = s.max_crush / rigid_crush * (s.bottomed ? kThickenStep : 1.0);
      thickened = thickened || s.bottomed || s.max_crush > kStrokeLimit * p.stroke * (1 + 1e-9);
    }
    d.runs.push_back(r);
    if (on_run) on_run(r);

    const bool in_band = r.peak_g <= target.g * (1 + 1e-9) && r.peak_g >= (1 - target.band) * target.g;
    if (in_band && !thickened) {
      if (r.min_margin && *r.min_margin < 0)
        d.unmet.push_back("member " + std::to_string(weakest->a_id) + "-" + std::to_string(weakest->b_id) + " yields (margin " +
                          short_number(*r.min_margin, 4) + ") at a peak of " + short_number(r.peak_g, 4) + " g: about " +
                          short_number(std::floor(((r.peak_g + 1) * (1 + *r.min_margin) - 1) * 10) / 10, 4) +
                          " g or less keeps it elastic, else the frame needs a stronger section");
      else
        d.met = true;
      break;
    }
    if (!in_band) {
      // The peaks rise with the areas: bracket the aim, and step by the secant of the last two
      // runs, by regula falsi on the bracket where the secant leaves it, by halves where that
      // keeps one end twice.
      (r.peak_g > aim ? above : below) = {scale, r.peak_g};
      double next = scale_for(r.mean_g * aim / r.peak_g);  // the first step: peaks in proportion to the mean deceleration
      if (last) {
        const auto [s0, p0] = *last;
        if (r.peak_g != p0) next = scale + (aim - r.peak_g) * (scale - s0) / (r.peak_g - p0);
      }
      if (above && below) {
        const auto [sa, pa] = *above;
        const auto [sb, pb] = *below;
        if (!(next > std::min(sa, sb) && next < std::max(sa, sb)) || !std::isfinite(next)) next = sb + (aim - pb) * (sa - sb) / (pa - pb);
        if ((r.peak_g > aim) == same_side) next = 0.5 * (sa + sb);
        same_side = r.peak_g > aim;
      }
      last = std::pair{scale, r.peak_g};
      scale = std::max(next, min_scale);
    }
  }
  if (!d.met && d.unmet.empty()) {
    const DesignRun& r = d.runs.back();
    if (r.peak_g > target.g * (1 + 1e-9) || r.peak_g < (1 - target.band) * target.g)
      d.unmet.push_back("after " + std::to_string(d.runs.size()) + " runs the main masses peak at " + short_number(r.peak_g, 4) +
                        " g (node " + id_of(model, r.peak_node) + "), outside " + short_number((1 - target.band) * target.g, 4) + " to " +
                        short_number(target.g, 4) + " g");
    for (const DesignedPad& p : d.pads)
      if (p.bottomed)
        d.unmet.push_back("the stack on node " + id_of(model, p.node) + " still bottoms");
      else if (p.stroke_used > kStrokeLimit * p.stroke * (1 + 1e-9))
        d.unmet.push_back("the stack on node " + id_of(model, p.node) + " uses " + short_number(p.stroke_used, 4) + " of its " + short_number(p.stroke, 4) + " " +
                          length + " of stroke");
  }
  d.model = m;
  return d;
}

}  // namespace dropgrid
