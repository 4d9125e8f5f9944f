#include "core/ode/time_integrator.hpp"

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>

#include "core/error.hpp"
#include "core/ode/sundials/vector_kernels.hpp"

namespace dropgrid {

struct TimeIntegrator::Impl {
  OdeSystem* system = nullptr;
  IntegratorOptions options;
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  N_Vector dky = nullptr;  // dense-output buffer
  void* mem = nullptr;
  bool cvode = false;
  SUNLinearSolver ls = nullptr;
  ARKodeButcherTable rk4 = nullptr;
  std::exception_ptr error;      // a fatal exception of a callback, rethrown after SUNDIALS returns
  std::string message;           // SUNDIALS's own message of its last error
  std::string last_recoverable;  // the last recoverable failure of a callback (for the message)
  long recoverable_failures = 0;
  double t_stop = 0;  // the stop time in force
  double gamma_setup = 1;
  bool have_factor = false;
  long newton_setups = 0, iterative_solves = 0;
  long steps_before = 0, rhs_before = 0;  // counters of earlier segments (ReInit resets them)

  // --- return flags ------------------------------------------------------------------------
  // The name SUNDIALS gives a return flag ("CV_TOO_MUCH_WORK"); its string is malloc'ed.
  std::string flag_name(int flag) const {
    char* name = cvode ? CVodeGetReturnFlagName(flag) : ERKStepGetReturnFlagName(flag);
    std::string s = name ? name : "flag " + std::to_string(flag);
    std::free(name);
    return s;
  }
  // Every SUNDIALS call goes through here: a callback's fatal exception first (it caused the
  // failure), then any negative flag as a SolverError naming the call and the flag.
  void check(int flag, const char* what) {
    if (error) {
      std::exception_ptr e = error;
      error = nullptr;
      std::rethrow_exception(e);
    }
    if (flag >= 0) return;
    std::string m = std::string(what) + " failed (" + flag_name(flag) + ")";
    if (!message.empty()) m += ": " + message;
    if (!last_recoverable.empty()) m += "; last recoverable failure: " + last_recoverable;
    throw SolverError(m);
  }

  void counters(long& steps, long& rhs_evals) {
    steps = rhs_evals = 0;
    if (cvode) {
      check(CVodeGetNumSteps(mem, &steps), "CVodeGetNumSteps");
      check(CVodeGetNumRhsEvals(mem, &rhs_evals), "CVodeGetNumRhsEvals");
    } else {
      check(ERKStepGetNumSteps(mem, &steps), "ERKStepGetNumSteps");
      check(ERKStepGetNumRhsEvals(mem, &rhs_evals), "ERKStepGetNumRhsEvals");
    }
  }

  // --- callbacks: never let an exception cross into C -------------------------------------
  // A RecoverableError returns `recoverable` (> 0: SUNDIALS may retry with a smaller step);
  // anything else is stored, returns `fatal` (< 0) and is rethrown by check().
  template <typename F>
  int guarded(F&& f, int recoverable, int fatal) {
    try {
      f();
      return 0;
    } catch (const RecoverableError& e) {
      ++recoverable_failures;
      last_recoverable = e.what();
      return recoverable;
    } catch (...) {
      if (!error) error = std::current_exception();
      return fatal;
    }
  }
  static Impl* of(void* user) { return static_cast<Impl*>(user); }
  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
    Impl* s = of(user);
    return s->guarded([&] { s->system->rhs(t, N_VGetArrayPointer_Serial(y), N_VGetArrayPointer_Serial(ydot)); }, 1, -1);
  }
  // A root function has no recoverable failure in SUNDIALS.
  static int roots(realtype t, N_Vector y, realtype* g, void* user) {
    Impl* s = of(user);
    return s->guarded([&] { s->system->roots(t, N_VGetArrayPointer_Serial(y), g); }, -1, -1);
  }
  static void on_error(int code, const char* module, const char* function, char* msg, void* user) {
    Impl* s = of(user);
    if (code < 0) s->message = std::string(module) + " " + function + ": " + msg;
  }

