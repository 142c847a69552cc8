// The SUNDIALS wrappers against references: our explicit Runge-Kutta steppers against ARKODE's
// ERKStep run with the same tableaux, CVODE against the Test Set reference solutions, ARKODE's
// Dormand-Prince on the Arenstorf orbit; the CVODE plumbing (difference Jacobian in one batch,
// re-initialisation, stop condition, counters).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "shipsim/butcher_tableau.hpp"
#include "shipsim/integrator.hpp"
#include "shipsim/sundials_integrator.hpp"
#include "test_problems.hpp"

using namespace shipsim::ode;

namespace {

std::unique_ptr<TestProblem> problem(const std::string& name, const ProblemOptions& o = {}) {
  auto p = make_problem(name, o);
  if (!p) throw std::runtime_error("no problem " + name);
  return p;
}

// Max over components of |y - ref| / (atol + rtol |ref|): the error in units of the tolerance.
double scaled_error(const Vec& y, const Vec& ref, double rtol, double atol) {
  double e = 0;
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    e = std::max(e, std::abs(y(i) - ref(i)) / (atol + rtol * std::abs(ref(i))));
  }
  return e;
}

double max_relative_difference(const Vec& a, const Vec& b) {
  return ((a - b).cwiseAbs().array() / b.cwiseAbs().array().max(1e-300)).maxCoeff();
}

struct RunResult {
  Vec y;
  Statistics stats;
};

RunResult run_adaptive(const std::string& method, TestProblem& p, double rtol, double atol, double t_end,
                 double h0 = 1e-6) {
  auto integ = make_integrator(method);
  if (!integ) throw std::runtime_error("no method " + method);
  integ->set_adaptive(rtol, atol, h0);
  integ->initialize(p, p.t0(), p.initial_state());
  EXPECT_TRUE(integ->advance_to(t_end));
  EXPECT_EQ(integ->time(), t_end) << method << " lands exactly on the output time";
  return {integ->state(), integ->stats()};
}

// Hides the analytic Jacobian, so the integrator must difference f.
class WithoutJacobian final : public Problem {
 public:
  explicit WithoutJacobian(Problem& p) : p_(p) {}
  int size() const override { return p_.size(); }
  void rhs(int n, const double* t, const Eigen::Ref<const Mat>& Y, Eigen::Ref<Mat> F) override {
    p_.rhs(n, t, Y, F);
  }
  bool has_jacobian() const override { return false; }

 private:
  Problem& p_;
};

}  // namespace

// ---------------------------------------------------------------------------------------------
// Oracle: our ExplicitRungeKutta and ARKODE's ERKStep with the same table, same fixed steps.

TEST(ArkodeOracle, OurExplicitStepsEqualErkStepWithTheSameTableau) {
  auto bruss = problem("brusselator");  // nonlinear, 2000 steps of h = 0.01 over [0, 20]
  const double h = 0.01, T = 20.0;
  for (const char* m : {"merson", "higham-hall", "rk4", "dopri5"}) {
    const ButcherTableau* tab = find_tableau(m);
    ASSERT_NE(tab, nullptr) << m;
    auto ours = make_integrator(m);
    ours->set_fixed_step(h);
    ours->initialize(*bruss, 0.0, bruss->initial_state());
    ours->advance_to(T);
    const Vec y_ark = arkode_fixed_step_solution(*tab, *bruss, 0.0, bruss->initial_state(), h, T);
    const double d = max_relative_difference(ours->state(), y_ark);
    std::printf("%s vs ERKStep after %lld steps: max relative difference %.2e\n", m,
                static_cast<long long>(ours->stats().steps), d);
    EXPECT_LT(d, 1e-12) << m;
    EXPECT_EQ(ours->stats().steps, 2000) << m;
  }
}

