// SUNDIALS 6.4 behind the Integrator API: CVODE (BDF/Adams) and ARKODE (ERKStep, ARKStep with a
// DIRK table). SUNDIALS drives its own steps, so do_advance() is overridden: one internal step per
// solver call (ONE_STEP mode, stop time = the output time), each reported with accept_step() so the
// stop condition and previous_state() behave as for our steppers. f goes through eval(), so the
// statistics count every evaluation, including the difference Jacobian's single batched call.
#include "shipsim/sundials_integrator.hpp"

// arkode_butcher.h uses FILE without including <cstdio> (docs/references/lcm.md §3.2).
#include <cstdio>
#include <cstdlib>

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_butcher_dirk.h>
#include <arkode/arkode_butcher_erk.h>
#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <sstream>

#include "shipsim/method_registry.hpp"

namespace shipsim::ode {
namespace {

// Counters that SUNDIALS resets on every re-initialisation; we keep the sum over segments.
struct Counters {
  long rejected = 0;  // error-test plus nonlinear-convergence failures
  long jacobian_evals = 0;
  long setups = 0;  // linear-solver setups (each one an LU decomposition of the dense matrix)
  long newton_iterations = 0;
  Counters& operator+=(const Counters& o) {
    rejected += o.rejected;
    jacobian_evals += o.jacobian_evals;
    setups += o.setups;
    newton_iterations += o.newton_iterations;
    return *this;
  }
};

std::string at_time(const std::string& method, double t) {
  std::ostringstream s;
  s << " (method " << method << ", t = " << t << " s)";
  return s.str();
}

// The common part: context, vectors, dense matrix and solver, the callbacks into the Problem.
class SundialsIntegrator : public Integrator {
 public:
  SundialsIntegrator() {
    if (SUNContext_Create(nullptr, &ctx_) != 0) throw std::runtime_error("SUNContext_Create failed");
  }
  ~SundialsIntegrator() override {
    free_vectors();
    SUNContext_Free(&ctx_);
  }
  SundialsIntegrator(const SundialsIntegrator&) = delete;
  SundialsIntegrator& operator=(const SundialsIntegrator&) = delete;

 protected:
  // Never called: SUNDIALS takes its own steps (do_advance is overridden).
  bool do_step(double, const Vec&, double, Vec&, Vec&) override {
    throw std::logic_error(name() + " drives its own steps");
  }
  void do_initialize(int n) override {
    free_solver();
    free_vectors();
    n_ = n;
    y_out_.setZero(n);
    y_nv_ = N_VMake_Serial(n, y_out_.data(), ctx_);
    Ypert_.setZero(n, n);
    Fpert_.setZero(n, n);
    t_batch_.setZero(n);
    base_ = Counters{};
  }
  virtual void free_solver() = 0;
  virtual Counters counters() const = 0;
  virtual double current_step() const = 0;

  // Dense matrix and linear solver for a Newton iteration (owned here, attached by the subclass).
  void make_dense_solver() {
    A_ = SUNDenseMatrix(n_, n_, ctx_);
    ls_ = SUNLinSol_Dense(y_nv_, A_, ctx_);
    if (!A_ || !ls_) throw std::runtime_error("cannot allocate the dense linear solver");
  }
  void free_vectors() {
    if (ls_) SUNLinSolFree(ls_);
    if (A_) SUNMatDestroy(A_);
    if (y_nv_) N_VDestroy(y_nv_);
    ls_ = nullptr;
    A_ = nullptr;
    y_nv_ = nullptr;
  }
  // Before a re-initialisation (which zeroes SUNDIALS' counters): bank them.
  void bank_counters() { base_ += counters(); }
  void publish_counters() {
    Counters c = base_;
    c += counters();
    stats_.rejected_steps = c.rejected;
    stats_.jacobian_evals = c.jacobian_evals;
    stats_.lu_decompositions = c.setups;
    stats_.newton_iterations = c.newton_iterations;
  }
  // After a solver call: a callback's exception first, then a failure flag.
  void check(int flag, const char* what, const char* (*flag_name)(long)) {
    if (callback_error_) {
      std::exception_ptr e = callback_error_;
      callback_error_ = nullptr;
      std::rethrow_exception(e);
    }
    if (flag >= 0) return;
    std::string msg = name() + ": " + what + " returned " + flag_name(flag);
    if (!last_message_.empty()) msg += ": " + last_message_;
    throw IntegrationError(msg + at_time(name(), time()));
  }

