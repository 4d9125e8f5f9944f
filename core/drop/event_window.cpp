#include "core/drop/event_window.hpp"

#include <algorithm>

namespace dropgrid {

EventWindow::EventWindow(const DropProblem& problem, Stepper& integrator, double window, double t_end)
    : problem_(problem), integrator_(integrator), window_(window), t_end_(t_end),
      pending_(static_cast<std::size_t>(problem.root_count()), 0), found_at_(pending_.size(), 0.0) {}

bool EventWindow::can_wait(const std::vector<int>& found, double t) const {
  bool stops = false, other = false;
  for (std::size_t k = 0; k < found.size(); ++k)
    if (found[k] > 0) (problem_.stop_root(static_cast<int>(k)) ? stops : other) = true;
  return stops && !other && (has_pending_ || t + window_ > integrator_.internal_time());
}

void EventWindow::close(std::vector<int>& found, double t) {
  for (std::size_t k = 0; k < found.size(); ++k) {
    if (!pending_[k]) continue;
    ++delayed_;
    largest_delay_ = std::max(largest_delay_, t - found_at_[k]);
    found[k] = std::max(found[k], pending_[k]);
  }
  ++groups_;
  std::fill(pending_.begin(), pending_.end(), 0);
  has_pending_ = false;
  integrator_.set_stop_time(t_end_);
}

std::vector<int> EventWindow::roots_to_apply(StepResult r, double t) {
  std::vector<int> found;
  if (r == StepResult::root) {
    found = integrator_.roots_found();
    if (window_ > 0 && can_wait(found, t)) {
      for (std::size_t k = 0; k < found.size(); ++k)
        if (found[k] > 0 && !pending_[k]) {
          pending_[k] = 1;
          found_at_[k] = t;
        }
      if (!has_pending_) integrator_.set_stop_time(t + window_);
      has_pending_ = true;
      return {};
    }
  } else if (r == StepResult::stop && has_pending_) {
    found.assign(pending_.size(), 0);  // the window ends here
  }
  if (!found.empty() && has_pending_) close(found, t);
  return found;
}

}  // namespace dropgrid
