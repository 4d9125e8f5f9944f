#include "core/model/dof_map.hpp"

#include <cassert>

#include "core/linalg/parallel.hpp"

namespace dropgrid {
namespace {

constexpr unsigned char kActive = 1, kMassed = 2;

// Marks the DOFs an element activates (non-zero diagonal stiffness or mass, non-zero load) and
// those it gives mass.
void mark(const Element& e, std::vector<unsigned char>& flags) {
  const auto dofs = e.dofs();
  const int n = e.size();
  auto flag = [&](int i) -> unsigned char& {
    return flags[static_cast<std::size_t>(dofs[i].node) * kDofsPerNode + static_cast<int>(dofs[i].dof)];
  };
  if (e.contributes(Contribution::stiffness)) {
    const ElementMatrix k = e.stiffness();
    for (int i = 0; i < n; ++i)
      if (k(i, i) != 0) flag(i) |= kActive;
  }
  if (e.contributes(Contribution::mass)) {
    const ElementMatrix m = e.mass();
    for (int i = 0; i < n; ++i)
      if (m(i, i) > 0) flag(i) |= kActive | kMassed;
  }
  if (e.contributes(Contribution::load)) {
    const ElementVector f = e.load();
    for (int i = 0; i < n; ++i)
      if (f(i) != 0) flag(i) |= kActive;
  }
}

}  // namespace

DofMap DofMap::build(const ElementList& elements, int n_nodes) {
  const std::size_t slots = static_cast<std::size_t>(n_nodes) * kDofsPerNode;
  std::vector<unsigned char> flags(slots, 0);
  const auto n_elements = static_cast<std::ptrdiff_t>(elements.size());
  ExceptionCarrier errors;
#pragma omp parallel if (n_elements > parallel_threshold())
  {
    std::vector<unsigned char> local;
    errors.run([&] { local.assign(slots, 0); });
    const bool ready = local.size() == slots;  // every thread still meets the loop
#pragma omp for schedule(static) nowait
    for (std::ptrdiff_t e = 0; e < n_elements; ++e)
      if (ready) errors.run([&] { mark(*elements[static_cast<std::size_t>(e)], local); });
#pragma omp critical(dropgrid_dof_flags)
    if (ready)
      for (std::size_t i = 0; i < slots; ++i) flags[i] |= local[i];
  }
  errors.rethrow();

  DofMap map;
  map.index_.assign(slots, -1);
  std::int32_t next = 0;
  for (std::size_t s = 0; s < slots; ++s)
    if (flags[s] & kMassed) map.index_[s] = next++;
  map.n_massed_ = next;
  for (std::size_t s = 0; s < slots; ++s)
    if ((flags[s] & kActive) && !(flags[s] & kMassed)) map.index_[s] = next++;
  map.dofs_.resize(static_cast<std::size_t>(next));
  for (std::size_t s = 0; s < slots; ++s)
    if (map.index_[s] >= 0)
      map.dofs_[static_cast<std::size_t>(map.index_[s])] = {static_cast<std::int32_t>(s / kDofsPerNode),
                                                            static_cast<Dof>(s % kDofsPerNode)};
  return map;
}

void DofMap::gather(const Element& e, std::span<int> out) const {
  const auto dofs = e.dofs();
  assert(out.size() >= dofs.size());
  for (std::size_t i = 0; i < dofs.size(); ++i) out[i] = index(dofs[i].node, dofs[i].dof);
}

}  // namespace dropgrid
