// A concrete sea: a table of Airy components plus a uniform current, and the incident-wave
// kinematics every consumer evaluates from it (docs/references/ship_physics.md §3.6).
// Earth NED axes; elevation zeta positive up; component i has phase
//   theta_i = k_i (x cos chi_i + y sin chi_i) - omega_i t + eps_i.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shipsim/config.hpp"

namespace shipsim::wave {

constexpr double kGravity = 9.80665;     // [m/s^2]
constexpr double kWaterDensity = 1025.0;  // [kg/m^3]

struct Component {
  double amplitude = 0;  // [m]
  double omega = 0;      // absolute circular frequency [rad/s]
  double k = 0;          // wave number [rad/m]
  double direction = 0;  // direction of travel from north, clockwise [rad]
  double phase = 0;      // [rad]
};

struct WaveField {
  std::vector<Component> components;
  double depth = 0;  // <= 0: infinite
  double ramp_s = 0;
  double current_speed = 0;
  double current_direction = 0;
  std::int64_t seed = 0;
  std::int64_t field_id = 1;
  std::string description;

  bool deep() const { return depth <= 0; }
  // Start-up ramp factor in [0, 1]: 0.5 (1 - cos(pi t / ramp)), smooth at both ends.
  double ramp(double t) const;
};

// Wave number for an intrinsic frequency from omega^2 = g k tanh(k h) (Newton; deep water if h <= 0).
double wavenumber_from_omega(double omega_intrinsic, double depth);
// Intrinsic frequency of wave number k.
double omega_from_wavenumber(double k, double depth);

// A regular Airy wave. `period` is intrinsic (relative to the water); with a current the absolute
// frequency is Doppler-shifted: omega_abs = omega_0 + k U_c cos(chi - chi_c).
WaveField regular_wave(double height, double period, double direction, double phase, double depth,
                       double current_speed, double current_direction, double ramp_s);

// The sea a scenario describes ([wave] keys): none, one regular wave, or the realisation of an
// irregular sea (shipsim/realisation.hpp). Throws ConfigError for an impossible combination.
WaveField from_config(const Config& c);
// Direction of travel of the (mean) wave, from north, clockwise [rad]: initial.heading_deg +
// wave.relative_heading_deg.
double direction_from_config(const Config& c);

// Point kinematics (linear Airy, deep or finite depth). Above the mean level the dynamic pressure
// is continued by shifting to the local surface (docs/references/ship_physics.md §3.6 option (b)):
//   p = rho g [ z_down + ramp * sum a_i F_i(d) cos theta_i ],  d = z_down + zeta (depth below the
// local surface), F_i(d) = exp(-k_i d) in deep water (the Smith effect), so p = 0 on the surface.
class Kinematics {
 public:
  explicit Kinematics(const WaveField& field) : field_(&field) {}
  double elevation(double x, double y, double t) const;
  // Total pressure (hydrostatic + dynamic incident) at a point, from the surface elevation above it.
  double pressure(double x, double y, double z_down, double t) const;
  // Particle velocity (earth NED) at a point below the surface, linear theory, stretched likewise.
  void velocity(double x, double y, double z_down, double t, double out[3]) const;

 private:
  const WaveField* field_;
};

}  // namespace shipsim::wave
