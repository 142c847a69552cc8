// Holding the ship as a towing tank does (issue 23 item 1; shipsim/station_keeping.hpp): the soft
// horizontal restraint of [station_keeping] and the blocked degrees of freedom of
// ship.blocked_dofs. Every reference value is derived here from closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>

#include "in_process_run.hpp"
#include "inprocess.hpp"
#include "constant_forces.hpp"
#include "shipsim/config.hpp"
#include "shipsim/hull_model.hpp"
#include "shipsim/integrator.hpp"
#include "shipsim/ship_dynamics.hpp"
#include "shipsim/simulation.hpp"
#include "shipsim/station_keeping.hpp"

using namespace shipsim;

namespace {

const std::string kBeamSea = std::string(SHIPSIM_SOURCE_DIR) + "/scenarios/beam_sea.ini";
constexpr double kTwoPi = 2 * kPi;

// The beam sea of scenarios/beam_sea.ini at zero speed, rudder amidships.
std::vector<std::string> at_zero_speed(std::vector<std::string> more = {}) {
  std::vector<std::string> o = {"initial.speed_mps=0", "autopilot.law=fixed",
                                "autopilot.rudder_deg=0", "integrator.t_end=140"};
  o.insert(o.end(), more.begin(), more.end());
  return o;
}

std::vector<StateSample> run(const Config& c) {
  RunResult r;
  auto states = shipsim::testing::run_in_process(c, &r);
  EXPECT_EQ(r.exit_code, 0) << r.error;
  return states;
}

// Means of the offsets x - x0, y - y0 and wrap(psi - psi0) over the states.
Eigen::Vector3d mean_offsets(const std::vector<StateSample>& s) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& st : s) {
    sum += Eigen::Vector3d(st.y(idx::x) - s[0].y(idx::x), st.y(idx::y) - s[0].y(idx::y),
                           wrap_angle(st.y(idx::psi) - s[0].y(idx::psi)));
  }
  return sum / static_cast<double>(s.size());
}

// Blocked DOFs against a hand-made reduced solve: a ship with every added-mass coupling filled.
using test_forces::ConstantForces;

HullProperties coupled_ship() {
  HullProperties p;
  p.mass = 1e6;
  p.inertia = Eigen::Vector3d(1e8, 5e9, 5e9).asDiagonal();
  Matrix6 a;
  // A symmetric, diagonally dominant added mass with every off-diagonal term non-zero.
  Vector6 d;
  d << 5e4, 8e5, 1e6, 2e7, 3e9, 2e9;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) a(i, j) = i == j ? d(i) : 0.05 * std::sqrt(d(i) * d(j)) * (1 + i + j);
  p.added_mass = a;
  return p;
}

}  // namespace

// The reduced system: a_b = 0 exactly and M_ff a_f = tau_f, not the full solve with rows zeroed
// (the coupling added mass of a blocked DOF must not leak into the free ones).
TEST(BlockedDofs, SolveTheReducedSystem) {
  const HullProperties p = coupled_ship();
  ConstantForces f;
  f.tau << 1e4, -2e4, 3e4, 5e5, -4e6, 2e6;
  ShipDynamics dyn(p, f);
  std::array<bool, 6> blocked{};
  blocked[3] = true;  // roll
  blocked[0] = true;  // surge
  dyn.set_blocked_dofs(blocked);
  ode::Mat Y = ode::Mat::Zero(kStateSize, 1), F(kStateSize, 1);
  const double t = 0;
  dyn.rhs(1, &t, Y, F);
  const Matrix6 M = p.rigid_body_mass() + p.added_mass;
  const int free_idx[4] = {1, 2, 4, 5};
  Eigen::Matrix4d Mff;
  Eigen::Vector4d tf;
  for (int i = 0; i < 4; ++i) {
    tf(i) = f.tau(free_idx[i]);
    for (int j = 0; j < 4; ++j) Mff(i, j) = M(free_idx[i], free_idx[j]);
  }
  const Eigen::Vector4d af = Mff.fullPivLu().solve(tf);
  EXPECT_EQ(F(idx::u, 0), 0.0);
  EXPECT_EQ(F(idx::p, 0), 0.0);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(F(idx::nu + free_idx[i], 0), af(i), 1e-12 * std::abs(af(i)) + 1e-18) << i;
  }
  // The naive answer (full solve, blocked rows zeroed) differs: the test can tell them apart.
  const Vector6 full = M.lu().solve(f.tau);
  EXPECT_GT(std::abs(full(idx::v - idx::nu) - af(0)), 1e-3 * std::abs(af(0)));
  // The lagged-rhs form iterates the same reduced system (Jacobi on M_ff).
  ShipDynamics lag(p, f);
  lag.set_blocked_dofs(blocked);
  lag.set_added_mass_form(ShipDynamics::AddedMassForm::kLaggedRhs);
  for (int k = 0; k < 200; ++k) lag.rhs(1, &t, Y, F);
  EXPECT_EQ(F(idx::u, 0), 0.0);
  EXPECT_EQ(F(idx::p, 0), 0.0);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(F(idx::nu + free_idx[i], 0), af(i), 1e-9 * std::abs(af(i))) << i;
  }
}

