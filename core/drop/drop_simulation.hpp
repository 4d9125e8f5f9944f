// simulate(): the drop run. Integrates a DropProblem from impact to t_end, writes history rows
// at exact multiples of the output interval (dense output inside the step that contains them),
// restarts the integrator at every pad event (grouped by the EventWindow when analysis asks),
// and tracks the peaks of the continuous solution (RunTracker: every step end, its midpoint,
// every output row and every event instant).
//
// A solver failure does not throw: the result says `complete = false`, with the time reached and
// the reason, and the history stays as far as it got. So do a state that is no longer finite
// (NaN or infinite), a stop the observer asks for (an interrupt), and an energy balance error
// above kEnergyFailure at the end (the motion was not resolved); above kEnergyWarning the run is
// complete with a warning. Settings that cannot give a solution (rk4 beyond its stability
// limit: core/drop/integration_limits.hpp) throw ModelError before the run starts.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/drop/drop_problem.hpp"
#include "core/drop/run_tracker.hpp"
#include "core/ode/time_integrator.hpp"

namespace dropgrid {

struct EnergySummary {
  double initial = 0, kinetic = 0, strain = 0, external_work = 0, cushion = 0, damping = 0, balance_error = 0;
  double cushion_stored = 0, cushion_dissipated = 0;  // cushion = stored + dissipated
};

/// Energy balance errors (relative to the initial energy) that make a run suspect, and wrong.
/// Every integrator at its default tolerance closes the examples and the property tests' random
/// models to below 1e-5; exact closes them to round-off.
inline constexpr double kEnergyWarning = 1e-4;
inline constexpr double kEnergyFailure = 1e-2;

struct DropResult {
  bool complete = true;
  bool interrupted = false;  // stopped because the observer asked (not complete either)
  std::string failure;  // reason when not complete
  std::vector<std::string> warnings;  // a complete run's doubts (energy balance)
  double t_reached = 0;
  IntegratorStats stats;
  IntegratorChoice integrator;  // the one the run used, and with auto why
  std::size_t events_count = 0;
  long restarts = 0;  // integrator restarts, one per root found (simultaneous changes count once)
  // analysis.event_window: the pad stops applied at a window's end rather than where found,
  // the windows that held them, and the largest delay (s).
  long stops_delayed = 0, stop_groups = 0;
  double largest_stop_delay = 0;
  double wall_time_s = 0;
  std::vector<NodePeaks> nodes;     // output nodes
  int filter_class = 0;             // the CFC of nodes' filtered peaks; 0: none
  std::string filter_note;          // why they are missing, when filter_class is set
  std::vector<PadSummary> pads;     // model order
  std::vector<MemberPeaks> members;  // model order
  DeformedShape largest_moment_shape;  // member -1: no member carried a moment
  EnergySummary energy;
};

/// Receives the run as it goes (history rows and events), e.g. to stream them to files.
struct DropObserver {
  std::function<void(double t, const std::vector<double>& row)> row;  // values in history_columns order
  std::function<void(const PadEvent&)> event;
  std::function<void(double t, const EnergySummary&)> energy;
  /// At every history row: the model's output_members' end forces, in member_columns order.
  std::function<void(double t, const std::vector<double>&)> members;  // at every history row: the terms at t (costs a K product)
  std::function<void(double t, long steps)> step;  // after every integrator step (e.g. a progress bar)
  std::function<bool()> stop;  // polled after every step: true stops the run (an interrupt)
  std::function<void(const Snapshot&)> snapshot;  // at history rows k with k % snapshot_every == 0
  long snapshot_every = 1;
};

/// Column names of a history row after `t`: w_, v_, a_ per output node, then per pad
/// cushion_force_ and cushion_crush_, then with output.rotations rx_, ry_ per output node
/// (radians; 0 for a rotation the model does not have).
std::vector<std::string> history_columns(const Model& model);

/// Columns of the member history after t: per output member A-B (node ids) moment_a_A_B and
/// moment_b_A_B (bending at each end, force x length) and torque_A_B (at end a).
std::vector<std::string> member_columns(const Model& model);

DropResult simulate(DropProblem& problem, const DropObserver& observer);

}  // namespace dropgrid
