// Drop simulation against closed forms, for every integrator.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>

#include <Eigen/Dense>

#include "core/drop/drop_simulation.hpp"
#include "core/error.hpp"
#include "core/generators/grid_generator.hpp"
#include "io/model_reader.hpp"
#include "io/model_writer.hpp"

#include <algorithm>
#include <memory>

namespace dropgrid {
namespace {

// One mass of weight W on a `report` pad of constant force F, dropped from height h: while the
// pad crushes the mass decelerates at a = F/m - g, so it stops after t_s = v0 / a, having
// crushed the pad by v0² / (2 a); afterwards it falls freely (the report's pad has no rebound).
struct SingleMass {
  double W = 20, F = 247, h = 18, g = 386.088;
  double m() const { return W / g; }
  double v0() const { return std::sqrt(2 * g * h); }
  double decel() const { return F / m() - g; }
  double stop_time() const { return v0() / decel(); }
  double stroke() const { return v0() * v0() / (2 * decel()); }
  double w(double t) const {  // displacement (up positive) while crushing
    return -v0() * t + 0.5 * decel() * t * t;
  }
  Model model(Integrator integrator) const {
    Model mo;
    mo.units = UnitSystem::ips;
    mo.gravity = g;
    mo.nodes = {{1, 0, 0}};
    mo.index_nodes();
    mo.masses = {{0, m(), 0, 0, true}};
    Cushion c;
    c.node = 0;
    c.force = F;
    mo.cushions = {c};
    mo.drop = {true, h, -v0()};
    mo.analysis.given = true;
    mo.analysis.t_end = 1.25 * stop_time();
    mo.analysis.output_interval = mo.analysis.t_end / 50;
    mo.analysis.integrator = integrator;
    mo.analysis.h = stop_time() / 2000;
    mo.output_nodes = {0};
    return mo;
  }
};

class EveryIntegrator : public ::testing::TestWithParam<Integrator> {};

TEST_P(EveryIntegrator, SingleMassOnConstantForcePad) {
  // The motion is piecewise quadratic in t, which every method here (order >= 2, with an
  // interpolant of degree >= 2) reproduces to rounding; the stop is a root of v = 0 located to
  // the root-finder's tolerance (~1e-14 s). Tolerances: 1e-9 relative, far above both.
  const SingleMass s;
  const Model m = s.model(GetParam());
  StructuralSystem system(m);
  DropProblem problem(system);
  std::vector<std::pair<double, double>> w_rows;
  DropObserver obs;
  obs.row = [&](double t, const std::vector<double>& row) { w_rows.emplace_back(t, row[0]); };
  const DropResult r = simulate(problem, obs);
  ASSERT_TRUE(r.complete) << r.failure;
  ASSERT_EQ(r.pads.size(), 1u);
  ASSERT_TRUE(r.pads[0].stop_time.has_value());
  EXPECT_NEAR(*r.pads[0].stop_time, s.stop_time(), 1e-9 * s.stop_time());
  EXPECT_NEAR(r.pads[0].max_crush, s.stroke(), 1e-9 * s.stroke());
  EXPECT_NEAR(r.pads[0].energy, s.F * s.stroke(), 1e-9 * s.F * s.stroke());
  EXPECT_EQ(r.events_count, 2u);  // contact at t = 0 (free -> crushing), stop (crushing -> off)
  // Peak deceleration in g: (F/m - g)/g = F/W - 1 during the crush.
  EXPECT_NEAR(r.nodes[0].peak_accel_g, s.F / s.W - 1, 1e-9 * s.F / s.W);
  // After the stop the mass falls freely from w = -stroke: its lowest point is at t_end. BDF
  // restarts at first order after the event, so here it is only as exact as its tolerance
  // (rtol 1e-8): allow 10 rtol.
  const double t_end = m.analysis.t_end, fall = t_end - s.stop_time();
  EXPECT_NEAR(r.nodes[0].min_w, -s.stroke() - 0.5 * s.g * fall * fall, 1e-7 * s.stroke());
  EXPECT_NEAR(r.nodes[0].min_accel_g, -1.0, 1e-9);
  ASSERT_EQ(w_rows.size(), 51u);
  for (const auto& [t, w] : w_rows) {
    if (t < s.stop_time()) {
      EXPECT_NEAR(w, s.w(t), 1e-9 * s.stroke()) << "t = " << t;
    }
  }
  EXPECT_LT(r.energy.balance_error, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Integrators, EveryIntegrator,
                         ::testing::Values(Integrator::bdf, Integrator::adams, Integrator::erk, Integrator::rk4, Integrator::exact),
                         [](const auto& info_) { return std::string(integrator_name(info_.param)); });


DropResult run_m37(const char* file, Integrator integrator) {
  static std::vector<std::unique_ptr<LoadedModel>> keep;  // the system refers to its model
  keep.push_back(std::make_unique<LoadedModel>(read_model_file(std::string(DROPGRID_SOURCE_DIR) + "/examples/m37/" + file)));
  Model& m = keep.back()->model;
  m.analysis.integrator = integrator;
  m.analysis.h = 2e-6;  // rk4: well inside the stability limit of the stiffest mode (M5, ~700 Hz)
  StructuralSystem s(m);
  DropProblem p(s);
  return simulate(p, {});
}

DropResult run_m37_at(Integrator integrator, double rtol) {
  LoadedModel l = read_model_file(std::string(DROPGRID_SOURCE_DIR) + "/examples/m37/m37.yaml");
  Model& m = l.model;
  m.analysis.integrator = integrator;
  m.analysis.rtol = rtol;
  m.analysis.atol = 1e-2 * rtol;
  m.analysis.h = 2e-6;  // rk4: well inside the stability limit of the stiffest mode (M5, ~700 Hz)
  StructuralSystem s(m);
  DropProblem p(s);
  return simulate(p, {});
}

TEST(M37, EveryIntegratorConvergesToTheExactSolution) {
  // exact is the oracle (its own checks: test_exact_integrator.cpp and the closed forms here).
  // Each SUNDIALS method at rtol 1e-6, 1e-8 and 1e-10 must be within bounds derived from that
  // rtol: stop times within 50 rtol t_end, largest crushes within 100 rtol, peak decelerations
  // within 1e5 rtol. Accelerations are the equations' output, not a state under error control:
  // the peaks are those of the 700 Hz cantilevers M5 and M6, whose amplitude is ~1e-4 of the
  // drop's displacement scale, so their relative error is rtol amplified ~1e4 (measured: bdf
  // 1.2e-4 at rtol 1e-8, adams and erk 4e-6; stop times 2.3e-9, 7e-11, 5e-11 s; crushes 1.4e-10,
  // 1.5e-10, 3e-12). rk4 with h = 2 us: within (omega h)^4 = 5e-9 for omega = 4300 rad/s, of
  // t_end for times (measured 6e-14 s, crush 1.3e-12, peak 5.6e-11).
  const DropResult ex = run_m37_at(Integrator::exact, 1e-8);
  ASSERT_TRUE(ex.complete) << ex.failure;
  EXPECT_LT(ex.energy.balance_error, 1e-12);
  const double t_end = 0.04;
  struct Run {
    Integrator i;
    double rtol, time_tol, crush_tol, peak_tol;
  };
  std::vector<Run> runs;
  for (Integrator i : {Integrator::bdf, Integrator::adams, Integrator::erk})
    for (double rtol : {1e-6, 1e-8, 1e-10}) runs.push_back({i, rtol, 50 * rtol * t_end, 100 * rtol, 1e5 * rtol});
  const double rk4 = std::pow(4300 * 2e-6, 4);
  runs.push_back({Integrator::rk4, 1e-8, rk4 * t_end, rk4, rk4});
  for (const Run& run : runs) {
    const DropResult r = run_m37_at(run.i, run.rtol);
    SCOPED_TRACE(std::string(integrator_name(run.i)) + " rtol " + std::to_string(run.rtol));
    ASSERT_TRUE(r.complete) << r.failure;
    for (std::size_t p = 0; p < ex.pads.size(); ++p) {
      ASSERT_TRUE(r.pads[p].stop_time && ex.pads[p].stop_time);
      EXPECT_NEAR(*r.pads[p].stop_time, *ex.pads[p].stop_time, run.time_tol) << "pad " << ex.pads[p].node_id;
      EXPECT_NEAR(r.pads[p].max_crush, ex.pads[p].max_crush, run.crush_tol * ex.pads[p].max_crush) << "pad " << ex.pads[p].node_id;
    }
    for (std::size_t n = 0; n < ex.nodes.size(); ++n)
      EXPECT_NEAR(r.nodes[n].peak_accel_g, ex.nodes[n].peak_accel_g, run.peak_tol * std::abs(ex.nodes[n].peak_accel_g))
          << "node " << ex.nodes[n].node_id;
  }
}

TEST(M37, PeaksAreFoundInsideLongSteps) {
  // At rtol 1e-5 Dormand-Prince steps about 0.11 ms, so omega h ~ 0.5 for the 700 Hz mode of the
  // cantilevered M5 and M6: samples at step ends and midpoints alone miss a peak between them by
  // up to (omega h)² / 32 ~ 0.8 % of its amplitude (measured: 0.3 % on M5 before the peaks were
  // taken from the parabola through the three samples, whose error is O((omega h)³)). Peak g of
  // every mass must stay within 1e-3 of the run at the default rtol 1e-8.
  LoadedModel l = read_model_file(std::string(DROPGRID_SOURCE_DIR) + "/examples/m37/m37.yaml");
  l.model.analysis.integrator = Integrator::erk;
  l.model.analysis.t_end = 0.06;  // the rebound, where M5 rings hardest
  auto run = [&](double rtol) {
    l.model.analysis.rtol = rtol;
    StructuralSystem s(l.model);
    DropProblem p(s);
    return simulate(p, {});
  };
  const DropResult ref = run(1e-8), r = run(1e-5);
  ASSERT_TRUE(ref.complete && r.complete) << ref.failure << r.failure;
  EXPECT_LT(r.stats.steps, ref.stats.steps / 2) << "the coarse run must take much longer steps";
  for (std::size_t n = 0; n < ref.nodes.size(); ++n)
    EXPECT_NEAR(r.nodes[n].peak_accel_g, ref.nodes[n].peak_accel_g, 1e-3 * std::abs(ref.nodes[n].peak_accel_g))
        << "node " << ref.nodes[n].node_id;
}

TEST(M37, StopsLikeARigidBodyOfItsWeight) {
  // The pads carry 12 x each free body's weight (report section 3): a rigid body would stop at
  // a = (sum F / W - 1) g after v0 / a. The flexible model's pads stop within 1.5 % of that.
  const DropResult r = run_m37("m37.yaml", Integrator::bdf);
  const double g = 386.04, v0 = std::sqrt(2 * g * 18.0), a = (854.0 / 71.2 - 1) * g;
  for (const PadSummary& p : r.pads) {
    ASSERT_TRUE(p.stop_time);
    EXPECT_NEAR(*p.stop_time, v0 / a, 0.015 * v0 / a) << "pad " << p.node_id;
    EXPECT_NEAR(p.max_crush, v0 * v0 / (2 * a), 0.015 * v0 * v0 / (2 * a)) << "pad " << p.node_id;
  }
}

TEST(M37, UncushionedM7DoesNotSignificantlyAffectTheMainMasses) {
  // Report, section 7: "the addition of the small mass M7 does not significantly affect the
  // displacements and accelerations of the other masses". Measured: the peak decelerations of
  // M1 and M2 change by under 2 % (M7 is 3 % of the weight); the pad crush grows by the 3.5 %
  // that the lower mean deceleration (10.6 g instead of 11 g) explains.
  const DropResult a = run_m37("m37.yaml", Integrator::bdf);
  const DropResult b = run_m37("m37_with_m7.yaml", Integrator::bdf);
  for (int id : {1, 2}) {
    const auto find = [&](const DropResult& r) {
      for (const NodePeaks& n : r.nodes)
        if (n.node_id == id) return n.peak_accel_g;
      return 0.0;
    };
    EXPECT_NEAR(find(b), find(a), 0.02 * find(a)) << "node " << id;
  }
  const double mean_a = 854.0 / 71.2 - 1, mean_b = 854.0 / 73.5 - 1;
  EXPECT_NEAR(b.pads[0].max_crush / a.pads[0].max_crush, mean_a / mean_b, 0.01);
}


// Masses of 20, 10 and 30 lb at 0, 12 and 24 in on one beam, with pads of the given forces under
// each (0 = no pad).
Model three_mass_beam(double F1, double F2, double F3, double EI) {
  Model m;
  m.units = UnitSystem::ips;
  m.gravity = 386.088;
  m.sections.push_back({.name = "s", .EI = EI, .GJ = 0});
  m.nodes = {{1, 0, 0}, {2, 12, 0}, {3, 24, 0}};
  m.index_nodes();
  m.members = {{0, 1, 0}, {1, 2, 0}};
  const double weights[3] = {20, 10, 30}, forces[3] = {F1, F2, F3};
  for (int i = 0; i < 3; ++i) {
    m.masses.push_back({i, weights[i] / m.gravity, 0, 0, true});
    if (forces[i] > 0) {
      Cushion c;
      c.node = i;
      c.force = forces[i];
      m.cushions.push_back(c);
    }
  }
  m.drop = {true, 18.0, -std::sqrt(2 * m.gravity * 18.0)};
  m.analysis.given = true;
  m.analysis.t_end = 0.03;
  m.analysis.output_interval = 1e-3;
  m.output_nodes = {0, 1, 2};
  return m;
}

TEST(Drop, StiffBeamWithForcesInProportionToWeightDeceleratesUniformly) {
  // Pads at 12 x the weight they carry give every mass the same deceleration, 11 g, so the
  // beam carries no load and does not bend (report, section 3a). With EI = 1e9 the beam's
  // first frequency is ~20 kHz, far above anything the impact excites; the residual is rounding.
  const Model m = three_mass_beam(12 * 20, 12 * 10, 12 * 30, 1e9);
  StructuralSystem s(m);
  DropProblem p(s);
  const DropResult r = simulate(p, {});
  ASSERT_TRUE(r.complete) << r.failure;
  for (const NodePeaks& n : r.nodes) EXPECT_NEAR(n.peak_accel_g, 11.0, 1e-6) << "node " << n.node_id;
  // Bending moment, against the 12 x 10 lbf x 12 in the middle pad's force would make.
  for (const MemberPeaks& mp : r.members) EXPECT_LT(mp.max_moment, 1e-6 * 120 * 12);
  // The counter-check: the same total force on the end pads only makes the beam carry the
  // middle mass, with a moment of the order of 11 g x 10 lb x 12 in / 2.
  const Model ends_only = three_mass_beam(12 * 25, 0, 12 * 35, 1e9);
  StructuralSystem s2(ends_only);
  DropProblem p2(s2);
  const DropResult r2 = simulate(p2, {});
  EXPECT_GT(r2.members[0].max_moment, 0.3 * 11 * 10 * 12 / 2);
}

// M37 with Rayleigh damping (2 % at 20 and 400 Hz) and a dashpot between M1 and its wheel.
DropResult run_damped_m37(Integrator integrator, double rtol) {
  LoadedModel l = read_model_file(std::string(DROPGRID_SOURCE_DIR) + "/examples/m37/m37.yaml");
  Model& m = l.model;
  const double w1 = 2 * M_PI * 20, w2 = 2 * M_PI * 400, zeta = 0.02;
  m.damping.alpha = 2 * zeta * w1 * w2 / (w1 + w2);
  m.damping.beta = 2 * zeta / (w1 + w2);
  m.dampers.push_back({m.node_index(1), m.node_index(13), 2.0});
  m.analysis.integrator = integrator;
  m.analysis.rtol = rtol;
  m.analysis.atol = 1e-2 * rtol;
  StructuralSystem s(m);
  DropProblem p(s);
  return simulate(p, {});
}

TEST(Drop, EnergyBalanceClosesWithTheDampingTerm) {
  // The damping work is a substantial part of the energy, and the balance still closes to the
  // integration tolerance. Without damping the balance closes to 1e-6 as well (M37 tests).
  const DropResult r = run_damped_m37(Integrator::bdf, 1e-8);
  ASSERT_TRUE(r.complete) << r.failure;
  const EnergySummary& e = r.energy;
  EXPECT_GT(e.damping, 1e-3 * e.initial);
  EXPECT_LT(e.balance_error, 1e-6);
  const double without_damping = std::abs(e.initial + e.external_work - e.kinetic - e.strain - e.cushion) / e.initial;
  EXPECT_GT(without_damping, 100 * e.balance_error);
}

TEST(Exact, ModelsAboveItsSizeAreRefusedNamingTheLimit) {
  // A 32 x 32 grid has 1024 massed DOFs, above ExactIntegrator::kMaxDofs = 1000: an error on
  // analysis.integrator that names both numbers and what to use instead.
  Model m = make_grid_model({.nx = 32, .ny = 32, .pad_every = 4});
  m.analysis.given = true;
  m.analysis.t_end = 0.01;
  m.analysis.output_interval = 1e-3;
  m.analysis.integrator = Integrator::exact;
  StructuralSystem s(m);
  try {
    DropProblem p(s);
    FAIL() << "accepted";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.key(), "analysis.integrator");
    const std::string what = e.what();
    EXPECT_NE(what.find("1000"), std::string::npos) << what;
    EXPECT_NE(what.find("1024"), std::string::npos) << what;
    EXPECT_NE(what.find("bdf or erk"), std::string::npos) << what;
  }
}

TEST(Exact, DampedM37ClosesItsBalanceToRoundOffAndAgreesWithBdf) {
  // The dashpot couples the modes (the first-order path of PiecePropagator) and Rayleigh's beta
  // acts on the pad-free K*. exact's damping work is H's fall on each piece, bdf's the
  // integral of v' C v as a state: two computations of it, to bdf's accuracy at rtol 1e-10
  // (1e-6 of the work; measured 2e-9). The balance of exact is its round-off.
  const DropResult ex = run_damped_m37(Integrator::exact, 1e-8);
  const DropResult bdf = run_damped_m37(Integrator::bdf, 1e-10);
  ASSERT_TRUE(ex.complete) << ex.failure;
  ASSERT_TRUE(bdf.complete) << bdf.failure;
  EXPECT_LT(ex.energy.balance_error, 1e-12);
  EXPECT_NEAR(ex.energy.damping, bdf.energy.damping, 1e-6 * bdf.energy.damping);
  for (std::size_t p = 0; p < ex.pads.size(); ++p) {
    ASSERT_EQ(ex.pads[p].stop_time.has_value(), bdf.pads[p].stop_time.has_value());
    if (ex.pads[p].stop_time) {
      EXPECT_NEAR(*ex.pads[p].stop_time, *bdf.pads[p].stop_time, 1e-8);
    }
    EXPECT_NEAR(ex.pads[p].max_crush, bdf.pads[p].max_crush, 1e-7 * bdf.pads[p].max_crush);
  }
}

// exact's peaks are the extrema of its solution, located on each step's series (w where v is
// zero, a where the jerk is, member moments where their derivatives are). The peaks of a run
// with the model's rows (every 1e-4 s: 8 steps a row, so its samples alone would miss them) are
// checked against the solution itself at 200,000 instants (a second run's rows every 2e-7 s,
// each from the closed form of the piece, with the member end forces from those
// displacements): no row passes a peak (1e-12 of it: round-off), and every peak is met by the
// rows. Where a peak is a turn of the motion the
// nearest row misses it by (omega dt / 2)² / 2 ~ 1.2e-7 of the fastest mode's amplitude (M5's
// 700 Hz): 1e-6 of the peak. Where it is the value at an event (a jump of the acceleration) the
// nearest row lies up to dt from it, so by up to the change between that row and its
// neighbours. With damping the modes are coupled (the first-order path).
void expect_peaks_are_the_solutions_extrema(Model& m) {
  m.analysis.integrator = Integrator::exact;
  m.analysis.t_end = 0.04;
  m.analysis.output_interval = 1e-4;
  const DropResult r = [&] {
    StructuralSystem s(m);
    DropProblem p(s);
    return simulate(p, {});
  }();
  ASSERT_TRUE(r.complete) << r.failure;
  m.analysis.output_interval = 2e-7;
  StructuralSystem s(m);
  DropProblem p(s);
  const std::size_t nn = m.output_nodes.size(), nm = m.members.size();
  std::vector<std::vector<double>> series(2 * nn + 2 * nm);  // w, a of each node; moment, torque of each member
  DropObserver obs;
  obs.row = [&](double, const std::vector<double>& row) {
    for (std::size_t i = 0; i < nn; ++i) {
      series[2 * i].push_back(row[3 * i]);
      series[2 * i + 1].push_back(row[3 * i + 2] / m.gravity);
    }
  };
  obs.snapshot = [&](const Snapshot& snap) {
    for (std::size_t i = 0; i < nm; ++i) {
      series[2 * nn + 2 * i].push_back(snap.members[i].max_abs_moment());
      series[2 * nn + 2 * i + 1].push_back(snap.members[i].max_abs_torque());
    }
  };
  const DropResult fine = simulate(p, obs);
  ASSERT_TRUE(fine.complete) << fine.failure;
  // The rows' extreme (largest, or smallest with sign -1) and its change to its neighbours.
  auto expect_extremum = [](double peak, const std::vector<double>& x, int sign, const std::string& what) {
    ASSERT_GE(x.size(), 3U);
    std::size_t k = 0;
    for (std::size_t j = 1; j < x.size(); ++j)
      if (sign * x[j] > sign * x[k]) k = j;
    const double change = std::max(k > 0 ? std::abs(x[k] - x[k - 1]) : 0.0, k + 1 < x.size() ? std::abs(x[k + 1] - x[k]) : 0.0);
    const double scale = std::max(std::abs(peak), 1e-30);
    EXPECT_LE(sign * x[k], sign * peak + 1e-12 * scale) << what << ": a row passes the peak";
    EXPECT_NEAR(x[k], peak, 1e-6 * scale + change) << what;
  };
  for (std::size_t i = 0; i < nn; ++i) {
    const std::string id = "node " + std::to_string(r.nodes[i].node_id);
    expect_extremum(r.nodes[i].min_w, series[2 * i], -1, id + " min_w");
    expect_extremum(r.nodes[i].max_w, series[2 * i], 1, id + " max_w");
    expect_extremum(r.nodes[i].min_accel_g, series[2 * i + 1], -1, id + " min_accel_g");
    expect_extremum(r.nodes[i].peak_accel_g, series[2 * i + 1], 1, id + " peak_accel_g");
  }
  for (std::size_t i = 0; i < nm; ++i) {
    const std::string id = "member " + std::to_string(r.members[i].a_id) + "-" + std::to_string(r.members[i].b_id);
    expect_extremum(r.members[i].max_moment, series[2 * nn + 2 * i], 1, id + " moment");
    expect_extremum(r.members[i].max_torque, series[2 * nn + 2 * i + 1], 1, id + " torque");
  }
}

TEST(Exact, PeaksAreTheExtremaOfTheSolution) {
  LoadedModel l = read_model_file(std::string(DROPGRID_SOURCE_DIR) + "/examples/m37/m37.yaml");
  expect_peaks_are_the_solutions_extrema(l.model);
}

TEST(Exact, PeaksAreTheExtremaOfTheSolutionWithCoupledDamping) {
  LoadedModel l = read_model_file(std::string(DROPGRID_SOURCE_DIR) + "/examples/m37/m37.yaml");
  Model& m = l.model;
  const double w1 = 2 * M_PI * 20, w2 = 2 * M_PI * 400, zeta = 0.02;  // as run_damped_m37
  m.damping.alpha = 2 * zeta * w1 * w2 / (w1 + w2);
  m.damping.beta = 2 * zeta / (w1 + w2);
  m.dampers.push_back({m.node_index(1), m.node_index(13), 2.0});
  expect_peaks_are_the_solutions_extrema(m);
}


// The integrators the piecewise closed forms are run with: bdf at the texts' rtol 1e-10 (events
// to 1e-8 s), and exact, whose events are roots of the exact solution to a few ulps (1e-12 s:
// the closed forms' own bisections end within 1e-15 s) and whose balance is its round-off.
struct ClosedFormRun {
  const char* integrator;
  double time_tol, balance_tol;
};
const ClosedFormRun kClosedFormRuns[] = {{"bdf", 1e-8, 1e-8}, {"exact", 1e-12, 1e-12}};

// A model text (which says `integrator: bdf`) with another integrator.
LoadedModel with_integrator(const char* text, const char* integrator, const char* name) {
  std::string t = text;
  const std::string from = "integrator: bdf";
  t.replace(t.find(from), from.size(), std::string("integrator: ") + integrator);
  return read_model_text(t, name);
}

// Runs a model and collects its pad events.
DropResult run_collecting_events(const Model& model, std::vector<PadEvent>& events) {
  StructuralSystem s(model);
  DropProblem p(s);
  DropObserver obs;
  obs.event = [&](const PadEvent& e) { events.push_back(e); };
  return simulate(p, obs);
}

// The single-mass elastic_plastic closed form of SingleMassPiecewiseClosedForm: a 20 lb mass on
// an effective pad stiffness k = 2000 lb/in with a 260 lb plateau, dropped from 18 in.
struct SingleMassEp {
  double t_y, t_s, d_s, c, t_sep, t_rc, t_sep2;
  static SingleMassEp solve() {
    const double g = 386.088, m = 20 / g, k = 2000, F = 260, v0 = std::sqrt(2 * g * 18);
    const double om = std::sqrt(k / m), dst = m * g / k;
    // 1: delta(t) = dst (1 - cos wt) + v0/w sin wt = F / k. Solve by bisection on the rising part.
    auto d1 = [&](double t) { return dst * (1 - std::cos(om * t)) + v0 / om * std::sin(om * t); };
    double lo = 0, hi = 0.5 * M_PI / om;
    for (int i = 0; i < 200; ++i) ((d1(0.5 * (lo + hi)) < F / k) ? lo : hi) = 0.5 * (lo + hi);
    const double t_y = 0.5 * (lo + hi);
    const double v_y = dst * om * std::sin(om * t_y) + v0 * std::cos(om * t_y);
    // 2
    const double a = F / m - g, t_s = t_y + v_y / a, d_s = F / k + v_y * v_y / (2 * a);
    // 3
    const double c = d_s - F / k, amp = F / k - dst;
    const double tau = std::acos(-dst / amp) / om, t_sep = t_s + tau;
    const double u = -amp * om * std::sin(om * tau);  // delta' at separation (< 0: moving up)
    // 4
    const double t_rc = t_sep - 2 * u / g;
    const double t_sep2 = t_rc + 2 * tau;
    return {t_y, t_s, d_s, c, t_sep, t_rc, t_sep2};
  }
};

// The six events of that history, in order, at their times.
void expect_single_mass_ep_events(const std::vector<PadEvent>& events, const SingleMassEp& x, double tol = 1e-8) {
  const std::vector<std::pair<PadState, PadState>> expected = {
      {PadState::free, PadState::elastic},      {PadState::elastic, PadState::crushing},
      {PadState::crushing, PadState::unloaded}, {PadState::unloaded, PadState::free},
      {PadState::free, PadState::unloaded},     {PadState::unloaded, PadState::free}};
  const double times[] = {0.0, x.t_y, x.t_s, x.t_sep, x.t_rc, x.t_sep2};
  ASSERT_EQ(events.size(), expected.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i].from, expected[i].first) << "event " << i;
    EXPECT_EQ(events[i].to, expected[i].second) << "event " << i;
    EXPECT_NEAR(events[i].t, times[i], tol) << "event " << i << " " << pad_state_name(events[i].to);
  }
}

