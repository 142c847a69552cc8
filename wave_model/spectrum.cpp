#include "shipsim/spectrum.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "quadrature.hpp"
#include "shipsim/wave_field.hpp"

namespace shipsim::wave {
namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("wave spectrum: ") + what);
}

constexpr double kPmAlphaG2 = 8.1e-3 * kGravity * kGravity;  // Phillips' constant times g^2

}  // namespace

double dnv_jonswap_gamma(double hs, double tp) {
  require(hs > 0 && tp > 0, "Hs and Tp must be positive");
  const double k = tp / std::sqrt(hs);
  if (k <= 3.6) return 5.0;
  if (k <= 5.0) return std::exp(5.75 - 1.15 * k);
  return 1.0;
}

Spectrum::Spectrum(SpectrumShape shape, double a, double b, double hs, double gamma)
    : shape_(shape), a_(a), b_(b), hs_(hs), omega_p_(std::pow(0.8 * b, 0.25)), gamma_(gamma) {}

Spectrum Spectrum::ittc(double hs, double tp) {
  require(hs > 0 && tp > 0, "Hs and Tp must be positive");
  const double wp = 2.0 * kPi / tp;
  const double wp4 = (wp * wp) * (wp * wp);
  Spectrum s(SpectrumShape::kIttc, 5.0 / 16.0 * hs * hs * wp4, 1.25 * wp4, hs, 1.0);
  s.omega_p_ = wp;  // exact, not through (4B/5)^(1/4)
  return s;
}

Spectrum Spectrum::jonswap(double hs, double tp, double gamma) {
  require(gamma >= 1 && gamma < std::exp(1.0 / 0.287), "JONSWAP gamma must be >= 1 and < 32");
  Spectrum s = ittc(hs, tp);
  s.shape_ = SpectrumShape::kJonswap;
  s.gamma_ = gamma;
  s.a_ *= 1.0 - 0.287 * std::log(gamma);
  return s;
}

Spectrum Spectrum::jonswap(double hs, double tp) {
  Spectrum s = jonswap(hs, tp, dnv_jonswap_gamma(hs, tp));
  s.dnv_rule_ = true;
  return s;
}

Spectrum Spectrum::pierson_moskowitz(double hs) {
  require(hs > 0, "Hs must be positive");
  return Spectrum(SpectrumShape::kPiersonMoskowitz, kPmAlphaG2, 4.0 * kPmAlphaG2 / (hs * hs), hs,
                  1.0);
}

Spectrum Spectrum::pierson_moskowitz_wind(double v) {
  require(v > 0, "the wind speed must be positive");
  const double gv = kGravity / v;
  const double b = 0.74 * (gv * gv) * (gv * gv);
  Spectrum s(SpectrumShape::kPiersonMoskowitz, kPmAlphaG2, b, 2.0 * std::sqrt(kPmAlphaG2 / b), 1.0);
  s.wind_ = v;
  return s;
}

double Spectrum::tp() const { return 2.0 * kPi / omega_p_; }

double Spectrum::density(double w) const {
  if (!(w > 0)) return 0.0;
  const double w4 = (w * w) * (w * w);
  double s = a_ / (w4 * w) * std::exp(-b_ / w4);
  if (shape_ == SpectrumShape::kJonswap && gamma_ != 1.0) {
    const double sigma = w <= omega_p_ ? 0.07 : 0.09;
    const double x = (w - omega_p_) / (sigma * omega_p_);
    s *= std::exp(std::exp(-0.5 * x * x) * std::log(gamma_));
  }
  return s;
}

double Spectrum::moment(int n, double lo, double hi) const {
  require(lo > 0 && hi >= lo && std::isfinite(hi), "moment range must be 0 < lo <= hi < inf");
  if (hi == lo) return 0.0;
  // omega = e^x: int omega^n S d omega = int e^{(n+1) x} S(e^x) dx; panels of 0.004 in x resolve
  // the JONSWAP peak (relative width 0.07) many times over.
  const double x0 = std::log(lo), x1 = std::log(hi);
  const int panels = std::max(1, static_cast<int>(std::ceil((x1 - x0) / 0.004)));
  const double h = (x1 - x0) / panels;
  auto f = [&](double x) {
    const double w = std::exp(x);
    return std::pow(w, n + 1) * density(w);
  };
  double m = 0;
  for (int i = 0; i < panels; ++i) {
    m += detail::gauss_legendre8(f, x0 + h * i, i + 1 == panels ? x1 : x0 + h * (i + 1));
  }
  return m;
}

double Spectrum::moment(int n) const {
  require(n >= 0 && n <= 3, "moments over (0, inf) exist for n = 0..3 only");
  // Below wp/20 the spectrum is exp(-1.25 * 20^4) ~ 0. Above W = 100 wp the JONSWAP factor is 1
  // and S = a w^-5 (1 - b w^-4 + ...), whose moments integrate in closed form.
  const double lo = omega_p_ / 20.0, hi = 100.0 * omega_p_;
  const double tail = a_ * (std::pow(hi, n - 4) / (4 - n) - b_ * std::pow(hi, n - 8) / (8 - n));
  return moment(n, lo, hi) + tail;
}

std::string Spectrum::name() const {
  switch (shape_) {
    case SpectrumShape::kIttc: return "ittc";
    case SpectrumShape::kJonswap: return "jonswap";
    case SpectrumShape::kPiersonMoskowitz: return "pierson-moskowitz";
  }
  return "?";
}

std::string Spectrum::describe() const {
  std::ostringstream d;
  d.precision(4);
  d << name() << " Hs=" << hs_ << " m Tp=" << tp() << " s";
  if (shape_ == SpectrumShape::kJonswap) {
    d << " gamma=" << gamma_ << (dnv_rule_ ? " (DNV rule)" : "");
  }
  if (wind_ > 0) d << " (wind " << wind_ << " m/s at 19.5 m)";
  return d.str();
}

double cos2s_normalisation(double s) {
  if (!(s >= 0)) throw std::invalid_argument("cos-2s spreading: s must be >= 0");
  // Through lgamma: Gamma(2s+1) overflows beyond s ~ 85.
  return std::exp((2.0 * s - 1.0) * std::log(2.0) + 2.0 * std::lgamma(s + 1.0) -
                  std::lgamma(2.0 * s + 1.0)) /
         kPi;
}

double cos2s_density(double dtheta, double s) {
  if (std::abs(dtheta) > kPi) return 0.0;
  return cos2s_normalisation(s) * std::pow(std::cos(0.5 * dtheta), 2.0 * s);
}

}  // namespace shipsim::wave
