// Method auto (integrator/shipsim/auto_switching.hpp): it switches to its implicit method where
// the stiffness tests fire and back when the stiffness subsides, without chattering, in adaptive
// and fixed-step mode, and reaches the reference solution; every switch is in the statistics.
#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.hpp"
#include "shipsim/auto_switching.hpp"
#include "shipsim/integrator.hpp"
#include "test_problems.hpp"

using namespace shipsim::ode;

namespace {

Statistics run_adaptive(const std::string& method, Problem& p, const Vec& y0, double t_end,
                        double rtol, double atol, Vec* y_end = nullptr,
                        SolverOptions o = SolverOptions{}) {
  auto integ = make_integrator(method);
  integ->set_options(o);
  integ->set_adaptive(rtol, atol, 1e-4);
  integ->initialize(p, 0.0, y0);
  EXPECT_TRUE(integ->advance_to(t_end));
  if (y_end) *y_end = integ->state();
  return integ->stats();
}

// Switches alternate in direction, start with one to implicit and are in time order.
void expect_consistent_log(const Statistics& s) {
  ASSERT_EQ(static_cast<std::int64_t>(s.switch_log.size()), s.switches);
  for (size_t i = 0; i < s.switch_log.size(); ++i) {
    EXPECT_EQ(s.switch_log[i].to_implicit, i % 2 == 0) << "switch " << i;
    if (i > 0) {
      EXPECT_GE(s.switch_log[i].t, s.switch_log[i - 1].t) << "switch " << i;
    }
  }
  EXPECT_EQ(s.active_method, s.switches % 2 == 1 ? 1 : 0);
}

// y' = lambda(t) (y - cos t) - sin t, y(0) = 1: y = cos t for every lambda(t). With
// h|lambda(t)| = m + a sin(2 pi t / period) on a fixed step h the estimate oscillates across the
// switching thresholds: what hysteresis must not follow step by step.
struct OscillatingStiffness final : Problem {
  OscillatingStiffness(double h, double mean, double amplitude, double period = 1.0)
      : h_(h), m_(mean), a_(amplitude), p_(period) {}
  int size() const override { return 1; }
  double lambda(double t) const {
    return -(m_ + a_ * std::sin(2 * 3.14159265358979323846 * t / p_)) / h_;
  }
  void rhs(int n, const double* t, const Eigen::Ref<const Mat>& Y, Eigen::Ref<Mat> F) override {
    for (int i = 0; i < n; ++i) F(0, i) = lambda(t[i]) * (Y(0, i) - std::cos(t[i])) - std::sin(t[i]);
  }
  bool has_jacobian() const override { return true; }
  void jacobian(double t, const Eigen::Ref<const Vec>&, Eigen::Ref<Mat> J) override { J(0, 0) = lambda(t); }
  double h_, m_, a_, p_;
};

}  // namespace

TEST(AutoSwitching, RegisteredWithItsPairs) {
  auto a = make_integrator("auto");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->name(), "auto");
  EXPECT_EQ(a->order(), 5);        // higham-hall's until the first switch
  EXPECT_EQ(a->error_order(), 4);
  auto r = make_integrator("auto:dopri5/kaps-rentrop");
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->name(), "auto:dopri5/kaps-rentrop");
  EXPECT_DOUBLE_EQ(r->default_stiffness_threshold(), 3.25);  // dopri5's (Hairer)
  EXPECT_NE(make_integrator("auto:merson/sdirk4"), nullptr);
  // rk4 has no error estimate, kaps-rentrop-paper neither: fixed step only.
  EXPECT_FALSE(make_integrator("auto:rk4/radau-iia-3")->supports_error_estimation());
  EXPECT_FALSE(make_integrator("auto:higham-hall/kaps-rentrop-paper")->supports_error_estimation());
  // Not a pair of an explicit RK method and one of ours with a Jacobian.
  for (const char* bad : {"auto:", "auto:higham-hall", "auto:radau-iia-3/higham-hall",
                          "auto:higham-hall/cvode-bdf", "auto:higham-hall/dopri5",
                          "auto:auto/radau-iia-3", "auto:higham-hall/no-such-method"}) {
    EXPECT_EQ(make_integrator(bad), nullptr) << bad;
  }
}

