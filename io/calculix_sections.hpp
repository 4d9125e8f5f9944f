// The cross-sections of a CalculiX export (docs/calculix.md): each section of the model as a
// B32R beam section of ccx. By default the equivalent rectangle of its EI and GJ (Poisson ratio
// 0, the aspect from St Venant's J / I, the depth for a Timoshenko parameter of 1e-2 on its
// shortest member); with `native` a rectangle, tube or pipe shape as ccx's own RECT, BOX or
// PIPE of its material.
#pragma once

#include <string>
#include <vector>

#include "core/model/model.hpp"

namespace dropgrid {

// A section as exported: ccx's section type and its data line, the material, the area, and
// phi L² (the Timoshenko parameter phi = 12 E I / (kappa G A L²) of a member of length L).
struct CalculixSection {
  std::string type = "RECT";
  std::vector<double> data;  // RECT: b (direction 1), h (direction 2)
  double E = 0, nu = 0;
  double area = 0, phi_l2 = 0;
  bool torsion = true;
};

/// The section of every section the members use (none for an unused one: E = 0). Notes what it
/// chose, one line per section (the tests read them: "sections.NAME: SECTION=TYPE DATA, E = ..,
/// nu = .. (what)"). hold_twist: a section without torsion on a model on the x line, whose twist
/// the export must hold. Throws ModelError naming the section it cannot express.
std::vector<CalculixSection> calculix_sections(const Model& model, bool on_x_line, bool native, std::vector<std::string>& notes,
                                               bool& hold_twist);

}  // namespace dropgrid