// (a) Calm water, the ship displaced 1 m to starboard from the restraint's anchor: it oscillates
// at the restraint's period and decays at its damping ratio.
TEST(StationKeeping, CalmWaterSwayOscillatesAtTheRestraintPeriod) {
  const double Tx = 40, Ty = 30, Tpsi = 60, zeta = 0.05;
  const Config c = Config::load(
      kBeamSea, at_zero_speed({"wave.type=none", "ship.crossflow_drag_coefficient=0",
                               "integrator.t_end=150"}));
  hull::HullModel model(c);
  model.set_wave_field(wave::from_config(c));
  InProcessForces forces(model);
  const HullProperties& p = model.properties();
  ShipDynamics dyn(p, forces);
  StationKeeping sk;
  sk.on = true;
  sk.period = {Tx, Ty, Tpsi};
  sk.zeta = {zeta, zeta, zeta};
  const Restraint r = Restraint::make(sk, p, 0, 0, 0);
  dyn.set_restraint(r);
  ode::Vec y0 = initial_state(c, p);
  y0(idx::y) = 1.0;  // displaced 1 m from the anchor (0, 0)
  auto integ = ode::make_integrator("rk4");
  integ->set_fixed_step(0.05);
  integ->initialize(dyn, 0, y0);
  std::vector<double> t, y;
  for (int k = 0; k <= 1500; ++k) {
    if (k > 0) {
      ASSERT_TRUE(integ->advance_to(0.1 * k));
    }
    t.push_back(integ->time());
    y.push_back(integ->state()(idx::y));
  }
  // Zero crossings (linear interpolation) and the peaks between them.
  std::vector<double> zc, peaks;
  double peak = 0;
  for (std::size_t i = 1; i < y.size(); ++i) {
    peak = std::max(peak, std::abs(y[i]));
    if ((y[i - 1] > 0) != (y[i] > 0)) {
      zc.push_back(t[i - 1] + (t[i] - t[i - 1]) * y[i - 1] / (y[i - 1] - y[i]));
      peaks.push_back(peak);
      peak = 0;
    }
  }
  ASSERT_GE(zc.size(), 8u);
  const double T_meas = 2 * (zc.back() - zc.front()) / static_cast<double>(zc.size() - 1);

  // The expected period. The mode mass of y is m + A22 (heading 0), so k_y (m + A22) gives Ty;
  // the added mass couples sway to roll (A24, with the hydrostatic roll stiffness m g GM) and to
  // yaw (A26, with the yaw restraint), which moves the sway mode's frequency: the undamped
  // 3-DOF system (sway, roll, yaw) M q'' + K q = 0 says by how much, and the restraint's damping
  // lengthens the period by 1/sqrt(1 - zeta^2).
  const Matrix6 M = p.rigid_body_mass() + p.added_mass;
  const int dofs[3] = {1, 3, 5};
  Eigen::Matrix3d M3, K3 = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M3(i, j) = M(dofs[i], dofs[j]);
  EXPECT_DOUBLE_EQ(r.mass(1), M(1, 1));
  EXPECT_NEAR(r.k(1), M(1, 1) * std::pow(kTwoPi / Ty, 2), 1e-9 * r.k(1));
  K3(0, 0) = r.k(1);
  K3(1, 1) = p.mass * 9.81 * p.gm;
  K3(2, 2) = r.k(2);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d> es(K3, M3);
  double w2 = 0, best = 1e300;
  for (int i = 0; i < 3; ++i) {
    const double e = es.eigenvalues()(i);
    if (std::abs(e - r.k(1) / M(1, 1)) < best) {
      best = std::abs(e - r.k(1) / M(1, 1));
      w2 = e;
    }
  }
  const double T_coupled = kTwoPi / std::sqrt(w2) / std::sqrt(1 - zeta * zeta);
  // First order in the couplings: the relative shift of the sway period is at most
  // eps = sum_j (M2j^2 / (M22 Mjj)) |w_y^2 / (w_j^2 - w_y^2)| / 2, plus zeta^2 / 2 for the damping.
  const double wy2 = r.k(1) / M(1, 1);
  const double w4 = K3(1, 1) / M(3, 3), w6 = r.k(2) / M(5, 5);
  const double eps = 0.5 * (M(1, 3) * M(1, 3) / (M(1, 1) * M(3, 3)) * std::abs(wy2 / (w4 - wy2)) +
                            M(1, 5) * M(1, 5) / (M(1, 1) * M(5, 5)) * std::abs(wy2 / (w6 - wy2))) +
                     0.5 * zeta * zeta;
  std::printf("sway period: measured %.4f s, restraint Ty %.4f s, coupled 3-DOF %.4f s, "
              "coupling bound %.2e\n", T_meas, Ty, T_coupled, eps);
  // The nonlinear hull (roll restoring beyond GM, the hull forces of the motion) and the zero
  // crossings at 0.1 s output: 0.2 % of the coupled prediction.
  EXPECT_NEAR(T_meas, T_coupled, 2e-3 * T_coupled);
  EXPECT_LE(std::abs(T_meas / Ty - 1), 2 * eps + 2e-3);

  // Decay: successive half-cycle peaks fall by exp(-zeta w T/2) = exp(-pi zeta / sqrt(1 - z^2));
  // the hull adds a little damping of its own (heave/roll radiation, the rudder), never less.
  std::vector<double> z_meas;
  for (std::size_t i = 2; i + 1 < peaks.size(); ++i) {
    const double d = std::log(peaks[i] / peaks[i + 1]);  // per half cycle
    z_meas.push_back(d / std::sqrt(kPi * kPi + d * d));
  }
  double zm = 0;
  for (double z : z_meas) zm += z;
  zm /= static_cast<double>(z_meas.size());
  std::printf("sway damping ratio: measured %.4f, restraint %.4f\n", zm, zeta);
  EXPECT_GT(zm, 0.9 * zeta);
  EXPECT_LT(zm, 1.2 * zeta);
}