  // Steps until t_out in ONE_STEP mode; `step` calls the solver and returns its flag.
  template <class Step>
  bool drive(double t_out, const StopCondition& stop, Step step, const char* what,
             const char* (*flag_name)(long)) {
    while (time() < t_out) {
      double t = time();
      const int flag = step(&t);
      check(flag, what, flag_name);
      publish_counters();
      if (flag == 1) t = t_out;  // CV_TSTOP_RETURN / ARK_TSTOP_RETURN: landed on t_out
      accept_step(t, y_out_, current_step_taken());
      if (stop && stop(t, y_out_)) return false;
    }
    return true;
  }
  virtual double current_step_taken() const = 0;

  static int rhs_cb(double t, N_Vector y, N_Vector ydot, void* data) {
    auto* self = static_cast<SundialsIntegrator*>(data);
    try {
      const Eigen::Map<const Mat> Y(N_VGetArrayPointer(y), self->n_, 1);
      Eigen::Map<Mat> F(N_VGetArrayPointer(ydot), self->n_, 1);
      self->eval(1, &t, Y, F);
      return F.allFinite() ? 0 : 1;  // > 0: recoverable, the solver retries with a smaller step
    } catch (...) {
      self->callback_error_ = std::current_exception();
      return -1;
    }
  }
  static int jac_cb(double t, N_Vector y, N_Vector fy, SUNMatrix J, void* data, N_Vector, N_Vector,
                    N_Vector) {
    auto* self = static_cast<SundialsIntegrator*>(data);
    try {
      self->jacobian(t, N_VGetArrayPointer(y), N_VGetArrayPointer(fy), SUNDenseMatrix_Data(J));
      return 0;
    } catch (...) {
      self->callback_error_ = std::current_exception();
      return -1;
    }
  }
  // Keeps the solver's message for the exception instead of printing it.
  static void err_cb(int, const char*, const char* function, char* msg, void* data) {
    auto* self = static_cast<SundialsIntegrator*>(data);
    self->last_message_ = std::string(function) + ": " + msg;
  }

  // df/dy into the column-major n x n array J: analytic if the problem has it, else forward
  // differences with CVODE's increments (cvLsDenseDQJac), all n columns in ONE batched call.
  void jacobian(double t, const double* y, const double* fy, double* J) {
    const Eigen::Map<const Vec> ym(y, n_), fym(fy, n_);
    Eigen::Map<Mat> Jm(J, n_, n_);
    if (problem().has_jacobian()) {
      problem().jacobian(t, ym, Jm);
      return;
    }
    const double uround = std::numeric_limits<double>::epsilon();
    const double srur = std::sqrt(uround);
    double fnorm = 0;  // weighted RMS norm of f, weights 1/(rtol |y| + atol)
    for (int i = 0; i < n_; ++i) {
      const double w = 1.0 / (rtol() * std::abs(ym(i)) + atol());
      fnorm += (fym(i) * w) * (fym(i) * w);
    }
    fnorm = std::sqrt(fnorm / n_);
    const double min_inc = fnorm != 0 ? 1000 * std::abs(current_step()) * uround * n_ * fnorm : 1.0;
    for (int j = 0; j < n_; ++j) {
      Ypert_.col(j) = ym;
      const double inc = std::max(srur * std::abs(ym(j)), min_inc * (rtol() * std::abs(ym(j)) + atol()));
      Ypert_(j, j) += inc;
      t_batch_(j) = t;
    }
    eval(n_, t_batch_.data(), Ypert_, Fpert_);
    for (int j = 0; j < n_; ++j) {
      const double inc = Ypert_(j, j) - ym(j);  // the increment actually represented
      Jm.col(j) = (Fpert_.col(j) - fym) / inc;
    }
  }

