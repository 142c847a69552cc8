// The heading laws of autopilot/: the PID integral against hand-computed values and on a Nomoto
// plant with a constant yaw disturbance (PD keeps the offset delta_bias / kp, PID removes it); the
// anti-windup variants on a plant whose rudder saturates; the zig-zag switching on a scripted
// heading history; the schedule of the fixed law; and the IMO 10/10 and 20/20 zig-zag overshoots of
// the whole ship, in process (the libraries shipsim-run hosts), with the steering gear's limits
// holding whatever the law commands.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "in_process_run.hpp"
#include "inprocess.hpp"
#include "shipsim/autopilot.hpp"
#include "shipsim/config.hpp"
#include "shipsim/hull_model.hpp"
#include "shipsim/simulation.hpp"

using namespace shipsim;
using namespace shipsim::autopilot;

namespace {

StateVector heading_state(double psi, double r = 0) {
  StateVector y = StateVector::Zero();
  y(idx::psi) = psi;
  y(idx::r) = r;
  return y;
}

Config defaults(const std::vector<std::string>& sets) { return Config::load("", sets); }

// A first-order Nomoto ship, T r' + r = K (delta + bias), psi' = r, with its own steering gear (a
// rudder that follows the command instantly but stops at +-limit), integrated by explicit Euler at
// 1 ms and sampled by the law every 0.1 s.
struct Nomoto {
  double K = 0.1, T = 10, bias = 0, limit = deg2rad(35);
  double psi = 0, r = 0;
  double run(HeadingLaw& law, double t_end, double* max_psi = nullptr) {
    double t = 0, delta = 0;
    for (int k = 0; t < t_end - 1e-12; ++k) {
      delta = std::clamp(law.command(t, heading_state(psi, r)), -limit, limit);
      for (int i = 0; i < 100; ++i) {
        const double rdot = (K * (delta + bias) - r) / T;
        psi += 1e-3 * r;
        r += 1e-3 * rdot;
      }
      t = 0.1 * (k + 1);
      if (max_psi) *max_psi = std::max(*max_psi, psi);
    }
    return psi;
  }
};

}  // namespace

TEST(Pid, IntegralOfAConstantErrorByTheRectangleRule) {
  PidAutopilot::Gains g;
  g.kp = 0;
  g.kd = 0;
  g.ki = 0.1;
  g.max_angle = 1.0;  // never reached here
  PidAutopilot pid(g, 0.0);
  // e = 0.2 rad held for 1 s, sampled every 0.1 s: q = -ki * 0.2 * 1.0 = -0.02 rad.
  double u = 0;
  for (int k = 0; k <= 10; ++k) u = pid.command(0.1 * k, heading_state(0.2));
  EXPECT_NEAR(u, -0.02, 1e-15);
  EXPECT_NEAR(pid.integral_term(), -0.02, 1e-15);
  // A repeated state (the integrator re-sent it) changes nothing.
  EXPECT_EQ(pid.command(1.0, heading_state(0.2)), u);
  EXPECT_NEAR(pid.integral_term(), -0.02, 1e-15);
  // The error reverses: after another 0.5 s at -0.2 rad the integral is -0.02 + 0.01.
  for (int k = 11; k <= 15; ++k) u = pid.command(0.1 * k, heading_state(-0.2));
  EXPECT_NEAR(pid.integral_term(), -0.01, 1e-15);
  // u = -kp e - kd r + q with kp = kd = 0.
  EXPECT_NEAR(u, -0.01, 1e-15);
}

TEST(Pid, WithoutIntegralGainIsThePdLaw) {
  PidAutopilot::Gains g;
  g.kp = 2.0;
  g.kd = 3.0;
  g.ki = 0.0;
  PidAutopilot pid(g, deg2rad(10));
  PdAutopilot pd(2.0, 3.0, deg2rad(10));
  for (int k = 0; k < 50; ++k) {
    const StateVector y = heading_state(0.3 * std::sin(0.2 * k), 0.05 * std::cos(0.3 * k));
    EXPECT_EQ(pid.command(0.1 * k, y), pd.command(0.1 * k, y));
  }
}