TEST(ElasticPlastic, SingleMassPiecewiseClosedForm) {
  // A 20 lb mass on a pad with k = E A / T = 1500 x 4 / 3 = 2000 lb/in and plateau F = 65 x 4 =
  // 260 lb, dropped at v0 from 18 in. With delta the compression and w = -delta:
  //  1 elastic:  m delta'' = m g - k delta, delta(0) = 0, delta'(0) = v0, until k delta = F;
  //  2 crushing: delta'' = -(F/m - g) until delta' = 0 (stop);
  //  3 unloaded: ke = k, c = delta_s - F/k; oscillation about c + m g / k, amplitude F/k - m g/k;
  //  4 free:     separation at delta = c, flight under gravity;
  //  5 unloaded: recontact when delta comes back to c;
  //  6 free: the elastic line is conservative, so the mass bounces with the same amplitude: phase 3
  //    ran from the lowest point (phase angle 0) to separation (angle w tau); this contact spans
  //    the angles -w tau .. w tau, so it lasts 2 tau.
  // Each phase is solved by hand below; the run must produce exactly these six events, at
  // these times. Tolerance: the integration runs at rtol 1e-10, so 1e-8 s on times of ~0.1 s.
  const char* text = R"(units: ips
nodes: {1: [0, 0]}
masses: [{node: 1, weight: 20}]
cushion_materials:
  foam: {stress: 65, modulus: 1500, densification_strain: 0.9}
cushions: [{node: 1, material: foam, area: 4, thickness: 3}]
drop: {height: 18}
analysis: {t_end: 0.2, output_interval: 1e-3, integrator: bdf, rtol: 1e-10, atol: 1e-12, cushion_law: elastic_plastic}
)";
  const SingleMassEp x = SingleMassEp::solve();
  for (const ClosedFormRun& run : kClosedFormRuns) {
    SCOPED_TRACE(run.integrator);
    const LoadedModel l = with_integrator(text, run.integrator, "ep.yaml");
    std::vector<PadEvent> events;
    const DropResult r = run_collecting_events(l.model, events);
    ASSERT_TRUE(r.complete) << r.failure;
    expect_single_mass_ep_events(events, x, run.time_tol);
    ASSERT_TRUE(r.pads[0].stop_time);
    EXPECT_NEAR(*r.pads[0].stop_time, x.t_s, run.time_tol);
    EXPECT_NEAR(r.pads[0].max_crush, x.d_s, 10 * run.time_tol * x.d_s);
    EXPECT_LT(r.energy.balance_error, run.balance_tol);
    EXPECT_NEAR(r.pads[0].max_crush - x.c, 260.0 / 2000.0, 10 * run.time_tol);  // the permanent set c, from the stop
  }
}