  SUNContext ctx_ = nullptr;
  int n_ = 0;
  Vec y_out_;  // the solver's output state (y_nv_ wraps its storage)
  N_Vector y_nv_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver ls_ = nullptr;

 private:
  Mat Ypert_, Fpert_;  // difference-Jacobian batch
  Vec t_batch_;
  Counters base_;
  std::exception_ptr callback_error_;
  std::string last_message_;
};

const char* cvode_flag_name(long flag) {
  // CVodeGetReturnFlagName allocates; these are the flags CVode() itself returns.
  switch (flag) {
    case CV_TOO_MUCH_WORK: return "CV_TOO_MUCH_WORK";
    case CV_TOO_MUCH_ACC: return "CV_TOO_MUCH_ACC";
    case CV_ERR_FAILURE: return "CV_ERR_FAILURE";
    case CV_CONV_FAILURE: return "CV_CONV_FAILURE";
    case CV_LINIT_FAIL: return "CV_LINIT_FAIL";
    case CV_LSETUP_FAIL: return "CV_LSETUP_FAIL";
    case CV_LSOLVE_FAIL: return "CV_LSOLVE_FAIL";
    case CV_RHSFUNC_FAIL: return "CV_RHSFUNC_FAIL";
    case CV_FIRST_RHSFUNC_ERR: return "CV_FIRST_RHSFUNC_ERR";
    case CV_REPTD_RHSFUNC_ERR: return "CV_REPTD_RHSFUNC_ERR";
    case CV_UNREC_RHSFUNC_ERR: return "CV_UNREC_RHSFUNC_ERR";
    case CV_ILL_INPUT: return "CV_ILL_INPUT";
    case CV_TOO_CLOSE: return "CV_TOO_CLOSE";
    case CV_NLS_FAIL: return "CV_NLS_FAIL";
    default: return "a CVODE error";
  }
}

const char* arkode_flag_name(long flag) {
  switch (flag) {
    case ARK_TOO_MUCH_WORK: return "ARK_TOO_MUCH_WORK";
    case ARK_TOO_MUCH_ACC: return "ARK_TOO_MUCH_ACC";
    case ARK_ERR_FAILURE: return "ARK_ERR_FAILURE";
    case ARK_CONV_FAILURE: return "ARK_CONV_FAILURE";
    case ARK_LINIT_FAIL: return "ARK_LINIT_FAIL";
    case ARK_LSETUP_FAIL: return "ARK_LSETUP_FAIL";
    case ARK_LSOLVE_FAIL: return "ARK_LSOLVE_FAIL";
    case ARK_RHSFUNC_FAIL: return "ARK_RHSFUNC_FAIL";
    case ARK_FIRST_RHSFUNC_ERR: return "ARK_FIRST_RHSFUNC_ERR";
    case ARK_REPTD_RHSFUNC_ERR: return "ARK_REPTD_RHSFUNC_ERR";
    case ARK_UNREC_RHSFUNC_ERR: return "ARK_UNREC_RHSFUNC_ERR";
    case ARK_ILL_INPUT: return "ARK_ILL_INPUT";
    case ARK_TOO_CLOSE: return "ARK_TOO_CLOSE";
    case ARK_NLS_OP_ERR: return "ARK_NLS_OP_ERR";
    default: return "an ARKODE error";
  }
}

// Set-up calls return < 0 only for bad input or memory: a programming error here.
void setup(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string(what) + " failed (flag " + std::to_string(flag) + ")");
}

constexpr long kMaxSteps = 100000000;  // the default 500 would stop long runs (docs/references/lcm.md §3.2)

// ---------------------------------------------------------------------------------------------
class Cvode final : public SundialsIntegrator {
 public:
  explicit Cvode(bool bdf) : bdf_(bdf) {}
  ~Cvode() override { free_solver(); }
  std::string name() const override { return bdf_ ? "cvode-bdf" : "cvode-adams"; }
  int order() const override { return bdf_ ? 5 : 12; }  // the maximum of the variable order
  // Variable order: the estimate is that of the current order. Positive = adaptive capable.
  int error_order() const override { return order(); }
  bool supports_fixed_step() const override { return false; }

