// Interval estimates for a campaign's conditions (docs/references/capsize_physics.md §8).
#pragma once

#include <cstdint>

namespace shipsim::campaign {

struct Interval {
  double lower = 0, upper = 0;
};

// Clopper–Pearson exact two-sided 1 - alpha interval for k failures in n runs (§8.1):
// p_L = B^-1(alpha/2; k, n - k + 1) (0 if k = 0), p_U = B^-1(1 - alpha/2; k + 1, n - k) (1 if k = n).
// Requires 0 <= k <= n, n >= 1.
Interval clopper_pearson(std::int64_t n, std::int64_t k, double alpha = 0.05);

// Exact (chi-square) two-sided 1 - alpha interval for a Poisson mean mu = lambda T from k events
// (§8.2): mu_L = chi2(alpha/2; 2k)/2 (0 if k = 0), mu_U = chi2(1 - alpha/2; 2k + 2)/2. Divide by
// the exposure T for the rate's interval.
Interval poisson_mean(std::int64_t k, double alpha = 0.05);

}  // namespace shipsim::campaign