// sdirk4 (our stage-by-stage Newton) against ARKODE's ARKODE_SDIRK_5_3_4 (the same Hairer-Wanner
// tableau), both in fixed steps with stage equations solved far below the comparison bound.
TEST(ArkodeOracle, OurSdirk4EqualsArkodeSdirk534InFixedSteps) {
  auto bruss = problem("brusselator");
  const double h = 0.02, T = 10.0;
  auto ours = make_integrator("sdirk4");
  ours->set_fixed_step(h);
  ours->set_tolerances(1e-14, 1e-14);
  ours->initialize(*bruss, 0.0, bruss->initial_state());
  ours->advance_to(T);
  auto ark = make_integrator("arkode:ARKODE_SDIRK_5_3_4");
  ASSERT_NE(ark, nullptr);
  ark->set_fixed_step(h);
  ark->set_tolerances(1e-14, 1e-14);
  ark->initialize(*bruss, 0.0, bruss->initial_state());
  ark->advance_to(T);
  const double d = max_relative_difference(ours->state(), ark->state());
  std::printf("sdirk4 vs ARKODE_SDIRK_5_3_4 after %lld steps: max relative difference %.2e\n",
              static_cast<long long>(ours->stats().steps), d);
  EXPECT_LT(d, 1e-10);
  EXPECT_EQ(ours->stats().steps, 500);
}

TEST(ArkodeOracle, TheComparisonSeesAChangedWeight) {
  // The same comparison with one pair of Merson's weights moved by 1e-3 (still consistent,
  // sum b = 1, but of order 1) must fail by far: the oracle is sensitive.
  ButcherTableau changed = *find_tableau("merson");
  changed.b[0] += 1e-3;
  changed.b[4] -= 1e-3;
  auto bruss = problem("brusselator");
  auto ours = make_integrator("merson");
  ours->set_fixed_step(0.01);
  ours->initialize(*bruss, 0.0, bruss->initial_state());
  ours->advance_to(20.0);
  const Vec y_ark = arkode_fixed_step_solution(changed, *bruss, 0.0, bruss->initial_state(), 0.01, 20.0);
  EXPECT_GT(max_relative_difference(ours->state(), y_ark), 1e-6);
}

TEST(ArkodeOracle, ReinitialisationKeepsTableAndStep) {
  // reset_history() re-initialises ERKStep; the fixed step and the table must survive it, and the
  // counters must add up across the two segments.
  auto bruss = problem("brusselator");
  const ButcherTableau* tab = find_tableau("higham-hall");
  auto ours = make_integrator("higham-hall");
  auto ark = make_arkode_integrator(*tab);
  for (auto* integ : {ours.get(), ark.get()}) {
    integ->set_fixed_step(0.01);
    integ->initialize(*bruss, 0.0, bruss->initial_state());
    integ->advance_to(10.0);
    integ->reset_history();
    integ->advance_to(20.0);
  }
  EXPECT_LT(max_relative_difference(ours->state(), ark->state()), 1e-12);
  EXPECT_EQ(ark->stats().steps, 2000);
  EXPECT_EQ(ark->time(), 20.0);
  // Two starts of 7 stages, then 6 new ones per step (FSAL), in both.
  EXPECT_EQ(ours->stats().f_evals, 2 * 7 + 1998 * 6);
  EXPECT_EQ(ark->stats().f_evals, ours->stats().f_evals);
}