TEST(AutoSwitching, VanDerPolMu1000SwitchesWhereTheTestsFireAndMeetsTheReference) {
  auto p = make_problem("vdpol");
  const Vec ref = *p->reference(2000.0);
  const double rtol = 1e-6, atol = 1e-9;
  Vec y;
  const Statistics s = run_adaptive("auto", *p, p->initial_state(), 2000.0, rtol, atol, &y);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(std::abs(y(i) - ref(i)), 10 * (atol + rtol * std::abs(ref(i)))) << "component " << i;
  }
  expect_consistent_log(s);
  // Stiff from the start: the explicit method is stability-limited within the initial transient.
  // The period of the relaxation oscillation is (3 - 2 ln 2) mu = 1614: the explicit method takes
  // the two fast jumps (t ~ 807, 1614) and the implicit one every slow branch, as LSODA does.
  ASSERT_GE(s.switches, 3);
  EXPECT_LE(s.switches, 9) << "no chattering";
  EXPECT_LT(s.switch_log[0].t, 0.1);
  for (const auto& w : s.switch_log) {
    if (w.to_implicit) {
      EXPECT_TRUE(w.reason == SwitchRecord::Reason::kEigen ||
                  w.reason == SwitchRecord::Reason::kEigenAndBeta) << to_string(w.reason);
      EXPECT_GT(w.h_lambda, 4.0);
    } else {
      EXPECT_EQ(w.reason, SwitchRecord::Reason::kStabilityMargin);
      EXPECT_LT(w.h_lambda, 0.5 * 4.394951);
      const bool at_a_jump = std::abs(w.t - 807) < 15 || std::abs(w.t - 1614) < 15;
      EXPECT_TRUE(at_a_jump) << "returned to explicit at t = " << w.t;
    }
  }
  // Where the test fires: no later than higham-hall alone declares stiffness (dopri5's 15 hits).
  SolverOptions dopri;
  dopri.dopri_counting = true;
  const Statistics hh = run_adaptive("higham-hall", *p, p->initial_state(), 20.0, rtol, atol, nullptr, dopri);
  ASSERT_TRUE(hh.stiff_eigen_detected);
  EXPECT_LE(s.switch_log[0].t, hh.stiff_eigen_first_t);
  // Far cheaper than the explicit method, and cheaper than the implicit one, at one tolerance.
  const Statistics radau = run_adaptive("radau-iia-3", *p, p->initial_state(), 2000.0, rtol, atol);
  EXPECT_LT(s.f_evals, radau.f_evals);
  EXPECT_LT(s.f_evals, hh.f_evals) << "higham-hall needs more over 20 time units than auto over 2000";
  EXPECT_GT(s.implicit_steps, 0);
  EXPECT_LT(s.implicit_steps, s.steps);
}

