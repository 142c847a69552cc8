// One registry of Runge-Kutta coefficient sets (the single source of truth), named as ARKODE does
// (NAME_s_p_q: stages, order, embedded order) and by the stable kebab-case method name.
// Coefficients and their verification: docs/references/integrators.md §2.
#pragma once

#include <string>
#include <vector>

namespace shipsim::ode {

struct ButcherTableau {
  std::string method;  // stable method name, e.g. "merson"
  std::string id;      // NAME_s_p_q, e.g. "MERSON_5_4_3"
  int stages = 0;
  int order = 0;
  int embedded_order = 0;  // 0: no embedded formula
  bool fsal = false;       // first stage of a step equals the last of the previous one
  std::vector<double> A{};  // stages x stages, row-major
  std::vector<double> b{};
  std::vector<double> b_hat{};  // embedded weights (empty if none)
  std::vector<double> c{};
  // Two stages at the same abscissa used for the dominant-eigenvalue estimate (paper eq. 43),
  // -1 if the method has none: h |lambda| ~ h |k_i - k_j| / |Y_i - Y_j|.
  int stiff_stage_i = -1, stiff_stage_j = -1;
  double stability_boundary = 0;   // real stability interval [-x, 0] (0: A-stable)
  double stiffness_threshold = 4;  // h|lambda| beyond which test (a) flags a step (paper eq. 44)
  // Second error estimator h sum d_i k_i (paper eqs. 40-41): sum d = 0, sum d c = 0.02.
  std::vector<double> d2{};
  std::string source{};

  double a(int i, int j) const { return A[static_cast<size_t>(i * stages + j)]; }
  bool explicit_method() const;
  bool diagonally_implicit() const;  // a_ij = 0 for j > i, some a_ii != 0
  bool stiffly_accurate() const;     // b equals the last row of A
};

const std::vector<ButcherTableau>& all_tableaux();
// nullptr if unknown.
const ButcherTableau* find_tableau(const std::string& method_or_id);

}  // namespace shipsim::ode
