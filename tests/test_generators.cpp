// The model generators (grid, ladder) and the model writer behind `dropgrid generate`.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/drop/drop_simulation.hpp"
#include "core/error.hpp"
#include "core/generators/grid_generator.hpp"
#include "core/generators/ladder_generator.hpp"
#include "core/generators/platform_generator.hpp"
#include "io/model_reader.hpp"
#include "io/model_writer.hpp"

namespace dropgrid {
namespace {

double total_weight(const Model& m) {
  double w = 0;
  for (const MassEntry& e : m.masses) w += e.m * m.gravity;
  return w;
}
double total_pad_force(const Model& m) {
  double f = 0;
  for (const Cushion& c : m.cushions) f += c.force ? *c.force : *c.area * *m.cushion_materials[0].stress;
  return f;
}

// Written and read back, a model must be the same model (to the 12 digits written).
void expect_same_model(const Model& a, const Model& b) {
  auto near = [](double x, double y) { return std::abs(x - y) <= 1e-11 * std::max(1.0, std::abs(x)); };
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.units, b.units);
  EXPECT_TRUE(near(a.gravity, b.gravity));
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    EXPECT_EQ(a.nodes[i].id, b.nodes[i].id);
    EXPECT_TRUE(near(a.nodes[i].x, b.nodes[i].x) && near(a.nodes[i].y, b.nodes[i].y)) << "node " << a.nodes[i].id;
  }
  ASSERT_EQ(a.members.size(), b.members.size());
  for (std::size_t i = 0; i < a.members.size(); ++i) {
    EXPECT_EQ(a.members[i].a, b.members[i].a);
    EXPECT_EQ(a.members[i].b, b.members[i].b);
    const Section &sa = a.sections[static_cast<std::size_t>(a.members[i].section)], &sb = b.sections[static_cast<std::size_t>(b.members[i].section)];
    EXPECT_TRUE(near(sa.EI, sb.EI) && near(sa.GJ, sb.GJ)) << "member " << i;
  }
  ASSERT_EQ(a.springs.size(), b.springs.size());
  for (std::size_t i = 0; i < a.springs.size(); ++i) EXPECT_TRUE(near(a.springs[i].k, b.springs[i].k));
  ASSERT_EQ(a.masses.size(), b.masses.size());
  for (std::size_t i = 0; i < a.masses.size(); ++i) {
    EXPECT_EQ(a.masses[i].node, b.masses[i].node);
    EXPECT_TRUE(near(a.masses[i].m, b.masses[i].m) && near(a.masses[i].Iy, b.masses[i].Iy)) << "mass " << i;
  }
  ASSERT_EQ(a.cushions.size(), b.cushions.size());
  for (std::size_t i = 0; i < a.cushions.size(); ++i) {
    EXPECT_EQ(a.cushions[i].node, b.cushions[i].node);
    EXPECT_EQ(a.cushions[i].force.has_value(), b.cushions[i].force.has_value());
    if (a.cushions[i].force) {
      EXPECT_TRUE(near(*a.cushions[i].force, *b.cushions[i].force));
    }
    if (a.cushions[i].area) {
      EXPECT_TRUE(near(*a.cushions[i].area, *b.cushions[i].area));
    }
  }
  EXPECT_TRUE(near(a.drop.velocity, b.drop.velocity));
  EXPECT_EQ(a.output_nodes, b.output_nodes);
}

TEST(ModelWriter, ExamplesAndGeneratedModelsReadBackUnchanged) {
  for (const char* file : {"/examples/m37/m37.yaml", "/examples/m37/m37_with_m7.yaml", "/examples/platform/platform.yaml"}) {
    const LoadedModel l = read_model_file(std::string(DROPGRID_SOURCE_DIR) + file);
    SCOPED_TRACE(file);
    expect_same_model(l.model, read_model_text(model_yaml(l.model, "round trip"), "again.yaml").model);
  }
  Model ladder = make_ladder_model({});
  ladder.analysis.given = true;
  ladder.analysis.t_end = 0.03;
  ladder.analysis.output_interval = 1e-3;
  expect_same_model(ladder, read_model_text(model_yaml(ladder), "ladder.yaml").model);
  LadderSpec honeycomb;
  honeycomb.honeycomb_stress = 27.8;
  const Model hc = make_ladder_model(honeycomb);
  expect_same_model(hc, read_model_text(model_yaml(hc), "hc.yaml").model);
  const Model grid = make_grid_model({.nx = 9, .ny = 5, .pad_every = 4});
  expect_same_model(grid, read_model_text(model_yaml(grid), "grid.yaml").model);
}

