// A ship from an STL mesh with the user's loading and coefficients, in the simulation (in process):
// rest at the computed equilibrium, B under G with free trim, a roll decay against the closed forms
// of the user's inertia, added mass, restoring and damping, and no hidden damping at zero speed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "hull_properties_message.hpp"
#include "shipsim/mesh_hull.hpp"
#include "shipsim/stl_reader.hpp"

#include "inprocess.hpp"
#include "shipsim/config.hpp"
#include "shipsim/hull_model.hpp"
#include "shipsim/simulation.hpp"

using namespace shipsim;

namespace {

const std::string kScenario = std::string(SHIPSIM_SOURCE_DIR) + "/scenarios/modified_wigley_stl.ini";

struct Ship {
  explicit Ship(const std::vector<std::string>& sets)
      : config(Config::load(kScenario, sets)),
        model(config),
        forces(model),
        dynamics(model.properties(), forces) {
    model.set_wave_field(wave::from_config(config));
  }
  // rk4 at h, the rudder amidships; `sample` sees the state every `dt`.
  template <class F>
  ode::Vec run(double T, double h, double dt, F&& sample) {
    auto integ = ode::make_integrator("rk4");
    integ->set_fixed_step(h);
    dynamics.set_rudder_command(0.0);
    integ->initialize(dynamics, 0.0, initial_state(config, model.properties()));
    const int n = static_cast<int>(std::lround(T / dt));
    for (int k = 1; k <= n; ++k) {
      integ->advance_to(k * dt);
      sample(k * dt, integ->state());
    }
    return integ->state();
  }
  Config config;
  hull::HullModel model;
  InProcessForces forces;
  ShipDynamics dynamics;
};

}  // namespace

TEST(MeshShip, FloatsAtRestAtTheEquilibriumOfItsMassAndG) {
  Ship ship({"wave.type=none"});
  const ode::Vec y0 = initial_state(ship.config, ship.model.properties());
  double drift = 0, turn = 0;
  ship.run(60.0, 0.01, 0.5, [&](double, const ode::Vec& y) {
    drift = std::max(drift, (y.segment<3>(idx::x) - y0.segment<3>(idx::x)).norm());
    for (int i : {idx::phi, idx::theta, idx::psi}) turn = std::max(turn, std::abs(y(i) - y0(i)));
  });
  EXPECT_LT(drift, 1e-6);
  EXPECT_LT(turn, 1e-6);
  // The mass is the user's, not rho times a volume at a guessed draft.
  EXPECT_NEAR(ship.model.properties().mass / 43.10, 1.0, 1e-9);
}

TEST(MeshShip, FreeTrimPutsBUnderG) {
  // G moved 0.1 m forward of midship: the ship trims by the head until B is under G.
  Ship ship({"wave.type=none", "ship.cog_mesh_m=1.1,0,0.1015"});
  auto& h = ship.model.hydrostatics();
  const hull::Equilibrium e = h.equilibrium();
  const hull::Particulars p = h.particulars();
  EXPECT_GT(std::abs(e.theta), 1e-3);  // a real trim, so the check means something
  EXPECT_NEAR(p.lcb_m, h.cg().x(), 1e-9);
  EXPECT_NEAR(h.cg().x(), 1.1, 1e-12);
}