TEST(ElasticPlastic, PadOnMasslessNodeBehindASpring) {
  // The same mass, now on a 6000 lb/in spring whose lower, massless end stands on a pad of
  // stiffness 3000 lb/in (modulus 2250) and the same 260 lb plateau. The massless node is in
  // static equilibrium (spring force = pad force), so the mass sees the two in series:
  // 6000 x 3000 / 9000 = 2000 lb/in, then the plateau; it unloads, separates (spring and pad
  // force reach 0 together) and recontacts exactly like the single mass on a 2000 lb/in pad.
  // This runs the massless path (the pad in the static problem, piece by piece) against the
  // closed form of the massed one.
  const char* text = R"(units: ips
nodes: {1: [0, 0], 2: [0, 0]}
springs: [{nodes: [1, 2], k: 6000}]
masses: [{node: 1, weight: 20}]
cushion_materials:
  foam: {stress: 65, modulus: 2250, densification_strain: 0.9}
cushions: [{node: 2, material: foam, area: 4, thickness: 3}]
drop: {height: 18}
analysis: {t_end: 0.2, output_interval: 1e-3, integrator: bdf, rtol: 1e-10, atol: 1e-12, cushion_law: elastic_plastic}
)";
  for (const ClosedFormRun& run : kClosedFormRuns) {
    SCOPED_TRACE(run.integrator);
    const LoadedModel l = with_integrator(text, run.integrator, "ep_massless.yaml");
    std::vector<PadEvent> events;
    const DropResult r = run_collecting_events(l.model, events);
    ASSERT_TRUE(r.complete) << r.failure;
    expect_single_mass_ep_events(events, SingleMassEp::solve(), run.time_tol);
    EXPECT_LT(r.energy.balance_error, run.balance_tol);
  }
}


