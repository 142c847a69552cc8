// Irregular seas: spectra, spreading, the portable RNG and the realisation
// (docs/references/ship_physics.md §3.8; test ladder item 3 of section 4.3).
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <functional>
#include <vector>

#include "shipsim/random.hpp"
#include "shipsim/realisation.hpp"
#include "shipsim/spectrum.hpp"
#include "shipsim/wave_field.hpp"
#include "shipsim/wave_message.hpp"

using namespace shipsim;
using namespace shipsim::wave;

namespace {

// Composite Simpson with n (even) intervals: independent of the library's Gauss–Legendre.
double simpson(const std::function<double(double)>& f, double a, double b, int n) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + h * i);
  return s * h / 3.0;
}

// Closed-form energy of the ITTC shape between lo and hi:
//   int A w^-5 exp(-B w^-4) dw = A/(4B) exp(-B w^-4).
double ittc_energy(double hs, double tp, double lo, double hi) {
  const double wp = 2 * kPi / tp, b = 1.25 * std::pow(wp, 4);
  return hs * hs / 16.0 * (std::exp(-b / std::pow(hi, 4)) - std::exp(-b / std::pow(lo, 4)));
}

double sum_half_a2(const WaveField& f) {
  double v = 0;
  for (const auto& c : f.components) v += 0.5 * c.amplitude * c.amplitude;
  return v;
}

IrregularSea sea_of(const Spectrum& s, int n, Discretisation d, std::uint64_t seed,
                    double spreading = 0) {
  IrregularSea sea;
  sea.spectrum = s;
  sea.components = n;
  sea.discretisation = d;
  sea.seed = seed;
  sea.spreading_s = spreading;
  return sea;
}

std::vector<double> record(const WaveField& f, double dt, size_t n, double x = 37, double y = -12) {
  const Kinematics kin(f);
  std::vector<double> z(n);
  for (size_t i = 0; i < n; ++i) z[i] = kin.elevation(x, y, dt * static_cast<double>(i));
  return z;
}

// Normalised sample autocorrelation at lag m (mean removed; average over the overlap).
std::vector<double> autocorrelation(std::vector<double> z, size_t max_lag) {
  double mean = 0;
  for (double v : z) mean += v;
  mean /= static_cast<double>(z.size());
  for (double& v : z) v -= mean;
  double var = 0;
  for (double v : z) var += v * v;
  var /= static_cast<double>(z.size());
  std::vector<double> r(max_lag + 1);
  for (size_t m = 0; m <= max_lag; ++m) {
    double s = 0;
    for (size_t i = 0; i + m < z.size(); ++i) s += z[i] * z[i + m];
    r[m] = s / static_cast<double>(z.size() - m) / var;
  }
  return r;
}

}  // namespace

// ---------------------------------------------------------------- the RNG

TEST(WaveRandom, MatchesThePublishedReferenceOutputs) {
  // SplitMix64 from 0, and from 1234567; xoshiro256** from the state {1, 2, 3, 4}: the values of
  // the reference implementations (as pinned by e.g. rand_xoshiro's `reference` tests).
  SplitMix64 sm0(0);
  for (std::uint64_t want : {0xe220a8397b1dcdafULL, 0x6e789e6aa1b965f4ULL, 0x06c45d188009454fULL,
                             0xf88bb8a8724c81ecULL}) {
    EXPECT_EQ(sm0.next(), want);
  }
  SplitMix64 sm(1234567);
  for (std::uint64_t want : {6457827717110365317ULL, 3203168211198807973ULL, 9817491932198370423ULL,
                             4593380528125082431ULL, 16408922859458223821ULL}) {
    EXPECT_EQ(sm.next(), want);
  }
  auto x = Xoshiro256ss::from_state({1, 2, 3, 4});
  for (std::uint64_t want :
       {11520ULL, 0ULL, 1509978240ULL, 1215971899390074240ULL, 1216172134540287360ULL,
        607988272756665600ULL, 16172922978634559625ULL, 8476171486693032832ULL,
        10595114339597558777ULL, 2904607092377533576ULL}) {
    EXPECT_EQ(x.next(), want);
  }
}

