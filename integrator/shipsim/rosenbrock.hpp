// Linearly implicit methods: 4-stage Rosenbrock methods in the Hairer-Wanner u-form (the paper's
// eq. 24), Kaps-Rentrop GRK4T (`kaps-rentrop`) and the coefficients printed in the paper
// (`kaps-rentrop-paper`, third order: docs/references/integrators.md §3.2), and Scraton's L-stable "A1" (`scraton`,
// paper eqs. 31-32). They need the exact Jacobian and df/dt every step: forward differences of all
// columns in one batch.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "shipsim/jacobian.hpp"

namespace shipsim::ode {

struct RosenbrockTableau {
  std::string method, id;
  int stages = 0, order = 0, embedded_order = 0;
  double gamma = 0;
  std::vector<double> a{}, c{};  // stages x stages, strictly lower (row-major)
  std::vector<double> m{}, e{};  // solution and error weights (e empty: no estimate)
  std::vector<double> alpha{};   // stage times
  std::vector<double> d{};       // gamma_i: weights of h df/dt
  std::string source{};
  double A(int i, int j) const { return a[static_cast<size_t>(i * stages + j)]; }
  double C(int i, int j) const { return c[static_cast<size_t>(i * stages + j)]; }
};

const std::vector<RosenbrockTableau>& rosenbrock_tableaux();
// The same a and c with alpha_i, gamma_i their row sums and m changed as little as meets the order
// conditions of orders 1-3 exactly -- repairs weights printed with too few digits.
RosenbrockTableau with_exact_order3_weights(RosenbrockTableau r);
const RosenbrockTableau* find_rosenbrock(const std::string& method);

class Rosenbrock final : public JacobianIntegrator {
 public:
  explicit Rosenbrock(const RosenbrockTableau& t) : tab_(t) {}
  std::string name() const override { return tab_.method; }
  int order() const override { return tab_.order; }
  int error_order() const override { return tab_.embedded_order; }

 protected:
  bool do_step(double t, const Vec& y, double h, Vec& y_new, Vec& err) override;
  void do_initialize(int n) override;

 private:
  const RosenbrockTableau& tab_;
  Mat U_;  // stage solutions u_i (n x s)
  Vec f0_, arg_, prev_arg_, fi_, rhs_;
  Mat W_;
  Eigen::PartialPivLU<Mat> lu_;
};

// Scraton (1989) type A1 as printed in the paper. It is written for autonomous systems, so time
// enters by autonomisation: the system is extended with t' = 1 and the Jacobian with df/dt, which
// makes the printed method exact for the extended system (docs/references/integrators.md §2.7). The error
// estimate E is filtered by W^-1 (E alone grows like 0.018 |h lambda| on stiff modes, 3.3).
class Scraton final : public JacobianIntegrator {
 public:
  std::string name() const override { return "scraton"; }
  int order() const override { return 3; }
  int error_order() const override { return 3; }  // E estimates the local error of y1, O(h^4)

 protected:
  bool do_step(double t, const Vec& y, double h, Vec& y_new, Vec& err) override;
  void do_initialize(int n) override;

 private:
  void f_hat(const Vec& x, Vec& out);  // (f(x_t, x_y), 1)
  Mat W_;
  Eigen::PartialPivLU<Mat> lu_;
  Vec x0_, z0_, z1_, z2_, z3_, x2_, x3_, x1_, f0_, f2_, f3_, e_, tmp_, fy_, ya_;
  std::array<double, 4> w_{};  // y1 weights on z0..z3 (the printed ones, repaired: rosenbrock.cpp)
};

}  // namespace shipsim::ode
