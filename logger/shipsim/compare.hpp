// Comparing two runs signal by signal (no LCM, no files): the paper's Table 1 measure, "the average
// of absolute difference percentages compared with" a reference solution, on a common time grid.
//
// Definition (docs/USER_GUIDE.md, "Comparing runs"): with the reference r and the compared run a
// both on the grid t_1..t_N,
//     D = 100 * (1/N) sum_i |a(t_i) - r(t_i)|  /  max_i |r(t_i)|      [%]
// i.e. the mean absolute difference as a percentage of the reference's peak magnitude. (A pointwise
// percentage |a - r| / |r| is unbounded at every zero crossing of an oscillating signal such as
// roll; the paper does not write its formula down.) The grid is the reference's own sample times
// inside the interval both series cover, or a uniform grid of step `dt` over that interval; the
// compared series is interpolated linearly onto it (the reference too, for a uniform grid).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace shipsim::logs {

struct TimeSeries {
  std::vector<double> t;  // strictly increasing [s]
  std::vector<double> v;
};

// Linear interpolation of `s` at time `t` (t within [s.t.front(), s.t.back()]).
double interpolate(const TimeSeries& s, double t);

struct Difference {
  double percent = 0;       // D above [%]
  double mean_abs = 0;      // (1/N) sum |a - r|, in the signal's unit
  double max_abs = 0;       // max |a - r|
  double ref_peak = 0;      // max |r|
  double t_first = 0, t_last = 0;
  std::size_t points = 0;   // N
};

// D of `a` against the reference `ref`. `dt` > 0: a uniform grid of that step; 0: the reference's
// samples. `angle`: differences are wrapped to (-pi, pi] (headings). Throws std::invalid_argument if
// the series do not overlap, are not increasing, or the reference is identically zero.
Difference average_abs_difference(const TimeSeries& a, const TimeSeries& ref, double dt = 0,
                                  bool angle = false);

}  // namespace shipsim::logs
