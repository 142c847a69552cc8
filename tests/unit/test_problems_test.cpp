// The standard test problems: analytic Jacobians against differences, batched evaluation, the
// option rules of make_problem(), the Brusselator reference, and the ship-roll model's physics
// (natural period, steady resonant roll, capsize beyond the angle of vanishing stability).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "shipsim/integrator.hpp"
#include "shipsim/sundials_integrator.hpp"
#include "test_problems.hpp"

using namespace shipsim::ode;

namespace {

Vec f_at(TestProblem& p, double t, const Vec& y) {
  Mat F(y.size(), 1);
  p.rhs(1, &t, y, F);
  return F.col(0);
}

// Central differences, step relative to each component's size.
Mat difference_jacobian(TestProblem& p, double t, const Vec& y) {
  const auto n = y.size();
  Mat J(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double d = 1e-6 * std::max(std::abs(y(j)), 1e-3);
    Vec yp = y, ym = y;
    yp(j) += d;
    ym(j) -= d;
    J.col(j) = (f_at(p, t, yp) - f_at(p, t, ym)) / (2 * d);
  }
  return J;
}

void expect_jacobian_matches(TestProblem& p, double t, const Vec& y, const std::string& where) {
  Mat J(y.size(), y.size());
  J.setConstant(std::nan(""));
  p.jacobian(t, y, J);
  const Mat D = difference_jacobian(p, t, y);
  const double scale = D.cwiseAbs().maxCoeff() + 1.0;
  EXPECT_LT((J - D).cwiseAbs().maxCoeff(), 1e-6 * scale) << p.name() << " " << where << "\nJ =\n"
                                                          << J << "\ndifferences =\n" << D;
}

}  // namespace

TEST(TestProblems, AnalyticJacobiansMatchDifferences) {
  ASSERT_EQ(problem_names().size(), 10u);
  for (const auto& name : problem_names()) {
    auto p = make_problem(name);
    ASSERT_NE(p, nullptr) << name;
    EXPECT_EQ(p->name(), name);
    EXPECT_TRUE(p->has_jacobian());
    ASSERT_EQ(p->initial_state().size(), p->size()) << name;
    expect_jacobian_matches(*p, p->t0(), p->initial_state(), "at the initial state");
    // And along the solution, where the nonlinear terms are active.
    auto integ = make_integrator("cvode-bdf");
    integ->set_adaptive(1e-8, 1e-12, 1e-8);
    integ->initialize(*p, p->t0(), p->initial_state());
    const double t1 = p->t0() + 0.1 * (p->t_end() - p->t0());
    integ->advance_to(t1);
    expect_jacobian_matches(*p, t1, integ->state(), "at t = " + std::to_string(t1));
  }
}

TEST(TestProblems, BatchedEvaluationEqualsOneAtATime) {
  for (const auto& name : problem_names()) {
    auto p = make_problem(name);
    const auto n = p->size();
    Mat Y(n, 3), F(n, 3);
    const double t[3] = {0.3, 1.7, 2.9};
    for (int k = 0; k < 3; ++k) Y.col(k) = p->initial_state() * (1.0 + 0.1 * k) + Vec::Constant(n, 0.01 * k);
    p->rhs(3, t, Y, F);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(F.col(k), f_at(*p, t[k], Y.col(k))) << name << " column " << k;
    }
  }
}

TEST(TestProblems, OptionsAndReferences) {
  EXPECT_EQ(make_problem("no-such-problem"), nullptr);
  ProblemOptions mu;
  mu.mu = 10.0;
  EXPECT_THROW(make_problem("hires", mu), std::invalid_argument);
  auto vdp10 = make_problem("vdpol", mu);
  EXPECT_FALSE(vdp10->reference(2000.0).has_value()) << "the VDPOLM reference is for mu = 1000 only";
  EXPECT_TRUE(make_problem("vdpol")->reference(2000.0).has_value());
  ProblemOptions lam;
  lam.lambda = -5.0;
  EXPECT_THROW(make_problem("vdpol", lam), std::invalid_argument);
  auto lin = make_problem("linear", lam);
  EXPECT_DOUBLE_EQ((*lin->reference(0.7))(0), std::exp(-3.5));
  auto pr = make_problem("prothero-robinson", lam);
  EXPECT_DOUBLE_EQ((*pr->reference(2.0))(0), std::sin(2.0));
  ProblemOptions roll;
  roll.roll_m0 = 0.0;
  EXPECT_THROW(make_problem("orego", roll), std::invalid_argument);
  EXPECT_NO_THROW(make_problem("ship-roll", roll));
  roll.roll_phi_v = -1.0;
  EXPECT_THROW(make_problem("ship-roll", roll), std::invalid_argument);
  EXPECT_FALSE(make_problem("hires")->reference(100.0).has_value());
}

