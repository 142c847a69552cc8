// integrator.stiffness_test = robust (issue 25): the eigenvalue test's stage quotient
// |f(Y_j) - f(Y_i)| / |Y_j - Y_i| (paper eq. 43) is a Lipschitz quotient. Across a kink of f
// between the two stages it is as large as f's steepest slope there, with no fast mode in the
// solution; the robust test confirms each quotient beyond the threshold by the directional
// derivative of f at Y_j. The problems: a saturation (a steep band between two flat regimes) that
// the solution crosses once and again and again, where the Jacobian outside the band is zero;
// y' = -lambda y, whose quotient and derivative are both lambda exactly; van der Pol at mu = 1000,
// genuinely stiff; the Kepler orbit, smooth and not stiff.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "shipsim/integrator.hpp"
#include "stiffness_problems.hpp"

using namespace shipsim::ode;

namespace {
// y' = 1 + 0.5 sat(k (sin(2 pi y / L))): f steps from 0.5 to 1.5 and back in bands of width
// ~L/(pi k) around every multiple of L/2; outside them f is flat (J = 0), inside J ~ k. With
// k = 1e7 no step of 0.05 resolves a band; the solution crosses one every ~0.1-0.3 s.
struct Saturations final : Problem {
  Saturations(double k_, double L_) : k(k_), L(L_) {}
  int size() const override { return 1; }
  void rhs(int n, const double*, const Eigen::Ref<const Mat>& Y, Eigen::Ref<Mat> F) override {
    for (int i = 0; i < n; ++i) {
      F(0, i) = 1.0 + 0.5 * std::clamp(k * std::sin(2 * M_PI * Y(0, i) / L), -1.0, 1.0);
    }
  }
  double k, L;
};
struct Linear final : Problem {
  explicit Linear(double l) : lambda(l) {}
  int size() const override { return 1; }
  void rhs(int n, const double*, const Eigen::Ref<const Mat>& Y, Eigen::Ref<Mat> F) override {
    for (int i = 0; i < n; ++i) F(0, i) = -lambda * Y(0, i);
  }
  double lambda;
};
using test_odes::Kepler;
using test_odes::VanDerPol;
struct Outcome {
  Statistics stats;
  Vec y;
};
// fixed > 0: that step; else adaptive at rtol = atol = 1e-6.
Outcome run(Problem& p, const std::string& method, const Vec& y0, double T, double fixed,
            SolverOptions::StiffnessTest test) {
  auto integ = make_integrator(method);
  SolverOptions o;
  o.stiffness_test = test;
  integ->set_options(o);
  if (fixed > 0) {
    integ->set_fixed_step(fixed);
  } else {
    integ->set_adaptive(1e-6, 1e-6, 1e-4);
  }
  integ->initialize(p, 0.0, y0);
  integ->advance_to(T);
  return {integ->stats(), integ->state()};
}
Vec scalar(double v) { return Vec::Constant(1, v); }
constexpr auto kPaper = SolverOptions::StiffnessTest::kPaper;
constexpr auto kRobust = SolverOptions::StiffnessTest::kRobust;
}  // namespace

TEST(RobustStiffness, ASaturationCrossedInsideAStepFoolsThePaperTestNotTheRobustOne) {
  // Bands of slope ~ k pi / L ~ 8500 and width ~ 1e-4, every 0.185 in y: no step of 0.05
  // resolves one, so h|lambda| outside them is 0 and the flags the paper's test raises are the
  // bands between two stages.
  Saturations p(1000, 0.37);
  std::int64_t flagged = 0;
  for (const char* method : {"higham-hall", "merson", "dopri5"}) {
    const Outcome paper = run(p, method, scalar(0.01), 20.0, 0.05, kPaper);
    const Outcome robust = run(p, method, scalar(0.01), 20.0, 0.05, kRobust);
    flagged += paper.stats.stiff_eigen_steps;
    EXPECT_GT(paper.stats.stiff_eigen_steps, 0) << method;
    EXPECT_GT(paper.stats.max_h_lambda, 5.0) << method;  // beyond every method's threshold
    EXPECT_EQ(robust.stats.stiff_eigen_steps, 0) << method;
    EXPECT_EQ(robust.stats.stiff_eigen_unconfirmed, paper.stats.stiff_eigen_steps) << method;
    // One evaluation per candidate, and nothing else changes: the estimate steers no step of a
    // fixed-step explicit method.
    EXPECT_EQ(robust.stats.confirmation_f_evals, paper.stats.stiff_eigen_steps) << method;
    EXPECT_EQ(robust.stats.f_evals, paper.stats.f_evals + robust.stats.confirmation_f_evals) << method;
    EXPECT_EQ(robust.y(0), paper.y(0)) << method;
  }
  EXPECT_GE(flagged, 20);  // 1 + 25 + 1 measured when written
}

