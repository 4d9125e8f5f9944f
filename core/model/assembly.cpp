#include "core/model/assembly.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <vector>

#include "core/linalg/parallel.hpp"

namespace dropgrid {
namespace {

constexpr int kMaxDofs = 6;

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

// Equation numbers of the selected elements, kMaxDofs per element (-1 = unused or inactive).
struct EquationTable {
  std::vector<const Element*> elements;
  std::vector<int> eq;
  const int* of(std::size_t e) const { return eq.data() + e * kMaxDofs; }
};

EquationTable equation_table(const ElementList& all, const DofMap& dofs, Contribution kind) {
  EquationTable t;
  for (const auto& e : all)
    if (e->contributes(kind)) t.elements.push_back(e.get());
  t.eq.assign(t.elements.size() * kMaxDofs, -1);
  const auto n = static_cast<std::ptrdiff_t>(t.elements.size());
  ExceptionCarrier errors;
#pragma omp parallel for schedule(static) if (n > parallel_threshold())
  for (std::ptrdiff_t e = 0; e < n; ++e) {
    errors.run([&] {
      const Element& el = *t.elements[static_cast<std::size_t>(e)];
      dofs.gather(el, std::span<int>(t.eq.data() + e * kMaxDofs, static_cast<std::size_t>(el.size())));
    });
  }
  errors.rethrow();
  return t;
}

// For every equation, the elements touching it, in increasing element order (counting sort).
struct Incidence {
  std::vector<int> start;     // n + 1
  std::vector<int> elements;  // element positions in the EquationTable
};

Incidence incidence(const EquationTable& t, int n) {
  Incidence inc;
  inc.start.assign(static_cast<std::size_t>(n) + 1, 0);
  const std::size_t ne = t.elements.size();
  for (std::size_t e = 0; e < ne; ++e)
    for (int i = 0; i < kMaxDofs; ++i)
      if (const int q = t.of(e)[i]; q >= 0) ++inc.start[static_cast<std::size_t>(q) + 1];
  for (int j = 0; j < n; ++j) inc.start[static_cast<std::size_t>(j) + 1] += inc.start[static_cast<std::size_t>(j)];
  inc.elements.resize(static_cast<std::size_t>(inc.start.back()));
  std::vector<int> next(inc.start.begin(), inc.start.end() - 1);
  for (std::size_t e = 0; e < ne; ++e)
    for (int i = 0; i < kMaxDofs; ++i)
      if (const int q = t.of(e)[i]; q >= 0) inc.elements[static_cast<std::size_t>(next[static_cast<std::size_t>(q)]++)] = static_cast<int>(e);
  return inc;
}

// Sorted rows >= j of column j: the diagonal and every equation that shares an element with j.
void column_rows(const EquationTable& t, const Incidence& inc, int j, std::vector<int>& rows) {
  rows.clear();
  rows.push_back(j);
  for (int p = inc.start[static_cast<std::size_t>(j)]; p < inc.start[static_cast<std::size_t>(j) + 1]; ++p) {
    const int* eq = t.of(static_cast<std::size_t>(inc.elements[static_cast<std::size_t>(p)]));
    for (int i = 0; i < kMaxDofs; ++i)
      if (eq[i] > j) rows.push_back(eq[i]);
  }
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
}

// f(j, rows) for every column j with its sorted rows (column_rows), columns in parallel.
template <typename F>
void for_each_column(const EquationTable& t, const Incidence& inc, int n, F&& f) {
  ExceptionCarrier errors;
#pragma omp parallel if (n > parallel_threshold())
  {
    std::vector<int> rows;
#pragma omp for schedule(static)
    for (int j = 0; j < n; ++j) {
      errors.run([&] {
        column_rows(t, inc, j, rows);
        f(j, rows);
      });
    }
  }
  errors.rethrow();
}

// Lower-triangular pattern from element connectivity (values zero).
SparseMatrix pattern(const EquationTable& t, const Incidence& inc, int n) {
  std::vector<int> counts(static_cast<std::size_t>(n) + 1, 0);
  for_each_column(t, inc, n, [&](int j, const std::vector<int>& rows) { counts[static_cast<std::size_t>(j) + 1] = static_cast<int>(rows.size()); });
  for (int j = 0; j < n; ++j) counts[static_cast<std::size_t>(j) + 1] += counts[static_cast<std::size_t>(j)];
  SparseMatrix a(n, n);
  a.resizeNonZeros(counts.back());
  std::copy(counts.begin(), counts.end(), a.outerIndexPtr());
  int* inner = a.innerIndexPtr();
  double* values = a.valuePtr();
  for_each_column(t, inc, n,
                  [&](int j, const std::vector<int>& rows) { std::copy(rows.begin(), rows.end(), inner + counts[static_cast<std::size_t>(j)]); });
  std::fill(values, values + counts.back(), 0.0);
  return a;
}

// Adds the selected elements' lower triangles into the pattern, in element order. Serial on
// purpose: evaluating element matrices on two threads into a shared buffer and adding them in
// order made assembly slower (the buffer's cache lines travel between the cores at every chunk:
// 300 x 300 grid, 98 ms on 2 threads against 92 on 1), and adding by columns from one big
// buffer of all element matrices was slower still (116 ms). Serial like this: 84 ms on 2
// threads, 89 on 1 (BM_Assemble/300). The pattern is built in parallel.
void add_values(const EquationTable& t, Contribution kind, SparseMatrix& a) {
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  double* values = a.valuePtr();
  for (std::size_t e = 0; e < t.elements.size(); ++e) {
    const ElementMatrix m = element_matrix(*t.elements[e], kind);
    const int* eq = t.of(e);
    const auto n = static_cast<int>(m.cols());
    for (int j = 0; j < n; ++j) {
      if (eq[j] < 0) continue;
      const int* col_begin = inner + outer[eq[j]];
      const int* col_end = inner + outer[eq[j] + 1];
      for (int i = 0; i < n; ++i) {
        if (eq[i] < eq[j]) continue;
        const double v = m(i, j);
        if (v == 0) continue;
        const int* at = std::lower_bound(col_begin, col_end, eq[i]);
        assert(at != col_end && *at == eq[i]);
        values[at - inner] += v;
      }
    }
  }
}

// Removes off-diagonal entries that are exactly zero (e.g. the w-rx coupling of a member along x),
// so that the pattern is the true one and CHOLMOD's fill-reducing ordering sees it.
void drop_exact_zeros(SparseMatrix& a) {
  int* outer = a.outerIndexPtr();
  int* inner = a.innerIndexPtr();
  double* values = a.valuePtr();
  int out = 0;
  for (Eigen::Index j = 0; j < a.cols(); ++j) {
    const int begin = outer[j], end = outer[j + 1];
    outer[j] = out;
    for (int p = begin; p < end; ++p)
      if (values[p] != 0 || inner[p] == j) {
        inner[out] = inner[p];
        values[out] = values[p];
        ++out;
      }
  }
  outer[a.cols()] = out;
  a.data().resize(out);
}

}  // namespace

SparseMatrix assemble_lower(const ElementList& elements, const DofMap& dofs, Contribution kind) {
  const int n = dofs.n_active();
  const EquationTable table = equation_table(elements, dofs, kind);
  const Incidence inc = incidence(table, n);
  SparseMatrix a = pattern(table, inc, n);
  add_values(table, kind, a);
  drop_exact_zeros(a);
  return a;
}

Vector assemble_load(const ElementList& elements, const DofMap& dofs) {
  Vector f = Vector::Zero(dofs.n_active());
  std::array<int, kMaxDofs> eq{};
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
