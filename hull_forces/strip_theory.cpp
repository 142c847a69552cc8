#include "shipsim/strip_theory.hpp"

#include <algorithm>
#include <cmath>

#include "shipsim/config.hpp"
#include "shipsim/wave_field.hpp"

namespace shipsim::hull {

LewisSection lewis_section(double B, double T, double A, double rho) {
  LewisSection s;
  if (B <= 0 || T <= 0 || A <= 0) return s;
  const double H0 = B / (2 * T);
  const double sigma = A / (B * T);
  const double q = (H0 - 1) / (H0 + 1);
  s.c1 = (3 + 4 * sigma / kPi) + (1 - 4 * sigma / kPi) * q * q;
  // 9 - 2 C1 < 0 has no real mapping: clamp to the band's edge.
  const double c1 = std::min(s.c1, 4.5);
  s.a3 = (-c1 + 3 + std::sqrt(9 - 2 * c1)) / c1;
  s.a1 = (1 + s.a3) * q;
  s.m = 0.5 * B / (1 + s.a1 + s.a3);
  const double a1 = s.a1, a3 = s.a3;
  s.a33_inf = 0.5 * rho * kPi * 0.25 * B * B * ((1 + a1) * (1 + a1) + 3 * a3 * a3) /
              ((1 + a1 + a3) * (1 + a1 + a3));
  s.a22_zero = 0.5 * rho * kPi * T * T * ((1 - a1) * (1 - a1) + 3 * a3 * a3) /
               ((1 - a1 + a3) * (1 - a1 + a3));
  return s;
}

SectionAtDraft section_at_draft(const Section& s, double draft) {
  SectionAtDraft out;
  const auto& p = s.points;
  if (p.front().z >= draft) return out;
  out.draft = draft - p.front().z;
  double half_area = 0;
  double y_wl = p.back().y;
  for (size_t i = 1; i < p.size(); ++i) {
    const auto& a = p[i - 1];
    const auto& b = p[i];
    if (a.z >= draft) break;
    if (b.z > draft) {
      const double t = (draft - a.z) / (b.z - a.z);
      y_wl = a.y + t * (b.y - a.y);
      half_area += 0.5 * (a.y + y_wl) * (draft - a.z);
      break;
    }
    half_area += 0.5 * (a.y + b.y) * (b.z - a.z);
    y_wl = b.y;
  }
  out.beam = 2 * y_wl;
  out.area = 2 * half_area;
  return out;
}

Matrix6 strip_added_mass(const HullGeometry& g, double draft, double lcg, double kg, double mass) {
  Matrix6 A = Matrix6::Zero();
  const auto& secs = g.sections;
  for (size_t j = 0; j < secs.size(); ++j) {
    // Trapezoidal weights along the length.
    double w = 0;
    if (j > 0) w += 0.5 * (secs[j].x - secs[j - 1].x);
    if (j + 1 < secs.size()) w += 0.5 * (secs[j + 1].x - secs[j].x);
    const SectionAtDraft sd = section_at_draft(secs[j], draft);
    const LewisSection ls = lewis_section(sd.beam, sd.draft, sd.area, wave::kWaterDensity);
    const double x = secs[j].x - lcg;
    // Body z (down from G) of mid-draft: where the sectional sway added-mass force acts.
    const double za = kg - (draft + secs[j].points.front().z) / 2;
    const double a22 = w * ls.a22_zero, a33 = w * ls.a33_inf;
    add_section_added_mass(A, a22, a33, x, za);
  }
  A(0, 0) = 0.05 * mass;
  // Symmetric by construction.
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < i; ++k) A(i, k) = A(k, i);
  return A;
}

}  // namespace shipsim::hull
