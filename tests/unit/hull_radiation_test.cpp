// Two-dimensional radiation (Frank close-fit, docs/references/ship_physics.md §3.2) against independent numbers:
// the wave kernel and the Green function against the exponential integral and the principal-value
// integral evaluated by adaptive quadrature (mpmath, 30 digits); the semicircle and a Lewis form
// against the Lewis closed forms in the frequency limits; the damping from the pressure against
// the energy flux of the far-field waves (b = rho g^2 A^2 / omega^3); the low-frequency heave
// damping against its limit rho omega B^2; strip integration on the box barge; the model's keys.
#include <gtest/gtest.h>

#include <cmath>
#include <chrono>
#include <cstdio>

#include "shipsim/config.hpp"
#include "shipsim/hull_model.hpp"
#include "shipsim/radiation_2d.hpp"
#include "shipsim/strip_theory.hpp"

using namespace shipsim;
using namespace shipsim::hull;

namespace {
constexpr double kRho = 1025.0, kG = 9.80665;

std::vector<Offset> semicircle(double R, int n = 64) {
  std::vector<Offset> h;
  for (int i = 0; i <= n; ++i) {
    const double th = 0.5 * kPi * i / n;  // from the keel
    h.push_back({R * std::sin(th), -R * std::cos(th)});
  }
  return h;
}

// The Lewis contour of docs/references/ship_physics.md §3.2 (theta from the keel to the waterline).
std::vector<Offset> lewis_contour(const LewisSection& s, int n = 64) {
  std::vector<Offset> h;
  for (int i = 0; i <= n; ++i) {
    const double th = 0.5 * kPi * i / n;
    h.push_back({s.m * ((1 + s.a1) * std::sin(th) - s.a3 * std::sin(3 * th)),
                 -s.m * ((1 - s.a1) * std::cos(th) + s.a3 * std::cos(3 * th))});
  }
  return h;
}

double omega_for(double nu) { return std::sqrt(nu * kG); }
}  // namespace

// H(u) = exp(u) [E1(u) + i pi sgn(Im u)] from mpmath (30 digits): series, continued-fraction and
// asymptotic regions, both sides of and on the negative real axis.
TEST(Radiation2D, WaveKernelMatchesTheExponentialIntegral) {
  const double ref[][4] = {
      {-0.3, 0.2, -0.025652796915073429, 0.61514388635130923},
      {-0.3, -0.2, -0.025652796915073429, -0.61514388635130923},
      {-2.0, 0.0, -0.67048270979007329, 0},
      {-0.01, 0.001, 3.9729233282817145, 0.10364492388713031},
      {0.0, -3.0, -0.36412005943104725, 3.4021108651210565},
      {-4.0, 7.0, -0.087715571906861606, -0.075985278717599719},
      {-12.0, -1.0, -0.091104005016251099, 0.0085020917882838408},
      {-1.0, -15.0, -0.75159164750278751, 0.9443730537506102},
      {-30.0, 5.0, -0.033523879233337113, -0.005794969006614639},
      {-0.5, 45.0, -1.6211270278030649, 0.9787778971641945},
      {-8.0, 0.0, -0.14773099837340101, 0}};
  for (const auto& r : ref) {
    const std::complex<double> h = wave_kernel({r[0], r[1]});
    const double tol = 1e-10 * std::hypot(r[2], r[3]);
    EXPECT_NEAR(h.real(), r[2], tol) << r[0] << " " << r[1];
    EXPECT_NEAR(h.imag(), r[3], tol) << r[0] << " " << r[1];
  }
}