TEST(Pid, RemovesTheSteadyHeadingErrorThatPdLeaves) {
  // A constant yaw disturbance equal to 2 deg of rudder. PD settles where -kp e = -bias, i.e.
  // e = bias / kp = 2 deg / 2 = 1 deg; the PID's integral takes the bias and e -> 0.
  const double bias = deg2rad(2);
  Nomoto a;
  a.bias = bias;
  PdAutopilot pd(2.0, 20.0, 0.0);
  const double psi_pd = a.run(pd, 600);
  EXPECT_NEAR(psi_pd, bias / 2.0, 1e-6);

  Nomoto b;
  b.bias = bias;
  PidAutopilot::Gains g;
  g.kp = 2.0;
  g.kd = 20.0;
  g.ki = 0.05;
  PidAutopilot pid(g, 0.0);
  const double psi_pid = b.run(pid, 600);
  EXPECT_LT(std::abs(psi_pid), 1e-4);
  // The integral holds the rudder that cancels the disturbance.
  EXPECT_NEAR(pid.integral_term(), -bias, 1e-4);
}

TEST(Pid, AntiWindupLimitsTheOvershootOfASaturatedTurn) {
  // A 90 deg change of heading: the rudder sits on its 35 deg stop for most of the turn. Without
  // anti-windup the integral keeps growing meanwhile and the ship swings far past the new course.
  auto overshoot = [](PidAutopilot::AntiWindup aw, double* q_at_stop) {
    PidAutopilot::Gains g;
    g.kp = 2.0;
    g.kd = 20.0;
    g.ki = 0.05;
    g.max_angle = deg2rad(35);
    g.anti_windup = aw;
    g.tracking_time = 2.0;
    PidAutopilot pid(g, deg2rad(90));
    Nomoto ship;
    double max_psi = 0;
    ship.run(pid, 20, &max_psi);  // still on the stop at t = 20 s
    *q_at_stop = pid.integral_term();
    ship.run(pid, 400, &max_psi);
    return rad2deg(max_psi) - 90;
  };
  double q_off = 0, q_cond = 0, q_back = 0;
  const double off = overshoot(PidAutopilot::AntiWindup::kOff, &q_off);
  const double cond = overshoot(PidAutopilot::AntiWindup::kConditional, &q_cond);
  const double back = overshoot(PidAutopilot::AntiWindup::kBackCalculation, &q_back);
  // Windup: 20 s at 1.6 to 0.9 rad of error with ki = 0.05 gives an integral of more than 1 rad.
  EXPECT_GT(q_off, 1.0);
  // Conditional integration never integrates while the command is beyond the stop: the integral
  // is still zero after 20 s on it. Back-calculation drives the command back toward the stop, so
  // its integral runs against the excess (negative here) instead of growing with the error.
  EXPECT_EQ(q_cond, 0.0);
  EXPECT_LT(q_back, 0.0);
  std::printf("PID 90 deg turn overshoot: off %.2f, conditional %.2f, back-calculation %.2f deg\n", off, cond, back);
  // (These gains overshoot a 1 deg step by 22 % without saturation: the plain PID's own overshoot.)
  EXPECT_GT(off, 30.0);
  EXPECT_GT(off, 3 * std::max(cond, back));
  // Deterministic (the Nomoto model above, stepped at a fixed interval): measured conditional
  // 8.62, back-calculation 0.84 deg; the bounds leave room for rounding and a change of the
  // law's discretisation only. Without anti-windup it is 36 deg.
  EXPECT_GT(cond, 8.0);
  EXPECT_LT(cond, 9.2);
  EXPECT_GT(back, 0.5);
  EXPECT_LT(back, 1.2);
}

