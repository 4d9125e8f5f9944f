// The model generators (grid, ladder) and the model writer behind `dropgrid generate`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "core/drop/drop_simulation.hpp"
#include "core/error.hpp"
#include "core/generators/grid_generator.hpp"
#include "core/generators/ladder_generator.hpp"
#include "core/generators/platform_generator.hpp"
#include "core/model/member_properties.hpp"
#include "core/model/rigid_drop.hpp"
#include "core/model/section_shape.hpp"
#include "core/structure/modal_analysis.hpp"
#include "io/model_reader.hpp"
#include "io/model_writer.hpp"
#include "model_builders.hpp"

namespace dropgrid {
namespace {

double total_weight(const Model& m) {
  double w = 0;
  for (const MassEntry& e : m.masses) w += e.m * m.gravity;
  return w;
}
// The model's drop for t_end with rows 1 ms apart, at the defaults otherwise.
DropResult drop_for(Model m, double t_end) {
  m.analysis.given = true;
  m.analysis.t_end = t_end;
  m.analysis.output_interval = 1e-3;
  StructuralSystem sys(m);
  DropProblem p(sys);
  return simulate(p, {});
}

double total_pad_force(const Model& m) {
  double f = 0;
  for (const Cushion& c : m.cushions) f += c.force ? *c.force : *c.area * *m.cushion_materials[0].stress;
  return f;
}

// Written and read back, a model must be the same model (to the 12 digits written): every key
// of the contract, compared one by one.
void expect_same_model(const Model& a, const Model& b) {
  auto near = [](double x, double y) { return std::abs(x - y) <= 1e-11 * std::max(1.0, std::abs(x)); };
  auto near_opt = [&](const std::optional<double>& x, const std::optional<double>& y) {
    return x.has_value() == y.has_value() && (!x || near(*x, *y));
  };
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
    EXPECT_EQ(sa.name, sb.name) << "member " << i;
    EXPECT_TRUE(near(sa.EI, sb.EI) && near(sa.GJ, sb.GJ)) << "member " << i;
  }
  ASSERT_EQ(a.springs.size(), b.springs.size());
  for (std::size_t i = 0; i < a.springs.size(); ++i) {
    EXPECT_EQ(a.springs[i].a, b.springs[i].a);
    EXPECT_EQ(a.springs[i].b, b.springs[i].b);
    EXPECT_TRUE(near(a.springs[i].k, b.springs[i].k)) << "spring " << i;
  }
  ASSERT_EQ(a.dampers.size(), b.dampers.size());
  for (std::size_t i = 0; i < a.dampers.size(); ++i) {
    EXPECT_EQ(a.dampers[i].a, b.dampers[i].a);
    EXPECT_EQ(a.dampers[i].b, b.dampers[i].b);
    EXPECT_TRUE(near(a.dampers[i].c, b.dampers[i].c)) << "damper " << i;
  }
  ASSERT_EQ(a.masses.size(), b.masses.size());
  for (std::size_t i = 0; i < a.masses.size(); ++i) {
    EXPECT_EQ(a.masses[i].node, b.masses[i].node);
    EXPECT_EQ(a.masses[i].given_as_weight, b.masses[i].given_as_weight) << "mass " << i;
    EXPECT_TRUE(near(a.masses[i].m, b.masses[i].m) && near(a.masses[i].Ix, b.masses[i].Ix) && near(a.masses[i].Iy, b.masses[i].Iy))
        << "mass " << i;
  }
  ASSERT_EQ(a.loads.size(), b.loads.size());
  for (std::size_t i = 0; i < a.loads.size(); ++i) {
    EXPECT_EQ(a.loads[i].node, b.loads[i].node);
    EXPECT_TRUE(near(a.loads[i].force, b.loads[i].force)) << "load " << i;
  }
  ASSERT_EQ(a.cushion_materials.size(), b.cushion_materials.size());
  for (std::size_t i = 0; i < a.cushion_materials.size(); ++i) {
    const CushionMaterial &x = a.cushion_materials[i], &y = b.cushion_materials[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_TRUE(near_opt(x.stress, y.stress) && near_opt(x.modulus, y.modulus) && near_opt(x.densification_strain, y.densification_strain) &&
                near_opt(x.layer, y.layer))
        << "cushion material " << x.name;
    ASSERT_EQ(x.curve.size(), y.curve.size());
    for (std::size_t k = 0; k < x.curve.size(); ++k)
      EXPECT_TRUE(near(x.curve[k].first, y.curve[k].first) && near(x.curve[k].second, y.curve[k].second)) << x.name << " point " << k;
  }
  ASSERT_EQ(a.cushions.size(), b.cushions.size());
  for (std::size_t i = 0; i < a.cushions.size(); ++i) {
    const Cushion &x = a.cushions[i], &y = b.cushions[i];
    EXPECT_EQ(x.node, y.node);
    EXPECT_EQ(x.material, y.material) << "cushion " << i;
    EXPECT_EQ(x.law, y.law) << "cushion " << i;
    EXPECT_TRUE(near_opt(x.force, y.force)) << "cushion " << i << " force";
    EXPECT_TRUE(near_opt(x.area, y.area)) << "cushion " << i << " area";
    EXPECT_TRUE(near_opt(x.thickness, y.thickness)) << "cushion " << i << " thickness";
    EXPECT_TRUE(near_opt(x.stroke, y.stroke)) << "cushion " << i << " stroke";
    EXPECT_TRUE(near(x.gap, y.gap)) << "cushion " << i << " gap";
  }
  EXPECT_EQ(a.drop.given, b.drop.given);
  EXPECT_TRUE(near_opt(a.drop.height, b.drop.height));
  EXPECT_TRUE(near(a.drop.velocity, b.drop.velocity));
  EXPECT_TRUE(near(a.damping.alpha, b.damping.alpha) && near(a.damping.beta, b.damping.beta));
  EXPECT_TRUE(near_opt(a.damping.ratio, b.damping.ratio) && near_opt(a.damping.f1, b.damping.f1) && near_opt(a.damping.f2, b.damping.f2));
  const Analysis &x = a.analysis, &y = b.analysis;
  EXPECT_EQ(x.given, y.given);
  if (x.given) {
    EXPECT_TRUE(near(x.t_end, y.t_end) && near(x.output_interval, y.output_interval));
    EXPECT_EQ(x.integrator, y.integrator);
    EXPECT_TRUE(near(x.rtol, y.rtol) && near(x.atol, y.atol) && near_opt(x.h, y.h));
    EXPECT_EQ(x.cushion_law, y.cushion_law);
    EXPECT_EQ(x.max_steps, y.max_steps);
    EXPECT_EQ(x.newton_solver, y.newton_solver);
    EXPECT_TRUE(near(x.event_window, y.event_window));
  }
  EXPECT_EQ(a.output_nodes, b.output_nodes);
}

TEST(ModelWriter, ExamplesAndGeneratedModelsReadBackUnchanged) {
  for (const char* file : {"/examples/m37/m37.yaml", "/examples/m37/m37_with_m7.yaml", "/examples/platform/platform.yaml",
                           "/examples/truck/truck.yaml", "/examples/airdrop_platform/platform_truck.yaml", "/tests/cli/every_key.yaml"}) {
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
  const Model m = make_ladder_model(s);
  const DropResult r = drop_for(m, 0.03);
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

TEST(LadderGenerator, FrameAsBuiltWeighsItsMembersAndStillDeceleratesAtTheDesignG) {
  // Channel rails and cross members of steel with density and yield, riveted cross-member
  // joints. The members' own weight (density x A x L, lumped half on each end's w by the
  // element) must reach the pads' tributary weights as the other weights do: then, with a pad
  // under every node, every node still decelerates at exactly G g with no bending (as above),
  // and every margin is yield / (tiny stress) - 1.
  LadderSpec s;
  s.rail_channel = {6.0, 1.92, 0.2, 0.343};
  s.cross_channel = {4.0, 1.58, 0.184, 0.296};
  s.density = 7.34e-4;
  s.yield = 50000;
  s.cross_joint_bending = 2e6;
  s.cross_joint_torsion = 5e5;
  Model m = make_ladder_model(s);
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_EQ(m.sections[0].shape, "channel");
  double members_weight = 0;
  for (const Member& e : m.members) members_weight += member_mass(m, e) * m.gravity;
  const SectionProperties rail = channel_section(6.0, 1.92, 0.2, 0.343), cross = channel_section(4.0, 1.58, 0.184, 0.296);
  std::size_t crossings = 0;
  for (const Member& e : m.members) crossings += e.section == 1;
  const double by_hand = 7.34e-4 * m.gravity * (2 * 170 * rail.A + static_cast<double>(crossings) * 34 * cross.A);
  EXPECT_NEAR(members_weight, by_hand, 1e-9 * by_hand);
  const double w = 1100 + 800 + 2100 + 450 + 550 + by_hand;  // --rail-weight is not added where density is given
  EXPECT_NEAR(rigid_drop(m).weight, w, 1e-9 * w);
  EXPECT_NEAR(total_pad_force(m), (s.design_g + 1) * w, 1e-9 * w);
  for (const Member& e : m.members)
    if (e.section == 1) {
      EXPECT_EQ(m.ends_of(e).a.bending, 2e6);
    }
  const DropResult r = drop_for(m, 0.03);
  ASSERT_TRUE(r.complete) << r.failure;
  for (const NodePeaks& n : r.nodes) EXPECT_NEAR(n.peak_accel_g, s.design_g, 1e-6) << "node " << n.node_id;
  for (const MemberPeaks& mp : r.members) {
    EXPECT_LT(mp.max_moment, 1e-3) << mp.a_id << "-" << mp.b_id;
    ASSERT_TRUE(mp.margin);
    EXPECT_GT(*mp.margin, 1e4);
  }
}

TEST(PlatformGenerator, AFrameBuiltVehiclesMembersWeighOnThePads) {
  // The vehicle's options reach the platform's vehicle; its members' own weight is carried by
  // the platform's pads as every other weight: sum F = (G + 1) x the total weight.
  PlatformSpec p;
  p.vehicle.rail_channel = {6.0, 1.92, 0.2, 0.343};
  p.vehicle.cross_channel = {4.0, 1.58, 0.184, 0.296};
  p.vehicle.density = 7.34e-4;
  p.vehicle.cross_joint_bending = 2e6;
  const Model m = make_platform_model(p);
  double members_weight = 0;
  for (const Member& e : m.members) members_weight += member_mass(m, e) * m.gravity;
  EXPECT_GT(members_weight, 100.0);
  const double w = rigid_drop(m).weight;
  EXPECT_NEAR(total_pad_force(m), (p.design_g + 1) * w, 1e-9 * w);
  EXPECT_FALSE(m.member_ends.empty());
}

// Two nodes of 500 lbf on a stiff beam, a 6000 lbf report pad under each (W = 1000, F = 12000),
// dropped from 18 in.
Model rigid_pair() {
  Model m = testing::line_model(1, 10.0, 1e6, 0.0, 500.0 / 386.088);
  m.gravity = 386.088;
  for (int node : {0, 1}) {
    m.cushions.push_back({});
    m.cushions.back().node = node;
    m.cushions.back().force = 6000.0;
  }
  m.drop.given = true;
  m.drop.velocity = -std::sqrt(2 * 386.088 * 18.0);
  return m;
}

// A rigid body on constant-force pads: by energy, W (h + s) = F s, so s = W h / (F - W); by
// kinematics, t = v0 / a with a = (F - W) / W g. The drop of one mass on one report pad, run,
// must stop there too (the integration's tolerance 1e-8 is far below the 1e-6 asked).
TEST(RigidDrop, StopTimeAndStrokeOfTheRigidBody) {
  Model m = rigid_pair();
  m.drop.height = 18.0;  // the reader gives a height as this velocity
  RigidDrop r = rigid_drop(m);
  const double v0 = std::sqrt(2 * 386.088 * 18.0);
  EXPECT_NEAR(r.weight, 1000.0, 1e-9);
  EXPECT_NEAR(r.deceleration_g, 11.0, 1e-12);
  EXPECT_NEAR(r.impact_velocity, v0, 1e-12);
  EXPECT_NEAR(r.stroke, 1000.0 * 18.0 / (12000.0 - 1000.0), 1e-12);
  EXPECT_NEAR(r.stop_time, v0 / (11 * 386.088), 1e-15);
  EXPECT_NEAR(suggested_t_end(m, 0.02), std::ceil(1.5e3 * r.stop_time) * 1e-3, 1e-15);  // 42 ms
  m.analysis.given = true;
  m.analysis.t_end = suggested_t_end(m, 0.02);
  m.analysis.output_interval = 1e-3;
  StructuralSystem sys(m);
  DropProblem p(sys);
  const DropResult run = simulate(p, {});
  ASSERT_TRUE(run.complete) << run.failure;
  for (const PadSummary& pad : run.pads) {
    ASSERT_TRUE(pad.stop_time);
    EXPECT_NEAR(*pad.stop_time, r.stop_time, 1e-6);
    EXPECT_NEAR(pad.max_crush, r.stroke, 1e-6);
  }
  // A load holds part of the weight; a drop velocity instead of a height; pads too weak to stop.
  m.loads.push_back({0, 200.0});
  m.drop.height.reset();
  m.drop.velocity = -100.0;
  r = rigid_drop(m);
  EXPECT_NEAR(r.deceleration_g, (12000.0 - 800.0) / 800.0, 1e-12);
  EXPECT_NEAR(r.stop_time, 100.0 / (14 * 386.088), 1e-15);
  m.cushions[0].force = m.cushions[1].force = 350.0;
  EXPECT_FALSE(rigid_drop(m).stops);
  EXPECT_EQ(suggested_t_end(m, 0.02), 0.02);
}

// The energy terms at every history row of the rigid drop above, against the closed form while
// the pads crush: v = v0 - a t, crush s = v0 t - a t^2 / 2, kinetic M v^2 / 2, cushion work
// F s, gravity's work W s, no strain (a symmetric translation), up to the stop. Tolerance: 1e-6
// of the impact energy, far above rtol 1e-8 of the integration.
TEST(RigidDrop, EnergyTermsAtEveryRowFollowTheClosedForm) {
  Model m = rigid_pair();
  m.analysis.given = true;
  m.analysis.t_end = 0.04;
  m.analysis.output_interval = 1e-3;
  StructuralSystem sys(m);
  DropProblem p(sys);
  std::vector<std::pair<double, EnergySummary>> rows;
  DropObserver obs;
  obs.energy = [&](double t, const EnergySummary& e) { rows.emplace_back(t, e); };
  const DropResult r = simulate(p, obs);
  ASSERT_TRUE(r.complete) << r.failure;
  ASSERT_EQ(rows.size(), 41u);
  const double g = 386.088, M = 1000.0 / g, v0 = -m.drop.velocity, a = 11 * g, stop = v0 / a;
  const double scale = 0.5 * M * v0 * v0;
  int checked = 0;
  for (const auto& [t, e] : rows) {
    if (t > stop) break;  // a report pad then lets go (the report's runs end at the stop)
    ++checked;
    const double v = v0 - a * t, s = v0 * t - 0.5 * a * t * t;
    EXPECT_NEAR(e.kinetic, 0.5 * M * v * v, 1e-6 * scale) << "t = " << t;
    EXPECT_NEAR(e.cushion, 12000.0 * s, 1e-6 * scale) << "t = " << t;
    EXPECT_NEAR(e.external_work, 1000.0 * s, 1e-6 * scale) << "t = " << t;
    EXPECT_NEAR(e.strain, 0.0, 1e-6 * scale);
    EXPECT_LT(e.balance_error, 1e-7);
  }
  EXPECT_EQ(checked, 28);  // rows 0 to 27 ms of the 27.8 ms stop
  EXPECT_NEAR(rows.back().second.cushion, r.energy.cushion, 1e-12 * scale) << "the last row is the summary's";
}

// `dropgrid generate grid` with its defaults runs long enough to see every pad stop (issue 13:
// the default model ended at 20 ms against a 27.7 ms stop). The structure's own run decides.
TEST(GridGenerator, TheDefaultRunSeesEveryPadStop) {
  Model m = make_grid_model(GridSpec{});
  m.analysis.given = true;
  m.analysis.t_end = suggested_t_end(m, 0.02);
  m.analysis.output_interval = 1e-3;
  EXPECT_GT(m.analysis.t_end, 0.0277);
  StructuralSystem sys(m);
  DropProblem p(sys);
  const DropResult r = simulate(p, {});
  ASSERT_TRUE(r.complete) << r.failure;
  for (const PadSummary& pad : r.pads) {
    ASSERT_TRUE(pad.stop_time) << "pad " << pad.node_id << " still crushing at " << m.analysis.t_end << " s";
    EXPECT_LT(*pad.stop_time, 0.9 * m.analysis.t_end) << "pad " << pad.node_id;
  }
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
  // Every spring (suspension, tie-down, tyre) joins two nodes at one plan position.
  for (const Spring& k : m.springs) {
    const Node &a = m.nodes[static_cast<std::size_t>(k.a)], &b = m.nodes[static_cast<std::size_t>(k.b)];
    EXPECT_EQ(a.x, b.x) << "spring " << a.id << "-" << b.id;
    EXPECT_EQ(a.y, b.y) << "spring " << a.id << "-" << b.id;
  }
  PlatformSpec too_small;
  too_small.length = 100;
  EXPECT_THROW(make_platform_model(too_small), ModelError);
}

// Issue 13: with tie-downs between nodes up to 5 in apart in plan, a rigid rotation of the whole
// stretched them and `dropgrid modes` found 2 rigid modes. A free structure has 3 (heave, pitch,
// roll) whatever its springs, if each spring joins two points of one plan position.
TEST(PlatformGenerator, TheWholeMovesRigidlyInThreeWays) {
  const Model m = make_platform_model({});
  StructuralSystem sys(m);
  const ModalResult r = compute_modes(sys, {.count = 6, .method = ModalMethod::automatic});
  EXPECT_EQ(r.rigid_modes, 3);
  EXPECT_GT(r.frequency_hz(3), 1.0);
}

TEST(PlatformGenerator, GridLinesPassThroughTheHeldPoints) {
  // 0, 12, ..., 216: 23 takes the line at 24, 43 the one at 48; 44 finds 48 taken and gets its
  // own; an edge stays and a point on it is already there; a repeated point counts once.
  const std::vector<double> lines = grid_lines(216, 12, {43, 23, 44, 43, 216, 0.5});
  std::vector<double> expected;
  for (int i = 0; i <= 18; ++i) expected.push_back(12.0 * i);
  expected[2] = 23;
  expected[4] = 43;
  expected.push_back(44);
  expected.push_back(0.5);  // nearest the edge 0, which stays
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(lines, expected);
  EXPECT_EQ(nearest_line(lines, 43.4), 5);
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
