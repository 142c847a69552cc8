// Hydrostatics against analytic values (docs/references/ship_physics.md §2.1 and §4.1).
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "shipsim/config.hpp"
#include "shipsim/hull_model.hpp"
#include "shipsim/hydrostatics.hpp"
#include "shipsim/strip_theory.hpp"

using namespace shipsim;
using namespace shipsim::hull;

namespace {

Hydrostatics make(const std::string& spec, double draft, double kg, int stations = 41,
                  int pps = 16) {
  const HullGeometry g = load_hull(spec, ".", stations, pps);
  LoadingCondition lc;
  lc.draft = draft;
  lc.kg = kg;
  return Hydrostatics(g, lc);
}

}  // namespace

TEST(Hydrostatics, BoxBargeIsExact) {
  // L 40, B 8, D 4 at T 2, KG 2.5: V = LBT, KB = T/2, BM = B^2/12T, BML = L^2/12T.
  Hydrostatics h = make("box:L=40,B=8,D=4", 2.0, 2.5);
  const Particulars p = h.particulars();
  EXPECT_NEAR(p.displacement_m3, 640.0, 1e-9);
  EXPECT_NEAR(p.waterplane_area_m2, 320.0, 1e-6);
  EXPECT_NEAR(p.kb_m, 1.0, 1e-12);
  EXPECT_NEAR(p.bm_m, 64.0 / 24.0, 1e-6);
  EXPECT_NEAR(p.bml_m, 1600.0 / 24.0, 1e-4);
  EXPECT_NEAR(p.gm_m, 1.0 + 64.0 / 24.0 - 2.5, 1e-6);
  EXPECT_NEAR(p.draft_m, 2.0, 1e-12);
}

TEST(Hydrostatics, BoxWallSidedGzUpToDeckEdgeAndAt90Degrees) {
  // GZ = sin(phi) (GM + BM tan^2(phi) / 2) until the deck edge immerses at atan(2(D - T)/B).
  const double B = 8, D = 4, T = 2, KG = 2.5;
  Hydrostatics h = make("box:L=40,B=8,D=4", T, KG);
  const double BM = B * B / (12 * T), GM = T / 2 + BM - KG;
  const double deck = std::atan(2 * (D - T) / B);
  for (double deg : {2.0, 5.0, 10.0, 15.0, 20.0, 25.0, 26.0}) {
    const double phi = deg2rad(deg);
    ASSERT_LT(phi, deck);
    const double exact = std::sin(phi) * (GM + 0.5 * BM * std::tan(phi) * std::tan(phi));
    EXPECT_NEAR(h.gz(phi, false), exact, 1e-3) << deg << " deg";
  }
  // On its side the box floats on half its beam; B is at D/2 above the base.
  EXPECT_NEAR(h.gz(kPi / 2, false), D / 2 - KG, 1e-3);
}

TEST(Hydrostatics, GzIsContinuousThroughDeckEdgeImmersion) {
  Hydrostatics h = make("box:L=40,B=8,D=4", 2.0, 2.5);
  const double deck = rad2deg(std::atan(2 * (4.0 - 2.0) / 8.0));
  double prev = h.gz(deg2rad(deck - 2.0), false);
  for (double d = deck - 1.9; d < deck + 2.0; d += 0.1) {
    const double gz = h.gz(deg2rad(d), false);
    EXPECT_LT(std::abs(gz - prev), 0.01) << "jump at " << d << " deg";
    prev = gz;
  }
}

TEST(Hydrostatics, WigleyMatchesClosedFormsWithinOnePerMille) {
  // L 3, B 0.3, T 0.1875 (docs/references/ship_physics.md §2.1): V = 4LBT/9, KB = 5T/8, BM = 3B^2/35T,
  // BML = 3L^2/40T, Aw = 2LB/3.
  const double L = 3, B = 0.3, T = 0.1875;
  Hydrostatics h = make("wigley:L=3,B=0.3,T=0.1875,D=0.25", T, 0.13, 161, 80);
  const Particulars p = h.particulars();
  EXPECT_NEAR(p.displacement_m3 / (4 * L * B * T / 9), 1.0, 1e-3);
  EXPECT_NEAR(p.kb_m / (5 * T / 8), 1.0, 1e-3);
  EXPECT_NEAR(p.bm_m / (3 * B * B / (35 * T)), 1.0, 1e-3);
  EXPECT_NEAR(p.bml_m / (3 * L * L / (40 * T)), 1.0, 1e-3);
  EXPECT_NEAR(p.waterplane_area_m2 / (2 * L * B / 3), 1.0, 1e-3);
  EXPECT_NEAR(p.lcb_m / L, 0.5, 1e-4);
}