// G = ln(r/r') - 2 PV int exp(k Y) cos(k X)/(k - nu) dk - 2 pi i exp(nu Y) cos(nu X), the PV
// integral by mpmath quadrature (singularity subtracted), nu = 0.7; rows p_y, p_z, q_y, q_z, G.
TEST(Radiation2D, GreenFunctionMatchesThePrincipalValueIntegral) {
  const double ref[][6] = {{1.0, -0.5, 0.3, -1.2, 1.02297308675975, -1.68656035658894},
                           {-2.0, -0.1, 0.5, -0.3, 4.42400621897006, 0.846442267022234},
                           {0.4, -2.0, 0.4, -0.7, 0.646466748915792, -0.949212169609729},
                           {5.0, -0.2, -1.0, -0.4, -3.65403011331537, 2.0239667539313}};
  for (const auto& r : ref) {
    const std::complex<double> g = free_surface_green(0.7, {r[0], r[1]}, {r[2], r[3]});
    EXPECT_NEAR(g.real(), r[4], 1e-9);
    EXPECT_NEAR(g.imag(), r[5], 1e-9);
  }
}

// Far from the source G tends to -2 pi i exp(nu (z + zq)) exp(i nu |y - yq|): waves travelling
// away on both sides (time factor exp(-i omega t)).
TEST(Radiation2D, GreenFunctionRadiatesOutgoingWaves) {
  const double nu = 0.5, zq = -0.6, z = -0.3;
  for (double y : {-150.0, -120.5, 120.5, 150.0}) {
    const std::complex<double> g = free_surface_green(nu, {y, z}, {0.0, zq});
    const std::complex<double> far = std::complex<double>(0, -2 * kPi) *
                                     std::exp(nu * (z + zq)) *
                                     std::exp(std::complex<double>(0, nu * std::abs(y)));
    EXPECT_LT(std::abs(g - far), 2e-3 * std::abs(far)) << y;
  }
}

// Both limits of the semicircle are the double body: a33(inf) = a22(0) = rho pi R^2 / 2.
TEST(Radiation2D, SemicircleLimitsAreTheDoubleBodyAddedMass) {
  const double R = 1.3, ref = kRho * kPi * R * R / 2;
  const auto hi = section_radiation(semicircle(R, 128), 1.0, FreeSurface::kInfiniteFrequency,
                                    true, 128);
  const auto lo = section_radiation(semicircle(R, 128), 1.0, FreeSurface::kZeroFrequency, true,
                                    128);
  std::printf("semicircle, 128 panels: a33(inf) %.5f, a22(0) %.5f of rho pi R^2/2\n",
              hi.a33 / ref, lo.a22 / ref);
  EXPECT_NEAR(hi.a33 / ref, 1.0, 4e-3);
  EXPECT_NEAR(lo.a22 / ref, 1.0, 4e-3);
  EXPECT_EQ(hi.b33, 0.0);
  EXPECT_TRUE(std::isnan(lo.a33));
}

// docs/references/ship_physics.md §3.2 test row (B 32.26 m, T 9.5 m, sigma 0.8279): the Lewis closed forms
// a33(inf) = 436 865 kg/m and a22(0) = 156 180 kg/m, on the Lewis contour itself.
TEST(Radiation2D, LewisFormLimitsMatchTheClosedForms) {
  const double B = 32.26, T = 9.5;
  const LewisSection ls = lewis_section(B, T, 0.8279 * B * T, kRho);
  ASSERT_NEAR(ls.a33_inf, 436865, 300);
  ASSERT_NEAR(ls.a22_zero, 156180, 300);
  const auto half = lewis_contour(ls, 96);
  const auto hi = section_radiation(half, 1.0, FreeSurface::kInfiniteFrequency, false, 96);
  const auto lo = section_radiation(half, 1.0, FreeSurface::kZeroFrequency, true, 96);
  std::printf("Lewis row: a33(inf) %.0f (closed form %.0f), a22(0) %.0f (%.0f)\n", hi.a33,
              ls.a33_inf, lo.a22, ls.a22_zero);
  EXPECT_NEAR(hi.a33 / ls.a33_inf, 1.0, 5e-3);
  EXPECT_NEAR(lo.a22 / ls.a22_zero, 1.0, 5e-3);
}