  // --- matrix-embedded linear solver (CVODE's Newton iteration) --------------------------
  static Impl* of_ls(SUNLinearSolver S) { return static_cast<Impl*>(S->content); }
  static SUNLinearSolver_Type ls_type(SUNLinearSolver) { return SUNLINEARSOLVER_MATRIX_EMBEDDED; }
  static SUNLinearSolver_ID ls_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
  // (Re)factors the Newton matrix for the current gamma.
  int refactor() {
    realtype gamma = 0;
    if (CVodeGetCurrentGamma(mem, &gamma) != CV_SUCCESS) return SUNLS_PACKAGE_FAIL_UNREC;
    bool ok = true;
    if (const int r = guarded([&] { ok = system->newton_setup(gamma); }, SUNLS_PACKAGE_FAIL_REC, SUNLS_PACKAGE_FAIL_UNREC); r != 0)
      return r;
    ++newton_setups;
    have_factor = ok;
    gamma_setup = gamma;
    return ok ? SUNLS_SUCCESS : SUNLS_PACKAGE_FAIL_REC;  // not positive definite: CVODE retries smaller
  }
  static int ls_setup(SUNLinearSolver S, SUNMatrix) { return of_ls(S)->refactor(); }
  // CVODE does not call the setup of a matrix-embedded solver (it has no matrix to update), so
  // the solve refactors itself when gamma has moved by more than CVODE's own threshold for a
  // new Newton matrix (30%); within it, BDF's solution is corrected for the change of gamma as
  // SUNDIALS does for matrix-based solvers, 2 / (1 + gamma / gamma_setup).
  static int ls_solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, realtype) {
    Impl* s = of_ls(S);
    realtype gamma = 0;
    if (CVodeGetCurrentGamma(s->mem, &gamma) != CV_SUCCESS) return SUNLS_PACKAGE_FAIL_UNREC;
    if (s->options.iterative_newton) {
      bool done = false;
      if (const int r = s->guarded([&] {
            done = s->system->newton_solve_iterative(gamma, N_VGetArrayPointer_Serial(b), N_VGetArrayPointer_Serial(x));
          }, SUNLS_PACKAGE_FAIL_REC, SUNLS_PACKAGE_FAIL_UNREC); r != 0)
        return r;
      if (done) {
        ++s->iterative_solves;
        return SUNLS_SUCCESS;  // solved at this very gamma: no correction
      }
    }
    if (!s->have_factor || std::abs(gamma / s->gamma_setup - 1.0) > 0.3) {
      const int flag = s->refactor();
      if (flag != SUNLS_SUCCESS) return flag;
    }
    if (const int r = s->guarded([&] { s->system->newton_solve(N_VGetArrayPointer_Serial(b), N_VGetArrayPointer_Serial(x)); },
                                 SUNLS_PACKAGE_FAIL_REC, SUNLS_PACKAGE_FAIL_UNREC);
        r != 0)
      return r;
    const double ratio = gamma / s->gamma_setup;
    if (s->options.method == Integrator::bdf && ratio != 1.0) N_VScale(2.0 / (1.0 + ratio), x, x);
    return SUNLS_SUCCESS;
  }
  static int ls_free(SUNLinearSolver S) {
    S->content = nullptr;
    SUNLinSolFreeEmpty(S);
    return 0;
  }

  // Error weights 1 / (rtol_i |y_i| + atol), rtol_i = rtol x the system's tolerance factor.
  std::vector<double> rtol_i;
  void set_weights() {
    rtol_i.resize(static_cast<std::size_t>(system->size()));
    for (int i = 0; i < system->size(); ++i) rtol_i[static_cast<std::size_t>(i)] = options.rtol * system->tolerance_factor(i);
  }
  static int error_weights(N_Vector y, N_Vector w, void* data) {
    const auto* s = static_cast<const Impl*>(data);
    const double* yp = N_VGetArrayPointer_Serial(y);
    double* wp = N_VGetArrayPointer_Serial(w);
    for (std::size_t i = 0; i < s->rtol_i.size(); ++i) wp[i] = 1.0 / (s->rtol_i[i] * std::abs(yp[i]) + s->options.atol);
    return 0;
  }

  void create(double t0) {
    const int nroots = system->root_count();
    std::vector<int> directions(static_cast<std::size_t>(nroots), 1);
    if (options.method == Integrator::bdf || options.method == Integrator::adams) {
      cvode = true;
      mem = CVodeCreate(options.method == Integrator::bdf ? CV_BDF : CV_ADAMS, ctx);
      if (!mem) throw SolverError("CVodeCreate failed");
      check(CVodeInit(mem, rhs, t0, y), "CVodeInit");
      check(CVodeSetUserData(mem, this), "CVodeSetUserData");
      check(CVodeSetErrHandlerFn(mem, on_error, this), "CVodeSetErrHandlerFn");
      if (options.h) {  // fixed steps: an error test that always passes, h its only step
        check(CVodeSStolerances(mem, 1e6, 1e6), "CVodeSStolerances");
        check(CVodeSetInitStep(mem, *options.h), "CVodeSetInitStep");
        check(CVodeSetMinStep(mem, *options.h), "CVodeSetMinStep");
        check(CVodeSetMaxStep(mem, *options.h), "CVodeSetMaxStep");
      } else {
        set_weights();
        check(CVodeWFtolerances(mem, error_weights), "CVodeWFtolerances");
      }
      if (options.max_order > 0) check(CVodeSetMaxOrd(mem, options.max_order), "CVodeSetMaxOrd");
      check(CVodeSetMaxNumSteps(mem, 100000000L), "CVodeSetMaxNumSteps");
      check(CVodeSetStopTime(mem, options.t_stop), "CVodeSetStopTime");
      if (nroots > 0) {
        check(CVodeRootInit(mem, nroots, roots), "CVodeRootInit");
        check(CVodeSetRootDirection(mem, directions.data()), "CVodeSetRootDirection");
        check(CVodeSetNoInactiveRootWarn(mem), "CVodeSetNoInactiveRootWarn");
      }
      ls = SUNLinSolNewEmpty(ctx);
      if (!ls) throw SolverError("SUNLinSolNewEmpty failed (out of memory)");
      ls->content = this;
      ls->ops->gettype = ls_type;
      ls->ops->getid = ls_id;
      ls->ops->setup = ls_setup;
      ls->ops->solve = ls_solve;
      ls->ops->free = ls_free;
      check(CVodeSetLinearSolver(mem, ls, nullptr), "CVodeSetLinearSolver");
    } else {
      mem = ERKStepCreate(rhs, t0, y, ctx);
      if (!mem) throw SolverError("ERKStepCreate failed");
      check(ERKStepSetUserData(mem, this), "ERKStepSetUserData");
      check(ERKStepSetErrHandlerFn(mem, on_error, this), "ERKStepSetErrHandlerFn");
      check(ERKStepSetMaxNumSteps(mem, 100000000L), "ERKStepSetMaxNumSteps");
      check(ERKStepSetStopTime(mem, options.t_stop), "ERKStepSetStopTime");
      if (options.method == Integrator::rk4) {
        // Classical fourth-order Runge-Kutta (the report's method), no embedding, written with a
        // fifth stage f(t + h, y_n+1) of weight 0 that makes it "first same as last". SUNDIALS 6.4
        // takes any table whose last node is c_s = 1 for FSAL and reuses the last stage's f as
        // f(y_n+1); plain RK4 (c4 = 1, last row of A not b) then loses an order
        // (llnl/sundials#311; found here by TimeIntegrator.ObservedOrderUnderStepHalving). With
        // the fifth stage the reuse is right, and the cost is the same 4 evaluations a step.
        realtype c[5] = {0, 0.5, 0.5, 1, 1};
        realtype A[25] = {0, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0, 1, 0, 0, 1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6, 0};
        realtype b[5] = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6, 0};
        rk4 = ARKodeButcherTable_Create(5, 4, 0, c, A, b, nullptr);
        if (!rk4) throw SolverError("ARKodeButcherTable_Create failed (out of memory)");
        check(ERKStepSetTable(mem, rk4), "ERKStepSetTable");
        check(ERKStepSetFixedStep(mem, *options.h), "ERKStepSetFixedStep");
      } else {
        check(ERKStepSetTableNum(mem, ARKODE_DORMAND_PRINCE_7_4_5), "ERKStepSetTableNum");
        set_weights();
        check(ERKStepWFtolerances(mem, error_weights), "ERKStepWFtolerances");
      }
      // Cubic Hermite dense output (y and y' at both ends of the step). ARKODE's default degree
      // 5 costs two extra right-hand sides in every step where dense output or root-finding
      // looks inside (measured on M37: 10.6 instead of 6.3 per step); the cubic's error,
      // about (h omega)^4 / 384 of the fastest mode's amplitude, is below that of sampling
      // peaks at three points per step.
      // The state at a root is therefore not taken from it: TimeIntegrator::integrate_to.
      check(ERKStepSetInterpolantDegree(mem, 3), "ERKStepSetInterpolantDegree");
      erk_root_finding(true);
    }
  }

  // Turns ARKODE's root-finding on (rising crossings only) or off.
  void erk_root_finding(bool on) {
    const int nroots = system->root_count();
    if (nroots == 0) return;
    if (!on) {
      check(ERKStepRootInit(mem, 0, nullptr), "ERKStepRootInit");
      return;
    }
    std::vector<int> directions(static_cast<std::size_t>(nroots), 1);
    check(ERKStepRootInit(mem, nroots, roots), "ERKStepRootInit");
    check(ERKStepSetRootDirection(mem, directions.data()), "ERKStepSetRootDirection");
    check(ERKStepSetNoInactiveRootWarn(mem), "ERKStepSetNoInactiveRootWarn");
  }

  ~Impl() {
    if (mem) {
      if (cvode)
        CVodeFree(&mem);
      else
        ERKStepFree(&mem);
    }
    if (ls) SUNLinSolFree(ls);
    if (rk4) ARKodeButcherTable_Free(rk4);
    if (y) N_VDestroy(y);
    if (dky) N_VDestroy(dky);
    if (ctx) SUNContext_Free(&ctx);
  }
};

