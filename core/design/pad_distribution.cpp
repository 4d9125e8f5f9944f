#include "core/design/pad_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>

#include <Eigen/Dense>

#include "core/error.hpp"
#include "core/number_text.hpp"
#include "core/linalg/sparse_cholesky.hpp"
#include "core/model/assembly.hpp"
#include "core/model/dof_map.hpp"
#include "core/model/element_list.hpp"
#include "core/model/member_properties.hpp"

namespace dropgrid {
namespace {

std::string pad_key(std::size_t j) { return "cushions[" + std::to_string(j) + "]"; }

// The stiffness with the rows and columns of `held` removed (lower triangle), and the map from
// equations to its rows (-1 for a held one).
SparseMatrix without_held(const SparseMatrix& lower, const std::vector<int>& held, std::vector<int>& row_of) {
  const int n = static_cast<int>(lower.rows());
  row_of.assign(static_cast<std::size_t>(n), 0);
  for (int h : held) row_of[static_cast<std::size_t>(h)] = -1;
  int next = 0;
  for (int& r : row_of) r = r < 0 ? -1 : next++;
  std::vector<Eigen::Triplet<double, int>> t;
  t.reserve(static_cast<std::size_t>(lower.nonZeros()));
  for (int c = 0; c < lower.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(lower, c); it; ++it) {
      const int i = row_of[static_cast<std::size_t>(it.row())], j = row_of[static_cast<std::size_t>(it.col())];
      if (i >= 0 && j >= 0) t.emplace_back(std::max(i, j), std::min(i, j), it.value());
    }
  SparseMatrix k(next, next);
  k.setFromTriplets(t.begin(), t.end());
  k.makeCompressed();
  return k;
}

// Three pads that hold the rigid motion in plan: the first, the farthest from it, the farthest
// from the line through both (none when all lie on it).
std::vector<std::size_t> holding_pads(const Model& model, const std::vector<int>& pads, bool& collinear) {
  auto at = [&](std::size_t j) { return model.nodes[static_cast<std::size_t>(pads[j])]; };
  std::size_t b = 0;
  double far = -1;
  for (std::size_t j = 0; j < pads.size(); ++j)
    if (const double d = std::hypot(at(j).x - at(0).x, at(j).y - at(0).y); d > far) far = d, b = j;
  const double dx = at(b).x - at(0).x, dy = at(b).y - at(0).y;
  std::size_t c = 0;
  double off = 0;
  for (std::size_t j = 0; j < pads.size(); ++j)
    if (const double d = far > 0 ? std::abs(dx * (at(j).y - at(0).y) - dy * (at(j).x - at(0).x)) / far : 0; d > off) off = d, c = j;
  collinear = off <= 1e-9 * std::max(far, 1.0);
  if (far <= 0) return {0};
  if (collinear) return {0, b};
  return {0, b, c};
}

}  // namespace

std::vector<double> node_weights(const Model& model) {
  const double g = model_gravity(model);
  std::vector<double> w(model.nodes.size(), 0.0);
  for (const MassEntry& m : model.masses) w[static_cast<std::size_t>(m.node)] += m.m * g;
  for (const Member& mem : model.members)
    if (const double m = member_mass(model, mem); m > 0) {
      w[static_cast<std::size_t>(mem.a)] += 0.5 * m * g;
      w[static_cast<std::size_t>(mem.b)] += 0.5 * m * g;
    }
  return w;
}

std::vector<int> weight_carrying_nodes(const Model& model, double share) {
  const std::vector<double> w = node_weights(model);
  const double heaviest = w.empty() ? 0 : *std::max_element(w.begin(), w.end());
  std::vector<int> nodes;
  for (std::size_t i = 0; i < w.size(); ++i)
    if (heaviest > 0 && w[i] >= share * heaviest) nodes.push_back(static_cast<int>(i));
  return nodes;
}

namespace {

// The equilibrium rows the pads can span, as (C, d) with C P = d: force and the moments about the
// centre of mass, orthonormalised; rows the pads cannot span (pads on one line) are dropped, and
// then the weight must not need them.
struct Balance {
  Eigen::MatrixXd c;
  Eigen::VectorXd d;
};

Balance balance_rows(const Model& model, const std::vector<int>& pads, const std::vector<double>& demand, double cg_x, double cg_y) {
  const auto np = static_cast<Eigen::Index>(pads.size());
  Eigen::MatrixXd c(3, np);
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (Eigen::Index j = 0; j < np; ++j) {
    const Node& p = model.nodes[static_cast<std::size_t>(pads[static_cast<std::size_t>(j)])];
    c.col(j) << 1, p.x - cg_x, p.y - cg_y;
  }
  for (std::size_t i = 0; i < demand.size(); ++i) rhs += demand[i] * Eigen::Vector3d(1, model.nodes[i].x - cg_x, model.nodes[i].y - cg_y);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(c * c.transpose(), Eigen::ComputeFullU);
  const Eigen::Vector3d sv = svd.singularValues();
  Eigen::Index rank = 0;
  for (Eigen::Index i = 0; i < 3; ++i)
    if (sv[i] > 1e-12 * sv[0]) ++rank;  // c cᵀ: the squares of c's singular values
  const Eigen::Matrix3d u = svd.matrixU();
  for (Eigen::Index i = rank; i < 3; ++i)
    if (std::abs(u.col(i).dot(rhs)) > 1e-9 * rhs.norm())
      throw ModelError("cushions", "the pads lie on one line that misses the centre of mass (" + short_number(cg_x, 4) + ", " + short_number(cg_y, 4) +
                                       "): they cannot hold the weight level");
  return {u.leftCols(rank).transpose() * c, u.leftCols(rank).transpose() * rhs};
}

// The tributary rule: each loaded node's demand to its nearest pads along the members (through
// springs too where members reach none), then the least-squares nearest balancing set.
std::vector<double> tributary_forces(const Model& model, const std::vector<int>& pads, const std::vector<double>& demand,
                                     const Balance& balance) {
  const std::size_t n = model.nodes.size();
  std::vector<std::vector<std::pair<int, double>>> edges(n);
  auto link = [&](int a, int b) {
    const Node &p = model.nodes[static_cast<std::size_t>(a)], &q = model.nodes[static_cast<std::size_t>(b)];
    const double len = std::hypot(q.x - p.x, q.y - p.y);
    edges[static_cast<std::size_t>(a)].emplace_back(b, len);
    edges[static_cast<std::size_t>(b)].emplace_back(a, len);
  };
  for (const Member& m : model.members) link(m.a, m.b);
  std::vector<double> dist;
  std::vector<std::vector<int>> nearest;  // per node: the pads (indices into `pads`) at its distance
  auto search = [&] {
    dist.assign(n, std::numeric_limits<double>::infinity());
    nearest.assign(n, {});
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    for (std::size_t j = 0; j < pads.size(); ++j) {
      dist[static_cast<std::size_t>(pads[j])] = 0;
      nearest[static_cast<std::size_t>(pads[j])] = {static_cast<int>(j)};
      queue.emplace(0.0, pads[j]);
    }
    std::vector<char> done(n, 0);
    while (!queue.empty()) {
      const auto [du, u] = queue.top();
      queue.pop();
      if (done[static_cast<std::size_t>(u)]) continue;
      done[static_cast<std::size_t>(u)] = 1;
      for (const auto& [v, len] : edges[static_cast<std::size_t>(u)]) {
        const double dv = du + len;
        double& best = dist[static_cast<std::size_t>(v)];
        const double tie = 1e-9 * std::max(dv, 1e-300);
        if (dv < best - tie) {
          best = dv;
          nearest[static_cast<std::size_t>(v)] = nearest[static_cast<std::size_t>(u)];
          queue.emplace(dv, v);
        } else if (std::abs(dv - best) <= tie && !done[static_cast<std::size_t>(v)]) {
          std::vector<int>& s = nearest[static_cast<std::size_t>(v)];
          for (int j : nearest[static_cast<std::size_t>(u)])
            if (std::find(s.begin(), s.end(), j) == s.end()) s.push_back(j);
        }
      }
    }
  };
  search();
  bool unreached = false;
  for (std::size_t i = 0; i < n; ++i) unreached = unreached || (demand[i] != 0 && nearest[i].empty());
  if (unreached) {  // a wheel on its spring, a cargo on its tie-downs: their load goes through them
    for (const Spring& s : model.springs) link(s.a, s.b);
    search();
  }
  Eigen::VectorXd t = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(pads.size()));
  for (std::size_t i = 0; i < n; ++i) {
    if (demand[i] == 0) continue;
    if (nearest[i].empty())
      throw ModelError("cushions", "node " + std::to_string(model.nodes[i].id) + " carries weight, but no member or spring leads from it to a pad");
    for (int j : nearest[i]) t[j] += demand[i] / static_cast<double>(nearest[i].size());
  }
  const Eigen::MatrixXd& c = balance.c;
  const Eigen::VectorXd p = t + c.transpose() * (c * c.transpose()).ldlt().solve(balance.d - c * t);
  return {p.data(), p.data() + p.size()};
}

// The stiffness rule: the balancing set of least strain energy (the structure's reactions on
// rigid supports at its pads).
std::vector<double> stiffness_forces(const Model& model, const std::vector<int>& pads, const std::vector<double>& demand,
                                     const Balance& balance) {
  const std::size_t np = pads.size();
  if (static_cast<int>(np) > kMaxDistributedPads)
    throw ModelError("cushions", std::to_string(np) + " pads, of which some are away from the weight: the least-bending distribution "
                     "takes at most " + std::to_string(kMaxDistributedPads) + " (a pad under every loaded node has no limit)");
  const ElementList elements = build_elements(model, {.dampers = false, .loads = false});
  const DofMap dofs = DofMap::build(elements, static_cast<int>(model.nodes.size()));
  std::vector<int> pad_eq(np);
  for (std::size_t j = 0; j < np; ++j) {
    pad_eq[j] = dofs.index(pads[j], Dof::w);
    if (pad_eq[j] < 0)
      throw ModelError(pad_key(j), "node " + std::to_string(model.nodes[static_cast<std::size_t>(pads[j])].id) +
                                       " has no vertical stiffness or mass: a pad cannot hold it");
  }
  for (std::size_t i = 0; i < demand.size(); ++i)
    if (demand[i] != 0 && dofs.index(static_cast<int>(i), Dof::w) < 0)
      throw ModelError("masses", "node " + std::to_string(model.nodes[i].id) + " carries weight but has no w");

  bool collinear = false;
  const std::vector<std::size_t> holds = holding_pads(model, pads, collinear);
  std::vector<int> held;
  for (std::size_t h : holds) held.push_back(pad_eq[h]);
  // Pads on one line: the rotation about that line is held too where the structure has it.
  if (collinear && holds.size() == 2) {
    const Node& a = model.nodes[static_cast<std::size_t>(pads[holds[0]])];
    const Node& b = model.nodes[static_cast<std::size_t>(pads[holds[1]])];
    const Dof about = std::abs(b.x - a.x) >= std::abs(b.y - a.y) ? Dof::rx : Dof::ry;
    if (const int e = dofs.index(pads[holds[0]], about); e >= 0) held.push_back(e);
  }
  const SparseMatrix k_lower = assemble_lower(elements, dofs, Contribution::stiffness);
  std::vector<int> row_of;
  const SparseMatrix k = without_held(k_lower, held, row_of);
  SparseCholesky chol;
  chol.analyze(k);
  if (const FactorResult f = chol.factorize(k); !f.ok()) {
    int node = 0;
    for (int e = 0; e < dofs.n_active(); ++e)
      if (row_of[static_cast<std::size_t>(e)] == f.column) node = dofs.dof(e).node;
    throw ModelError("cushions", "held at its pads, the structure still moves as a mechanism at node " +
                                     std::to_string(model.nodes[static_cast<std::size_t>(node)].id) +
                                     ": the least-bending rule needs one connected structure");
  }

  // Flexibility at the pads (H = Bᵀ F B) and the pads' deflections under the demand (Bᵀ F l).
  const auto n = static_cast<Eigen::Index>(k.rows());
  const auto npi = static_cast<Eigen::Index>(np);
  auto row = [&](int eq) { return row_of[static_cast<std::size_t>(eq)]; };
  Eigen::VectorXd l = Eigen::VectorXd::Zero(n);
  for (std::size_t i = 0; i < demand.size(); ++i)
    if (const int e = dofs.index(static_cast<int>(i), Dof::w); e >= 0 && row(e) >= 0) l[row(e)] = demand[i];
  const Eigen::VectorXd fl = chol.solve(l);
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(npi, npi);
  Eigen::VectorXd hl = Eigen::VectorXd::Zero(npi);
  constexpr Eigen::Index kBlock = 64;
  Eigen::MatrixXd rhs;
  for (Eigen::Index j0 = 0; j0 < npi; j0 += kBlock) {
    const Eigen::Index nb = std::min(kBlock, npi - j0);
    rhs.setZero(n, nb);
    for (Eigen::Index c = 0; c < nb; ++c)
      if (const int r = row(pad_eq[static_cast<std::size_t>(j0 + c)]); r >= 0) rhs(r, c) = 1;
    chol.solve(rhs.data(), rhs.data(), static_cast<int>(nb));
    for (Eigen::Index i = 0; i < npi; ++i)
      if (const int r = row(pad_eq[static_cast<std::size_t>(i)]); r >= 0) h.block(i, j0, 1, nb) = rhs.row(r);
  }
  for (Eigen::Index i = 0; i < npi; ++i)
    if (const int r = row(pad_eq[static_cast<std::size_t>(i)]); r >= 0) hl[i] = fl[r];

  // min ½ Pᵀ H P - (Bᵀ F l)ᵀ P subject to C P = d: the KKT system, H scaled to order one.
  const Eigen::Index rank = balance.c.rows(), m = npi + rank;
  const double hs = std::max(h.diagonal().maxCoeff(), 1e-300);
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd b(m);
  kkt.topLeftCorner(npi, npi) = h / hs;
  kkt.topRightCorner(npi, rank) = balance.c.transpose();
  kkt.bottomLeftCorner(rank, npi) = balance.c;
  b << hl / hs, balance.d;
  const Eigen::VectorXd x = kkt.fullPivLu().solve(b);
  return {x.data(), x.data() + npi};
}

}  // namespace

