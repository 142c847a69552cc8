#include "shipsim/autopilot.hpp"

#include <cmath>

namespace shipsim::autopilot {

double PdAutopilot::command(double, const StateVector& y) {
  const double phi = y(idx::phi), theta = y(idx::theta);
  const double psi_dot = (std::sin(phi) * y(idx::q) + std::cos(phi) * y(idx::r)) / std::cos(theta);
  return -kp_ * wrap_angle(y(idx::psi) - psi_ref_) - kd_ * psi_dot;
}

std::unique_ptr<HeadingLaw> make_law(const Config& c) {
  const double psi_ref = deg2rad(
      c.optional_number("autopilot.heading_deg").value_or(c.number("initial.heading_deg")));
  if (c.str("autopilot.law") == "fixed") {
    return std::make_unique<FixedRudder>(deg2rad(c.number("autopilot.rudder_deg")), psi_ref);
  }
  return std::make_unique<PdAutopilot>(c.number("autopilot.kp"), c.number("autopilot.kd"),
                                       psi_ref);
}

}  // namespace shipsim::autopilot
