// The real-time pacing and lateness logic (integrator/realtime_pacer.cpp) on a fake clock: due
// times, sleeping, overruns measured against a fixed schedule, recovery, bad factors.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "shipsim/realtime_pacer.hpp"
#include "shipsim/simulation.hpp"

namespace {

using shipsim::RealtimePacer;
using Clock = RealtimePacer::Clock;
using std::chrono::duration;

// A wall clock that only moves when told to (work) or when the pacer sleeps.
struct FakeClock {
  Clock::time_point now{};
  std::vector<Clock::time_point> sleeps;
  void work(double seconds) { now += std::chrono::round<Clock::duration>(duration<double>(seconds)); }
  RealtimePacer::WallClock wall() {
    return {[this] { return now; },
            [this](Clock::time_point t) {
              sleeps.push_back(t);
              if (t > now) now = t;
            }};
  }
};

double since(Clock::time_point a, Clock::time_point b) { return duration<double>(b - a).count(); }

TEST(RealtimePacer, RefusesFactorsThatAreNotPositiveFinite) {
  FakeClock c;
  for (double f : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                   std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(RealtimePacer(f, c.wall()), std::invalid_argument) << f;
  }
  EXPECT_THROW(RealtimePacer(1.0, RealtimePacer::WallClock{}), std::invalid_argument);
}

TEST(RealtimePacer, InstantKIsDueAtW0PlusSimulatedTimeOverFactor) {
  FakeClock c;
  c.work(123.0);
  const Clock::time_point w0 = c.now;
  RealtimePacer p(4.0, c.wall());
  EXPECT_FALSE(p.started());
  EXPECT_THROW(static_cast<void>(p.due(1.0)), std::logic_error);
  p.start(10.0);  // t0 = 10 s is due now
  EXPECT_TRUE(p.started());
  EXPECT_EQ(p.due(10.0), w0);
  EXPECT_NEAR(since(w0, p.due(10.1)), 0.025, 1e-9);
  EXPECT_NEAR(since(w0, p.due(14.0)), 1.0, 1e-9);
  // Slower than real time too.
  RealtimePacer slow(0.5, c.wall());
  slow.start(0.0);
  EXPECT_NEAR(since(w0, slow.due(3.0)), 6.0, 1e-9);
}

TEST(RealtimePacer, SleepsUntilDueAndNotWhenAlreadyLate) {
  FakeClock c;
  RealtimePacer p(1.0, c.wall());
  const Clock::time_point w0 = c.now;
  p.start(0.0);
  c.work(0.03);
  p.sleep_until_due(0.1);
  ASSERT_EQ(c.sleeps.size(), 1u);
  EXPECT_NEAR(since(w0, c.sleeps[0]), 0.1, 1e-9);
  EXPECT_NEAR(since(w0, c.now), 0.1, 1e-9);
  c.work(0.25);             // now 0.35 s: instant 0.2 s is overdue
  p.sleep_until_due(0.2);   // no sleep
  EXPECT_EQ(c.sleeps.size(), 1u);
  EXPECT_NEAR(since(w0, c.now), 0.35, 1e-9);
}

TEST(RealtimePacer, ReportsEachLateIntervalWithItsLateness) {
  FakeClock c;
  RealtimePacer p(2.0, c.wall());  // 0.1 s of simulation is due every 0.05 s
  p.start(0.0);
  // Interval [0, 0.1]: 0.02 s of work, on time.
  c.work(0.02);
  EXPECT_EQ(p.finish_interval(0.1), 0.0);
  EXPECT_EQ(p.overruns(), 0);
  p.sleep_until_due(0.1);
  // Interval [0.1, 0.2]: 0.08 s of work, due at 0.1 s, ends at 0.13 s: 0.03 s late.
  c.work(0.08);
  EXPECT_NEAR(p.finish_interval(0.2), 0.03, 1e-9);
  EXPECT_EQ(p.overruns(), 1);
  EXPECT_NEAR(p.worst_overrun_s(), 0.03, 1e-9);
  EXPECT_NEAR(p.last_late_s(), 0.03, 1e-9);
  // Interval [0.2, 0.3] starts at once (no sleep: late), 0.01 s of work, ends at 0.14 s, due
  // 0.15 s: back on schedule, on time. Nothing was skipped.
  p.sleep_until_due(0.2);
  c.work(0.01);
  EXPECT_EQ(p.finish_interval(0.3), 0.0);
  // Interval [0.3, 0.4]: starts when due (0.15 s), 0.07 s of work, due 0.2 s: 0.02 s late.
  p.sleep_until_due(0.3);
  c.work(0.07);
  EXPECT_NEAR(p.finish_interval(0.4), 0.02, 1e-9);
  EXPECT_EQ(p.intervals(), 4);
  EXPECT_EQ(p.overruns(), 2);
  EXPECT_NEAR(p.worst_overrun_s(), 0.03, 1e-9);  // the largest, not the last
}

TEST(RealtimePacer, AMethodThatCannotKeepUpFallsBehindLinearly) {
  // Budget 0.01 s per interval (0.1 s at 10x), work 0.015 s: each interval ends 0.005 s later
  // than the one before relative to the schedule; simulated time stays exact.
  FakeClock c;
  RealtimePacer p(10.0, c.wall());
  const Clock::time_point w0 = c.now;
  p.start(0.0);
  const int n = 50;
  for (int k = 0; k < n; ++k) {
    const double tk = 0.1 * k, tn = 0.1 * (k + 1);
    p.sleep_until_due(tk);
    c.work(0.015);
    EXPECT_NEAR(p.finish_interval(tn), 0.005 * (k + 1), 1e-8) << k;
  }
  EXPECT_EQ(p.overruns(), n);
  EXPECT_NEAR(p.worst_overrun_s(), 0.005 * n, 1e-8);
  EXPECT_NEAR(since(w0, c.now), 0.015 * n, 1e-8);
  EXPECT_TRUE(c.sleeps.empty());
}

TEST(RealtimePacer, AMethodThatKeepsUpIsPacedToTheWallClock) {
  FakeClock c;
  RealtimePacer p(10.0, c.wall());
  const Clock::time_point w0 = c.now;
  p.start(0.0);
  for (int k = 0; k < 100; ++k) {
    p.sleep_until_due(0.1 * k);
    c.work(0.004);
    EXPECT_EQ(p.finish_interval(0.1 * (k + 1)), 0.0) << k;
  }
  p.sleep_until_due(10.0);
  EXPECT_EQ(p.overruns(), 0);
  EXPECT_EQ(p.worst_overrun_s(), 0.0);
  EXPECT_NEAR(since(w0, c.now), 1.0, 1e-8);  // 10 s simulated in 1 s
}

// The in-process transport answers at once: real time holds the answer to the state itself.
struct CountingRudder final : shipsim::RudderSource {
  int calls = 0;
  double command(const shipsim::StateSample& s) override {
    ++calls;
    return 0.01 * static_cast<double>(s.seq);
  }
};

TEST(RudderSource, InProcessLatestCommandIsTheAnswerToTheStateItself) {
  CountingRudder r;
  shipsim::StateSample s;
  s.seq = 7;
  const auto a = r.latest_command(s);
  EXPECT_EQ(a.seq, 7);
  EXPECT_DOUBLE_EQ(a.command, 0.07);
  EXPECT_EQ(r.calls, 1);
}

}  // namespace