 protected:
  void free_solver() override {
    if (mem_) CVodeFree(&mem_);
    mem_ = nullptr;
  }
  // Fixed-step mode cannot be set (supports_fixed_step() is false), so this is always adaptive,
  // with the base's tolerances (their defaults if set_adaptive was never called).
  void do_start(double t0, const Vec& y0) override {
    y_out_ = y0;
    mem_ = CVodeCreate(bdf_ ? CV_BDF : CV_ADAMS, ctx_);
    if (!mem_) throw std::runtime_error("CVodeCreate failed");
    setup(CVodeInit(mem_, rhs_cb, t0, y_nv_), "CVodeInit");
    setup(CVodeSetUserData(mem_, this), "CVodeSetUserData");
    setup(CVodeSetErrHandlerFn(mem_, err_cb, this), "CVodeSetErrHandlerFn");
    setup(CVodeSStolerances(mem_, rtol(), atol()), "CVodeSStolerances");
    // Newton on a dense matrix for Adams too (functional iteration would need no Jacobian, but
    // one code path and robustness on mildly stiff ship dynamics matter more).
    make_dense_solver();
    setup(CVodeSetLinearSolver(mem_, ls_, A_), "CVodeSetLinearSolver");
    setup(CVodeSetJacFn(mem_, jac_cb), "CVodeSetJacFn");
    setup(CVodeSetMaxNumSteps(mem_, kMaxSteps), "CVodeSetMaxNumSteps");
    if (initial_step() > 0) setup(CVodeSetInitStep(mem_, initial_step()), "CVodeSetInitStep");
  }
  void do_reset_history() override {
    if (!mem_) return;  // initialize() calls this before do_start()
    bank_counters();
    y_out_ = state();
    setup(CVodeReInit(mem_, time(), y_nv_), "CVodeReInit");
  }
  bool do_advance(double t_out, const StopCondition& stop) override {
    if (!mem_) throw std::logic_error("advance_to before initialize");
    if (t_out < time()) throw std::invalid_argument("output time before the current time");
    if (t_out == time()) return true;
    setup(CVodeSetStopTime(mem_, t_out), "CVodeSetStopTime");
    return drive(
        t_out, stop, [&](double* t) { return CVode(mem_, t_out, y_nv_, t, CV_ONE_STEP); }, "CVode",
        cvode_flag_name);
  }
  Counters counters() const override {
    Counters c;
    if (!mem_) return c;
    long netf = 0, ncfn = 0;
    CVodeGetNumErrTestFails(mem_, &netf);
    CVodeGetNumNonlinSolvConvFails(mem_, &ncfn);
    c.rejected = netf + ncfn;
    CVodeGetNumJacEvals(mem_, &c.jacobian_evals);
    CVodeGetNumLinSolvSetups(mem_, &c.setups);
    CVodeGetNumNonlinSolvIters(mem_, &c.newton_iterations);
    return c;
  }
  double current_step() const override {
    double h = 0;
    if (mem_) CVodeGetCurrentStep(mem_, &h);
    return h;
  }
  double current_step_taken() const override {
    double h = 0;
    CVodeGetLastStep(mem_, &h);
    return h;
  }

