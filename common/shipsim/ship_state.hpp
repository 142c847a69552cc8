// The state vector and the frames (docs/references/architecture.md §4, "Conventions"): earth NED, body x forward,
// y starboard, z down at G; Euler ZYX (psi, theta, phi); roll positive starboard down.
#pragma once

#include <Eigen/Core>

namespace shipsim {

// eta (6), nu (6), rudder angle, volume of water on deck (water_on_deck.hpp; 0 without a bulwark)
constexpr int kStateSize = 14;
using StateVector = Eigen::Matrix<double, kStateSize, 1>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

namespace idx {
constexpr int x = 0, y = 1, z = 2, phi = 3, theta = 4, psi = 5;
constexpr int u = 6, v = 7, w = 8, p = 9, q = 10, r = 11;
constexpr int delta = 12;
constexpr int deck_water = 13;  // [m^3]
constexpr int eta = 0, nu = 6;
}  // namespace idx

// Rotation body -> earth for Euler ZYX angles (Fossen 2011, eq. 2.18).
inline Eigen::Matrix3d body_to_earth(double phi, double theta, double psi) {
  const double cf = std::cos(phi), sf = std::sin(phi);
  const double ct = std::cos(theta), st = std::sin(theta);
  const double cp = std::cos(psi), sp = std::sin(psi);
  Eigen::Matrix3d R;
  R << cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st,
       sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf,
       -st, ct * sf, ct * cf;
  return R;
}

// Angular-velocity transformation: (phi', theta', psi') = T(phi, theta) (p, q, r); singular at
// theta = +-90 deg only, so a roll through 180 deg (capsize) is fine.
inline Eigen::Matrix3d euler_rate_matrix(double phi, double theta) {
  const double cf = std::cos(phi), sf = std::sin(phi);
  const double ct = std::cos(theta), tt = std::tan(theta);
  Eigen::Matrix3d T;
  T << 1, sf * tt, cf * tt,
       0, cf, -sf,
       0, sf / ct, cf / ct;
  return T;
}

// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a) {
  constexpr double two_pi = 6.283185307179586476925;
  a = std::fmod(a + 3.14159265358979323846, two_pi);
  if (a <= 0) a += two_pi;
  return a - 3.14159265358979323846;
}

}  // namespace shipsim
