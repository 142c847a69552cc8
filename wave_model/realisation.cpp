#include "shipsim/realisation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "quadrature.hpp"
#include "shipsim/random.hpp"

namespace shipsim::wave {

struct Cos2sSampler::Table {
  detail::CumulativeTable cdf;
};

Cos2sSampler::Cos2sSampler(double s) {
  if (!(s > 0 && s <= 1000)) throw std::invalid_argument("cos-2s spreading: need 0 < s <= 1000");
  // 4096 panels over [-pi, pi]: even at s = 1000 the spread sqrt(2/s) spans 30 panels.
  auto table = std::make_shared<Table>(Table{detail::CumulativeTable(
      [s](double x) { return std::pow(std::cos(0.5 * x), 2.0 * s); }, -kPi, kPi, 4096)});
  // Always-on check: the quadrature and G(s) of docs/references/ship_physics.md §3.8 must agree that int D = 1
  // (to 1e-6: for s << 1 the end points, where D ~ (pi - |x|)^{2s}, limit the quadrature).
  const double norm = table->cdf.total() * cos2s_normalisation(s);
  if (!(std::abs(norm - 1.0) < 1e-6)) {
    std::ostringstream m;
    m << "cos-2s spreading: normalisation check failed for s = " << s
      << " (int D - 1 = " << norm - 1.0 << ")";
    throw std::logic_error(m.str());
  }
  table_ = std::move(table);
}

double Cos2sSampler::quantile(double u) const {
  return table_->cdf.inverse(u * table_->cdf.total());
}

double IrregularSea::lowest_omega() const {
  return omega_min > 0 ? omega_min : kDefaultOmegaMinFactor * spectrum.peak_omega();
}
double IrregularSea::highest_omega() const {
  return omega_max > 0 ? omega_max : kDefaultOmegaMaxFactor * spectrum.peak_omega();
}

WaveField realise(const IrregularSea& sea) {
  const int n = sea.components;
  const double lo = sea.lowest_omega(), hi = sea.highest_omega();
  if (n < 1 || n > kMaxComponents) {
    throw std::invalid_argument("irregular sea: components must be 1.." +
                                std::to_string(kMaxComponents));
  }
  if (!(lo > 0 && hi > lo && std::isfinite(hi))) {
    throw std::invalid_argument("irregular sea: need 0 < omega_min < omega_max");
  }
  if (!(sea.spreading_s >= 0)) throw std::invalid_argument("irregular sea: spreading s < 0");

  // The energy table has whole panels per equal-width bin, so a bin's energy is a difference of
  // two entries and the bins' energies add up to the table's total.
  const int per_bin = std::max(4, (4096 + n - 1) / n);
  const Spectrum& spectrum = sea.spectrum;
  const detail::CumulativeTable energy([&spectrum](double w) { return spectrum.density(w); }, lo,
                                       hi, n * per_bin);
  const double m0 = energy.total();
  if (!(m0 > 0)) throw std::invalid_argument("irregular sea: no energy in the frequency range");

  Xoshiro256ss phase_rng(sea.seed);
  Xoshiro256ss omega_rng = phase_rng;
  omega_rng.jump();
  Xoshiro256ss direction_rng = omega_rng;
  direction_rng.jump();

  const auto nu = static_cast<size_t>(n);
  std::vector<double> omega0(nu), deviation(nu, 0.0);
  WaveField f;
  f.depth = sea.depth;
  f.ramp_s = sea.ramp_s;
  f.current_speed = sea.current_speed;
  f.current_direction = sea.current_direction;
  f.seed = static_cast<std::int64_t>(sea.seed);
  f.components.resize(nu);
  for (size_t i = 0; i < nu; ++i) {
    const int b = static_cast<int>(i);
    double e = 0;
    if (sea.discretisation == Discretisation::kRandomInBin) {
      const double w_lo = energy.edge(b * per_bin), w_hi = energy.edge((b + 1) * per_bin);
      omega0[i] = w_lo + omega_rng.uniform() * (w_hi - w_lo);
      e = energy.at_edge((b + 1) * per_bin) - energy.at_edge(b * per_bin);
    } else {
      omega0[i] = energy.inverse(m0 * ((static_cast<double>(b) + omega_rng.uniform()) / n));
      e = m0 / n;
    }
    f.components[i].amplitude = std::sqrt(2.0 * e);
    f.components[i].phase = 2.0 * kPi * phase_rng.uniform();
  }

  if (sea.spreading_s > 0) {
    const Cos2sSampler sampler(sea.spreading_s);
    std::vector<std::uint64_t> stratum(nu);
    std::iota(stratum.begin(), stratum.end(), std::uint64_t{0});
    for (size_t i = nu - 1; i > 0; --i) std::swap(stratum[i], stratum[direction_rng.below(i + 1)]);
    for (size_t i = 0; i < nu; ++i) {
      deviation[i] =
          sampler.quantile((static_cast<double>(stratum[i]) + direction_rng.uniform()) / n);
    }
  }

  double variance = 0;
  for (size_t i = 0; i < nu; ++i) {
    Component& c = f.components[i];
    c.direction = sea.mean_direction + deviation[i];
    c.k = wavenumber_from_omega(omega0[i], sea.depth);
    c.omega = omega0[i] + c.k * sea.current_speed * std::cos(c.direction - sea.current_direction);
    variance += 0.5 * c.amplitude * c.amplitude;
  }

  std::ostringstream d;
  d.precision(4);
  d << "irregular " << spectrum.describe() << ", " << n << " components " << lo << "-" << hi
    << " rad/s "
    << (sea.discretisation == Discretisation::kRandomInBin ? "random-in-bin" : "equal-energy")
    << ", ";
  if (sea.spreading_s > 0) {
    d << "short-crested cos-2s s=" << sea.spreading_s << " about ";
  } else {
    d << "long-crested toward ";
  }
  d << rad2deg(sea.mean_direction) << " deg, seed " << sea.seed
    << "; realised Hs=" << 4.0 * std::sqrt(variance) << " m";
  f.description = d.str();
  return f;
}

IrregularSea irregular_sea_from_config(const Config& c) {
  IrregularSea sea;
  const std::string shape = c.str("wave.spectrum");
  const double hs = c.number("wave.hs_m");
  const double tp = c.number("wave.tp_s");
  const auto gamma = c.optional_number("wave.gamma");
  const auto wind = c.optional_number("wave.wind_speed_mps");
  if (gamma && shape != "jonswap") {
    c.fail("wave.gamma",
           "only wave.spectrum = jonswap has a peak enhancement factor (ittc is "
           "jonswap with gamma = 1); leave it empty");
  }
  if (wind && shape != "pierson-moskowitz") {
    c.fail("wave.wind_speed_mps",
           "only wave.spectrum = pierson-moskowitz is defined by a wind "
           "speed; leave it empty");
  }
  if (shape == "ittc" || shape == "jonswap") {
    // A sea steeper than the breaking limit of its significant wave cannot exist.
    const double steepness = 2.0 * kPi * hs / (kGravity * tp * tp);
    if (steepness > 1.0 / 7.0) {
      std::ostringstream m;
      m << "the sea's steepness 2 pi Hs / (g Tp^2) = " << steepness
        << " exceeds the breaking limit 1/7 (wave.hs_m = " << hs << " m, wave.tp_s = " << tp
        << " s)";
      c.fail(c.is_set("wave.tp_s") && !c.is_set("wave.hs_m") ? "wave.tp_s" : "wave.hs_m", m.str());
    }
    sea.spectrum = shape == "ittc" ? Spectrum::ittc(hs, tp)
                   : gamma         ? Spectrum::jonswap(hs, tp, *gamma)
                                   : Spectrum::jonswap(hs, tp);
  } else {  // pierson-moskowitz
    if (wind && c.is_set("wave.hs_m")) {
      c.fail("wave.hs_m",
             "pierson-moskowitz takes either wave.hs_m or wave.wind_speed_mps, not "
             "both");
    }
    sea.spectrum = wind ? Spectrum::pierson_moskowitz_wind(*wind) : Spectrum::pierson_moskowitz(hs);
    if (c.is_set("wave.tp_s")) {
      std::ostringstream m;
      m.precision(4);
      m << "pierson-moskowitz is a one-parameter spectrum: its peak period follows from "
        << (wind ? "the wind" : "Hs") << " (here Tp = " << sea.spectrum.tp()
        << " s); leave wave.tp_s unset, or use wave.spectrum = ittc for a given Tp";
      c.fail("wave.tp_s", m.str());
    }
  }

  sea.components = static_cast<int>(c.integer("wave.components"));
  sea.discretisation = c.str("wave.discretisation") == "equal-energy"
                           ? Discretisation::kEqualEnergy
                           : Discretisation::kRandomInBin;
  sea.omega_min = c.optional_number("wave.omega_min_radps").value_or(0.0);
  sea.omega_max = c.optional_number("wave.omega_max_radps").value_or(0.0);
  if (sea.lowest_omega() >= sea.highest_omega()) {
    std::ostringstream m;
    m << "the frequency range is empty: omega_min = " << sea.lowest_omega()
      << " rad/s is not below omega_max = " << sea.highest_omega()
      << " rad/s (empty keys: " << kDefaultOmegaMinFactor << " and " << kDefaultOmegaMaxFactor
      << " times the peak " << sea.spectrum.peak_omega() << " rad/s)";
    c.fail(c.is_set("wave.omega_max_radps") ? "wave.omega_max_radps" : "wave.omega_min_radps",
           m.str());
  }
  sea.spreading_s = c.optional_number("wave.spreading_s").value_or(0.0);
  sea.mean_direction = direction_from_config(c);
  sea.depth = c.optional_number("wave.depth_m").value_or(0.0);
  sea.current_speed = c.number("wave.current_speed_mps");
  sea.current_direction = deg2rad(c.number("wave.current_direction_deg"));
  sea.ramp_s = c.number("wave.ramp_s");
  sea.seed = static_cast<std::uint64_t>(c.integer("run.seed"));
  return sea;
}

}  // namespace shipsim::wave
