#include "shipsim/jacobian.hpp"

#include <cmath>
#include <limits>

namespace shipsim::ode {

namespace {
// Columns of the batch the df/dt difference adds: t +- d, t +- 2d.
constexpr int kTimeColumns = 4;
}  // namespace

void JacobianIntegrator::do_initialize(int n) {
  J_.setZero(n, n);
  ft_.setZero(n);
  batch_y_.setZero(n, n + kTimeColumns);
  batch_f_.setZero(n, n + kTimeColumns);
  batch_t_.assign(static_cast<size_t>(n + kTimeColumns), 0.0);
  power_v_ = Vec::Ones(n) / std::sqrt(static_cast<double>(n));
  power_w_.setZero(n);
}

void JacobianIntegrator::compute_jacobian(double t, const Vec& y, const Vec& f0, bool with_ft) {
  ++stats_.jacobian_evals;
  const int n = static_cast<int>(y.size());
  Problem& p = problem();
  if (p.has_jacobian()) p.jacobian(t, y, J_);
  const bool ft_analytic = with_ft && p.has_time_derivative();
  if (ft_analytic) p.time_derivative(t, y, ft_);
  const bool ft_difference = with_ft && !ft_analytic;
  if (p.has_jacobian() && !ft_difference) return;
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
  // df/dt: fourth-order central difference (f(t-2d) - 8 f(t-d) + 8 f(t+d) - f(t+2d)) / 12d,
  // truncation d^4 f^(5)/30 and rounding ~ eps |f| / d, balanced at d = eps^(1/5) (time unit 1 s).
  // A one-sided difference with d = sqrt(eps) max(1, |t|) (before) cost Rosenbrock methods their
  // order below ~1e-10 on problems nonlinear in t. d is made exact in floating point, so large |t|
  // does not perturb it.
  double d = 0;
  if (ft_difference) {
    d = std::pow(ur, 0.2);
    d = (t + d) - t;
    const double offsets[kTimeColumns] = {-2 * d, -d, d, 2 * d};
    for (int k = 0; k < kTimeColumns; ++k) {
      batch_y_.col(cols + k) = y;
      batch_t_[static_cast<size_t>(cols + k)] = t + offsets[k];
    }
  }
  const int total = cols + (ft_difference ? kTimeColumns : 0);
  eval(total, batch_t_.data(), batch_y_.leftCols(total), batch_f_.leftCols(total));
  if (!p.has_jacobian()) {
    for (int j = 0; j < n; ++j) J_.col(j) = (batch_f_.col(j) - f0) / (batch_y_(j, j) - y(j));
  }
  if (ft_difference) {
    ft_ = (batch_f_.col(cols) - 8 * batch_f_.col(cols + 1) + 8 * batch_f_.col(cols + 2) -
           batch_f_.col(cols + 3)) / (12 * d);
  }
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
