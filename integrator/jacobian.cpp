#include "shipsim/jacobian.hpp"

#include <cmath>
#include <limits>

namespace shipsim::ode {

void JacobianIntegrator::do_initialize(int n) {
  J_.setZero(n, n);
  ft_.setZero(n);
  batch_y_.setZero(n, n + 1);
  batch_f_.setZero(n, n + 1);
  batch_t_.assign(static_cast<size_t>(n + 1), 0.0);
  power_v_ = Vec::Ones(n) / std::sqrt(static_cast<double>(n));
  power_w_.setZero(n);
}

void JacobianIntegrator::compute_jacobian(double t, const Vec& y, const Vec& f0, bool with_ft) {
  ++stats_.jacobian_evals;
  const int n = static_cast<int>(y.size());
  Problem& p = problem();
  if (p.has_jacobian()) {
    p.jacobian(t, y, J_);
    if (!with_ft) return;
  }
  // Increments as in RADAU5: sqrt(uround * max(1e-5, |y_j|)).
  const double ur = std::numeric_limits<double>::epsilon();
  int cols = 0;
  if (!p.has_jacobian()) {
    for (int j = 0; j < n; ++j) {
      batch_y_.col(j) = y;
      batch_y_(j, j) += std::sqrt(ur * std::max(1e-5, std::abs(y(j))));
      batch_t_[static_cast<size_t>(j)] = t;
    }
    cols = n;
  }
  const double dt = std::sqrt(ur) * std::max(1.0, std::abs(t));
  if (with_ft) {
    batch_y_.col(cols) = y;
    batch_t_[static_cast<size_t>(cols)] = t + dt;
    ++cols;
  }
  eval(cols, batch_t_.data(), batch_y_.leftCols(cols), batch_f_.leftCols(cols));
  if (!p.has_jacobian()) {
    for (int j = 0; j < n; ++j) J_.col(j) = (batch_f_.col(j) - f0) / (batch_y_(j, j) - y(j));
  }
  if (with_ft) ft_ = (batch_f_.col(cols - 1) - f0) / dt;
}

double JacobianIntegrator::dominant_eigenvalue() {
  double lambda = 0;
  for (int k = 0; k < 3; ++k) {
    power_w_.noalias() = J_ * power_v_;
    lambda = power_w_.norm();
    if (!(lambda > 0) || !std::isfinite(lambda)) {
      power_v_.setOnes();
      power_v_ /= std::sqrt(static_cast<double>(power_v_.size()));
      return 0.0;
    }
    power_v_ = power_w_ / lambda;
  }
  return lambda;
}

}  // namespace shipsim::ode