// The M37 regression is M37.AgreesWithTheExactPiecewiseSolution (test_m37_exact.cpp): against an
// independent exact solution, not against values dropgrid once wrote.

// Exact solution of a linear two-mass system M x'' + K x = f over one phase (constant K, f):
// modal superposition in y = M^1/2 x; a zero eigenvalue (rigid mode) moves with constant
// acceleration.
struct LinearPhase {
  Eigen::Matrix2d Q;          // eigenvectors of M^-1/2 K M^-1/2
  Eigen::Vector2d lambda, h;  // eigenvalues, modal forces
  Eigen::Vector2d z0, zd0;    // modal initial state
  Eigen::Vector2d m_sqrt;
  LinearPhase(const Eigen::Vector2d& m, const Eigen::Matrix2d& K, const Eigen::Vector2d& f, const Eigen::Vector2d& x0,
              const Eigen::Vector2d& v0) {
    m_sqrt = m.cwiseSqrt();
    const Eigen::Matrix2d A = m_sqrt.cwiseInverse().asDiagonal() * K * m_sqrt.cwiseInverse().asDiagonal();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(A);
    Q = es.eigenvectors();
    lambda = es.eigenvalues();
    h = Q.transpose() * f.cwiseQuotient(m_sqrt);
    z0 = Q.transpose() * x0.cwiseProduct(m_sqrt);
    zd0 = Q.transpose() * v0.cwiseProduct(m_sqrt);
  }
  // Displacements (k = 0) or velocities (k = 1) at time t into the phase.
  Eigen::Vector2d at(double t, int k) const {
    Eigen::Vector2d z;
    for (int i = 0; i < 2; ++i) {
      if (lambda(i) < 1e-9 * lambda.cwiseAbs().maxCoeff()) {
        z(i) = k == 0 ? z0(i) + zd0(i) * t + 0.5 * h(i) * t * t : zd0(i) + h(i) * t;
      } else {
        const double w = std::sqrt(lambda(i)), zs = h(i) / lambda(i);
        z(i) = k == 0 ? zs + (z0(i) - zs) * std::cos(w * t) + zd0(i) / w * std::sin(w * t)
                      : -(z0(i) - zs) * w * std::sin(w * t) + zd0(i) * std::cos(w * t);
      }
    }
    return (Q * z).cwiseQuotient(m_sqrt);
  }
};

