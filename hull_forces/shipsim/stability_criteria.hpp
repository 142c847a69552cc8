// The IMO 2008 Intact Stability Code general criteria (resolution MSC.267(85), Part A 2.2;
// docs/references/capsize_physics.md §1.1) evaluated on a calm-water GZ curve.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace shipsim::hull {

struct Criterion {
  std::string clause;  // "2.2.1"
  std::string name;    // what is measured, with its unit
  double value = 0, limit = 0;
  bool pass = false;
  // A criterion that needs GZ at a heel where no equilibrium was found (gz() gave NaN) has no
  // value (NaN), does not pass and says which heels it lacked: "no equilibrium found at 85-90 deg".
  bool undetermined = false;
  std::string note;
};

struct StabilityAssessment {
  std::vector<double> heel_deg, gz_m;  // the curve used: every degree from 0 to 90
  std::vector<Criterion> criteria;
  bool all_pass = false;
};

// `gz(phi_rad)` is the righting arm [m], NaN where there is no equilibrium; `gm0` the initial
// metacentric height [m] (no free-surface correction is known here). The flooding angle is taken beyond 40 deg (no openings are known).
// Areas by Simpson's rule on the 1-degree curve [m rad]; the angle of the maximum refined by the
// parabola through the largest sample and its neighbours.
StabilityAssessment is_code_2008(const std::function<double(double)>& gz, double gm0);

}  // namespace shipsim::hull
