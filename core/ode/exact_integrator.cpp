#include "core/ode/exact_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "core/linalg/small_product.hpp"
#include "core/ode/regula_falsi.hpp"

namespace dropgrid {

ExactIntegrator::ExactIntegrator(PiecewiseLinearSystem& system, const IntegratorOptions& options, double t0, const Vector& y0)
    : system_(system), options_(options), n_(system.dof_count()), m_(system.mass_diagonal()), c_(system.damping_matrix()),
      damped_(c_.size() > 0 && c_.cwiseAbs().maxCoeff() > 0), damping_index_(system.damping_energy_index()),
      t_stop_(options.t_stop) {
  if (n_ > kMaxDofs)
    throw UsageError("ExactIntegrator: " + std::to_string(n_) + " DOFs, more than kMaxDofs = " + std::to_string(kMaxDofs));
  g_.resize(static_cast<std::size_t>(system.root_count()));
  found_.assign(g_.size(), 0);
  scratch_g_.resize(g_.size());
  offset_.assign(g_.size(), 0.0);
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
  series_piece_ = nullptr;
  end_t_ = std::numeric_limits<double>::quiet_NaN();
  t_ = t;
  const double w = piece_->highest_frequency();
  h_ = w > 0 ? 2 * M_PI / (kStepsPerPeriod * w) : options_.max_step > 0 ? options_.max_step : std::numeric_limits<double>::infinity();
  // The probes of the root functions on this piece, and their modal rows Phi' G (G is sparse:
  // a pad on a massed node probes one DOF).
  Eigen::MatrixXd g;
  system_.root_probes(g, probe_c_);
  probe_gm_ = piece_->modes().transpose() * Eigen::SparseMatrix<double>(g.sparseView());
  probe_z_.resize(probe_c_.size());
  probe_zd_.resize(probe_c_.size());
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
  g_aligned_ = g_;  // the step's series starts from these (their shift by 1e-9 of a step is round-off)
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

void ExactIntegrator::expand(double t0, double t1) {
  const double tm = 0.5 * (t0 + t1);
  trajectory_.derivatives(tm - t_piece_, kSeriesOrder, series_d_);
  double factorial = 1;  // the Taylor coefficients: derivative j over j!
  for (int j = 2; j <= kSeriesOrder; ++j) series_d_.col(j) /= (factorial *= j);
  small_product(probe_gm_.transpose(), series_d_, probe_series_);
  probe_series_.col(0) += probe_c_;
  series_t_ = tm;
  series_t0_ = t0;
  series_t1_ = t1;
  series_piece_ = piece_;
  series_q_made_ = false;
}

void ExactIntegrator::series_roots(double t, std::vector<double>& g) {
  const double s = t - series_t_;
  const Eigen::Index np = probe_series_.rows();
  for (Eigen::Index p = 0; p < np; ++p) {
    double z = 0, zd = 0;
    for (int j = kSeriesOrder; j >= 0; --j) {
      zd = zd * s + z;
      z = z * s + probe_series_(p, j);
    }
    probe_z_(p) = z;
    probe_zd_(p) = zd;
  }
  system_.roots_of_probes(probe_z_.data(), probe_zd_.data(), g.data());
  for (std::size_t k = 0; k < g.size(); ++k) g[k] += offset_[k];
}

const Eigen::MatrixXd* ExactIntegrator::exact_series(double t0, double t1, double& tm) {
  if (piece_ != series_piece_ || t0 < series_t0_ || t1 > series_t1_) expand(t0, t1);
  if (!series_q_made_) {
    small_product(piece_->modes(), series_d_, series_q_);
    series_q_made_ = true;
  }
  tm = series_t_;
  return &series_q_;
}

void ExactIntegrator::set_stop_time(double t) { t_stop_ = std::min(t, options_.t_stop); }

double ExactIntegrator::graze(double lo, double hi, std::size_t k) {
  // Golden-section search for the largest value of root function k on [lo, hi]; returns where
  // it is at or above zero (NaN: it stays below).
  const double r = 0.5 * (std::sqrt(5.0) - 1), span = hi - lo;
  std::vector<double>& gt = scratch_g_;
  auto value = [&](double x) {
    series_roots(x, gt);
    return gt[k];
  };
  double x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo);
  double f1 = value(x1), f2 = value(x2);
  for (int iter = 0; iter < 60 && hi - lo > 1e-7 * span && f1 < 0 && f2 < 0; ++iter) {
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
  if (f1 >= 0) return x1;
  if (f2 >= 0) return x2;
  return std::numeric_limits<double>::quiet_NaN();
}

double ExactIntegrator::locate(double a, double b, const std::vector<std::size_t>& set, const std::vector<double>& ga_all,
                               std::vector<double>& g) {
  // Regula falsi (Illinois) on the largest of the root functions `set`, below zero at a (values
  // ga_all) and one at or above it at b (g), on the step's series.
  double ga = -std::numeric_limits<double>::infinity(), gb = ga;
  for (std::size_t k : set) {
    ga = std::max(ga, ga_all[k]);
    gb = std::max(gb, g[k]);
  }
  const double tol = 8 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b));
  std::vector<double>& gm_all = scratch_g_;
  b = illinois(
      [&](double t) {
        series_roots(t, gm_all);
        double m = -std::numeric_limits<double>::infinity();
        for (std::size_t k : set) m = std::max(m, gm_all[k]);
        return m;
      },
      a, ga, b, gb, tol);
  series_roots(b, g);
  return b;
}

