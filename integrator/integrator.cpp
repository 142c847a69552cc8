#include "shipsim/integrator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace shipsim::ode {

void Integrator::set_fixed_step(double h) {
  if (!(h > 0)) throw std::invalid_argument("step size must be > 0");
  fixed_ = true;
  h_ = h;
}

void Integrator::set_adaptive(double rtol, double atol, double h0) {
  if (!supports_error_estimation()) {
    throw std::invalid_argument(name() + " has no error estimate: it runs in fixed-step mode only");
  }
  fixed_ = false;
  rtol_ = rtol;
  atol_ = atol;
  h_ = h0;
}

void Integrator::initialize(Problem& p, double t0, const Vec& y0) {
  problem_ = &p;
  const int n = p.size();
  t0_ = t_ = t_prev_ = t0;
  n_ = 0;
  y_ = y_prev_ = y0;
  y_new_.resize(n);
  err_.setZero(n);
  err_old_ = 1e-4;
  stats_ = Statistics{};
  do_initialize(n);
  do_reset_history();
}

void Integrator::reset_history() {
  err_old_ = 1e-4;
  do_reset_history();
}

void Integrator::eval(int n, const double* t, const Eigen::Ref<const Mat>& Y, Eigen::Ref<Mat> F) {
  problem_->rhs(n, t, Y, F);
  stats_.f_evals += n;
  ++stats_.rhs_calls;
}

double Integrator::error_norm(const Vec& err, const Vec& y, const Vec& y_new) const {
  double s = 0;
  const auto n = err.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double sc = atol_ + rtol_ * std::max(std::abs(y(i)), std::abs(y_new(i)));
    const double e = err(i) / sc;
    s += e * e;
  }
  return std::sqrt(s / static_cast<double>(n));
}

namespace {
bool finite(const Vec& v) { return v.allFinite(); }
std::string at_time(const std::string& method, double t, double h) {
  std::ostringstream s;
  s << " (method " << method << ", t = " << t << " s, h = " << h << " s)";
  return s.str();
}
}  // namespace

bool Integrator::take_fixed_step(double t, double h) {
  if (!do_step(t, y_, h, y_new_, err_)) {
    throw IntegrationError("the step failed to converge" + at_time(name(), t, h));
  }
  if (!finite(y_new_)) throw IntegrationError("the state became non-finite" + at_time(name(), t, h));
  if (supports_error_estimation()) stats_.last_error_norm = error_norm(err_, y_, y_new_);
  return true;
}

bool Integrator::advance_to(double t_out, const StopCondition& stop) {
  if (!problem_) throw std::logic_error("advance_to before initialize");
  if (fixed_) {
    const double steps = (t_out - t0_) / h_;
    const auto n_end = static_cast<std::int64_t>(std::llround(steps));
    if (std::abs(steps - static_cast<double>(n_end)) > 1e-6) {
      throw std::invalid_argument("output time is not on the fixed-step grid");
    }
    while (n_ < n_end) {
      const double t = t0_ + static_cast<double>(n_) * h_;
      take_fixed_step(t, h_);
      do_accept();
      y_prev_ = y_;
      t_prev_ = t;
      y_.swap(y_new_);
      ++n_;
      t_ = t0_ + static_cast<double>(n_) * h_;  // never accumulated
      ++stats_.steps;
      stats_.last_h = h_;
      if (stop && stop(t_, y_)) return false;
    }
    return true;
  }
  // Adaptive: PI control as in Hairer's dopri5.f (beta = 0.04, exponent 1/q - 0.75 beta), which
  // keeps the Higham-Hall pair SC-stable on its whole boundary (integrators.md 3.5).
  const double q = static_cast<double>(error_order() + 1);
  const double beta = 0.04, alpha = 1.0 / q - 0.75 * beta, safety = 0.9;
  const double h_min = 1e-12 * std::max(1.0, std::abs(t_out));
  while (t_ < t_out) {
    double h = std::min(h_, t_out - t_);
    const bool last = h >= t_out - t_ - 1e-12 * std::max(1.0, std::abs(t_out));
    if (h < h_min) throw IntegrationError("step size underflow" + at_time(name(), t_, h));
    const bool ok = do_step(t_, y_, h, y_new_, err_) && finite(y_new_);
    const double err = ok ? error_norm(err_, y_, y_new_) : 1e10;
    if (ok && err <= 1.0) {
      do_accept();
      y_prev_ = y_;
      t_prev_ = t_;
      y_.swap(y_new_);
      t_ = last ? t_out : t_ + h;
      ++stats_.steps;
      stats_.last_h = h;
      stats_.last_error_norm = err;
      const double fac = safety * std::pow(std::max(err, 1e-10), -alpha) * std::pow(err_old_, beta);
      err_old_ = std::max(err, 1e-4);
      const double h_next = h * std::clamp(fac, 0.2, 10.0);
      // Keep the controller's step when this one was only clipped to land on t_out.
      h_ = last ? std::max(h_, h_next) : h_next;
      if (stop && stop(t_, y_)) return false;
    } else {
      ++stats_.rejected_steps;
      const double fac = ok ? safety * std::pow(err, -1.0 / q) : 0.25;
      h_ = h * std::clamp(fac, 0.2, 1.0);
    }
  }
  return true;
}

}  // namespace shipsim::ode
