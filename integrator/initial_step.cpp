#include "shipsim/initial_step.hpp"

#include <algorithm>
#include <cmath>

namespace shipsim::ode {

double initial_step(Problem& p, double t0, const Vec& y0, double t_end, int order, double rtol,
                    double atol) {
  const auto n = y0.size();
  const Vec sk = (atol + rtol * y0.array().abs()).matrix();
  Mat f0(n, 1), f1(n, 1), y1(n, 1);
  p.rhs(1, &t0, y0, f0);
  const double dnf = (f0.col(0).array() / sk.array()).square().sum();
  const double dny = (y0.array() / sk.array()).square().sum();
  const double h_max = t_end - t0;
  double h = (dnf <= 1e-10 || dny <= 1e-10) ? 1e-6 : 0.01 * std::sqrt(dny / dnf);
  h = std::min(h, h_max);
  y1 = y0 + h * f0.col(0);
  const double t1 = t0 + h;
  p.rhs(1, &t1, y1, f1);
  const double der2 = std::sqrt(((f1 - f0).col(0).array() / sk.array()).square().sum()) / h;
  const double der12 = std::max(der2, std::sqrt(dnf));
  const double h1 = der12 <= 1e-15 ? std::max(1e-6, h * 1e-3)
                                   : std::pow(0.01 / der12, 1.0 / std::max(order, 1));
  return std::min({100 * h, h1, h_max});
}

}  // namespace shipsim::ode