// (b) The beam sea of beam_sea.ini at zero speed, rudder amidships: free (today), the ship turns
// away from beam-on; held, the mean heading stays within 2 deg and the mean offset within the
// largest mean drift force a regular wave can exert over the length, full reflection
// (1/2 rho g zeta_a^2 per metre; Longuet-Higgins), over the restraint's stiffness.
TEST(StationKeeping, HoldsTheShipBeamOnInABeamSea) {
  const std::vector<std::string> restraint = {"station_keeping.period_s=30,30,30",
                                              "station_keeping.damping_ratio=0.2,0.2,0.2"};
  const Config held_cfg = Config::load(kBeamSea, at_zero_speed(restraint));
  const auto held = run(held_cfg);
  const auto free = run(Config::load(kBeamSea, at_zero_speed()));
  ASSERT_GT(held.size(), 1000u);
  ASSERT_GT(free.size(), 1000u);
  const Eigen::Vector3d m_held = mean_offsets(held), m_free = mean_offsets(free);
  double max_free = 0;
  for (const auto& s : free) max_free = std::max(max_free, std::abs(wrap_angle(s.y(idx::psi))));
  std::printf("mean offsets over 140 s: held x %.3f y %.3f m heading %.3f deg; free x %.3f y %.3f m "
              "heading %.3f deg (max |heading| %.1f deg)\n",
              m_held(0), m_held(1), rad2deg(m_held(2)), m_free(0), m_free(1), rad2deg(m_free(2)),
              rad2deg(max_free));
  EXPECT_LT(std::abs(rad2deg(m_held(2))), 2.0);
  EXPECT_GT(std::abs(rad2deg(m_free(2))), 2.0);  // today's drift: not held

  hull::HullModel model(held_cfg);
  const HullProperties& p = model.properties();
  const Restraint r =
      Restraint::make(StationKeeping::from_config(held_cfg), p, 0, 0, 0);
  const double zeta_a = 0.5 * held_cfg.number("wave.height_m");
  const double f_max = 0.5 * 1025.0 * 9.81 * zeta_a * zeta_a * p.lpp;
  std::printf("drift bound: %.0f N over k_y %.0f N/m = %.3f m\n", f_max, r.k(1), f_max / r.k(1));
  EXPECT_LT(std::abs(m_held(1)), f_max / r.k(1));
  EXPECT_LT(std::abs(m_held(0)), f_max / r.k(0));
}