// The 2-D energy relation b = rho g^2 A^2 / omega^3 with A from the far-field waves of the
// source strengths, against b from the pressure: semicircle, Lewis form and a box section.
TEST(Radiation2D, DampingEqualsTheRadiatedWaveEnergy) {
  const LewisSection ls = lewis_section(32.26, 9.5, 0.8279 * 32.26 * 9.5, kRho);
  const std::vector<std::vector<Offset>> shapes = {
      semicircle(1.0, 48), lewis_contour(ls, 48), {{0, -2}, {4, -2}, {4, 0}}};
  const double half_beam[] = {1.0, 32.26 / 2, 4.0};
  for (size_t k = 0; k < shapes.size(); ++k) {
    for (double nub : {0.05, 0.3, 0.8, 1.5, 2.5}) {
      const double w = omega_for(nub / half_beam[k]);
      const auto s = section_radiation(shapes[k], w, FreeSurface::kWaves, true, 48);
      const double e33 = kRho * kG * kG * s.amp33 * s.amp33 / (w * w * w);
      const double e22 = kRho * kG * kG * s.amp22 * s.amp22 / (w * w * w);
      EXPECT_GT(s.b33, 0);
      EXPECT_GT(s.b22, 0);
      EXPECT_NEAR(s.b33 / e33, 1.0, 0.01) << "shape " << k << " nu B/2 " << nub;
      EXPECT_NEAR(s.b22 / e22, 1.0, 0.01) << "shape " << k << " nu B/2 " << nub;
    }
  }
}

// Sway and roll share one antisymmetric system: the cross coefficients are reciprocal
// (a24 = a42, b24 = b42, which the discretisation does not impose), each damping equals the energy
// (and cross-energy) flux of the far-field waves, and a semicircle rolling about its centre
// displaces no water.
TEST(Radiation2D, SwayAndRollAreReciprocalAndRadiateTheirEnergy) {
  const LewisSection ls = lewis_section(32.26, 9.5, 0.8279 * 32.26 * 9.5, kRho);
  const std::vector<std::vector<Offset>> shapes = {lewis_contour(ls, 96),
                                                   {{0, -2}, {4, -2}, {4, 0}}};
  const double half_beam[] = {32.26 / 2, 4.0};
  // The box's corners need more panels than smooth shapes (2 % at 48 panels, < 1 % at 96).
  for (size_t k = 0; k < shapes.size(); ++k) {
    for (double nub : {0.3, 0.8, 1.5, 3.0}) {
      const double w = omega_for(nub / half_beam[k]);
      const auto s = section_radiation(shapes[k], w, FreeSurface::kWaves, true, 96);
      const double sa = std::sqrt(std::abs(s.a22 * s.a44)), sb = std::sqrt(s.b22 * s.b44);
      EXPECT_NEAR(s.a24, s.a42, 0.01 * sa) << k << " " << nub;
      EXPECT_NEAR(s.b24, s.b42, 0.01 * sb) << k << " " << nub;
      auto flux = [&](const std::array<std::complex<double>, 2>& p,
                      const std::array<std::complex<double>, 2>& q) {
        return 0.5 * kRho * w * (p[0] * std::conj(q[0]) + p[1] * std::conj(q[1])).real();
      };
      EXPECT_NEAR(s.b44 / flux(s.wave44, s.wave44), 1.0, 0.01) << k << " " << nub;
      EXPECT_NEAR(s.b22 / flux(s.wave22, s.wave22), 1.0, 0.01) << k << " " << nub;
      EXPECT_NEAR(s.b24, flux(s.wave22, s.wave44), 0.01 * sb) << k << " " << nub;
      EXPECT_NEAR(s.b33 / flux(s.wave33, s.wave33), 1.0, 0.01) << k << " " << nub;
    }
  }
  const auto c = section_radiation(semicircle(2.0, 32), omega_for(0.4), FreeSurface::kWaves, true);
  EXPECT_NEAR(c.a44, 0.0, 1e-9 * kRho * 16);
  EXPECT_NEAR(c.b44, 0.0, 1e-9 * kRho * 16);
  EXPECT_NEAR(c.a24, 0.0, 1e-9 * kRho * 8);
  EXPECT_GT(c.b22, 0.0);
}

