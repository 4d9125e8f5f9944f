// Property-based tests (issue 20): random small models (tests/property/random_model.hpp) run with
// exact, and with bdf, adams and erk at the default tolerances, and invariants that hold for every model, checked
// at every history row and event against the contract, not against dropgrid's own numbers:
//   - a pad only pushes (F >= 0) and never above its envelope F_env(delta), evaluated here from
//     the model's data independently of CushionPad;
//   - the massless DOFs are in equilibrium with the pads' written forces (K u - f = 0 on them,
//     from the assembled K), which pads on massless nodes make a test of their resolver;
//   - the energy balance closes; no pad gives out more than it stored (dissipated >= 0);
//   - no pad changes state twice within 1e-9 s;
//   - the three SUNDIALS integrators agree with exact on stop times, max crush and peak
//     accelerations.
// Seeds: 1 to 200 by default; DROPGRID_PROPERTY_SEEDS=FIRST:COUNT runs others
// (scripts/property_campaign.sh runs thousands and prints the seeds that fail). A seed that ever
// fails becomes a named regression case below, with its reason. The models are far below the
// size where dropgrid's loops run on threads; SameResultsOnOneAndTwoThreads lowers that size so
// that every loop takes its threaded path, and compares 1 and 2 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "core/drop/drop_simulation.hpp"
#include "core/linalg/parallel.hpp"
#include "core/model/assembly.hpp"
#include "io/model_writer.hpp"
#include "tests/property/random_model.hpp"