TEST(MeshShip, RollDecayHasTheUsersPeriodAndDecrement) {
  // I44 = m kxx^2 with kxx = 0.075 m; a44, b4, c4 from the keys. Undamped natural period
  // T = 2 pi sqrt((I44 + a44) / (rho g V GM)) (rho g V = m g). The damping of b4 (2 zeta = 0.03 of
  // critical) lengthens it by 1/sqrt(1 - zeta^2) - 1 = 1e-4 only.
  // Decrement per cycle by equal energy dissipated (Froude's extinction): with roll amplitude
  // phi_a over the cycle and omega the natural frequency,
  //   delta_phi = pi b4 / ((I44 + a44) omega) phi_a + (8/3) c4 / (I44 + a44) phi_a^2.
  const double a44 = 0.05, b4 = 0.05, c4 = 0.25;
  Ship ship({"wave.type=none", "initial.roll_deg=2", "ship.added_mass=5,20,30,0.05,0.5,0.5",
             "ship.damping_linear=1,2,20,0.05,0.5,0.5", "ship.damping_quadratic=0,0,0,0.25,0,0"});
  const auto& p = ship.model.properties();
  const double I = p.inertia(0, 0) + a44;
  const double C = p.mass * wave::kGravity * p.gm;
  const double omega = std::sqrt(C / I), period = 2 * kPi / omega;
  std::vector<double> t_up;                 // upward zero crossings of roll
  std::vector<std::pair<double, double>> peaks;  // (t, phi) of positive maxima
  double t1 = 0, phi1 = deg2rad(2), phi0 = phi1;
  double prev_t = 0, prev_phi = deg2rad(2);
  ship.run(6 * period, 0.002, 0.002, [&](double t, const ode::Vec& y) {
    const double phi = y(idx::phi);
    if (prev_phi < 0 && phi >= 0) t_up.push_back(prev_t + (t - prev_t) * -prev_phi / (phi - prev_phi));
    if (phi1 > phi0 && phi1 >= phi && phi1 > 0) {
      // Parabola through the three samples around the maximum.
      const double den = phi0 - 2 * phi1 + phi;
      const double s = 0.5 * (phi0 - phi) / den;
      peaks.emplace_back(t1 + s * (t - t1), phi1 - 0.25 * (phi0 - phi) * s);
    }
    phi0 = phi1;
    phi1 = phi;
    t1 = t;
    prev_t = t;
    prev_phi = phi;
  });
  ASSERT_GE(t_up.size(), 4u);
  const double measured = (t_up.back() - t_up.front()) / static_cast<double>(t_up.size() - 1);
  EXPECT_NEAR(measured / period, 1.0, 0.01) << "measured " << measured << " s, formula " << period;
  ASSERT_GE(peaks.size(), 3u);
  for (std::size_t k = 0; k + 1 < peaks.size(); ++k) {
    const double a = peaks[k].second, b = peaks[k + 1].second, mean = 0.5 * (a + b);
    const double predicted = kPi * b4 / (I * omega) * mean + 8.0 / 3.0 * c4 / I * mean * mean;
    // The energy balance is first order in the decrement (here 15 % a cycle): 3 % covers it.
    EXPECT_NEAR((a - b) / predicted, 1.0, 0.03) << "cycle " << k;
  }
}

TEST(MeshShip, UserDampingAtZeroSpeedIsTheOnlyDamping) {
  // Clarke's derivatives act through U = hypot(u, v) and the cross-flow drag on v: with the
  // user's damping and the ship at zero speed they must not act (nor the resistance).
  Ship ship({"wave.type=none", "ship.damping_linear=1,2,3,4,5,6",
             "ship.damping_quadratic=0.1,0.2,0.3,0.4,0.5,0.6"});
  StateVector y = initial_state(ship.config, ship.model.properties());
  Vector6 nu;
  nu << 0.05, 0.1, -0.02, 0.3, -0.1, 0.2;
  y.segment<6>(idx::nu) = nu;
  hull::Breakdown b;
  ship.model.force(0.0, y, &b);
  const Vector6 b1 = (Vector6() << 1, 2, 3, 4, 5, 6).finished();
  const Vector6 c1 = (Vector6() << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6).finished();
  const Vector6 want = -(b1.array() * nu.array() + c1.array() * nu.array() * nu.array().abs()).matrix();
  EXPECT_LT((b[hull::kDamping] - want).norm(), 1e-12);
  EXPECT_EQ(b[hull::kManoeuvring].norm(), 0.0);
  EXPECT_EQ(b[hull::kPropulsion].norm(), 0.0);
  EXPECT_EQ(b[hull::kRudder].norm(), 0.0);  // a mesh hull has no rudder unless set
}

TEST(MeshShip, BothFormsOfOneThingAreAnError) {
  for (const char* set : {"ship.draft_m=0.12", "ship.kg_m=0.1", "ship.kxx_over_b=0.3",
                          "ship.roll_damping_ratio=0.1"}) {
    std::vector<std::string> sets = {set};
    if (std::string(set).rfind("ship.roll", 0) == 0) sets.push_back("ship.damping_linear=0,0,0,1,0,0");
    try {
      hull::HullModel m(Config::load(kScenario, sets));
      ADD_FAILURE() << set << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("not both"), std::string::npos) << e.what();
    }
  }
}

