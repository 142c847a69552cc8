// The paper's two stiffness tests (eqs. 39-44): both fire on van der Pol with mu = 1000 and stay
// silent on a non-stiff orbit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "shipsim/config.hpp"
#include "shipsim/integrator.hpp"
#include "shipsim/simulation.hpp"
#include "stiffness_problems.hpp"

using namespace shipsim;
using namespace shipsim::ode;

namespace {
using test_odes::Kepler;
using test_odes::VanDerPol;
Statistics run(Problem& p, const std::string& method, const Vec& y0, double T, bool dopri) {
  auto integ = make_integrator(method);
  SolverOptions o;
  o.dopri_counting = dopri;
  integ->set_options(o);
  integ->set_adaptive(1e-6, 1e-6, 1e-4);
  integ->initialize(p, 0.0, y0);
  integ->advance_to(T);
  return integ->stats();
}
}  // namespace

TEST(Stiffness, BothTestsFireOnVanDerPolWithMu1000) {
  VanDerPol p(1000.0);
  Vec y0(2);
  y0 << 2.0, 0.0;
  for (const char* m : {"dopri5", "higham-hall"}) {
    const Statistics s = run(p, m, y0, 20.0, true);
    EXPECT_TRUE(s.stiff_eigen_detected) << m;
    EXPECT_LT(s.stiff_eigen_first_t, 5.0) << m;
    // A step limited by stability sits on the boundary: h|lambda| ~ 3.3 (dopri5), 4.4 (hh).
    EXPECT_GT(s.max_h_lambda, 3.0) << m;
    EXPECT_TRUE(s.stiff_beta_detected) << m;
  }
  // An implicit method takes steps far beyond any explicit stability boundary.
  const Statistics r = run(p, "radau-iia-3", y0, 20.0, false);
  EXPECT_TRUE(r.stiff_eigen_detected);
  EXPECT_GT(r.max_h_lambda, 100.0);
  EXPECT_LT(r.steps, 2000);
  EXPECT_GT(r.mean_convergence_rate(), 0.0);
  EXPECT_LT(r.mean_convergence_rate(), 1.0);
}

TEST(Stiffness, SilentOnANonStiffOrbit) {
  Kepler p;
  Vec y0(4);
  const double e = 0.5;
  y0 << 1 - e, 0, 0, std::sqrt((1 + e) / (1 - e));
  for (const char* m : {"dopri5", "higham-hall", "merson", "sdirk4", "radau-iia-3"}) {
    const Statistics s = run(p, m, y0, 20.0, false);
    EXPECT_FALSE(s.stiff_eigen_detected) << m << " max h|lambda| " << s.max_h_lambda;
    EXPECT_FALSE(s.stiff_beta_detected) << m;
    EXPECT_LT(s.max_h_lambda, 2.0) << m;
  }
}

TEST(Stiffness, DetectionCanBeTurnedOff) {
  VanDerPol p(1000.0);
  Vec y0(2);
  y0 << 2.0, 0.0;
  auto integ = make_integrator("dopri5");
  SolverOptions o;
  o.stiffness_detection = false;
  integ->set_options(o);
  integ->set_adaptive(1e-6, 1e-6, 1e-4);
  integ->initialize(p, 0.0, y0);
  integ->advance_to(5.0);
  EXPECT_FALSE(integ->stats().stiff_eigen_detected);
  EXPECT_EQ(integ->stats().stiff_eigen_steps, 0);
}

namespace {
// y' = -lambda_n y with lambda constant over step n (t_n = n h, stages at t_n + c h with c < 1
// belong to step n): on a linear problem rk4's estimate from stages 2 and 3 is h lambda_n exactly,
// so a pattern of steps with h|lambda| = 2.75 (beyond rk4's threshold 2.7, inside its stability
// boundary 2.785) and 1.0 scripts exactly which steps the eigenvalue test flags.
struct ScriptedStiffness final : Problem {
  ScriptedStiffness(std::vector<bool> hits, double step) : pattern(std::move(hits)), h(step) {}
  int size() const override { return 1; }
  void rhs(int n, const double* t, const Eigen::Ref<const Mat>& Y, Eigen::Ref<Mat> F) override {
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<size_t>(std::max(0.0, std::floor(t[i] / h + 0.25)));
      const bool hit = k < pattern.size() && pattern[k];
      F(0, i) = -(hit ? 2.75 : 1.0) / h * Y(0, i);
    }
  }
  std::vector<bool> pattern;
  double h;
};
std::vector<bool> steps(std::initializer_list<std::pair<int, bool>> runs) {
  std::vector<bool> v;
  for (const auto& [n, hit] : runs) v.insert(v.end(), static_cast<size_t>(n), hit);
  return v;
}
Statistics scripted(const std::vector<bool>& pattern, bool dopri, double threshold = 0) {
  const double h = 0.1;
  ScriptedStiffness p(pattern, h);
  auto integ = make_integrator("rk4");
  SolverOptions o;
  o.dopri_counting = dopri;
  o.stiffness_threshold = threshold;
  integ->set_options(o);
  integ->set_fixed_step(h);
  Vec y0(1);
  y0 << 1.0;
  integ->initialize(p, 0.0, y0);
  integ->advance_to(h * static_cast<double>(pattern.size()));
  return integ->stats();
}
}  // namespace

