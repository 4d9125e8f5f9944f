// Drop simulation against closed forms, for every integrator.
#include <gtest/gtest.h>

#include <cmath>

#include "core/drop_simulation.hpp"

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
                         ::testing::Values(Integrator::bdf, Integrator::adams, Integrator::erk, Integrator::rk4),
                         [](const auto& info_) { return std::string(integrator_name(info_.param)); });

}  // namespace
}  // namespace dropgrid
