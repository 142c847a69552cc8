// Implicit Runge-Kutta methods of the registry: fully implicit (gauss-legendre-2, radau-iia-3),
// whose s stages are solved together so every Newton iteration evaluates all stages in ONE batch,
// and diagonally implicit (dirk3, sdirk4), solved stage by stage with one LU per distinct a_ii.
// Simplified Newton with Jacobian reuse and RADAU5's convergence and divergence tests, or
// functional iteration; the contraction rate r = |dZ_k| / |dZ_k-1| (paper eq. 38) is averaged per
// step. Error estimates: embedded (sdirk4), RADAU5's (radau-iia-3), step doubling (gauss, dirk3,
// adaptive mode only).
#pragma once

#include <array>

#include "shipsim/butcher_tableau.hpp"
#include "shipsim/jacobian.hpp"

namespace shipsim::ode {

class ImplicitRungeKutta final : public JacobianIntegrator {
 public:
  explicit ImplicitRungeKutta(const ButcherTableau& tableau);
  std::string name() const override { return tab_.method; }
  int order() const override { return tab_.order; }
  int error_order() const override;
  void invalidate_jacobian() override { jacobian_valid_ = false; }

 protected:
  bool do_step(double t, const Vec& y, double h, Vec& y_new, Vec& err) override;
  void do_initialize(int n) override;
  // f(t, y) is evaluated afresh each step (as RADAU5 does): the difference Jacobian and the
  // RADAU5 estimate need it exact, not the converged stage's approximation.
  void do_accept() override { f0_valid_ = false; }
  void do_reset_history() override { f0_valid_ = false; }

 private:
  // How the stage equations ended: converged; short of the tolerance but usable (fixed step
  // only, counted in Statistics::unconverged_steps); failed.
  enum class Solve { kConverged, kUnconverged, kFailed };
  // One step without an error estimate.
  Solve single_step(double t, const Vec& y, double h, Vec& y_new);
  Solve solve_coupled(double t, const Vec& y, double h);
  Solve solve_diagonal(double t, const Vec& y, double h);
  // The iteration matrix's LU for (h, gamma), reused while neither h nor J changes.
  const Eigen::PartialPivLU<Mat>& lu_for(double h, double gamma);
  // In fixed-step mode a step cannot be retried smaller, so the iteration may run longer.
  int max_iterations() const {
    return fixed_step() ? std::max(50, options().max_iterations) : options().max_iterations;
  }
  // Weights of the stage iteration's RMS norm for a step from y (scale_), and the norm.
  void set_stage_scale(const Vec& y, double h);
  double stage_norm(const Eigen::Ref<const Mat>& dz) const;
  // The iteration's tolerance kappa in that norm (adaptive: Hairer's; fixed: newton_tol).
  double newton_kappa() const;
  enum class Newton { kContinue, kConverged, kStalled, kFailed };
  Newton converged(int k, double dnorm, double& dnorm_prev, double& rate_sum, int& rates);
  Solve short_of_tolerance(double first_update, double last_update) const;

  const ButcherTableau& tab_;
  int s_ = 0, n_ = 0;
  bool coupled_ = false;
  Mat A_, Ainv_t_;          // A and (A^T)^-1 (coupled methods: K from Z)
  Eigen::RowVectorXd dz_;   // b^T A^-1: y_new = y + Z dz^T without another evaluation
  Mat Z_, K_, dZ_;          // stage increments Y_i - y, stage derivatives, Newton updates (n x s)
  Mat Ystage_, Fstage_;     // stage arguments and values of the batch
  std::vector<double> tstage_;
  Mat M_;                   // iteration matrix of the coupled system (ns x ns)
  Eigen::PartialPivLU<Mat> lu_coupled_;
  std::array<Eigen::PartialPivLU<Mat>, 2> lu_diag_;
  std::array<double, 2> lu_h_{{0, 0}}, lu_gamma_{{0, 0}};
  int lu_next_ = 0;
  double coupled_h_ = 0;
  Eigen::PartialPivLU<Mat> lu_err_;  // RADAU5 estimate: (mu/h I - J)
  double err_h_ = 0;
  Vec f0_, rhs_, tmp_, y_half_, y_full_, scale_, step_, delta_;
  Mat lu_work_;
  Eigen::VectorXd zvec_, dvec_;
  bool f0_valid_ = false, jacobian_fresh_ = false, jacobian_valid_ = false;
  bool refresh_jacobian_ = true;
  double stage_error_gain_ = 1.0;  // fixed step: tolerance factor for DIRK stages (constructor)
  double eta_ = 1.0;  // Hairer's eta = theta / (1 - theta) carried between steps
  int last_iterations_ = 0;
  double last_theta_ = 0;
};

}  // namespace shipsim::ode
