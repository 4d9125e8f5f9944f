// Cushion design (core/design): the weight's distribution to the pads against statics and the
// continuous-beam closed form, the report's own M37 pad forces, the balance about the centre of
// mass, and the design proved by its drop.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/design/cushion_design.hpp"
#include "core/drop/drop_problem.hpp"
#include "core/model/assembly.hpp"
#include "core/model/dof_map.hpp"
#include "core/model/element_list.hpp"
#include "core/structure/structural_system.hpp"
#include "core/error.hpp"
#include "io/model_reader.hpp"

namespace dropgrid {
namespace {

std::vector<int> pad_nodes_of(const Model& m) {
  std::vector<int> nodes;
  for (const Cushion& c : m.cushions) nodes.push_back(c.node);
  return nodes;
}

int index_of(const Model& m, int id) { return m.node_index(id); }

double force_on(const Model& m, const std::vector<int>& pads, const PadDistribution& d, int id) {
  for (std::size_t j = 0; j < pads.size(); ++j)
    if (pads[j] == index_of(m, id)) return d.force[j];
  ADD_FAILURE() << "no pad on node " << id;
  return 0;
}

const std::string kHoneycomb = "cushion_materials:\n  paper: {stress: 27.8, modulus: 1500, densification_strain: 0.7, layer: 0.5}\n";

// An nx x ny plate of stiff members `spacing` apart (node id 1 + i + nx j), `weight(i, j)` at
// every node, `rigidity` the members' EI and GJ, honeycomb `paper`, dropped from 18 in; integrator exact (its peaks are exact, so
// that "at most G" is tested to round-off).
template <class Weight>
std::string plate(int nx, int ny, double spacing, Weight weight, const std::string& rigidity = "1.0e9") {
  std::string t = "units: ips\nsections:\n  stiff: {EI: " + rigidity + ", GJ: " + rigidity + "}\nnodes:\n";
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      t += "  " + std::to_string(1 + i + nx * j) + ": [" + std::to_string(spacing * i) + ", " + std::to_string(spacing * j) + "]\n";
  t += "members:\n";
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int n = 1 + i + nx * j;
      if (i + 1 < nx) t += "  - {nodes: [" + std::to_string(n) + ", " + std::to_string(n + 1) + "], section: stiff}\n";
      if (j + 1 < ny) t += "  - {nodes: [" + std::to_string(n) + ", " + std::to_string(n + nx) + "], section: stiff}\n";
    }
  t += "masses:\n";
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) t += "  - {node: " + std::to_string(1 + i + nx * j) + ", weight: " + std::to_string(weight(i, j)) + "}\n";
  return t + kHoneycomb + "drop: {height: 18.0}\nanalysis: {t_end: 0.05, output_interval: 1.0e-4, integrator: exact}\n";
}

// A plate whose mass is spread evenly: every node weighs in proportion to its tributary area
// (a corner a quarter, an edge node half of an inner one).
double even(int i, int j, int nx, int ny) {
  const double fx = (i == 0 || i == nx - 1) ? 0.5 : 1.0, fy = (j == 0 || j == ny - 1) ? 0.5 : 1.0;
  return 40.0 * fx * fy;
}

TEST(PadDistribution, PadsUnderEveryNodeCarryTheirTributaryArea) {
  const int nx = 5, ny = 4;
  const Model m = read_model_text(plate(nx, ny, 10, [&](int i, int j) { return even(i, j, nx, ny); }), "plate.yaml").model;
  const std::vector<int> pads = weight_carrying_nodes(m, kMainShare);
  ASSERT_EQ(pads.size(), static_cast<std::size_t>(nx * ny));  // a corner carries a quarter of an inner node: above 10 %
  const double g = 12;
  for (DistributionRule rule : {DistributionRule::tributary, DistributionRule::stiffness}) {
    const PadDistribution d = distribute_weight(m, pads, g, rule);
    EXPECT_TRUE(d.exact);
    // Each pad's force per unit tributary area is the same: (G + 1) × 40 lbf per 100 in².
    for (std::size_t k = 0; k < pads.size(); ++k) {
      const int i = pads[k] % nx, j = pads[k] / nx;
      const double area = 100.0 * even(i, j, nx, ny) / 40.0;
      EXPECT_NEAR(d.force[k] / area, (g + 1) * 0.4, 1e-12) << "node " << pads[k] + 1;
    }
  }
}