TEST(WaveRandom, SeedingJumpAndConversionsArePinned) {
  // From an independent (Python, arbitrary-precision) transcription of the reference C code; seed
  // 42's third output also appears in other published SplitMix-seeded xoshiro256** tests.
  Xoshiro256ss s0(0), s42(42);
  EXPECT_EQ(s0.next(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(s0.next(), 0xbf6e1f784956452aULL);
  EXPECT_EQ(s42.next(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(s42.next(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(s42.next(), 0xae17533239e499a1ULL);
  auto j = Xoshiro256ss::from_state({1, 2, 3, 4});
  j.jump();
  EXPECT_EQ(j.next(), 0xbbd2f312298443d8ULL);
  EXPECT_EQ(j.next(), 0x62e57db2d5706577ULL);
  Xoshiro256ss j0(0);
  j0.jump();
  EXPECT_EQ(j0.next(), 0x376215edc846d62cULL);

  // uniform(): top 53 bits times 2^-53, so 11520 -> 5 * 2^-53 and 0 -> 0 exactly.
  auto u = Xoshiro256ss::from_state({1, 2, 3, 4});
  EXPECT_EQ(u.uniform(), 5.0 * 0x1.0p-53);
  EXPECT_EQ(u.uniform(), 0.0);
  // The largest output maps below 1.
  EXPECT_LT(static_cast<double>(~std::uint64_t{0} >> 11) * 0x1.0p-53, 1.0);

  // Moments of uniform() and an unbiased below(): 4 standard errors.
  Xoshiro256ss r(7);
  const int n = 400000;
  double m1 = 0, m2 = 0;
  for (int i = 0; i < n; ++i) {
    const double v = r.uniform();
    ASSERT_GE(v, 0.0);
    ASSERT_LT(v, 1.0);
    m1 += v;
    m2 += v * v;
  }
  EXPECT_NEAR(m1 / n, 0.5, 4 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(m2 / n, 1.0 / 3, 4 * std::sqrt(4.0 / 45 / n));
  int count[3] = {0, 0, 0};
  for (int i = 0; i < 30000; ++i) ++count[r.below(3)];
  for (int c : count) EXPECT_NEAR(c, 10000, 4 * std::sqrt(30000 * (1.0 / 3) * (2.0 / 3)));
}

// ---------------------------------------------------------------- spectra

TEST(WaveSpectra, ZerothMomentIsHsSquaredOver16ForIttcAndPiersonMoskowitz) {
  for (const Spectrum& s :
       {Spectrum::ittc(2.5, 7.4), Spectrum::ittc(6.0, 12.0), Spectrum::pierson_moskowitz(3.0),
        Spectrum::pierson_moskowitz_wind(15.0)}) {
    const double m0 = s.moment(0);
    EXPECT_NEAR(m0 / (s.hs() * s.hs() / 16.0), 1.0, 1e-9) << s.describe();
    // Independent check of the library's quadrature (Simpson, linear omega).
    const double lo = 0.3 * s.peak_omega(), hi = 5.0 * s.peak_omega();
    EXPECT_NEAR(s.moment(0, lo, hi), simpson(s, lo, hi, 200000), 1e-10 * m0) << s.describe();
  }
}

TEST(WaveSpectra, IttcMatchesTheReferenceCoefficients) {
  // docs/references/ship_physics.md §3.8 in the rounded form S = 487 Hs^2/Tp^4 w^-5 exp(-1949/Tp^4 w^-4).
  const double hs = 2.5, tp = 7.4;
  const Spectrum s = Spectrum::ittc(hs, tp);
  const double tp4 = std::pow(tp, 4);
  for (double f : {0.8, 0.9, 1.0, 1.3, 2.0, 3.0}) {
    const double w = f * 2 * kPi / tp;
    const double ref =
        487 * hs * hs / tp4 * std::pow(w, -5) * std::exp(-1949 / tp4 / std::pow(w, 4));
    EXPECT_NEAR(s(w) / ref, 1.0, 2e-3) << f;
  }
}

TEST(WaveSpectra, JonswapZerothMomentWithinItsNormalisation) {
  const double hs = 3.0, tp = 9.0;
  for (double gamma : {1.0, 2.0, 3.3, 5.0, 7.0}) {
    const Spectrum s = Spectrum::jonswap(hs, tp, gamma);
    const double err = s.moment(0) / (hs * hs / 16.0) - 1.0;
    RecordProperty("m0_error_gamma_" + std::to_string(gamma), std::to_string(err));
    // DNV's 1 - 0.287 ln(gamma) is an approximation: 0 at gamma = 1, within 2 % up to 7.
    EXPECT_LT(std::abs(err), gamma == 1.0 ? 1e-9 : 0.02) << gamma;
  }
  // gamma = 1 is the ITTC shape.
  for (double w : {0.5, 0.7, 1.0, 2.0}) {
    EXPECT_NEAR(Spectrum::jonswap(hs, tp, 1.0)(w), Spectrum::ittc(hs, tp)(w), 1e-15);
  }
  // A larger gamma concentrates the energy at the peak.
  EXPECT_GT(Spectrum::jonswap(hs, tp, 5.0)(2 * kPi / tp),
            1.6 * Spectrum::ittc(hs, tp)(2 * kPi / tp));
}

TEST(WaveSpectra, PeakIsAtTp) {
  auto argmax = [](const Spectrum& s) {  // golden section on [0.5, 2] wp (unimodal)
    double a = 0.5 * s.peak_omega(), b = 2.0 * s.peak_omega();
    const double g = (std::sqrt(5.0) - 1) / 2;
    for (int i = 0; i < 200 && b - a > 1e-12; ++i) {
      const double c = b - g * (b - a), d = a + g * (b - a);
      if (s(c) > s(d))
        b = d;
      else
        a = c;
    }
    return 0.5 * (a + b);
  };
  for (const Spectrum& s : {Spectrum::ittc(2.5, 7.4), Spectrum::jonswap(2.5, 7.4, 3.3),
                            Spectrum::jonswap(4.0, 7.0), Spectrum::pierson_moskowitz(3.0)}) {
    EXPECT_NEAR(argmax(s), 2 * kPi / s.tp(), 1e-6) << s.describe();
  }
  EXPECT_DOUBLE_EQ(Spectrum::ittc(2.5, 7.4).tp(), 7.4);
  EXPECT_DOUBLE_EQ(Spectrum::jonswap(2.5, 7.4, 2.0).tp(), 7.4);
  // Pierson–Moskowitz from the wind (19.5 m): the classical wp = 0.877 g/V and Hs = 0.21 V^2/g.
  const double v = 15.0;
  const Spectrum pm = Spectrum::pierson_moskowitz_wind(v);
  EXPECT_NEAR(argmax(pm) * v / kGravity, 0.877, 1e-3);
  EXPECT_NEAR(pm.hs() * kGravity / (v * v), 0.21, 2e-3);
  // From Hs: wp = 0.40 sqrt(g/Hs) (= (0.8 * 4 * 8.1e-3)^(1/4) sqrt(g/Hs)).
  EXPECT_NEAR(Spectrum::pierson_moskowitz(3.0).peak_omega() / std::sqrt(kGravity / 3.0), 0.4012,
              1e-4);
}

TEST(WaveSpectra, IttcMeanAndZeroCrossingPeriods) {
  for (double tp : {5.0, 7.4, 14.0}) {
    const Spectrum s = Spectrum::ittc(2.0, tp);
    const double m0 = s.moment(0), m1 = s.moment(1), m2 = s.moment(2);
    const double t1 = 2 * kPi * m0 / m1, tz = 2 * kPi * std::sqrt(m0 / m2);
    EXPECT_NEAR(t1 / tp, 0.772, 5e-4);
    EXPECT_NEAR(tz / tp, 0.710, 5e-4);
    // Closed forms: T1/Tp = (4/5)^(1/4) / Gamma(3/4), Tz/Tp = (4/(5 pi))^(1/4).
    EXPECT_NEAR(t1 / tp, std::pow(0.8, 0.25) / std::tgamma(0.75), 1e-7);
    EXPECT_NEAR(tz / tp, std::pow(0.8 / kPi, 0.25), 1e-7);
  }
}

TEST(WaveSpectra, DnvGammaRule) {
  // k = Tp / sqrt(Hs) with Hs = 4 m: k = Tp / 2.
  EXPECT_EQ(dnv_jonswap_gamma(4.0, 6.0), 5.0);  // k = 3
  EXPECT_EQ(dnv_jonswap_gamma(4.0, 7.2), 5.0);  // k = 3.6 (the boundary belongs to 5)
  EXPECT_NEAR(dnv_jonswap_gamma(4.0, 8.0), std::exp(5.75 - 4.6), 1e-14);  // k = 4
  EXPECT_NEAR(dnv_jonswap_gamma(4.0, 9.0), std::exp(5.75 - 1.15 * 4.5), 1e-14);
  EXPECT_NEAR(dnv_jonswap_gamma(4.0, 10.0), 1.0, 1e-14);  // k = 5, continuous
  EXPECT_EQ(dnv_jonswap_gamma(4.0, 10.5), 1.0);
  EXPECT_EQ(dnv_jonswap_gamma(4.0, 20.0), 1.0);
  const Spectrum s = Spectrum::jonswap(4.0, 8.0);
  EXPECT_TRUE(s.gamma_from_dnv_rule());
  EXPECT_EQ(s.gamma(), dnv_jonswap_gamma(4.0, 8.0));
}

// ---------------------------------------------------------------- directional spreading

TEST(WaveSpreading, Cos2sIsNormalised) {
  EXPECT_NEAR(cos2s_normalisation(1.0), 1.0 / kPi, 1e-15);  // docs/references/ship_physics.md §3.8: G(1) = 1/pi
  EXPECT_NEAR(cos2s_normalisation(0.5), 0.25, 1e-15);       // Gamma(1.5)^2 / (pi Gamma(2))
  for (double s : {0.5, 1.0, 2.5, 10.0, 75.0, 300.0}) {
    const double total = simpson([s](double t) { return cos2s_density(t, s); }, -kPi, kPi, 200000);
    EXPECT_NEAR(total, 1.0, 1e-9) << s;
    // The mean resultant length of cos-2s is s / (s + 1).
    const double mean_cos =
        simpson([s](double t) { return cos2s_density(t, s) * std::cos(t); }, -kPi, kPi, 200000);
    EXPECT_NEAR(mean_cos, s / (s + 1), 1e-9) << s;
  }
}

TEST(WaveSpreading, SampledDirectionsFollowTheSpreadingFunction) {
  const double s = 6.0, mean = deg2rad(30.0);
  const int n = 1000;
  IrregularSea sea = sea_of(Spectrum::ittc(2.0, 8.0), n, Discretisation::kRandomInBin, 3, s);
  sea.mean_direction = mean;
  const WaveField f = realise(sea);
  std::vector<double> dev;
  double mean_cos = 0;
  for (const auto& c : f.components) {
    dev.push_back(c.direction - mean);
    mean_cos += std::cos(c.direction - mean) / n;
  }
  std::sort(dev.begin(), dev.end());
  ASSERT_GT(dev.front(), -kPi);
  ASSERT_LT(dev.back(), kPi);
  // Independent CDF of D (Simpson), compared at every sample: the directions are drawn one per
  // stratum of D, so the i-th smallest lies in the i-th stratum: |F_n - F| <= 1/n everywhere.
  const int panels = 20000;
  const double h = 2 * kPi / panels;
  auto density = [s](double t) { return cos2s_density(t, s); };
  std::vector<double> cum(panels + 1, 0.0);
  for (int k = 0; k < panels; ++k) {
    cum[static_cast<size_t>(k) + 1] =
        cum[static_cast<size_t>(k)] + simpson(density, -kPi + h * k, -kPi + h * (k + 1), 8);
  }
  auto cdf = [&](double x) {
    const int k = std::clamp(static_cast<int>((x + kPi) / h), 0, panels - 1);
    return cum[static_cast<size_t>(k)] + simpson(density, -kPi + h * k, x, 8);
  };
  double ks = 0;
  for (int i = 0; i < n; ++i) {
    const double F = cdf(dev[static_cast<size_t>(i)]);
    EXPECT_GE(F, static_cast<double>(i) / n - 1e-7) << i;
    EXPECT_LE(F, static_cast<double>(i + 1) / n + 1e-7) << i;
    ks = std::max({ks, std::abs(F - static_cast<double>(i) / n),
                   std::abs(F - static_cast<double>(i + 1) / n)});
  }
  RecordProperty("ks_distance", std::to_string(ks));
  EXPECT_LE(ks, 1.0 / n + 1e-7);
  EXPECT_NEAR(mean_cos, s / (s + 1), 2.0 / n);
  // Directions are dealt to the frequencies at random: no trend of direction with frequency.
  double sxy = 0, sxx = 0, syy = 0;
  for (int i = 0; i < n; ++i) {
    const double x = i - 0.5 * (n - 1), y = f.components[static_cast<size_t>(i)].direction - mean;
    sxy += x * y;
    sxx += x * x;
    syy += y * y;
  }
  EXPECT_LT(std::abs(sxy / std::sqrt(sxx * syy)), 4.0 / std::sqrt(n));
}

TEST(WaveSpreading, LongCrestedSeaHasOneDirection) {
  IrregularSea sea = sea_of(Spectrum::ittc(2.0, 8.0), 50, Discretisation::kEqualEnergy, 1, 0.0);
  sea.mean_direction = 1.2;
  for (const auto& c : realise(sea).components) EXPECT_EQ(c.direction, 1.2);
}

// ---------------------------------------------------------------- the realisation

TEST(WaveRealisation, VarianceIsM0OfTheDiscretisedRange) {
  const double hs = 2.5, tp = 7.4, wp = 2 * kPi / tp;
  for (auto d : {Discretisation::kRandomInBin, Discretisation::kEqualEnergy}) {
    for (int n : {7, 100, 1000}) {
      const WaveField f = realise(sea_of(Spectrum::ittc(hs, tp), n, d, 5));
      const double want = ittc_energy(hs, tp, 0.5 * wp, 4.0 * wp);
      EXPECT_NEAR(sum_half_a2(f) / want, 1.0, 1e-12) << n;
    }
  }
  // JONSWAP (no closed form): against Simpson over an explicit range.
  IrregularSea sea = sea_of(Spectrum::jonswap(hs, tp, 3.3), 100, Discretisation::kEqualEnergy, 5);
  sea.omega_min = 0.4;
  sea.omega_max = 2.9;
  const double want = simpson(sea.spectrum, 0.4, 2.9, 400000);
  EXPECT_NEAR(sum_half_a2(realise(sea)) / want, 1.0, 1e-10);
  sea.discretisation = Discretisation::kRandomInBin;
  EXPECT_NEAR(sum_half_a2(realise(sea)) / want, 1.0, 1e-10);
}

TEST(WaveRealisation, EveryComponentLiesInItsOwnBin) {
  const double hs = 2.5, tp = 7.4, wp = 2 * kPi / tp, lo = 0.5 * wp, hi = 4 * wp;
  const int n = 100;
  const WaveField rb = realise(sea_of(Spectrum::ittc(hs, tp), n, Discretisation::kRandomInBin, 9));
  const double dw = (hi - lo) / n;
  for (int i = 0; i < n; ++i) {
    const auto& c = rb.components[static_cast<size_t>(i)];
    EXPECT_GE(c.omega, lo + i * dw - 1e-12);
    EXPECT_LE(c.omega, lo + (i + 1) * dw + 1e-12);
    // The amplitude carries the bin's energy.
    EXPECT_NEAR(0.5 * c.amplitude * c.amplitude,
                ittc_energy(hs, tp, lo + i * dw, lo + (i + 1) * dw), 1e-13 * hs * hs);
  }
  // Equal energy: equal amplitudes, and the cumulative energy below omega_i (closed form) falls
  // in the i-th n-th of the total.
  const WaveField ee = realise(sea_of(Spectrum::ittc(hs, tp), n, Discretisation::kEqualEnergy, 9));
  const double total = ittc_energy(hs, tp, lo, hi);
  for (int i = 0; i < n; ++i) {
    const auto& c = ee.components[static_cast<size_t>(i)];
    EXPECT_EQ(c.amplitude, ee.components[0].amplitude);
    const double u = ittc_energy(hs, tp, lo, c.omega) / total;
    EXPECT_GE(u, static_cast<double>(i) / n - 1e-12) << i;
    EXPECT_LE(u, static_cast<double>(i + 1) / n + 1e-12) << i;
  }
  // Single summation: no two components share a frequency or (short-crested) a direction.
  const WaveField sc =
      realise(sea_of(Spectrum::ittc(hs, tp), n, Discretisation::kEqualEnergy, 9, 4.0));
  for (size_t i = 0; i < sc.components.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      EXPECT_NE(sc.components[i].omega, sc.components[j].omega);
      EXPECT_NE(sc.components[i].direction, sc.components[j].direction);
    }
  }
}

TEST(WaveRealisation, SampleStandardDeviationOfALongRecordIsHsOver4) {
  // One realisation, a 24-hour record at 2 Hz. For fixed amplitudes and frequencies and random
  // phases, the record's mean square deviates from sum a_i^2/2 by the slow beats of the pairs:
  //   Var = sum_{i<j} (a_i a_j)^2 / 2 [K(w_i - w_j) + K(w_i + w_j)] + sum_i (a_i^2/2)^2 / 2 K(2
  //   w_i),
  // K(x) = |mean_k exp(i x t_k)|^2 (Dirichlet kernel). The bound is 4 of those standard deviations,
  // plus, against Hs/4, the energy outside the discretised range.
  const double hs = 2.5, tp = 7.4, dt = 0.5;
  const size_t n = 172800;
  for (auto d : {Discretisation::kRandomInBin, Discretisation::kEqualEnergy}) {
    const WaveField f = realise(sea_of(Spectrum::ittc(hs, tp), 100, d, 11));
    const std::vector<double> z = record(f, dt, n);
    double mean = 0, ms = 0;
    for (double v : z) mean += v / static_cast<double>(n);
    for (double v : z) ms += (v - mean) * (v - mean) / static_cast<double>(n);
    auto K = [&](double x) {
      const double s = std::sin(0.5 * x * dt);
      if (std::abs(s) < 1e-300) return 1.0;
      const double r =
          std::sin(0.5 * x * dt * static_cast<double>(n)) / (static_cast<double>(n) * s);
      return r * r;
    };
    double var = 0;
    const auto& c = f.components;
    for (size_t i = 0; i < c.size(); ++i) {
      const double ei = c[i].amplitude * c[i].amplitude;
      var += 0.125 * ei * ei * K(2 * c[i].omega);
      for (size_t j = 0; j < i; ++j) {
        const double p = ei * c[j].amplitude * c[j].amplitude;
        var += 0.5 * p * (K(c[i].omega - c[j].omega) + K(c[i].omega + c[j].omega));
      }
    }
    const double sd_ms = std::sqrt(var);
    EXPECT_NEAR(ms, sum_half_a2(f), 4 * sd_ms);
    const double sigma = std::sqrt(ms), sd_sigma = sd_ms / (2 * sigma);
    // The energy the default range [0.5, 4] wp leaves out, from the closed form.
    const double wp = 2 * kPi / tp;
    const double truncation = hs / 4 - std::sqrt(ittc_energy(hs, tp, 0.5 * wp, 4 * wp));
    EXPECT_GT(truncation, 0.0);
    EXPECT_NEAR(sigma, hs / 4, truncation + 4 * sd_sigma);
    const std::string tag = d == Discretisation::kRandomInBin ? "random_in_bin" : "equal_energy";
    RecordProperty("sigma_over_hs4_" + tag, std::to_string(sigma / (hs / 4)));
    RecordProperty("sd_sigma_rel_" + tag, std::to_string(sd_sigma / (hs / 4)));
    RecordProperty("truncation_rel_" + tag, std::to_string(truncation / (hs / 4)));
  }
}

TEST(WaveRealisation, NoRepetitionWithinAThreeHourRun) {
  // The autocorrelation of a realisation at lags beyond the correlation time is
  //   rho(tau) ~ sum E_i cos(w_i tau) / sum E_i,
  // which, with the frequencies random in their bins, has the standard deviation
  // s = sqrt(sum E_i^2 / 2) / sum E_i over the draws (equal energy: sqrt(1 / 2N)). Over ~3000
  // independent lags in half a 3-hour record, 5.5 s is exceeded with probability ~1e-4; 0.02 more
  // allows for the finite record (its cross terms are ~1e-3, see the test above). Equally spaced
  // frequencies with the same d omega repeat exactly after 2 pi / d omega and must break the bound.
  const double hs = 2.5, tp = 7.4, dt = 0.5, wp = 2 * kPi / tp;
  const size_t n = static_cast<size_t>(3 * 3600 / dt), max_lag = n / 2;
  const size_t first = static_cast<size_t>(10 * tp / dt);
  auto worst = [&](const WaveField& f, size_t* at, double* rms) {
    const std::vector<double> r = autocorrelation(record(f, dt, n), max_lag);
    double m = 0, ss = 0;
    for (size_t k = first; k <= max_lag; ++k) {
      ss += r[k] * r[k];
      if (std::abs(r[k]) > m) {
        m = std::abs(r[k]);
        *at = k;
      }
    }
    *rms = std::sqrt(ss / static_cast<double>(max_lag + 1 - first));
    return m;
  };
  auto spread = [](const WaveField& f) {
    double s1 = 0, s2 = 0;
    for (const auto& c : f.components) {
      const double e = 0.5 * c.amplitude * c.amplitude;
      s1 += e;
      s2 += e * e;
    }
    return std::sqrt(s2 / 2) / s1;
  };
  auto bound = [&](const WaveField& f) { return 5.5 * spread(f) + 0.02; };
  for (auto d : {Discretisation::kRandomInBin, Discretisation::kEqualEnergy}) {
    const WaveField f = realise(sea_of(Spectrum::ittc(hs, tp), 100, d, 2));
    size_t at = 0;
    double rms = 0;
    const double peak = worst(f, &at, &rms), b = bound(f);
    const std::string tag = d == Discretisation::kRandomInBin ? "random_in_bin" : "equal_energy";
    RecordProperty("acf_peak_" + tag, std::to_string(peak));
    RecordProperty("acf_peak_lag_s_" + tag, std::to_string(dt * static_cast<double>(at)));
    RecordProperty("acf_bound_" + tag, std::to_string(b));
    RecordProperty("acf_rms_" + tag, std::to_string(rms));
    RecordProperty("acf_s_" + tag, std::to_string(spread(f)));
    EXPECT_LT(peak, b) << tag << " at " << dt * static_cast<double>(at) << " s";
    EXPECT_LT(b, 0.8);
    // The long-lag fluctuation is the one predicted by s (not a recurrence).
    EXPECT_NEAR(rms / spread(f), 1.0, 0.3);

    if (d == Discretisation::kRandomInBin) {
      // The same table with the frequencies moved to the bin centres: equally spaced, d omega.
      WaveField eq = f;
      const double lo = 0.5 * wp, dw = 3.5 * wp / 100;
      for (size_t i = 0; i < eq.components.size(); ++i) {
        auto& c = eq.components[i];
        c.omega = lo + (static_cast<double>(i) + 0.5) * dw;
        c.k = wavenumber_from_omega(c.omega, 0.0);
      }
      size_t at_eq = 0;
      double rms_eq = 0;
      const double peak_eq = worst(eq, &at_eq, &rms_eq);
      const double t_rep = 2 * kPi / dw;
      RecordProperty("acf_peak_equally_spaced", std::to_string(peak_eq));
      RecordProperty("acf_peak_lag_s_equally_spaced",
                     std::to_string(dt * static_cast<double>(at_eq)));
      EXPECT_GT(peak_eq, bound(eq));
      EXPECT_GT(peak_eq, 0.95);
      // ... at a multiple of the repeat period.
      const double lag = dt * static_cast<double>(at_eq);
      EXPECT_NEAR(lag / t_rep, std::round(lag / t_rep), 0.01) << lag << " vs " << t_rep;
    }
  }
}

TEST(WaveRealisation, SameSeedSameTableBitForBit) {
  auto bits = [](const WaveField& f) {
    std::vector<std::uint64_t> b;
    for (const auto& c : f.components) {
      for (double v : {c.amplitude, c.omega, c.k, c.direction, c.phase}) {
        b.push_back(std::bit_cast<std::uint64_t>(v));
      }
    }
    return b;
  };
  for (auto d : {Discretisation::kRandomInBin, Discretisation::kEqualEnergy}) {
    IrregularSea sea = sea_of(Spectrum::jonswap(3.0, 8.0), 120, d, 1234, 8.0);
    sea.depth = 25;
    const WaveField a = realise(sea), b = realise(sea);
    EXPECT_EQ(bits(a), bits(b));
    EXPECT_EQ(a.seed, 1234);
    // Through the message, bit for bit, with the seed.
    WaveField m;
    ASSERT_TRUE(from_message(to_message(a, 0, 0), m));
    EXPECT_EQ(bits(m), bits(a));
    EXPECT_EQ(m.seed, 1234);
    // Another seed: every phase, frequency and direction differs.
    sea.seed = 1235;
    const WaveField c = realise(sea);
    for (size_t i = 0; i < a.components.size(); ++i) {
      EXPECT_NE(a.components[i].phase, c.components[i].phase);
      EXPECT_NE(a.components[i].omega, c.components[i].omega);
      EXPECT_NE(a.components[i].direction, c.components[i].direction);
    }
    // The streams are separate: spreading changes the directions only.
    sea.seed = 1234;
    sea.spreading_s = 0;
    const WaveField lc = realise(sea);
    for (size_t i = 0; i < a.components.size(); ++i) {
      EXPECT_EQ(lc.components[i].phase, a.components[i].phase);
      EXPECT_EQ(lc.components[i].omega, a.components[i].omega);
      EXPECT_EQ(lc.components[i].amplitude, a.components[i].amplitude);
    }
  }
}

TEST(WaveRealisation, SeedsGiveThePinnedTable) {
  // Phases and random-in-bin frequencies are integer-to-double conversions, products and sums
  // only, so they are pinned bit for bit on every machine; amplitudes pass through exp() and are
  // pinned to rounding. Seed 0 is a valid seed like any other.
  struct Pin {
    std::uint64_t seed;
    double phase[3], omega[3], amplitude[3];
  };
  // (Phases and frequencies reproduced bit for bit by an independent Python transcription.)
  const Pin pins[] = {
      {0,
       {0x1.6fb1a373126f1p-1, 0x1.45e66421f4198p+2, 0x1.28d1a00498aap-6},
       {0x1.19feca51dad3p-1, 0x1.a04352b75c635p+0, 0x1.547fa8ca9c537p+1},
       {0x1.61b47d5729342p-5, 0x1.22ce693c1f1c1p-4, 0x1.5a89a845ae5bbp-6}},
      {7,
       {0x1.b364c6ab15bf8p+1, 0x1.395dec46c85d1p-2, 0x1.e53ed6e90666bp-3},
       {0x1.225e19c6b95e8p-1, 0x1.9fbb08d232d19p+0, 0x1.56a16d4c312b9p+1},
       {0x1.61b47d5729342p-5, 0x1.22ce693c1f1c1p-4, 0x1.5a89a845ae5bbp-6}},
  };
  for (const Pin& p : pins) {
    IrregularSea sea = sea_of(Spectrum::ittc(2.5, 7.4), 100, Discretisation::kRandomInBin, p.seed);
    sea.omega_min = 0.25;
    sea.omega_max = 3.25;
    const WaveField f = realise(sea);
    for (size_t i = 0; i < 3; ++i) {
      const auto& c = f.components[i * 35 + 10];
      EXPECT_EQ(c.phase, p.phase[i]) << p.seed << " " << i;
      EXPECT_EQ(c.omega, p.omega[i]) << p.seed << " " << i;
      EXPECT_NEAR(c.amplitude, p.amplitude[i], 1e-14 * p.amplitude[i]) << p.seed << " " << i;
    }
    // The amplitudes against the spectrum's closed form, not the code's own output: the ITTC
    // spectrum S = A w^-5 exp(-B w^-4) (A = 5/16 Hs^2 wp^4, B = 5/4 wp^4) integrates to
    // A/(4B) exp(-B w^-4) = Hs^2/16 exp(-B w^-4), so a bin [w0, w1] of the 100 equal bins of
    // 0.25..3.25 rad/s holds Hs^2/16 (exp(-B/w1^4) - exp(-B/w0^4)), and a = sqrt(2 E). The code
    // integrates numerically (8-point Gauss-Legendre panels, 41 per bin); measured largest relative
    // difference 6.6e-13 (the quadrature error of the low bins, where S rises steeply; rounding
    // elsewhere), bound 2e-12. A wrong normalisation, bin or factor 2 is off by 1e-3 or more.
    const double wp = 2 * kPi / 7.4, b4 = 1.25 * std::pow(wp, 4), hs = 2.5;
    double worst = 0;
    for (size_t i = 0; i < f.components.size(); ++i) {
      const double w0 = 0.25 + 0.03 * static_cast<double>(i), w1 = w0 + 0.03;
      const double e = hs * hs / 16 * (std::exp(-b4 / std::pow(w1, 4)) - std::exp(-b4 / std::pow(w0, 4)));
      const double a = std::sqrt(2 * e);
      worst = std::max(worst, std::abs(f.components[i].amplitude / a - 1));
    }
    std::printf("seed %llu: amplitudes against the closed form, largest relative difference %.2e\n",
                static_cast<unsigned long long>(p.seed), worst);
    EXPECT_LT(worst, 2e-12) << p.seed;
  }
}

TEST(WaveRealisation, FiniteDepthComponentsObeyTheDispersionRelationAndDopplerShift) {
  IrregularSea sea =
      sea_of(Spectrum::jonswap(2.0, 9.0, 2.0), 200, Discretisation::kEqualEnergy, 4, 5.0);
  sea.depth = 15.0;
  sea.current_speed = 1.2;
  sea.current_direction = deg2rad(60.0);
  sea.mean_direction = deg2rad(100.0);
  const WaveField f = realise(sea);
  EXPECT_EQ(f.depth, 15.0);
  for (const auto& c : f.components) {
    const double w0 = c.omega - c.k * 1.2 * std::cos(c.direction - deg2rad(60.0));  // intrinsic
    EXPECT_GE(w0, sea.lowest_omega() - 1e-12);
    EXPECT_LE(w0, sea.highest_omega() + 1e-12);
    EXPECT_NEAR(kGravity * c.k * std::tanh(c.k * 15.0), w0 * w0, 1e-12 * w0 * w0);
    EXPECT_GT(c.k, w0 * w0 / kGravity);  // shallower water, shorter waves
  }
}

// ---------------------------------------------------------------- configuration

TEST(WaveRealisation, FromConfigBuildsTheIrregularSea) {
  const Config c = Config::from_ini_text(
      "[wave]\ntype = irregular\nspectrum = jonswap\nhs_m = 4\ntp_s = 8\nramp_s = 20\n"
      "relative_heading_deg = 90\ncomponents = 150\ndiscretisation = equal-energy\n"
      "[initial]\nheading_deg = 30\n[run]\nseed = 42\n",
      "test");
  const WaveField f = from_config(c);
  ASSERT_EQ(f.components.size(), 150u);
  EXPECT_EQ(f.seed, 42);
  for (const auto& k : f.components) EXPECT_NEAR(k.direction, deg2rad(120.0), 1e-15);
  // The same as realising it directly (DNV gamma, default range), bit for bit.
  IrregularSea sea = sea_of(Spectrum::jonswap(4.0, 8.0), 150, Discretisation::kEqualEnergy, 42);
  sea.mean_direction = deg2rad(30.0 + 90.0);
  sea.ramp_s = 20;
  const WaveField g = realise(sea);
  for (size_t i = 0; i < f.components.size(); ++i) {
    EXPECT_EQ(f.components[i].omega, g.components[i].omega);
    EXPECT_EQ(f.components[i].amplitude, g.components[i].amplitude);
    EXPECT_EQ(f.components[i].phase, g.components[i].phase);
  }
  EXPECT_NE(f.description.find("gamma=3.158 (DNV rule)"), std::string::npos) << f.description;
  // The start-up ramp applies to the whole sea.
  const Kinematics kin(f);
  EXPECT_EQ(kin.elevation(3, 4, 0.0), 0.0);
  WaveField full = f;
  full.ramp_s = 0;
  EXPECT_NEAR(kin.elevation(3, 4, 5.0), f.ramp(5.0) * Kinematics(full).elevation(3, 4, 5.0), 1e-14);
  EXPECT_GT(std::abs(Kinematics(full).elevation(3, 4, 5.0)), 1e-3);
  // Regular and calm seas are as before.
  EXPECT_EQ(from_config(Config::from_ini_text("[wave]\ntype = regular\n", "t")).components.size(),
            1u);
  EXPECT_TRUE(from_config(Config::from_ini_text("[wave]\ntype = none\n", "t")).components.empty());
}

TEST(WaveRealisation, ConfigRejectsImpossibleSeasWithOneClearLine) {
  auto error = [](std::vector<std::string> sets) -> std::string {
    sets.insert(sets.begin(), "wave.type=irregular");
    try {
      from_config(Config::load("", sets));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  struct Case {
    std::vector<std::string> sets;
    std::string key, says;
  };
  const Case cases[] = {
      {{"wave.spectrum=bretschneider"},
       "wave.spectrum",
       "one of: ittc, jonswap, pierson-moskowitz"},
      {{"wave.components=0"}, "wave.components", "from 1 to 1000"},
      {{"wave.discretisation=equal"}, "wave.discretisation", "equal-energy, random-in-bin"},
      {{"wave.spectrum=jonswap", "wave.gamma=9"}, "wave.gamma", "empty for the DNV rule"},
      {{"wave.spreading_s=-1"}, "wave.spreading_s", "long-crested"},
      {{"wave.omega_max_radps=0"}, "wave.omega_max_radps", "a number > 0"},
      {{"wave.hs_m=0"}, "wave.hs_m", "a number > 0"},
      {{"wave.gamma=3"}, "wave.gamma", "only wave.spectrum = jonswap"},
      {{"wave.wind_speed_mps=12"}, "wave.wind_speed_mps", "only wave.spectrum = pierson-moskowitz"},
      {{"wave.spectrum=pierson-moskowitz", "wave.tp_s=8"}, "wave.tp_s", "one-parameter"},
      {{"wave.spectrum=pierson-moskowitz", "wave.hs_m=3", "wave.wind_speed_mps=12"},
       "wave.hs_m",
       "not both"},
      {{"wave.omega_min_radps=2", "wave.omega_max_radps=1"}, "wave.omega_max_radps", "empty"},
      {{"wave.hs_m=10", "wave.tp_s=3"}, "wave.hs_m", "breaking limit"},
  };
  for (const Case& k : cases) {
    const std::string e = error(k.sets);
    EXPECT_NE(e.find(k.key), std::string::npos) << k.sets.back() << ": " << e;
    EXPECT_NE(e.find(k.says), std::string::npos) << k.sets.back() << ": " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  // And the good ones load: Pierson-Moskowitz from the wind, long- and short-crested.
  EXPECT_EQ(error({"wave.spectrum=pierson-moskowitz", "wave.wind_speed_mps=12"}), "");
  EXPECT_EQ(error({"wave.spreading_s=0"}), "");
  EXPECT_EQ(error({"wave.spreading_s=", "wave.gamma="}), "");
  EXPECT_EQ(error({"wave.spectrum=jonswap", "wave.gamma=7", "wave.spreading_s=15"}), "");
}

// ---------------------------------------------------------------- kinematics of many components

TEST(WaveRealisation, KinematicsOfAShortCrestedSeaMeetTheSurfaceConditions) {
  IrregularSea sea = sea_of(Spectrum::ittc(3.0, 9.0), 300, Discretisation::kRandomInBin, 8, 3.0);
  const WaveField f = realise(sea);
  const Kinematics kin(f);
  for (double t : {0.0, 17.3, 250.0}) {
    for (double x : {-20.0, 0.0, 41.0}) {
      const double y = 0.3 * x - 5;
      const double zeta = kin.elevation(x, y, t);
      double sum = 0;
      for (const auto& c : f.components) {
        sum +=
            c.amplitude * std::cos(c.k * (x * std::cos(c.direction) + y * std::sin(c.direction)) -
                                   c.omega * t + c.phase);
      }
      EXPECT_NEAR(zeta, sum, 1e-12);
      EXPECT_NEAR(kin.pressure(x, y, -zeta, t), 0.0, 1e-7);  // p = 0 on the surface [Pa]
      // Kinematic surface condition (linear): d zeta / dt = vertical velocity (up) at the surface.
      const double h = 1e-4;
      const double dzdt = (kin.elevation(x, y, t + h) - kin.elevation(x, y, t - h)) / (2 * h);
      double v[3];
      kin.velocity(x, y, -zeta, t, v);
      EXPECT_NEAR(-v[2], dzdt, 1e-6) << t << " " << x;
    }
  }
}
