// The paper's two stiffness tests (eqs. 39-44): both fire on van der Pol with mu = 1000 and stay
// silent on a non-stiff orbit.
#include <gtest/gtest.h>

#include <cmath>

#include "shipsim/integrator.hpp"

using namespace shipsim::ode;

namespace {
struct VanDerPol final : Problem {
  explicit VanDerPol(double m) : mu(m) {}
  int size() const override { return 2; }
  void rhs(int n, const double*, const Eigen::Ref<const Mat>& Y, Eigen::Ref<Mat> F) override {
    for (int i = 0; i < n; ++i) {
      F(0, i) = Y(1, i);
      F(1, i) = mu * (1 - Y(0, i) * Y(0, i)) * Y(1, i) - Y(0, i);
    }
  }
  double mu;
};
// The Kepler orbit at eccentricity 0.5: smooth, non-stiff, with a strongly varying step size.
struct Kepler final : Problem {
  int size() const override { return 4; }
  void rhs(int n, const double*, const Eigen::Ref<const Mat>& Y, Eigen::Ref<Mat> F) override {
    for (int i = 0; i < n; ++i) {
      const double r3 = std::pow(Y(0, i) * Y(0, i) + Y(1, i) * Y(1, i), 1.5);
      F(0, i) = Y(2, i);
      F(1, i) = Y(3, i);
      F(2, i) = -Y(0, i) / r3;
      F(3, i) = -Y(1, i) / r3;
    }
  }
};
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