TEST(AutoSwitching, StiffnessPulseAdaptiveSwitchesInTheWindowAndBack) {
  auto p = make_problem("stiffness-pulse");
  for (const char* m : {"auto", "auto:dopri5/kaps-rentrop", "auto:higham-hall/sdirk4"}) {
    // At 1e-6 and looser radau-iia-3 alone steps over the fall of the stiffness at t = 6 with an
    // error estimate filtered by the stiff Jacobian of the step's start, and is off by ~0.1 there
    // (the RADAU5 estimate assumes J constant over the step); auto inherits that (docs/USER_GUIDE).
    const double tol = 1e-7;
    auto integ = make_integrator(m);
    integ->set_adaptive(tol, tol, 1e-3);
    integ->initialize(*p, 0.0, p->initial_state());
    // The analytic solution all along, at every half unit of time.
    for (int k = 1; k <= 20; ++k) {
      const double t = 0.5 * k;
      ASSERT_TRUE(integ->advance_to(t));
      EXPECT_LT(std::abs(integ->state()(0) - (*p->reference(t))(0)), 20 * tol) << m << " t = " << t;
    }
    const Statistics& s = integ->stats();
    expect_consistent_log(s);
    // |lambda| = 1 outside [3, 6.5], 1e4 on [3.5, 6]: once in, once out.
    ASSERT_EQ(s.switches, 2) << m;
    EXPECT_GT(s.switch_log[0].t, 3.0) << m;
    EXPECT_LT(s.switch_log[0].t, 3.5) << m;
    EXPECT_GT(s.switch_log[1].t, 6.0) << m;
    EXPECT_LT(s.switch_log[1].t, 9.0) << m;
    EXPECT_EQ(integ->stats().active_method, 0) << m;
  }
}

TEST(AutoSwitching, StiffnessPulseFixedStep) {
  auto p = make_problem("stiffness-pulse");
  const double h = 0.01;
  // The explicit method alone is unstable in the window (h|lambda| up to 100 > 4.39) ...
  {
    auto hh = make_integrator("higham-hall");
    hh->set_fixed_step(h);
    hh->initialize(*p, 0.0, p->initial_state());
    EXPECT_THROW(hh->advance_to(10.0), IntegrationError);
  }
  // ... auto redoes the first unstable step implicitly, and returns after the window.
  auto integ = make_integrator("auto");
  integ->set_fixed_step(h);
  integ->set_tolerances(1e-10, 1e-10);
  integ->initialize(*p, 0.0, p->initial_state());
  ASSERT_TRUE(integ->advance_to(10.0));
  EXPECT_EQ(integ->time(), 10.0);
  EXPECT_LT(std::abs(integ->state()(0) - (*p->reference(10.0))(0)), 1e-9);
  const Statistics& s = integ->stats();
  expect_consistent_log(s);
  ASSERT_EQ(s.switches, 2);
  // h|lambda| passes the boundary 4.395 where s(t) = 4.395 / (h 9999), t = 3.068.
  EXPECT_EQ(s.switch_log[0].reason, SwitchRecord::Reason::kUnstableStep);
  EXPECT_NEAR(s.switch_log[0].t, 3.06, 0.02);
  EXPECT_EQ(s.switch_log[1].reason, SwitchRecord::Reason::kStabilityMargin);
  EXPECT_GT(s.switch_log[1].t, 6.3);
  EXPECT_LT(s.switch_log[1].t, 6.7);
  EXPECT_EQ(s.steps, 1000);
  EXPECT_NEAR(static_cast<double>(s.implicit_steps), (s.switch_log[1].t - s.switch_log[0].t) / h, 2);
}

TEST(AutoSwitching, HysteresisAndBackOffBoundTheSwitches) {
  const double h = 0.01, T = 20.0;
  // h|lambda| in [2.8, 5.2]: past the threshold every period, never well inside (< 2.2): one
  // switch, and it stays implicit.
  {
    OscillatingStiffness p(h, 4.0, 1.2);
    auto integ = make_integrator("auto");
    integ->set_fixed_step(h);
    Vec y0(1);
    y0 << 1.0;
    integ->initialize(p, 0.0, y0);
    ASSERT_TRUE(integ->advance_to(T));
    EXPECT_EQ(integ->stats().switches, 1);
    EXPECT_LT(std::abs(integ->state()(0) - std::cos(T)), 1e-6);
  }
  // h|lambda| in [0.6, 5.4] with a period of 25 steps: both thresholds are crossed 80 times, the
  // calm phase is 10 steps long. Each return undone within a short explicit stretch doubles the
  // calm run the next one needs (back-off), so the switches stay few.
  {
    OscillatingStiffness p(h, 3.0, 2.4, 0.25);
    auto integ = make_integrator("auto");
    integ->set_fixed_step(h);
    Vec y0(1);
    y0 << 1.0;
    integ->initialize(p, 0.0, y0);
    ASSERT_TRUE(integ->advance_to(T));
    const Statistics& s = integ->stats();
    expect_consistent_log(s);
    std::printf("oscillating stiffness, 80 periods: %lld switches\n", static_cast<long long>(s.switches));
    EXPECT_GE(s.switches, 2);
    EXPECT_LE(s.switches, 5);
    EXPECT_LT(std::abs(integ->state()(0) - std::cos(T)), 1e-6);
  }
}