TEST(CushionDesign, AnEvenPlateOnItsOwnPadsDeceleratesAtGWithoutTurning) {
  const int nx = 5, ny = 4;
  const Model m = read_model_text(plate(nx, ny, 10, [&](int i, int j) { return even(i, j, nx, ny); }), "plate.yaml").model;
  DesignTarget t;
  t.g = 12;
  t.material = 0;
  t.pad_nodes = weight_carrying_nodes(m, kMainShare);
  const CushionDesign d = design_cushions(m, t);
  ASSERT_TRUE(d.met) << (d.unmet.empty() ? "" : d.unmet.front());
  ASSERT_EQ(d.runs.size(), 1u);  // forces in proportion to mass move it as a rigid body: the first run is it
  // Every node decelerates at G (within 1 %, the bound; exact gives it to round-off) and
  // crushes as far as every other: no rotation.
  double lo = 1e300, hi = -1e300;
  for (const NodePeaks& n : d.verification.nodes) {
    EXPECT_NEAR(n.peak_accel_g, t.g, 0.01 * t.g) << "node " << n.node_id;
    EXPECT_LE(n.peak_accel_g, t.g * (1 + 1e-9));
    lo = std::min(lo, n.min_w), hi = std::max(hi, n.min_w);
  }
  EXPECT_LT(hi - lo, 1e-9 * std::abs(lo));
  // The crush is the rigid body's, v² / (2 G g) = 18 / 12 in, and the stacks have 0.5 in layers
  // enough for it at strain 0.7 with 10 % to spare: ceil(1.5 / 0.7 / 0.9 / 0.5) = 5 layers.
  for (const DesignedPad& p : d.pads) {
    EXPECT_NEAR(p.stroke_used, 18.0 / 12.0, 1e-9);
    EXPECT_EQ(p.layers, 5);
    EXPECT_DOUBLE_EQ(p.thickness, 2.5);
    EXPECT_FALSE(p.bottomed);
  }
}

// A beam of two 100 in spans on pads at x = 0, 100, 200 with a 100 lbf weight at each
// mid-span (the pads' nodes massless).
Model two_span_beam() {
  const std::string t =
      "units: ips\nsections:\n  beam: {EI: 1.0e7}\nnodes:\n  1: [0, 0]\n  2: [50, 0]\n  3: [100, 0]\n  4: [150, 0]\n  5: [200, 0]\n"
      "members:\n  - {nodes: [1, 2], section: beam}\n  - {nodes: [2, 3], section: beam}\n  - {nodes: [3, 4], section: beam}\n"
      "  - {nodes: [4, 5], section: beam}\nmasses:\n  - {node: 2, weight: 100}\n  - {node: 4, weight: 100}\n"
      "cushions:\n  - {node: 1, force: 1}\n  - {node: 3, force: 1}\n  - {node: 5, force: 1}\n"
      "drop: {height: 18.0}\nanalysis: {t_end: 0.05, output_interval: 1.0e-4}\n";
  return read_model_text(t, "beam.yaml").model;
}

TEST(PadDistribution, LeastBendingGivesTheContinuousBeamsReactions) {
  // A continuous beam of two equal spans with a load P at each mid-span rests on its supports
  // with 5P/16, 22P/16, 5P/16 (three-moment equation: M over the middle support = -3PL/16);
  // here P = (G + 1) 100 lbf. Direct solves: round-off only.
  const Model m = two_span_beam();
  const std::vector<int> pads = pad_nodes_of(m);
  const double g = 9, p = (g + 1) * 100;
  const PadDistribution d = distribute_weight(m, pads, g, DistributionRule::stiffness);
  EXPECT_FALSE(d.exact);
  EXPECT_NEAR(force_on(m, pads, d, 1), 5 * p / 16, 1e-9 * p);
  EXPECT_NEAR(force_on(m, pads, d, 3), 22 * p / 16, 1e-9 * p);
  EXPECT_NEAR(force_on(m, pads, d, 5), 5 * p / 16, 1e-9 * p);
}