// As omega -> 0 a heaving section is a source of strength B w: A -> nu B, b33 -> rho omega B^2
// whatever its shape (with a log correction at small nu B).
TEST(Radiation2D, LowFrequencyHeaveDampingTendsToRhoOmegaBSquared) {
  // Constant-strength panels converge as 1/N: 128 panels are within 0.15 % of the limit.
  const std::vector<std::vector<Offset>> shapes = {semicircle(1.0, 128),
                                                   {{0, -2}, {4, -2}, {4, 0}}};
  const double beam[] = {2.0, 8.0};
  for (size_t k = 0; k < shapes.size(); ++k) {
    double prev = 0;
    for (double nub : {1e-2, 1e-3, 1e-5}) {
      const double w = omega_for(nub / beam[k]);
      const auto s = section_radiation(shapes[k], w, FreeSurface::kWaves, false, 128);
      const double ratio = s.b33 / (kRho * w * beam[k] * beam[k]);
      EXPECT_GT(ratio, prev) << k;  // approaches 1 from below
      prev = ratio;
    }
    EXPECT_NEAR(prev, 1.0, 2e-3) << k;
  }
}

// The plain source method fails at the semicircle's first symmetric irregular frequency (near
// nu R = 1.82, above the enclosing-rectangle bound 1.71); with the interior-waterplane panels the
// curve is smooth there and agrees with the plain method well below it.
TEST(Radiation2D, IrregularFrequencyIsRemoved) {
  const double R = 1.0, ref = kRho * kPi * R * R / 2;
  const auto half = semicircle(R, 48);
  const auto low = section_radiation(half, omega_for(1.7 / R));
  EXPECT_NEAR(low.nu_irregular33 * R, kPi / 2 / std::tanh(kPi / 2), 1e-12);
  double worst_plain = 0, worst_smooth = 0;
  std::vector<double> b;
  for (double kr = 1.60; kr < 2.10; kr += 0.02) {
    const double w = omega_for(kr / R);
    const auto lid = section_radiation(half, w, FreeSurface::kWaves, false, 48, true);
    const auto plain = section_radiation(half, w, FreeSurface::kWaves, false, 48, false);
    worst_plain = std::max(worst_plain, std::abs(plain.b33 / lid.b33 - 1));
    b.push_back(lid.b33 / (ref * w));
    EXPECT_NEAR(lid.b33 / (kRho * kG * kG * lid.amp33 * lid.amp33 / (w * w * w)), 1.0, 0.01);
  }
  for (size_t i = 1; i + 1 < b.size(); ++i) {
    worst_smooth = std::max(worst_smooth, std::abs(b[i - 1] - 2 * b[i] + b[i + 1]) / b[i]);
  }
  std::printf("semicircle heave, nu R 1.6-2.1: plain method off by up to %.0f %%, second "
              "difference of the corrected curve %.4f\n", 100 * worst_plain, worst_smooth);
  EXPECT_GT(worst_plain, 0.3);
  EXPECT_LT(worst_smooth, 0.01);
  const auto fine = semicircle(R, 96);
  for (double kr : {0.1, 0.5, 1.0}) {
    const double w = omega_for(kr / R);
    const auto lid = section_radiation(fine, w, FreeSurface::kWaves, true, 96, true);
    const auto plain = section_radiation(fine, w, FreeSurface::kWaves, true, 96, false);
    EXPECT_NEAR(lid.a33 / plain.a33, 1.0, 0.01) << kr;
    EXPECT_NEAR(lid.b33 / plain.b33, 1.0, 0.01) << kr;
    EXPECT_NEAR(lid.a22 / plain.a22, 1.0, 0.02) << kr;
    EXPECT_NEAR(lid.b22 / plain.b22, 1.0, 0.01) << kr;
  }
}

