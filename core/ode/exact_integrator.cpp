#include "core/ode/exact_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace dropgrid {

ExactIntegrator::ExactIntegrator(PiecewiseLinearSystem& system, const IntegratorOptions& options, double t0, const Vector& y0)
    : system_(system), options_(options), n_(system.dof_count()), m_(system.mass_diagonal()), c_(system.damping_matrix()),
      damped_(c_.size() > 0 && c_.cwiseAbs().maxCoeff() > 0), damping_index_(system.damping_energy_index()),
      t_stop_(options.t_stop) {
  if (n_ > kMaxDofs)
    throw UsageError("ExactIntegrator: " + std::to_string(n_) + " DOFs, more than kMaxDofs = " + std::to_string(kMaxDofs));
  g_.resize(static_cast<std::size_t>(system.root_count()));
  found_.assign(g_.size(), 0);
  scratch_.resize(system.size());
  reinit(t0, y0);
}

void ExactIntegrator::reinit(double t, const Vector& y) {
  std::vector<double> key = system_.stiffness_key();
  auto it = cache_.find(key);
  if (it == cache_.end()) {
    it = cache_.emplace(std::move(key), std::make_unique<PiecePropagator>(m_, c_, system_.piece_stiffness(), system_.stiffness_scale())).first;
    ++stats_.propagators;
  }
  piece_ = it->second.get();
  trajectory_ = PiecePropagator::Trajectory(*piece_, y.data(), y.data() + n_, system_.piece_force());
  t_piece_ = t;
  y_piece_ = y;
  series_t_ = end_t_ = std::numeric_limits<double>::quiet_NaN();
  t_ = t;
  const double w = piece_->highest_frequency();
  h_ = w > 0 ? 2 * M_PI / (kStepsPerPeriod * w) : options_.max_step > 0 ? options_.max_step : std::numeric_limits<double>::infinity();
  system_.roots(t, y.data(), g_.data());
  // A root function whose value at the restart is round-off (it moves more in the next 1e-9 of
  // a step than its size: the separation of a pad that has just come into contact, +7e-16 at
  // the contact point, random seed 1869; the contact of one that has just separated, -2e-16,
  // seed 606) is judged by its value a little later: where it goes negative it can rise through
  // zero again, and the first trial of the root search lies beyond the round-off. One that is
  // truly above zero stays there.
  const double dt = std::max(1e3 * std::numeric_limits<double>::epsilon() * std::abs(t), 1e-9 * std::min(h_, 1.0));
  std::vector<double> later(g_.size());
  state_at(t + dt, scratch_);
  system_.roots(t + dt, scratch_.data(), later.data());
  for (std::size_t k = 0; k < g_.size(); ++k)
    if (later[k] < 0 && (g_[k] >= 0 || std::abs(g_[k]) < std::abs(later[k] - g_[k]))) g_[k] = later[k];
}

void ExactIntegrator::state_at(double t, Vector& y) const {
  if (t == end_t_) {  // the drop run asks for the step's end again (its rows, peaks, restart)
    y = end_y_;
    return;
  }
  y = y_piece_;
  double work = 0;
  trajectory_.at(t - t_piece_, y.data(), y.data() + n_, damped_ ? &work : nullptr);
  if (damped_ && damping_index_ >= 0) y(damping_index_) += work;
}

void ExactIntegrator::dense(double t, int k, Vector& out) {
  if (k == 0) return state_at(t, out);
  if (k != 1) throw UsageError("ExactIntegrator::dense: k must be 0 or 1");
  state_at(t, scratch_);
  out.resize(scratch_.size());
  system_.rhs(t, scratch_.data(), out.data());  // exact: the solution satisfies the equations
}