// The least-bending forces computed another way: the structure resting on rigid supports at its
// pads, by a dense solve of the free DOFs (K_ff u_f = -l_f, P = l_s + K_sf u_f), with no KKT
// system, no held pads and no CHOLMOD. Over random plates (sizes, member rigidities, node
// weights, some massless nodes, random pad sets) they must agree; where a pad would have to pull,
// the dense reactions must show it too.
TEST(PadDistribution, LeastBendingIsTheStructuresReactionsOnRigidSupports) {
  int compared = 0, pulling = 0;
  for (unsigned seed = 1; seed <= 80; ++seed) {
    std::mt19937 gen(seed);
    std::uniform_int_distribution<int> size(3, 6);
    std::uniform_real_distribution<double> unit(0, 1);
    const int nx = size(gen), ny = size(gen);
    std::string t = "units: ips\nsections:\n  s: {EI: " + std::to_string(1e6 * (1 + 9 * unit(gen))) + ", GJ: " +
                    std::to_string(1e6 * (1 + 9 * unit(gen))) + "}\nnodes:\n";
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) t += "  " + std::to_string(1 + i + nx * j) + ": [" + std::to_string(12 * i) + ", " + std::to_string(10 * j) + "]\n";
    t += "members:\n";
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int n = 1 + i + nx * j;
        if (i + 1 < nx) t += "  - {nodes: [" + std::to_string(n) + ", " + std::to_string(n + 1) + "], section: s}\n";
        if (j + 1 < ny) t += "  - {nodes: [" + std::to_string(n) + ", " + std::to_string(n + nx) + "], section: s}\n";
      }
    t += "masses:\n";
    std::vector<int> pads_id;
    for (int n = 1; n <= nx * ny; ++n) {
      if (unit(gen) < 0.8) t += "  - {node: " + std::to_string(n) + ", weight: " + std::to_string(5 + 50 * unit(gen)) + "}\n";
      const int i = (n - 1) % nx, j = (n - 1) / nx;
      const bool corner = (i == 0 || i == nx - 1) && (j == 0 || j == ny - 1);
      if (corner || unit(gen) < 0.3) pads_id.push_back(n);
    }
    t += "drop: {height: 18.0}\nanalysis: {t_end: 0.05, output_interval: 1.0e-4}\n";
    const Model m = read_model_text(t, "random.yaml").model;
    std::vector<int> pads;
    for (int id : pads_id) pads.push_back(m.node_index(id));
    const double g = 10;

    // The dense reactions.
    const ElementList e = build_elements(m);
    const DofMap dofs = DofMap::build(e, static_cast<int>(m.nodes.size()));
    const Eigen::MatrixXd k = Eigen::MatrixXd(symmetric_from_lower(assemble_lower(e, dofs, Contribution::stiffness)));
    const std::vector<double> w = node_weights(m);
    std::vector<int> support, free;
    for (int q = 0; q < dofs.n_active(); ++q) {
      const NodeDof nd = dofs.dof(q);
      const bool padded = nd.dof == Dof::w && std::find(pads.begin(), pads.end(), nd.node) != pads.end();
      (padded ? support : free).push_back(q);
    }
    auto load = [&](int q) { const NodeDof nd = dofs.dof(q); return nd.dof == Dof::w ? (g + 1) * w[static_cast<std::size_t>(nd.node)] : 0.0; };
    const auto nf = static_cast<Eigen::Index>(free.size()), ns = static_cast<Eigen::Index>(support.size());
    Eigen::MatrixXd kff(nf, nf), ksf(ns, nf);
    Eigen::VectorXd lf(nf);
    for (Eigen::Index a = 0; a < nf; ++a) {
      lf[a] = load(free[static_cast<std::size_t>(a)]);
      for (Eigen::Index b = 0; b < nf; ++b) kff(a, b) = k(free[static_cast<std::size_t>(a)], free[static_cast<std::size_t>(b)]);
      for (Eigen::Index s = 0; s < ns; ++s) ksf(s, a) = k(support[static_cast<std::size_t>(s)], free[static_cast<std::size_t>(a)]);
    }
    const Eigen::VectorXd uf = kff.ldlt().solve(-lf);
    std::map<int, double> reaction;  // node index -> force
    for (Eigen::Index s = 0; s < ns; ++s) reaction[dofs.dof(support[static_cast<std::size_t>(s)]).node] = load(support[static_cast<std::size_t>(s)]) + ksf.row(s).dot(uf);
    double total = 0, lowest = 1e300;
    for (const auto& [node, f] : reaction) total += f, lowest = std::min(lowest, f);

    try {
      const PadDistribution d = distribute_weight(m, pads, g, DistributionRule::stiffness);
      for (std::size_t q = 0; q < pads.size(); ++q)
        EXPECT_NEAR(d.force[q], reaction.at(pads[q]), 1e-8 * total) << "seed " << seed << ", node " << m.nodes[static_cast<std::size_t>(pads[q])].id;
      ++compared;
    } catch (const ModelError& err) {
      ASSERT_NE(std::string(err.what()).find("would have to pull"), std::string::npos) << "seed " << seed << ": " << err.what();
      EXPECT_LE(lowest, 1e-9 * total) << "seed " << seed << ": a pad said to pull, but every reaction pushes";
      ++pulling;
    }
  }
  // Both outcomes are exercised: a continuous plate on random supports often lifts off some
  // (measured: 16 of the first 40 seeds compared, 24 with a pad that would pull).
  EXPECT_GE(compared, 20);
  EXPECT_GE(pulling, 1);
}