// integrator.stiffness_counting = dopri (Hairer's dopri5.f): 15 flagged steps declare stiffness,
// 6 clean steps in a row reset the count; fewer clean steps do not.
TEST(Stiffness, DopriCountingNeedsFifteenHitsWithoutSixCleanStepsBetween) {
  // 15 in a row: detected at the end of the 15th step.
  Statistics s = scripted(steps({{3, false}, {15, true}, {5, false}}), true);
  EXPECT_TRUE(s.stiff_eigen_detected);
  EXPECT_NEAR(s.stiff_eigen_first_t, 1.8, 1e-9);
  EXPECT_EQ(s.stiff_eigen_steps, 15);
  EXPECT_NEAR(s.max_h_lambda, 2.75, 1e-9);
  // 14 in a row: not yet.
  s = scripted(steps({{3, false}, {14, true}, {5, false}}), true);
  EXPECT_FALSE(s.stiff_eigen_detected);
  EXPECT_EQ(s.stiff_eigen_steps, 14);
  // 14, then 6 clean steps (a reset), then 14: never 15 since a reset.
  s = scripted(steps({{14, true}, {6, false}, {14, true}, {3, false}}), true);
  EXPECT_FALSE(s.stiff_eigen_detected);
  EXPECT_EQ(s.stiff_eigen_steps, 28);
  // 14, then 5 clean steps (no reset), then 1: the 15th hit is step 20.
  s = scripted(steps({{14, true}, {5, false}, {1, true}, {3, false}}), true);
  EXPECT_TRUE(s.stiff_eigen_detected);
  EXPECT_NEAR(s.stiff_eigen_first_t, 2.0, 1e-9);
}

// integrator.stiffness_counting = each-step (the default, the paper's figures): the first flagged
// step declares it; integrator.stiffness_threshold moves the bound.
TEST(Stiffness, EachStepCountingAndTheThreshold) {
  Statistics s = scripted(steps({{4, false}, {1, true}, {4, false}}), false);
  EXPECT_TRUE(s.stiff_eigen_detected);
  EXPECT_NEAR(s.stiff_eigen_first_t, 0.5, 1e-9);
  EXPECT_EQ(s.stiff_eigen_steps, 1);
  // Threshold 2.8: 2.75 is no longer a hit; 2.7 (rk4's own) and 0.9 below 1.0: every step is.
  s = scripted(steps({{4, false}, {20, true}}), false, 2.8);
  EXPECT_FALSE(s.stiff_eigen_detected);
  EXPECT_EQ(s.stiff_eigen_steps, 0);
  s = scripted(steps({{4, false}, {20, true}}), false, 0.9);
  EXPECT_EQ(s.stiff_eigen_steps, 24);
  EXPECT_NEAR(s.stiff_eigen_first_t, 0.1, 1e-9);
}

// The scenario keys reach the solver options: integrator.stiffness_threshold and
// integrator.stiffness_counting.
TEST(Stiffness, ScenarioKeysSetThresholdAndCounting) {
  const std::string base = "[integrator]\nmethod = rk4\n";
  RunSettings d = RunSettings::from_config(Config::from_ini_text(base, "test"));
  EXPECT_EQ(d.solver.stiffness_threshold, 0.0);  // the method's own
  EXPECT_FALSE(d.solver.dopri_counting);
  RunSettings s = RunSettings::from_config(Config::from_ini_text(
      base + "stiffness_threshold = 3.1\nstiffness_counting = dopri\n", "test"));
  EXPECT_EQ(s.solver.stiffness_threshold, 3.1);
  EXPECT_TRUE(s.solver.dopri_counting);
}

// The second estimator's test (b) on an implicit method: sdirk4 carries a second error estimate
// (the paper's beta vector / 10). Over the Test Set's van der Pol interval (mu = 1000, t = 0..2000)
// it fires once the solution nears its first fast jump (half a period, (3 - 2 ln 2) mu / 2 = 807):
// measured first at t = 800.9, 108 of 714 steps below 1 (15 in a row needed); on the Kepler orbit
// (SilentOnANonStiffOrbit) it stays silent. Deterministic; the bounds allow for rounding moving
// one accepted step.
TEST(Stiffness, BetaTestFiresForAnImplicitMethod) {
  VanDerPol p(1000.0);
  Vec y0(2);
  y0 << 2.0, 0.0;
  const Statistics s = run(p, "sdirk4", y0, 2000.0, false);
  std::printf("sdirk4 on van der Pol mu 1000: beta test fired %d (first at t = %.4g, %lld of %lld steps)\n",
              s.stiff_beta_detected, s.stiff_beta_first_t, static_cast<long long>(s.stiff_beta_steps),
              static_cast<long long>(s.steps));
  EXPECT_TRUE(s.stiff_beta_detected);
  EXPECT_GT(s.stiff_beta_first_t, 790.0);
  EXPECT_LT(s.stiff_beta_first_t, 807.5);
  EXPECT_GE(s.stiff_beta_steps, 15);
}
