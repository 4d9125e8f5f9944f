// DropProblem: the impact equations on the massed DOFs, as a first-order OdeSystem.
//
//   M* q'' + C* q' + K* q = F*(t, state),   C* = alpha M* + beta K* + C_d
//
// q are the massed DOFs (displacements relative to the instant of impact), M* the lumped mass,
// K* the condensed stiffness, C_d the dashpots (both ends carry mass, so they act on massed DOFs
// only). F* collects gravity (-m g on every massed w), constant loads and pad forces; forces f2
// on massless DOFs are condensed. The massless DOFs follow quasi-statically:
//   q2 = K22⁻¹ (f2 - K21 q),   and between force steps   v2 = q2' = -K22⁻¹ K21 v.
// One two-column CHOLMOD solve per right-hand side gives both, and with them
//   K* q - F* = K11 q + K12 q2 - f1,      K* v = K11 v + K12 v2.
//
// State y = [q (n1), v (n1), E_damp, P_pad per pad]. E_damp integrates the power of damping. The
// other terms of the balance KE0 + E_ext = KE + SE + sum E_pad + E_damp are exact functions of
// the state: the loads are constant, so E_ext = f . u (less the ramp of the start's jump), and
// each pad's force is a function of its compression on each state of its law, so its work E_pad
// is the closed-form integral (CushionPad::work). The balance then measures the integration of
// the motion itself, not of quadratures. P_pad integrates each pad's power too, but only for the
// integrator's error test: held to a tenth of rtol, it makes the steps resolve the work of every
// pad (on the examples it lowers the balance error by a third to a half at the same rtol). Where
// a force on a massless DOF steps, the jump of q2 is counted on the quasi-static path,
// 1/2 (F- + F+) dw.
//
// Pads on massless nodes enter the static problem: on each linear piece of its law a pad acts as
// F = A + s delta, so K22' = K22 + diag(s) and the constants A join f2; every change of piece is
// a root, where K22' is refactored. Rayleigh's K* keeps the pad-free K22. At t = 0 and after
// every root the states of all massless pads are chosen again together (resolve_massless): the
// pieces of their quasi-static jump laws that the static solution lies on, then the states
// that solution commits (contact, crushing, unloading, separation, a report pad's stop).
//
// Newton matrix of an implicit step (gamma from the integrator):
//   (I - gamma J) x = b  <=>  (a M* + gamma C_d + c K*) x_v = M* b_v - gamma K* b_q,
//   x_q = b_q + gamma x_v,  a = 1 + gamma alpha,  c = gamma beta + gamma²,
// and a M* + gamma C_d + c K* is the Schur complement of the sparse matrix
//   A = [a M* + gamma C_d + c K11, c K12; c K21, c K22],
// so x_v comes from one CHOLMOD solve A [x_v; y] = [M* b_v - gamma K11 b_q; -gamma K21 b_q]
// (symbolic analysis once, numeric factorization at each newton_setup). Pads on massed DOFs add
// their tangents Kt: gamma² Kt to the matrix and -gamma Kt b_q to the right-hand side.
//
// Small steps need no factorization at all: S = a M* + gamma C_d + c K* + gamma² Kt is then
// close to its mass term, and conjugate gradients preconditioned by a M* solve it in a few K*
// applications (newton_solve_iterative). Its condition number is at most 1 + lambda/a with
//   lambda >= lambda_max(M*^-1/2 (gamma C_d + c K* + gamma² Kt) M*^-1/2),
// bounded by Gershgorin's theorem on K11 (K* = K11 - K12 K22⁻¹ K21 <= K11) and C_d, row by row
// once at construction, so the number of iterations is known before starting; beyond
// kIterativeMaxIterations the integrator's factorization is used instead. Unlike the
// factored matrix it is exact also with Rayleigh beta and stiff massless pads: beta's K* is then
// the pad-free one, applied separately.
#pragma once

#include <vector>

#include "core/drop/cushion_pad.hpp"
#include "core/drop/integrator_choice.hpp"
#include "core/ode/piecewise_linear_system.hpp"
#include "core/structure/structural_system.hpp"

namespace dropgrid {

/// A pad state change.
struct PadEvent {
  double t = 0;
  int node_id = 0;
  PadState from = PadState::free, to = PadState::free;
};

/// Displacements, velocities and accelerations of every active DOF (DofMap numbering).
struct Kinematics {
  Vector u, v, a;
};

class DropProblem final : public PiecewiseLinearSystem {
 public:
  explicit DropProblem(StructuralSystem& system);