TEST(PadDistribution, TributaryRuleCutsTheBeamIntoTheReportsFreeBodies) {
  // The report's free bodies: each mid-span load shared by the two pads of its span (statics of
  // a simply supported span): P/2, P, P/2.
  const Model m = two_span_beam();
  const std::vector<int> pads = pad_nodes_of(m);
  const double g = 9, p = (g + 1) * 100;
  const PadDistribution d = distribute_weight(m, pads, g, DistributionRule::tributary);
  EXPECT_NEAR(force_on(m, pads, d, 1), p / 2, 1e-12 * p);
  EXPECT_NEAR(force_on(m, pads, d, 3), p, 1e-12 * p);
  EXPECT_NEAR(force_on(m, pads, d, 5), p / 2, 1e-12 * p);
  EXPECT_NEAR(d.tributary_weight[1], 100, 1e-12);
}

TEST(PadDistribution, TheM37ModelGetsTheReportsPadForces) {
  // TR 70-55-AD, section 6c: FA = 247.0, FB = FC = 183.5, FD = FE = 120 lb, "to provide an
  // acceleration of 12g": forces of 12 W, which F = W (G + 1) gives for G = 11. The report rounds
  // to whole and half pounds (12 x 20.6 = 247.2 written 247.0; 12 x 30.6 / 2 = 183.6 written
  // 183.5), hence 0.25 lbf on each force and 0.5 on B + C. It puts M6 with M2 and halves both
  // between B and C; in the reconstructed geometry M6 hangs 10 in beyond C (examples/m37/README.md),
  // where statics gives its 7.2 lbf to C alone: C - B = 12 x 0.6 exactly, with B + C as the report's.
  const Model m = read_model_file(std::string(DROPGRID_SOURCE_DIR) + "/examples/m37/m37.yaml").model;
  const std::vector<int> pads = pad_nodes_of(m);
  const PadDistribution d = distribute_weight(m, pads, 11);
  const double a = force_on(m, pads, d, 1), b = force_on(m, pads, d, 3), c = force_on(m, pads, d, 4);
  EXPECT_NEAR(a, 247.0, 0.25);
  EXPECT_NEAR(b + c, 2 * 183.5, 0.5);
  EXPECT_NEAR(c - b, 12 * 0.6, 1e-9);
  EXPECT_NEAR(force_on(m, pads, d, 13), 120.0, 1e-9);
  EXPECT_NEAR(force_on(m, pads, d, 14), 120.0, 1e-9);
  double sum = 0;
  for (double f : d.force) sum += f;
  EXPECT_NEAR(sum, 12 * 71.2, 1e-9);  // the whole weight, 20 + 30 + 10 + 10 + 0.6 + 0.6 lb, times G + 1

  // The report's pad sizes at its 4,000 psf (27.78 psi): A = 3 x 2 7/8 in, B = C = 2 1/2 x 2 5/8,
  // D = E = 2 x 2 1/8, each side to the eighth of an inch: the areas F / S agree within what
  // rounding both sides by up to 1/16 in gives, (1/16)(1/s1 + 1/s2) of the area.
  const double stress = 4000.0 / 144.0;
  auto side_rounding = [](double s1, double s2) { return (1.0 / 16) * (1 / s1 + 1 / s2); };
  EXPECT_NEAR(a / stress, 3 * 2.875, side_rounding(3, 2.875) * 3 * 2.875);
  EXPECT_NEAR(b / stress, 2.5 * 2.625, side_rounding(2.5, 2.625) * 2.5 * 2.625);
  EXPECT_NEAR((b + c) / stress, 2 * 2.5 * 2.625, side_rounding(2.5, 2.625) * 2 * 2.5 * 2.625);
  EXPECT_NEAR(force_on(m, pads, d, 13) / stress, 2 * 2.125, side_rounding(2, 2.125) * 2 * 2.125);
}

