// The sign conventions of docs/references/architecture.md §4 on the whole ship (in process): calm water at equilibrium stays
// at rest; a positive rudder angle turns the ship to starboard; positive roll is starboard down and
// is righted by the hydrostatics; the PD autopilot steers back toward its heading.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "inprocess.hpp"
#include "shipsim/autopilot.hpp"
#include "shipsim/config.hpp"
#include "shipsim/hull_model.hpp"
#include "shipsim/hydrostatics.hpp"
#include "shipsim/simulation.hpp"
#include "shipsim/wave_field.hpp"

using namespace shipsim;

namespace {

struct Ship {
  explicit Ship(const std::vector<std::string>& sets)
      : config(Config::load(std::string(SHIPSIM_SOURCE_DIR) + "/scenarios/default.ini", sets)),
        model(config),
        forces(model),
        dynamics(model.properties(), forces) {
    model.set_wave_field(wave::from_config(config));
  }
  // Integrates with rk4 (h = 0.05) and a constant rudder command to time T.
  ode::Vec run(double T, double delta_c) {
    auto integ = ode::make_integrator("rk4");
    integ->set_fixed_step(0.05);
    dynamics.set_rudder_command(delta_c);
    integ->initialize(dynamics, 0.0, initial_state(config, model.properties()));
    integ->advance_to(T);
    return integ->state();
  }
  Config config;
  hull::HullModel model;
  InProcessForces forces;
  ShipDynamics dynamics;
};

}  // namespace

TEST(SignConventions, CalmWaterAtEquilibriumStaysAtRest) {
  Ship ship({"wave.type=none", "initial.speed_mps=0"});
  const ode::Vec y0 = initial_state(ship.config, ship.model.properties());
  const ode::Vec y = ship.run(30.0, 0.0);
  EXPECT_LT((y - y0).norm(), 1e-8);
}

TEST(SignConventions, CalmWaterAtServiceSpeedGoesStraight) {
  Ship ship({"wave.type=none", "initial.speed_mps=3"});
  const ode::Vec y = ship.run(30.0, 0.0);
  EXPECT_NEAR(y(idx::u), 3.0, 1e-9);
  EXPECT_NEAR(y(idx::x), 90.0, 1e-7);
  EXPECT_NEAR(y(idx::y), 0.0, 1e-9);
  EXPECT_NEAR(y(idx::psi), 0.0, 1e-9);
  EXPECT_NEAR(y(idx::phi), 0.0, 1e-9);
}

TEST(SignConventions, PositiveRudderTurnsToStarboard) {
  Ship ship({"wave.type=none", "initial.speed_mps=3"});
  const ode::Vec y = ship.run(30.0, deg2rad(10));
  EXPECT_GT(y(idx::r), 0.0);
  EXPECT_GT(y(idx::psi), deg2rad(5));
  EXPECT_GT(y(idx::y), 0.0);  // moved toward east, i.e. to starboard of north
  EXPECT_NEAR(y(idx::delta), deg2rad(10), 1e-6);
}

TEST(SignConventions, PositiveRollIsStarboardDownAndIsRighted) {
  Ship ship({"wave.type=none", "initial.speed_mps=0", "initial.roll_deg=10"});
  StateVector y = initial_state(ship.config, ship.model.properties());
  hull::Breakdown b;
  ship.model.force(0.0, y, &b);
  // Buoyancy moves to starboard (the immersed side): the righting moment is negative K.
  EXPECT_LT(b[hull::kHydrostatic](3) + b[hull::kFroudeKrylov](3), 0.0);
  // Half a roll period later the ship lies to port.
  const ode::Vec later = ship.run(3.6, 0.0);
  EXPECT_LT(later(idx::phi), 0.0);
}

TEST(SignConventions, SteeringGearHoldsItsLimits) {
  Ship ship({"wave.type=none", "initial.speed_mps=3", "rudder.max_angle_deg=20",
             "rudder.max_rate_degps=4"});
  const ode::Vec early = ship.run(1.0, deg2rad(90));
  EXPECT_NEAR(early(idx::delta), deg2rad(4), 1e-9);  // rate-limited
  const ode::Vec late = ship.run(20.0, deg2rad(90));
  EXPECT_LE(late(idx::delta), deg2rad(20));  // angle-limited: approached, never passed
  EXPECT_NEAR(late(idx::delta), deg2rad(20), 1e-6);
}

TEST(SignConventions, PdAutopilotSteersBackToItsHeading) {
  autopilot::PdAutopilot pd(2.0, 3.0, 0.0);
  StateVector y = StateVector::Zero();
  y(idx::psi) = deg2rad(10);  // bow to starboard of the course
  EXPECT_LT(pd.command(0, y), 0.0);
  y(idx::psi) = 0;
  y(idx::r) = 0.05;  // turning to starboard
  EXPECT_LT(pd.command(0, y), 0.0);
  y(idx::r) = 0;
  y(idx::psi) = deg2rad(350);  // wraps to -10 deg
  EXPECT_GT(pd.command(0, y), 0.0);
}

