// The standard ODE test problems, as batched Problems with initial values, end times, analytic
// Jacobians and exact or reference end values (docs/references/integrators.md §5), plus
// a 1-DOF nonlinear ship-roll equation. For tests, the shipsim-ode tool and benchmarks; no LCM.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "shipsim/ode_problem.hpp"

namespace shipsim::ode {

class TestProblem : public Problem {
 public:
  virtual std::string name() const = 0;
  virtual Vec initial_state() const = 0;
  virtual double t0() const { return 0.0; }
  virtual double t_end() const = 0;  // the standard end time
  // The exact solution at t, or a reference value stored for this t (with the default
  // parameters); nullopt if neither is known.
  virtual std::optional<Vec> reference(double t) const = 0;
  virtual std::string reference_source() const { return ""; }
  bool has_jacobian() const override { return true; }
};

// Parameters a problem may take; an unset one keeps the problem's default. Setting one that the
// problem does not use is an error (make_problem throws std::invalid_argument).
struct ProblemOptions {
  std::optional<double> lambda;  // linear, prothero-robinson, stiffness-pulse (its stiff plateau)
  std::optional<double> mu;      // vdpol
  // ship-roll (see ShipRoll in test_problems.cpp for the model and defaults)
  std::optional<double> roll_m0;     // excitation amplitude [N m]
  std::optional<double> roll_omega;  // excitation frequency [rad/s]
  std::optional<double> roll_phi0;   // initial heel [rad]
  std::optional<double> roll_p0;     // initial roll rate [rad/s]
  std::optional<double> roll_phi_v;  // angle of vanishing stability [rad]
  std::optional<double> roll_zeta;   // linear damping ratio
  std::optional<double> roll_b2;     // quadratic damping [N m s^2]
};

// Every problem name, in a stable order.
const std::vector<std::string>& problem_names();
// nullptr if the name is unknown; std::invalid_argument for an option the problem does not take
// or a bad value.
std::unique_ptr<TestProblem> make_problem(const std::string& name, const ProblemOptions& options = {});

}  // namespace shipsim::ode
