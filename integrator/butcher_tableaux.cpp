#include "shipsim/butcher_tableau.hpp"

namespace shipsim::ode {

bool ButcherTableau::explicit_method() const {
  for (int i = 0; i < stages; ++i)
    for (int j = i; j < stages; ++j)
      if (a(i, j) != 0.0) return false;
  return true;
}

namespace {

std::vector<ButcherTableau> build() {
  std::vector<ButcherTableau> t;

  // Classical Runge-Kutta, order 4, no embedded formula.
  t.push_back({"rk4", "RK4_4_4_0", 4, 4, 0, false,
               {0, 0, 0, 0,
                0.5, 0, 0, 0,
                0, 0.5, 0, 0,
                0, 0, 1, 0},
               {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6},
               {},
               {0, 0.5, 0.5, 1},
               -1, -1, 2.785293563405282,
               "Kutta 1901"});

  // Kutta-Merson 4(3) (integrators.md 2.1; TNL KuttaMerson.h): b is order 4, b_hat order 3.
  t.push_back({"merson", "MERSON_5_4_3", 5, 4, 3, false,
               {0, 0, 0, 0, 0,
                1.0 / 3, 0, 0, 0, 0,
                1.0 / 6, 1.0 / 6, 0, 0, 0,
                1.0 / 8, 0, 3.0 / 8, 0, 0,
                1.0 / 2, 0, -3.0 / 2, 2, 0},
               {1.0 / 6, 0, 0, 2.0 / 3, 1.0 / 6},
               {1.0 / 10, 0, 3.0 / 10, 2.0 / 5, 1.0 / 5},
               {0, 1.0 / 3, 1.0 / 3, 1.0 / 2, 1},
               -1, -1, 3.5483,
               "Merson 1957; TNL-Project/TNL KuttaMerson.h (integrators.md 2.1)"});

  // Higham-Hall SC-stable 5(4), 7 stages, FSAL, c6 = c7 = 1 (integrators.md 2.2).
  t.push_back({"higham-hall", "HIGHAM_HALL_7_5_4", 7, 5, 4, true,
               {0, 0, 0, 0, 0, 0, 0,
                2.0 / 9, 0, 0, 0, 0, 0, 0,
                1.0 / 12, 1.0 / 4, 0, 0, 0, 0, 0,
                1.0 / 8, 0, 3.0 / 8, 0, 0, 0, 0,
                91.0 / 500, -27.0 / 100, 78.0 / 125, 8.0 / 125, 0, 0, 0,
                -11.0 / 20, 27.0 / 20, 12.0 / 5, -36.0 / 5, 5, 0, 0,
                1.0 / 12, 0, 27.0 / 32, -4.0 / 3, 125.0 / 96, 5.0 / 48, 0},
               {1.0 / 12, 0, 27.0 / 32, -4.0 / 3, 125.0 / 96, 5.0 / 48, 0},
               {2.0 / 15, 0, 27.0 / 80, -2.0 / 15, 25.0 / 48, 1.0 / 24, 1.0 / 10},
               {0, 2.0 / 9, 1.0 / 3, 1.0 / 2, 3.0 / 5, 1, 1},
               5, 6, 4.394951,
               "Higham & Hall 1990; apache/commons-math HighamHall54Integrator (integrators.md 2.2)"});

  // Dormand-Prince 5(4), 7 stages, FSAL (Hairer's dopri5.f).
  t.push_back({"dopri5", "DORMAND_PRINCE_7_5_4", 7, 5, 4, true,
               {0, 0, 0, 0, 0, 0, 0,
                1.0 / 5, 0, 0, 0, 0, 0, 0,
                3.0 / 40, 9.0 / 40, 0, 0, 0, 0, 0,
                44.0 / 45, -56.0 / 15, 32.0 / 9, 0, 0, 0, 0,
                19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729, 0, 0, 0,
                9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656, 0, 0,
                35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84, 0},
               {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84, 0},
               {5179.0 / 57600, 0, 7571.0 / 16695, 393.0 / 640, -92097.0 / 339200, 187.0 / 2100,
                1.0 / 40},
               {0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1, 1},
               5, 6, 3.306561,
               "Dormand & Prince 1980; Hairer dopri5.f"});
  return t;
}

}  // namespace

const std::vector<ButcherTableau>& all_tableaux() {
  static const std::vector<ButcherTableau> t = build();
  return t;
}

const ButcherTableau* find_tableau(const std::string& name) {
  for (const auto& t : all_tableaux()) {
    if (t.method == name || t.id == name) return &t;
  }
  return nullptr;
}

}  // namespace shipsim::ode
