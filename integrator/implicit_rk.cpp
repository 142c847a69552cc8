#include "shipsim/implicit_rk.hpp"

#include <cmath>
#include <limits>

#include "shipsim/method_registry.hpp"

namespace shipsim::ode {
namespace {
constexpr double kEps = std::numeric_limits<double>::epsilon();
// RADAU5's real eigenvalue of A^-1 and error weights (docs/references/integrators.md §2.5; scipy radau.py).
const double kMuReal = 3.0 + std::cbrt(9.0) - std::cbrt(3.0);
const double kS6 = std::sqrt(6.0);
const double kRadauE[3] = {(-13 - 7 * kS6) / 3, (-13 + 7 * kS6) / 3, -1.0 / 3};
// Fixed-step default of integrator.newton_tol: 4 ulps relative to the state.
constexpr double kFixedStepNewtonTol = 4 * kEps;
}  // namespace

ImplicitRungeKutta::ImplicitRungeKutta(const ButcherTableau& tableau) : tab_(tableau) {
  if (tab_.explicit_method()) throw std::invalid_argument(tab_.method + " is explicit");
  s_ = tab_.stages;
  coupled_ = !tab_.diagonally_implicit();
  A_.resize(s_, s_);
  for (int i = 0; i < s_; ++i)
    for (int j = 0; j < s_; ++j) A_(i, j) = tab_.a(i, j);
  if (coupled_) {
    Ainv_t_ = A_.transpose().inverse();
    Eigen::RowVectorXd b(s_);
    for (int i = 0; i < s_; ++i) b(i) = tab_.b[static_cast<size_t>(i)];
    dz_ = b * A_.inverse();
    // y_new = y + Z dz^T: an iteration error e in Z reaches y_new as e sum|dz| (gauss: 3.5 e);
    // stiffly accurate methods take y + Z_s and need no factor (see the DIRK case below).
    if (!tab_.stiffly_accurate()) stage_error_gain_ = 1.0 / std::max(1.0, dz_.cwiseAbs().sum());
  } else {
    // A diagonally implicit method takes K_i = (Z_i - known) / (h a_ii) (no extra evaluation), so
    // an iteration error e in Z_i reaches y_new as about e sum|a| / a_ii (sdirk4: 68 e): in fixed
    // step the stage tolerance is tightened by that gain, else 4 ulps per stage added up to a floor
    // of 2e-12 on the Brusselator (t = 2, h = 0.0025). Where the rounding of Z_i stops the updates
    // first, the rounding-floor rule of converged() accepts them.
    double gamma_min = std::abs(tab_.a(0, 0)), spread = 0;
    for (int i = 0; i < s_; ++i) {
      gamma_min = std::min(gamma_min, std::abs(tab_.a(i, i)));
      double row = 0;
      for (int j = 0; j <= i; ++j) row += std::abs(tab_.a(i, j));
      spread = std::max(spread, row);
    }
    double bsum = 0;
    for (double bi : tab_.b) bsum += std::abs(bi);
    stage_error_gain_ = gamma_min / (spread + bsum);
  }
}

int ImplicitRungeKutta::error_order() const {
  if (tab_.embedded_order > 0) return tab_.embedded_order;
  return tab_.order;  // step doubling: the estimate is O(h^(p+1))
}

void ImplicitRungeKutta::do_initialize(int n) {
  JacobianIntegrator::do_initialize(n);
  n_ = n;
  Z_.setZero(n, s_);
  K_.setZero(n, s_);
  dZ_.setZero(n, s_);
  Ystage_.setZero(n, s_);
  Fstage_.setZero(n, s_);
  tstage_.assign(static_cast<size_t>(s_), 0.0);
  if (coupled_) M_.setZero(n * s_, n * s_);
  f0_.setZero(n);
  rhs_.setZero(n);
  tmp_.setZero(n);
  y_half_.setZero(n);
  y_full_.setZero(n);
  scale_.setZero(n);
  step_.setZero(n);
  delta_.setZero(n);
  lu_work_.setZero(n, n);
  zvec_.setZero(n * s_);
  dvec_.setZero(n * s_);
  f0_valid_ = jacobian_valid_ = jacobian_fresh_ = false;
  refresh_jacobian_ = true;
  lu_h_ = {0, 0};
  coupled_h_ = err_h_ = 0;
  eta_ = 1.0;
  // Size every factorisation now, so that no step allocates later.
  const Mat identity = Mat::Identity(n, n);
  for (auto& lu : lu_diag_) lu.compute(identity);
  lu_err_.compute(identity);
  if (coupled_) lu_coupled_.compute(Mat::Identity(n * s_, n * s_));
}

void ImplicitRungeKutta::set_stage_scale(const Vec& y, double h) {
  if (fixed_step()) {
    // Relative to what the stage values span, y to y + h f0 (a component passing through zero
    // is measured against its increment, not against the rounding of zero).
    scale_ = atol() + rtol() * (y.array().abs() + h * f0_.array().abs());
  } else {
    scale_ = atol() + rtol() * y.array().abs();
  }
}

double ImplicitRungeKutta::stage_norm(const Eigen::Ref<const Mat>& dz) const {
  double sum = 0;
  for (Eigen::Index j = 0; j < dz.cols(); ++j)
    for (Eigen::Index i = 0; i < dz.rows(); ++i) {
      const double e = dz(i, j) / scale_(i);
      sum += e * e;
    }
  return std::sqrt(sum / static_cast<double>(dz.size()));
}

double ImplicitRungeKutta::newton_kappa() const {
  // Adaptive: Hairer's kappa, tied to rtol (a step that does not converge is retried smaller).
  if (!fixed_step()) return std::max(10 * kEps / rtol(), std::min(0.03, std::sqrt(rtol())));
  // Fixed step: nothing retries the step, and the iteration error of every step adds to the
  // global error, so it must stay well below the method's local error: by default a few ulps of
  // the state, or the user's integrator.newton_tol (relative; the paper's looser iteration).
  const double tol = options().newton_tol > 0 ? options().newton_tol : kFixedStepNewtonTol;
  return tol * stage_error_gain_ / rtol();
}

const Eigen::PartialPivLU<Mat>& ImplicitRungeKutta::lu_for(double h, double gamma) {
  for (int k = 0; k < 2; ++k) {
    if (lu_h_[static_cast<size_t>(k)] == h && lu_gamma_[static_cast<size_t>(k)] == gamma) {
      return lu_diag_[static_cast<size_t>(k)];
    }
  }
  const auto k = static_cast<size_t>(lu_next_);
  lu_next_ = 1 - lu_next_;
  lu_work_ = -(h * gamma) * J_;
  lu_work_.diagonal().array() += 1.0;
  lu_diag_[k].compute(lu_work_);
  ++stats_.lu_decompositions;
  lu_h_[k] = h;
  lu_gamma_[k] = gamma;
  return lu_diag_[k];
}

// Hairer's stopping rule on the Newton updates (RADAU5; docs/references/integrators.md §4.2): with
// theta = |dZ_k| / |dZ_k-1| and eta = theta / (1 - theta), stop when eta |dZ_k| <= kappa; give up
// when theta >= 1 or when theta^(kmax - k) / (1 - theta) |dZ_k| > kappa predicts no convergence.
ImplicitRungeKutta::Newton ImplicitRungeKutta::converged(int k, double dnorm, double& dnorm_prev,
                                                         double& rate_sum, int& rates) {
  const double kappa = newton_kappa();
  // An update below one ulp of the state leaves nothing to do.
  const double ulp = kEps / rtol();
  const int kmax = max_iterations();
  if (!std::isfinite(dnorm)) return Newton::kFailed;
  if (k == 0) {
    eta_ = std::pow(std::max(eta_, kEps), 0.8);
  } else {
    const double theta = dnorm / dnorm_prev;
    rate_sum += theta;
    ++rates;
    last_theta_ = theta;
    if (theta >= 1.0) {
      // The updates stopped shrinking. Below the tolerance, or at the rounding floor (10 ulps),
      // that is convergence; above, the iteration stalled or diverges.
      return dnorm <= std::max(kappa, 10 * ulp) ? Newton::kConverged : Newton::kStalled;
    }
    // Predicted non-convergence within kmax iterations: only where a smaller step can follow.
    if (!fixed_step() && k + 1 < kmax &&
        std::pow(theta, kmax - k - 1) / (1 - theta) * dnorm > kappa) {
      return Newton::kFailed;
    }
    eta_ = theta / (1 - theta);
  }
  dnorm_prev = dnorm;
  // One update is accepted on the carried-over rate only with a Jacobian formed at this step: with
  // a reused one the rate may be stale (stiffness that falls within the step, e.g. problem
  // stiffness-pulse, gave wrong steps whose RADAU5 estimate, filtered by the old J, looked fine).
  const double done = ulp * (fixed_step() ? stage_error_gain_ : 1.0);
  if (k == 0 && !jacobian_fresh_ && dnorm > done) return Newton::kContinue;
  return (eta_ * dnorm <= kappa || dnorm <= done) ? Newton::kConverged : Newton::kContinue;
}

// What an iteration that stopped short of its tolerance leaves: in adaptive mode a failed step
// (retried smaller); in fixed step an unconverged but usable iterate if it made progress (its last
// update below its first), else a failure (docs/USER_GUIDE.md, "Stage equations").
ImplicitRungeKutta::Solve ImplicitRungeKutta::short_of_tolerance(double first, double last) const {
  if (!fixed_step() || !std::isfinite(last) || !(last < first)) return Solve::kFailed;
  return Solve::kUnconverged;
}

ImplicitRungeKutta::Solve ImplicitRungeKutta::solve_coupled(double t, const Vec& y, double h) {
  const bool newton = options().iteration == SolverOptions::Iteration::kNewton;
  if (newton && coupled_h_ != h) {
    // M = I - h A (x) J, assembled block by block.
    for (int i = 0; i < s_; ++i)
      for (int j = 0; j < s_; ++j) {
        M_.block(i * n_, j * n_, n_, n_) = -(h * A_(i, j)) * J_;
        if (i == j) M_.block(i * n_, j * n_, n_, n_).diagonal().array() += 1.0;
      }
    lu_coupled_.compute(M_);
    ++stats_.lu_decompositions;
    coupled_h_ = h;
  }
  set_stage_scale(y, h);
  for (int i = 0; i < s_; ++i) tstage_[static_cast<size_t>(i)] = t + tab_.c[static_cast<size_t>(i)] * h;
  // Start from the stage values of f0 extrapolated linearly (Z_i = c_i h f0).
  for (int i = 0; i < s_; ++i) Z_.col(i) = (tab_.c[static_cast<size_t>(i)] * h) * f0_;
  double dprev = 0, rate_sum = 0, dfirst = 0, dlast = 0;
  int rates = 0;
  const int kmax = max_iterations();
  Solve result = Solve::kFailed;
  int k = 0;
  for (; k < kmax; ++k) {
    for (int i = 0; i < s_; ++i) Ystage_.col(i) = y + Z_.col(i);
    eval(s_, tstage_.data(), Ystage_, Fstage_);  // all stages in one batch
    ++stats_.newton_iterations;
    // Residual G = Z - h F A^T (column i: Z_i - h sum_j a_ij F_j).
    dZ_.noalias() = Fstage_ * A_.transpose();
    dZ_ *= h;
    dZ_ -= Z_;
    if (newton) {
      zvec_ = Eigen::Map<const Eigen::VectorXd>(dZ_.data(), n_ * s_);
      dvec_ = lu_coupled_.solve(zvec_);
      dZ_ = Eigen::Map<const Mat>(dvec_.data(), n_, s_);
    }
    Z_ += dZ_;
    dlast = stage_norm(dZ_);
    if (k == 0) dfirst = dlast;
    const Newton state = converged(k, dlast, dprev, rate_sum, rates);
    if (state == Newton::kConverged) {
      result = Solve::kConverged;
      ++k;
      break;
    }
    if (state != Newton::kContinue) {
      result = state == Newton::kStalled ? short_of_tolerance(dfirst, dlast) : Solve::kFailed;
      ++k;
      break;
    }
  }
  if (k == kmax && result == Solve::kFailed) result = short_of_tolerance(dfirst, dlast);
  last_iterations_ = k;
  if (result == Solve::kFailed) return result;
  if (rates) {
    stats_.convergence_rate_sum += rate_sum / rates;
    ++stats_.convergence_rate_count;
  }
  K_.noalias() = Z_ * Ainv_t_;
  K_ /= h;
  return result;
}

ImplicitRungeKutta::Solve ImplicitRungeKutta::solve_diagonal(double t, const Vec& y, double h) {
  const bool newton = options().iteration == SolverOptions::Iteration::kNewton;
  const int kmax = max_iterations();
  set_stage_scale(y, h);
  double worst_theta = 0;
  int iterations = 0, worst_stage_iterations = 0;
  Solve result = Solve::kConverged;
  for (int i = 0; i < s_; ++i) {
    const double gamma = tab_.a(i, i);
    const double ti = t + tab_.c[static_cast<size_t>(i)] * h;
    // Known part: h sum_{j<i} a_ij K_j.
    rhs_.setZero();
    for (int j = 0; j < i; ++j) {
      if (tab_.a(i, j) != 0.0) rhs_.noalias() += (h * tab_.a(i, j)) * K_.col(j);
    }
    const Eigen::PartialPivLU<Mat>* lu = newton ? &lu_for(h, gamma) : nullptr;
    auto z = Z_.col(i);
    if (i > 0) {
      z = Z_.col(i - 1);
    } else {
      z = (tab_.c[0] * h) * f0_;
    }
    double dprev = 0, rate_sum = 0, dfirst = 0, dlast = 0;
    int rates = 0;
    Solve stage = Solve::kFailed;
    int stage_iterations = 0;
    for (int k = 0; k < kmax; ++k) {
      ++stage_iterations;
      tmp_ = y + z;
      eval(1, &ti, tmp_, Fstage_.col(i));
      ++stats_.newton_iterations;
      ++iterations;
      step_ = rhs_ + (h * gamma) * Fstage_.col(i) - z;
      if (newton) {
        delta_ = lu->solve(step_);
      } else {
        delta_ = step_;
      }
      z += delta_;
      dlast = stage_norm(delta_);
      if (k == 0) dfirst = dlast;
      const Newton state = converged(k, dlast, dprev, rate_sum, rates);
      if (state == Newton::kConverged) {
        stage = Solve::kConverged;
        break;
      }
      if (state != Newton::kContinue) {
        stage = state == Newton::kStalled ? short_of_tolerance(dfirst, dlast) : Solve::kFailed;
        break;
      }
      if (k + 1 == kmax) stage = short_of_tolerance(dfirst, dlast);
    }
    worst_stage_iterations = std::max(worst_stage_iterations, stage_iterations);
    if (stage == Solve::kFailed) {
      last_iterations_ = iterations;
      return Solve::kFailed;
    }
    if (stage == Solve::kUnconverged) result = Solve::kUnconverged;
    if (rates) {
      stats_.convergence_rate_sum += rate_sum / rates;
      ++stats_.convergence_rate_count;
      worst_theta = std::max(worst_theta, last_theta_);
    }
    // K_i from the converged stage, without another evaluation: Z_i = rhs + h a_ii K_i.
    K_.col(i) = (z - rhs_) / (h * gamma);
  }
  // RADAU5's refresh rule (> 2 iterations, theta > 1e-3) applied to the slowest stage system; an
  // average over the stages (integer-divided, as before) hid stale Jacobians on stiff stretches.
  last_theta_ = worst_theta;
  last_iterations_ = worst_stage_iterations;
  return result;
}

ImplicitRungeKutta::Solve ImplicitRungeKutta::single_step(double t, const Vec& y, double h,
                                                          Vec& y_new) {
  const Solve r = coupled_ ? solve_coupled(t, y, h) : solve_diagonal(t, y, h);
  if (r == Solve::kFailed) return r;
  if (tab_.stiffly_accurate()) {
    y_new = y + Z_.col(s_ - 1);
  } else if (coupled_) {
    y_new = y;
    y_new.noalias() += Z_ * dz_.transpose();
  } else {
    y_new = y;
    for (int i = 0; i < s_; ++i) y_new.noalias() += (h * tab_.b[static_cast<size_t>(i)]) * K_.col(i);
  }
  return r;
}

bool ImplicitRungeKutta::do_step(double t, const Vec& y, double h, Vec& y_new, Vec& err) {
  if (!f0_valid_) {
    eval(1, &t, y, f0_);
    f0_valid_ = true;
  }
  for (int attempt = 0; attempt < 2; ++attempt) {
    const bool newton = options().iteration == SolverOptions::Iteration::kNewton;
    if ((newton || options().stiffness_detection) && (refresh_jacobian_ || !jacobian_valid_)) {
      compute_jacobian(t, y, f0_, false);
      jacobian_valid_ = jacobian_fresh_ = true;
      refresh_jacobian_ = false;
      lu_h_ = {0, 0};
      coupled_h_ = err_h_ = 0;
    }
    const bool doubling = !fixed_step() && tab_.embedded_order == 0;
    Solve r;
    if (doubling) {
      // Step doubling: two half steps propagate, one full step estimates the error (adaptive
      // mode only, where an unconverged iterate is a failure).
      r = single_step(t, y, 0.5 * h, y_half_);
      if (r != Solve::kFailed) r = single_step(t + 0.5 * h, y_half_, 0.5 * h, y_new);
      if (r != Solve::kFailed) r = single_step(t, y, h, y_full_);
      if (r != Solve::kFailed) err = (y_new - y_full_) / (std::pow(2.0, tab_.order) - 1.0);
    } else {
      r = single_step(t, y, h, y_new);
    }
    // Fixed step, short of the tolerance: first once more with a Jacobian formed here; then the
    // iterate is kept and counted (Statistics::unconverged_steps), never silently.
    if (r == Solve::kUnconverged && newton && !jacobian_fresh_) {
      refresh_jacobian_ = true;
      continue;
    }
    if (r == Solve::kUnconverged) {
      if (stats_.unconverged_steps++ == 0) stats_.unconverged_first_t = t;
    }
    const bool ok = r != Solve::kFailed;
    if (ok) {
      // Reuse J while the iteration converges fast (RADAU5's rule).
      refresh_jacobian_ = last_iterations_ > 2 && last_theta_ > 1e-3;
      jacobian_fresh_ = false;
      if (!doubling) {
        if (tab_.embedded_order > 0 && tab_.method == "radau-iia-3") {
          // RADAU5: err = (mu/h I - J)^-1 (f0 + (Z E) / h).
          if (err_h_ != h) {
            lu_work_ = -J_;
            lu_work_.diagonal().array() += kMuReal / h;
            lu_err_.compute(lu_work_);
            ++stats_.lu_decompositions;
            err_h_ = h;
          }
          tmp_ = f0_;
          for (int i = 0; i < 3; ++i) tmp_.noalias() += (kRadauE[i] / h) * Z_.col(i);
          err = lu_err_.solve(tmp_);
        } else if (tab_.embedded_order > 0) {
          err.setZero();
          for (int i = 0; i < s_; ++i) {
            const double e = tab_.b[static_cast<size_t>(i)] - tab_.b_hat[static_cast<size_t>(i)];
            if (e != 0.0) err.noalias() += (h * e) * K_.col(i);
          }
        } else {
          err.setZero();
          report_no_error_estimate();
        }
      }
      // Stiffness indicators: h|lambda| from the Jacobian, and the second error estimate.
      if (options().stiffness_detection) {
        report_h_lambda(h * dominant_eigenvalue());
        if (tab_.embedded_order > 0 || doubling) {
          tmp_.setZero();
          for (int i = 0; i < s_; ++i) {
            const double d = tab_.d2[static_cast<size_t>(i)];
            if (d != 0.0) tmp_.noalias() += (h * d) * K_.col(i);
          }
          report_beta(error_norm(tmp_, y, y_new), error_norm(err, y, y_new));
        }
      }
      return true;
    }
    if (jacobian_fresh_ || !newton) break;  // a fresh Jacobian did not help
    refresh_jacobian_ = true;
  }
  refresh_jacobian_ = true;
  return false;
}

void register_implicit_methods(std::vector<MethodEntry>& out) {
  for (const char* name : {"gauss-legendre-2", "dirk3", "radau-iia-3", "sdirk4"}) {
    const ButcherTableau* t = find_tableau(name);
    out.push_back({name, t->id + ": " + t->source,
                   [t] { return std::make_unique<ImplicitRungeKutta>(*t); }});
  }
}

}  // namespace shipsim::ode