TEST(ZigZag, SwitchesOnAScriptedHeadingHistory) {
  // 10/10 starboard first, base course 30 deg, starting at t = 1 s.
  ZigZag z(deg2rad(10), deg2rad(10), true, 1.0, deg2rad(30));
  struct Step {
    double t, psi_deg, expect_deg;
  };
  const Step script[] = {
      {0.0, 30.0, 0},     // before the start: amidships
      {0.9, 35.0, 0},     // still before the start, whatever the heading
      {1.0, 30.0, 10},    // execute to starboard
      {5.0, 39.9, 10},    // below the threshold
      {6.0, 40.2, -10},   // +10.2 deg: reverse to port
      {7.0, 43.0, -10},   // the overshoot does not switch again
      {12.0, 21.0, -10},  // -9 deg: not yet
      {13.0, 19.0, 10},   // -11 deg: reverse to starboard
      {14.0, 15.0, 10},
      {20.0, 40.5, -10},  // +10.5 deg: port again
  };
  for (const Step& s : script) {
    EXPECT_EQ(z.command(s.t, heading_state(deg2rad(s.psi_deg))), deg2rad(s.expect_deg))
        << "at t = " << s.t;
  }
  EXPECT_EQ(z.reversals(), 3);
  // Port first with 20/5 and a base course across north (wrapping): 355 deg base.
  ZigZag p(deg2rad(20), deg2rad(5), false, 0.0, deg2rad(355));
  EXPECT_EQ(p.command(0, heading_state(deg2rad(355))), -deg2rad(20));
  EXPECT_EQ(p.command(1, heading_state(deg2rad(351))), -deg2rad(20));
  EXPECT_EQ(p.command(2, heading_state(deg2rad(349.9))), deg2rad(20));
  EXPECT_EQ(p.command(3, heading_state(deg2rad(0.1))), -deg2rad(20));  // +5.1 deg across north
  EXPECT_EQ(p.reversals(), 2);
}

TEST(ZigZag, OvershootsOfASyntheticHistory) {
  // psi - base = A sin(w t) with A = 14 deg, threshold 10 deg: reversals where sin = +-10/14; the
  // overshoot after each is A - 10 = 4 deg. The last half-wave is cut before its peak.
  const double A = deg2rad(14), w = 0.2, base = deg2rad(100);
  std::vector<double> t, psi;
  for (int k = 0; k <= 3800; ++k) {
    t.push_back(0.01 * k);
    psi.push_back(base + A * std::sin(w * 0.01 * k));
  }
  const double ts = std::asin(10.0 / 14.0) / w;
  const double pi = kPi;
  const std::vector<double> rev = {ts, pi / w + ts, 2 * pi / w + ts};  // the last at 35.0 s
  const auto os = zigzag_overshoots(t, psi, base, deg2rad(10), rev);
  ASSERT_EQ(os.size(), 2u);  // the peak after 35.6 s (at 39.3 s) is not in the 38 s history
  // (The 0.01 s sampling misses the exact peak by A (1 - cos(w dt / 2)) < 1e-5 deg.)
  EXPECT_NEAR(rad2deg(os[0]), 4.0, 1e-5);
  EXPECT_NEAR(rad2deg(os[1]), 4.0, 1e-5);
}

TEST(FixedRudder, PiecewiseConstantSchedule) {
  std::vector<FixedRudder::Step> s;
  ASSERT_EQ(parse_schedule("5:10, 20:-10,30:0", s), "");
  ASSERT_EQ(s.size(), 3u);
  FixedRudder f(deg2rad(2), s, 0.0);
  const StateVector y = StateVector::Zero();
  EXPECT_EQ(f.command(0, y), deg2rad(2));
  EXPECT_EQ(f.command(4.99, y), deg2rad(2));
  EXPECT_EQ(f.command(5, y), deg2rad(10));
  EXPECT_EQ(f.command(19.9, y), deg2rad(10));
  EXPECT_EQ(f.command(20, y), -deg2rad(10));
  EXPECT_EQ(f.command(100, y), 0.0);
  for (const char* bad : {"5", "5:", "5:10,4:0", "5:10,5:0", "-1:3", "0:91", "0:10,", "a:b"}) {
    EXPECT_NE(parse_schedule(bad, s), "") << bad;
  }
  // The same rules in the scenario schema: one line naming the key.
  try {
    defaults({"autopilot.law=fixed", "autopilot.rudder_schedule=10:5,3:0"});
    FAIL() << "accepted a decreasing schedule";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("autopilot.rudder_schedule = '10:5,3:0'"), std::string::npos)
        << e.what();
  }
  auto law = make_law(defaults({"autopilot.law=fixed", "autopilot.rudder_schedule=10:5"}));
  EXPECT_EQ(law->command(11, y), deg2rad(5));
}