bool ExactIntegrator::exact_series(double t0, double t1, int i, const Vector* g, MotionSeries& out) {
  const double tm = 0.5 * (t0 + t1);
  if (tm != series_t_ || piece_ != series_piece_) {
    trajectory_.derivatives(tm - t_piece_, kSeriesOrder, series_d_);
    double factorial = 1;  // the Taylor coefficients: derivative j over j!
    for (int j = 2; j <= kSeriesOrder; ++j) series_d_.col(j) /= (factorial *= j);
    series_t_ = tm;
    series_piece_ = piece_;
  }
  if (g)
    series_row_.noalias() = piece_->modes().transpose() * *g;
  else
    series_row_ = piece_->modes().row(i).transpose();
  out.tm = tm;
  out.c.resize(kSeriesOrder + 1);
  Eigen::Map<Vector>(out.c.data(), kSeriesOrder + 1).noalias() = series_d_.transpose() * series_row_;
  return true;
}

void ExactIntegrator::set_stop_time(double t) { t_stop_ = std::min(t, options_.t_stop); }

double ExactIntegrator::largest_root(double t, const std::vector<std::size_t>& which, Vector& y, std::vector<double>& g) {
  state_at(t, y);
  system_.roots(t, y.data(), g.data());
  double m = -std::numeric_limits<double>::infinity();
  for (std::size_t k : which) m = std::max(m, g[k]);
  return m;
}

double ExactIntegrator::graze(double t0, double t1, const std::vector<double>& g1, std::vector<std::size_t>& grazed) {
  std::vector<std::size_t> below;  // below zero at both ends
  for (std::size_t k = 0; k < g1.size(); ++k)
    if (g_[k] < 0 && g1[k] < 0) below.push_back(k);
  if (below.empty()) return t1;
  const double tm = 0.5 * (t0 + t1);
  std::vector<double> gm(g1.size()), gt(g1.size());
  state_at(tm, scratch_);
  system_.roots(tm, scratch_.data(), gm.data());
  double t_hi = t1;
  for (std::size_t k : below) {
    if (gm[k] >= 0) {
      grazed.push_back(k);
      t_hi = std::min(t_hi, tm);
      continue;
    }
    // The parabola through the three values, on s in [-1, 1]: its top, where it is inside the
    // step and within a tenth of the values' size of zero (the parabola's error over an eighth
    // of a period is ~1/50 of the motion), is looked at more closely.
    const double b = 0.5 * (g1[k] - g_[k]), a = 0.5 * (g1[k] + g_[k]) - gm[k];
    if (!(a < 0)) continue;
    const double s = -b / (2 * a), top = gm[k] - b * b / (4 * a);
    const double size = std::max({std::abs(g_[k]), std::abs(gm[k]), std::abs(g1[k])});
    if (!(std::abs(s) < 1) || top < -0.1 * size) continue;
    // Golden-section search for the largest value on the step.
    const double r = 0.5 * (std::sqrt(5.0) - 1);
    double lo = t0, hi = t1, x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo);
    auto value = [&](double x) {
      state_at(x, scratch_);
      system_.roots(x, scratch_.data(), gt.data());
      return gt[k];
    };
    double f1 = value(x1), f2 = value(x2);
    for (int iter = 0; iter < 60 && hi - lo > 1e-3 * (t1 - t0) && f1 < 0 && f2 < 0; ++iter) {
      if (f1 > f2) {
        hi = x2;
        x2 = x1;
        f2 = f1;
        x1 = hi - r * (hi - lo);
        f1 = value(x1);
      } else {
        lo = x1;
        x1 = x2;
        f1 = f2;
        x2 = lo + r * (hi - lo);
        f2 = value(x2);
      }
    }
    if (f1 >= 0 || f2 >= 0) {
      grazed.push_back(k);
      t_hi = std::min(t_hi, f1 >= 0 ? x1 : x2);
    }
  }
  return t_hi;
}

