// A dropgrid model as a CalculiX (Abaqus-style) input file, for cross-checks with `ccx`
// (Debian's calculix-ccx 2.20): the structure and a *FREQUENCY step. The mapping, each
// equivalent section and what cannot be exported are in docs/calculix.md.
//
// CalculiX's beams in dynamics (B32R) are expanded into 20-node bricks of a rectangular section
// b x h: the bending stiffness EI is matched exactly (I = b h³ / 12, Poisson ratio 0); the
// torsional stiffness GJ through the section's aspect (St Venant's rectangle, Roark); what the
// bricks add is shear flexibility, whose size per member is the Timoshenko
// parameter phi = 12 E I / (kappa G A L²) (kappa = 5/6), reported for the comparison. One brick
// across a section twists more stiffly than St Venant's rectangle (tests/calculix measures it).
#pragma once

#include <string>
#include <vector>

#include "core/model/model.hpp"

namespace dropgrid {

struct CalculixExport {
  std::string inp;
  double max_shear_parameter = 0;  // the largest phi of the members
  std::vector<std::string> notes;  // what the export decided or left out, one line each
};

/// The input file with a *FREQUENCY step of `modes` modes. Throws ModelError naming the key of
/// what CalculiX cannot express (member ends, a section whose torsion a rectangle cannot
/// carry, rotary inertia on a node without mass).
CalculixExport calculix_inp(const Model& model, int modes);

}  // namespace dropgrid