TEST(RobustStiffness, ALinearStiffModeIsConfirmedAtItsEigenvalue) {
  // y' = -1000 y with h = 0.005: h |lambda| = 5 beyond higham-hall's 4.0 on every step; the
  // quotient and the derivative are both exactly lambda (f is linear), so every flag stands.
  Linear p(1000.0);
  const Outcome paper = run(p, "higham-hall", scalar(1e-3), 0.1, 0.005, kPaper);
  const Outcome robust = run(p, "higham-hall", scalar(1e-3), 0.1, 0.005, kRobust);
  EXPECT_EQ(paper.stats.stiff_eigen_steps, 20);
  EXPECT_EQ(robust.stats.stiff_eigen_steps, 20);
  EXPECT_EQ(robust.stats.stiff_eigen_unconfirmed, 0);
  EXPECT_NEAR(robust.stats.max_h_lambda, 5.0, 5.0 * 1e-6);
  EXPECT_NEAR(paper.stats.max_h_lambda, 5.0, 5.0 * 1e-9);
}

TEST(RobustStiffness, VanDerPolStaysStiff) {
  VanDerPol p(1000.0);
  Vec y0(2);
  y0 << 2.0, 0.0;
  const Outcome paper = run(p, "higham-hall", y0, 2.0, 0, kPaper);
  const Outcome robust = run(p, "higham-hall", y0, 2.0, 0, kRobust);
  ASSERT_TRUE(paper.stats.stiff_eigen_detected);
  EXPECT_TRUE(robust.stats.stiff_eigen_detected);
  // The slow manifold's fast mode is real: the derivative confirms (nearly) every flag.
  EXPECT_GE(robust.stats.stiff_eigen_steps, paper.stats.stiff_eigen_steps * 9 / 10);
  EXPECT_LE(robust.stats.stiff_eigen_unconfirmed, paper.stats.stiff_eigen_steps / 10);
}

TEST(RobustStiffness, ASmoothNonStiffOrbitIsNeverFlaggedNorConfirmed) {
  Kepler p;
  Vec y0(4);
  y0 << 0.5, 0.0, 0.0, std::sqrt(3.0);  // eccentricity 0.5
  const Outcome robust = run(p, "higham-hall", y0, 20.0, 0, kRobust);
  EXPECT_EQ(robust.stats.stiff_eigen_steps, 0);
  EXPECT_EQ(robust.stats.confirmation_f_evals, 0);
}

TEST(RobustStiffness, MethodAutoSwitchesForTheBandsOnlyWithThePaperTest) {
  // Fixed step: auto redoes a step implicitly at once when h|lambda| passes its explicit
  // method's stability boundary ("unstable-step"). The paper's quotient across a band does
  // that for nothing, and the implicit method's Newton iteration then meets the band itself.
  struct Case {
    const char* method;
    double L;
  };
  for (const Case c : {Case{"auto:dopri5/radau-iia-3", 0.23}, Case{"auto:merson/radau-iia-3", 0.13}}) {
    Saturations p(1000, c.L);
    const Outcome paper = run(p, c.method, scalar(0.01), 20.0, 0.05, kPaper);
    const Outcome robust = run(p, c.method, scalar(0.01), 20.0, 0.05, kRobust);
    EXPECT_GT(paper.stats.switches, 0) << c.method;  // 11 each when written
    EXPECT_EQ(robust.stats.switches, 0) << c.method;
    EXPECT_GT(robust.stats.stiff_eigen_unconfirmed, 0) << c.method;
  }
  // The default auto (higham-hall / radau-iia-3) with bands every 0.085: the false switch ends
  // the run (the implicit stage iteration cannot converge across the band at h = 0.05); the
  // robust test never leaves the explicit method and reaches the end.
  Saturations p(1000, 0.17);
  EXPECT_THROW(run(p, "auto", scalar(0.01), 20.0, 0.05, kPaper), IntegrationError);
  const Outcome robust = run(p, "auto", scalar(0.01), 20.0, 0.05, kRobust);
  EXPECT_EQ(robust.stats.switches, 0);
  EXPECT_GT(robust.stats.stiff_eigen_unconfirmed, 0);
}