// First t in (0, t_max] where g(t) rises through zero (scan, then bisection).
double first_rise(const std::function<double(double)>& g, double t_max, double dt = 1e-6) {
  double a = 0, ga = g(1e-12);
  for (double b = dt; b <= t_max; b += dt) {
    const double gb = g(b);
    if (ga < 0 && gb >= 0) {
      for (int i = 0; i < 100; ++i) {
        const double m = 0.5 * (a + b);
        (g(m) < 0 ? a : b) = m;
      }
      return 0.5 * (a + b);
    }
    a = b;
    ga = gb;
  }
  return std::numeric_limits<double>::infinity();
}

TEST(ElasticPlastic, MassWithSpringMassOnTopPiecewiseExact) {
  // A 20 lb mass on the pad of the single-mass test (k = 2000 lb/in, plateau 325 lb) with a 5 lb
  // mass on a 600 lb/in spring on top. Each phase is a linear two-mass system with constant
  // forces, solved exactly (modal superposition) below; the pad's rules pick the next phase at
  // the first rising root. The expected history is built by that exact solution, independently
  // of the integrator, and the run must reproduce the same events at the same times (1e-8 s:
  // the run's rtol is 1e-10).
  const double g = 386.088, k = 2000, F = 325, ks = 600;
  const Eigen::Vector2d m(20 / g, 5 / g);
  const double v0 = std::sqrt(2 * g * 18);
  enum Phase { elastic, crushing, unloaded, free_flight };
  std::vector<std::pair<double, Phase>> expected;  // phase entered at time t
  Eigen::Vector2d x(0, 0), v(-v0, -v0);
  double t0 = 0, c = 0, ke = k;
  Phase ph = elastic;
  expected.emplace_back(0.0, ph);
  const double t_end = 0.2;
  while (expected.size() < 8) {
    Eigen::Matrix2d K;
    K << ks, -ks, -ks, ks;
    Eigen::Vector2d f(-m(0) * g, -m(1) * g);
    if (ph == elastic || ph == unloaded) {
      K(0, 0) += ke;
      f(0) -= ke * c;
    } else if (ph == crushing) {
      f(0) += F;
    }
    const LinearPhase sol(m, K, f, x, v);
    auto delta = [&](double t) { return -sol.at(t, 0)(0); };
    auto rate = [&](double t) { return -sol.at(t, 1)(0); };
    double t_next = std::numeric_limits<double>::infinity();
    Phase next = ph;
    auto consider = [&](double t, Phase p) {
      if (t < t_next) {
        t_next = t;
        next = p;
      }
    };
    if (ph == elastic || ph == unloaded) {
      consider(first_rise([&](double t) { return ke * (delta(t) - c) - F; }, t_end - t0), crushing);
      consider(first_rise([&](double t) { return c - delta(t); }, t_end - t0), free_flight);
    } else if (ph == crushing) {
      consider(first_rise([&](double t) { return -rate(t); }, t_end - t0), unloaded);
    } else {
      consider(first_rise([&](double t) { return delta(t) - c; }, t_end - t0), unloaded);
    }
    if (!std::isfinite(t_next)) break;
    x = sol.at(t_next, 0);
    v = sol.at(t_next, 1);
    if (ph == crushing && next == unloaded) c = -x(0) - F / ke;  // ke = max(k, plateau slope 0) = k
    t0 += t_next;
    ph = next;
    expected.emplace_back(t0, ph);
  }
  // The sequence the issue asks for: crush, stop (unload), separation, flight, recontact.
  ASSERT_GE(expected.size(), 5u);
  EXPECT_EQ(expected[1].second, crushing);
  EXPECT_EQ(expected[2].second, unloaded);
  EXPECT_EQ(expected[3].second, free_flight);
  EXPECT_EQ(expected[4].second, unloaded);

  const char* text = R"(units: ips
nodes: {1: [0, 0], 2: [0, 0]}
springs: [{nodes: [1, 2], k: 600}]
masses: [{node: 1, weight: 20}, {node: 2, weight: 5}]
cushion_materials:
  foam: {stress: 81.25, modulus: 1500, densification_strain: 0.9}
cushions: [{node: 1, material: foam, area: 4, thickness: 3}]
drop: {height: 18}
analysis: {t_end: 0.2, output_interval: 1e-3, integrator: bdf, rtol: 1e-10, atol: 1e-12, cushion_law: elastic_plastic}
)";
  const PadState state_of[] = {PadState::elastic, PadState::crushing, PadState::unloaded, PadState::free};
  for (const ClosedFormRun& run : kClosedFormRuns) {
    SCOPED_TRACE(run.integrator);
    const LoadedModel l = with_integrator(text, run.integrator, "ep2.yaml");
    std::vector<PadEvent> events;
    const DropResult r = run_collecting_events(l.model, events);
    ASSERT_TRUE(r.complete) << r.failure;
    ASSERT_EQ(events.size(), expected.size());
    for (std::size_t i = 0; i < events.size(); ++i) {
      EXPECT_EQ(events[i].to, state_of[expected[i].second]) << "event " << i;
      // The expected times come from first_rise's scan at 1 us and 100 bisections (to ~1e-16 s).
      EXPECT_NEAR(events[i].t, expected[i].first, run.time_tol) << "event " << i;
    }
    EXPECT_LT(r.energy.balance_error, run.balance_tol);
  }
}