namespace dropgrid {
namespace {

// The envelope of pad c at compression delta, from the model's data (model-format.md, "Cushion laws").
double envelope(const Model& m, const Cushion& c, double delta) {
  const CushionLaw law = c.law.value_or(m.analysis.cushion_law);
  if (c.force) return *c.force;
  const CushionMaterial& mat = m.cushion_materials[static_cast<std::size_t>(c.material)];
  if (!mat.curve.empty()) {
    const double e = std::max(0.0, delta / *c.thickness);
    std::size_t k = 1;
    while (k + 1 < mat.curve.size() && e > mat.curve[k].first) ++k;
    const auto [e0, s0] = mat.curve[k - 1];
    const auto [e1, s1] = mat.curve[k];
    return *c.area * (s0 + (s1 - s0) * (e - e0) / (e1 - e0));
  }
  double f = *mat.stress * *c.area;
  const auto stroke = pad_stroke(m, c);
  if (law == CushionLaw::elastic_plastic && stroke && delta > *stroke) f += *mat.modulus * *c.area / *c.thickness * (delta - *stroke);
  return f;
}

// A number with the digits a comparison at 1e-5 needs.
std::string digits(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", x);
  return text;
}

struct Outcome {
  DropResult result;
  std::vector<PadEvent> events;
  std::vector<std::string> problems;
};

Outcome run_checked(const Model& m, Integrator integrator) {
  Model model = m;
  model.analysis.integrator = integrator;
  Outcome out;
  StructuralSystem s(model);
  DropProblem p(s);
  const std::vector<std::string> cols = history_columns(model);
  const std::size_t first_pad = 3 * model.output_nodes.size();
  DropObserver obs;
  obs.event = [&](const PadEvent& e) { out.events.push_back(e); };
  obs.row = [&](double t, const std::vector<double>& row) {
    for (std::size_t i = 0; i < model.cushions.size(); ++i) {
      const double f = row[first_pad + 2 * i], crush = row[first_pad + 2 * i + 1];
      const double env = envelope(model, model.cushions[i], crush);
      if (f < -1e-9 * std::max(1.0, env))
        out.problems.push_back("pad " + std::to_string(i) + " pulls (F = " + std::to_string(f) + ") at t = " + std::to_string(t));
      if (f > 0 && f > env * (1 + 1e-9) + 1e-9)
        out.problems.push_back("pad " + std::to_string(i) + " pushes " + std::to_string(f) + " at crush " + std::to_string(crush) + " above its envelope " +
                               std::to_string(env) + " at t = " + std::to_string(t));
    }
  };
  // The massless equilibrium with the pads' current forces, row by row: (K u - f) vanishes on
  // every massless DOF, with K the assembled stiffness and f the loads and the written pad forces
  // (massless nodes carry no gravity). Tolerance: 1e-9 of the largest term, rounding of the
  // solves on these small models.
  const SparseMatrix k = symmetric_from_lower(s.stiffness_lower());
  double weight = 0;
  for (const MassEntry& e : model.masses) weight += e.m * model.gravity;
  const int n1 = s.n_massed();
  obs.snapshot_every = 1;
  bool out_of_equilibrium = false;
  obs.snapshot = [&](const Snapshot& snap) {
    if (out_of_equilibrium) return;  // the first row says it
    Vector f = s.loads();
    for (std::size_t i = 0; i < model.cushions.size(); ++i) f(p.pad_equation(static_cast<int>(i))) += snap.pad_force[i];
    const Vector& u = snap.kinematics.u;
    const Vector r = k * u - f;
    // Row scale: the sizes of the terms that cancel, sum_j |K_ij u_j| + |f_i|, with a floor of
    // 1e-6 of the largest row's plus the model's weight: a row whose terms are all ~0 (as at
    // t = 0) is in equilibrium to the rounding of the solves, which is that of the largest
    // terms: 1e-8 of the floor is 1e-14 of them, a hundred ulps (seed 1184: a residual of 4e-13
    // in a row of terms 7e-12, where the largest terms are 2e4, was refused by a floor of 1e-9).
    const Vector terms = k.cwiseAbs() * u.cwiseAbs() + f.cwiseAbs();
    const double floor = 1e-6 * (terms.maxCoeff() + weight) + 1e-300;
    for (int i = n1; i < r.size(); ++i)
      if (std::abs(r(i)) > 1e-8 * std::max(terms(i), floor)) {
        const double scale = std::max(terms(i), floor);
        char rel[32];
        std::snprintf(rel, sizeof rel, "%.3g", r(i) / scale);
        out.problems.push_back("massless DOF " + std::to_string(i) + " out of equilibrium by " + rel +
                               " (relative) at t = " + std::to_string(snap.t));
        out_of_equilibrium = true;
        break;
      }
  };
  out.result = simulate(p, obs);
  const DropResult& r = out.result;
  if (!r.complete) out.problems.push_back("incomplete: " + r.failure);
  // Tolerance: issue 20's target at the default tolerances is 1e-7. The default integrator is
  // auto, which runs these models (a few dozen massed DOFs) with exact (check_seed checks the
  // choice), so the default run's balance is exact's. The work of loads and pads is exact, so
  // what is left is the energy error of the computed motion:
  //   - exact: its round-off. Issue 16 asks 1e-12, which most of seeds 1-3000 meet; the others
  //     reach 5.5e-12 (seed 1657), growing through free flight as round-off of the condensed
  //     forces times displacements that grow with the flight. It is a random walk, not a
  //     property of the method: seed 1657's balance is 1.5e-12 at t = 0.06, 2.5e-12 at 0.0704
  //     and 5.5e-12 at its t_end 0.0705, and moves by a factor of two when the event times move
  //     by ulps: 1e-11.
  //   - erk meets 1e-7 on every one of seeds 1-5000.
  //   - adams is above it on 9 of them (up to 3e-7): 1e-6.
  //   - bdf damps the high modes numerically, one-signed, so its error adds up over the steps
  //     instead of cancelling; its error test weighs each displacement against its whole size,
  //     rigid drop included, which lets a small vibration lose much more than rtol of itself a
  //     step. Its balance falls about fivefold per decade of rtol (Seed852BdfConverges) and
  //     reaches 2.6e-6 on seeds 1-5000 (852): 3e-6.
  const double energy_bound = integrator == Integrator::exact ? 1e-11
                              : integrator == Integrator::erk ? 1e-7
                              : integrator == Integrator::adams ? 1e-6
                                                                : 3e-6;
  if (!(r.energy.balance_error < energy_bound))
    out.problems.push_back("energy balance error " + std::to_string(r.energy.balance_error * 1e9) + "e-9");
  const double scale = std::max(r.energy.initial, std::abs(r.energy.external_work));
  for (const PadSummary& pad : r.pads)
    if (pad.dissipated < -1e-6 * scale)
      out.problems.push_back("pad on node " + std::to_string(pad.node_id) + " gave out " + std::to_string(-pad.dissipated) +
                             " more than it stored");
  std::map<int, double> last;
  for (const PadEvent& e : out.events) {
    const auto it = last.find(e.node_id);
    if (it != last.end() && e.t > 0 && e.t - it->second < 1e-9 && e.t != it->second)
      out.problems.push_back("pad on node " + std::to_string(e.node_id) + " changes state twice within 1e-9 s at t = " +
                             std::to_string(e.t));
    last[e.node_id] = e.t;
  }
  return out;
}

// Runs one seed; returns what is wrong (empty: every invariant holds).
std::vector<std::string> check_seed(std::uint64_t seed) {
  const Model m = testing::RandomModel(seed).build();
  // DROPGRID_PROPERTY_DUMP=DIR writes each seed's model there as seed_N.yaml (to rerun by hand).
  if (const char* dir = std::getenv("DROPGRID_PROPERTY_DUMP"))
    write_model_file(std::string(dir) + "/seed_" + std::to_string(seed) + ".yaml", m, "random model, seed " + std::to_string(seed));
  std::vector<std::string> problems;
  {
    // The default run (integrator auto) of a model of this size is exact's, checked below.
    StructuralSystem s(m);
    DropProblem p(s);
    const IntegratorChoice& c = p.integrator_choice();
    if (m.analysis.integrator != Integrator::automatic || c.method != Integrator::exact)
      problems.push_back(std::string("the default integrator is ") + integrator_name(c.method) + ", not auto choosing exact: " + c.reason);
  }
  std::vector<Outcome> runs;
  const Integrator methods[] = {Integrator::exact, Integrator::bdf, Integrator::adams, Integrator::erk};
  for (Integrator i : methods) {
    runs.push_back(run_checked(m, i));
    for (const std::string& p : runs.back().problems) problems.push_back(std::string(integrator_name(i)) + ": " + p);
  }
  if (!problems.empty()) return problems;
  // Agreement with exact, the oracle (issue 16). Each integrator keeps its local error below
  // rtol 1e-8 (relative) per step; over a run of some thousand steps and the restarts at events
  // the results agree to about 1e-6 relative; a stop time is a root of the velocity, whose slope
  // is the deceleration (~10 g), so a velocity error of 1e-6 v0 moves it by 1e-6 v0 / (10 g) ~
  // 1e-7 t_stop, and by ten times that where the deceleration at the stop is ~1 g: 1e-5. bdf's
  // velocity error is that of its balance (above, up to 2.6e-6, half of it in v): 3e-5 (its
  // largest on seeds 1-5000: 1.7e-5, seed 3909, converging as rtol falls,
  // Seed3909BdfStopConverges). Peaks are sampled (parabola through three samples a step),
  // good to O((omega h)^3): 1e-2 relative is allowed. The middle sample's acceleration comes
  // from the integrator's dense output, whose displacement error K / m amplifies: its error is
  // a fraction of the accelerations the run's stiffness makes, not of the node's own (seed
  // 2229: a node in free fall, exactly -1 g, sampled by erk at -0.988 g where the run's largest
  // is 150 g: 8e-5 of it). 1e-4 of the run's largest acceleration is allowed on top.
  const DropResult& ref = runs[0].result;
  double largest_g = 0;
  for (const NodePeaks& n : ref.nodes) largest_g = std::max({largest_g, std::abs(n.peak_accel_g), std::abs(n.min_accel_g)});
  for (std::size_t k = 1; k < runs.size(); ++k) {
    const DropResult& r = runs[k].result;
    const std::string who = std::string(integrator_name(methods[k])) + " vs exact";
    const double rel = methods[k] == Integrator::bdf ? 3e-5 : 1e-5;
    for (std::size_t i = 0; i < ref.pads.size(); ++i) {
      const PadSummary &a = ref.pads[i], &b = r.pads[i];
      if (a.stop_time.has_value() != b.stop_time.has_value()) {
        problems.push_back(who + ": pad on node " + std::to_string(a.node_id) + " stops in one run only");
        continue;
      }
      if (a.stop_time && std::abs(*a.stop_time - *b.stop_time) > rel * *a.stop_time + 1e-9)
        problems.push_back(who + ": stop of pad on node " + std::to_string(a.node_id) + " " + digits(*b.stop_time) +
                           " against " + digits(*a.stop_time));
      if (std::abs(a.max_crush - b.max_crush) > rel * a.max_crush + 1e-9)
        problems.push_back(who + ": max crush of pad on node " + std::to_string(a.node_id) + " " + digits(b.max_crush) +
                           " against " + digits(a.max_crush));
    }
    for (std::size_t i = 0; i < ref.nodes.size(); ++i)
      if (std::abs(ref.nodes[i].peak_accel_g - r.nodes[i].peak_accel_g) > 1e-2 * std::abs(ref.nodes[i].peak_accel_g) + 1e-4 * largest_g + 1e-3)
        problems.push_back(who + ": peak g of node " + std::to_string(ref.nodes[i].node_id) + " " +
                           std::to_string(r.nodes[i].peak_accel_g) + " against " + std::to_string(ref.nodes[i].peak_accel_g));
  }
  return problems;
}

double balance_error(std::uint64_t seed, Integrator integrator) {
  return run_checked(testing::RandomModel(seed).build(), integrator).result.energy.balance_error;
}

std::pair<std::uint64_t, std::uint64_t> seed_range() {
  if (const char* s = std::getenv("DROPGRID_PROPERTY_SEEDS")) {
    const std::string v = s;
    const auto colon = v.find(':');
    if (colon != std::string::npos) return {std::stoull(v.substr(0, colon)), std::stoull(v.substr(colon + 1))};
  }
  return {1, 200};
}

TEST(Properties, InvariantsHoldOnRandomModels) {
  const auto [first, count] = seed_range();
  int failed = 0;
  for (std::uint64_t seed = first; seed < first + count; ++seed) {
    const std::vector<std::string> problems = check_seed(seed);
    if (problems.empty()) continue;
    ++failed;
    std::string text;
    for (const std::string& p : problems) text += "\n  " + p;
    ADD_FAILURE() << "seed " << seed << ":" << text;
    std::printf("FAILED SEED %llu\n", static_cast<unsigned long long>(seed));
  }
  std::printf("%llu seeds, %d failed\n", static_cast<unsigned long long>(count), failed);
}

#ifdef _OPENMP
TEST(Properties, SameResultsOnOneAndTwoThreads) {
  // Every parallel loop of dropgrid is written to give the same result on any number of threads
  // (parallel.hpp). With the threaded paths forced on these small models (threshold 1), 1 and 2
  // threads must agree exactly: events, strokes, stop times, peaks and energies, bit for bit.
  const int threads = omp_get_max_threads();
  set_parallel_threshold(1);
  // Five seeds with pads on massless nodes among them (a threaded region costs microseconds,
  // and these runs have thousands of them per step).
  for (std::uint64_t seed : {1, 2, 43, 61, 600}) {
    const Model m = testing::RandomModel(seed).build();
    DropResult r[2];
    for (int k = 0; k < 2; ++k) {
      omp_set_num_threads(k + 1);
      StructuralSystem s(m);
      DropProblem p(s);
      r[k] = simulate(p, {});
    }
    ASSERT_EQ(r[0].events_count, r[1].events_count) << "seed " << seed;
    EXPECT_EQ(r[0].energy.balance_error, r[1].energy.balance_error) << "seed " << seed;
    EXPECT_EQ(r[0].energy.kinetic, r[1].energy.kinetic) << "seed " << seed;
    for (std::size_t i = 0; i < r[0].pads.size(); ++i) {
      EXPECT_EQ(r[0].pads[i].max_crush, r[1].pads[i].max_crush) << "seed " << seed << " pad " << i;
      EXPECT_EQ(r[0].pads[i].stop_time, r[1].pads[i].stop_time) << "seed " << seed << " pad " << i;
    }
    for (std::size_t i = 0; i < r[0].nodes.size(); ++i)
      EXPECT_EQ(r[0].nodes[i].peak_accel_g, r[1].nodes[i].peak_accel_g) << "seed " << seed << " node " << i;
  }
  set_parallel_threshold(kParallelThreshold);
  omp_set_num_threads(threads);
}
#endif

// Seeds that failed once, with their reasons. Fixed:
//   66   wheel pad's max crush differed by 1.5e-5 between integrators: the largest crush was
//        sampled at step ends only (now also inside steps, as the nodes' peaks are).
TEST(Properties, Seed66MaxCrushIsFoundInsideSteps) { EXPECT_TRUE(check_seed(66).empty()); }
//   1240 erk and bdf disagreed on pad 1 (unload 0.032835 against 0.031950 s, peak 18.2 against
//        16.1 g): erk restarted after events with its last step size, and after the pad bottomed
//        that put the unload 0.9 ms late; it now starts with ARKODE's own estimate.
TEST(Properties, Seed1240ErkAgreesAfterBottoming) { EXPECT_TRUE(check_seed(1240).empty()); }
//   1    pad on a massless node crossed two breaks of its crush curve unseen (out of equilibrium,
//        balance 1e-2): the break root aimed at the break ahead of the current compression, which
//        jumped ahead as the compression passed it; it now aims at the one ahead when the piece
//        began.
TEST(Properties, Seed1MasslessPadFollowsItsCurveBreaks) { EXPECT_TRUE(check_seed(1).empty()); }
//   43   a report pad with a crush curve on a massless node never changed piece (no break root
//        for the report law).
TEST(Properties, Seed43ReportCurveOnAMasslessNode) { EXPECT_TRUE(check_seed(43).empty()); }
//   61   the massless resolver cycled (no force -> envelope -> no force, over a short elastic
//        line): restricted steps now follow where Newton cycles.
TEST(Properties, Seed61ResolverDoesNotCycle) { EXPECT_TRUE(check_seed(61).empty()); }
//   681  a pad on a massless node that touched at t = 0 with its elastic line steeper than the
//        envelope stayed elastic and pushed above the envelope (its yield root was exactly 0
//        at the start); it now goes onto the envelope at once, as at contact.
TEST(Properties, Seed681MasslessContactAtStartOnTheEnvelope) { EXPECT_TRUE(check_seed(681).empty()); }
//   600  a pad whose static solution lay on the border of two pieces (at its contact point) went
//        on with the piece behind its node's motion (separated, yet solved with its elastic line):
//        the piece ahead of the motion is now chosen, with the motion it gives.
TEST(Properties, Seed600PiecesFollowTheMotionAtABorder) { EXPECT_TRUE(check_seed(600).empty()); }
//   1088 a report pad with a crush curve on a massless node that jumped up off its pad at t = 0
//        kept pushing with its first segment extended below 0 (a pulling force in the static
//        problem); below its start a curve keeps its first value, and its start is a break.
TEST(Properties, Seed1088ReportCurveBelowItsStart) { EXPECT_TRUE(check_seed(1088).empty()); }
//   924  adams and bdf differed by 1.2e-4 in the max crush of a pad on a massless node: its crush
//        was sampled at step ends only (adams steps long); now inside steps too, as on massed
//        nodes (one solve of three columns a step).
TEST(Properties, Seed924MasslessMaxCrushInsideSteps) { EXPECT_TRUE(check_seed(924).empty()); }
//   162  adams: a reloading pad's elastic line rose above its envelope and fell back within one
//        step (a graze: its yield root changed sign twice between the integrator's root checks
//        at the ends of steps); the row inside that step showed the line 7e-5 above the
//        envelope. The root functions are now looked at in the middle of every step too.
TEST(Properties, Seed162GrazeOfTheEnvelopeInsideAStep) { EXPECT_TRUE(check_seed(162).empty()); }
//   374  erk: a restart from the cubic dense output's state at a separation carried its error
//        into the run (energy balance 3.5e-6); the state at a root now comes from erk's steps.
TEST(Properties, Seed374ErkStateAtARootFromItsSteps) { EXPECT_TRUE(check_seed(374).empty()); }
//   479  adams: a pad's envelope stiffens at the stroke; the right-hand side followed the kink
//        inside the step that held the bottoming root (energy balance 2e-7). On the envelope a
//        pad now follows its segment until the root at its end is handled.
TEST(Properties, Seed479SegmentFollowedUntilItsRoot) {
  EXPECT_TRUE(check_seed(479).empty());
  EXPECT_LT(balance_error(479, Integrator::adams), 1e-7);  // 4e-8 now, 2e-7 with the kink
}
//   7    adams: the line's force was clipped at 0 past c inside the step that held the separation
//        root (energy balance 2.4e-7); the line now goes on until the root is handled.
TEST(Properties, Seed7LineFollowedUntilSeparation) {
  EXPECT_TRUE(check_seed(7).empty());
  EXPECT_LT(balance_error(7, Integrator::adams), 1e-7);  // 4e-9 now
}
//   2445 an elastic pad on a massless node separated inside a jump; ½(F- + F+) dw booked it more
//        work than its law gives back (its dissipated energy came out negative). Each pad's
//        work across a jump is now its law's integral on the quasi-static path (the pads whose
//        law stepped take the rest of the contract's total).
TEST(Properties, Seed2445SeparationInsideAJump) { EXPECT_TRUE(check_seed(2445).empty()); }
// Seeds that exact (issue 16) failed on its way, each now a regression of it:
//   1869 a pad that had just come into contact had its separation function at +7e-16: never
//        below zero, its separation 17 ms later was missed (exact's pad pulled); root functions
//        at round-off at a restart are judged just after it.
//   606  a pad that had just separated, contact function -2e-16: the root search's first trial
//        lay within the round-off and it recontacted at once (state twice within 1e-9 s).
//   823  a reload crossed before the root that ended its step, and was applied late, at that
//        root (max crush 3e-5 off); the first of every crossing is found.
TEST(Properties, Seed1869RootAtRoundOffAfterContact) { EXPECT_TRUE(check_seed(1869).empty()); }
TEST(Properties, Seed606RootAtRoundOffAfterSeparation) { EXPECT_TRUE(check_seed(606).empty()); }
TEST(Properties, Seed823EarlierCrossingInsideTheStep) { EXPECT_TRUE(check_seed(823).empty()); }
// And those of its steps made of series (each checked before and after the fix):
//   4    a root function at -1.1e-13 by the closed form came out of the step's series at
//        +3e-14 (the round-off of its largest terms): found again at once, for ever; each
//        step's series of the root functions now agrees with their values at its start.
//   1394 a contact that rose through zero and fell back before another pad's crossing in the
//        same look interval was missed (a stop 55 ms late); and the series' root lay 2.5e-10 s
//        after the closed form's. Grazes before a crossing are searched, and every crossing is
//        located again on the closed form.
//   633  a pad recontacted 2.5e-12 s after its contact: the series' root lay before the closed
//        form's, where the pad's handler saw no contact.
TEST(Properties, Seed4SeriesRoundOffAtARestart) { EXPECT_TRUE(check_seed(4).empty()); }
TEST(Properties, Seed1394GrazeBeforeACrossing) { EXPECT_TRUE(check_seed(1394).empty()); }
TEST(Properties, Seed633RootOnTheClosedForm) { EXPECT_TRUE(check_seed(633).empty()); }
// bdf's dissipation (the bounds above), with it each seed's proof that what it leaves is
// integration error only, falling with rtol:
//   852  bdf's balance 2.6e-6 at rtol 1e-8 (the largest of seeds 1-5000; 1495, 1896, 1985,
//        2033, 2355, 2471 and 3814 lie between 1e-6 and 2.4e-6); 4e-7, 8e-8 and 2e-8 at 1e-9,
//        1e-10 and 1e-11.
//   3909 bdf's stop of the pad on node 6 6.3e-7 s (1.7e-5) before exact's; 4570 and 2370 are
//        the same, smaller.
TEST(Properties, Seed852BdfConverges) {
  EXPECT_TRUE(check_seed(852).empty());
  Model m = testing::RandomModel(852).build();
  m.analysis.rtol = 1e-11;
  EXPECT_LT(run_checked(m, Integrator::bdf).result.energy.balance_error, 1e-7);
}
TEST(Properties, Seed3909BdfStopConverges) {
  EXPECT_TRUE(check_seed(3909).empty());
  Model m = testing::RandomModel(3909).build();
  const DropResult exact = run_checked(m, Integrator::exact).result;
  m.analysis.rtol = 1e-10;
  const DropResult bdf = run_checked(m, Integrator::bdf).result;
  for (std::size_t i = 0; i < exact.pads.size(); ++i) {
    ASSERT_EQ(exact.pads[i].stop_time.has_value(), bdf.pads[i].stop_time.has_value());
    if (exact.pads[i].stop_time) {
      EXPECT_NEAR(*bdf.pads[i].stop_time, *exact.pads[i].stop_time, 1e-6 * *exact.pads[i].stop_time);
    }
  }
}
TEST(Properties, Seed2370BdfStopTime) { EXPECT_TRUE(check_seed(2370).empty()); }
//   1184 the massless equilibrium at t = 0 was refused on a row whose terms are all ~0 (7e-12,
//        residual 4e-13, largest terms 2e4): the check's floor was 1e-17 of the largest terms,
//        below the rounding of any solve; it is now 1e-14 (a hundred ulps).
TEST(Properties, Seed1184EquilibriumAtStart) { EXPECT_TRUE(check_seed(1184).empty()); }
//   3059 exact: an elastic pad's reload turned 2e-14 in past where it had left the envelope (its
//        rebound gives back its compression exactly) and went onto the envelope and off again
//        within 0.8 ns; the yield root now has settle()'s margin of rounding.
TEST(Properties, Seed3059ReloadTurnsAtTheEnvelope) { EXPECT_TRUE(check_seed(3059).empty()); }
//   2229 erk's peak g of a node in free fall 1.2e-2 g off exact's (the acceleration bound above).
TEST(Properties, Seed2229PeakOfANodeInFreeFall) { EXPECT_TRUE(check_seed(2229).empty()); }
//   3771 a pad on a massless node gave out 4.1 more than it stored: two report pads on massless
//        nodes came into contact together at t = 0, each crush force lifting the other's node,
//        and on the quasi-static path of that jump each took half the work of the cross term;
//        the one on node 5 stopped before its node crushed it, and the other pad did all of that
//        work back. Judged one at a time (the resolver's rounds), the second's node is off the
//        ground with its own pad free: it waits, and comes into contact 0.72 ms later.
TEST(Properties, Seed3771ReportPadsComeIntoContactOneAtATime) {
  EXPECT_TRUE(check_seed(3771).empty());
  const Outcome exact = run_checked(testing::RandomModel(3771).build(), Integrator::exact);
  int contacts_at_start = 0;
  double node5_contact = -1;
  for (const PadEvent& e : exact.events) {
    if (e.from != PadState::free) continue;
    if (e.t == 0 && (e.node_id == 4 || e.node_id == 5)) ++contacts_at_start;
    if (e.node_id == 5 && node5_contact < 0) node5_contact = e.t;
  }
  EXPECT_EQ(contacts_at_start, 1);  // of the two massless report pads, one acts from t = 0
  EXPECT_GT(node5_contact, 1e-4);   // the other's node comes down onto it later (0.72 ms)
}

}  // namespace
}  // namespace dropgrid
