#include "core/model/model.hpp"

namespace dropgrid {

const MemberEnds& Model::ends_of(const Member& m) const {
  static const MemberEnds plain{};
  return m.ends < 0 ? plain : member_ends[static_cast<std::size_t>(m.ends)];
}

MemberEnds& Model::edit_ends(Member& m) {
  if (m.ends < 0) {
    m.ends = static_cast<int>(member_ends.size());
    member_ends.emplace_back();
  }
  return member_ends[static_cast<std::size_t>(m.ends)];
}

int Model::node_index(int id) const {
  const auto it = index_of_id_.find(id);
  return it == index_of_id_.end() ? -1 : it->second;
}

void Model::index_nodes() {
  index_of_id_.clear();
  index_of_id_.reserve(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) index_of_id_.emplace(nodes[i].id, static_cast<int>(i));
}

std::optional<double> pad_stroke(const Model& model, const Cushion& c) {
  if (c.stroke) return c.stroke;
  if (c.material < 0 || !c.thickness) return std::nullopt;
  const CushionMaterial& m = model.cushion_materials[static_cast<std::size_t>(c.material)];
  if (!m.densification_strain) return std::nullopt;
  return *c.thickness * *m.densification_strain;
}

double standard_gravity(UnitSystem units) { return units == UnitSystem::ips ? 386.088 : 9.80665; }

double model_gravity(const Model& model) { return model.gravity > 0 ? model.gravity : standard_gravity(model.units); }

const char* unit_system_name(UnitSystem units) { return units == UnitSystem::ips ? "ips" : "si"; }

const char* integrator_name(Integrator integrator) {
  switch (integrator) {
    case Integrator::bdf: return "bdf";
    case Integrator::adams: return "adams";
    case Integrator::erk: return "erk";
    case Integrator::rk4: return "rk4";
    case Integrator::exact: return "exact";
    case Integrator::automatic: return "auto";
  }
  return "?";
}

std::optional<Integrator> integrator_named(std::string_view name) {
  for (Integrator i : {Integrator::automatic, Integrator::bdf, Integrator::adams, Integrator::erk, Integrator::rk4, Integrator::exact})
    if (name == integrator_name(i)) return i;
  return std::nullopt;
}

const char* cushion_law_name(CushionLaw law) {
  return law == CushionLaw::report ? "report" : "elastic_plastic";
}

const char* newton_solver_name(NewtonSolver solver) {
  return solver == NewtonSolver::automatic ? "auto" : "direct";
}

}  // namespace dropgrid
