// Wave spectra and directional spreading (docs/references/ship_physics.md §3.8).
// S(omega) is one-sided, over the intrinsic circular frequency (relative to the water) [m^2 s/rad];
// m0 = int S d omega = Hs^2 / 16. Every shape here is A omega^-5 exp(-B omega^-4), JONSWAP times
// its peak enhancement.
#pragma once

#include <string>

namespace shipsim::wave {

enum class SpectrumShape { kIttc, kJonswap, kPiersonMoskowitz };

// DNV-RP-C205 peak enhancement from k = Tp / sqrt(Hs) (Tp in s, Hs in m): 5 for k <= 3.6,
// exp(5.75 - 1.15 k) for 3.6 < k <= 5, 1 above (docs/references/ship_physics.md §3.8).
double dnv_jonswap_gamma(double hs, double tp);

class Spectrum {
 public:
  // ITTC / Bretschneider two-parameter: A = (5/16) Hs^2 wp^4, B = (5/4) wp^4, wp = 2 pi / Tp.
  static Spectrum ittc(double hs, double tp);
  // JONSWAP with the DNV normalisation (1 - 0.287 ln gamma), sigma = 0.07 below the peak and 0.09
  // above. The normalisation is approximate: m0 is within 2 % of Hs^2/16 for 1 <= gamma <= 7.
  static Spectrum jonswap(double hs, double tp, double gamma);
  // JONSWAP with gamma from dnv_jonswap_gamma(hs, tp).
  static Spectrum jonswap(double hs, double tp);
  // Pierson–Moskowitz, fully developed sea: A = 8.1e-3 g^2 and B = 4 A / Hs^2 (so m0 = Hs^2/16
  // exactly); its peak follows from Hs: wp = (4 B / 5)^(1/4), i.e. about 0.40 sqrt(g / Hs).
  static Spectrum pierson_moskowitz(double hs);
  // Pierson–Moskowitz from the wind speed 19.5 m above the sea (the original definition; MSS uses
  // 20 m): B = 0.74 (g / V)^4, so Hs = 2 sqrt(A / B) = 0.209 V^2 / g and wp = 0.877 g / V.
  static Spectrum pierson_moskowitz_wind(double wind_speed_19_5m);

  double density(double omega) const;  // S(omega) [m^2 s/rad]; 0 for omega <= 0
  double operator()(double omega) const { return density(omega); }

  SpectrumShape shape() const { return shape_; }
  double hs() const { return hs_; }  // nominal significant wave height [m]
  double peak_omega() const { return omega_p_; }
  double tp() const;
  double gamma() const { return gamma_; }      // 1 unless JONSWAP
  double wind_speed() const { return wind_; }  // 0 unless Pierson–Moskowitz from the wind
  bool gamma_from_dnv_rule() const { return dnv_rule_; }

  // m_n = int_lo^hi omega^n S d omega (Gauss–Legendre on panels equal in log omega).
  double moment(int n, double lo, double hi) const;
  // m_n over (0, inf), n = 0..3 (the omega^-5 tail makes higher moments diverge), the tail beyond
  // 100 wp taken analytically.
  double moment(int n) const;

  std::string name() const;  // "ittc", "jonswap", "pierson-moskowitz"
  // The parameters, e.g. "jonswap Hs=4 m Tp=8 s gamma=3.158 (DNV rule)".
  std::string describe() const;

 private:
  Spectrum(SpectrumShape shape, double a, double b, double hs, double gamma);
  SpectrumShape shape_;
  double a_, b_;  // S = a omega^-5 exp(-b omega^-4) [* gamma^r]
  double hs_, omega_p_, gamma_;
  double wind_ = 0;
  bool dnv_rule_ = false;
};

// cos-2s spreading (Longuet-Higgins 1963; docs/references/ship_physics.md §3.8): D(dtheta) = G(s) cos^{2s}(dtheta/2)
// on |dtheta| <= pi, with G(s) = 2^{2s-1} Gamma^2(s+1) / (pi Gamma(2s+1)) so that int D = 1.
double cos2s_normalisation(double s);
double cos2s_density(double dtheta, double s);

}  // namespace shipsim::wave
