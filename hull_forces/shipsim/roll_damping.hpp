// Roll damping estimated by Ikeda's simplified method (Kawahara, Maekawa & Ikeda 2009/2011;
// docs/references/ship_physics.md §3.3): friction, wave, eddy and bilge-keel
// components from regression formulas in the hull's main particulars, with Ikeda's forward-speed
// corrections and hull-lift component; and the fit of the amplitude-dependent equivalent damping
// to the linear + quadratic form K = -(B1 p + B2 p|p|) the force model uses.
#pragma once

#include <string>

namespace shipsim::hull {

struct IkedaInput {
  double lpp = 0;         // [m]
  double beam = 0;        // [m]
  double draft = 0;       // d [m]
  double cb = 0;          // block coefficient [-]
  double cm = 0;          // midship-section coefficient A_m / (B d) [-]
  double og = 0;          // roll axis (G) below the still-water level O, positive down [m]
  double phi_deg = 10;    // roll amplitude [deg]
  double bk_length = 0;   // bilge-keel length [m] (0: none)
  double bk_breadth = 0;  // bilge-keel breadth [m]
  double omega = 0;       // roll frequency [rad/s]
  double speed = 0;       // forward speed [m/s]
  double nu = 1.14e-6;    // kinematic viscosity [m^2/s] (the method's value)
  double rho = 1025;      // [kg/m^3]
};

// Nondimensional components B^ = B44 / (rho V B^2) sqrt(B / (2 g)) with the method's g = 9.81.
struct IkedaDamping {
  double friction = 0, wave = 0, eddy = 0, bilge_keel = 0, lift = 0;
  double total = 0;
  double dimensional = 0;  // total B44 [N m s/rad]
};

// Kawahara's validity box (Cb 0.5-0.85, B/d 2.5-4.5, OG/d -1.5-0.2, Cm 0.9-0.99, b_BK/B
// 0.01-0.06, l_BK/L 0.05-0.4, omega^ <= 1): "" when inside, else what lies outside.
std::string ikeda_outside_validity(const IkedaInput& in);
// The same input moved onto the box (each ratio clamped to its range; the frequency likewise).
IkedaInput ikeda_clamped(const IkedaInput& in);

// The simplified method (zero-speed formulas of Kawahara et al.) with Ikeda's speed corrections:
// friction x (1 + 4.1 V/(omega L)), eddy x K^2/(1 + K^2) with K = 0.04 omega L / V, wave damping x
// the B_W/B_W0 factor, plus hull lift. No clamping: see ikeda_clamped.
IkedaDamping simplified_ikeda(const IkedaInput& in);

// Linear and quadratic coefficients (B1 [N m s], B2 [N m s^2]) whose equivalent linear damping
// B1 + (8/(3 pi)) omega phi_a B2 (Himeno 1981) fits the method's B44(phi_a) by least squares over
// roll amplitudes from 2 to 20 deg, both kept >= 0.
struct LinearQuadraticDamping {
  double b1 = 0, b2 = 0;
};
LinearQuadraticDamping ikeda_linear_quadratic(const IkedaInput& in);

}  // namespace shipsim::hull