TimeIntegrator::TimeIntegrator(OdeSystem& system, const IntegratorOptions& options, double t0, const Vector& y0)
    : impl_(std::make_unique<Impl>()) {
  if (options.method == Integrator::rk4 && !options.h) throw UsageError("TimeIntegrator: rk4 needs a step h");
  if (options.method == Integrator::exact) throw UsageError("TimeIntegrator: exact is ExactIntegrator's");
  impl_->system = &system;
  impl_->options = options;
  impl_->t_stop = options.t_stop;
  if (SUNContext_Create(nullptr, &impl_->ctx) != 0) throw SolverError("SUNContext_Create failed");
  impl_->y = N_VNew_Serial(system.size(), impl_->ctx);
  impl_->dky = N_VNew_Serial(system.size(), impl_->ctx);
  if (!impl_->y || !impl_->dky) throw SolverError("N_VNew_Serial failed (out of memory)");
  install_vector_kernels(impl_->y);  // SUNDIALS's clones of y inherit them
  install_vector_kernels(impl_->dky);
  std::memcpy(N_VGetArrayPointer_Serial(impl_->y), y0.data(), sizeof(double) * static_cast<std::size_t>(system.size()));
  impl_->create(t0);
}

TimeIntegrator::~TimeIntegrator() = default;