// (c) Blocked roll: roll stays exactly at its initial value, heave still moves; all six blocked:
// nothing moves.
TEST(BlockedDofs, RollHeldHeaveFree) {
  const auto s = run(Config::load(kBeamSea, at_zero_speed({"ship.blocked_dofs=roll"})));
  ASSERT_GT(s.size(), 1000u);
  double zmin = 1e300, zmax = -1e300;
  for (const auto& st : s) {
    ASSERT_EQ(st.y(idx::phi), s[0].y(idx::phi)) << st.t;
    ASSERT_EQ(st.y(idx::p), 0.0) << st.t;
    zmin = std::min(zmin, st.y(idx::z));
    zmax = std::max(zmax, st.y(idx::z));
  }
  // A 1 m wave of 85 m on a 34 m ship: heave of the order of the wave amplitude; at least a tenth.
  EXPECT_GT(zmax - zmin, 0.1);
}

TEST(BlockedDofs, AllSixBlockedNothingMoves) {
  const auto s = run(Config::load(
      kBeamSea, at_zero_speed({"ship.blocked_dofs=surge, sway,heave,roll,pitch,yaw"})));
  ASSERT_GT(s.size(), 1000u);
  for (const auto& st : s) {
    for (int i = 0; i < 12; ++i) ASSERT_EQ(st.y(i), s[0].y(i)) << "row " << i << " t " << st.t;
  }
}

// Absent keys: the dynamics are untouched (the trajectory tests elsewhere pin the numbers); the
// parsed settings say so.
TEST(StationKeeping, AbsentMeansFree) {
  const RunSettings s = RunSettings::from_config(Config::load(kBeamSea, {}));
  EXPECT_FALSE(s.station_keeping.on);
  for (bool b : s.blocked_dofs) EXPECT_FALSE(b);
}

// Settings the schema cannot check alone: one line naming the key.
TEST(StationKeeping, InconsistentSettingsNameTheKey) {
  const auto error_of = [](const std::vector<std::string>& sets) -> std::string {
    try {
      (void)RunSettings::from_config(Config::load(kBeamSea, sets));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  const std::string a = error_of({"station_keeping.damping_ratio=0.1,0.1,0.1"});
  EXPECT_NE(a.find("station_keeping.damping_ratio"), std::string::npos) << a;
  EXPECT_NE(a.find("needs station_keeping.period_s"), std::string::npos) << a;
  const std::string b = error_of({"ship.blocked_dofs=surge"});  // beam_sea.ini runs at 4 m/s
  EXPECT_NE(b.find("ship.blocked_dofs"), std::string::npos) << b;
  EXPECT_NE(b.find("initial.speed_mps = 0"), std::string::npos) << b;
  const std::string c = error_of({"ship.blocked_dofs=roll", "initial.roll_rate_degps=2"});
  EXPECT_NE(c.find("initial.roll_rate_degps = 0"), std::string::npos) << c;
  for (const auto& e : {a, b, c}) EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  EXPECT_EQ(error_of({"ship.blocked_dofs=surge", "initial.speed_mps=0"}), "");
}
