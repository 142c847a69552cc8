#include "shipsim/campaign_statistics.hpp"

#include <stdexcept>

#include <boost/math/distributions/beta.hpp>
#include <boost/math/distributions/chi_squared.hpp>

namespace shipsim::campaign {

// Boost.Math's quantiles (header-only, Debian's libboost-dev) invert the regularised incomplete
// beta and gamma functions to full double precision; the tests check them against an independent
// bisection on the binomial and Poisson CDFs.
Interval clopper_pearson(std::int64_t n, std::int64_t k, double alpha) {
  if (n < 1 || k < 0 || k > n) throw std::invalid_argument("clopper_pearson: need 0 <= k <= n, n >= 1");
  const double kd = static_cast<double>(k), nd = static_cast<double>(n);
  Interval r;
  r.lower = k == 0 ? 0.0 : quantile(boost::math::beta_distribution<double>(kd, nd - kd + 1), alpha / 2);
  r.upper = k == n ? 1.0 : quantile(boost::math::beta_distribution<double>(kd + 1, nd - kd), 1 - alpha / 2);
  return r;
}

Interval poisson_mean(std::int64_t k, double alpha) {
  if (k < 0) throw std::invalid_argument("poisson_mean: need k >= 0");
  const double kd = static_cast<double>(k);
  Interval r;
  r.lower = k == 0 ? 0.0 : quantile(boost::math::chi_squared_distribution<double>(2 * kd), alpha / 2) / 2;
  r.upper = quantile(boost::math::chi_squared_distribution<double>(2 * kd + 2), 1 - alpha / 2) / 2;
  return r;
}

}  // namespace shipsim::campaign