 private:
  bool bdf_;
  void* mem_ = nullptr;
};

// ---------------------------------------------------------------------------------------------
struct TableDeleter {
  void operator()(ARKodeButcherTableMem* b) const { ARKodeButcherTable_Free(b); }
};
using TablePtr = std::unique_ptr<ARKodeButcherTableMem, TableDeleter>;

// SUNDIALS 6.4's ERKStep takes the last stage as f(t_n+1, y_n+1) whenever c_s = 1, FSAL or not
// (llnl/sundials issue #311): rk4, Merson, Heun-Euler, Verner 6(5) and the ARK ERK tables lose
// order (Verner's is 3 on y' = -y). Appending the stage Y = y_n+1 (row b, c = 1, weight 0) makes
// such a table FSAL, which that shortcut handles correctly, at the same cost of s evaluations per
// step and with the same results.
TablePtr without_false_fsal(TablePtr B) {
  const int s = B->stages;
  if (B->c[s - 1] != 1.0) return B;
  bool fsal = true;
  for (int j = 0; j < s; ++j) fsal = fsal && B->A[s - 1][j] == B->b[j];
  if (fsal) return B;
  const int m = s + 1;
  std::vector<double> A(static_cast<size_t>(m * m), 0.0), b(static_cast<size_t>(m), 0.0),
      c(static_cast<size_t>(m), 1.0), d(static_cast<size_t>(m), 0.0);
  for (int i = 0; i < s; ++i) {
    for (int j = 0; j < s; ++j) A[static_cast<size_t>(i * m + j)] = B->A[i][j];
    A[static_cast<size_t>(s * m + i)] = B->b[i];
    b[static_cast<size_t>(i)] = B->b[i];
    c[static_cast<size_t>(i)] = B->c[i];
    if (B->d) d[static_cast<size_t>(i)] = B->d[i];
  }
  TablePtr padded(ARKodeButcherTable_Create(m, B->q, B->p, c.data(), A.data(), b.data(),
                                            B->d ? d.data() : nullptr));
  if (!padded) throw std::runtime_error("ARKodeButcherTable_Create failed");
  return padded;
}

class Arkode final : public SundialsIntegrator {
 public:
  // implicit: a DIRK table for ARKStep; else an explicit one for ERKStep.
  Arkode(std::string name, TablePtr table, bool implicit)
      : name_(std::move(name)),
        table_(implicit ? std::move(table) : without_false_fsal(std::move(table))),
        implicit_(implicit) {}
  ~Arkode() override { free_solver(); }
  std::string name() const override { return name_; }
  int order() const override { return table_->q; }
  int error_order() const override { return table_->d ? table_->p : 0; }

