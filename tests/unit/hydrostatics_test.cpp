// Hydrostatics against analytic values (ship_physics.md 2.1 and 4.1).
#include <gtest/gtest.h>

#include <cmath>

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
  // L 3, B 0.3, T 0.1875 (ship_physics.md 2.1): V = 4LBT/9, KB = 5T/8, BM = 3B^2/35T,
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
  // The published particulars of the A-2 vessel the synthetic lines were made for.
  const Particulars p = m.hydrostatics().particulars();
  EXPECT_NEAR(p.displacement_m3 / (g.lpp * g.beam * g.design_draft), 0.597, 0.005);
  EXPECT_NEAR(p.gm_m, 1.00, 0.01);
  EXPECT_NEAR((p.lcb_m - g.lpp / 2) / g.lpp, -0.013, 0.002);
}

TEST(Hydrostatics, LewisCoefficientsMatchReferenceRow) {
  // ship_physics.md 3.2 / 4.2 row 3: B 32.26, T 9.5, sigma 0.8279.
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