TEST(GridGenerator, PadsCarryTwelveTimesTheWeight) {
  // 13 x 9 nodes, pads every 4th: columns 0, 4, 8, 12 and rows 0, 4, 8 = 12 pads; every node is
  // tributary to exactly one pad, so the forces add up to 12 x 117 x 10 lbf.
  const Model m = make_grid_model({.nx = 13, .ny = 9, .pad_every = 4});
  EXPECT_EQ(m.cushions.size(), 12u);
  EXPECT_NEAR(total_weight(m), 1170.0, 1e-9);
  EXPECT_NEAR(total_pad_force(m), 12 * 1170.0, 1e-8);
  EXPECT_EQ(m.members.size(), static_cast<std::size_t>(12 * 9 + 13 * 8));
}

TEST(LadderGenerator, WeightsAddUpAndPadsFollowTheReportsRule) {
  const LadderSpec s;
  const Model m = make_ladder_model(s);
  // Rails 2 x 0.75 lbf/in x 170 in, engine, cab, cargo and the two axles.
  const double w = 2 * 0.75 * 170 + 1100 + 800 + 2100 + 450 + 550;
  EXPECT_NEAR(total_weight(m), w, 1e-9 * w);
  EXPECT_NEAR(total_pad_force(m), (s.design_g + 1) * w, 1e-9 * w);
  EXPECT_EQ(m.springs.size(), 4u);  // one per wheel
  LadderSpec hc = s;
  hc.honeycomb_stress = 27.8;
  const Model h = make_ladder_model(hc);
  double area = 0;
  for (const Cushion& c : h.cushions) area += *c.area;
  EXPECT_NEAR(area, w * (s.design_g + 1) / 27.8, 1e-9 * area);  // A = W (G + 1) / S
}

TEST(LadderGenerator, PadsInProportionToWeightDecelerateEveryMassAtTheDesignG) {
  // With a pad under every rail node and every wheel, each carrying (G + 1) x the weight at its
  // own node, every node decelerates at G g from impact to stop with no bending (the report's
  // design principle): peak 12 g, stroke h / G = 1.5 in, stop at v0 / (G g). Tolerances: the
  // integration at rtol 1e-8, far below them.
  LadderSpec s;
  Model m = make_ladder_model(s);
  m.analysis.given = true;
  m.analysis.t_end = 0.03;
  m.analysis.output_interval = 1e-3;
  StructuralSystem sys(m);
  DropProblem p(sys);
  const DropResult r = simulate(p, {});
  ASSERT_TRUE(r.complete) << r.failure;
  const double g = m.gravity, v0 = std::sqrt(2 * g * s.drop_height);
  for (const NodePeaks& n : r.nodes) EXPECT_NEAR(n.peak_accel_g, s.design_g, 1e-6) << "node " << n.node_id;
  for (const PadSummary& pad : r.pads) {
    EXPECT_NEAR(pad.max_crush, s.drop_height / s.design_g, 1e-6) << "pad " << pad.node_id;
    ASSERT_TRUE(pad.stop_time);
    EXPECT_NEAR(*pad.stop_time, v0 / (s.design_g * g), 1e-8);
  }
  for (const MemberPeaks& mp : r.members) EXPECT_LT(mp.max_moment, 1e-3) << mp.a_id << "-" << mp.b_id;
}

TEST(PlatformGenerator, CarriesTheVehicleAndSizesThePadsForBoth) {
  PlatformSpec s;
  const Model m = make_platform_model(s);
  // Platform 19 x 10 nodes of 15 lbf, and the default ladder vehicle (see above).
  const double vehicle = 2 * 0.75 * 170 + 1100 + 800 + 2100 + 450 + 550, platform = 19 * 10 * 15.0;
  EXPECT_NEAR(total_weight(m), vehicle + platform, 1e-9 * vehicle);
  EXPECT_NEAR(total_pad_force(m), (s.design_g + 1) * (vehicle + platform), 1e-8 * vehicle);
  EXPECT_EQ(m.cushions.size(), 7u * 4u);  // columns 0, 3, ..., 18 and rows 0, 3, 6, 9
  // 4 suspension springs, 8 tie-downs (rail ends and axles, both rails), 4 tyres.
  ASSERT_EQ(m.springs.size(), 16u);
  for (const Cushion& c : m.cushions) EXPECT_GE(m.nodes[static_cast<std::size_t>(c.node)].id, 5001);
  expect_same_model(m, read_model_text(model_yaml(m), "platform.yaml").model);
  PlatformSpec too_small;
  too_small.length = 100;
  EXPECT_THROW(make_platform_model(too_small), ModelError);
}

TEST(LadderGenerator, RejectsFramesThatCannotBe) {
  LadderSpec s;
  s.front_axle = 400;
  EXPECT_THROW(make_ladder_model(s), ModelError);
  s = {};
  s.node_spacing = 0.1;
  EXPECT_THROW(make_ladder_model(s), ModelError);
}

}  // namespace
}  // namespace dropgrid
