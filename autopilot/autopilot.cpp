#include "shipsim/autopilot.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace shipsim::autopilot {

double yaw_rate(const StateVector& y) {
  const double phi = y(idx::phi), theta = y(idx::theta);
  return (std::sin(phi) * y(idx::q) + std::cos(phi) * y(idx::r)) / std::cos(theta);
}

double PdAutopilot::command(double, const StateVector& y) {
  return -kp_ * wrap_angle(y(idx::psi) - psi_ref_) - kd_ * yaw_rate(y);
}

double PidAutopilot::command(double t, const StateVector& y) {
  if (started_ && t == t_last_) return u_last_;  // a repeated state: the same answer
  const double dt = started_ ? std::max(0.0, t - t_last_) : 0.0;
  const double e = wrap_angle(y(idx::psi) - psi_ref_);
  const double pd = -g_.kp * e - g_.kd * yaw_rate(y);
  const double q_plain = q_ - g_.ki * e * dt;
  const double u_plain = pd + q_plain;
  const double lim = g_.max_angle;
  switch (g_.anti_windup) {
    case AntiWindup::kOff:
      q_ = q_plain;
      break;
    case AntiWindup::kConditional: {
      // Integrate unless the command would be beyond the stop and the update pushes it further.
      const double dq = q_plain - q_;
      const bool pushes_out = (u_plain > lim && dq > 0) || (u_plain < -lim && dq < 0);
      if (!pushes_out) q_ = q_plain;
      break;
    }
    case AntiWindup::kBackCalculation: {
      const double excess = std::clamp(u_plain, -lim, lim) - u_plain;
      q_ = q_plain + excess * std::min(1.0, dt / g_.tracking_time);
      break;
    }
  }
  started_ = true;
  t_last_ = t;
  u_last_ = pd + q_;
  return u_last_;
}

std::string ZigZag::name() const {
  char buf[64];
  std::snprintf(buf, sizeof buf, "zigzag %g/%g", rad2deg(rudder_), rad2deg(heading_));
  return buf;
}

double ZigZag::command(double t, const StateVector& y) {
  if (t < start_) return 0.0;
  const double dev = wrap_angle(y(idx::psi) - psi_base_);
  if (side_ > 0 && dev >= heading_) {
    side_ = -1;
    ++reversals_;
  } else if (side_ < 0 && dev <= -heading_) {
    side_ = 1;
    ++reversals_;
  }
  return side_ * rudder_;
}

double FixedRudder::command(double t, const StateVector&) {
  double d = before_;
  for (const Step& s : schedule_) {
    if (t < s.t) break;
    d = s.delta;
  }
  return d;
}

namespace {

bool to_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return errno == 0 && end == s.c_str() + s.size() && std::isfinite(v);
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

}  // namespace

std::string parse_schedule(const std::string& text, std::vector<FixedRudder::Step>& out) {
  out.clear();
  const std::string want =
      "empty, or T:DEG pairs separated by commas (e.g. 0:10,30:-10), times >= 0 [s] strictly "
      "increasing, angles from -90 to 90 [deg]";
  if (trim(text).empty()) return "";
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto colon = item.find(':');
    double t = 0, d = 0;
    if (colon == std::string::npos || !to_double(trim(item.substr(0, colon)), t) ||
        !to_double(trim(item.substr(colon + 1)), d) || t < 0 || std::abs(d) > 90 ||
        (!out.empty() && t <= out.back().t)) {
      return want;
    }
    out.push_back({t, deg2rad(d)});
  }
  if (out.empty() || text.back() == ',') return want;
  return "";
}

std::unique_ptr<HeadingLaw> make_law(const Config& c) {
  const double psi_ref = deg2rad(
      c.optional_number("autopilot.heading_deg").value_or(c.number("initial.heading_deg")));
  const std::string law = c.str("autopilot.law");
  if (law == "fixed") {
    std::vector<FixedRudder::Step> schedule;
    const std::string problem = parse_schedule(c.str("autopilot.rudder_schedule"), schedule);
    if (!problem.empty()) c.fail("autopilot.rudder_schedule", "expected " + problem);
    return std::make_unique<FixedRudder>(deg2rad(c.number("autopilot.rudder_deg")),
                                         std::move(schedule), psi_ref);
  }
  if (law == "pid") {
    PidAutopilot::Gains g;
    g.kp = c.number("autopilot.kp");
    g.ki = c.number("autopilot.ki");
    g.kd = c.number("autopilot.kd");
    g.max_angle = deg2rad(c.number("rudder.max_angle_deg"));
    const std::string aw = c.str("autopilot.anti_windup");
    g.anti_windup = aw == "off"                ? PidAutopilot::AntiWindup::kOff
                    : aw == "back-calculation" ? PidAutopilot::AntiWindup::kBackCalculation
                                               : PidAutopilot::AntiWindup::kConditional;
    g.tracking_time = c.number("autopilot.tracking_time_s");
    return std::make_unique<PidAutopilot>(g, psi_ref);
  }
  if (law == "zigzag") {
    const double rudder = c.number("autopilot.zigzag_rudder_deg");
    const double heading = c.optional_number("autopilot.zigzag_heading_deg").value_or(rudder);
    if (rudder > c.number("rudder.max_angle_deg")) {
      c.fail("autopilot.zigzag_rudder_deg",
             "beyond the steering gear's limit rudder.max_angle_deg = " +
                 c.str("rudder.max_angle_deg") + " (allowed: up to that limit)");
    }
    return std::make_unique<ZigZag>(deg2rad(rudder), deg2rad(heading),
                                    c.str("autopilot.zigzag_first") == "starboard",
                                    c.number("autopilot.zigzag_start_s"), psi_ref);
  }
  return std::make_unique<PdAutopilot>(c.number("autopilot.kp"), c.number("autopilot.kd"),
                                       psi_ref);
}

std::vector<double> zigzag_overshoots(const std::vector<double>& t, const std::vector<double>& psi,
                                      double psi_base, double heading,
                                      const std::vector<double>& reversal_times) {
  std::vector<double> out;
  const std::size_t n = std::min(t.size(), psi.size());
  for (std::size_t r = 0; r < reversal_times.size(); ++r) {
    const double t0 = reversal_times[r];
    const double t1 = r + 1 < reversal_times.size() ? reversal_times[r + 1] : INFINITY;
    std::size_t i0 = 0;
    while (i0 < n && t[i0] < t0) ++i0;
    if (i0 >= n) break;
    const double side = wrap_angle(psi[i0] - psi_base) >= 0 ? 1.0 : -1.0;
    double peak = -INFINITY;
    std::size_t at = i0, last = i0;
    for (std::size_t i = i0; i < n && t[i] <= t1; ++i) {
      const double d = side * wrap_angle(psi[i] - psi_base);
      if (d > peak) {
        peak = d;
        at = i;
      }
      last = i;
    }
    if (at == last && last + 1 >= n) break;  // still turning when the history ends: incomplete
    out.push_back(peak - heading);
  }
  return out;
}

}  // namespace shipsim::autopilot