void TimeIntegrator::reinit(double t, const Vector& y) {
  long steps = 0, rhs_evals = 0;
  impl_->counters(steps, rhs_evals);
  impl_->steps_before += steps;
  impl_->rhs_before += rhs_evals;
  std::memcpy(N_VGetArrayPointer_Serial(impl_->y), y.data(), sizeof(double) * static_cast<std::size_t>(y.size()));
  // Re-initialisation may clear the stop time: set it again.
  if (impl_->cvode) {
    // BDF and Adams restart at order 1 from CVODE's own first-step estimate: giving it the last
    // step instead changed nothing measurable (3,872 against 3,824 steps on the 32 x 32 grid's
    // 40-ms drop with 60 restarts).
    impl_->check(CVodeReInit(impl_->mem, t, impl_->y), "CVodeReInit");
    impl_->check(CVodeSetStopTime(impl_->mem, impl_->t_stop), "CVodeSetStopTime");
  } else {
    impl_->check(ERKStepReInit(impl_->mem, Impl::rhs, t, impl_->y), "ERKStepReInit");
    impl_->check(ERKStepSetStopTime(impl_->mem, impl_->t_stop), "ERKStepSetStopTime");
    // ARKODE's own first-step estimate after every restart. Going on with the last step size
    // saved about 5 steps a restart, but it was wrong: after a pad bottomed, erk at rtol 1e-8
    // put the next unload 0.9 ms late (random model seed 1240 of test_properties; erk at 1e-12
    // and bdf agree to 3e-9 s without it).
  }
  if (!impl_->cvode && impl_->options.method == Integrator::rk4)
    impl_->check(ERKStepSetFixedStep(impl_->mem, *impl_->options.h), "ERKStepSetFixedStep");
}

bool TimeIntegrator::refines_roots() const { return !impl_->cvode && impl_->options.method == Integrator::erk; }

