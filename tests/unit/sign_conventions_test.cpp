// The sign conventions of DESIGN.md on the whole ship (in process): calm water at equilibrium stays
// at rest; a positive rudder angle turns the ship to starboard; positive roll is starboard down and
// is righted by the hydrostatics; the PD autopilot steers back toward its heading.
#include <gtest/gtest.h>

#include <cmath>

#include "inprocess.hpp"
#include "shipsim/autopilot.hpp"
#include "shipsim/config.hpp"
#include "shipsim/hull_model.hpp"
#include "shipsim/simulation.hpp"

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
