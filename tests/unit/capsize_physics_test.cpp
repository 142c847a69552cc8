// The couplings capsize in following and quartering seas needs (issue 12;
// ../shared/reference/capsize_physics.md): the roll moment of the hull's lateral force (heel in a
// turn), the wave's orbital velocity at the rudder.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "inprocess.hpp"
#include "shipsim/autopilot.hpp"
#include "shipsim/config.hpp"
#include "shipsim/hull_model.hpp"
#include "shipsim/simulation.hpp"

using namespace shipsim;
using namespace shipsim::hull;

namespace {
const std::string kDefault = std::string(SHIPSIM_SOURCE_DIR) + "/scenarios/default.ini";

struct StateLog final : Recorder {
  std::vector<StateSample> states;
  void run_info(const RunSettings&, const Config&) override {}
  void state(const StateSample& s) override { states.push_back(s); }
  void stats(const IntervalStats&) override {}
  void event(const RunEvent&) override {}
};

std::vector<StateSample> run(const Config& config) {
  HullModel model(config);
  model.set_wave_field(wave::from_config(config));
  InProcessForces forces(model);
  auto law = autopilot::make_law(config);
  InProcessRudder rudder(*law, nullptr);
  StateLog log;
  const RunResult r = run_simulation(RunSettings::from_config(config), config, model.properties(),
                                     forces, rudder, log);
  EXPECT_EQ(r.exit_code, 0) << r.error;
  return log.states;
}

StateVector at_rest(const HullModel& m, double u) {
  StateVector y = StateVector::Zero();
  y(idx::z) = m.properties().equilibrium_z;
  y(idx::theta) = m.properties().equilibrium_theta;
  y(idx::u) = u;
  return y;
}
}  // namespace

// capsize_physics.md 2: in a steady turn the hull's lateral force, acting below G, heels the
// ship outward; tan phi = V^2 (KG - KH) / (g R GM), the classic form with KH = d/2 overstating
// the lever of published 4-DOF data by 20-28 %. Before issue 12 the hull force had no roll moment
// and the ship heeled 0.07 deg inward (the rudder's moment alone).
TEST(CapsizePhysics, SteadyTurnHeelsOutwardAsTheClassicFormula) {
  const Config c = Config::load(kDefault, {"wave.type=none", "initial.speed_mps=4.6",
                                           "autopilot.law=fixed", "autopilot.rudder_deg=20",
                                           "integrator.t_end=300"});
  const auto states = run(c);
  ASSERT_GT(states.size(), 2000u);
  // Averages over the last 100 s (the turn is steady after about 3 half-turns).
  double phi = 0, u = 0, v = 0, r = 0;
  int n = 0;
  for (const auto& s : states) {
    if (s.t < 200) continue;
    phi += s.y(idx::phi);
    u += s.y(idx::u);
    v += s.y(idx::v);
    r += s.y(idx::r);
    ++n;
  }
  phi /= n;
  u /= n;
  v /= n;
  r /= n;
  HullModel m(c);
  const auto& p = m.properties();
  const double V = std::hypot(u, v), R = V / r;
  const double kg = m.hydrostatics().cg().z();
  const double classic = std::atan(V * V * (kg - p.draft / 2) / (wave::kGravity * R * p.gm));
  std::printf("steady turn: V %.3f m/s, R %.1f m, GM %.3f m, heel %.3f deg, classic %.3f deg, "
              "ratio %.3f\n",
              V, R, p.gm, rad2deg(phi), rad2deg(classic), -phi / classic);
  EXPECT_GT(r, 0);      // starboard rudder, starboard turn
  EXPECT_LT(phi, 0);    // heel to port: outward
  EXPECT_GT(-phi / classic, 0.4);
  EXPECT_LT(-phi / classic, 1.3);
}

// A following wave's orbital velocity under the crest runs with the wave, i.e. with the ship:
// the water passes the rudder slower and the same rudder angle turns the ship less; under the
// trough the inflow and the yaw moment grow. Before issue 12 the rudder saw the ship's speed only.
TEST(CapsizePhysics, RudderLosesYawMomentUnderAFollowingCrest) {
  {
    const std::string prop = "rudder";
    const Config c = Config::load(kDefault, {"wave.type=none", "initial.speed_mps=6"});
    HullModel calm(c), waves(c);
    // lambda = L = 34.5 m following sea, H/lambda = 1/10 (the capsize scenario's wave).
    const double lambda = 34.5, H = 3.45;
    const double T = std::sqrt(2 * kPi * lambda / wave::kGravity);
    waves.set_wave_field(wave::regular_wave(H, T, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0));
    StateVector y = at_rest(calm, 6.0);
    y(idx::delta) = deg2rad(10);
    Breakdown b;
    calm.force(0, y, &b);
    const double n_calm = b[kRudder](5);
    ASSERT_GT(n_calm, 0);
    // Scan one period for the rudder's yaw moment at the crest and trough over the rudder.
    const double x_rudder = -0.6 - calm.hydrostatics().cg().x();  // rudder_x in the hull file
    const wave::Kinematics kin(waves.wave_field());
    double n_crest = 0, n_trough = 0, zmax = -1e9, zmin = 1e9;
    for (int i = 0; i < 200; ++i) {
      const double t = T * i / 200;
      const double zeta = kin.elevation(x_rudder, 0, t);
      waves.force(t, y, &b);
      if (zeta > zmax) zmax = zeta, n_crest = b[kRudder](5);
      if (zeta < zmin) zmin = zeta, n_trough = b[kRudder](5);
    }
    std::printf("%s: rudder yaw moment calm %.4g, crest %.4g (%.2f), trough %.4g (%.2f) N m\n",
                prop.c_str(), n_calm, n_crest, n_crest / n_calm, n_trough, n_trough / n_calm);
    // Orbital speed under the crest ~ a omega exp(-k d) at the rudder's depth (about 1.35 m
    // below the calm level plus a): 1.1 m/s against u = 6 m/s; the moment goes with u_R^2, so
    // drops of 15-40 % are expected; a bound of 10 % leaves room for the slipstream.
    EXPECT_LT(n_crest, 0.9 * n_calm);
    EXPECT_GT(n_trough, 1.1 * n_calm);
  }
  // Switched off, the rudder does not feel the wave.
  const Config c = Config::load(kDefault, {"wave.type=none", "forces.orbital_velocity=off"});
  HullModel waves(c);
  waves.set_wave_field(wave::regular_wave(3.45, 4.7, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0));
  StateVector y = at_rest(waves, 3.0);
  y(idx::delta) = deg2rad(10);
  Breakdown b0, b1;
  HullModel calm(c);
  calm.force(0, y, &b0);
  waves.force(0, y, &b1);
  EXPECT_NEAR(b1[kRudder](5), b0[kRudder](5), 1e-9 * std::abs(b0[kRudder](5)));
}
