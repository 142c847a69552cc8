// Method auto's switches reach SHIPSIM_SOLVER_STATS (the message both transports publish and log).
#include <gtest/gtest.h>

#include "message_recorder.hpp"
#include "test_problems.hpp"

using namespace shipsim;

TEST(AutoSwitchingMessage, SolverStatsCarryTheSwitches) {
  auto p = ode::make_problem("stiffness-pulse");
  auto integ = ode::make_integrator("auto");
  integ->set_fixed_step(0.01);
  integ->initialize(*p, 0.0, p->initial_state());
  std::vector<solver_stats_t> got;
  MessageRecorder rec(
      [&](const std::string& ch, const std::vector<std::uint8_t>& buf) {
        ASSERT_EQ(ch, channel::kSolverStats);
        solver_stats_t m{};
        ASSERT_GT(m.decode(buf.data(), 0, static_cast<int>(buf.size())), 0);
        got.push_back(m);
      },
      "in-process", 0);
  rec.set_method("auto");
  for (int k = 1; k <= 10; ++k) {
    integ->advance_to(1.0 * k);
    IntervalStats st;
    st.seq = k;
    st.t = integ->time();
    st.stats = &integ->stats();
    rec.stats(st);
  }
  ASSERT_EQ(got.size(), 10u);
  // t = 1, 2, 3: explicit, no switch yet; 4, 5, 6: implicit since t ~ 3.06; 7 ...: back.
  EXPECT_EQ(got[0].method_active, 0);
  EXPECT_EQ(got[0].switches, 0);
  EXPECT_EQ(got[0].last_switch_to, -1);
  EXPECT_EQ(got[0].last_switch_t_s, -1.0);
  EXPECT_EQ(got[0].last_switch_test, "");
  EXPECT_EQ(got[3].method_active, 1);
  EXPECT_EQ(got[3].switches, 1);
  EXPECT_EQ(got[3].last_switch_to, 1);
  EXPECT_NEAR(got[3].last_switch_t_s, 3.06, 0.02);
  EXPECT_EQ(got[3].last_switch_test, "unstable-step");
  EXPECT_GT(got[3].implicit_steps, 0);
  EXPECT_EQ(got[9].method_active, 0);
  EXPECT_EQ(got[9].switches, 2);
  EXPECT_EQ(got[9].last_switch_to, 0);
  EXPECT_EQ(got[9].last_switch_test, "stability-margin");
  EXPECT_EQ(got[9].implicit_steps, integ->stats().implicit_steps);
  // Methods that do not switch say so.
  auto rk4 = ode::make_integrator("rk4");
  rk4->set_fixed_step(0.01);
  rk4->initialize(*p, 0.0, p->initial_state());
  rk4->advance_to(1.0);
  IntervalStats st;
  st.stats = &rk4->stats();
  rec.stats(st);
  EXPECT_EQ(got.back().method_active, -1);
  EXPECT_EQ(got.back().switches, 0);
}
