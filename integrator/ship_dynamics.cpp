#include "shipsim/ship_dynamics.hpp"

#include <algorithm>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace shipsim {

ShipDynamics::ShipDynamics(const HullProperties& props, ForceSource& forces)
    : props_(props), forces_(forces), added_(kUpperTriangle6, 64), tau_(kForceRows, 64) {
  rigid_body_mass_ = props_.rigid_body_mass();
  const Matrix6 M = rigid_body_mass_ + props_.added_mass;
  mass_lu_.compute(M);
  mass_diag_ = M.diagonal();
  mass_offdiag_ = M;
  mass_offdiag_.diagonal().setZero();
}

double ShipDynamics::lagged_spectral_radius() const {
  // Dynamic size on purpose: Eigen's EigenSolver at a fixed 6x6 costs about a minute of compile
  // time (more under the sanitizers), for a value computed once per run.
  const Eigen::MatrixXd jacobi = mass_diag_.cwiseInverse().asDiagonal() * mass_offdiag_;
  return jacobi.eigenvalues().cwiseAbs().maxCoeff();
}

void ShipDynamics::rhs(int n, const double* t, const Eigen::Ref<const ode::Mat>& Y,
                       Eigen::Ref<ode::Mat> F) {
  if (tau_.cols() < n) tau_.resize(kForceRows, n);
  if (added_.cols() < n) added_.resize(kUpperTriangle6, n);
  const bool varies = forces_.forces_and_added_mass(n, t, Y, tau_.leftCols(n), added_.leftCols(n));
  const double m = props_.mass;
  const double T = props_.rudder_time_constant;
  const double max_angle = props_.rudder_max_angle, max_rate = props_.rudder_max_rate;
  for (int i = 0; i < n; ++i) {
    const auto y = Y.col(i);
    const double phi = y(idx::phi), theta = y(idx::theta), psi = y(idx::psi);
    const Eigen::Vector3d v = y.segment<3>(idx::u);
    const Eigen::Vector3d w = y.segment<3>(idx::p);
    auto f = F.col(i);
    f.segment<3>(idx::x) = body_to_earth(phi, theta, psi) * v;
    f.segment<3>(idx::phi) = euler_rate_matrix(phi, theta) * w;
    Vector6 rhs6 = tau_.col(i).head<6>();
    rhs6.head<3>() -= m * w.cross(v);
    rhs6.tail<3>() -= w.cross(props_.inertia * w);
    if (varies) {  // M_RB + A(q) of this state: symmetric positive definite (immersed_added_mass)
      const Matrix6 M = rigid_body_mass_ + unpack_upper_triangle(added_.col(i).data());
      if (form_ == AddedMassForm::kLaggedRhs) {
        Matrix6 offdiag = M;
        offdiag.diagonal().setZero();
        last_accel_ = (rhs6 - offdiag * last_accel_).cwiseQuotient(M.diagonal());
        f.segment<6>(idx::nu) = last_accel_;
      } else {
        f.segment<6>(idx::nu) = Eigen::LLT<Matrix6>(M).solve(rhs6);
      }
    } else if (form_ == AddedMassForm::kLaggedRhs) {
      last_accel_ = (rhs6 - mass_offdiag_ * last_accel_).cwiseQuotient(mass_diag_);
      f.segment<6>(idx::nu) = last_accel_;
    } else {
      f.segment<6>(idx::nu) = mass_lu_.solve(rhs6);
    }
    const double target = std::clamp(delta_c_, -max_angle, max_angle);
    f(idx::delta) = std::clamp((target - y(idx::delta)) / T, -max_rate, max_rate);
    f(idx::deck_water) = tau_(kDeckWaterRateRow, i);
  }
}

}  // namespace shipsim
