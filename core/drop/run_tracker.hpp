// RunTracker: what a drop run keeps between outputs. It samples the structure (every output
// node, pad and member) at given states, keeps the running peaks of the continuous solution and
// the member end forces and pad values of the last history row, and hands out a Snapshot of the
// whole structure for field output.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "core/drop/drop_problem.hpp"
#include "core/model/member_properties.hpp"
#include "core/ode/stepper.hpp"
#include "elements/grid_member.hpp"

namespace dropgrid {

struct NodePeaks {
  int node_id = 0;
  double peak_accel_g = 0, min_accel_g = 0, min_w = 0, max_w = 0;
  // The same of the history rows through an SAE J211 filter (DropResult::filter_class), where
  // the run's caller filtered them (dropgrid run does).
  std::optional<double> peak_accel_g_filtered, min_accel_g_filtered;
};

struct PadSummary {
  int node_id = 0;
  double max_crush = 0;
  std::optional<double> stop_time;
  bool bottomed = false;
  double energy = 0;      // work the node did on the pad
  double stored = 0;      // of it, elastic energy the pad still holds at the end
  double dissipated = 0;  // energy - stored: crushed away (never negative for a sound law)
};

struct MemberPeaks {
  int a_id = 0, b_id = 0;
  double max_moment = 0, max_torque = 0;
  // Where the section has S (model-format.md, "Frames as they are built"): the largest
  // sqrt(sigma^2 + 3 tau^2) over both ends, sigma = |M| / S, tau = |T| / St (0 without St), and
  // when; with the material's yield stress, the margin yield / max_stress - 1 and the first time
  // the stress reached yield.
  std::optional<double> max_stress{}, max_stress_time{}, margin{}, first_yield_time{};
};

/// Indices of the members that have a margin, smallest margin first (ties in model order).
std::vector<std::size_t> members_by_margin(const std::vector<MemberPeaks>& members);

/// The vertical displacement of every node at the history row where a member end carried the
/// largest bending moment of the run (among the rows: the members' peaks between rows are in
/// MemberPeaks).
struct DeformedShape {
  double t = 0;
  int member = -1;         // model index
  double moment = 0;       // |M| at its end
  std::vector<double> w;   // per node, model order (0 for a node without w)
};

/// The whole structure at one history row, for field output (e.g. a ParaView series). The
/// references are valid during the callback only.
struct Snapshot {
  double t = 0;
  long row = 0;                   // index of the history row, 0 at t = 0
  const Kinematics& kinematics;   // every active DOF, DofMap numbering
  const std::vector<MemberEndForces>& members;  // model order
  const std::vector<double>& pad_force;         // model order
  const std::vector<double>& pad_crush;
};

class RunTracker {
 public:
  explicit RunTracker(DropProblem& problem);

  /// Full sample at the state (y, y'): peaks of output nodes, pads and members; with `row`, the
  /// history row's values are appended to it (history_columns order after t).
  void sample(double t, const double* y, const double* ydot, std::vector<double>* row);
  /// Peaks of the massed output nodes, and the largest crush of pads, inside a step, from their
  /// values at its start (0), middle (m) and end (1).
  void peaks_in_step(const double* y0, const double* yd0, const double* ym, const double* ydm, const double* y1,
                     const double* yd1);
  /// The exact integrator's step (ExactIntegrator::exact_series): q1 holds every massed DOF's
  /// motion over it as a Taylor series about tm (a row each; the massless DOFs' follow,
  /// DropProblem::massless_series, made when first needed). sample_series and
  /// exact_peaks_in_step read it until the next call; q1 must live as long.
  void begin_exact_step(const Eigen::MatrixXd& q1, double tm);
  /// sample() at t inside that step, from its series: every DOF's u, v and a by one Horner pass
  /// (the series holds the motion to round-off over the step).
  void sample_series(double t, std::vector<double>* row);
  /// The peaks inside [t0, t1] of that step from its series. The extrema of w and of a are
  /// located where v and the jerk change sign (at the step's ends and middle, then by regula
  /// falsi), and those of the members' end moments and torques where their own derivatives
  /// do, so the peaks of every output node, the largest crush of every pad and the members'
  /// largest moments are those of the solution itself. Only values that could pass their
  /// running peak inside the step (by their series' bounds) are searched, and there the step's
  /// end too (the drop run samples no plain step end).
  void exact_peaks_in_step(double t0, double t1);
  void on_event(const PadEvent& e);
  /// The structure at the last sample that made a history row.
  Snapshot snapshot(double t, long row) const;
  /// After the sample of the history row at t: keeps the nodes' w when a member end carries a
  /// larger moment than at any row before.
  void note_largest_moment(double t);
  const DeformedShape& largest_moment_shape() const { return shape_; }

  /// Displacements of every active DOF at the last sample.
  const Vector& last_displacements() const { return last_u_; }
  /// The end forces of every member at the last sample with a row.
  const std::vector<MemberEndForces>& end_forces() const { return end_forces_; }
  std::vector<NodePeaks>& nodes() { return nodes_; }
  std::vector<PadSummary>& pads() { return pads_; }
  std::vector<MemberPeaks>& members() { return members_; }

 private:
  void peak(NodePeaks& n, double w, double a);
  // sample() from the kinematics of every DOF.
  void sample_kinematics(double t, const Kinematics& k, std::vector<double>* row);
  void sample_nodes(const Kinematics& k, std::vector<double>* row);
  void sample_pads(const Kinematics& k, std::vector<double>* row);
  // The members' peaks at displacements u; with store, their end forces are kept (snapshots).
  void sample_members(double t, const Vector& u, bool store);
  // Member i's stress from its end moments and torque at time t (members with S only).
  void stress(std::size_t i, double t, double moment_a, double moment_b, double torque);

  DropProblem& p_;
  Eigen::MatrixXd q2_steps_;  // massless displacements at a step's start, middle and end
  const Model& model_;
  const DofMap& dofs_;
  std::vector<const GridMember*> member_elements_;
  std::vector<NodePeaks> nodes_;
  std::vector<PadSummary> pads_;
  std::vector<MemberPeaks> members_;
  Vector last_u_;
  std::vector<StressModuli> member_stress_;  // per member (model order)
  // exact_peaks_in_step's quantities: each output node's w, each pad's w, each member's end
  // moments and torque (-1: none, a node without w or a row of zeros), as the columns of
  // quantity_rows_ over the active DOFs; quantity_series() makes their series over the step
  // (a column each), from the massed DOFs' and, where needed, the massless ones' (one solve).
  std::vector<int> node_q_, pad_q_;
  std::vector<std::array<int, 3>> member_q_;
  SparseMatrix quantity_rows_;
  void quantity_series();
  Eigen::MatrixXd quantity_series_, dof_series_;  // terms x quantities, terms x DOFs
  bool needs_massless_ = false;  // whether a quantity reads a massless DOF
  std::vector<double> powers_;
  Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor> weights_;
  const Eigen::MatrixXd& massless_step_series();
  const Eigen::MatrixXd* q1_series_ = nullptr;
  double series_tm_ = 0;
  Eigen::MatrixXd q2_series_;
  bool q2_made_ = false;
  Kinematics series_kinematics_;               // sample_series's
  const Kinematics* last_kinematics_ = nullptr;  // of the last sample
  std::vector<MemberEndForces> end_forces_;    // at the last sample
  std::vector<double> pad_force_, pad_crush_;  // at the last history row
  bool started_ = false;
  DeformedShape shape_;
};

}  // namespace dropgrid