  int size() const override { return 2 * n1_ + 1 + static_cast<int>(pads_.size()); }
  int n1() const { return n1_; }
  /// Positions of the damping energy and of pad p's integrated work (error control only) in y.
  int damping_index() const { return 2 * n1_; }
  int pad_power_index(int p) const { return 2 * n1_ + 1 + p; }
  void rhs(double t, const double* y, double* ydot) override;
  int root_count() const override { return static_cast<int>(pads_.size()) * CushionPad::kRootsPerPad; }
  void roots(double t, const double* y, double* g) override;
  bool newton_setup(double gamma) override;
  void newton_solve(const double* b, double* x) override;
  bool newton_solve_iterative(double gamma, const double* b, double* x) override;
  /// The energy states are kept to a tenth of rtol (kEnergyToleranceFactor): the balance the
  /// damping energy closes is the run's measure of its own accuracy, and the pads' integrated
  /// work keeps the steps resolving it.
  double tolerance_factor(int i) const override { return i < 2 * n1_ ? 1.0 : kEnergyToleranceFactor; }
  static constexpr double kEnergyToleranceFactor = 0.1;

  /// Largest number of conjugate-gradient iterations newton_solve_iterative accepts (as
  /// predicted from its bound); one iteration costs about one K* application.
  static constexpr int kIterativeMaxIterations = 12;
  /// Relative residual (preconditioned norm) at which its iterations stop.
  static constexpr double kIterativeTolerance = 1e-10;
  /// Conjugate-gradient iterations of newton_solve_iterative so far.
  long cg_iterations() const { return cg_iterations_; }
  /// The integrator this drop runs with (integrator_choice.hpp), chosen once.
  const IntegratorChoice& integrator_choice();
  /// The bound on the condition number of the Newton system at gamma (see above), for the
  /// current pad tangents.
  double newton_condition_bound(double gamma) const;

  /// State at t = 0 (pads in contact start; massless DOFs jump to equilibrium) and its events.
  Vector start(std::vector<PadEvent>& events);
  /// Applies the state changes of the roots found at (t, y); books the work of jumps of massless
  /// DOFs. Returns the events (none when every root was spurious).
  std::vector<PadEvent> handle_roots(double t, const double* y, const int* roots_found);
  /// Whether root k (of root_count()) is now a pad's stop on its envelope (CushionPad::stop_slot).
  bool stop_root(int k) const {
    return pads_[static_cast<std::size_t>(k / CushionPad::kRootsPerPad)].stop_slot(k % CushionPad::kRootsPerPad);
  }

  /// Every active DOF's displacement, velocity and acceleration at (y, y'). The reference stays
  /// valid until the next call.
  const Kinematics& kinematics(const double* y, const double* ydot);
  /// The massless displacements q2 at the massed displacements of states y[0..count), with the
  /// current pieces (one solve of count columns): column k of `out` (n_massless rows).
  void massless_displacements(const double* const* y, int count, Eigen::MatrixXd& out);
  /// Massless DOF e2's displacement as c + g' q of the massed ones, on the current pieces (its
  /// velocity, acceleration and jerk are g' of theirs: the massless forces are constant there).
  void massless_row(int e2, Vector& g, double& c);
  /// The massless DOFs' Taylor series from the massed ones' (rows: DOFs, columns: the
  /// coefficients), on the current pieces: q2 = K22'^-1 (f2 - K21 q) term by term, the constant
  /// forces in the first (one solve of as many columns).
  void massless_series(const Eigen::MatrixXd& q1, Eigen::MatrixXd& q2);
  /// The result of the last kinematics() call.
  const Kinematics& last_kinematics() const { return kinematics_; }

  const std::vector<CushionPad>& pads() const { return pads_; }
  /// Equation number of pad p's node w.
  int pad_equation(int p) const { return pad_eq_[static_cast<std::size_t>(p)]; }
  double pad_force(int p, double w) const { return pads_[static_cast<std::size_t>(p)].force(pads_[static_cast<std::size_t>(p)].compression(w)); }

