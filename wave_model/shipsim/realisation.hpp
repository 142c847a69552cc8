// Irregular seas: a spectrum, spreading and seed turned into a component table (WaveField),
// following docs/references/ship_physics.md §3.8. Single summation: every component has its own frequency and its
// own direction, and the frequencies are random, so the sea repeats neither in time nor in space.
//
//   equal-energy   N bins of equal energy; omega_i drawn from S restricted to bin i (stratified
//                  inverse-CDF sampling of S).
//   random-in-bin  N equal bins over [omega_min, omega_max]; omega_i uniform inside bin i.
//   amplitude      a_i = sqrt(2 E_i), E_i = int_bin S d omega (= S(omega_i) d omega_i with the
//                  bin's mean S), so sum a_i^2/2 is m0 of the discretised range, whatever the draw.
//   direction      mean + a cos-2s deviate by inverse-CDF sampling, stratified: the N strata of D
//                  are dealt to the components in random order, so the directions follow D closely
//                  even for small N and are independent of the frequencies. The directional weight
//                  is in where the directions fall, so it does not enter a_i.
//   phase          uniform on [0, 2 pi).
// Frequencies, phases and directions come from three jump()-separated xoshiro256** streams of the
// one seed: switching spreading on or off leaves the frequencies and phases unchanged.
// Finite depth: k_i from wavenumber_from_omega. A current shifts every component:
// omega_abs = omega_0 + k U_c cos(chi - chi_c).
#pragma once

#include <cstdint>
#include <memory>

#include "shipsim/config.hpp"
#include "shipsim/spectrum.hpp"
#include "shipsim/wave_field.hpp"

namespace shipsim::wave {

enum class Discretisation { kRandomInBin, kEqualEnergy };

// Default frequency range of a realisation, as factors of the peak frequency: for the ITTC shape
// exp(-20) of m0 lies below 0.5 wp and 0.5 % above 4 wp.
constexpr double kDefaultOmegaMinFactor = 0.5;
constexpr double kDefaultOmegaMaxFactor = 4.0;
// One message holds every component; 1000 of them are 40 kB (docs/references/architecture.md §4: keep messages < 60 kB).
constexpr int kMaxComponents = 1000;

struct IrregularSea {
  Spectrum spectrum = Spectrum::ittc(2.0, 8.0);
  int components = 100;
  Discretisation discretisation = Discretisation::kEqualEnergy;
  double omega_min = 0;       // intrinsic [rad/s]; <= 0: kDefaultOmegaMinFactor * wp
  double omega_max = 0;       // intrinsic [rad/s]; <= 0: kDefaultOmegaMaxFactor * wp
  double mean_direction = 0;  // of travel, from north, clockwise [rad]
  double spreading_s = 0;     // cos-2s exponent; 0: long-crested
  double depth = 0;           // <= 0: infinite
  double current_speed = 0;
  double current_direction = 0;
  double ramp_s = 0;
  std::uint64_t seed = 0;

  double lowest_omega() const;
  double highest_omega() const;
};

// The component table of `sea` (throws std::invalid_argument for impossible settings).
WaveField realise(const IrregularSea& sea);

// The [wave] keys of wave.type = irregular (and run.seed); throws ConfigError naming the key for a
// combination no single key's check can see.
IrregularSea irregular_sea_from_config(const Config& c);

// Inverse CDF of the cos-2s deviation from the mean direction, tabulated once for one s.
class Cos2sSampler {
 public:
  explicit Cos2sSampler(double s);
  // The deviation in (-pi, pi) below which lies the fraction u in [0, 1) of D.
  double quantile(double u) const;

 private:
  struct Table;
  std::shared_ptr<const Table> table_;
};

}  // namespace shipsim::wave
