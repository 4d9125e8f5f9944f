// EventWindow: analysis.event_window. Pad stops found within the window after a first one wait
// and are applied together at its end (one integrator restart instead of one each); until then
// the pads keep their state. Any other root, or a window that ends inside the step already taken
// (it cannot be stopped at), applies what waits at once. Without a window every root is applied
// where it is found.
#pragma once

#include <vector>

#include "core/drop/drop_problem.hpp"
#include "core/ode/time_integrator.hpp"

namespace dropgrid {

class EventWindow {
 public:
  EventWindow(const DropProblem& problem, Stepper& integrator, double window, double t_end);

  /// The roots to apply at time t after a step that returned r (empty: none), the waiting stops
  /// included when the window ends here; sets the integrator's stop time to the window's end
  /// while stops wait.
  std::vector<int> roots_to_apply(StepResult r, double t);

  /// Stops applied at a window's end instead of where they were found, the windows that held
  /// them (each one restart: delayed - groups restarts were saved), and the largest delay.
  long delayed() const { return delayed_; }
  long groups() const { return groups_; }
  double largest_delay() const { return largest_delay_; }

 private:
  // Whether the roots found are stops only, and the window can still be stopped at.
  bool can_wait(const std::vector<int>& found, double t) const;
  void close(std::vector<int>& found, double t);

  const DropProblem& problem_;
  Stepper& integrator_;
  double window_, t_end_;
  std::vector<int> pending_;
  std::vector<double> found_at_;  // when each pending stop was found
  bool has_pending_ = false;
  long delayed_ = 0, groups_ = 0;
  double largest_delay_ = 0;
};

}  // namespace dropgrid