  // The linear piece in force, for the exact integrator (PiecewiseLinearSystem): M*, C* and
  // K* dense (K*'s massless pads with their pieces' stiffnesses, its massed pads' on its
  // diagonal), f* the constant part of the right-hand side.
  int dof_count() const override { return n1_; }
  Vector mass_diagonal() const override { return m_; }
  Eigen::MatrixXd damping_matrix() override;
  std::vector<double> stiffness_key() override;
  Eigen::MatrixXd piece_stiffness() override;
  double stiffness_scale() override;
  Vector piece_force() override;
  int damping_energy_index() const override { return damping_index(); }
  /// One probe per pad: its node's w (massless: massless_row).
  void root_probes(Eigen::MatrixXd& g, Vector& c) override;
  void roots_of_probes(const double* z, const double* zdot, double* g) const override;

  double kinetic_energy(const double* y) const;
  /// Work of gravity and the loads up to displacements u (every active DOF).
  double external_work(const Vector& u) const;
  /// Work node p's node has done on its pad up to displacements u (every active DOF).
  double pad_work(int p, const Vector& u) const;
  /// Strain energy 1/2 uᵀ K u of the whole structure for displacements u (every active DOF).
  double strain_energy(const Vector& u) const;
  double initial_kinetic_energy() const { return initial_kinetic_; }
  StructuralSystem& system() { return *system_; }
  const StructuralSystem& system() const { return *system_; }

 private:
  // f = constant forces + pad forces, in DofMap numbering, for massed displacements q. A pad on a
  // massless node adds the constant part of its current piece F = A + s delta; its stiffness s
  // is in K22' (update_pieces), so no q2 is needed here.
  void total_force(const double* q, Vector& f) const;
  // Solves for q2 (and v2 when want_v2) from q, v and f.
  void massless(const double* q, const double* v, const Vector& f, bool want_v2);
  // Where the massed and massless DOFs are few (n1 n2 <= kDenseRecovery), the massless ones as a
  // dense map of the massed: q2 = recovery_rhs_ - recovery_ q, recovery_ = K22'⁻¹ K21 and
  // recovery_rhs_ = K22'⁻¹ f2, made again when K22' or f2 changes (one product instead of a
  // sparse product and two triangular solves: a fifth of an M37 drop with `exact`). False
  // where they are not few.
  bool dense_recovery(const Vector& f);
  static constexpr double kDenseRecovery = 1 << 18;  // entries of recovery_: 2 MiB
  // K22' = K22 + the stiffnesses of the massless pads' current pieces, refactored when one of
  // them changed.
  void factor_pieces();
  // The massless pads' resolver (at t = 0 and after every event): from the compressions q2_from
  // of before the jump, finds the pieces of every massless pad's jump law (CushionPad::jump_piece)
  // that are consistent with the static solution q2, by an active-set iteration; then commits the
  // states it reached (crushing, unloading, separation, contact of a node that came down onto its
  // pad, a report pad's stop when its node turns up) and repeats while a commit changed a law.
  // Leaves q2_, v2_ and the pieces at the consistent state; appends one event per change. a2 (or
  // null) are the massless accelerations that decide a contact at rest. f_from (or null) are the
  // pads' forces before the event (by pad); with them, jump_work_ gets each massless pad's work
  // on the quasi-static path of the jump (see massless_resolver.cpp).
  void resolve_massless(double t, const double* q, const double* v, const Vector& q2_from, const Vector* a2,
                        const std::vector<double>* f_from, std::vector<PadEvent>& events);
  // Adds one round's work of each massless pad to jump_work_ (massless_resolver.cpp).
  void book_round_work(const std::vector<char>& stepped, const std::vector<double>& integral, const std::vector<double>& trapezoid);
  // The active-set iteration of resolve_massless for fixed states: the pieces of the jump laws
  // from delta0 (per massless pad) that the static solution lies on, from q2 = start; leaves
  // the solution in q2_.
  void solve_pieces(const double* q, const Vector& start, const std::vector<double>& delta0);
  // Compression of massless pad j (of massless_pads_) at massless displacements q2.
  double massless_compression(std::size_t j, const Vector& q2) const;
  // For pads whose solution lies on a border of their law: the piece ahead of their motion;
  // leaves q2_, v2_ solved with the pieces.
  void orient_pieces(const double* q, const double* v, const std::vector<double>& delta0);
  // The pieces of the jump laws at massless displacements q2, into piece_ and their ids.
  void pieces_at(const Vector& q2, const std::vector<double>& delta0, std::vector<int>& ids);
  // Whether q2 lies on the pieces ids (to contact_tol_ at a border).
  bool on_pieces(const Vector& q2, const std::vector<double>& delta0, const std::vector<int>& ids) const;
  BlockCholesky& massless_factor();
  // K11 - K12 F⁻¹ K21, dense, for the factor F of K22 (with_pads: of K22 + the massless pads'
  // stiffnesses).
  Eigen::MatrixXd dense_condensed(BlockCholesky& factor, bool with_pads) const;
  // y = K*' x with the current massless factor (K22 with the massless pads' stiffnesses).
  void apply_condensed(const double* x, double* y);
  // Tangents of the pads on massed DOFs at the last right-hand side, as a diagonal (n1).
  void pad_tangents(Vector& kt) const;

