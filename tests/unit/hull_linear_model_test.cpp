// The paper's linear model (eqs. 16-17, forces.model = linear) on the whole ship in process: a
// free roll decay has the analytic damped period 2 pi / (omega_n sqrt(1 - zeta^2)) and the
// logarithmic decrement 2 pi zeta / sqrt(1 - zeta^2) (docs/references/ship_physics.md §4.1 (d)); the default
// restoring matrix is the hydrostatic one (c44 = rho g V GM); the linear model's wave force is
// linear in the amplitude.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "inprocess.hpp"
#include "shipsim/config.hpp"
#include "shipsim/hull_model.hpp"
#include "shipsim/simulation.hpp"

using namespace shipsim;

namespace {
const std::string kDefault = std::string(SHIPSIM_SOURCE_DIR) + "/scenarios/default.ini";

std::string diag(const Vector6& d) {
  std::ostringstream s;
  s.precision(17);
  for (int i = 0; i < 6; ++i) s << (i ? "," : "") << d(i);
  return s.str();
}
}  // namespace

TEST(LinearModel, DefaultRestoringIsTheHydrostaticStiffness) {
  hull::HullModel m(Config::load(kDefault, {"forces.model=linear", "wave.type=none"}));
  const auto& p = m.properties();
  EXPECT_NEAR(m.linear_restoring()(3, 3) / (p.mass * wave::kGravity * p.gm), 1.0, 1e-3);
  EXPECT_GT(m.linear_restoring()(2, 2), 0.0);
  EXPECT_GT(m.linear_restoring()(4, 4), 0.0);
  // Roll does not couple to heave or pitch for a symmetric hull.
  EXPECT_NEAR(m.linear_restoring()(3, 2), 0.0, 1e-6 * m.linear_restoring()(2, 2));
  EXPECT_NEAR(m.linear_restoring()(3, 4), 0.0, 1e-6 * m.linear_restoring()(3, 3));
}

TEST(LinearModel, WaveForceIsLinearInAmplitude) {
  hull::HullModel m(Config::load(kDefault, {"forces.model=linear"}));
  StateVector y = initial_state(Config::load(kDefault, {}), m.properties());
  auto f = [&](double h) {
    m.set_wave_field(wave::regular_wave(h, 7.0, deg2rad(60), 0.2, 0.0, 0.0, 0.0, 0.0));
    hull::Breakdown b;
    m.force(3.0, y, &b);
    return Vector6(b[hull::kFroudeKrylov] + b[hull::kDiffraction]);
  };
  const Vector6 f1 = f(1.0), f3 = f(3.0);
  EXPECT_GT(f1.norm(), 1e3);
  EXPECT_LT((f3 - 3 * f1).norm(), 1e-9 * f3.norm());
}

TEST(LinearModel, RollDecayHasTheAnalyticDampedPeriodAndDecrement) {
  // Coefficients: diagonal added mass and damping (zeta = 0.05 in roll), default restoring.
  const Config base = Config::load(kDefault, {"wave.type=none", "initial.speed_mps=0"});
  hull::HullModel ref(base);
  const auto& p0 = ref.properties();
  Vector6 a = p0.added_mass.diagonal();
  hull::HullModel probe(Config::load(kDefault, {"forces.model=linear", "wave.type=none"}));
  const double c44 = probe.linear_restoring()(3, 3);
  const double M44 = p0.inertia(0, 0) + a(3);
  const double zeta = 0.05;
  Vector6 b = Vector6::Zero();
  b(3) = 2 * zeta * std::sqrt(M44 * c44);
  b(2) = 2 * 0.2 * std::sqrt((p0.mass + a(2)) * probe.linear_restoring()(2, 2));
  b(4) = 2 * 0.2 * std::sqrt((p0.inertia(1, 1) + a(4)) * probe.linear_restoring()(4, 4));

  const Config c = Config::load(kDefault, {"wave.type=none", "initial.speed_mps=0",
                                           "initial.roll_deg=5", "forces.model=linear",
                                           "linear.a=" + diag(a), "linear.b=" + diag(b)});
  hull::HullModel model(c);
  model.set_wave_field(wave::from_config(c));
  InProcessForces forces(model);
  ShipDynamics dyn(model.properties(), forces);
  dyn.set_rudder_command(0.0);
  auto integ = ode::make_integrator("rk4");
  const double h = 0.01;
  integ->set_fixed_step(h);
  integ->initialize(dyn, 0.0, initial_state(c, model.properties()));

  const double wn = std::sqrt(c44 / M44);
  const double Td = 2 * kPi / (wn * std::sqrt(1 - zeta * zeta));
  std::vector<double> up;      // zero up-crossings of roll
  std::vector<double> peaks;   // positive maxima
  double prev = integ->state()(idx::phi), prev2 = prev;
  for (int n = 1; n * h <= 8 * Td; ++n) {
    integ->advance_to(n * h);
    const double phi = integ->state()(idx::phi);
    if (prev < 0 && phi >= 0) up.push_back((n - 1) * h + h * (-prev) / (phi - prev));
    if (prev > prev2 && prev >= phi && prev > 0) {
      // Parabola through the three samples for the peak value.
      const double d = prev2 - 2 * prev + phi;
      peaks.push_back(prev - 0.125 * (phi - prev2) * (phi - prev2) / d);
    }
    prev2 = prev;
    prev = phi;
  }
  ASSERT_GE(up.size(), 6u);
  const double T = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  EXPECT_NEAR(T / Td, 1.0, 1e-3) << "T = " << T << " s, analytic " << Td << " s";
  ASSERT_GE(peaks.size(), 6u);
  const double delta = std::log(peaks.front() / peaks.back()) / static_cast<double>(peaks.size() - 1);
  const double expected = 2 * kPi * zeta / std::sqrt(1 - zeta * zeta);
  EXPECT_NEAR(delta / expected, 1.0, 0.01) << "decrement " << delta << ", analytic " << expected;
  std::printf("linear roll decay: T = %.4f s (analytic %.4f), decrement %.5f (analytic %.5f)\n",
              T, Td, delta, expected);
}
