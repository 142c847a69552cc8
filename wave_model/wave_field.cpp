#include "shipsim/wave_field.hpp"

#include <cmath>
#include <sstream>

#include "shipsim/realisation.hpp"

namespace shipsim::wave {

double WaveField::ramp(double t) const {
  if (ramp_s <= 0 || t >= ramp_s) return 1.0;
  if (t <= 0) return 0.0;
  return 0.5 * (1.0 - std::cos(kPi * t / ramp_s));
}

double wavenumber_from_omega(double omega, double depth) {
  const double k_deep = omega * omega / kGravity;
  if (depth <= 0) return k_deep;
  // Newton on g k tanh(k h) - omega^2, started from the deep-water value (converges monotonically).
  double k = std::max(k_deep, omega / std::sqrt(kGravity * depth));
  for (int i = 0; i < 50; ++i) {
    const double th = std::tanh(k * depth);
    const double f = kGravity * k * th - omega * omega;
    const double df = kGravity * (th + k * depth * (1.0 - th * th));
    const double dk = f / df;
    k -= dk;
    if (std::abs(dk) < 1e-15 * k) break;
  }
  return k;
}

double omega_from_wavenumber(double k, double depth) {
  return depth <= 0 ? std::sqrt(kGravity * k) : std::sqrt(kGravity * k * std::tanh(k * depth));
}

WaveField regular_wave(double height, double period, double direction, double phase, double depth,
                       double current_speed, double current_direction, double ramp_s) {
  WaveField f;
  f.depth = depth;
  f.ramp_s = ramp_s;
  f.current_speed = current_speed;
  f.current_direction = current_direction;
  Component c;
  c.amplitude = 0.5 * height;
  const double omega0 = 2.0 * kPi / period;
  c.k = wavenumber_from_omega(omega0, depth);
  c.omega = omega0 + c.k * current_speed * std::cos(direction - current_direction);
  c.direction = direction;
  c.phase = phase;
  f.components.push_back(c);
  std::ostringstream d;
  d << "regular H=" << height << " m T=" << period << " s lambda=" << 2 * kPi / c.k
    << " m dir=" << rad2deg(direction) << " deg";
  f.description = d.str();
  return f;
}

WaveField from_config(const Config& c) {
  const double depth = c.optional_number("wave.depth_m").value_or(0.0);
  const double current = c.number("wave.current_speed_mps");
  const double current_dir = deg2rad(c.number("wave.current_direction_deg"));
  const double ramp = c.number("wave.ramp_s");
  if (c.str("wave.type") == "none") {
    WaveField f;
    f.depth = depth;
    f.current_speed = current;
    f.current_direction = current_dir;
    f.description = "calm water";
    return f;
  }
  if (c.str("wave.type") == "irregular") return realise(irregular_sea_from_config(c));
  double period = c.number("wave.period_s");
  if (auto len = c.optional_number("wave.length_m")) {
    period = 2.0 * kPi / omega_from_wavenumber(2.0 * kPi / *len, depth);
  }
  return regular_wave(c.number("wave.height_m"), period, direction_from_config(c),
                      deg2rad(c.number("wave.phase_deg")), depth, current, current_dir, ramp);
}

double direction_from_config(const Config& c) {
  return deg2rad(c.number("initial.heading_deg") + c.number("wave.relative_heading_deg"));
}

namespace {
// Vertical decay of the dynamic pressure at depth d below the (local) surface. The finite-depth
// ratio cosh(k(h - d))/cosh(k h) is written as exp(-k d) (1 + e^{-2k(h-d)})/(1 + e^{-2k h}), which
// equals it exactly and cannot overflow (cosh overflows for k h > ~710).
inline double decay(const Component& c, double d, double depth) {
  if (depth <= 0) return std::exp(-c.k * d);
  return std::exp(-c.k * d) * (1.0 + std::exp(-2.0 * c.k * (depth - d))) /
         (1.0 + std::exp(-2.0 * c.k * depth));
}
// The same for sinh(k(h - d))/sinh(k h) (vertical velocity); 0 at the bottom.
inline double decay_vertical(const Component& c, double d, double depth) {
  if (depth <= 0) return std::exp(-c.k * d);
  return std::exp(-c.k * d) * (1.0 - std::exp(-2.0 * c.k * (depth - d))) /
         (1.0 - std::exp(-2.0 * c.k * depth));
}
inline double phase_of(const Component& c, double x, double y, double t) {
  return c.k * (x * std::cos(c.direction) + y * std::sin(c.direction)) - c.omega * t + c.phase;
}
}  // namespace

double Kinematics::elevation(double x, double y, double t) const {
  double z = 0;
  for (const auto& c : field_->components) z += c.amplitude * std::cos(phase_of(c, x, y, t));
  return field_->ramp(t) * z;
}

double Kinematics::pressure(double x, double y, double z_down, double t) const {
  const double r = field_->ramp(t);
  double zeta = 0;
  for (const auto& c : field_->components) zeta += c.amplitude * std::cos(phase_of(c, x, y, t));
  zeta *= r;
  const double d = z_down + zeta;
  double dyn = 0;
  for (const auto& c : field_->components) {
    dyn += c.amplitude * decay(c, d, field_->depth) * std::cos(phase_of(c, x, y, t));
  }
  return kWaterDensity * kGravity * (z_down + r * dyn);
}

void Kinematics::velocity(double x, double y, double z_down, double t, double out[3]) const {
  out[0] = out[1] = out[2] = 0;
  const double r = field_->ramp(t);
  const double d = z_down + elevation(x, y, t);
  for (const auto& c : field_->components) {
    const double th = phase_of(c, x, y, t);
    const double w0 = omega_from_wavenumber(c.k, field_->depth);  // intrinsic
    const double horiz = c.amplitude * w0 * decay(c, d, field_->depth) * std::cos(th);
    out[0] += horiz * std::cos(c.direction);
    out[1] += horiz * std::sin(c.direction);
    // Vertical velocity is up in Airy theory: w_up = a w0 e^{kz} sin theta; NED z is down.
    double vert = c.amplitude * w0 * std::sin(th);
    vert *= decay_vertical(c, d, field_->depth);
    out[2] -= vert;
  }
  out[0] = r * out[0] + field_->current_speed * std::cos(field_->current_direction);
  out[1] = r * out[1] + field_->current_speed * std::sin(field_->current_direction);
  out[2] = r * out[2];
}

}  // namespace shipsim::wave
