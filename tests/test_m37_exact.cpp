// The M37 example against an independent solution of the same model. Nothing of dropgrid is
// used to build it: the stiffness comes from the Euler-Bernoulli beam formulas written out here,
// the condensation is a dense Schur complement, and between events, where the report's pads
// push with constant forces, the motion is solved exactly by modal superposition; each pad's stop
// (its node's velocity rising through 0) is located on that exact solution by bisection. The data
// are the report's (TR 70-55-AD, section 6c, as examples/m37/README.md lists them) on the
// reconstructed geometry of examples/m37/m37.yaml; the run under test reads that file.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/drop/drop_simulation.hpp"
#include "io/model_reader.hpp"

namespace dropgrid {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kG = 386.04, kE = 29.0e6, kI = 0.3393, kSpring = 600.0, kHeight = 18.0;

// The reference model: a line of beams with w and theta (= ry) at every node, two wheels on springs.
struct Line {
  // Line nodes in x order, then the wheels (w only).
  std::vector<int> ids = {5, 1, 7, 3, 2, 4, 6};
  std::vector<double> x = {-10, 0, 4.5, 9, 13, 17, 27};
  std::vector<double> weight = {0.6, 20, 0, 0, 30, 0, 0.6};  // lbf; node 6's mass M6 = 0.6 lb
  std::vector<double> pitch_inertia = {0, 2.0, 0, 0, 2.0, 0, 0};  // lb in s^2 (J1, J2)
  // Wheels: node id, weight, the line node they hang below.
  struct Wheel { int id; double weight; int above; };
  std::vector<Wheel> wheels = {{13, 10, 1}, {14, 10, 2}};
  // Pads: node id and constant crush force.
  std::vector<std::pair<int, double>> pads = {{1, 247.0}, {3, 183.5}, {4, 183.5}, {13, 120.0}, {14, 120.0}};

  int n_line() const { return static_cast<int>(ids.size()); }
  int size() const { return 2 * n_line() + static_cast<int>(wheels.size()); }
  int w_dof(int id) const {
    for (int i = 0; i < n_line(); ++i)
      if (ids[static_cast<std::size_t>(i)] == id) return 2 * i;
    for (std::size_t k = 0; k < wheels.size(); ++k)
      if (wheels[k].id == id) return 2 * n_line() + static_cast<int>(k);
    return -1;
  }

  MatrixXd stiffness() const {
    MatrixXd K = MatrixXd::Zero(size(), size());
    for (int e = 0; e + 1 < n_line(); ++e) {
      const double L = x[static_cast<std::size_t>(e) + 1] - x[static_cast<std::size_t>(e)], c = kE * kI / (L * L * L);
      Eigen::Matrix4d k;
      k << 12, 6 * L, -12, 6 * L, 6 * L, 4 * L * L, -6 * L, 2 * L * L, -12, -6 * L, 12, -6 * L, 6 * L, 2 * L * L, -6 * L, 4 * L * L;
      K.block(2 * e, 2 * e, 4, 4) += c * k;
    }
    for (const Wheel& wh : wheels) {
      const int a = w_dof(wh.above), b = w_dof(wh.id);
      K(a, a) += kSpring;
      K(b, b) += kSpring;
      K(a, b) -= kSpring;
      K(b, a) -= kSpring;
    }
    return K;
  }
  VectorXd mass() const {
    VectorXd m = VectorXd::Zero(size());
    for (int i = 0; i < n_line(); ++i) {
      m(2 * i) = weight[static_cast<std::size_t>(i)] / kG;
      m(2 * i + 1) = pitch_inertia[static_cast<std::size_t>(i)];
    }
    for (std::size_t k = 0; k < wheels.size(); ++k) m(2 * n_line() + static_cast<int>(k)) = wheels[k].weight / kG;
    return m;
  }
};

// The condensed problem M q'' + K* q = F*(pads on) and its exact phases.
struct Reference {
  Line line;
  std::vector<int> massed, massless;  // DOFs of the full model
  VectorXd m;                         // massed masses
  MatrixXd k_star, k12, k22_inv;
  MatrixXd a_sqrt_inv;                // M^-1/2
  Eigen::SelfAdjointEigenSolver<MatrixXd> modes;
  VectorXd gravity_full;

