#include "core/assembly.hpp"

#include <array>
#include <cassert>
#include <vector>

#include "core/parallel.hpp"

namespace dropgrid {
namespace {

using Triplet = Eigen::Triplet<double, int>;

// Elements per block: the unit of parallel work and of the deterministic summation order.
constexpr std::size_t kBlock = 2048;

ElementMatrix element_matrix(const Element& e, Contribution kind) {
  switch (kind) {
    case Contribution::stiffness: return e.stiffness();
    case Contribution::mass: return e.mass();
    case Contribution::damping: return e.damping();
    case Contribution::load: break;
  }
  assert(false && "not a matrix contribution");
  return ElementMatrix();
}

void scatter_lower(const Element& e, const DofMap& dofs, Contribution kind, std::vector<Triplet>& out) {
  if (!e.contributes(kind)) return;
  std::array<int, 6> eq{};
  const int n = e.size();
  dofs.gather(e, std::span<int>(eq.data(), static_cast<std::size_t>(n)));
  const ElementMatrix m = element_matrix(e, kind);
  for (int j = 0; j < n; ++j) {
    if (eq[j] < 0) continue;
    for (int i = 0; i < n; ++i) {
      if (eq[i] < eq[j] || m(i, j) == 0) continue;  // lower triangle; skip exact zeros
      out.emplace_back(eq[i], eq[j], m(i, j));
    }
  }
}

}  // namespace

SparseMatrix assemble_lower(const ElementList& elements, const DofMap& dofs, Contribution kind) {
  const std::size_t n_blocks = (elements.size() + kBlock - 1) / kBlock;
  std::vector<std::vector<Triplet>> blocks(n_blocks);
  const auto nb = static_cast<std::ptrdiff_t>(n_blocks);
#pragma omp parallel for schedule(dynamic, 1) if (static_cast<std::ptrdiff_t>(elements.size()) > kParallelThreshold)
  for (std::ptrdiff_t b = 0; b < nb; ++b) {
    const std::size_t first = static_cast<std::size_t>(b) * kBlock;
    const std::size_t last = std::min(first + kBlock, elements.size());
    std::vector<Triplet>& out = blocks[static_cast<std::size_t>(b)];
    out.reserve((last - first) * 21);
    for (std::size_t e = first; e < last; ++e) scatter_lower(*elements[e], dofs, kind, out);
  }

  std::size_t total = static_cast<std::size_t>(dofs.n_active());
  for (const auto& b : blocks) total += b.size();
  std::vector<Triplet> all;
  all.reserve(total);
  for (int i = 0; i < dofs.n_active(); ++i) all.emplace_back(i, i, 0.0);  // complete diagonal
  for (auto& b : blocks) {
    all.insert(all.end(), b.begin(), b.end());
    std::vector<Triplet>().swap(b);
  }
  SparseMatrix lower(dofs.n_active(), dofs.n_active());
  lower.setFromTriplets(all.begin(), all.end());
  return lower;
}

Vector assemble_load(const ElementList& elements, const DofMap& dofs) {
  Vector f = Vector::Zero(dofs.n_active());
  std::array<int, 6> eq{};
  for (const auto& e : elements) {
    if (!e->contributes(Contribution::load)) continue;
    dofs.gather(*e, std::span<int>(eq.data(), static_cast<std::size_t>(e->size())));
    const ElementVector fe = e->load();
    for (int i = 0; i < e->size(); ++i)
      if (eq[i] >= 0) f(eq[i]) += fe(i);
  }
  return f;
}

SparseMatrix symmetric_from_lower(const SparseMatrix& lower) {
  SparseMatrix full = lower.selfadjointView<Eigen::Lower>();
  return full;
}

}  // namespace dropgrid
