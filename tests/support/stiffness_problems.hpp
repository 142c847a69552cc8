// Two problems the stiffness tests share: van der Pol in its unscaled form (stiff for mu >> 1)
// and the Kepler orbit (smooth, not stiff, with a strongly varying step size).
#pragma once

#include <cmath>

#include "shipsim/ode_problem.hpp"

namespace shipsim::ode::test_odes {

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
// Started at (0.5, 0, 0, sqrt(3)): eccentricity 0.5.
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

}  // namespace shipsim::ode::test_odes