TEST(MakeLaw, BuildsEachLawFromTheScenario) {
  EXPECT_EQ(make_law(defaults({}))->name(), "pd");
  EXPECT_EQ(make_law(defaults({"autopilot.law=pid"}))->name(), "pid");
  EXPECT_EQ(make_law(defaults({"autopilot.law=zigzag"}))->name(), "zigzag 10/10");
  EXPECT_EQ(make_law(defaults({"autopilot.law=zigzag", "autopilot.zigzag_rudder_deg=20"}))->name(),
            "zigzag 20/20");
  EXPECT_EQ(make_law(defaults({"autopilot.law=zigzag", "autopilot.zigzag_heading_deg=5"}))->name(),
            "zigzag 10/5");
  EXPECT_THROW(make_law(defaults({"autopilot.law=zigzag", "autopilot.zigzag_rudder_deg=40"})),
               ConfigError);  // beyond the default 35 deg steering gear
  EXPECT_THROW(defaults({"autopilot.law=pi"}), ConfigError);
  EXPECT_THROW(defaults({"autopilot.anti_windup=clamp"}), ConfigError);
}

namespace {

struct ZigZagTrial {
  std::vector<double> overshoots_deg;
  int reversals = 0;
  double max_rudder_deg = 0, max_rate_degps = 0;
  bool switched_on_threshold = true;
};

ZigZagTrial zigzag_trial(double angle_deg) {
  const std::string a = std::to_string(angle_deg);
  const Config config = Config::load(
      std::string(SHIPSIM_SOURCE_DIR) + "/scenarios/default.ini",
      {"wave.type=none", "autopilot.law=zigzag", "autopilot.zigzag_rudder_deg=" + a,
       "autopilot.zigzag_start_s=5", "integrator.t_end=300"});
  RunResult r;
  const std::vector<StateSample> states = shipsim::testing::run_in_process(config, &r);
  EXPECT_EQ(r.exit_code, 0) << r.error;
  ZigZagTrial out;
  std::vector<double> t, psi, reversal_times;
  const double z = deg2rad(angle_deg);
  for (std::size_t i = 0; i < states.size(); ++i) {
    const StateSample& s = states[i];
    t.push_back(s.t);
    psi.push_back(s.y(idx::psi));
    out.max_rudder_deg = std::max(out.max_rudder_deg, std::abs(rad2deg(s.y(idx::delta))));
    if (i > 0) {
      const double rate = (s.y(idx::delta) - states[i - 1].y(idx::delta)) / (s.t - states[i - 1].t);
      out.max_rate_degps = std::max(out.max_rate_degps, std::abs(rad2deg(rate)));
    }
    // The command held over (t_(i-1), t_i] was chosen at t_(i-1); the one chosen at t_i is the
    // next sample's rudder_cmd. A reversal at t_i: deviation at t_i beyond the threshold, at
    // t_(i-1) not.
    if (i + 1 < states.size() && i > 0 && s.t >= 5.0 &&
        states[i + 1].rudder_cmd * s.rudder_cmd < 0) {
      reversal_times.push_back(s.t);
      const double dev = wrap_angle(s.y(idx::psi)), prev = wrap_angle(states[i - 1].y(idx::psi));
      const double side = s.rudder_cmd > 0 ? 1 : -1;
      if (!(side * dev >= z && side * prev < z)) out.switched_on_threshold = false;
    }
  }
  out.reversals = static_cast<int>(reversal_times.size());
  for (double o : zigzag_overshoots(t, psi, 0.0, z, reversal_times)) {
    out.overshoots_deg.push_back(rad2deg(o));
  }
  return out;
}

}  // namespace