TEST(ElasticPlastic, SofteningCurveOnMasslessNodeIsRejected) {
  // model-format.md: a pad on a massless node must not have a softening envelope.
  const char* text = R"(units: ips
nodes: {1: [0, 0], 2: [0, 0]}
springs: [{nodes: [1, 2], k: 6000}]
masses: [{node: 1, weight: 20}]
cushion_materials:
  foam: {modulus: 2250, curve: [[0, 0], [0.01, 35], [0.03, 27.8], [0.7, 27.8]]}
cushions: [{node: 2, material: foam, area: 4, thickness: 3}]
analysis: {t_end: 0.1, output_interval: 1e-3, cushion_law: elastic_plastic}
)";
  const LoadedModel l = read_model_text(text, "soft.yaml");
  StructuralSystem s(l.model);
  try {
    DropProblem p(s);
    FAIL() << "accepted a softening pad on a massless node";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.key(), "cushions[0].material");
    EXPECT_NE(std::string(e.what()).find("softens"), std::string::npos);
    EXPECT_EQ(l.sources.format(e).rfind("soft.yaml:7:", 0), 0u) << l.sources.format(e);
  }
}


TEST(Events, SimultaneousStopsAreHandledTogether) {
  // Two identical, unconnected masses on identical pads stop at the same instant: both stops are
  // one root, handled together, each reported once (no chattering), at the closed-form time.
  Model m;
  m.units = UnitSystem::ips;
  m.gravity = 386.088;
  m.nodes = {{1, 0, 0}, {2, 10, 0}};
  m.index_nodes();
  for (int i = 0; i < 2; ++i) {
    m.masses.push_back({i, 20 / m.gravity, 0, 0, true});
    Cushion c;
    c.node = i;
    c.force = 247;
    m.cushions.push_back(c);
  }
  const double v0 = std::sqrt(2 * m.gravity * 18), a = 247 / (20 / m.gravity) - m.gravity;
  m.drop = {true, 18.0, -v0};
  m.analysis.given = true;
  m.analysis.t_end = 0.05;
  m.analysis.output_interval = 1e-3;
  m.output_nodes = {0, 1};
  std::vector<PadEvent> events;
  const DropResult r = run_collecting_events(m, events);
  ASSERT_TRUE(r.complete) << r.failure;
  ASSERT_EQ(events.size(), 4u);  // two contacts at 0, two stops
  EXPECT_EQ(events[2].t, events[3].t);
  EXPECT_NE(events[2].node_id, events[3].node_id);
  EXPECT_NEAR(events[2].t, v0 / a, 1e-9 * v0 / a);
}

