#include "core/generators/report_rule_pads.hpp"

#include <algorithm>

namespace dropgrid {

int add_pad_material(Model& model, const PadSizing& s) {
  if (s.honeycomb_stress <= 0) return -1;
  CushionMaterial c;
  c.name = "honeycomb";
  c.stress = s.honeycomb_stress;
  c.modulus = s.honeycomb_modulus;
  c.densification_strain = s.densification_strain;
  model.cushion_materials.push_back(c);
  return static_cast<int>(model.cushion_materials.size()) - 1;
}

Cushion report_rule_pad(int node, double weight, const PadSizing& s, int material) {
  Cushion c;
  c.node = node;
  const double f = weight * (s.design_g + 1);
  if (material >= 0) {
    c.material = material;
    c.area = f / s.honeycomb_stress;
    c.thickness = s.thickness;
  } else {
    c.force = f;
  }
  return c;
}

int tributary_pad(int i, int count, int k) {
  const int last_pad = ((count - 1) / k) * k;
  return std::min(last_pad, (i + k / 2) / k * k);
}

}  // namespace dropgrid
