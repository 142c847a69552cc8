// Quadrature used by the spectra and the realisation (private to the wave library): 8-point
// Gauss–Legendre per panel, and a tabulated cumulative integral with its inverse (for equal-energy
// bins and inverse-CDF sampling of directions). Everything is plain arithmetic on fixed node
// tables, so a table is the same on every machine with the same libm.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace shipsim::wave::detail {

// Nodes (positive half) and weights of 8-point Gauss–Legendre on [-1, 1]: exact for polynomials of
// degree 15, i.e. to rounding for the smooth spectra over the narrow panels used here.
inline constexpr double kGlNode[4] = {0.18343464249564980494, 0.52553240991632898582,
                                      0.79666647741362673959, 0.96028985649753623168};
inline constexpr double kGlWeight[4] = {0.36268378337836198297, 0.31370664587788728734,
                                        0.22238103445337447054, 0.10122853629037625915};

template <class F>
double gauss_legendre8(const F& f, double a, double b) {
  const double m = 0.5 * (a + b), r = 0.5 * (b - a);
  double s = 0;
  for (int i = 0; i < 4; ++i) s += kGlWeight[i] * (f(m - r * kGlNode[i]) + f(m + r * kGlNode[i]));
  return r * s;
}

// F(x) = int_lo^x f for a non-negative f, tabulated at `panels` equal panels, and its inverse.
class CumulativeTable {
 public:
  CumulativeTable(std::function<double(double)> f, double lo, double hi, int panels)
      : f_(std::move(f)), lo_(lo), hi_(hi), h_((hi - lo) / panels),
        c_(static_cast<size_t>(panels) + 1, 0.0) {
    if (!(hi > lo) || panels < 1) throw std::invalid_argument("CumulativeTable: empty range");
    for (int i = 0; i < panels; ++i) {
      c_[i + 1] = c_[i] + gauss_legendre8(f_, edge(i), edge(i + 1));
    }
  }
  int panels() const { return static_cast<int>(c_.size()) - 1; }
  double edge(int i) const { return i == panels() ? hi_ : lo_ + h_ * i; }
  double at_edge(int i) const { return c_[i]; }
  double total() const { return c_.back(); }

  // The x with F(x) = target (clamped to [0, total]): the panel by bisection of the table, then
  // safeguarded Newton on the same quadrature inside it.
  double inverse(double target) const {
    target = std::clamp(target, 0.0, total());
    const auto it = std::upper_bound(c_.begin(), c_.end(), target);
    const int j = std::clamp(static_cast<int>(it - c_.begin()) - 1, 0, panels() - 1);
    const double rest = target - c_[j];
    double a = edge(j), b = edge(j + 1);
    const double cell = c_[j + 1] - c_[j];
    if (cell <= 0) return a;
    double x = a + (b - a) * std::clamp(rest / cell, 0.0, 1.0);
    for (int it_n = 0; it_n < 100; ++it_n) {
      const double g = gauss_legendre8(f_, edge(j), x) - rest;
      if (g == 0) return x;
      if (g > 0) {
        b = x;
      } else {
        a = x;
      }
      const double fx = f_(x);
      double next = fx > 0 ? x - g / fx : 0.5 * (a + b);
      if (!(next > a && next < b)) next = 0.5 * (a + b);  // Newton left the bracket: bisect
      if (std::abs(next - x) <= 4e-16 * std::max(1.0, std::abs(x))) return next;
      x = next;
    }
    return x;
  }

 private:
  std::function<double(double)> f_;
  double lo_, hi_, h_;
  std::vector<double> c_;
};

}  // namespace shipsim::wave::detail