 protected:
  void free_solver() override {
    if (mem_) {
      if (implicit_) ARKStepFree(&mem_); else ERKStepFree(&mem_);
    }
    mem_ = nullptr;
  }
  void do_start(double t0, const Vec& y0) override {
    y_out_ = y0;
    grid_n_ = 0;
    if (implicit_) {
      mem_ = ARKStepCreate(nullptr, rhs_cb, t0, y_nv_, ctx_);
      if (!mem_) throw std::runtime_error("ARKStepCreate failed");
      setup(ARKStepSetUserData(mem_, this), "ARKStepSetUserData");
      setup(ARKStepSetErrHandlerFn(mem_, err_cb, this), "ARKStepSetErrHandlerFn");
      setup(ARKStepSetTables(mem_, table_->q, error_order(), table_.get(), nullptr), "ARKStepSetTables");
      setup(ARKStepSStolerances(mem_, rtol(), atol()), "ARKStepSStolerances");
      make_dense_solver();
      setup(ARKStepSetLinearSolver(mem_, ls_, A_), "ARKStepSetLinearSolver");
      setup(ARKStepSetJacFn(mem_, jac_cb), "ARKStepSetJacFn");
      setup(ARKStepSetMaxNumSteps(mem_, kMaxSteps), "ARKStepSetMaxNumSteps");
      if (fixed_step()) {
        setup(ARKStepSetFixedStep(mem_, initial_step()), "ARKStepSetFixedStep");
        // A fixed step cannot be cut after a Newton failure: with ARKODE's default of 3
        // iterations KVAERNO_4_2_3 fails at h = 0.16 on a non-stiff oscillator (|lambda| ~ 2),
        // with 10 it runs at h = 0.31 (the adaptive default stays).
        setup(ARKStepSetMaxNonlinIters(mem_, 10), "ARKStepSetMaxNonlinIters");
      } else if (initial_step() > 0) {
        setup(ARKStepSetInitStep(mem_, initial_step()), "ARKStepSetInitStep");
      }
    } else {
      mem_ = ERKStepCreate(rhs_cb, t0, y_nv_, ctx_);
      if (!mem_) throw std::runtime_error("ERKStepCreate failed");
      setup(ERKStepSetUserData(mem_, this), "ERKStepSetUserData");
      setup(ERKStepSetErrHandlerFn(mem_, err_cb, this), "ERKStepSetErrHandlerFn");
      // A table without an embedding is accepted only in fixed-step mode.
      if (fixed_step()) setup(ERKStepSetFixedStep(mem_, initial_step()), "ERKStepSetFixedStep");
      setup(ERKStepSetTable(mem_, table_.get()), "ERKStepSetTable");
      setup(ERKStepSStolerances(mem_, rtol(), atol()), "ERKStepSStolerances");
      setup(ERKStepSetMaxNumSteps(mem_, kMaxSteps), "ERKStepSetMaxNumSteps");
      if (!fixed_step() && initial_step() > 0) {
        setup(ERKStepSetInitStep(mem_, initial_step()), "ERKStepSetInitStep");
      }
    }
  }
  void do_reset_history() override {
    if (!mem_) return;  // initialize() calls this before do_start()
    bank_counters();
    y_out_ = state();
    // ReInit (not Reset): drops the FSAL stage and the step controller's history too.
    if (implicit_) {
      setup(ARKStepReInit(mem_, nullptr, rhs_cb, time(), y_nv_), "ARKStepReInit");
    } else {
      setup(ERKStepReInit(mem_, rhs_cb, time(), y_nv_), "ERKStepReInit");
    }
  }
  bool do_advance(double t_out, const StopCondition& stop) override {
    if (!mem_) throw std::logic_error("advance_to before initialize");
    if (t_out < time()) throw std::invalid_argument("output time before the current time");
    const double h = initial_step();
    std::int64_t n_end = 0;
    double t_stop = t_out;
    if (fixed_step()) {
      // Same contract as our fixed-step driver: outputs on the grid t0 + n h only.
      const double steps = (t_out - t0()) / h;
      n_end = std::llround(steps);
      if (std::abs(steps - static_cast<double>(n_end)) > 1e-6) {
        throw std::invalid_argument("output time is not on the fixed-step grid");
      }
      // ARKODE accumulates t += h, so its clock drifts from t0 + n h by rounding, and a stop time
      // at t_out would add a tiny extra step. Stop half a step beyond, count the steps and report
      // grid times instead.
      t_stop = t0() + (static_cast<double>(n_end) + 0.5) * h;
    }
    if (t_out == time()) return true;
    if (implicit_) {
      setup(ARKStepSetStopTime(mem_, t_stop), "ARKStepSetStopTime");
    } else {
      setup(ERKStepSetStopTime(mem_, t_stop), "ERKStepSetStopTime");
    }
    const auto step = [&](double* t) {
      return implicit_ ? ARKStepEvolve(mem_, t_stop, y_nv_, t, ARK_ONE_STEP)
                       : ERKStepEvolve(mem_, t_stop, y_nv_, t, ARK_ONE_STEP);
    };
    const char* what = implicit_ ? "ARKStepEvolve" : "ERKStepEvolve";
    if (!fixed_step()) return drive(t_out, stop, step, what, arkode_flag_name);
    while (grid_n_ < n_end) {
      double t = time();
      check(step(&t), what, arkode_flag_name);
      publish_counters();
      ++grid_n_;
      const double t_grid = t0() + static_cast<double>(grid_n_) * h;  // never accumulated
      accept_step(t_grid, y_out_, h);
      if (stop && stop(t_grid, y_out_)) return false;
    }
    return true;
  }
  Counters counters() const override {
    Counters c;
    if (!mem_) return c;
    if (implicit_) {
      long netf = 0, ncfn = 0;
      ARKStepGetNumErrTestFails(mem_, &netf);
      ARKStepGetNumNonlinSolvConvFails(mem_, &ncfn);
      c.rejected = netf + ncfn;
      ARKStepGetNumJacEvals(mem_, &c.jacobian_evals);
      ARKStepGetNumLinSolvSetups(mem_, &c.setups);
      ARKStepGetNumNonlinSolvIters(mem_, &c.newton_iterations);
    } else {
      ERKStepGetNumErrTestFails(mem_, &c.rejected);
    }
    return c;
  }
  double current_step() const override {
    double h = 0;
    if (mem_) {
      if (implicit_) ARKStepGetCurrentStep(mem_, &h); else ERKStepGetCurrentStep(mem_, &h);
    }
    return h;
  }
  double current_step_taken() const override {
    double h = 0;
    if (implicit_) ARKStepGetLastStep(mem_, &h); else ERKStepGetLastStep(mem_, &h);
    return h;
  }

