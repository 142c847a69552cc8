// The couplings capsize in following and quartering seas needs (issue 12;
// ../shared/reference/capsize_physics.md): the roll moment of the hull's lateral force (heel in a
// turn).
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
