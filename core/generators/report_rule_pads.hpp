// The report's rule for sizing pads (TR 70-55-AD, section 3): a pad that carries the weight W
// pushes with F = W (G + 1) for a design deceleration of G, either as a constant force (law
// `report`) or as a honeycomb stack of area A = W (G + 1) / S, S the plateau stress. Shared by
// the model generators.
#pragma once

#include "core/model/model.hpp"

namespace dropgrid {

struct PadSizing {
  double design_g = 12;
  double honeycomb_stress = 0;  // S > 0: honeycomb stacks; 0: constant-force pads
  double honeycomb_modulus = 1500, densification_strain = 0.7, thickness = 3;
};

/// Adds the honeycomb material to `model` when the sizing asks for one; returns its index or -1.
int add_pad_material(Model& model, const PadSizing& sizing);

/// The pad on `node` (internal index) carrying `weight`; `material` from add_pad_material().
Cushion report_rule_pad(int node, double weight, const PadSizing& sizing, int material);

/// Tributary rule of pads on a lattice line: for pads at node 0, k, 2k, ... of a line of `count`
/// nodes, the pad node i's weight goes to (the nearest one; the last pad takes the tail).
int tributary_pad(int i, int count, int k);

}  // namespace dropgrid