// Two unconnected 20 lb masses on report pads of 250 and 247 lbf, dropped from 18 in: they
// stop at v0 / a with a = F/m - g, 26.55 ms and 26.90 ms (closed form), 0.35 ms apart.
DropResult two_stops(double window, std::vector<PadEvent>& events, double& t_a, double& t_b) {
  Model m;
  m.units = UnitSystem::ips;
  m.gravity = 386.088;
  m.nodes = {{1, 0, 0}, {2, 10, 0}};
  m.index_nodes();
  const double forces[2] = {250, 247};
  for (int i = 0; i < 2; ++i) {
    m.masses.push_back({i, 20 / m.gravity, 0, 0, true});
    Cushion c;
    c.node = i;
    c.force = forces[i];
    m.cushions.push_back(c);
  }
  const double v0 = std::sqrt(2 * m.gravity * 18);
  t_a = v0 / (250 / (20 / m.gravity) - m.gravity);
  t_b = v0 / (247 / (20 / m.gravity) - m.gravity);
  m.drop = {true, 18.0, -v0};
  m.analysis.given = true;
  m.analysis.t_end = 0.05;
  m.analysis.output_interval = 1e-3;
  m.analysis.event_window = window;
  // A fixed step shorter than the windows: a window that ends inside a step already taken is
  // applied at once (adaptive methods step over this smooth motion in steps of milliseconds).
  m.analysis.integrator = Integrator::rk4;
  m.analysis.h = 1e-5;
  m.output_nodes = {0, 1};
  return run_collecting_events(m, events);
}

TEST(Events, WindowAppliesNearbyStopsTogetherAtItsEnd) {
  // With analysis.event_window = 1 ms (longer than the 0.35 ms between the stops) both stops
  // are applied at the end of the window opened by the first, t_a + 1 ms, with one restart;
  // with 0.1 ms each opens and closes its own window, t_a + 0.1 ms and t_b + 0.1 ms; without a
  // window they are at t_a and t_b exactly. (The restart count includes none for the contacts
  // at t = 0.) Tolerance 1e-9 relative: the window ends are stop times of the integrator, the
  // roots are located to about 1e-12 s.
  for (double window : {0.0, 1e-4, 1e-3}) {
    std::vector<PadEvent> events;
    double t_a = 0, t_b = 0;
    const DropResult r = two_stops(window, events, t_a, t_b);
    ASSERT_TRUE(r.complete) << r.failure;
    ASSERT_EQ(events.size(), 4u) << "window " << window;
    const double first = t_a + window, second = window < t_b - t_a ? t_b + window : first;
    EXPECT_EQ(events[2].node_id, 1);
    EXPECT_NEAR(events[2].t, first, 1e-9 * first) << "window " << window;
    EXPECT_NEAR(events[3].t, second, 1e-9 * second) << "window " << window;
    EXPECT_EQ(r.restarts, window >= t_b - t_a ? 1 : 2) << "window " << window;
    EXPECT_LT(r.energy.balance_error, 1e-8);
    // What the summary reports of the window: both stops delayed, in one group (1 ms: the
    // first waits the whole window, the longest delay) or two (0.1 ms: each waits its own).
    const bool together = window >= t_b - t_a;
    EXPECT_EQ(r.stops_delayed, window > 0 ? 2 : 0) << "window " << window;
    EXPECT_EQ(r.stop_groups, window > 0 ? (together ? 1 : 2) : 0) << "window " << window;
    EXPECT_NEAR(r.largest_stop_delay, window, 1e-9 * (t_b + window)) << "window " << window;
  }
}

