#include "shipsim/stability_criteria.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "shipsim/config.hpp"

namespace shipsim::hull {

StabilityAssessment is_code_2008(const std::function<double(double)>& gz, double gm0) {
  StabilityAssessment a;
  for (int d = 0; d <= 90; ++d) {
    a.heel_deg.push_back(d);
    a.gz_m.push_back(gz(deg2rad(d)));
  }
  // Simpson on [lo, hi] degrees (an even number of 1-degree steps).
  auto area = [&](int lo, int hi) {
    double s = a.gz_m[static_cast<std::size_t>(lo)] + a.gz_m[static_cast<std::size_t>(hi)];
    for (int i = lo + 1; i < hi; ++i) s += (i - lo) % 2 ? 4 * a.gz_m[static_cast<std::size_t>(i)]
                                                        : 2 * a.gz_m[static_cast<std::size_t>(i)];
    return s * deg2rad(1.0) / 3.0;
  };
  const double a30 = area(0, 30), a40 = area(0, 40), a3040 = area(30, 40);
  const auto imax = static_cast<std::size_t>(
      std::max_element(a.gz_m.begin(), a.gz_m.end()) - a.gz_m.begin());
  double phi_max = static_cast<double>(imax);
  if (imax > 0 && imax < 90) {
    const double y0 = a.gz_m[imax - 1], y1 = a.gz_m[imax], y2 = a.gz_m[imax + 1];
    const double den = y0 - 2 * y1 + y2;
    if (den < 0) phi_max += 0.5 * (y0 - y2) / den;
  }
  double gz_beyond_30 = a.gz_m[30];
  for (std::size_t i = 30; i <= 90; ++i) gz_beyond_30 = std::max(gz_beyond_30, a.gz_m[i]);
  a.criteria = {
      {"2.2.1", "area under GZ 0-30 deg [m rad]", a30, 0.055, a30 >= 0.055, false, ""},
      {"2.2.1", "area under GZ 0-40 deg [m rad]", a40, 0.090, a40 >= 0.090, false, ""},
      {"2.2.1", "area under GZ 30-40 deg [m rad]", a3040, 0.030, a3040 >= 0.030, false, ""},
      {"2.2.2", "largest GZ at a heel of 30 deg or more [m]", gz_beyond_30, 0.20,
       gz_beyond_30 >= 0.20, false, ""},
      {"2.2.3", "heel of the maximum GZ [deg]", phi_max, 25.0, phi_max >= 25.0, false, ""},
      {"2.2.4", "initial GM0 (no free-surface correction) [m]", gm0, 0.15, gm0 >= 0.15, false, ""},
  };
  // A criterion over heels [lo, hi] where some GZ is missing cannot be judged: say which heels.
  const int span[][2] = {{0, 30}, {0, 40}, {30, 40}, {30, 90}, {0, 90}};
  for (std::size_t c = 0; c < 5; ++c) {
    std::vector<int> missing;
    for (int d = span[c][0]; d <= span[c][1]; ++d) {
      if (!std::isfinite(a.gz_m[static_cast<std::size_t>(d)])) missing.push_back(d);
    }
    if (missing.empty()) continue;
    std::ostringstream heels;  // runs of degrees: "85-90", "25, 27-30"
    for (std::size_t i = 0; i < missing.size(); ++i) {
      std::size_t j = i;
      while (j + 1 < missing.size() && missing[j + 1] == missing[j] + 1) ++j;
      heels << (i > 0 ? ", " : "") << missing[i];
      if (j > i) heels << "-" << missing[j];
      i = j;
    }
    Criterion& k = a.criteria[c];
    k.value = std::nan("");
    k.pass = false;
    k.undetermined = true;
    k.note = "no equilibrium found at " + heels.str() + " deg";
  }
  if (!std::isfinite(gm0)) {
    a.criteria[5].pass = false;
    a.criteria[5].undetermined = true;
    a.criteria[5].note = "no equilibrium found upright";
  }
  a.all_pass = std::all_of(a.criteria.begin(), a.criteria.end(),
                           [](const Criterion& c) { return c.pass; });
  return a;
}

}  // namespace shipsim::hull
