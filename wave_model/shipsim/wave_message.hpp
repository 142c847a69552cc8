// Conversion between the wave library and SHIPSIM_WAVE_FIELD (used by the nodes and the log tools).
#pragma once

#include <shipsim/wave_field_t.hpp>

#include "shipsim/wave_field.hpp"

namespace shipsim::wave {

inline shipsim::wave_field_t to_message(const WaveField& f, std::int64_t utime, std::int64_t seq) {
  shipsim::wave_field_t m{};
  m.utime = utime;
  m.seq = seq;
  m.field_id = f.field_id;
  m.seed = f.seed;
  m.description = f.description;
  m.depth_m = f.depth;
  m.ramp_s = f.ramp_s;
  m.current_speed_mps = f.current_speed;
  m.current_direction_rad = f.current_direction;
  m.num_components = static_cast<std::int32_t>(f.components.size());
  for (const auto& c : f.components) {
    m.amplitude_m.push_back(c.amplitude);
    m.omega_radps.push_back(c.omega);
    m.wavenumber_radpm.push_back(c.k);
    m.direction_rad.push_back(c.direction);
    m.phase_rad.push_back(c.phase);
  }
  return m;
}

// Returns false (and leaves `out` alone) for a message that does not describe a valid sea.
inline bool from_message(const shipsim::wave_field_t& m, WaveField& out) {
  const auto n = static_cast<size_t>(m.num_components);
  if (m.num_components < 0 || m.num_components > 10000 || m.amplitude_m.size() != n) return false;
  WaveField f;
  f.field_id = m.field_id;
  f.seed = m.seed;
  f.description = m.description;
  f.depth = m.depth_m;
  f.ramp_s = m.ramp_s;
  f.current_speed = m.current_speed_mps;
  f.current_direction = m.current_direction_rad;
  for (size_t i = 0; i < n; ++i) {
    Component c{m.amplitude_m[i], m.omega_radps[i], m.wavenumber_radpm[i], m.direction_rad[i],
                m.phase_rad[i]};
    if (!std::isfinite(c.amplitude) || !std::isfinite(c.omega) || !std::isfinite(c.k) ||
        !std::isfinite(c.direction) || !std::isfinite(c.phase) || c.k < 0 || c.amplitude < 0) {
      return false;
    }
    f.components.push_back(c);
  }
  if (!std::isfinite(f.depth) || !std::isfinite(f.ramp_s) || !std::isfinite(f.current_speed) ||
      !std::isfinite(f.current_direction)) {
    return false;
  }
  out = std::move(f);
  return true;
}

}  // namespace shipsim::wave