TEST(AutoSwitching, ReturnKeysAreHonoured) {
  // A stricter return (more calm steps, a smaller margin) returns later; a longer persistence
  // switches later.
  auto p = make_problem("stiffness-pulse");
  auto run = [&](SolverOptions o) {
    auto integ = make_integrator("auto");
    integ->set_options(o);
    integ->set_fixed_step(0.01);
    integ->initialize(*p, 0.0, p->initial_state());
    integ->advance_to(10.0);
    return integ->stats();
  };
  const Statistics base = run(SolverOptions{});
  SolverOptions late;
  late.auto_return_steps = 50;
  late.auto_return_fraction = 0.05;
  const Statistics l = run(late);
  ASSERT_EQ(base.switches, 2);
  ASSERT_EQ(l.switches, 2);
  EXPECT_GT(l.switch_log[1].t, base.switch_log[1].t + 0.3);
  // beta alone: the explicit steps redone at the boundary still send it implicit in fixed mode.
  SolverOptions beta;
  beta.auto_tests = SolverOptions::AutoTests::kBeta;
  EXPECT_GE(run(beta).switches, 2);
}

TEST(AutoSwitching, OrderOnANonStiffProblemIsTheExplicitMethods) {
  // y' = -2 t y^2, y = 1 / (1 + t^2): never stiff, so auto is higham-hall step for step.
  struct Riccati final : Problem {
    int size() const override { return 1; }
    void rhs(int n, const double* t, const Eigen::Ref<const Mat>& Y, Eigen::Ref<Mat> F) override {
      for (int i = 0; i < n; ++i) F(0, i) = -2 * t[i] * Y(0, i) * Y(0, i);
    }
  };
  for (int n : {16, 64}) {
    Vec ya, yh;
    for (const char* m : {"auto", "higham-hall"}) {
      Riccati p;
      auto integ = make_integrator(m);
      integ->set_fixed_step(3.0 / n);
      Vec y0(1);
      y0 << 1.0;
      integ->initialize(p, 0.0, y0);
      integ->advance_to(3.0);
      (std::string(m) == "auto" ? ya : yh) = integ->state();
      EXPECT_EQ(integ->stats().switches, 0);
    }
    EXPECT_EQ(ya(0), yh(0)) << n;  // bit-identical
  }
}

TEST(AutoSwitching, NoAllocationAcrossSwitches) {
  if (!shipsim::testing::counts_malloc()) GTEST_SKIP() << "malloc is the sanitizer's in this build";
  auto p = make_problem("stiffness-pulse");
  for (bool adaptive : {false, true}) {
    auto integ = make_integrator("auto");
    if (adaptive) integ->set_adaptive(1e-6, 1e-6, 1e-3); else integ->set_fixed_step(0.01);
    integ->initialize(*p, 0.0, p->initial_state());
    integ->advance_to(0.5);  // warm up
    const long before = shipsim::testing::allocation_count();
    for (int k = 2; k <= 20; ++k) integ->advance_to(0.5 * k);
    EXPECT_EQ(shipsim::testing::allocation_count() - before, 0) << (adaptive ? "adaptive" : "fixed");
    EXPECT_EQ(integ->stats().switches, 2);
  }
}
