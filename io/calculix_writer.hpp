// A dropgrid model as a CalculiX (Abaqus-style) input file, for cross-checks with `ccx`
// (Debian's calculix-ccx 2.20): the structure and a *FREQUENCY step, or the drop as a *DYNAMIC
// step. The mapping, each equivalent section and what cannot be exported are in
// docs/calculix.md.
//
// CalculiX's beams in dynamics (B32R) are expanded into 20-node bricks of a rectangular section
// b x h: the bending stiffness EI is matched exactly (I = b h³ / 12, Poisson ratio 0); the
// torsional stiffness GJ through the section's aspect (St Venant's rectangle, Roark); what the
// bricks add is shear flexibility, whose size per member is the Timoshenko
// parameter phi = 12 E I / (kappa G A L²) (kappa = 5/6), reported for the comparison. One brick
// across a section twists more stiffly than St Venant's rectangle (tests/calculix measures it).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/model/model.hpp"

namespace dropgrid {

/// The drop as a *DYNAMIC step: from impact, every pad pushing with its constant crush force,
/// which holds until the first pad stops (the caller finds when: app/export_command.cpp).
struct CalculixDrop {
  double t_end = 0;      // s, the step's length
  double increment = 0;  // s, its fixed increment (ccx's *DYNAMIC,DIRECT)
  int print_every = 1;   // *NODE PRINT every this many increments
};

struct CalculixOptions {
  int modes = 10;                      // of the *FREQUENCY step
  bool native_shapes = false;          // rectangle, tube and pipe shapes as ccx's RECT, BOX and PIPE of their material
  std::optional<CalculixDrop> drop;    // the *DYNAMIC step of the drop instead
};

struct CalculixExport {
  std::string inp;
  double max_shear_parameter = 0;  // the largest phi of the members
  std::vector<std::string> notes;  // what the export decided or left out, one line each
};

/// Throws ModelError naming the key of what a *DYNAMIC step of constant pad forces cannot
/// express: a pad law other than `report`, a pad without a plateau force, a pad not in contact
/// at impact (a gap, a tilt), turning at impact (drop.rates), pads without a drop.
void check_calculix_drop(const Model& model);

/// The input file. Throws ModelError naming the key of what CalculiX cannot express (member
/// ends, a section whose torsion a rectangle cannot carry, rotary inertia on a node without
/// mass), and with a drop what check_calculix_drop refuses.
CalculixExport calculix_inp(const Model& model, const CalculixOptions& options);

}  // namespace dropgrid