TEST(ArkodeOracle, FullyImplicitTableauIsRefused) {
  for (const auto& t : all_tableaux()) {
    bool lower = true;
    for (int i = 0; i < t.stages; ++i)
      for (int j = i + 1; j < t.stages; ++j) lower = lower && t.a(i, j) == 0.0;
    if (lower) {
      EXPECT_NO_THROW(make_arkode_integrator(t)) << t.method;
    } else {
      EXPECT_THROW(make_arkode_integrator(t), std::invalid_argument) << t.method;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// CVODE against the Test Set references (docs/references/integrators.md §5).

struct CvodeCase {
  const char* problem;
  double rtol, atol;
};

TEST(Cvode, BdfReachesTheTestSetReferences) {
  // Bound: the global error of a local-error controller is a modest multiple of the tolerance;
  // measured 5-25 tolerance units at rtol 1e-8, so 100 leaves room for platform differences but
  // not for a wrong tolerance, order or Jacobian. Tolerance proportionality: 100x tighter
  // tolerances must give a >= 5x smaller error (measured 17-80x).
  for (const CvodeCase& c : {CvodeCase{"hires", 1e-8, 1e-14}, CvodeCase{"vdpol", 1e-8, 1e-14},
                             CvodeCase{"orego", 1e-8, 1e-14}}) {
    auto p = problem(c.problem);
    const auto ref = p->reference(p->t_end());
    ASSERT_TRUE(ref.has_value()) << c.problem;
    const RunResult r = run_adaptive("cvode-bdf", *p, c.rtol, c.atol, p->t_end());
    const double e = scaled_error(r.y, *ref, c.rtol, c.atol);
    const double abs_err = (r.y - *ref).cwiseAbs().maxCoeff();
    const RunResult tight = run_adaptive("cvode-bdf", *p, c.rtol / 100, c.atol / 100, p->t_end());
    const double abs_tight = (tight.y - *ref).cwiseAbs().maxCoeff();
    std::printf("cvode-bdf %s rtol %.0e: max abs error %.2e = %.1f tolerance units, %lld steps, "
                "%lld f evals, %lld Jacobians, %lld LU, %lld rejected; rtol %.0e: %.2e\n",
                c.problem, c.rtol, abs_err, e, static_cast<long long>(r.stats.steps),
                static_cast<long long>(r.stats.f_evals), static_cast<long long>(r.stats.jacobian_evals),
                static_cast<long long>(r.stats.lu_decompositions),
                static_cast<long long>(r.stats.rejected_steps), c.rtol / 100, abs_tight);
    EXPECT_LT(e, 100.0) << c.problem;
    EXPECT_LT(abs_tight, abs_err / 5) << c.problem;
    // Counters mapped from CVODE: an analytic Jacobian, so every f call is one state.
    EXPECT_GT(r.stats.jacobian_evals, 0) << c.problem;
    EXPECT_GE(r.stats.lu_decompositions, r.stats.jacobian_evals) << c.problem;
    EXPECT_GE(r.stats.newton_iterations, r.stats.steps) << c.problem;
    EXPECT_GT(r.stats.rejected_steps, 0) << c.problem;
    EXPECT_EQ(r.stats.f_evals, r.stats.rhs_calls) << c.problem;
  }
}

TEST(Cvode, AdamsIsAccurateOnANonStiffProblem) {
  auto p = problem("brusselator");
  const RunResult r = run_adaptive("cvode-adams", *p, 1e-10, 1e-12, p->t_end());
  const double e = (r.y - *p->reference(p->t_end())).cwiseAbs().maxCoeff();
  std::printf("cvode-adams brusselator rtol 1e-10: max abs error %.2e, %lld steps\n", e,
              static_cast<long long>(r.stats.steps));
  EXPECT_LT(e, 1e-7);
}

TEST(Cvode, RoberReferenceIsReproducedAtTightTolerance) {
  // How the stored ROBER value was checked: cvode-bdf at rtol 1e-12 (atol 1e-24, below every
  // component) agrees with the Test Set value to 6e-11 relative, and the deviation shrinks
  // steadily with the tolerance (2.4e-9, 4.0e-10, 6.3e-11, 1.0e-11 at 1e-10 ... 1e-13).
  auto p = problem("rober");
  const RunResult r = run_adaptive("cvode-bdf", *p, 1e-12, 1e-24, 1e11);
  const double d = max_relative_difference(r.y, *p->reference(1e11));
  std::printf("cvode-bdf rober t = 1e11, rtol 1e-12: max relative difference %.2e\n", d);
  EXPECT_LT(d, 1e-9);
}

TEST(Cvode, DifferenceJacobianIsOneBatchedCall) {
  auto hires = problem("hires");
  WithoutJacobian p(*hires);
  auto integ = make_integrator("cvode-bdf");
  integ->set_adaptive(1e-8, 1e-14, 1e-6);
  integ->initialize(p, 0.0, hires->initial_state());
  integ->advance_to(hires->t_end());
  const Statistics& s = integ->stats();
  ASSERT_GT(s.jacobian_evals, 0);
  // Every Jacobian is one call with 8 states; every other call has one state.
  EXPECT_EQ(s.f_evals - s.rhs_calls, s.jacobian_evals * (8 - 1));
  const RunResult analytic = run_adaptive("cvode-bdf", *hires, 1e-8, 1e-14, hires->t_end());
  const double e = scaled_error(integ->state(), *hires->reference(hires->t_end()), 1e-8, 1e-14);
  std::printf("cvode-bdf hires with a difference Jacobian: %.1f tolerance units (analytic: %.1f)\n", e,
              scaled_error(analytic.y, *hires->reference(hires->t_end()), 1e-8, 1e-14));
  EXPECT_LT(e, 100.0);
}

TEST(Cvode, ResetHistoryRestartsAtTheCurrentState) {
  // The ship's rudder changes at control instants: reset_history() re-initialises CVODE there.
  // The solution stays accurate, the restarts cost steps, and the counters keep adding up.
  auto p = problem("hires");
  const double T = p->t_end();
  auto integ = make_integrator("cvode-bdf");
  integ->set_adaptive(1e-8, 1e-14, 1e-6);
  integ->initialize(*p, 0.0, p->initial_state());
  std::int64_t last_f = 0, last_jac = 0;
  for (int k = 1; k <= 10; ++k) {
    ASSERT_TRUE(integ->advance_to(k == 10 ? T : T * k / 10.0));
    EXPECT_GT(integ->stats().f_evals, last_f);
    EXPECT_GT(integ->stats().jacobian_evals, last_jac) << "a restart evaluates a new Jacobian";
    last_f = integ->stats().f_evals;
    last_jac = integ->stats().jacobian_evals;
    const Statistics before = integ->stats();
    integ->reset_history();
    EXPECT_EQ(integ->stats().jacobian_evals, before.jacobian_evals) << "banked, not doubled";
    EXPECT_EQ(integ->stats().newton_iterations, before.newton_iterations);
  }
  EXPECT_EQ(integ->time(), T);
  EXPECT_LT(scaled_error(integ->state(), *p->reference(T), 1e-8, 1e-14), 100.0);
}

TEST(Cvode, ResetHistoryRestartsWithASmallFirstStep) {
  // Re-initialised, BDF starts again at order 1 with a small step; without it, it keeps its step.
  auto p = problem("hires");
  auto first_step_after = [&](bool reset) {
    auto integ = make_integrator("cvode-bdf");
    integ->set_adaptive(1e-8, 1e-14, 1e-6);
    integ->initialize(*p, 0.0, p->initial_state());
    integ->advance_to(200.0);
    const double h_before = integ->stats().last_h;
    if (reset) integ->reset_history();
    int steps = 0;
    integ->advance_to(321.8122, [&](double, const Vec&) { return ++steps == 1; });
    return integ->stats().last_h / h_before;
  };
  const double kept = first_step_after(false), restarted = first_step_after(true);
  std::printf("cvode-bdf: first step after t = 200 / the step before: %.3g kept, %.3g reset\n", kept,
              restarted);
  EXPECT_GT(kept, 0.5);
  EXPECT_LT(restarted, 0.1);
}

TEST(Cvode, StopConditionHaltsAtTheInternalStep) {
  auto p = problem("vdpol");
  auto integ = make_integrator("cvode-bdf");
  integ->set_adaptive(1e-6, 1e-10, 1e-6);
  integ->initialize(*p, 0.0, p->initial_state());
  const bool reached = integ->advance_to(2000.0, [](double, const Vec& y) { return y(0) < 0; });
  EXPECT_FALSE(reached);
  EXPECT_LT(integ->state()(0), 0.0);
  EXPECT_GE(integ->previous_state()(0), 0.0);
  EXPECT_GT(integ->time(), integ->previous_time());
  EXPECT_LT(integ->time(), 2000.0);
  // It continues from there.
  EXPECT_TRUE(integ->advance_to(2000.0));
  EXPECT_EQ(integ->time(), 2000.0);
}

TEST(Cvode, IsAdaptiveOnly) {
  for (const char* m : {"cvode-bdf", "cvode-adams"}) {
    auto integ = make_integrator(m);
    ASSERT_NE(integ, nullptr) << m;
    EXPECT_FALSE(integ->supports_fixed_step());
    EXPECT_TRUE(integ->supports_error_estimation());
    EXPECT_THROW(integ->set_fixed_step(0.01), std::invalid_argument);
  }
}

TEST(Cvode, CallbackExceptionPropagates) {
  // A force evaluation that fails (e.g. an LCM timeout) surfaces as the same exception, not as a
  // SUNDIALS error code.
  struct Failing final : Problem {
    int calls = 0;
    int size() const override { return 1; }
    void rhs(int n, const double*, const Eigen::Ref<const Mat>& Y, Eigen::Ref<Mat> F) override {
      if (++calls > 20) throw std::runtime_error("hull process timed out");
      for (int i = 0; i < n; ++i) F(0, i) = -Y(0, i);
    }
  } p;
  auto integ = make_integrator("cvode-bdf");
  integ->set_adaptive(1e-6, 1e-8, 1e-3);
  Vec y(1);
  y << 1.0;
  integ->initialize(p, 0.0, y);
  EXPECT_THROW(
      {
        try {
          integ->advance_to(100.0);
        } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "hull process timed out");
          throw;
        }
      },
      std::runtime_error);
}

// ---------------------------------------------------------------------------------------------
// ARKODE with its built-in tables.

TEST(Arkode, DormandPrinceReturnsToTheStartOfTheArenstorfOrbit) {
  // One period of the orbit: y(T) = y(0). The error is measured in tolerance units; the orbit's
  // close lunar passages amplify local errors: measured 4.7e3, 2.05e4 and 2.13e4 tolerances at
  // 1e-8, 1e-10 and 1e-12 (deterministic; ARKODE's own arithmetic), bound 3e4 just outside. It must
  // shrink with the tolerance (measured 23x and 96x per step of 100).
  auto p = problem("arenstorf");
  const Vec y0 = p->initial_state();
  double previous = 1e300;
  for (double tol : {1e-8, 1e-10, 1e-12}) {
    const RunResult r = run_adaptive("arkode:ARKODE_DORMAND_PRINCE_7_4_5", *p, tol, tol, p->t_end(), 1e-4);
    const double e = (r.y - y0).cwiseAbs().maxCoeff();
    std::printf("arkode DP5 arenstorf tol %.0e: |y(T) - y(0)| = %.2e (%.0f tol), %lld steps, "
                "%lld rejected\n",
                tol, e, e / tol, static_cast<long long>(r.stats.steps),
                static_cast<long long>(r.stats.rejected_steps));
    EXPECT_LT(e, 3e4 * tol) << tol;
    EXPECT_LT(e, previous / 10) << tol;
    previous = e;
  }
}

TEST(Arkode, UnknownTableIsNullAndSilent) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(make_integrator("arkode:ARKODE_NO_SUCH_TABLE_7_4_5"), nullptr);
  EXPECT_EQ(make_integrator("arkode:"), nullptr);
  EXPECT_EQ(make_integrator("arkode:DORMAND_PRINCE_7_4_5"), nullptr);  // the ARKODE_ prefix is part of the name
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_NE(make_integrator("arkode:ARKODE_DORMAND_PRINCE_7_4_5"), nullptr);
  // Every listed name loads, with its order and embedding.
  for (const auto& name : arkode_table_names()) {
    auto integ = make_integrator("arkode:" + name);
    ASSERT_NE(integ, nullptr) << name;
    EXPECT_EQ(integ->name(), "arkode:" + name);
    EXPECT_GT(integ->order(), 0) << name;
  }
  EXPECT_EQ(arkode_table_names().size(), 15u + 23u);  // 6.4.1: ERK ids 0-14, DIRK ids 100-122
  EXPECT_EQ(arkode_table_names(true).size(), 23u);
}

