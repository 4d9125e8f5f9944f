// Cushion design (`dropgrid design`): honeycomb stacks for a structure, a drop and a
// deceleration G, sized by the report's procedure (TR 70-55-AD, section 3c) and then proved by
// simulation.
//
//   1. Forces: the weight distributed to the pads so that the structure decelerates at G as a
//      rigid body, by the tributary or the least-bending rule (core/design/pad_distribution.hpp).
//   2. Sizes: area A = F / S (S the plateau crush stress); crush needed s = v² / (2 g G) (the
//      report's z ε = h / G for a drop from h), thickness s / (ε kStrokeSizing) (ε the
//      densification strain; a stack is sized to keep 10 % of its stroke to spare), rounded up to whole
//      layers where the material gives one.
//   3. Proof: the drop is run with those stacks. The structure rings on top of the rigid
//      deceleration, so its main masses peak above G. Every pad's area is scaled by one factor
//      (which keeps the forces' balance about the centre of mass) until the largest peak of the
//      main masses lies in [(1 - band) G, G]: the first step assumes the peaks scale with the
//      mean deceleration, the next ones are secant steps on the measured peaks. Before every run
//      each stack is made as thick as the rigid body's crush at that mean deceleration needs,
//      times the ratio by which that stack crushed more than the rigid body in the run before
//      (kThickenStep times more where it bottomed). The design is met when the peaks are
//      in the band, no pad bottoms or uses more than kStrokeLimit of its stroke, and no member
//      margin of safety is negative; where it cannot
//      be met, it says which of these fails and by how much.
//
// "Main masses": the nodes that carry at least kMainShare of the heaviest node's weight.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/design/pad_distribution.hpp"
#include "core/drop/drop_simulation.hpp"
#include "core/model/model.hpp"

namespace dropgrid {

inline constexpr double kMainShare = 0.1;
inline constexpr double kStrokeSizing = 0.9;   // stacks are sized to crush this much of their stroke
inline constexpr double kStrokeLimit = 0.95;    // and accepted up to this
inline constexpr double kThickenStep = 1.25;

struct DesignTarget {
  double g = 0;                         // the deceleration the main masses may not exceed, in g
  double band = 0.05;                   // accepted: largest peak in [(1 - band) g, g]
  int material = -1;                    // the honeycomb: index into Model::cushion_materials
  std::vector<int> pad_nodes;           // where the stacks go (internal node indices)
  DistributionRule rule = DistributionRule::tributary;
  std::optional<double> max_thickness;  // the height there is for a stack
  int max_runs = 10;                    // verification runs at most
};

struct DesignedPad {
  int node = 0;                 // internal index
  double tributary_weight = 0;  // the weight it carries (step 1)
  double force = 0;             // crush force of the stack: stress × area
  double area = 0, thickness = 0;
  int layers = 0;               // 0: the material gives no layer thickness
  double stroke = 0;            // crush available: thickness × densification strain
  double stroke_used = 0;       // largest crush of the last run
  bool bottomed = false;
};

struct DesignRun {
  double scale = 1;        // the areas' factor on step 2's
  double mean_g = 0;       // the rigid body's deceleration on those stacks
  double peak_g = 0;       // the largest peak deceleration of the main masses
  int peak_node = 0;       // its node (internal index)
  int bottomed = 0;        // pads that bottomed
  std::optional<double> min_margin;
  long steps = 0;          // the integrator's
  double wall_time_s = 0;
};

struct CushionDesign {
  PadDistribution distribution;
  std::vector<DesignedPad> pads;
  std::vector<int> main_nodes;      // internal indices
  std::vector<DesignRun> runs;
  bool met = false;
  std::vector<std::string> unmet;   // each constraint that fails, with by how much
  Model model;                      // the model with the designed stacks (its own output nodes)
  DropResult verification;          // the last run
};

/// The impact velocity of the model's drop (|drop.velocity|; a height is read as sqrt(2 g h)).
double impact_speed(const Model& model);

/// The crush that stops the rigid body from `speed` at `g`: v² / (2 g G).
double crush_needed(const Model& model, double speed, double g);

/// Designs the stacks; `on_run` is told after each verification run. Throws ModelError where the
/// target cannot be met before any run (a stack thicker than max_thickness allows, a material
/// without stress or densification strain, no drop velocity).
CushionDesign design_cushions(const Model& model, const DesignTarget& target,
                              const std::function<void(const DesignRun&)>& on_run = {});

}  // namespace dropgrid