// At high frequency the heave added mass approaches the infinite-frequency (Lewis) value and the
// damping vanishes; the semicircle's curve has its minimum near nu R = 0.8.
TEST(Radiation2D, SemicircleHeaveCurveHasTheLimitsAtBothEnds) {
  const double R = 1.0, ref = kRho * kPi * R * R / 2;
  const auto half = semicircle(R, 48);
  const double a_inf = section_radiation(half, 1, FreeSurface::kInfiniteFrequency, false, 48).a33;
  double prev_gap = 1e9, prev_b = 1e9;
  for (double kr : {5.0, 10.0, 20.0}) {
    const double w = omega_for(kr / R);
    const auto s = section_radiation(half, w, FreeSurface::kWaves, false, 48);
    const double gap = std::abs(s.a33 - a_inf) / a_inf;
    EXPECT_LT(gap, prev_gap) << kr;
    EXPECT_LT(s.b33 / (ref * w), prev_b) << kr;
    prev_gap = gap;
    prev_b = s.b33 / (ref * w);
  }
  EXPECT_LT(prev_gap, 0.03);  // a(omega) - a(inf) decays slowly (about 2 % at nu R = 20)
  EXPECT_LT(prev_b, 1e-3);
  double amin = 1e9, kmin = 0;
  for (double kr = 0.4; kr < 1.4; kr += 0.05) {
    const double a = section_radiation(half, omega_for(kr / R), FreeSurface::kWaves, false, 48).a33;
    if (a < amin) amin = a, kmin = kr;
  }
  std::printf("semicircle heave: a33 minimum %.3f of rho pi R^2/2 at nu R = %.2f\n", amin / ref,
              kmin);
  EXPECT_GT(kmin, 0.6);
  EXPECT_LT(kmin, 1.0);
}

// A prismatic box barge: the strip integrals are the section's b33 times L, L^3/12 (trapezoid
// error (L h^2)/6) and zero coupling about midships.
TEST(StripRadiation, BoxBargeIntegratesTheSection) {
  const HullGeometry g = load_hull("box:L=40,B=8,D=4", ".", 41, 16);
  const double w = 1.2;
  const StripWaveDamping sd = strip_wave_damping(g, 2.0, 20.0, w, w, 16);
  const auto sec = section_radiation(immersed_half_contour(g.sections[20], 2.0), w,
                                     FreeSurface::kWaves, false, 16);
  EXPECT_EQ(sd.sections, 41);
  EXPECT_NEAR(sd.b33, 40 * sec.b33, 1e-9 * sd.b33);
  EXPECT_NEAR(sd.b55, sec.b33 * (40.0 * 40 * 40 / 12 + 40.0 / 6), 1e-9 * sd.b55);
  EXPECT_NEAR(sd.b35, 0.0, 1e-9 * sd.b33 * 40);
}