TEST(ZigZagShip, Imo10And20ManoeuvresInProcess) {
  const ZigZagTrial a = zigzag_trial(10), b = zigzag_trial(20);
  for (const ZigZagTrial* z : {&a, &b}) {
    EXPECT_GE(z->reversals, 4);
    EXPECT_TRUE(z->switched_on_threshold);
    ASSERT_GE(z->overshoots_deg.size(), 2u);
    // Each overshoot is positive (the ship keeps turning after the reversal: the steering gear
    // needs (2 x angle) / 5 deg/s to go across) and finite.
    for (double o : z->overshoots_deg) {
      EXPECT_GT(o, 0.5);
      EXPECT_LT(o, 40.0);
    }
    // The steering gear's limits held: 35 deg, 5 deg/s (sampled over 0.1 s).
    EXPECT_LE(z->max_rudder_deg, 35.0 + 1e-9);
    EXPECT_LE(z->max_rate_degps, 5.0 + 1e-6);
  }
  EXPECT_NEAR(a.max_rudder_deg, 10.0, 1e-6);
  EXPECT_NEAR(b.max_rudder_deg, 20.0, 1e-6);
  // The larger manoeuvre overshoots more, in degrees.
  EXPECT_GT(b.overshoots_deg[0], a.overshoots_deg[0]);
  // The measured overshoots (with the propeller, the hull's roll moment, the orbital velocity at
  // the rudder and the added mass at the instantaneous immersion of issue 12): 10/10 first
  // 4.14 deg, then 5.11-5.20; 20/20 first 10.29, then 11.05-11.40 (with the constant added mass:
  // 4.05, 5.08-5.14; 10.16, 11.06-11.32; before issue 12: 4.06, 5.24-5.28; 10.10, 10.69-11.14).
  // Their spread, measured by changing what should not matter: half the step
  // (h = 0.025 s) or higham-hall instead of rk4 change nothing in the third decimal, a finer mesh
  // (61 stations) 0.005 deg, except the last 10/10 overshoot, cut by t_end (0.09 deg); the bounds
  // sit about 0.1 deg outside (0.2 deg for the last ones).
  EXPECT_NEAR(a.overshoots_deg[0], 4.14, 0.1);
  for (std::size_t i = 1; i < a.overshoots_deg.size(); ++i) EXPECT_NEAR(a.overshoots_deg[i], 5.16, 0.2) << i;
  EXPECT_NEAR(b.overshoots_deg[0], 10.29, 0.1);
  for (std::size_t i = 1; i < b.overshoots_deg.size(); ++i) EXPECT_NEAR(b.overshoots_deg[i], 11.22, 0.4) << i;
  // IMO MSC.137(76), 5.4.2: 10/10 first overshoot at most 5 + (L/V)/2 deg for 10 s <= L/V < 30 s
  // (L/V = 34.5 m / 3 m/s = 11.5 s: 10.75 deg), the second at most 17.5 + 0.75 L/V (26.125 deg); 20/20 first at
  // most 25 deg. This ship meets them with a margin.
  const double l_over_v = 34.5 / 3.0;
  ASSERT_GE(l_over_v, 10.0);
  ASSERT_LT(l_over_v, 30.0);
  EXPECT_LE(a.overshoots_deg[0], 5 + l_over_v / 2);
  EXPECT_LE(a.overshoots_deg[1], 17.5 + 0.75 * l_over_v);
  EXPECT_LE(b.overshoots_deg[0], 25.0);
  std::printf("zigzag 10/10: %d reversals, overshoots", a.reversals);
  for (double o : a.overshoots_deg) std::printf(" %.2f", o);
  std::printf(" deg\nzigzag 20/20: %d reversals, overshoots", b.reversals);
  for (double o : b.overshoots_deg) std::printf(" %.2f", o);
  std::printf(" deg\n");
}