double ExactIntegrator::polish(double lo, double tr, const std::vector<std::size_t>& set, Vector& y, std::vector<double>& g) {
  // The largest of the set on the closed form at t (y, g there).
  auto largest = [&](double t) {
    state_at(t, y);
    system_.roots(t, y.data(), g.data());
    double m = -std::numeric_limits<double>::infinity();
    for (std::size_t k : set) m = std::max(m, g[k]);
    return m;
  };
  // The crossing on the closed form lies within the series' round-off of tr: bracketed by
  // doubling steps back (where it is at or above zero at tr) or ahead (where it is below), then
  // regula falsi (Illinois), to a few ulps.
  const double eps = std::numeric_limits<double>::epsilon();
  const double g_tr = largest(tr);
  const bool above = g_tr >= 0;
  double a = tr, ga = g_tr, b = tr, gb = g_tr;  // below zero at a, at or above it at b
  double d = 4 * eps * std::max(std::abs(tr), 1e-300);
  for (int iter = 0; iter < 80; ++iter, d *= 2) {
    if (above) {
      const double x = std::max(tr - d, lo);
      b = a;
      gb = ga;
      a = x;
      ga = largest(a);
      if (ga < 0 || x == lo) break;
    } else {
      a = b;
      ga = gb;
      b = tr + d;
      gb = largest(b);
      if (gb >= 0) break;
    }
  }
  if (!(ga < 0 && gb >= 0)) {  // no bracket near it: the series' root stands
    largest(tr);
    return tr;
  }
  b = illinois(largest, a, ga, b, gb, 8 * eps * std::abs(b));
  largest(b);
  return b;
}

