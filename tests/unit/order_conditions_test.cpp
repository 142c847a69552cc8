// Every coefficient set of the registry satisfies the order conditions of all rooted trees up to its
// claimed order, and fails at the next order (so the check can fail); each method's stability
// function R(z) = y1 for y' = lambda y, y0 = 1, h lambda = z, at a few points.
#include <gtest/gtest.h>

#include <cmath>

#include "shipsim/butcher_tableau.hpp"
#include "shipsim/integrator.hpp"
#include "shipsim/order_conditions.hpp"
#include "shipsim/rosenbrock.hpp"

using namespace shipsim::ode;

TEST(OrderConditions, TreeCountsAndDensities) {
  const auto& trees = rooted_trees(6);
  int count[7] = {0};
  for (const auto& t : trees) ++count[t.order];
  EXPECT_EQ(count[1], 1);
  EXPECT_EQ(count[2], 1);
  EXPECT_EQ(count[3], 2);
  EXPECT_EQ(count[4], 4);
  EXPECT_EQ(count[5], 9);
  EXPECT_EQ(count[6], 20);
  EXPECT_DOUBLE_EQ(trees[2].gamma + trees[3].gamma, 3.0 + 6.0);  // [t,t] -> 3, [[t]] -> 6
}

TEST(OrderConditions, EveryButcherTableHasItsOrderAndNotMore) {
  for (const auto& t : all_tableaux()) {
    Eigen::MatrixXd A(t.stages, t.stages);
    Eigen::VectorXd b(t.stages), c(t.stages);
    for (int i = 0; i < t.stages; ++i) {
      b(i) = t.b[static_cast<size_t>(i)];
      c(i) = t.c[static_cast<size_t>(i)];
      for (int j = 0; j < t.stages; ++j) A(i, j) = t.a(i, j);
    }
    EXPECT_LT((A.rowwise().sum() - c).cwiseAbs().maxCoeff(), 1e-14) << t.method;
    const OrderReport r = check_rk_order(A, b, 6);
    EXPECT_EQ(r.order, t.order) << t.method << ": worst residual at the next order "
                                << r.max_residual_next << " (" << r.worst_next_tree << ")";
    EXPECT_GT(r.max_residual_next, 1e-6) << t.method << ": the next order must fail clearly";
    if (!t.b_hat.empty()) {
      Eigen::VectorXd bh(t.stages);
      for (int i = 0; i < t.stages; ++i) bh(i) = t.b_hat[static_cast<size_t>(i)];
      EXPECT_EQ(check_rk_order(A, bh, 6).order, t.embedded_order) << t.method << " embedded";
    }
    // The second error estimator (paper eq. 41): sum d = 0, sum d c = 0.02.
    ASSERT_EQ(t.d2.size(), static_cast<size_t>(t.stages)) << t.method;
    double sd = 0, sdc = 0;
    for (int i = 0; i < t.stages; ++i) {
      sd += t.d2[static_cast<size_t>(i)];
      sdc += t.d2[static_cast<size_t>(i)] * c(i);
    }
    EXPECT_NEAR(sd, 0.0, 1e-15) << t.method;
    EXPECT_NEAR(sdc, 0.02, 1e-15) << t.method;
  }
}

TEST(OrderConditions, PapersSdirkVectorNeedsTheFactorTen) {
  // docs/references/integrators.md §3.4: with SDIRK4's c the printed d gives sum d c = 0.2, not 0.02.
  const double c[5] = {0.25, 0.75, 11.0 / 20, 0.5, 1};
  const double d[5] = {-0.54, 0.44, 0.1, 0.1, -0.1};
  double sdc = 0;
  for (int i = 0; i < 5; ++i) sdc += d[i] * c[i];
  EXPECT_NEAR(sdc, 0.2, 1e-15);
}