bool TimeIntegrator::integrate_to(double t0, const Vector& y0, double t1, Vector& y) {
  if (!refines_roots() || !(t1 > t0)) return false;
  reinit(t0, y0);
  impl_->erk_root_finding(false);
  impl_->check(ERKStepSetStopTime(impl_->mem, t1), "ERKStepSetStopTime");
  // One step, as a rule: the step from t0 that found the root passed the error test and was longer.
  impl_->check(ERKStepSetInitStep(impl_->mem, t1 - t0), "ERKStepSetInitStep");
  realtype tr = t0;
  impl_->check(ERKStepEvolve(impl_->mem, t1, impl_->y, &tr, ARK_NORMAL), "ARKODE step");
  std::memcpy(y.data(), N_VGetArrayPointer_Serial(impl_->y), sizeof(double) * static_cast<std::size_t>(y.size()));
  impl_->check(ERKStepSetInitStep(impl_->mem, 0.0), "ERKStepSetInitStep");  // restarts estimate their own
  impl_->erk_root_finding(true);
  impl_->check(ERKStepSetStopTime(impl_->mem, impl_->t_stop), "ERKStepSetStopTime");
  return true;
}

StepResult TimeIntegrator::step(double& t, Vector& y) {
  if (impl_->options.max_steps > 0 && stats().steps >= impl_->options.max_steps)
    throw SolverError("the run needs more than analysis.max_steps = " + std::to_string(impl_->options.max_steps) +
                      " steps (raise analysis.max_steps to let it go on)");
  realtype tr = 0;
  const int flag = impl_->cvode ? CVode(impl_->mem, impl_->options.t_stop, impl_->y, &tr, CV_ONE_STEP)
                                : ERKStepEvolve(impl_->mem, impl_->options.t_stop, impl_->y, &tr, ARK_ONE_STEP);
  impl_->check(flag, impl_->cvode ? "CVODE step" : "ARKODE step");
  t = tr;
  std::memcpy(y.data(), N_VGetArrayPointer_Serial(impl_->y), sizeof(double) * static_cast<std::size_t>(y.size()));
  if (flag == CV_ROOT_RETURN) return StepResult::root;  // ARK_ROOT_RETURN has the same value
  if (flag == CV_TSTOP_RETURN) return StepResult::stop;
  return StepResult::step;
}

void TimeIntegrator::dense(double t, int k, Vector& out) {
  N_Vector v = impl_->dky;
  const int flag = impl_->cvode ? CVodeGetDky(impl_->mem, t, k, v) : ERKStepGetDky(impl_->mem, t, k, v);
  impl_->check(flag, "dense output");
  std::memcpy(out.data(), N_VGetArrayPointer_Serial(v), sizeof(double) * static_cast<std::size_t>(out.size()));
}

std::vector<int> TimeIntegrator::roots_found() {
  std::vector<int> r(static_cast<std::size_t>(impl_->system->root_count()), 0);
  if (r.empty()) return r;
  if (impl_->cvode)
    impl_->check(CVodeGetRootInfo(impl_->mem, r.data()), "CVodeGetRootInfo");
  else
    impl_->check(ERKStepGetRootInfo(impl_->mem, r.data()), "ERKStepGetRootInfo");
  return r;
}

void TimeIntegrator::set_stop_time(double t) {
  impl_->t_stop = std::min(t, impl_->options.t_stop);
  const int flag = impl_->cvode ? CVodeSetStopTime(impl_->mem, impl_->t_stop) : ERKStepSetStopTime(impl_->mem, impl_->t_stop);
  impl_->check(flag, "setting the stop time");
}

double TimeIntegrator::internal_time() const {
  realtype t = 0;
  if (impl_->cvode)
    impl_->check(CVodeGetCurrentTime(impl_->mem, &t), "CVodeGetCurrentTime");
  else
    impl_->check(ERKStepGetCurrentTime(impl_->mem, &t), "ERKStepGetCurrentTime");
  return t;
}

IntegratorStats TimeIntegrator::stats() const {
  IntegratorStats s;
  impl_->counters(s.steps, s.rhs_evals);
  s.steps += impl_->steps_before;
  s.rhs_evals += impl_->rhs_before;
  s.newton_setups = impl_->newton_setups;
  s.iterative_solves = impl_->iterative_solves;
  s.recoverable_failures = impl_->recoverable_failures;
  return s;
}

}  // namespace dropgrid
