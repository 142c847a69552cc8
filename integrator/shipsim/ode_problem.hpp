// The problem an integrator advances: y' = f(t, y), evaluated in batches. One call of rhs() is one
// batch (one LCM round trip when the forces come from another process), so a method puts everything
// it can into one call: all stages of a fully implicit method, all columns of a difference Jacobian.
#pragma once

#include <Eigen/Core>

namespace shipsim::ode {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

class Problem {
 public:
  virtual ~Problem() = default;
  virtual int size() const = 0;
  // F.col(i) = f(t[i], Y.col(i)) for i < n. Y and F have at least n columns.
  virtual void rhs(int n, const double* t, const Eigen::Ref<const Mat>& Y,
                   Eigen::Ref<Mat> F) = 0;
  // Optional analytic Jacobian df/dy (else the integrator differences f in one batch).
  virtual bool has_jacobian() const { return false; }
  virtual void jacobian(double /*t*/, const Eigen::Ref<const Vec>& /*y*/, Eigen::Ref<Mat> /*J*/) {}
  // Optional analytic df/dt, which Rosenbrock methods need on non-autonomous problems (else the
  // integrator takes a fourth-order central difference in the same batch as the Jacobian).
  virtual bool has_time_derivative() const { return false; }
  virtual void time_derivative(double /*t*/, const Eigen::Ref<const Vec>& /*y*/,
                               Eigen::Ref<Vec> /*ft*/) {}
};

}  // namespace shipsim::ode
