#include "shipsim/manoeuvres.hpp"

#include <cmath>

namespace shipsim::logs {

Manoeuvres analyse(const Track& tr, double lpp, double wave_omega, double wave_k,
                   double wave_direction, double max_rudder) {
  Manoeuvres m;
  m.lpp_m = lpp;
  const std::size_t n = tr.t.size();
  if (n < 2) return m;
  constexpr double kPi = 3.14159265358979323846;
  const double deg = kPi / 180;

  // Turning circle: the last change of the rudder angle (beyond 0.1 deg) is the execute.
  const double held = tr.rudder[n - 1];
  if (std::abs(held) >= 5 * deg) {
    std::size_t k = n - 1;
    while (k > 0 && std::abs(tr.rudder[k - 1] - held) < 0.1 * deg) --k;
    // Execute: the last sample before the rudder left its previous angle (the ship's approach).
    std::size_t e = k;
    while (e > 0 && std::abs(tr.rudder[e] - tr.rudder[e - 1]) > 1e-9 * deg) --e;
    if (e < k) {
      m.execute_t = tr.t[e];
      const double psi0 = tr.psi[e], side = held > 0 ? 1.0 : -1.0;
      const double c = std::cos(psi0), s = std::sin(psi0);
      auto along = [&](std::size_t i) { return (tr.x[i] - tr.x[e]) * c + (tr.y[i] - tr.y[e]) * s; };
      auto across = [&](std::size_t i) {
        return side * (-(tr.x[i] - tr.x[e]) * s + (tr.y[i] - tr.y[e]) * c);
      };
      for (std::size_t i = e + 1; i < n; ++i) {
        const double a0 = side * (tr.psi[i - 1] - psi0), a1 = side * (tr.psi[i] - psi0);
        // Heading changes cross 90 and 180 deg between samples: interpolate linearly.
        for (double target : {90 * deg, 180 * deg}) {
          if (a0 < target && a1 >= target) {
            const double f = (target - a0) / (a1 - a0);
            const double al = along(i - 1) + f * (along(i) - along(i - 1));
            const double ac = across(i - 1) + f * (across(i) - across(i - 1));
            if (target < kPi) {
              m.advance_m = al;
              m.transfer_m = ac;
            } else {
              m.tactical_diameter_m = ac;
            }
          }
        }
      }
    }
  }

  if (!m.advance_m) m.execute_t.reset();  // no turn of 90 deg after it: not a turning circle

  // Capsize mechanism.
  if (wave_k > 0) m.celerity_mps = wave_omega / wave_k;
  // Surf-riding: captured by the wave, the ship keeps its place on it: from t_i on, for three
  // wave periods, its distance along the wave's direction stays within half a wave length of
  // the crest's, D(t) - D(t_i) - c (t - t_i) in [-lambda/2, lambda/2].
  const double period = wave_omega > 0 ? 2 * kPi / wave_omega : 0;
  const double half_length = wave_k > 0 ? kPi / wave_k : 0;
  auto along_wave = [&](std::size_t i) {
    return tr.x[i] * std::cos(wave_direction) + tr.y[i] * std::sin(wave_direction);
  };
  for (std::size_t i = 0; i < n && m.celerity_mps > 0 && !m.surf_riding_t; ++i) {
    const double d0 = along_wave(i);
    for (std::size_t j = i + 1; j < n; ++j) {
      const double dt = tr.t[j] - tr.t[i];
      if (std::abs(along_wave(j) - d0 - m.celerity_mps * dt) > half_length) break;
      if (dt >= 3 * period) {
        m.surf_riding_t = tr.t[i];
        break;
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!m.broaching_t && m.celerity_mps > 0 && std::abs(tr.psi[i] - tr.psi[0]) > 30 * deg && max_rudder > 0 &&
        std::abs(tr.rudder[i]) >= max_rudder - 1 * deg) {
      m.broaching_t = tr.t[i];
    }
  }
  return m;
}

}  // namespace shipsim::logs