// CONVENTIONS.md, "Units and frames": theta = k (x cos chi + y sin chi) - omega t + eps, chi the
// direction of travel from north, clockwise, chi = initial heading + relative heading. Checked for
// headings other than following and head seas, against the formula evaluated here (deep water:
// k = omega^2 / g), at points spread over a wave length and a period.
TEST(SignConventions, WavePhaseFollowsTheDirectionOfTravelForEveryHeading) {
  const double a = 1.0, w = 2 * kPi / 9.0, k = w * w / wave::kGravity, eps = deg2rad(40);
  for (double psi0 : {0.0, 30.0, 200.0}) {
    for (double mu : {45.0, 90.0, 135.0, 270.0, 315.0}) {
      const Config c = Config::load(
          std::string(SHIPSIM_SOURCE_DIR) + "/scenarios/default.ini",
          {"wave.ramp_s=0", "wave.phase_deg=40", "initial.heading_deg=" + std::to_string(psi0),
           "wave.relative_heading_deg=" + std::to_string(mu)});
      const wave::WaveField f = wave::from_config(c);
      ASSERT_EQ(f.components.size(), 1u);
      const double chi = deg2rad(psi0 + mu);
      EXPECT_NEAR(std::remainder(f.components[0].direction - chi, 2 * kPi), 0.0, 1e-12)
          << psi0 << " " << mu;
      const wave::Kinematics kin(f);
      for (int i = 0; i < 20; ++i) {
        const double x = 13.0 * i - 100, y = 70.0 - 9.0 * i, t = 0.45 * i;
        const double expected = a * std::cos(k * (x * std::cos(chi) + y * std::sin(chi)) - w * t + eps);
        EXPECT_NEAR(kin.elevation(x, y, t), expected, 1e-9) << psi0 << " " << mu << " " << i;
      }
      // The crest at the origin at t0 is found d metres along chi at t0 + d k / omega.
      const double t0 = eps / w, d = 25.0;
      EXPECT_NEAR(kin.elevation(0, 0, t0), a, 1e-12);
      EXPECT_NEAR(kin.elevation(d * std::cos(chi), d * std::sin(chi), t0 + d * k / w), a, 1e-9);
    }
  }
}

// CONVENTIONS.md: relative heading 90 deg is a beam sea travelling toward starboard. The incident
// pressure pushes the ship the way the water slopes down: while a crest approaches from port (the
// surface at G at its mean level and rising, phase pi/2) the lateral Froude-Krylov force points to
// starboard (+y body), a quarter period after the crest passed (phase -pi/2) to port; waves from
// starboard (270 deg) reverse both. Checked at a heading of 30 deg, so body and earth axes differ.
TEST(SignConventions, BeamSeaPushesTheShipTheWayTheWavesTravelWhileACrestApproaches) {
  for (double mu : {90.0, 270.0}) {
    Ship ship({"wave.ramp_s=0", "initial.heading_deg=30", "initial.speed_mps=0",
               "wave.relative_heading_deg=" + std::to_string(mu)});
    const wave::WaveField f = wave::from_config(ship.config);
    const wave::Component& wc = f.components[0];
    const StateVector y = initial_state(ship.config, ship.model.properties());
    const double theta0 =
        wc.k * (y(idx::x) * std::cos(wc.direction) + y(idx::y) * std::sin(wc.direction)) + wc.phase;
    const wave::Kinematics kin(f);
    const double toward_starboard = mu == 90.0 ? 1.0 : -1.0;
    for (double theta : {kPi / 2, -kPi / 2}) {
      // theta0 - omega t = theta (mod 2 pi), t in [0, T)
      const double period = 2 * kPi / wc.omega;
      const double t = std::fmod(std::fmod((theta0 - theta) / wc.omega, period) + period, period);
      EXPECT_NEAR(kin.elevation(y(idx::x), y(idx::y), t), 0.0, 1e-9);
      hull::Breakdown b;
      ship.model.force(t, y, &b);
      const double fy = b[hull::kFroudeKrylov](1) + b[hull::kHydrostatic](1);
      const double rising = theta > 0 ? 1.0 : -1.0;
      std::printf("beam sea %g deg, phase %+.2f: lateral Froude-Krylov force %.4g N\n", mu, theta, fy);
      EXPECT_GT(toward_starboard * rising * fy, 0.0) << mu << " " << theta;
      // The magnitude against the long-wave limit (wave length 126 m, 17 beams): the pressure
      // gradient rho g k a e^{-k d} over the displaced volume, d the depth of the centre of
      // buoyancy; the finite beam lowers it by about (kB)^2/24 = 0.6 %. Measured ratio 0.996.
      const hull::Particulars part = ship.model.hydrostatics().particulars();
      const double long_wave = wave::kWaterDensity * wave::kGravity * part.displacement_m3 * wc.k *
                               wc.amplitude * std::exp(-wc.k * (part.draft_m - part.kb_m));
      std::printf("  long-wave limit %.4g N (ratio %.4f)\n", long_wave, std::abs(fy) / long_wave);
      EXPECT_NEAR(std::abs(fy) / long_wave, 1.0, 0.02) << mu << " " << theta;
    }
  }
}
