// Heading autopilots: a law maps the ship state to a commanded rudder angle. The steering gear
// (servo lag, angle and rate limits) is part of the integrated state, whatever law commands it.
#pragma once

#include <memory>
#include <string>

#include "shipsim/config.hpp"
#include "shipsim/ship_state.hpp"

namespace shipsim::autopilot {

class HeadingLaw {
 public:
  virtual ~HeadingLaw() = default;
  virtual std::string name() const = 0;
  virtual double heading_reference() const = 0;
  // Commanded rudder angle [rad] (positive turns to starboard) for state y at time t.
  virtual double command(double t, const StateVector& y) = 0;
};

// The paper's PD law (eq. 15) in our sign convention: delta_c = -kp (psi - psi_ref) - kd psi',
// psi' the Euler yaw rate. The paper's k1, k2 are -kp, -kd.
class PdAutopilot final : public HeadingLaw {
 public:
  PdAutopilot(double kp, double kd, double psi_ref) : kp_(kp), kd_(kd), psi_ref_(psi_ref) {}
  std::string name() const override { return "pd"; }
  double heading_reference() const override { return psi_ref_; }
  double command(double t, const StateVector& y) override;

 private:
  double kp_, kd_, psi_ref_;
};

// A constant rudder angle (turning circles, sign checks).
class FixedRudder final : public HeadingLaw {
 public:
  FixedRudder(double delta, double psi_ref) : delta_(delta), psi_ref_(psi_ref) {}
  std::string name() const override { return "fixed"; }
  double heading_reference() const override { return psi_ref_; }
  double command(double, const StateVector&) override { return delta_; }

 private:
  double delta_, psi_ref_;
};

// The law the scenario's [autopilot] section describes.
std::unique_ptr<HeadingLaw> make_law(const Config& c);

}  // namespace shipsim::autopilot