// The default scenario sets no ratio key: heave and pitch damping come from strip theory at the
// natural frequencies of M_RB + A and the restoring; a ratio key (or = ratios) restores them.
TEST(StripRadiation, DefaultShipUsesStripDampingUnlessARatioIsSet) {
  const std::string kDefault = std::string(SHIPSIM_SOURCE_DIR) + "/scenarios/default.ini";
  const auto t0 = std::chrono::steady_clock::now();
  HullModel m(Config::load(kDefault, {}));
  const auto t1 = std::chrono::steady_clock::now();
  HullModel r(Config::load(kDefault, {"ship.heave_pitch_damping=ratios"}));
  const auto t2 = std::chrono::steady_clock::now();
  EXPECT_EQ(m.heave_pitch_damping_source(), "strip");
  EXPECT_EQ(r.heave_pitch_damping_source(), "ratios");
  const auto& p = m.properties();
  const Particulars part = m.hydrostatics().particulars();
  const double c33 = kRho * kG * part.waterplane_area_m2;
  const double c55 = p.mass * kG * part.gml_m;
  const double M33 = p.mass + p.added_mass(2, 2), M55 = p.inertia(1, 1) + p.added_mass(4, 4);
  EXPECT_NEAR(m.strip_damping().omega_heave, std::sqrt(c33 / M33), 1e-9);
  EXPECT_NEAR(m.strip_damping().omega_pitch, std::sqrt(c55 / M55), 1e-9);
  EXPECT_EQ(m.heave_damping(), m.strip_damping().b33);
  EXPECT_EQ(m.pitch_damping(), m.strip_damping().b55);
  const double z33 = m.heave_damping() / (2 * std::sqrt(M33 * c33));
  const double z55 = m.pitch_damping() / (2 * std::sqrt(M55 * c55));
  std::printf("A-2: omega heave %.3f pitch %.3f rad/s; strip wave damping zeta33 %.3f zeta55 "
              "%.3f (B35 %.3g); HullModel %.3f s with strip, %.3f s with ratios\n",
              m.strip_damping().omega_heave, m.strip_damping().omega_pitch, z33, z55,
              m.strip_damping().b35, std::chrono::duration<double>(t1 - t0).count(),
              std::chrono::duration<double>(t2 - t1).count());
  // For the record: the antisymmetric strip wave damping at the natural roll frequency, and
  // Ikeda's wave component (the one the force model uses).
  HullModel ik(Config::load(kDefault, {"ship.roll_damping=ikeda"}));
  const double M44 = p.inertia(0, 0) + p.added_mass(3, 3), c44 = p.mass * kG * p.gm;
  const double w4 = std::sqrt(c44 / M44);
  const HullGeometry& g = m.hydrostatics().geometry();
  const auto sr = strip_sway_roll_damping(g, part.draft_m, m.hydrostatics().cg().x(),
                                          m.hydrostatics().cg().z(), w4);
  const double bw = part.waterplane_area_m2 > 0 ? g.beam : 0;
  const double ikeda_wave = ik.ikeda().wave * kRho * part.displacement_m3 * bw * bw /
                            std::sqrt(bw / (2 * 9.81));
  std::printf("A-2 at omega_roll %.3f: strip B22 %.4g B66 %.4g B44(G) %.4g (%.4f of critical); "
              "Ikeda's wave component %.4g\n", w4, sr.b22, sr.b66, sr.b44,
              sr.b44 / (2 * std::sqrt(M44 * c44)), ikeda_wave);
  EXPECT_GT(sr.b44, 0.0);
  EXPECT_GT(sr.b22, 0.0);
  // Regression pin: no published heave or pitch damping exists for the A-2; the strip sums are
  // checked against independent 2-D numbers above, and these pin the ship's totals, measured
  // zeta33 0.19109, zeta55 0.19843 (over the hull discretisation, 61 or 81 stations, 24 or 32
  // points per side: 0.19106-0.19109 and 0.19835-0.19843). The bounds sit just outside
  // (+-0.001, 0.5 %) and guard the strip integration over the hull and the natural frequencies.
  EXPECT_NEAR(z33, 0.1911, 0.001);
  EXPECT_NEAR(z55, 0.1984, 0.001);
  EXPECT_NEAR(r.heave_damping(), 2 * 0.2 * std::sqrt(M33 * c33), 1e-9 * r.heave_damping());
  EXPECT_NEAR(r.pitch_damping(), 2 * 0.2 * std::sqrt(M55 * c55), 1e-9 * r.pitch_damping());
  HullModel set(Config::load(kDefault, {"ship.pitch_damping_ratio=0.1"}));
  EXPECT_EQ(set.heave_pitch_damping_source(), "ratios");
  EXPECT_NEAR(set.pitch_damping(), 2 * 0.1 * std::sqrt(M55 * c55), 1e-9 * set.pitch_damping());
}

// The immersed half contour: clipped at the waterline, a flat bottom started at the centreline,
// a deck edge below the waterline continued up to it.
TEST(StripRadiation, ImmersedContourEndsAtTheWaterline) {
  Section s;
  s.points = {{2, 0}, {2, 1}};
  const auto a = immersed_half_contour(s, 0.6);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].y, 0.0);
  EXPECT_NEAR(a[0].z, -0.6, 1e-15);
  EXPECT_NEAR(a[2].y, 2.0, 1e-15);
  EXPECT_NEAR(a[2].z, 0.0, 1e-15);
  const auto b = immersed_half_contour(s, 1.5);
  ASSERT_EQ(b.size(), 4u);
  EXPECT_NEAR(b[2].z, -0.5, 1e-15);
  EXPECT_NEAR(b[3].y, 2.0, 1e-15);
  EXPECT_EQ(b[3].z, 0.0);
  EXPECT_TRUE(immersed_half_contour(s, -0.1).empty());
}