namespace {
// A 2-D nonlinear oscillator with an exact solution: rotation at the rate w = 1 + r^2, r constant.
struct NonlinearRotation final : Problem {
  int size() const override { return 2; }
  void rhs(int n, const double*, const Eigen::Ref<const Mat>& Y, Eigen::Ref<Mat> F) override {
    for (int i = 0; i < n; ++i) {
      const double w = 1 + Y(0, i) * Y(0, i) + Y(1, i) * Y(1, i);
      F(0, i) = -w * Y(1, i);
      F(1, i) = w * Y(0, i);
    }
  }
  bool has_jacobian() const override { return true; }
  void jacobian(double, const Eigen::Ref<const Vec>& y, Eigen::Ref<Mat> J) override {
    const double w = 1 + y.squaredNorm();
    J << -2 * y(0) * y(1), -w - 2 * y(1) * y(1), w + 2 * y(0) * y(0), 2 * y(0) * y(1);
  }
};
}  // namespace

namespace {
// The fixed-step global error on NonlinearRotation over [0, 5] with n steps (NaN if a Newton
// iteration failed at that step), `tol` weighting the DIRK stages' Newton test.
double rotation_error(const std::string& method, int n, double tol) {
  NonlinearRotation p;
  auto integ = make_integrator(method);
  integ->set_fixed_step(5.0 / n);
  integ->set_tolerances(tol, tol);
  Vec y(2);
  y << 0.6, 0.0;
  integ->initialize(p, 0.0, y);
  try {
    integ->advance_to(5.0);
  } catch (const IntegrationError&) {
    return std::nan("");
  }
  const double w = 1.36;
  return std::hypot(integ->state()(0) - 0.6 * std::cos(5 * w), integ->state()(1) - 0.6 * std::sin(5 * w));
}

// Least-squares slope of log(error) against log(h) over the errors in (lo, hi): the order.
double fitted_order(const std::string& method, double tol, double lo, double hi) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int m = 0;
  for (int n = 8; n <= 8192; n *= 2) {
    const double e = rotation_error(method, n, tol);
    if (!(e > lo && e < hi)) continue;
    const double x = std::log(5.0 / n), y = std::log(e);
    sx += x; sy += y; sxx += x * x; sxy += x * y;
    ++m;
  }
  if (m < 3) return 0;
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}
}  // namespace

