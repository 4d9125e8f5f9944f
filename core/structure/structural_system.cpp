#include "core/structure/structural_system.hpp"

#include "core/error.hpp"
#include "core/model/assembly.hpp"
#include "core/model/validate.hpp"

namespace dropgrid {
namespace {

std::string indexed(const char* list, std::size_t i) { return std::string(list) + "[" + std::to_string(i) + "]"; }

void check_structure(const Model& model, const DofMap& dofs) {
  if (dofs.n_massed() == 0)
    throw ModelError("masses", "the model has no mass: give at least one node a weight or mass");
  for (std::size_t i = 0; i < model.dampers.size(); ++i) {
    const Damper& d = model.dampers[i];
    for (int n : {d.a, d.b})
      if (!dofs.is_massed(n, Dof::w))
        throw ModelError(indexed("dampers", i) + ".nodes",
                         "node " + std::to_string(model.nodes[n].id) + " carries no translational mass (a dashpot needs mass at both ends)");
  }
  for (std::size_t i = 0; i < model.cushions.size(); ++i) {
    const int n = model.cushions[i].node;
    if (!dofs.is_active(n, Dof::w))
      throw ModelError(indexed("cushions", i) + ".node",
                       "node " + std::to_string(model.nodes[n].id) + " has no stiffness or mass on w (a pad alone cannot hold it)");
  }
}

}  // namespace

StructuralSystem::StructuralSystem(const Model& model, SystemOptions options)
    : model_(&model),
      options_(options),
      elements_((validate(model), build_elements(model))),  // validated before anything is built
      dofs_(DofMap::build(elements_, static_cast<int>(model.nodes.size()))) {
  check_structure(model, dofs_);
  k_lower_ = assemble_lower(elements_, dofs_, Contribution::stiffness);
  m_lower_ = assemble_lower(elements_, dofs_, Contribution::mass);
  c_lower_ = assemble_lower(elements_, dofs_, Contribution::damping);
  loads_ = assemble_load(elements_, dofs_);
  m_star_ = m_lower_.diagonal().head(dofs_.n_massed());
  try {
    condensed_ = std::make_unique<CondensedStiffness>(k_lower_, dofs_.n_massed(), options.ordering);
  } catch (const SingularMasslessBlock& e) {
    const NodeDof d = dofs_.dof(dofs_.n_massed() + e.index());
    const int id = model.nodes[d.node].id;
    throw MechanismError(id, std::string(dof_name(d.dof)),
                         "mechanism: the massless DOF " + std::string(dof_name(d.dof)) + " of node " + std::to_string(id) +
                             " is not held by stiffness (K22 singular); give it stiffness (torsion J, a member in another "
                             "direction, a spring) or inertia (a mass, Ix or Iy)");
  }
}

std::string StructuralSystem::describe(int equation) const {
  const NodeDof d = dofs_.dof(equation);
  return "node " + std::to_string(model_->nodes[d.node].id) + ", " + std::string(dof_name(d.dof));
}

}  // namespace dropgrid