  Reference() {
    const MatrixXd K = line.stiffness();
    const VectorXd mass = line.mass();
    for (int i = 0; i < line.size(); ++i) (mass(i) > 0 ? massed : massless).push_back(i);
    const int n1 = static_cast<int>(massed.size()), n2 = static_cast<int>(massless.size());
    MatrixXd k11(n1, n1), k22(n2, n2);
    k12.resize(n1, n2);
    m.resize(n1);
    for (int i = 0; i < n1; ++i) {
      m(i) = mass(massed[static_cast<std::size_t>(i)]);
      for (int j = 0; j < n1; ++j) k11(i, j) = K(massed[static_cast<std::size_t>(i)], massed[static_cast<std::size_t>(j)]);
      for (int j = 0; j < n2; ++j) k12(i, j) = K(massed[static_cast<std::size_t>(i)], massless[static_cast<std::size_t>(j)]);
    }
    for (int i = 0; i < n2; ++i)
      for (int j = 0; j < n2; ++j) k22(i, j) = K(massless[static_cast<std::size_t>(i)], massless[static_cast<std::size_t>(j)]);
    k22_inv = k22.inverse();
    k_star = k11 - k12 * k22_inv * k12.transpose();
    a_sqrt_inv = m.cwiseSqrt().cwiseInverse().asDiagonal();
    modes.compute(a_sqrt_inv * k_star * a_sqrt_inv);
    gravity_full = -kG * mass;
    for (int i = 1; i < line.size(); i += 2)
      if (i < 2 * line.n_line()) gravity_full(i) = 0;  // no gravity moment on rotations
  }
  int n1() const { return static_cast<int>(massed.size()); }