StepResult ExactIntegrator::step(double& t, Vector& y) {
  if (options_.max_steps > 0 && stats_.steps >= options_.max_steps)
    throw SolverError("the run needs more than analysis.max_steps = " + std::to_string(options_.max_steps) +
                      " steps (raise analysis.max_steps to let it go on)");
  const double t0 = t_;
  double t1 = std::min(t0 + h_, t_stop_);
  if (t_stop_ - t1 < 1e-12 * std::max(1.0, std::abs(t_stop_))) t1 = t_stop_;
  ++stats_.steps;
  expand(t0, t1);
  // The series about the step's middle holds the values at its start to the round-off of its
  // largest terms (a velocity that changes by 100 over the step, to 1e-14), the closed form to
  // that of the values themselves: a root function at zero to round-off at a restart could come
  // out of the series just above zero, be found again at once, and again. Each step's series
  // of the root functions is therefore shifted to agree with their values at its start.
  std::fill(offset_.begin(), offset_.end(), 0.0);
  series_roots(t0, scratch_g_);
  for (std::size_t k = 0; k < g_.size(); ++k) offset_[k] = std::isfinite(g_aligned_[k] - scratch_g_[k]) ? g_aligned_[k] - scratch_g_[k] : 0.0;

  // The root functions at the looks t0, ..., t1 of the step, from its series, up to the first
  // look interval in which one rose to zero or above.
  const std::size_t nr = g_.size();
  std::vector<double>& pt = look_t_;
  std::vector<std::vector<double>>& val = looks_;
  pt.assign(1, t0);
  val.resize(1);
  val[0] = g_;
  std::vector<std::size_t> set;
  for (int i = 1; i <= kLooksPerStep && set.empty(); ++i) {
    const double s = i == kLooksPerStep ? t1 : t0 + (t1 - t0) * i / kLooksPerStep;
    pt.push_back(s);
    val.resize(pt.size());
    std::vector<double>& g = val.back();
    g.resize(nr);
    series_roots(s, g);
    const std::vector<double>& before = val[val.size() - 2];
    for (std::size_t k = 0; k < nr; ++k)
      if (before[k] < 0 && g[k] >= 0) set.push_back(k);
  }
  // Its first crossing; another function may have crossed before it (the largest of a set
  // crosses where its first member does, but only the set is watched): then the first crossing
  // of the set with those added, until none crossed earlier (the set only grows, so this ends;
  // roots at one instant, as of symmetric pads, are found together).
  auto first_crossing = [&](std::size_t from, double b, std::vector<double>& g) {
    const std::vector<double>& ga = val[from];
    double tr = b;
    while (true) {
      tr = locate(pt[from], tr, set, ga, g);
      bool more = false;
      for (std::size_t k = 0; k < nr; ++k)
        if (ga[k] < 0 && g[k] >= 0 && std::find(set.begin(), set.end(), k) == set.end()) {
          set.push_back(k);
          more = true;
        }
      if (!more) return tr;
    }
  };
  std::size_t from = pt.size() - 1;  // the look that starts the bracket
  double tr = t1;
  std::vector<double> g = val.back();
  if (!set.empty()) {
    from = pt.size() - 2;
    tr = first_crossing(from, pt.back(), g);
    // Between the last look before the crossing and the crossing: its middle, for the grazes.
    pt.back() = 0.5 * (pt[from] + tr);
    series_roots(pt.back(), val.back());
    pt.push_back(tr);
    val.push_back(g);
  }
  // Grazes before the crossing (or the step's end): a root function below zero at three points
  // in a row whose parabola through them comes near zero between them (it may rise through
  // zero and fall back) is searched for its largest value; where that is at or above zero, or
  // where one is at or above zero at the middle before the crossing and below it at both ends,
  // the first of those is the step's root instead.
  double graze_at = tr;
  std::size_t graze_k = 0, graze_from = 0;
  for (std::size_t i = 1; i + 1 < pt.size(); ++i) {
    const std::vector<double>&g0 = val[i - 1], &g1 = val[i], &g2 = val[i + 1];
    const double x0 = pt[i - 1], x1 = pt[i], x2 = pt[i + 1];
    if (!(x0 < graze_at)) break;
    for (std::size_t k = 0; k < nr; ++k) {
      if (g0[k] < 0 && g1[k] >= 0 && x1 < graze_at) {  // up at the middle before the crossing, down again by it
        graze_at = x1;
        graze_k = k;
        graze_from = i - 1;
        continue;
      }
      if (!(g0[k] < 0 && g1[k] < 0 && g2[k] < 0)) continue;
      // The parabola through the three points: its top, where between them and within a tenth
      // of the values' size of zero (its error over two looks is far below that).
      const double d01 = (g1[k] - g0[k]) / (x1 - x0), d12 = (g2[k] - g1[k]) / (x2 - x1), curvature = (d12 - d01) / (x2 - x0);
      if (!(curvature < 0)) continue;
      const double xt = 0.5 * (x0 + x1) - d01 / (2 * curvature);
      const double top = g0[k] + d01 * (xt - x0) + curvature * (xt - x0) * (xt - x1);
      const double size = std::max({std::abs(g0[k]), std::abs(g1[k]), std::abs(g2[k])});
      if (!(xt > x0 && xt < x2) || top < -0.1 * size) continue;
      const double x = graze(x0, x2, k);
      if (!(x < graze_at)) continue;
      graze_at = x;
      graze_k = k;
      graze_from = x > x1 ? i : i - 1;  // a point where it is below zero, before x
    }
  }
  if (graze_at < tr) {
    set.assign(1, graze_k);
    from = graze_from;
    series_roots(graze_at, g);
    tr = first_crossing(from, graze_at, g);
  } else if (set.empty()) {
    state_at(t1, y);
    t_ = t = t1;
    g_ = g_aligned_ = g;
    end_t_ = t1;
    end_y_ = y;
    std::fill(found_.begin(), found_.end(), 0);
    return t1 >= t_stop_ ? StepResult::stop : StepResult::step;
  }
  tr = polish(pt[from], tr, set, y, g);
  // Roots at one instant (symmetric pads) cross within round-off of each other: those that
  // cross within 1e-9 of a step after the first are found with it.
  const std::vector<double>& ga = val[from];
  const double dt = std::max(64 * std::numeric_limits<double>::epsilon() * std::abs(tr), 1e-12 * std::min(h_, tr - t0 + h_));
  std::vector<double> just_after(nr);
  state_at(tr + dt, scratch_);
  system_.roots(tr + dt, scratch_.data(), just_after.data());
  for (std::size_t k = 0; k < nr; ++k) found_[k] = ga[k] < 0 && (g[k] >= 0 || just_after[k] >= 0) ? 1 : 0;
  g_ = g_aligned_ = g;
  t_ = t = tr;
  end_t_ = tr;
  end_y_ = y;
  return StepResult::root;
}

}  // namespace dropgrid
