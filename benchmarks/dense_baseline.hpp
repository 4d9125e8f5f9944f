// The report's method as a baseline (issue 4): explicit K22⁻¹, dense K* = K11 - K12 K22⁻¹ K21,
// dense Newton matrices, for the grid family (report-law pads on massed nodes, no loads on
// massless DOFs). The same equations as DropProblem on the massed DOFs, integrated by the same
// TimeIntegrator with the same tolerances and the same pad stop events; it keeps no peaks,
// histories or member forces, so it does less per step than a dropgrid run and the speed ratio
// it shows is, if anything, too small.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "core/ode/ode_system.hpp"
#include "core/structure/structural_system.hpp"

namespace dropgrid::bench {

class DenseGridDrop final : public OdeSystem {
 public:
  /// Forms K22⁻¹ and K* densely: O(n2³) time, O(n1² + n2²) memory.
  explicit DenseGridDrop(StructuralSystem& system);
  int size() const override { return 2 * n1_; }
  void rhs(double t, const double* y, double* ydot) override;
  int root_count() const override { return static_cast<int>(pad_eq_.size()); }
  void roots(double t, const double* y, double* g) override;
  bool newton_setup(double gamma) override;
  void newton_solve(const double* b, double* x) override;

  Eigen::VectorXd start() const;
  /// Turns off the pads whose roots were found; returns how many.
  int stop_pads(const int* roots_found);
  double setup_seconds() const { return setup_s_; }

 private:
  int n1_;
  Eigen::VectorXd m_, f_const_;
  Eigen::MatrixXd kstar_;
  std::vector<int> pad_eq_;
  std::vector<double> pad_force_;
  std::vector<char> active_;
  Eigen::LLT<Eigen::MatrixXd> newton_;
  double gamma_ = 0, velocity_ = 0, setup_s_ = 0;
  Eigen::VectorXd work_;
};

struct DenseRunResult {
  double seconds = 0;  // setup (K22⁻¹, K*) and integration
  double setup_seconds = 0;
  long steps = 0, events = 0, newton_setups = 0;
};

/// The 20-ms (t_end of the model) drop with `integrator`.
DenseRunResult run_dense_drop(StructuralSystem& system, Integrator integrator);

}  // namespace dropgrid::bench
