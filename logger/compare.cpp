#include "shipsim/compare.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shipsim::logs {

namespace {

void check_series(const TimeSeries& s, const char* which) {
  if (s.t.size() != s.v.size() || s.t.empty()) {
    throw std::invalid_argument(std::string(which) + ": an empty series");
  }
  for (std::size_t i = 1; i < s.t.size(); ++i) {
    if (!(s.t[i] > s.t[i - 1])) {
      throw std::invalid_argument(std::string(which) + ": times not strictly increasing at t = " +
                                  std::to_string(s.t[i]));
    }
  }
}

double wrap(double a) { return std::remainder(a, 2 * 3.14159265358979323846); }

}  // namespace

double interpolate(const TimeSeries& s, double t) {
  if (t <= s.t.front()) return s.v.front();
  if (t >= s.t.back()) return s.v.back();
  const auto it = std::upper_bound(s.t.begin(), s.t.end(), t);
  const std::size_t j = static_cast<std::size_t>(it - s.t.begin());
  const double t0 = s.t[j - 1], t1 = s.t[j];
  const double w = (t - t0) / (t1 - t0);
  return s.v[j - 1] + w * (s.v[j] - s.v[j - 1]);
}

Difference average_abs_difference(const TimeSeries& a, const TimeSeries& ref, double dt,
                                  bool angle) {
  check_series(a, "compared series");
  check_series(ref, "reference series");
  const double lo = std::max(a.t.front(), ref.t.front());
  const double hi = std::min(a.t.back(), ref.t.back());
  if (lo > hi) throw std::invalid_argument("the two series do not overlap in time");
  // A sample within this of the overlap's ends counts as inside (times printed to µs).
  const double eps = 1e-9 * std::max(1.0, std::abs(hi));
  std::vector<double> grid;
  if (dt > 0) {
    const auto n = static_cast<std::size_t>(std::floor((hi - lo) / dt + 1e-9));
    for (std::size_t i = 0; i <= n; ++i) grid.push_back(lo + static_cast<double>(i) * dt);
  } else {
    for (double t : ref.t) {
      if (t >= lo - eps && t <= hi + eps) grid.push_back(t);
    }
  }
  Difference d;
  d.points = grid.size();
  d.t_first = grid.front();
  d.t_last = grid.back();
  double sum = 0;
  for (double t : grid) {
    const double r = interpolate(ref, t);
    double diff = interpolate(a, t) - r;
    if (angle) diff = wrap(diff);
    sum += std::abs(diff);
    d.max_abs = std::max(d.max_abs, std::abs(diff));
    d.ref_peak = std::max(d.ref_peak, std::abs(r));
  }
  d.mean_abs = sum / static_cast<double>(grid.size());
  if (!(d.ref_peak > 0)) {
    throw std::invalid_argument("the reference is zero on the whole grid (no percentage)");
  }
  d.percent = 100.0 * d.mean_abs / d.ref_peak;
  return d;
}

}  // namespace shipsim::logs