 private:
  std::string name_;
  TablePtr table_;
  bool implicit_;
  void* mem_ = nullptr;
  std::int64_t grid_n_ = 0;  // fixed-step mode: steps since t0
};

// ARKODE 6.4's table names. LoadERKByName/LoadDIRKByName print an error for an unknown name
// (and we try both), so names are mapped to ids here, checked against the installed enums.
struct TableName {
  const char* name;
  int id;
  bool implicit;
};
#define SHIPSIM_ERK(id) TableName{#id, id, false}
#define SHIPSIM_DIRK(id) TableName{#id, id, true}
const TableName kTables[] = {
    SHIPSIM_ERK(ARKODE_HEUN_EULER_2_1_2), SHIPSIM_ERK(ARKODE_BOGACKI_SHAMPINE_4_2_3),
    SHIPSIM_ERK(ARKODE_ARK324L2SA_ERK_4_2_3), SHIPSIM_ERK(ARKODE_ZONNEVELD_5_3_4),
    SHIPSIM_ERK(ARKODE_ARK436L2SA_ERK_6_3_4), SHIPSIM_ERK(ARKODE_SAYFY_ABURUB_6_3_4),
    SHIPSIM_ERK(ARKODE_CASH_KARP_6_4_5), SHIPSIM_ERK(ARKODE_FEHLBERG_6_4_5),
    SHIPSIM_ERK(ARKODE_DORMAND_PRINCE_7_4_5), SHIPSIM_ERK(ARKODE_ARK548L2SA_ERK_8_4_5),
    SHIPSIM_ERK(ARKODE_VERNER_8_5_6), SHIPSIM_ERK(ARKODE_FEHLBERG_13_7_8),
    SHIPSIM_ERK(ARKODE_KNOTH_WOLKE_3_3), SHIPSIM_ERK(ARKODE_ARK437L2SA_ERK_7_3_4),
    SHIPSIM_ERK(ARKODE_ARK548L2SAb_ERK_8_4_5),
    SHIPSIM_DIRK(ARKODE_SDIRK_2_1_2), SHIPSIM_DIRK(ARKODE_BILLINGTON_3_3_2),
    SHIPSIM_DIRK(ARKODE_TRBDF2_3_3_2), SHIPSIM_DIRK(ARKODE_KVAERNO_4_2_3),
    SHIPSIM_DIRK(ARKODE_ARK324L2SA_DIRK_4_2_3), SHIPSIM_DIRK(ARKODE_CASH_5_2_4),
    SHIPSIM_DIRK(ARKODE_CASH_5_3_4), SHIPSIM_DIRK(ARKODE_SDIRK_5_3_4),
    SHIPSIM_DIRK(ARKODE_KVAERNO_5_3_4), SHIPSIM_DIRK(ARKODE_ARK436L2SA_DIRK_6_3_4),
    SHIPSIM_DIRK(ARKODE_KVAERNO_7_4_5), SHIPSIM_DIRK(ARKODE_ARK548L2SA_DIRK_8_4_5),
    SHIPSIM_DIRK(ARKODE_ARK437L2SA_DIRK_7_3_4), SHIPSIM_DIRK(ARKODE_ARK548L2SAb_DIRK_8_4_5),
    SHIPSIM_DIRK(ARKODE_ESDIRK324L2SA_4_2_3), SHIPSIM_DIRK(ARKODE_ESDIRK325L2SA_5_2_3),
    SHIPSIM_DIRK(ARKODE_ESDIRK32I5L2SA_5_2_3), SHIPSIM_DIRK(ARKODE_ESDIRK436L2SA_6_3_4),
    SHIPSIM_DIRK(ARKODE_ESDIRK43I6L2SA_6_3_4), SHIPSIM_DIRK(ARKODE_QESDIRK436L2SA_6_3_4),
    SHIPSIM_DIRK(ARKODE_ESDIRK437L2SA_7_3_4), SHIPSIM_DIRK(ARKODE_ESDIRK547L2SA_7_4_5),
    SHIPSIM_DIRK(ARKODE_ESDIRK547L2SA2_7_4_5),
};
#undef SHIPSIM_ERK
#undef SHIPSIM_DIRK

bool diagonally_implicit(const ButcherTableau& t) {
  for (int i = 0; i < t.stages; ++i)
    for (int j = i + 1; j < t.stages; ++j)
      if (t.a(i, j) != 0.0) return false;
  return true;
}

}  // namespace

