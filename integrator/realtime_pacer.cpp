#include "shipsim/realtime_pacer.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

namespace shipsim {

RealtimePacer::WallClock RealtimePacer::steady_wall_clock() {
  return {[] { return Clock::now(); }, [](Clock::time_point t) { std::this_thread::sleep_until(t); }};
}

RealtimePacer::RealtimePacer(double factor, WallClock clock)
    : factor_(factor), clock_(std::move(clock)) {
  if (!(factor > 0) || !std::isfinite(factor)) {
    throw std::invalid_argument("real-time factor must be a finite number > 0, not " +
                                std::to_string(factor));
  }
  if (!clock_.now || !clock_.sleep_until) throw std::invalid_argument("real-time pacer needs a clock");
}

void RealtimePacer::start(double t0) {
  t0_ = t0;
  w0_ = clock_.now();
  started_ = true;
}

RealtimePacer::Clock::time_point RealtimePacer::due(double t) const {
  if (!started_) throw std::logic_error("RealtimePacer::due before start");
  const std::chrono::duration<double> offset((t - t0_) / factor_);
  return w0_ + std::chrono::round<Clock::duration>(offset);
}

void RealtimePacer::sleep_until_due(double t) {
  const Clock::time_point d = due(t);
  if (clock_.now() < d) clock_.sleep_until(d);
}

double RealtimePacer::finish_interval(double t_next) {
  const Clock::time_point d = due(t_next);
  const Clock::time_point now = clock_.now();
  ++intervals_;
  last_late_s_ = now > d ? std::chrono::duration<double>(now - d).count() : 0.0;
  if (last_late_s_ > 0) {
    ++overruns_;
    if (last_late_s_ > worst_overrun_s_) worst_overrun_s_ = last_late_s_;
  }
  return last_late_s_;
}

}  // namespace shipsim
