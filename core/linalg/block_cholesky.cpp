#include "core/linalg/block_cholesky.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>

#include "core/linalg/parallel.hpp"

namespace dropgrid {
namespace {

int find(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

}  // namespace

void BlockCholesky::analyze(const SparseMatrix& lower) {
  n_ = static_cast<int>(lower.rows());
  parts_.clear();
  factorized_ = false;
  // Connected components (union-find over the entries).
  std::vector<int> parent(static_cast<std::size_t>(n_));
  std::iota(parent.begin(), parent.end(), 0);
  for (int j = 0; j < lower.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(lower, j); it; ++it) {
      const int a = find(parent, static_cast<int>(it.row())), b = find(parent, j);
      if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    }
  std::vector<int> root(static_cast<std::size_t>(n_)), size(static_cast<std::size_t>(n_), 0);
  for (int i = 0; i < n_; ++i) ++size[static_cast<std::size_t>(root[static_cast<std::size_t>(i)] = find(parent, i))];
  std::vector<int> components;
  for (int i = 0; i < n_; ++i)
    if (root[static_cast<std::size_t>(i)] == i) components.push_back(i);
  // Small matrices, or ones that do not split: one block.
  if (components.size() < 2 || n_ < parallel_threshold()) {
    parts_.emplace_back();
    parts_.back().factor = SparseCholesky(ordering_);
    parts_.back().factor.analyze(lower);
    return;
  }
  // Largest components first into the lightest of kMaxBlocks bins (ties: the lowest bin).
  std::stable_sort(components.begin(), components.end(),
                   [&](int a, int b) { return size[static_cast<std::size_t>(a)] > size[static_cast<std::size_t>(b)]; });
  const int bins = std::min<int>(kMaxBlocks, static_cast<int>(components.size()));
  std::vector<long> load(static_cast<std::size_t>(bins), 0);
  std::vector<int> bin_of_root(static_cast<std::size_t>(n_), -1);
  for (int c : components) {
    const auto b = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    bin_of_root[static_cast<std::size_t>(c)] = static_cast<int>(b);
    load[b] += size[static_cast<std::size_t>(c)];
  }
  parts_.resize(static_cast<std::size_t>(bins));
  std::vector<int> local(static_cast<std::size_t>(n_));
  for (int i = 0; i < n_; ++i) {
    Part& p = parts_[static_cast<std::size_t>(bin_of_root[static_cast<std::size_t>(root[static_cast<std::size_t>(i)])])];
    local[static_cast<std::size_t>(i)] = static_cast<int>(p.rows.size());
    p.rows.push_back(i);
  }
  // Each block's lower triangle, and where its values come from. Rows of a block keep their
  // order, so each column's entries stay sorted.
  for (Part& p : parts_) {
    p.factor = SparseCholesky(ordering_);
    const int m = static_cast<int>(p.rows.size());
    p.lower.resize(m, m);
    p.value_of.clear();
    for (int jl = 0; jl < m; ++jl) {
      const int j = p.rows[static_cast<std::size_t>(jl)];
      p.lower.startVec(jl);
      for (int k = lower.outerIndexPtr()[j]; k < lower.outerIndexPtr()[j + 1]; ++k) {
        p.lower.insertBack(local[static_cast<std::size_t>(lower.innerIndexPtr()[k])], jl) = lower.valuePtr()[k];
        p.value_of.push_back(k);
      }
    }
    p.lower.finalize();
    p.lower.makeCompressed();
    p.factor.analyze(p.lower);
  }
}

void BlockCholesky::load(Part& p, const SparseMatrix& lower) const {
  for (std::size_t e = 0; e < p.value_of.size(); ++e) p.lower.valuePtr()[e] = lower.valuePtr()[p.value_of[e]];
}

FactorResult BlockCholesky::factorize(const SparseMatrix& lower) {
  if (!analyzed()) analyze(lower);
  factorized_ = false;
  for (Part& p : parts_) {
    if (p.rows.empty()) {
      const FactorResult r = p.factor.factorize(lower);
      if (!r.ok()) return r;
      continue;
    }
    load(p, lower);
    FactorResult r = p.factor.factorize(p.lower);
    if (!r.ok()) {
      r.column = p.rows[static_cast<std::size_t>(r.column)];
      return r;
    }
  }
  factorized_ = true;
  return {};
}

void BlockCholesky::solve(const double* b, double* x, int ncols) {
  if (parts_.size() == 1 && parts_[0].rows.empty()) {
    parts_[0].factor.solve(b, x, ncols);
    return;
  }
  const auto n = static_cast<std::ptrdiff_t>(n_);
  const int count = static_cast<int>(parts_.size());
  ExceptionCarrier errors;
#pragma omp parallel for schedule(dynamic, 1)
  for (int q = 0; q < count; ++q) {
    errors.run([&] {
      Part& p = parts_[static_cast<std::size_t>(q)];
      const auto m = static_cast<std::ptrdiff_t>(p.rows.size());
      p.buffer.resize(static_cast<std::size_t>(m * ncols));
      for (int c = 0; c < ncols; ++c)
        for (std::ptrdiff_t i = 0; i < m; ++i) p.buffer[static_cast<std::size_t>(c * m + i)] = b[c * n + p.rows[static_cast<std::size_t>(i)]];
      p.factor.solve(p.buffer.data(), p.buffer.data(), ncols);
      for (int c = 0; c < ncols; ++c)
        for (std::ptrdiff_t i = 0; i < m; ++i) x[c * n + p.rows[static_cast<std::size_t>(i)]] = p.buffer[static_cast<std::size_t>(c * m + i)];
    });
  }
  errors.rethrow();
}

Vector BlockCholesky::solve(const Vector& b) {
  Vector x(b.size());
  solve(b.data(), x.data(), 1);
  return x;
}

PivotReport BlockCholesky::pivot_report(const SparseMatrix& lower) const {
  PivotReport worst;
  for (const Part& p : parts_) {
    PivotReport r = p.factor.pivot_report(p.rows.empty() ? lower : p.lower);
    if (r.column < 0) continue;
    if (!p.rows.empty()) r.column = p.rows[static_cast<std::size_t>(r.column)];
    if (worst.column < 0 || r.min_ratio < worst.min_ratio) worst = r;
  }
  return worst;
}

std::size_t BlockCholesky::factor_nonzeros() const {
  std::size_t s = 0;
  for (const Part& p : parts_) s += p.factor.factor_nonzeros();
  return s;
}

double BlockCholesky::factor_flops() const {
  double s = 0;
  for (const Part& p : parts_) s += p.factor.factor_flops();
  return s;
}

std::size_t BlockCholesky::factor_bytes() const {
  std::size_t s = 0;
  for (const Part& p : parts_) s += p.factor.factor_bytes();
  return s;
}

std::string BlockCholesky::ordering_used() const { return parts_.empty() ? "none" : parts_[0].factor.ordering_used(); }

}  // namespace dropgrid