TEST(PadDistribution, AnOffCentreMassIsBalancedAboutTheCentreOfMass) {
  // A 5 x 5 plate (30 lbf at every node) with 600 lbf more on node (3, 1), pads on every other
  // node. The centre of mass and the moments are summed here from the model's numbers.
  const int nx = 5, ny = 5;
  auto weight = [](int i, int j) { return 30.0 + ((i == 3 && j == 1) ? 600.0 : 0.0); };
  const Model m = read_model_text(plate(nx, ny, 10, weight), "plate.yaml").model;
  std::vector<int> pads;
  for (int j = 0; j < ny; j += 2)
    for (int i = 0; i < nx; i += 2) pads.push_back(m.node_index(1 + i + nx * j));
  double w = 0, wx = 0, wy = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) w += weight(i, j), wx += weight(i, j) * 10 * i, wy += weight(i, j) * 10 * j;
  const double g = 10, cx = wx / w, cy = wy / w;
  for (DistributionRule rule : {DistributionRule::tributary, DistributionRule::stiffness}) {
    const PadDistribution d = distribute_weight(m, pads, g, rule);
    double f = 0, mx = 0, my = 0;
    for (std::size_t k = 0; k < pads.size(); ++k) {
      const Node& n = m.nodes[static_cast<std::size_t>(pads[k])];
      f += d.force[k], mx += d.force[k] * (n.y - cy), my += d.force[k] * (n.x - cx);
      EXPECT_GT(d.force[k], 0);
    }
    EXPECT_NEAR(f, w * (g + 1), 1e-9 * w * g);
    EXPECT_NEAR(mx, 0, 1e-9 * w * g * 40);
    EXPECT_NEAR(my, 0, 1e-9 * w * g * 40);
    EXPECT_NEAR(d.cg_x, cx, 1e-12);
    EXPECT_NEAR(d.cg_y, cy, 1e-12);
  }
}

