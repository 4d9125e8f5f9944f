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

 private:
  // Whether the roots found are stops only, and the window can still be stopped at.
  bool can_wait(const std::vector<int>& found, double t) const;
  void close(std::vector<int>& found);

  const DropProblem& problem_;
  Stepper& integrator_;
  double window_, t_end_;
  std::vector<int> pending_;
  bool has_pending_ = false;
};

}  // namespace dropgrid