  // Full-model force vector with the pads in `on` pushing.
  VectorXd force(const std::vector<bool>& on) const {
    VectorXd f = gravity_full;
    for (std::size_t p = 0; p < line.pads.size(); ++p)
      if (on[p]) f(line.w_dof(line.pads[p].first)) += line.pads[p].second;
    return f;
  }
  void split(const VectorXd& f, VectorXd& f1, VectorXd& f2) const {
    f1.resize(n1());
    f2.resize(static_cast<int>(massless.size()));
    for (int i = 0; i < n1(); ++i) f1(i) = f(massed[static_cast<std::size_t>(i)]);
    for (int i = 0; i < f2.size(); ++i) f2(i) = f(massless[static_cast<std::size_t>(i)]);
  }
  // Full-model displacement and velocity from the massed state (massless DOFs in equilibrium).
  void expand(const VectorXd& q, const VectorXd& v, const VectorXd& f2, VectorXd& u, VectorXd& ud) const {
    const VectorXd q2 = k22_inv * (f2 - k12.transpose() * q), v2 = -k22_inv * (k12.transpose() * v);
    u.resize(line.size());
    ud.resize(line.size());
    for (int i = 0; i < n1(); ++i) {
      u(massed[static_cast<std::size_t>(i)]) = q(i);
      ud(massed[static_cast<std::size_t>(i)]) = v(i);
    }
    for (int i = 0; i < q2.size(); ++i) {
      u(massless[static_cast<std::size_t>(i)]) = q2(i);
      ud(massless[static_cast<std::size_t>(i)]) = v2(i);
    }
  }
};

// One phase of constant forces from (q0, v0) at t0: exact q(t), v(t), a(t).
struct Phase {
  const Reference* r;
  double t0;
  VectorXd f1_star, f2, z0, zd0, h;
  Phase(const Reference& ref, double t, const VectorXd& q0, const VectorXd& v0, const std::vector<bool>& on) : r(&ref), t0(t) {
    VectorXd f1;
    ref.split(ref.force(on), f1, f2);
    f1_star = f1 - ref.k12 * ref.k22_inv * f2;
    const MatrixXd& Q = ref.modes.eigenvectors();
    const VectorXd s = ref.m.cwiseSqrt();
    z0 = Q.transpose() * q0.cwiseProduct(s);
    zd0 = Q.transpose() * v0.cwiseProduct(s);
    h = Q.transpose() * (ref.a_sqrt_inv * f1_star);
  }
  // k = 0, 1, 2: displacement, velocity, acceleration of the massed DOFs at absolute time t.
  VectorXd at(double t, int k) const {
    const double tau = t - t0;
    const VectorXd& lam = r->modes.eigenvalues();
    VectorXd z(lam.size());
    for (int i = 0; i < lam.size(); ++i) {
      if (std::abs(lam(i)) < 1e-6 * lam.cwiseAbs().maxCoeff()) {  // rigid mode
        z(i) = k == 0 ? z0(i) + zd0(i) * tau + 0.5 * h(i) * tau * tau : k == 1 ? zd0(i) + h(i) * tau : h(i);
      } else {
        const double w = std::sqrt(lam(i)), zs = h(i) / lam(i), c = std::cos(w * tau), sn = std::sin(w * tau);
        const double A = z0(i) - zs, B = zd0(i) / w;
        z(i) = k == 0 ? zs + A * c + B * sn : k == 1 ? w * (-A * sn + B * c) : -w * w * (A * c + B * sn);
      }
    }
    return r->a_sqrt_inv * (r->modes.eigenvectors() * z);
  }
};

struct ExactResult {
  std::vector<double> stop, crush;         // per pad
  std::vector<double> peak_g, min_w;       // per node id of `nodes`
  std::vector<std::array<double, 3>> rows;  // w of nodes 1, 2, 13 at 10, 20, 30 ms
};

ExactResult solve_exactly(const std::vector<int>& nodes, double t_end) {
  const Reference ref;
  const Line& L = ref.line;
  const int np = static_cast<int>(L.pads.size());
  std::vector<bool> on(static_cast<std::size_t>(np), true);  // every pad touches at impact
  const double v0 = std::sqrt(2 * kG * kHeight);
  VectorXd q = VectorXd::Zero(ref.n1()), v = VectorXd::Zero(ref.n1());
  for (int i = 0; i < ref.n1(); ++i)
    if (ref.massed[static_cast<std::size_t>(i)] % 2 == 0 || ref.massed[static_cast<std::size_t>(i)] >= 2 * L.n_line()) v(i) = -v0;
  ExactResult out;
  out.stop.assign(static_cast<std::size_t>(np), std::numeric_limits<double>::quiet_NaN());
  out.crush.assign(static_cast<std::size_t>(np), 0);
  out.peak_g.assign(nodes.size(), -1e300);
  out.min_w.assign(nodes.size(), 1e300);
  out.rows.assign(3, {0, 0, 0});
  auto pad_velocity = [&](const Phase& ph, double t, int p) {
    VectorXd u, ud;
    ref.expand(ph.at(t, 0), ph.at(t, 1), ph.f2, u, ud);
    return ud(L.w_dof(L.pads[static_cast<std::size_t>(p)].first));
  };
  // Samples the phase on [a, b] every dt: peaks, lowest points, history rows.
  auto sample = [&](const Phase& ph, double a, double b) {
    const double dt = 2e-7;
    for (double t = a;; t = std::min(b, t + dt)) {
      VectorXd u, ud;
      ref.expand(ph.at(t, 0), ph.at(t, 1), ph.f2, u, ud);
      const VectorXd acc = ph.at(t, 2);
      for (std::size_t k = 0; k < nodes.size(); ++k) {
        const int d = L.w_dof(nodes[k]);
        out.min_w[k] = std::min(out.min_w[k], u(d));
        const auto it = std::find(ref.massed.begin(), ref.massed.end(), d);
        out.peak_g[k] = std::max(out.peak_g[k], acc(static_cast<int>(it - ref.massed.begin())) / kG);
      }
      if (t >= b) break;
    }
    for (int r = 0; r < 3; ++r) {
      const double tr = 0.01 * (r + 1);
      if (tr >= a && tr < b) {
        VectorXd u, ud;
        ref.expand(ph.at(tr, 0), ph.at(tr, 1), ph.f2, u, ud);
        out.rows[static_cast<std::size_t>(r)] = {u(L.w_dof(1)), u(L.w_dof(2)), u(L.w_dof(13))};
      }
    }
  };
  double t0 = 0;
  while (true) {
    const Phase ph(ref, t0, q, v, on);
    // The first stop: a crushing pad's velocity rising through 0 (scan 1 us, then bisect).
    double t_stop = t_end;
    int who = -1;
    for (double a = t0, b = t0 + 1e-6; a < t_end && who < 0; a = b, b += 1e-6) {
      b = std::min(b, t_end);
      for (int p = 0; p < np; ++p) {
        if (!on[static_cast<std::size_t>(p)] || !(pad_velocity(ph, b, p) >= 0)) continue;
        double lo = a, hi = b;
        for (int i = 0; i < 60; ++i) {
          const double mid = 0.5 * (lo + hi);
          (pad_velocity(ph, mid, p) >= 0 ? hi : lo) = mid;
        }
        if (hi < t_stop) {
          t_stop = hi;
          who = p;
        }
      }
      if (b >= t_end) break;
    }
    sample(ph, t0, t_stop);
    if (who < 0) break;
    VectorXd u, ud;
    ref.expand(ph.at(t_stop, 0), ph.at(t_stop, 1), ph.f2, u, ud);
    out.stop[static_cast<std::size_t>(who)] = t_stop;
    out.crush[static_cast<std::size_t>(who)] = -u(L.w_dof(L.pads[static_cast<std::size_t>(who)].first));
    on[static_cast<std::size_t>(who)] = false;
    q = ph.at(t_stop, 0);
    v = ph.at(t_stop, 1);
    t0 = t_stop;
  }
  return out;
}

TEST(M37, AgreesWithTheExactPiecewiseSolution) {
  const std::vector<int> nodes = {1, 5, 2, 6, 13, 14};
  LoadedModel l = read_model_file(std::string(DROPGRID_SOURCE_DIR) + "/examples/m37/m37.yaml");
  StructuralSystem s(l.model);
  DropProblem p(s);
  const std::vector<std::string> cols = history_columns(l.model);
  auto col = [&](const std::string& name) { return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin()); };
  std::vector<std::pair<double, std::vector<double>>> history;
  DropObserver obs;
  obs.row = [&](double t, const std::vector<double>& row) { history.emplace_back(t, row); };
  const DropResult r = simulate(p, obs);
  ASSERT_TRUE(r.complete) << r.failure;
  const ExactResult x = solve_exactly(nodes, l.model.analysis.t_end);