// The spread of the four corners' largest crush relative to their mean: a rigid-body rotation
// shows in it.
double corner_spread(const DropResult& r) {
  double lo = 1e300, hi = -1e300;
  for (const NodePeaks& n : r.nodes)
    if (n.node_id == 1 || n.node_id == 5 || n.node_id == 21 || n.node_id == 25) lo = std::min(lo, n.min_w), hi = std::max(hi, n.min_w);
  return (hi - lo) / std::abs(0.5 * (hi + lo));
}

DropResult run_with_every_node(Model m) {
  m.output_nodes.clear();
  for (std::size_t i = 0; i < m.nodes.size(); ++i) m.output_nodes.push_back(static_cast<int>(i));
  StructuralSystem s(m);
  DropProblem p(s);
  return simulate(p, DropObserver{});
}

TEST(CushionDesign, TheBalancedDesignLandsLevelAndAnUnbalancedOneDoesNot) {
  const int nx = 5, ny = 5;
  auto weight = [](int i, int j) { return 30.0 + ((i == 3 && j == 1) ? 600.0 : 0.0); };
  const Model m = read_model_text(plate(nx, ny, 10, weight, "1.0e10"), "plate.yaml").model;
  DesignTarget t;
  t.g = 10;
  t.material = 0;
  for (int j = 0; j < ny; j += 2)
    for (int i = 0; i < nx; i += 2) t.pad_nodes.push_back(m.node_index(1 + i + nx * j));
  const CushionDesign d = design_cushions(m, t);
  ASSERT_TRUE(d.met) << (d.unmet.empty() ? "" : d.unmet.front());
  // Its corners crush alike but for the plate's elastic response: its sag under the heavy mass,
  // and its ringing, which makes the pads stop a little apart (measured: a spread of 0.9 % at
  // EI = 1e9 lbf in², 0.03 % at 1e10, the stiffness here; 1e-3 is three times that).
  EXPECT_LT(corner_spread(run_with_every_node(d.model)), 1e-3);
  // The same stacks with every area equal to their mean: the heavy corner goes down further.
  Model even_pads = d.model;
  double mean_area = 0;
  for (const Cushion& c : even_pads.cushions) mean_area += *c.area / static_cast<double>(even_pads.cushions.size());
  for (Cushion& c : even_pads.cushions) c.area = mean_area;
  EXPECT_GT(corner_spread(run_with_every_node(even_pads)), 0.05);  // measured: 1.39
}

TEST(CushionDesign, AGTooLowForTheStacksHeightIsAnError) {
  // From 18 in at strain 0.7, 10 % of the stroke to spare, in stacks of at most 3 in:
  // G ≥ 18 / (0.7 x 0.9 x 3) = 9.524 g.
  const Model m = read_model_text(plate(3, 3, 10, [](int, int) { return 10.0; }), "plate.yaml").model;
  DesignTarget t;
  t.g = 5;
  t.material = 0;
  t.max_thickness = 3.0;
  t.pad_nodes = weight_carrying_nodes(m, kMainShare);
  try {
    design_cushions(m, t);
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 9.53 g"), std::string::npos) << e.what();
  }
  t.g = 10;  // 18 / 10 / 0.7 / 0.9 = 2.86 in: 6 layers of 0.5 in = 3 in fit
  EXPECT_NO_THROW(design_cushions(m, t));
}

TEST(PadDistribution, PadsThatCannotHoldTheWeightLevelAreNamed) {
  const Model m = read_model_text(plate(3, 3, 10, [](int i, int) { return i == 2 ? 100.0 : 10.0; }), "plate.yaml").model;
  // All on the line x = 0, which the centre of mass misses.
  const std::vector<int> line = {m.node_index(1), m.node_index(4), m.node_index(7)};
  EXPECT_THROW(distribute_weight(m, line, 10), ModelError);
  // Pads at x = 0 and 10 only: the one at x = 0 would have to pull to balance the x = 20 column.
  std::vector<int> near;
  for (int id : {1, 2, 4, 5, 7, 8}) near.push_back(m.node_index(id));
  try {
    distribute_weight(m, near, 10);
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("would have to pull"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dropgrid
