// Holding the ship as a towing tank does (issue 23 item 1): a soft horizontal restraint on the
// earth-frame position of G and on the heading ([station_keeping]), and degrees of freedom held
// at their initial values (ship.blocked_dofs). Both act inside the integrator's dynamics
// (ShipDynamics), which knows the mass matrix and the initial state, so the process network needs
// no message of its own; the log's summary recomputes the restraint's load from the states, the
// scenario (RUN_INFO) and HULL_PROPERTIES with the same functions.
//
// The restraint on earth x, y and the heading psi, about the initial state (x0, y0, psi0):
//   F_x = -k_x (x - x0) - c_x x',   F_y = -k_y (y - y0) - c_y y',   N = -k_psi wrap(psi - psi0) - c_psi psi'
// an earth-frame force at G and a moment about the earth's vertical, rotated into body axes. Each
// k = M (2 pi / T)^2 and c = 2 zeta sqrt(k M) with M the mode's mass: for x and y the horizontal
// rigid-body mass plus added mass seen along that earth axis at the initial heading, for psi
// I_zz + A66 (the loading-draft added mass of HullProperties).
#pragma once

#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "shipsim/config.hpp"
#include "shipsim/hull_properties.hpp"
#include "shipsim/ship_state.hpp"

namespace shipsim {

// The names of ship.blocked_dofs, in the order of the body velocities nu (and of eta).
inline const std::array<const char*, 6>& dof_names() {
  static const std::array<const char*, 6> n = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  return n;
}

// The comma-separated items of a list value, trimmed ("" -> none).
inline std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  if (s.find_first_not_of(" \t") == std::string::npos) return out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    out.push_back(b == std::string::npos ? "" : item.substr(b, e - b + 1));
  }
  if (!s.empty() && s.back() == ',') out.push_back("");
  return out;
}

// Parses ship.blocked_dofs (already validated by the schema): blocked[i] for nu row i.
inline std::array<bool, 6> parse_blocked_dofs(const std::string& text) {
  std::array<bool, 6> b{};
  for (const auto& item : split_list(text)) {
    for (int i = 0; i < 6; ++i) {
      if (item == dof_names()[static_cast<std::size_t>(i)]) b[static_cast<std::size_t>(i)] = true;
    }
  }
  return b;
}

struct StationKeeping {
  bool on = false;                                   // [station_keeping] period_s given
  Eigen::Vector3d period = Eigen::Vector3d::Zero();  // Tx, Ty, Tpsi [s]
  Eigen::Vector3d zeta = Eigen::Vector3d::Zero();    // fractions of critical [-]

  // The keys, validated by the schema (3 numbers > 0, 3 numbers >= 0).
  static StationKeeping from_config(const Config& c) {
    StationKeeping s;
    const std::string p = c.str("station_keeping.period_s");
    if (p.empty()) return s;
    s.on = true;
    const auto items = split_list(p);
    for (int i = 0; i < 3; ++i) s.period(i) = std::stod(items[static_cast<std::size_t>(i)]);
    const std::string z = c.str("station_keeping.damping_ratio");
    if (!z.empty()) {
      const auto zi = split_list(z);
      for (int i = 0; i < 3; ++i) s.zeta(i) = std::stod(zi[static_cast<std::size_t>(i)]);
    }
    return s;
  }
};

// The restraint's coefficients and anchor, and its load on a state.
struct Restraint {
  Eigen::Vector3d mass = Eigen::Vector3d::Zero();  // mode masses: x, y [kg], psi [kg m^2]
  Eigen::Vector3d k = Eigen::Vector3d::Zero();     // [N/m, N/m, N m/rad]
  Eigen::Vector3d c = Eigen::Vector3d::Zero();     // [N s/m, N s/m, N m s/rad]
  double x0 = 0, y0 = 0, psi0 = 0;                 // anchor: the initial state

  static Restraint make(const StationKeeping& s, const HullProperties& p, double x0, double y0,
                        double psi0) {
    Restraint r;
    r.x0 = x0;
    r.y0 = y0;
    r.psi0 = psi0;
    const double m11 = p.mass + p.added_mass(0, 0), m22 = p.mass + p.added_mass(1, 1);
    const double m12 = p.added_mass(0, 1);
    const double cp = std::cos(psi0), sp = std::sin(psi0);
    // The body horizontal mass matrix seen along the earth axes: R M R^T, R the heading rotation.
    r.mass(0) = cp * cp * m11 - 2 * cp * sp * m12 + sp * sp * m22;
    r.mass(1) = sp * sp * m11 + 2 * cp * sp * m12 + cp * cp * m22;
    r.mass(2) = p.inertia(2, 2) + p.added_mass(5, 5);
    constexpr double two_pi = 6.283185307179586476925;
    for (int i = 0; i < 3; ++i) {
      const double w = two_pi / s.period(i);
      r.k(i) = r.mass(i) * w * w;
      r.c(i) = 2 * s.zeta(i) * std::sqrt(r.k(i) * r.mass(i));
    }
    return r;
  }

  // Offsets from the anchor: x - x0, y - y0 [m], wrap(psi - psi0) [rad].
  template <class State>
  Eigen::Vector3d offsets(const State& y) const {
    return {y(idx::x) - x0, y(idx::y) - y0, wrap_angle(y(idx::psi) - psi0)};
  }

  // The earth-frame load (F_x, F_y [N], N about the vertical [N m]) on the state y.
  template <class State>
  Eigen::Vector3d earth_load(const State& y) const {
    const double phi = y(idx::phi), theta = y(idx::theta), psi = y(idx::psi);
    const Eigen::Vector3d v = y.template segment<3>(idx::u);
    const Eigen::Vector3d w = y.template segment<3>(idx::p);
    const Eigen::Vector3d xdot = body_to_earth(phi, theta, psi) * v;
    const double psidot = euler_rate_matrix(phi, theta).row(2).dot(w);
    const Eigen::Vector3d off = offsets(y);
    return {-k(0) * off(0) - c(0) * xdot(0), -k(1) * off(1) - c(1) * xdot(1),
            -k(2) * off(2) - c(2) * psidot};
  }

  // The same load in body axes about G (X, Y, Z, K, M, N).
  template <class State>
  Vector6 body_load(const State& y) const {
    const Eigen::Vector3d e = earth_load(y);
    const Eigen::Matrix3d Rt = body_to_earth(y(idx::phi), y(idx::theta), y(idx::psi)).transpose();
    Vector6 out;
    out.head<3>() = Rt * Eigen::Vector3d(e(0), e(1), 0);
    out.tail<3>() = Rt * Eigen::Vector3d(0, 0, e(2));
    return out;
  }
};

}  // namespace shipsim