  // handle_roots, in its three parts: the massless state and pad forces before the changes; the
  // changes of every rising root; the work of the massless DOFs' jump, 1/2 (F- + F+) dw.
  struct BeforeEvent {
    Vector q2, f2;
    std::vector<double> pad_force, pad_work;
  };
  BeforeEvent state_before_event(const double* q, const double* v);
  std::vector<PadEvent> apply_pad_roots(double t, const double* q, const double* v, const BeforeEvent& before,
                                        const int* roots_found);
  void book_massless_jump(const double* q, const double* v, const BeforeEvent& before);

  // The Newton system's coefficients: a = 1 + gamma alpha, c = gamma beta + gamma².
  struct NewtonCoefficients {
    double a, c;
  };
  NewtonCoefficients newton_coefficients(double gamma) const;
  // x from the solved velocity part x_v: x_q = b_q + gamma x_v, energy states x = b.
  void newton_solution(double gamma, const double* b, const double* xv, double* x) const;
  // The iterative solve's right-hand side M b_v - gamma (K* + Kt) b_q, into cg_rhs_.
  void iterative_rhs(double gamma, const double* b);
  // y = S p, S = a M* + gamma C_d + c K* + gamma² Kt (cg_kt_ the tangents).
  void apply_newton_operator(double gamma, const double* p, double* y);

  StructuralSystem* system_;
  CondensedStiffness* cs_;
  int n1_, n2_;
  Vector m_;        // M* diagonal
  Vector f_const_;  // gravity and loads, DofMap numbering
  double alpha_, beta_;
  SparseMatrix c_d_;  // dashpots on the massed block (full)
  bool has_dashpots_;
  std::vector<CushionPad> pads_;
  std::vector<int> pad_eq_;
  std::vector<int> massless_pads_;                    // pads whose node is massless
  std::vector<std::pair<double, double>> piece_;      // their force F = A + s delta, per pad
  BlockCholesky k22p_factor_;                         // K22 + the massless pads' stiffnesses
  std::vector<double> factored_s_;                    // the stiffnesses in k22p_factor_ (massless pads)
  bool pads_stiffen_ = false;                         // some massless pad has stiffness now
  long massless_factor_version_ = 0;                  // counts the changes of massless_factor()
  double contact_tol_ = 0;                            // length within which a contact point is met
  bool need_v2_;
  double initial_kinetic_ = 0;
  double start_ramp_work_ = 0;
  Eigen::MatrixXd rigid_;            // rigid-body motions that strain nothing (strain_energy), by column
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> rigid_qr_;
  std::vector<double> jump_work_;  // by pad: its work in the last jump of the massless DOFs  // f2 . q2(0+) / 2: the loads on massless DOFs ramp up in the start's jump

  // Scratch (this object is not thread-safe).
  Vector f_, q2_, v2_, r1_, kv_, cv_;
  Eigen::MatrixXd x2_, x3_;
  Kinematics kinematics_;
  Eigen::MatrixXd recovery_;           // dense_recovery(): K22'⁻¹ K21, for the factor of recovery_key_
  Vector recovery_rhs_, recovery_f2_;  // K22'⁻¹ f2, for that f2
  long recovery_version_ = -1;         // the massless_factor_version_ recovery_ was made for

  // Newton matrix
  SparseMatrix newton_pattern_;  // a M + gC + c K, pattern fixed at construction
  SparseCholesky newton_factor_;
  bool newton_analyzed_ = false;
  double gamma_ = 0;
  Vector newton_rhs_;
  Vector newton_kt_;               // pad tangents in the factored matrix

  // Iterative Newton solves
  double gershgorin_k_ = 0, gershgorin_c_ = 0;  // max_i sum_j |X_ij| / sqrt(m_i m_j), X = K11, C_d
  long cg_iterations_ = 0;
  std::optional<IntegratorChoice> integrator_choice_;
  Vector cg_kt_, cg_rhs_, cg_x_, cg_t2_, cg_kv_;
};

}  // namespace dropgrid
