// Real-time pacing of the control instants (run.realtime_factor > 0): instant k, at simulated time
// t_k, is due at wall time w0 + (t_k - t0) / factor, w0 being the moment the run starts (the first
// rudder command in hand). The run sleeps until an instant is due; an interval whose computation
// ends after the next instant's due time has overrun, by that much (its lateness). The schedule is
// fixed: nothing is skipped and simulated time stays exact, so a run that cannot keep up falls
// further behind (and a late run that speeds up again is on time once it is back on schedule).
// No LCM; the clock is injectable for tests.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>

namespace shipsim {

class RealtimePacer {
 public:
  using Clock = std::chrono::steady_clock;
  // now() and sleep_until(t); the defaults are the steady clock and std::this_thread::sleep_until.
  struct WallClock {
    std::function<Clock::time_point()> now;
    std::function<void(Clock::time_point)> sleep_until;
  };
  static WallClock steady_wall_clock();

  // factor > 0: simulated seconds per wall second. Throws std::invalid_argument otherwise.
  explicit RealtimePacer(double factor, WallClock clock = steady_wall_clock());

  // Starts the schedule: simulated time t0 is due now.
  void start(double t0);
  bool started() const { return started_; }
  // Wall time at which simulated time t is due (start() first).
  Clock::time_point due(double t) const;
  // Sleeps until simulated time t is due; returns at once when it already is.
  void sleep_until_due(double t);
  // The computation of the interval ending at simulated time t_next has finished now: returns its
  // lateness (0 when on time, i.e. finished no later than t_next's due time) and counts it.
  double finish_interval(double t_next);

  double factor() const { return factor_; }
  std::int64_t intervals() const { return intervals_; }
  std::int64_t overruns() const { return overruns_; }
  double last_late_s() const { return last_late_s_; }
  double worst_overrun_s() const { return worst_overrun_s_; }

 private:
  double factor_;
  WallClock clock_;
  bool started_ = false;
  double t0_ = 0;
  Clock::time_point w0_{};
  std::int64_t intervals_ = 0, overruns_ = 0;
  double last_late_s_ = 0, worst_overrun_s_ = 0;
};

}  // namespace shipsim
