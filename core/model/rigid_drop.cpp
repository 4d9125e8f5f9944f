#include "core/model/rigid_drop.hpp"

#include <cmath>

#include "core/model/member_properties.hpp"

namespace dropgrid {

double pad_plateau_force(const Model& model, const Cushion& c) {
  if (c.force) return *c.force;
  if (c.material >= 0 && c.area && model.cushion_materials[static_cast<std::size_t>(c.material)].stress)
    return *model.cushion_materials[static_cast<std::size_t>(c.material)].stress * *c.area;
  return 0;
}

RigidDrop rigid_drop(const Model& model) {
  RigidDrop r;
  const double g = model_gravity(model);
  auto add = [&](int node, double m) {
    r.weight += m * g;
    r.mass += m;
    r.cg_x += m * model.nodes[static_cast<std::size_t>(node)].x;
    r.cg_y += m * model.nodes[static_cast<std::size_t>(node)].y;
  };
  for (const MassEntry& m : model.masses) add(m.node, m.m);
  for (const Member& mem : model.members)  // the members' own mass, half on each end
    if (const double m = member_mass(model, mem); m > 0) {
      add(mem.a, 0.5 * m);
      add(mem.b, 0.5 * m);
    }
  if (r.mass > 0) {
    r.cg_x /= r.mass;
    r.cg_y /= r.mass;
  }
  for (const Load& l : model.loads) r.weight -= l.force;
  for (const Cushion& c : model.cushions) r.pad_force += pad_plateau_force(model, c);
  r.impact_velocity = std::abs(model.drop.velocity);  // a height is read as its impact velocity
  if (r.weight <= 0) return r;
  r.deceleration_g = (r.pad_force - r.weight) / r.weight;
  r.stops = r.deceleration_g > 0 && r.impact_velocity > 0;
  if (r.stops) {
    const double a = r.deceleration_g * g;
    r.stop_time = r.impact_velocity / a;
    r.stroke = r.impact_velocity * r.impact_velocity / (2 * a);
  }
  return r;
}

double suggested_t_end(const Model& model, double otherwise) {
  const RigidDrop r = rigid_drop(model);
  return r.stops ? std::ceil(1.5 * r.stop_time * 1e3) * 1e-3 : otherwise;
}

}  // namespace dropgrid
