// Heading autopilots: a law maps the ship state at a control instant to a commanded rudder angle.
// The steering gear (servo lag, angle and rate limits) is part of the integrated state, whatever law
// commands it; a law only needs the angle limit for anti-windup.
//
// A law is called once per control instant t_k (in increasing t); a call repeated at the same t with
// the same state returns the same command and changes no internal state.
#pragma once

#include <memory>
#include <string>
#include <vector>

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

// The Euler yaw rate psi' = (sin(phi) q + cos(phi) r) / cos(theta) [rad/s].
double yaw_rate(const StateVector& y);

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

// PID: delta_c = -kp e - kd psi' + q, e = wrap(psi - psi_ref), the integral term q' = -ki e
// integrated by the rectangle rule over each control interval (q_k = q_(k-1) - ki e_k dt_k, so the
// command at t_k already reacts to e_k). Anti-windup against the steering gear's angle limit
// delta_max (rudder.max_angle_deg):
//   conditional       q is not updated when the updated command would lie beyond +-delta_max and
//                     the update pushes it further out (integration resumes as soon as the error
//                     drives the command back inside);
//   back-calculation  q_k = q_(k-1) - ki e_k dt + (sat(u) - u) dt / Tt, u the command with the plain
//                     update, Tt = autopilot.tracking_time_s (dt/Tt is capped at 1: at most the whole
//                     excess is removed in one interval);
//   off               plain integration (the integral winds up while the rudder is on its stop).
class PidAutopilot final : public HeadingLaw {
 public:
  enum class AntiWindup { kOff, kConditional, kBackCalculation };
  struct Gains {
    double kp = 1, ki = 0, kd = 1;
    double max_angle = 0.61;       // steering-gear limit [rad]
    AntiWindup anti_windup = AntiWindup::kConditional;
    double tracking_time = 5;      // back-calculation Tt [s]
  };
  PidAutopilot(const Gains& g, double psi_ref) : g_(g), psi_ref_(psi_ref) {}
  std::string name() const override { return "pid"; }
  double heading_reference() const override { return psi_ref_; }
  double command(double t, const StateVector& y) override;
  double integral_term() const { return q_; }  // q [rad]

 private:
  Gains g_;
  double psi_ref_;
  double q_ = 0;           // integral contribution to the command [rad]
  double t_last_ = 0, u_last_ = 0;
  bool started_ = false;
};

// The IMO zig-zag manoeuvre (MSC.137(76); ITTC 7.5-04-02-01), e.g. 10/10 or 20/20: from
// `start_time` the rudder is put to `rudder` on the first side; when the heading has deviated by
// `heading` from the base course toward that side the rudder is reversed, and so on, each reversal
// at the first control instant the deviation reaches the threshold. Before `start_time` the rudder
// is amidships.
class ZigZag final : public HeadingLaw {
 public:
  ZigZag(double rudder, double heading, bool starboard_first, double start_time, double psi_base)
      : rudder_(rudder), heading_(heading), start_(start_time), psi_base_(psi_base),
        side_(starboard_first ? 1 : -1) {}
  std::string name() const override;
  double heading_reference() const override { return psi_base_; }
  double command(double t, const StateVector& y) override;
  int reversals() const { return reversals_; }
  int side() const { return side_; }  // +1: rudder to starboard now, -1: to port

 private:
  double rudder_, heading_, start_, psi_base_;
  int side_;
  int reversals_ = 0;
};

// A piecewise-constant rudder angle: `before` until the first breakpoint, then each step's angle
// from its time on (turning circles, pull-outs, sign checks). An empty schedule is a constant.
class FixedRudder final : public HeadingLaw {
 public:
  struct Step {
    double t;      // [s]
    double delta;  // [rad]
  };
  FixedRudder(double before, std::vector<Step> schedule, double psi_ref)
      : before_(before), schedule_(std::move(schedule)), psi_ref_(psi_ref) {}
  FixedRudder(double delta, double psi_ref) : FixedRudder(delta, {}, psi_ref) {}
  std::string name() const override { return "fixed"; }
  double heading_reference() const override { return psi_ref_; }
  double command(double t, const StateVector&) override;

 private:
  double before_;
  std::vector<Step> schedule_;
  double psi_ref_;
};

// Parses autopilot.rudder_schedule text "t0:deg,t1:deg,..." (times strictly increasing, >= 0;
// angles in degrees within +-90). Returns "" and fills `out`, or what is allowed.
std::string parse_schedule(const std::string& text, std::vector<FixedRudder::Step>& out);

// The law the scenario's [autopilot] section describes. Throws ConfigError.
std::unique_ptr<HeadingLaw> make_law(const Config& c);

// The overshoot angles of a zig-zag trial from its heading history: after each rudder reversal,
// how far the heading deviation (psi - psi_base, wrapped) went beyond the switching angle before
// it turned back [rad]. `t`, `psi` are the sampled history; `reversal_times` the instants the
// rudder command changed side; `heading` the switching angle.
std::vector<double> zigzag_overshoots(const std::vector<double>& t, const std::vector<double>& psi,
                                      double psi_base, double heading,
                                      const std::vector<double>& reversal_times);

}  // namespace shipsim::autopilot
