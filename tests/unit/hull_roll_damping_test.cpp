// Roll damping by Ikeda's simplified method (docs/references/ship_physics.md §3.3): the published total for the
// reference case, the components' dependence on amplitude and speed, the default ship's estimate
// (a few per cent of critical), and the scenario keys (coefficients keep their old meaning).
#include <gtest/gtest.h>

#include <cmath>

#include "shipsim/config.hpp"
#include "shipsim/hull_model.hpp"
#include "shipsim/roll_damping.hpp"

using namespace shipsim;
using namespace shipsim::hull;

namespace {
const std::string kDefault = std::string(SHIPSIM_SOURCE_DIR) + "/scenarios/default.ini";

// docs/references/ship_physics.md §4.2 row 1: L/B 6, B/d 4, Cb 0.65, Cm 0.98, phi_a 10 deg, b_BK/B 0.025,
// l_BK/L 0.2, OG/d -0.2, omega^ 0.6, Lpp 300 m, V 0.
IkedaInput reference_case() {
  IkedaInput in;
  in.lpp = 300;
  in.beam = 300 / 6.0;
  in.draft = in.beam / 4;
  in.cb = 0.65;
  in.cm = 0.98;
  in.phi_deg = 10;
  in.bk_breadth = 0.025 * in.beam;
  in.bk_length = 0.2 * in.lpp;
  in.og = -0.2 * in.draft;
  in.omega = 0.6 / std::sqrt(in.beam / 2 / 9.81);
  return in;
}
}  // namespace

TEST(RollDamping, SimplifiedIkedaReproducesThePublishedTotal) {
  const IkedaDamping d = simplified_ikeda(reference_case());
  // To 3e-10 relative: the published digits come from the Python port, which evaluates the
  // polynomials in another order.
  EXPECT_NEAR(d.total, 0.010156148773301035, 1e-11);
  EXPECT_EQ(ikeda_outside_validity(reference_case()), "");
  EXPECT_EQ(d.lift, 0.0);  // no hull lift at zero speed
  // Every component is positive, the bilge keels the largest at 10 deg (Kawahara et al.).
  for (double c : {d.friction, d.wave, d.eddy, d.bilge_keel}) EXPECT_GT(c, 0.0);
  EXPECT_GT(d.bilge_keel, d.eddy);
  // Dimensional value: B^ rho V B^2 / sqrt(B / 2g).
  const IkedaInput in = reference_case();
  const double vol = in.lpp * in.beam * in.draft * in.cb;
  EXPECT_NEAR(d.dimensional,
              d.total * in.rho * vol * in.beam * in.beam / std::sqrt(in.beam / (2 * 9.81)),
              1e-9 * d.dimensional);
}

TEST(RollDamping, ComponentsScaleWithAmplitudeAsTheFormulasSay) {
  IkedaInput a = reference_case(), b = reference_case();
  b.phi_deg = 20;
  const IkedaDamping da = simplified_ikeda(a), db = simplified_ikeda(b);
  EXPECT_NEAR(db.eddy / da.eddy, 2.0, 1e-12);       // B_E proportional to phi_a
  EXPECT_NEAR(db.wave, da.wave, 1e-15);             // wave damping: no amplitude
  EXPECT_NEAR(db.friction / da.friction, 1.0, 1e-12);  // C_F ~ 1/phi cancels phi
  // The bilge-keel factor FBK2 = 0.00255 phi^2 + 0.122 phi + 0.4794 grows; the exponent's
  // phi terms multiply OG/d.
  const double fbk2 = (0.00255 * 400 + 0.122 * 20 + 0.4794) / (0.00255 * 100 + 0.122 * 10 + 0.4794);
  const double expo = (0.00125 * 400 - 0.0425 * 20 - (0.00125 * 100 - 0.0425 * 10)) * -0.2;
  EXPECT_NEAR(db.bilge_keel / da.bilge_keel, fbk2 * std::exp(expo), 1e-12);
}