TEST(Events, WindowIsReadCheckedAndWrittenBack) {
  // analysis.event_window: default 0, a negative value is an error naming the key, and the
  // model writer writes it back.
  const std::string head = "units: ips\nnodes: {1: [0, 0]}\nmasses: [{node: 1, weight: 20}]\n";
  EXPECT_EQ(read_model_text(head + "analysis: {t_end: 0.01, output_interval: 1e-3}\n").model.analysis.event_window, 0.0);
  const Model m = read_model_text(head + "analysis: {t_end: 0.01, output_interval: 1e-3, event_window: 2.5e-5}\n").model;
  EXPECT_EQ(m.analysis.event_window, 2.5e-5);
  EXPECT_EQ(read_model_text(model_yaml(m)).model.analysis.event_window, 2.5e-5);
  try {
    read_model_text(head + "analysis: {t_end: 0.01, output_interval: 1e-3, event_window: -1}\n", "w.yaml");
    ADD_FAILURE() << "a negative window was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("analysis.event_window"), std::string::npos) << e.what();
  }
}

TEST(Events, HundredsOfPads) {
  // 400 masses of 10 lbf, each on its own report pad of force W (G_i + 1) with G_i spread from 6
  // to 14 (and no members: each node is its own rigid body). Closed form per pad: it decelerates
  // at a_i = G_i g from v0 = sqrt(2 g h), stops at t_i = v0 / a_i having crushed v0² / (2 a_i).
  // 400 stops at 400 distinct times, each a restart. Tolerances: the stop is a root of the
  // velocity, piecewise linear in t, located to the root-finder's precision; the motion is
  // quadratic, which erk's interpolant holds to rounding: 1e-9 relative.
  Model m;
  m.units = UnitSystem::ips;
  m.gravity = standard_gravity(m.units);
  const int n = 400;
  const double weight = 10, h = 18, v0 = std::sqrt(2 * m.gravity * h);
  std::vector<double> G(n);
  for (int i = 0; i < n; ++i) {
    m.nodes.push_back({i + 1, 12.0 * (i % 20), 12.0 * (i / 20)});
    G[static_cast<std::size_t>(i)] = 6 + 8.0 * i / (n - 1);
    m.masses.push_back({i, weight / m.gravity, 0, 0, true});
    Cushion c;
    c.node = i;
    c.force = weight * (G[static_cast<std::size_t>(i)] + 1);
    m.cushions.push_back(c);
  }
  m.index_nodes();
  m.drop = {true, h, -v0};
  m.analysis.given = true;
  m.analysis.t_end = 0.06;  // the last stop: v0 / (6 g) = 0.051 s
  m.analysis.output_interval = 1e-3;
  m.analysis.integrator = Integrator::erk;
  m.output_nodes = {0};
  std::vector<PadEvent> events;
  const DropResult r = run_collecting_events(m, events);
  ASSERT_TRUE(r.complete) << r.failure;
  for (int i = 0; i < n; ++i) {
    const double a = G[static_cast<std::size_t>(i)] * m.gravity;
    const PadSummary& p = r.pads[static_cast<std::size_t>(i)];
    ASSERT_TRUE(p.stop_time) << "pad " << i;
    EXPECT_NEAR(*p.stop_time, v0 / a, 1e-9 * v0 / a) << "pad " << i;
    EXPECT_NEAR(p.max_crush, v0 * v0 / (2 * a), 1e-9 * v0 * v0 / (2 * a)) << "pad " << i;
  }
  EXPECT_EQ(events.size(), 2u * n);  // contact at 0, stop
  EXPECT_GE(r.restarts, n - 1);      // stops closer than the root tolerance may share one
  EXPECT_LT(r.energy.balance_error, 1e-9);
}

TEST(Events, HundredsOfPadsOnAFlexibleGrid) {
  // A 21 x 21 grid with a report pad at every other node (121 pads): every pad starts crushing
  // at impact, and each changes state at most once more; events come in time order and the
  // energy balance closes (the many restarts do not spoil the integration).
  Model m = make_grid_model({.nx = 21, .ny = 21, .pad_every = 2});
  m.analysis.given = true;
  m.analysis.t_end = 0.03;
  m.analysis.output_interval = 1e-3;
  m.analysis.integrator = Integrator::erk;
  m.output_nodes = {0};
  ASSERT_EQ(m.cushions.size(), 121u);
  std::vector<PadEvent> events;
  const DropResult r = run_collecting_events(m, events);
  ASSERT_TRUE(r.complete) << r.failure;
  std::map<int, int> per_pad;
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (i > 0) {
      EXPECT_GE(events[i].t, events[i - 1].t);
    }
    ++per_pad[events[i].node_id];
    if (events[i].t == 0) {
      EXPECT_EQ(events[i].to, PadState::crushing);
    } else {
      EXPECT_EQ(events[i].to, PadState::off);
    }
  }
  EXPECT_EQ(per_pad.size(), 121u);
  for (const auto& [node, count] : per_pad) EXPECT_LE(count, 2) << "node " << node;
  EXPECT_GT(events.size(), 121u + 50u);  // most pads stop within 30 ms
  EXPECT_LT(r.energy.balance_error, 1e-6);
}


TEST(Drop, SolverFailureKeepsTheHistorySoFar) {
  // analysis.max_steps stops the run like any solver failure: not complete, the reason and the
  // time given, the rows up to there delivered.
  const char* text = R"(units: ips
nodes: {1: [0, 0]}
masses: [{node: 1, weight: 20}]
cushions: [{node: 1, force: 247}]
drop: {height: 18}
analysis: {t_end: 0.05, output_interval: 1e-4, integrator: rk4, h: 1e-5, max_steps: 1000}
)";
  const LoadedModel l = read_model_text(text, "fail.yaml");
  StructuralSystem s(l.model);
  DropProblem p(s);
  std::vector<double> times;
  DropObserver obs;
  obs.row = [&](double t, const std::vector<double>&) { times.push_back(t); };
  const DropResult r = simulate(p, obs);
  EXPECT_FALSE(r.complete);
  EXPECT_NE(r.failure.find("max_steps = 1000"), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("at t = 0.01"), std::string::npos) << r.failure;  // 1000 steps of 1e-5 s
  EXPECT_NEAR(r.t_reached, 0.01, 1e-9);
  ASSERT_FALSE(times.empty());
  EXPECT_NEAR(times.back(), 0.01, 1e-9);  // rows up to the failure, none beyond
}

}  // namespace
}  // namespace dropgrid