TEST(OrderConditions, RosenbrockSets) {
  for (const auto& r : rosenbrock_tableaux()) {
    const int s = r.stages;
    Eigen::MatrixXd a(s, s), C(s, s);
    Eigen::VectorXd m(s);
    for (int i = 0; i < s; ++i) {
      m(i) = r.m[static_cast<size_t>(i)];
      for (int j = 0; j < s; ++j) {
        a(i, j) = r.A(i, j);
        C(i, j) = r.C(i, j);
      }
    }
    // The paper's printed digits hold the lower orders only to ~1e-8 (docs/references/integrators.md §3.2).
    const double tol = r.method == "kaps-rentrop-paper" ? 1e-7 : 1e-12;
    const OrderReport rep = check_rosenbrock_order(a, C, m, r.gamma, 5, tol);
    EXPECT_EQ(rep.order, r.order) << r.method << " next " << rep.max_residual_next << " "
                                  << rep.worst_next_tree;
    if (r.method == "kaps-rentrop-paper") {
      EXPECT_NEAR(rep.max_residual_next, 0.01447, 2e-4);  // tree [[t,t]] fails (3.2)
      EXPECT_EQ(rep.worst_next_tree, "[[t,t]]");
    }
  }
}

namespace {
struct Dahlquist final : Problem {
  explicit Dahlquist(double l) : lambda(l) {}
  int size() const override { return 1; }
  void rhs(int n, const double*, const Eigen::Ref<const Mat>& Y, Eigen::Ref<Mat> F) override {
    for (int i = 0; i < n; ++i) F(0, i) = lambda * Y(0, i);
  }
  bool has_jacobian() const override { return true; }
  void jacobian(double, const Eigen::Ref<const Vec>&, Eigen::Ref<Mat> J) override { J(0, 0) = lambda; }
  double lambda;
};
double stability_function(const std::string& method, double z) {
  Dahlquist p(z);
  auto integ = make_integrator(method);
  integ->set_fixed_step(1.0);
  integ->set_tolerances(1e-14, 1e-14);
  Vec y(1);
  y << 1.0;
  integ->initialize(p, 0.0, y);
  integ->advance_to(1.0);
  return integ->state()(0);
}
}  // namespace

TEST(StabilityFunction, AtInfinity) {
  // docs/references/integrators.md §0: R(inf) per method; z = -1e7 is far enough for 1e-5.
  const double z = -1e7;
  EXPECT_NEAR(stability_function("radau-iia-3", z), 0.0, 1e-5);
  EXPECT_NEAR(stability_function("sdirk4", z), 0.0, 1e-5);
  EXPECT_NEAR(stability_function("gauss-legendre-2", z), 1.0, 1e-5);
  EXPECT_NEAR(stability_function("dirk3", z), -0.630414938191809, 1e-5);
  EXPECT_NEAR(stability_function("kaps-rentrop", z), 0.4535719, 1e-5);
  EXPECT_NEAR(stability_function("kaps-rentrop-paper", z), 0.4535722, 1e-5);
  EXPECT_NEAR(stability_function("scraton", z), 0.0, 1e-5);
}

TEST(StabilityFunction, ExplicitPolynomialsAndRealBoundaries) {
  // rk4: R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 exactly.
  const double z = -0.7;
  EXPECT_NEAR(stability_function("rk4", z), 1 + z + z * z / 2 + z * z * z / 6 + z * z * z * z / 24,
              1e-15);
  // |R| = 1 at the real stability boundary: just inside stable, just outside not.
  for (const auto& t : all_tableaux()) {
    if (!t.explicit_method()) continue;
    EXPECT_LT(std::abs(stability_function(t.method, -t.stability_boundary + 1e-3)), 1.0) << t.method;
    EXPECT_GT(std::abs(stability_function(t.method, -t.stability_boundary - 1e-3)), 1.0) << t.method;
  }
  // Radau IIA's R(z) = (1 + 2z/5 + z^2/20) / (1 - 3z/5 + 3z^2/20 - z^3/60) at z = -2.
  const double w = -2.0;
  EXPECT_NEAR(stability_function("radau-iia-3", w),
              (1 + 2 * w / 5 + w * w / 20) / (1 - 3 * w / 5 + 3 * w * w / 20 - w * w * w / 60), 1e-12);
}