TEST(RollDamping, SpeedCorrections) {
  IkedaInput in = reference_case();
  const IkedaDamping d0 = simplified_ikeda(in);
  in.speed = 1e-6;  // the wave factor tends to 1 and the eddy factor to 1 as V -> 0
  const IkedaDamping dsmall = simplified_ikeda(in);
  EXPECT_NEAR(dsmall.wave / d0.wave, 1.0, 1e-3);
  EXPECT_NEAR(dsmall.eddy / d0.eddy, 1.0, 1e-6);
  in.speed = 10;
  const IkedaDamping d10 = simplified_ikeda(in);
  const double K = 0.04 * in.omega * in.lpp / in.speed;
  EXPECT_NEAR(d10.eddy / d0.eddy, K * K / (1 + K * K), 1e-12);
  EXPECT_NEAR(d10.friction / d0.friction, 1 + 4.1 * in.speed / (in.omega * in.lpp), 1e-12);
  EXPECT_GT(d10.lift, 0.0);
  in.speed = 20;
  EXPECT_NEAR(simplified_ikeda(in).lift / d10.lift, 2.0, 1e-12);  // lift ~ V
}

TEST(RollDamping, LinearQuadraticFitFollowsTheEquivalentDamping) {
  const IkedaInput in = reference_case();
  const LinearQuadraticDamping lq = ikeda_linear_quadratic(in);
  EXPECT_GT(lq.b1, 0.0);
  EXPECT_GT(lq.b2, 0.0);
  for (double phi : {4.0, 10.0, 18.0}) {
    IkedaInput at = in;
    at.phi_deg = phi;
    const double beq = lq.b1 + 8.0 / (3 * kPi) * in.omega * deg2rad(phi) * lq.b2;
    EXPECT_NEAR(beq / simplified_ikeda(at).dimensional, 1.0, 0.05) << phi;
  }
}

TEST(RollDamping, DefaultShipIsAFewPerCentOfCritical) {
  // The A-2's synthetic lines have Cm = 0.82, below the method's 0.90: the estimate is made at
  // the edge of its range (and says so).
  Config c = Config::load(kDefault, {"ship.roll_damping=ikeda"});
  HullModel m(c);
  EXPECT_EQ(m.roll_damping_source().rfind("ikeda", 0), 0u);
  EXPECT_NE(m.roll_damping_source().find("Cm"), std::string::npos);
  const auto& p = m.properties();
  const double M44 = p.inertia(0, 0) + p.added_mass(3, 3);
  const double c44 = p.mass * wave::kGravity * p.gm;
  const double omega = std::sqrt(c44 / M44);
  const double phi_a = deg2rad(10);
  const double beq = m.roll_damping_linear() +
                     8.0 / (3 * kPi) * omega * phi_a * m.roll_damping_quadratic();
  const double zeta = beq / (2 * std::sqrt(M44 * c44));
  std::printf("A-2 fishing vessel, Ikeda at 10 deg, 3 m/s: zeta = %.4f (B^44 = %.5f)\n", zeta,
              m.ikeda().total);
  // Regression pin: no published roll damping exists for the A-2 (docs/references/capsize_physics.md
  // §5), so this pins the code's own value, measured 0.04288 when the Ikeda estimate was checked
  // against the published total of docs/references/ship_physics.md §4.2 row 1 (test above); its
  // spread over the hull discretisation (61 or 81 stations, 24 or 32 points per side) is
  // 0.04288-0.04290. The bound sits just outside (+-0.0003, 0.7 %); it guards against one of
  // Ikeda's components being lost or doubled, which moves it by far more.
  EXPECT_NEAR(zeta, 0.0429, 0.0003);
}

TEST(RollDamping, CoefficientsKeepTheirMeaning) {
  // The shipped scenarios set ship.roll_damping_ratio: auto then uses the coefficients.
  for (const std::vector<std::string>& sets :
       {std::vector<std::string>{}, std::vector<std::string>{"ship.roll_damping=coefficients"}}) {
    Config c = Config::load(kDefault, sets);
    HullModel m(c);
    EXPECT_EQ(m.roll_damping_source(), "coefficients");
    const auto& p = m.properties();
    const double M44 = p.inertia(0, 0) + p.added_mass(3, 3);
    const double c44 = p.mass * wave::kGravity * p.gm;
    EXPECT_NEAR(m.roll_damping_linear(), 2 * 0.05 * std::sqrt(M44 * c44),
                1e-9 * m.roll_damping_linear());
    EXPECT_EQ(m.roll_damping_quadratic(), 0.0);
  }
  HullModel ik(Config::load(kDefault, {"ship.roll_damping=ikeda"}));
  EXPECT_EQ(ik.roll_damping_source().rfind("ikeda", 0), 0u);
  EXPECT_NE(ik.roll_damping_linear(), ik.roll_damping_quadratic());
}
