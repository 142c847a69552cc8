// The autopilot's sample interval (autopilot.sample_s; empty: integrator.output_dt, as before):
// the control instants are every `control_every`-th logged state, k % control_every == 0, so the
// autopilot answers only those STATEs (shipsim-autopilot) and the integrator asks only at those
// (run_simulation). RunSettings::from_config refuses a sample_s that is not a whole multiple of
// output_dt.
#pragma once

#include <cmath>
#include <cstdint>

#include "shipsim/config.hpp"

namespace shipsim {

inline double autopilot_sample_s(const Config& c) {
  return c.optional_number("autopilot.sample_s").value_or(c.number("integrator.output_dt"));
}
inline std::int64_t control_every(const Config& c) {
  const double n = autopilot_sample_s(c) / c.number("integrator.output_dt");
  return n < 1 ? 1 : static_cast<std::int64_t>(std::llround(n));
}

}  // namespace shipsim