TEST(Arkode, EveryExplicitTableHasItsOrderInFixedSteps) {
  // Catches ERKStep's false-FSAL shortcut (without_false_fsal in sundials.cpp): without the
  // workaround Verner 6(5) measures 3, rk4 and Merson drift from ours (ArkodeOracle).
  ASSERT_EQ(arkode_table_names(false).size(), 15u);
  for (const auto& name : arkode_table_names(false)) {
    const int q = make_integrator("arkode:" + name)->order();
    const double order = fitted_order("arkode:" + name, 1e-10, 1e-13, 1e-2);
    std::printf("%-30s declared order %d, measured %.2f\n", name.c_str(), q, order);
    EXPECT_GT(order, q - 0.4) << name;  // pre-asymptotic super-convergence above is fine
    EXPECT_LT(order, q + 1.5) << name;
  }
}

TEST(Arkode, DiagonallyImplicitTablesInFixedSteps) {
  // ARKStep with a fixed step: the orders show while the error is above the Newton tolerance.
  for (const char* name : {"ARKODE_SDIRK_2_1_2", "ARKODE_KVAERNO_4_2_3", "ARKODE_QESDIRK436L2SA_6_3_4"}) {
    const std::string m = std::string("arkode:") + name;
    const int q = make_integrator(m)->order();
    const double order = fitted_order(m, 1e-12, 1e-10, 1e-2);
    std::printf("%-30s declared order %d, measured %.2f\n", name, q, order);
    EXPECT_NEAR(order, q, 0.3) << name;
  }
  EXPECT_EQ(rotation_error("arkode:ARKODE_KVAERNO_4_2_3", 16, 1e-12) > 0, true)
      << "h = 0.31 converges with 10 Newton iterations";
}