TEST(Hydrostatics, DefaultShipFloatsAtDesignDraftAndTrim) {
  const Config c = Config::load(std::string(SHIPSIM_SOURCE_DIR) + "/scenarios/default.ini", {});
  HullModel m(c);
  const auto& g = m.hydrostatics().geometry();
  const Equilibrium e = m.hydrostatics().equilibrium();
  EXPECT_NEAR(e.z + m.hydrostatics().loading().kg, g.design_draft, 1e-6);
  EXPECT_NEAR(e.theta, 0.0, 1e-6);
  // A regression of our own lines, not a published check: Cb 0.597 and LCB -1.3 % Lpp are the
  // targets hulls/generate_fishing_vessel.py made the synthetic lines for, and KG (hull file line
  // 11) was chosen to give GM = 1.00 m. The independent check of the hydrostatics on these lines is
  // FishingVesselMatchesSimpsonOnTheOffsets below.
  const Particulars p = m.hydrostatics().particulars();
  EXPECT_NEAR(p.displacement_m3 / (g.lpp * g.beam * g.design_draft), 0.597, 0.005);
  EXPECT_NEAR(p.gm_m, 1.00, 0.01);
  EXPECT_NEAR((p.lcb_m - g.lpp / 2) / g.lpp, -0.013, 0.002);
}

namespace {

// The offsets of a hull file read here, independently of the library's reader and mesh: per station
// x, points (half-breadth y, height z) from keel to deck.
struct Offsets {
  double lpp = 0, beam = 0, draft = 0, kg = 0;
  std::vector<double> x;
  std::vector<std::vector<std::pair<double, double>>> yz;
};

Offsets read_offsets(const std::string& path) {
  std::ifstream in(path);
  Offsets o;
  std::string line;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream ls(line);
    std::string key;
    if (!(ls >> key)) continue;
    if (key == "lpp") ls >> o.lpp;
    if (key == "beam") ls >> o.beam;
    if (key == "draft") ls >> o.draft;
    if (key == "kg") ls >> o.kg;
    if (key == "station") {
      o.x.emplace_back();
      ls >> o.x.back();
      o.yz.emplace_back();
      continue;
    }
    double y = 0, z = 0;
    if (!o.x.empty() && std::isdigit(static_cast<unsigned char>(key[0])) &&
        (std::istringstream(key) >> y) && (ls >> z)) {
      o.yz.back().emplace_back(y, z);
    }
  }
  return o;
}

// One section below the waterline T, the offsets joined by straight lines: area 2 int y dz, its
// moment about the base 2 int z y dz (exact for linear y), the half-breadth at T.
struct OffsetSection {
  double area = 0, moment = 0, half_breadth = 0;
};
OffsetSection section_below(const std::vector<std::pair<double, double>>& pts, double T) {
  OffsetSection s;
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    double y0 = pts[i].first, z0 = pts[i].second, y1 = pts[i + 1].first, z1 = pts[i + 1].second;
    if (z0 >= T) break;
    if (z1 > T) {  // clip the segment at the waterline
      y1 = y0 + (y1 - y0) * (T - z0) / (z1 - z0);
      z1 = T;
    }
    const double dz = z1 - z0;
    s.area += 2 * dz * (y0 + y1) / 2;
    s.moment += 2 * dz * (z0 * (2 * y0 + y1) + z1 * (y0 + 2 * y1)) / 6;
    s.half_breadth = y1;
  }
  return s;
}

// Composite Simpson's rule over equally spaced stations (an even number of intervals).
double simpson(const std::vector<double>& f, double h) {
  double s = f.front() + f.back();
  for (size_t i = 1; i + 1 < f.size(); ++i) s += (i % 2 ? 4 : 2) * f[i];
  return s * h / 3;
}

}  // namespace