const char* distribution_rule_name(DistributionRule rule) { return rule == DistributionRule::tributary ? "tributary" : "stiffness"; }

PadDistribution distribute_weight(const Model& model, const std::vector<int>& pads, double g, DistributionRule rule) {
  if (!(g > 0)) throw UsageError("distribute_weight: the deceleration must be positive");
  if (pads.empty()) throw ModelError("cushions", "the design needs at least one pad position");
  const std::size_t np = pads.size();
  PadDistribution d;
  d.rule = rule;

  // The static load of the deceleration on every node's w: (G + 1) × weight, less its loads.
  const std::vector<double> weight = node_weights(model);
  std::vector<double> demand(model.nodes.size());
  double mass_weight = 0;
  for (std::size_t i = 0; i < weight.size(); ++i) {
    demand[i] = (g + 1) * weight[i];
    mass_weight += weight[i];
    d.cg_x += weight[i] * model.nodes[i].x;
    d.cg_y += weight[i] * model.nodes[i].y;
  }
  if (!(mass_weight > 0)) throw ModelError("masses", "the design needs a model with weight");
  d.cg_x /= mass_weight;
  d.cg_y /= mass_weight;
  d.weight = mass_weight;
  for (const Load& l : model.loads) {
    demand[static_cast<std::size_t>(l.node)] -= l.force;
    d.weight -= l.force;
  }
  if (!(d.weight > 0)) throw ModelError("loads", "the loads hold up the whole weight: there is nothing for pads to carry");

  std::vector<int> pad_of(model.nodes.size(), -1);
  for (std::size_t j = 0; j < np; ++j) {
    int& p = pad_of[static_cast<std::size_t>(pads[j])];
    if (p >= 0) throw ModelError(pad_key(j), "two pads on node " + std::to_string(model.nodes[static_cast<std::size_t>(pads[j])].id));
    p = static_cast<int>(j);
  }

  // Every loaded node padded: each pad takes its own node's load, which bends nothing.
  d.exact = true;
  for (std::size_t i = 0; i < demand.size(); ++i)
    if (demand[i] != 0 && pad_of[i] < 0) d.exact = false;
  if (d.exact) {
    d.force.resize(np);
    for (std::size_t j = 0; j < np; ++j) d.force[j] = demand[static_cast<std::size_t>(pads[j])];
  } else {
    const Balance balance = balance_rows(model, pads, demand, d.cg_x, d.cg_y);
    d.force = rule == DistributionRule::tributary ? tributary_forces(model, pads, demand, balance)
                                                  : stiffness_forces(model, pads, demand, balance);
  }

  for (std::size_t j = 0; j < np; ++j) {
    const Node& p = model.nodes[static_cast<std::size_t>(pads[j])];
    d.moment_x += d.force[j] * (p.y - d.cg_y);
    d.moment_y += d.force[j] * (p.x - d.cg_x);
  }
  for (std::size_t i = 0; i < demand.size(); ++i) {
    d.moment_x -= demand[i] * (model.nodes[i].y - d.cg_y);
    d.moment_y -= demand[i] * (model.nodes[i].x - d.cg_x);
  }
  d.tributary_weight.resize(np);
  for (std::size_t j = 0; j < np; ++j) {
    if (!(d.force[j] > 0))
      throw ModelError(pad_key(j), "the pad on node " + std::to_string(model.nodes[static_cast<std::size_t>(pads[j])].id) +
                                       " would have to pull (" + short_number(d.force[j], 4) +
                                       ") to hold the structure level: move it nearer the weight, or add pads beyond the masses it balances");
    d.tributary_weight[j] = d.force[j] / (g + 1);
  }
  return d;
}

}  // namespace dropgrid