TEST(TestProblems, BrusselatorReferenceIsReproduced) {
  // The stored value was computed here: our dopri5 at h = 1e-3 and 5e-4 (equal to 1e-15), ARKODE's
  // Fehlberg 7(8) at h = 2e-3 and adaptive at 1e-15, our Higham-Hall at h = 5e-4 agree within
  // 7e-14. Independent methods here: ARKODE Fehlberg 13_7_8 (fixed) and CVODE Adams (adaptive).
  auto p = make_problem("brusselator");
  const Vec ref = *p->reference(20.0);
  auto fehlberg = make_integrator("arkode:ARKODE_FEHLBERG_13_7_8");
  fehlberg->set_fixed_step(0.002);
  fehlberg->initialize(*p, 0.0, p->initial_state());
  fehlberg->advance_to(20.0);
  EXPECT_LT((fehlberg->state() - ref).cwiseAbs().maxCoeff(), 1e-12);
  auto adams = make_integrator("cvode-adams");
  adams->set_adaptive(1e-13, 1e-15, 1e-6);
  adams->initialize(*p, 0.0, p->initial_state());
  adams->advance_to(20.0);
  EXPECT_LT((adams->state() - ref).cwiseAbs().maxCoeff(), 1e-11);
}

namespace {

// Integrates ship-roll with dopri5 in fixed steps of h and calls `sample(t, phi)` after each; stops
// (returning false) once |phi| > 2 rad: capsized (past phi_v the cubic GZ drives phi to infinity
// in finite time).
template <class F>
bool roll_history(const ProblemOptions& o, double t_end, F sample) {
  auto p = make_problem("ship-roll", o);
  auto integ = make_integrator("dopri5");
  const double h = 0.01;
  integ->set_fixed_step(h);
  integ->initialize(*p, 0.0, p->initial_state());
  return integ->advance_to(t_end, [&](double t, const Vec& y) {
    sample(t, y(0));
    return std::abs(y(0)) > 2.0;
  });
}

}  // namespace

TEST(ShipRoll, FreeDecayHasTheVesselsRollPeriod) {
  // A small heel, no excitation: the roll period is 7.4 s / sqrt(1 - zeta^2) = 7.403 s to within
  // the cubic GZ's softening at 3 deg (~0.1 %).
  ProblemOptions o;
  o.roll_m0 = 0.0;
  o.roll_phi0 = 0.05;
  std::vector<double> crossings;  // downward zero crossings, interpolated
  double t_prev = 0, phi_prev = 0.05;
  roll_history(o, 60.0, [&](double t, double phi) {
    if (phi_prev > 0 && phi <= 0) crossings.push_back(t_prev + (t - t_prev) * phi_prev / (phi_prev - phi));
    t_prev = t;
    phi_prev = phi;
  });
  ASSERT_GE(crossings.size(), 7u);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  std::printf("ship-roll free decay: period %.4f s\n", period);
  EXPECT_NEAR(period, 7.4 / std::sqrt(1 - 0.03 * 0.03), 0.01);
}

TEST(ShipRoll, ResonantBeamSeaGivesASteadyModerateRoll) {
  std::vector<double> amplitude;  // max |phi| per 60 s window
  double window_max = 0;
  roll_history({}, 300.0, [&](double t, double phi) {
    window_max = std::max(window_max, std::abs(phi));
    if (std::fmod(t + 1e-9, 60.0) < 0.01) {
      amplitude.push_back(window_max);
      window_max = 0;
    }
  });
  ASSERT_EQ(amplitude.size(), 5u);
  std::printf("ship-roll resonant: amplitude per minute %.3f %.3f %.3f %.3f %.3f rad\n", amplitude[0],
              amplitude[1], amplitude[2], amplitude[3], amplitude[4]);
  // Steady (the last two minutes agree) and moderate: 10-25 deg, far from capsize at 69 deg.
  EXPECT_NEAR(amplitude[4], amplitude[3], 0.02 * amplitude[4]);
  EXPECT_GT(amplitude[4], 10 * M_PI / 180);
  EXPECT_LT(amplitude[4], 25 * M_PI / 180);
}

TEST(ShipRoll, CapsizesBeyondTheAngleOfVanishingStability) {
  ProblemOptions o;
  o.roll_m0 = 0.0;
  o.roll_phi0 = 1.25;  // beyond phi_v = 1.2
  double last = 0;
  EXPECT_FALSE(roll_history(o, 20.0, [&](double, double phi) { last = phi; })) << "capsized";
  EXPECT_GT(last, 2.0);
  o.roll_phi0 = 1.1;  // inside: it rights itself
  double max_neg = 0;
  EXPECT_TRUE(roll_history(o, 20.0, [&](double, double phi) { max_neg = std::min(max_neg, phi); }));
  EXPECT_LT(max_neg, 0.0);
  EXPECT_GT(max_neg, -1.2);
}