TEST(Arkode, DirkTableRunsImplicitOnAStiffProblem) {
  auto p = problem("hires");
  const RunResult r = run_adaptive("arkode:ARKODE_SDIRK_5_3_4", *p, 1e-8, 1e-14, p->t_end());
  const double e = scaled_error(r.y, *p->reference(p->t_end()), 1e-8, 1e-14);
  std::printf("arkode SDIRK_5_3_4 hires rtol 1e-8: %.2f tolerance units, %lld steps, %lld Newton\n", e,
              static_cast<long long>(r.stats.steps), static_cast<long long>(r.stats.newton_iterations));
  EXPECT_LT(e, 100.0);
  EXPECT_GT(r.stats.newton_iterations, 0);
  EXPECT_GT(r.stats.jacobian_evals, 0);
}

TEST(Arkode, FixedStepLandsOnTheGrid) {
  auto p = problem("brusselator");
  auto integ = make_integrator("arkode:ARKODE_BOGACKI_SHAMPINE_4_2_3");
  integ->set_fixed_step(0.1);
  integ->initialize(*p, 0.0, p->initial_state());
  for (int k = 1; k <= 10; ++k) {
    ASSERT_TRUE(integ->advance_to(0.5 * k));
    EXPECT_DOUBLE_EQ(integ->time(), 0.5 * k);
  }
  EXPECT_EQ(integ->stats().steps, 50);
  EXPECT_THROW(integ->advance_to(5.05), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Our stiff methods against the same references, adaptive (docs/references/integrators.md §5). Measured over the 18
// runs (3 methods x 3 problems x 2 tolerances): 0.00-1.85 tolerance units (kaps-rentrop on vdpol
// at 1e-7 the largest); the bound, 4 units, sits about 2x outside, where CVODE itself (above) is
// at 3.5-41 units. Tighter tolerance must take more steps. (A proportionality bound on the errors is not asserted here: kaps-rentrop is 0.06 units
// at 1e-5 on vdpol by cancellation, so the 1e-7 run, at 1.85 units, is only 3x better.)
TEST(OurStiffMethods, ReachTheTestSetReferences) {
  for (const char* method : {"radau-iia-3", "sdirk4", "kaps-rentrop"}) {
    for (const char* name : {"hires", "vdpol", "orego"}) {
      auto p = problem(name);
      const auto ref = p->reference(p->t_end());
      ASSERT_TRUE(ref.has_value()) << name;
      std::int64_t previous_steps = 0;
      for (double rtol : {1e-5, 1e-7}) {
        const double atol = 1e-3 * rtol;
        const RunResult r = run_adaptive(method, *p, rtol, atol, p->t_end());
        const double e = scaled_error(r.y, *ref, rtol, atol);
        std::printf("%s on %s at rtol %.0e: %.2f tolerance units, %lld steps, %lld f-evals\n",
                    method, name, rtol, e, static_cast<long long>(r.stats.steps),
                    static_cast<long long>(r.stats.f_evals));
        EXPECT_LT(e, 4.0) << method << " on " << name << " at rtol " << rtol;
        EXPECT_GT(r.stats.steps, 2 * previous_steps) << method << " on " << name;
        previous_steps = r.stats.steps;
      }
    }
  }
}
