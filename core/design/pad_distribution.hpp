// How the weight of a structure goes to its pads when it is to decelerate as one rigid body
// (TR 70-55-AD, section 3a: "the cushioning forces must be distributed over the structure in
// proportion to the weight", with zero rigid-body rotation). Decelerating at G, every node's w
// carries the static load l = (G + 1) m g less its constant load; the pads push with forces P
// that balance it: Σ P = Σ l and zero net moment about the centre of mass (Σ P x = Σ l x,
// Σ P y = Σ l y). Two rules choose P among the balancing sets:
//
//   tributary (the report's free bodies, the default): every node's load goes to the pad nearest
//     to it along the members (a pad on the node itself first; equally to pads at the same
//     distance; through springs only where no member path reaches a pad), which gives each pad
//     its tributary weight T. Where T does not balance about the centre of mass, P is the least-
//     squares nearest balancing set: min Σ (P - T)², a correction linear in x and y. The M37 model
//     gets the report's forces (tests/test_design.cpp).
//   stiffness (least bending): the balancing set that bends the structure least, the minimum of
//     the strain energy ½ (B P - l)ᵀ K⁺ (B P - l) of the self-equilibrated load. By least
//     complementary energy these are the reactions of the structure resting on rigid supports at
//     its pads (a two-span beam with a load at each mid-span gets 5/16, 22/16, 5/16 of one load:
//     the test checks it). K⁺ is applied as K⁻¹ with the w of three non-collinear pads held (two
//     and the rotation about their line for pads on one line); for a self-equilibrated load
//     that changes the rigid motion only, not the energy. A continuous frame carries moment
//     across a pad, which the report's free bodies cut: the two rules differ there.
//
// Where every loaded node has a pad both rules give each pad its own node's load, which bends
// nothing.
#pragma once

#include <vector>

#include "core/model/model.hpp"

namespace dropgrid {

enum class DistributionRule { tributary, stiffness };
const char* distribution_rule_name(DistributionRule rule);

/// Pads whose least-squares forces need more than this many are refused (the dense problem of
/// that size takes seconds; the all-weight-on-pads case and the tributary rule have no limit).
inline constexpr int kMaxDistributedPads = 3000;

struct PadDistribution {
  std::vector<double> force;             // per pad, force units: what it pushes with at G
  std::vector<double> tributary_weight;  // per pad: force / (G + 1), the weight it carries
  double weight = 0;                     // of the structure (masses and member mass), less its loads
  double cg_x = 0, cg_y = 0;             // centre of mass in plan
  DistributionRule rule = DistributionRule::tributary;
  bool exact = false;                    // every loaded node has a pad: forces are the nodes' own
  double moment_x = 0, moment_y = 0;     // Σ (P - l) about the centre of mass, left after the solve
};

/// Weight of every node (model order, force units): its masses and the member mass lumped on it.
std::vector<double> node_weights(const Model& model);

/// Nodes that carry at least `share` of the heaviest node's weight, model order.
std::vector<int> weight_carrying_nodes(const Model& model, double share);

/// The forces that decelerate `model` at `g` (in g) as a rigid body on pads at `pad_nodes`
/// (internal node indices, no repeats). Throws ModelError naming the pad where a pad has no w,
/// where the pads cannot hold the weight level (all on one line off the centre of mass), or
/// where a pad would have to pull.
PadDistribution distribute_weight(const Model& model, const std::vector<int>& pad_nodes, double g,
                                  DistributionRule rule = DistributionRule::tributary);

}  // namespace dropgrid