std::unique_ptr<Integrator> make_cvode_integrator(bool bdf) { return std::make_unique<Cvode>(bdf); }

const std::vector<std::string>& arkode_table_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& t : kTables) v.emplace_back(t.name);
    return v;
  }();
  return names;
}

std::vector<std::string> arkode_table_names(bool implicit) {
  std::vector<std::string> v;
  for (const auto& t : kTables) {
    if (t.implicit == implicit) v.emplace_back(t.name);
  }
  return v;
}

std::unique_ptr<Integrator> make_arkode_integrator(const std::string& table_name) {
  for (const auto& t : kTables) {
    if (table_name != t.name) continue;
    TablePtr table(t.implicit ? ARKodeButcherTable_LoadDIRK(static_cast<ARKODE_DIRKTableID>(t.id))
                              : ARKodeButcherTable_LoadERK(static_cast<ARKODE_ERKTableID>(t.id)));
    if (!table) return nullptr;
    return std::make_unique<Arkode>("arkode:" + table_name, std::move(table), t.implicit);
  }
  return nullptr;
}

std::unique_ptr<Integrator> make_arkode_integrator(const ButcherTableau& tab) {
  const bool expl = tab.explicit_method();
  if (!expl && !diagonally_implicit(tab)) {
    throw std::invalid_argument(tab.method + " is fully implicit: ARKODE runs only ERK and DIRK tables");
  }
  // ARKodeButcherTable_Create copies; it takes non-const pointers.
  std::vector<double> A = tab.A, b = tab.b, c = tab.c, d = tab.b_hat;
  const bool embedded = tab.embedded_order > 0 && !d.empty();
  TablePtr table(ARKodeButcherTable_Create(tab.stages, tab.order, embedded ? tab.embedded_order : 0,
                                           c.data(), A.data(), b.data(),
                                           embedded ? d.data() : nullptr));
  if (!table) throw std::runtime_error("ARKodeButcherTable_Create failed for " + tab.method);
  return std::make_unique<Arkode>("arkode[" + tab.method + "]", std::move(table), !expl);
}

Vec arkode_fixed_step_solution(const ButcherTableau& tableau, Problem& p, double t0, const Vec& y0,
                               double h, double t_end) {
  auto integ = make_arkode_integrator(tableau);
  integ->set_fixed_step(h);
  integ->initialize(p, t0, y0);
  integ->advance_to(t_end);
  return integ->state();
}

void register_sundials_methods(std::vector<MethodEntry>& out, std::vector<MethodPrefix>& prefixes) {
  out.push_back({"cvode-bdf",
                 "SUNDIALS CVODE, BDF orders 1-5, Newton with a dense matrix (adaptive only)",
                 [] { return make_cvode_integrator(true); }});
  out.push_back({"cvode-adams",
                 "SUNDIALS CVODE, Adams-Moulton orders 1-12, Newton with a dense matrix (adaptive only)",
                 [] { return make_cvode_integrator(false); }});
  prefixes.push_back({"arkode:",
                      "SUNDIALS ARKODE with a built-in table, e.g. arkode:ARKODE_DORMAND_PRINCE_7_4_5 "
                      "(ERKStep) or arkode:ARKODE_SDIRK_5_3_4 (ARKStep, dense Newton)",
                      [](const std::string& rest) { return make_arkode_integrator(rest); },
                      "<TABLE>"});
}

}  // namespace shipsim::ode