TEST(MeshShip, ABoxWrittenAsStlMovesAsTheBuiltInBoxInARegularWave) {
  // The same loading and the user's coefficients (so strip theory, whose sections the STL hull
  // cuts from its mesh with other points than the built-in's, is not compared). They can differ
  // by the summation order of the pressure integral (welded, renumbered vertices; the general-mesh
  // path instead of the ring layout), the zero-area facets the reader drops, and the rudder: the
  // mesh hull's has no position from a hull file (at zero speed it sees only the sway velocity).
  // Measured: 4.7e-4 of the largest translation and 1.5 % of the largest angle (roll is small
  // here: the diffraction moment nearly cancels the Froude-Krylov one). With the two rudders at
  // one height (checked by moving the mesh hull's) it drops to 5e-5 and 2e-3: the rest is the
  // cut sections' end stations, 1e-4 L inside the mesh, in the diffraction's station table.
  const std::string stl = ::testing::TempDir() + "/box_motion.stl";
  {
    std::vector<Eigen::Vector3d> v;
    std::vector<std::array<int, 3>> t;
    hull::hull_surface(hull::load_hull("box:L=40,B=8,D=4", ".", 41, 16), v, t);
    std::ofstream(stl, std::ios::binary) << hull::write_stl_ascii(v, t, "box");
  }
  auto sets = [&](const std::string& hull_spec) {
    return std::vector<std::string>{
        "ship.hull=" + hull_spec, "ship.mass_kg=", "ship.cog_mesh_m=", "ship.radii_of_gyration_m=",
        "ship.draft_m=2", "ship.kg_m=2.5", "ship.kxx_over_b=0.4", "ship.kyy_over_l=0.25",
        "ship.kzz_over_l=0.25", "wave.height_m=1", "wave.period_s=8", "wave.ramp_s=8",
        "ship.added_mass=1e4,2e5,3e5,2e6,5e7,5e7",
        "ship.damping_linear=1e3,5e4,2e5,1e6,2e7,2e7", "ship.damping_quadratic=0,0,0,5e5,0,0",
        "rudder.area_m2=0.8", "rudder.span_m=1.6"};
  };
  Ship a(sets("box:L=40,B=8,D=4")), b(sets(stl));
  ASSERT_NEAR(a.model.properties().mass, b.model.properties().mass, 1e-9 * a.model.properties().mass);
  std::vector<ode::Vec> ya;
  a.run(20.0, 0.05, 0.5, [&](double, const ode::Vec& y) { ya.push_back(y); });
  std::size_t k = 0;
  double worst_lin = 0, worst_ang = 0, scale_lin = 0, scale_ang = 0;
  b.run(20.0, 0.05, 0.5, [&](double, const ode::Vec& y) {
    const ode::Vec& r = ya[k++];
    for (int i : {idx::x, idx::y, idx::z}) {
      worst_lin = std::max(worst_lin, std::abs(y(i) - r(i)));
      scale_lin = std::max(scale_lin, std::abs(r(i) - ya.front()(i)));
    }
    for (int i : {idx::phi, idx::theta, idx::psi}) {
      worst_ang = std::max(worst_ang, std::abs(y(i) - r(i)));
      scale_ang = std::max(scale_ang, std::abs(r(i)));
    }
  });
  std::printf("motion: worst %.3g m of %.3g m, %.3g rad of %.3g rad\n", worst_lin, scale_lin,
              worst_ang, scale_ang);
  EXPECT_GT(scale_ang, 1e-3);  // it moved
  EXPECT_LT(worst_lin, 1e-3 * scale_lin);
  EXPECT_LT(worst_ang, 2e-2 * scale_ang);
}

TEST(MeshShip, HullPropertiesCarryTheMeshVolumeBoxAndFacets) {
  Ship ship({"wave.type=none"});
  const HullProperties& p = ship.model.properties();
  const hull::MeshSurface& s = *ship.model.hydrostatics().geometry().surface;
  EXPECT_NEAR(p.mesh_volume / s.volume_m3, 1.0, 1e-12);  // the mesh as read, closed
  EXPECT_NEAR(p.mesh_min.x(), 0.0, 1e-9);
  EXPECT_NEAR(p.mesh_max.x(), 2.0, 1e-6);
  EXPECT_NEAR(p.mesh_max.y(), 0.15, 1e-6);
  EXPECT_NEAR(p.mesh_max.z(), 0.2, 1e-6);
  EXPECT_EQ(p.mesh_facets_in_file, s.facets_in_file);
  EXPECT_GT(p.mesh_facets_in_file, p.num_panels);  // zero-area facets dropped
  // Over the wire and back.
  HullProperties q;
  ASSERT_TRUE(from_message(to_message(p, 1), q));
  EXPECT_EQ(q.mesh_volume, p.mesh_volume);
  EXPECT_EQ(q.mesh_min, p.mesh_min);
  EXPECT_EQ(q.mesh_max, p.mesh_max);
  EXPECT_EQ(q.mesh_facets_in_file, p.mesh_facets_in_file);
}