double ExactIntegrator::locate(double t0, double t1, const std::vector<std::size_t>& crossed, Vector& y, std::vector<double>& g) {
  // Regula falsi (Illinois) on the largest of the crossed root functions, bracketed by
  // [t0, t1], where they are below zero at t0 (g_) and one is at or above it at t1 (g).
  double a = t0, b = t1, ga = -std::numeric_limits<double>::infinity(), gb = ga;
  for (std::size_t k : crossed) {
    ga = std::max(ga, g_[k]);
    gb = std::max(gb, g[k]);
  }
  const double tol = 8 * std::numeric_limits<double>::epsilon() * std::max(std::abs(t0), std::abs(t1));
  Vector ym(y.size());
  std::vector<double> gm_all(g.size());
  int side = 0;
  for (int iter = 0; iter < 200 && b - a > tol; ++iter) {
    double tm = b - gb * (b - a) / (gb - ga);
    if (!(tm > a && tm < b)) tm = 0.5 * (a + b);
    const double gm = largest_root(tm, crossed, ym, gm_all);
    if (gm >= 0) {
      b = tm;
      gb = gm;
      y = ym;
      if (side == -1) ga *= 0.5;
      side = -1;
    } else {
      a = tm;
      ga = gm;
      if (side == 1) gb *= 0.5;
      side = 1;
    }
  }
  system_.roots(b, y.data(), g.data());
  return b;
}

StepResult ExactIntegrator::step(double& t, Vector& y) {
  if (options_.max_steps > 0 && stats_.steps >= options_.max_steps)
    throw SolverError("the run needs more than analysis.max_steps = " + std::to_string(options_.max_steps) + " steps");
  const double t0 = t_;
  double t1 = std::min(t0 + h_, t_stop_);
  if (t_stop_ - t1 < 1e-12 * std::max(1.0, std::abs(t_stop_))) t1 = t_stop_;
  std::vector<double> g(g_.size());
  state_at(t1, y);
  system_.roots(t1, y.data(), g.data());
  ++stats_.steps;
  std::vector<std::size_t> crossed;
  for (std::size_t k = 0; k < g.size(); ++k)
    if (g_[k] < 0 && g[k] >= 0) crossed.push_back(k);
  // The first crossing of them; another function may have crossed before it (the largest of
  // a set crosses where its first member does, but only the set is watched): then the first
  // crossing of the set with those added, until none crossed earlier (the set only grows, so
  // this ends; roots at one instant, as of symmetric pads, are found together).
  while (!crossed.empty()) {
    t1 = locate(t0, t1, crossed, y, g);
    bool more = false;
    for (std::size_t k = 0; k < g.size(); ++k)
      if (g_[k] < 0 && g[k] >= 0 && std::find(crossed.begin(), crossed.end(), k) == crossed.end()) {
        crossed.push_back(k);
        more = true;
      }
    if (!more) break;
  }
  // Grazes before the step's end (or its first root): the step ends at the first of them.
  std::vector<std::size_t> grazed;
  const double t_hi = graze(t0, t1, g, grazed);
  if (!grazed.empty()) {
    state_at(t_hi, y);
    system_.roots(t_hi, y.data(), g.data());
    t1 = locate(t0, t_hi, grazed, y, g);
    crossed = grazed;
  }
  if (crossed.empty()) {
    t_ = t = t1;
    g_ = g;
    end_t_ = t1;
    end_y_ = y;
    std::fill(found_.begin(), found_.end(), 0);
    return t1 >= t_stop_ ? StepResult::stop : StepResult::step;
  }
  // Roots at one instant (symmetric pads) cross within round-off of each other: those that
  // cross within 1e-9 of a step after the first are found with it, at its state.
  const double dt = std::max(64 * std::numeric_limits<double>::epsilon() * std::abs(t1), 1e-9 * std::min(h_, t1 - t0 + h_));
  std::vector<double> just_after(g.size());
  state_at(t1 + dt, scratch_);
  system_.roots(t1 + dt, scratch_.data(), just_after.data());
  for (std::size_t k = 0; k < g.size(); ++k) found_[k] = g_[k] < 0 && (g[k] >= 0 || just_after[k] >= 0) ? 1 : 0;
  g_ = g;
  t_ = t = t1;
  end_t_ = t1;
  end_y_ = y;
  return StepResult::root;
}

}  // namespace dropgrid
