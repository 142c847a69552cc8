// Explicit Runge-Kutta methods driven by a tableau of the registry (rk4, merson, higham-hall,
// dopri5). Each stage depends on the previous one, so a stage is one batch of one state.
// For methods with two stages at c = 1 (Higham-Hall, DOPRI5) the dominant eigenvalue is estimated
// for free from them (paper eq. 43; docs/references/integrators.md §4.1).
#pragma once

#include "shipsim/butcher_tableau.hpp"
#include "shipsim/integrator.hpp"

namespace shipsim::ode {

class ExplicitRungeKutta final : public Integrator {
 public:
  explicit ExplicitRungeKutta(const ButcherTableau& tableau);
  std::string name() const override { return tab_.method; }
  int order() const override { return tab_.order; }
  int error_order() const override { return tab_.embedded_order; }
  double default_stiffness_threshold() const override { return tab_.stiffness_threshold; }
  // x of the real stability interval [-x, 0].
  double stability_boundary() const { return tab_.stability_boundary; }

 protected:
  bool do_step(double t, const Vec& y, double h, Vec& y_new, Vec& err) override;
  void do_initialize(int n) override;
  void do_accept() override { k0_ = tab_.fsal ? K0::kInLastStage : K0::kNone; }
  void do_reset_history() override { k0_ = K0::kNone; }

 private:
  const ButcherTableau& tab_;
  Mat K_;        // stage derivatives, n x s
  Vec Y_;        // stage argument
  Vec Y_stiff_;  // argument of the first eigenvalue stage
  Vec Z_;        // integrator.stiffness_test = robust: Y_j moved along Y_j - Y_i
  Mat F_z_;      // and f there (n x 1)
  // h|lambda| of the eigenvalue stages (eq. 43), confirmed by a directional derivative when the
  // test is robust (SolverOptions::StiffnessTest).
  double stage_h_lambda(double t_j, double h, int j);
  // Where f(t, y) of the coming step is: nowhere, in the last stage of the accepted step (FSAL), or
  // already in stage 0 (a retry after a rejection from the same point).
  enum class K0 { kNone, kInLastStage, kInFirstStage } k0_ = K0::kNone;
};

}  // namespace shipsim::ode