  // Tolerances. The run is BDF at rtol 1e-8: its global error, through 2,000 steps and five
  // restarts, is about 1e-7 relative (measured: stop times within 2.3e-9 s, crushes within
  // 1.4e-10 relative, displacements within 7e-8 relative); the checks allow 1e-6 s and 1e-6
  // relative. Peaks are the vertex of a parabola through three samples per step, good to
  // O((omega h)^3) of M5's 700 Hz ringing (measured: 1.3e-4 relative); allowed 1e-3. The exact
  // solution's own peaks are samples every 0.2 us, within (omega dt)^2 / 8 = 4e-7 of the top.
  const std::vector<int> pad_nodes = {1, 3, 4, 13, 14};
  for (std::size_t i = 0; i < pad_nodes.size(); ++i) {
    ASSERT_EQ(r.pads[i].node_id, pad_nodes[i]);
    ASSERT_TRUE(r.pads[i].stop_time) << "pad " << pad_nodes[i];
    EXPECT_NEAR(*r.pads[i].stop_time, x.stop[i], 1e-6) << "pad " << pad_nodes[i];
    EXPECT_NEAR(r.pads[i].max_crush, x.crush[i], 1e-6 * x.crush[i]) << "pad " << pad_nodes[i];
  }
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const auto it = std::find_if(r.nodes.begin(), r.nodes.end(), [&](const NodePeaks& n) { return n.node_id == nodes[k]; });
    ASSERT_NE(it, r.nodes.end());
    EXPECT_NEAR(it->peak_accel_g, x.peak_g[k], 1e-3 * x.peak_g[k]) << "node " << nodes[k];
    EXPECT_NEAR(it->min_w, x.min_w[k], 1e-6 * std::abs(x.min_w[k])) << "node " << nodes[k];
  }
  for (int row = 0; row < 3; ++row) {
    const double t = 0.01 * (row + 1);
    const auto it = std::find_if(history.begin(), history.end(), [&](const auto& h) { return std::abs(h.first - t) < 1e-12; });
    ASSERT_NE(it, history.end()) << t;
    const auto& w = x.rows[static_cast<std::size_t>(row)];
    EXPECT_NEAR(it->second[col("w_1")], w[0], 1e-6 * std::abs(w[0])) << "t = " << t;
    EXPECT_NEAR(it->second[col("w_2")], w[1], 1e-6 * std::abs(w[1])) << "t = " << t;
    EXPECT_NEAR(it->second[col("w_13")], w[2], 1e-6 * std::abs(w[2])) << "t = " << t;
  }
}

}  // namespace
}  // namespace dropgrid
