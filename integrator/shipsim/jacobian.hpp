// Integrators that hold a Jacobian df/dy (implicit and Rosenbrock methods): the analytic one when
// the problem has it, else forward differences of all n columns (and df/dt) in ONE batched call,
// so across processes a Jacobian costs one round trip. Also the dominant-eigenvalue estimate of
// stiffness test (a) (paper eq. 43) as a power iteration on that Jacobian: no extra evaluation.
#pragma once

#include <Eigen/LU>

#include "shipsim/integrator.hpp"

namespace shipsim::ode {

class JacobianIntegrator : public Integrator {
 public:
  // The state jumped (method auto resumes this method after a stretch of the other): a Jacobian
  // kept for reuse is stale. Methods that form J every step need nothing.
  virtual void invalidate_jacobian() {}

 protected:
  void do_initialize(int n) override;
  // J_ (and ft_ if with_ft) at (t, y), given f0 = f(t, y).
  void compute_jacobian(double t, const Vec& y, const Vec& f0, bool with_ft);
  // |lambda_dominant| of J_ by a few steps of the power method from the last estimate's vector.
  double dominant_eigenvalue();

  Mat J_;
  Vec ft_;

 private:
  Mat batch_y_, batch_f_;
  std::vector<double> batch_t_;
  Vec power_v_, power_w_;
};

}  // namespace shipsim::ode