// autopilot.sample_s (issue 25 item 4): the autopilot's sample interval apart from the output
// interval. With it fixed, changing integrator.output_dt changes nothing at the common output
// times (a fixed-step method: the steps t0 + n h are the same); without it (today's behaviour,
// sample = output_dt) the same change moves the trajectory, which is what the key is for.
TEST(AutopilotSampleInterval, OutputDtNoLongerMovesTheTrajectory) {
  const std::string beam = std::string(SHIPSIM_SOURCE_DIR) + "/scenarios/beam_sea.ini";
  const auto states = [&](const std::vector<std::string>& sets) {
    std::vector<std::string> o = {"integrator.t_end=30", "integrator.method=rk4",
                                  "integrator.h=0.05"};
    o.insert(o.end(), sets.begin(), sets.end());
    RunResult r;
    auto s = shipsim::testing::run_in_process(Config::load(beam, o), &r);
    EXPECT_EQ(r.exit_code, 0) << r.error;
    return s;
  };
  // The state at t (a multiple of every output interval used here).
  const auto at = [](const std::vector<StateSample>& s, double t) {
    for (const auto& x : s) {
      if (std::abs(x.t - t) < 1e-9) return x.y;
    }
    ADD_FAILURE() << "no state at t = " << t;
    return StateVector(StateVector::Zero());
  };
  const auto a = states({"autopilot.sample_s=0.4", "integrator.output_dt=0.1"});
  const auto b = states({"autopilot.sample_s=0.4", "integrator.output_dt=0.2"});
  const auto c = states({"autopilot.sample_s=0.4", "integrator.output_dt=0.4"});
  ASSERT_EQ(a.size(), 301u);
  ASSERT_EQ(b.size(), 151u);
  ASSERT_EQ(c.size(), 76u);
  int moving = 0;
  for (int k = 0; k <= 75; ++k) {
    const double t = 0.4 * k;
    const StateVector ya = at(a, t), yb = at(b, t), yc = at(c, t);
    for (int i = 0; i < kStateSize; ++i) {
      ASSERT_EQ(ya(i), yb(i)) << "t " << t << " row " << i;
      ASSERT_EQ(ya(i), yc(i)) << "t " << t << " row " << i;
    }
    moving += ya(idx::delta) != 0;
  }
  EXPECT_GT(moving, 50);  // the autopilot is steering: the rudder is part of what is compared
  // Absent = output_dt, bit for bit; and today's coupling: output_dt 0.1 vs 0.4 differs.
  const auto d = states({"integrator.output_dt=0.4"});
  for (int k = 0; k <= 75; ++k) {
    const StateVector yc = at(c, 0.4 * k), yd = at(d, 0.4 * k);
    for (int i = 0; i < kStateSize; ++i) ASSERT_EQ(yc(i), yd(i)) << "t " << 0.4 * k << " row " << i;
  }
  const auto e = states({"integrator.output_dt=0.1"});
  EXPECT_NE(at(e, 30.0)(idx::psi), at(d, 30.0)(idx::psi));
}

TEST(AutopilotSampleInterval, MustBeAMultipleOfTheOutputInterval) {
  const auto error_of = [](const std::vector<std::string>& sets) -> std::string {
    try {
      (void)RunSettings::from_config(Config::load("", sets));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  for (const std::string v : {"0.15", "0.05", "0.25"}) {
    const std::string e = error_of({"autopilot.sample_s=" + v, "integrator.output_dt=0.1"});
    EXPECT_NE(e.find("autopilot.sample_s = '" + v + "'"), std::string::npos) << e;
    EXPECT_NE(e.find("whole multiple of integrator.output_dt = 0.1"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  EXPECT_NE(error_of({"autopilot.sample_s=-1"}).find("a number > 0"), std::string::npos);
  EXPECT_EQ(error_of({"autopilot.sample_s=0.3", "integrator.output_dt=0.1"}), "");
  EXPECT_EQ(RunSettings::from_config(Config::load("", {"autopilot.sample_s=0.3"})).control_every, 3);
}