TEST(Hydrostatics, FishingVesselMatchesSimpsonOnTheOffsets) {
  // The classical hand calculation on the hull file's offsets, done here without the library:
  // sections by the trapezoid rule in z (exact for straight lines between offsets), then Simpson
  // along the 41 equally spaced stations for V, LCB, KB, the waterplane area and its transverse
  // moment I_T = 2/3 int y^3 dx (BM = I_T / V); GM = KB + BM - KG with the file's KG.
  // The library integrates pressure over a triangle mesh, which differs from this by its
  // discretisation: straight lines between stations (Simpson against the trapezoid rule on the same
  // numbers: V +3.7e-4, Aw +4.5e-4, LCB -2.3 mm) and each section resampled to 16 points per side,
  // whose chords cut inside the curved offsets (V -9e-4). Measured, library against Simpson:
  // V -1.27e-3, LCB -1.9 mm, KB +2.5e-4, BM +2.7e-4, Aw -4.5e-4, GM +0.9 mm. The bounds sit just
  // outside; a 0.2 % error in volume, a 2 mm error in GM or a centimetre in LCB fails them. The
  // waterplane is sampled at the offsets' own waterline points, so it matches the trapezoid rule
  // along x to 1e-6 (measured 9e-7).
  const std::string file = std::string(SHIPSIM_SOURCE_DIR) + "/hulls/fishing_vessel.hull";
  const Offsets o = read_offsets(file);
  ASSERT_EQ(o.x.size(), 41u);
  const double h = o.x[1] - o.x[0];
  std::vector<double> a, ax, mz, y, y3;
  for (size_t i = 0; i < o.x.size(); ++i) {
    ASSERT_NEAR(o.x[i], o.x[0] + h * static_cast<double>(i), 1e-9) << "stations equally spaced";
    const OffsetSection s = section_below(o.yz[i], o.draft);
    a.push_back(s.area);
    ax.push_back(s.area * o.x[i]);
    mz.push_back(s.moment);
    y.push_back(s.half_breadth);
    y3.push_back(std::pow(s.half_breadth, 3));
  }
  const double V = simpson(a, h), lcb = simpson(ax, h) / V, kb = simpson(mz, h) / V;
  const double aw = 2 * simpson(y, h), bm = 2.0 / 3.0 * simpson(y3, h) / V;
  const double gm = kb + bm - o.kg;
  double aw_trapezoid = 0;
  for (size_t i = 0; i + 1 < y.size(); ++i) aw_trapezoid += h * (y[i] + y[i + 1]);

  const Config c = Config::load(std::string(SHIPSIM_SOURCE_DIR) + "/scenarios/default.ini", {});
  HullModel m(c);
  const Particulars p = m.hydrostatics().particulars();
  std::printf("A-2 by Simpson: V %.4f m3, LCB %.4f m, KB %.4f m, BM %.4f m, Aw %.4f m2, GM %.4f m\n"
              "       library: V %.4f m3, LCB %.4f m, KB %.4f m, BM %.4f m, Aw %.4f m2, GM %.4f m\n"
              "Aw by the trapezoid rule %.4f m2\n",
              V, lcb, kb, bm, aw, gm, p.displacement_m3, p.lcb_m, p.kb_m, p.bm_m,
              p.waterplane_area_m2, p.gm_m, aw_trapezoid);
  EXPECT_NEAR(p.draft_m, o.draft, 1e-6);
  EXPECT_NEAR(p.displacement_m3 / V, 1.0, 1.5e-3);
  EXPECT_NEAR(p.lcb_m, lcb, 0.003);
  EXPECT_NEAR(p.kb_m / kb, 1.0, 4e-4);
  EXPECT_NEAR(p.bm_m / bm, 1.0, 4e-4);
  EXPECT_NEAR(p.waterplane_area_m2 / aw, 1.0, 6e-4);
  EXPECT_NEAR(p.waterplane_area_m2 / aw_trapezoid, 1.0, 1e-5);
  EXPECT_NEAR(p.gm_m, gm, 0.002);
}

TEST(Hydrostatics, LewisCoefficientsMatchReferenceRow) {
  // docs/references/ship_physics.md §3.2 / §4.2 row 3: B 32.26, T 9.5, sigma 0.8279.
  const double B = 32.26, T = 9.5;
  const LewisSection s = lewis_section(B, T, 0.8279 * B * T, 1025.0);
  EXPECT_NEAR(s.c1, 4.0505, 1e-4);
  EXPECT_NEAR(s.a1, 0.2521, 1e-4);
  EXPECT_NEAR(s.a3, -0.0253, 1e-4);
  EXPECT_NEAR(s.m, 13.1471, 1e-4);
  EXPECT_NEAR(s.a33_inf, 436865.0, 1.0);
  EXPECT_NEAR(s.a22_zero, 156180.0, 1.0);
  // A semicircle: both equal rho pi R^2 / 2.
  const double R = 2.0;
  const LewisSection c = lewis_section(2 * R, R, kPi * R * R / 2, 1025.0);
  EXPECT_NEAR(c.a33_inf, 1025.0 * kPi * R * R / 2, 1e-6);
  EXPECT_NEAR(c.a22_zero, 1025.0 * kPi * R * R / 2, 1e-6);
}
