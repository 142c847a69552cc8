#include "shipsim/butcher_tableau.hpp"

#include <cmath>

namespace shipsim::ode {

bool ButcherTableau::explicit_method() const {
  for (int i = 0; i < stages; ++i)
    for (int j = i; j < stages; ++j)
      if (a(i, j) != 0.0) return false;
  return true;
}

bool ButcherTableau::diagonally_implicit() const {
  for (int i = 0; i < stages; ++i)
    for (int j = i + 1; j < stages; ++j)
      if (a(i, j) != 0.0) return false;
  return !explicit_method();
}

bool ButcherTableau::stiffly_accurate() const {
  for (int j = 0; j < stages; ++j)
    if (a(stages - 1, j) != b[static_cast<size_t>(j)]) return false;
  return true;
}

namespace {

// Two-stage second estimator d_i = -d_j = 0.02 / (c_i - c_j): satisfies sum d = 0, sum d c = 0.02.
std::vector<double> two_stage_d(int stages, int i, int j, const std::vector<double>& c) {
  std::vector<double> d(static_cast<size_t>(stages), 0.0);
  const double v = 0.02 / (c[static_cast<size_t>(i)] - c[static_cast<size_t>(j)]);
  d[static_cast<size_t>(i)] = v;
  d[static_cast<size_t>(j)] = -v;
  return d;
}

std::vector<ButcherTableau> build() {
  std::vector<ButcherTableau> t;
  const double s3 = std::sqrt(3.0), s6 = std::sqrt(6.0);

  {  // Classical Runge-Kutta; stages 2 and 3 share c = 1/2, which gives h|lambda| for free.
    ButcherTableau m{.method = "rk4", .id = "RK4_4_4_0", .stages = 4, .order = 4};
    m.A = {0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1, 0};
    m.b = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6};
    m.c = {0, 0.5, 0.5, 1};
    m.stiff_stage_i = 1, m.stiff_stage_j = 2;
    m.stability_boundary = 2.785293563405282;
    m.stiffness_threshold = 2.7;
    m.d2 = two_stage_d(4, 3, 0, m.c);
    m.source = "Kutta 1901";
    t.push_back(m);
  }
  {  // Kutta-Merson 4(3) (docs/references/integrators.md §2.1): b order 4, b_hat order 3; stages 2, 3 at c = 1/3.
    ButcherTableau m{.method = "merson", .id = "MERSON_5_4_3", .stages = 5, .order = 4,
                     .embedded_order = 3};
    m.A = {0, 0, 0, 0, 0,
           1.0 / 3, 0, 0, 0, 0,
           1.0 / 6, 1.0 / 6, 0, 0, 0,
           1.0 / 8, 0, 3.0 / 8, 0, 0,
           1.0 / 2, 0, -3.0 / 2, 2, 0};
    m.b = {1.0 / 6, 0, 0, 2.0 / 3, 1.0 / 6};
    m.b_hat = {1.0 / 10, 0, 3.0 / 10, 2.0 / 5, 1.0 / 5};
    m.c = {0, 1.0 / 3, 1.0 / 3, 1.0 / 2, 1};
    m.stiff_stage_i = 1, m.stiff_stage_j = 2;
    m.stability_boundary = 3.5483;
    m.stiffness_threshold = 3.5;
    m.d2 = two_stage_d(5, 4, 0, m.c);
    m.source = "Merson 1957; TNL-Project/TNL KuttaMerson.h (docs/references/integrators.md §2.1)";
    t.push_back(m);
  }
  {  // Higham-Hall SC-stable 5(4), FSAL, c6 = c7 = 1 (docs/references/integrators.md §2.2); paper threshold 4.0.
    ButcherTableau m{.method = "higham-hall", .id = "HIGHAM_HALL_7_5_4", .stages = 7, .order = 5,
                     .embedded_order = 4, .fsal = true};
    m.A = {0, 0, 0, 0, 0, 0, 0,
           2.0 / 9, 0, 0, 0, 0, 0, 0,
           1.0 / 12, 1.0 / 4, 0, 0, 0, 0, 0,
           1.0 / 8, 0, 3.0 / 8, 0, 0, 0, 0,
           91.0 / 500, -27.0 / 100, 78.0 / 125, 8.0 / 125, 0, 0, 0,
           -11.0 / 20, 27.0 / 20, 12.0 / 5, -36.0 / 5, 5, 0, 0,
           1.0 / 12, 0, 27.0 / 32, -4.0 / 3, 125.0 / 96, 5.0 / 48, 0};
    m.b = {1.0 / 12, 0, 27.0 / 32, -4.0 / 3, 125.0 / 96, 5.0 / 48, 0};
    m.b_hat = {2.0 / 15, 0, 27.0 / 80, -2.0 / 15, 25.0 / 48, 1.0 / 24, 1.0 / 10};
    m.c = {0, 2.0 / 9, 1.0 / 3, 1.0 / 2, 3.0 / 5, 1, 1};
    m.stiff_stage_i = 5, m.stiff_stage_j = 6;
    m.stability_boundary = 4.394951;
    m.stiffness_threshold = 4.0;
    m.d2 = two_stage_d(7, 5, 0, m.c);
    m.source = "Higham & Hall 1990; apache/commons-math HighamHall54Integrator (docs/references/integrators.md §2.2)";
    t.push_back(m);
  }
  {  // Dormand-Prince 5(4), FSAL; Hairer's stiffness threshold 3.25 and deTestSet's AD vector.
    ButcherTableau m{.method = "dopri5", .id = "DORMAND_PRINCE_7_5_4", .stages = 7, .order = 5,
                     .embedded_order = 4, .fsal = true};
    m.A = {0, 0, 0, 0, 0, 0, 0,
           1.0 / 5, 0, 0, 0, 0, 0, 0,
           3.0 / 40, 9.0 / 40, 0, 0, 0, 0, 0,
           44.0 / 45, -56.0 / 15, 32.0 / 9, 0, 0, 0, 0,
           19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729, 0, 0, 0,
           9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656, 0, 0,
           35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84, 0};
    m.b = {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84, 0};
    m.b_hat = {5179.0 / 57600, 0, 7571.0 / 16695, 393.0 / 640, -92097.0 / 339200,
               187.0 / 2100, 1.0 / 40};
    m.c = {0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1, 1};
    m.stiff_stage_i = 5, m.stiff_stage_j = 6;
    m.stability_boundary = 3.306561;
    m.stiffness_threshold = 3.25;
    m.d2 = {-0.08536, 0.088, -0.0096, 0.0052, 0.00576, -0.004, 0};
    m.source = "Dormand & Prince 1980; Hairer dopri5.f; deTestSet cashkarp.f (AD)";
    t.push_back(m);
  }
  {  // 2-stage Gauss-Legendre, order 4, A-stable, R(inf) = 1 (docs/references/integrators.md §2.3).
    ButcherTableau m{.method = "gauss-legendre-2", .id = "GAUSS_LEGENDRE_2_4_0", .stages = 2,
                     .order = 4};
    m.A = {0.25, 0.25 - s3 / 6, 0.25 + s3 / 6, 0.25};
    m.b = {0.5, 0.5};
    m.c = {0.5 - s3 / 6, 0.5 + s3 / 6};
    m.d2 = two_stage_d(2, 1, 0, m.c);
    m.source = "Butcher 1964; OrdinaryDiffEq.jl GL4 (docs/references/integrators.md §2.3)";
    t.push_back(m);
  }
  {  // Crouzeix/Norsett 3-stage DIRK, order 4, gamma = 1/2 + cos(pi/18)/sqrt(3) (docs/references/integrators.md §2.4).
    const double g = 0.5 + std::cos(3.14159265358979323846 / 18) / s3;
    const double dl = 1.0 / (6 * (2 * g - 1) * (2 * g - 1));
    ButcherTableau m{.method = "dirk3", .id = "CROUZEIX_NORSETT_3_4_0", .stages = 3, .order = 4};
    m.A = {g, 0, 0, 0.5 - g, g, 0, 2 * g, 1 - 4 * g, g};
    m.b = {dl, 1 - 2 * dl, dl};
    m.c = {g, 0.5, 1 - g};
    m.d2 = two_stage_d(3, 0, 2, m.c);
    m.source = "Crouzeix 1975, Norsett 1974; idaholab/moose AStableDirk4 (docs/references/integrators.md §2.4)";
    t.push_back(m);
  }
  {  // 3-stage Radau IIA, order 5, L-stable, stiffly accurate (docs/references/integrators.md §2.5); the error
     // estimate is RADAU5's (third order).
    ButcherTableau m{.method = "radau-iia-3", .id = "RADAU_IIA_3_5_3", .stages = 3, .order = 5,
                     .embedded_order = 3};
    m.A = {(88 - 7 * s6) / 360, (296 - 169 * s6) / 1800, (-2 + 3 * s6) / 225,
           (296 + 169 * s6) / 1800, (88 + 7 * s6) / 360, (-2 - 3 * s6) / 225,
           (16 - s6) / 36, (16 + s6) / 36, 1.0 / 9};
    m.b = {(16 - s6) / 36, (16 + s6) / 36, 1.0 / 9};
    m.c = {(4 - s6) / 10, (4 + s6) / 10, 1};
    m.d2 = two_stage_d(3, 2, 0, m.c);
    m.source = "Ehle 1969; Hairer & Wanner RADAU5; scipy radau.py (docs/references/integrators.md §2.5)";
    t.push_back(m);
  }
  {  // Hairer-Wanner SDIRK4, gamma = 1/4, L-stable, stiffly accurate, embedded order 3
     // (docs/references/integrators.md §2.6). d2 is the paper's eq. 42 vector divided by 10 (docs/references/integrators.md §3.4).
    ButcherTableau m{.method = "sdirk4", .id = "SDIRK_5_4_3", .stages = 5, .order = 4,
                     .embedded_order = 3};
    m.A = {0.25, 0, 0, 0, 0,
           0.5, 0.25, 0, 0, 0,
           17.0 / 50, -1.0 / 25, 0.25, 0, 0,
           371.0 / 1360, -137.0 / 2720, 15.0 / 544, 0.25, 0,
           25.0 / 24, -49.0 / 48, 125.0 / 16, -85.0 / 12, 0.25};
    m.b = {25.0 / 24, -49.0 / 48, 125.0 / 16, -85.0 / 12, 0.25};
    m.b_hat = {59.0 / 48, -17.0 / 96, 225.0 / 32, -85.0 / 12, 0};
    m.c = {0.25, 0.75, 11.0 / 20, 0.5, 1};
    m.d2 = {-0.054, 0.044, 0.01, 0.01, -0.01};
    m.source = "Hairer & Wanner II, Table IV.6.5; OrdinaryDiffEq.jl Hairer4 (docs/references/integrators.md §2.6)";
    t.push_back(m);
  }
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
