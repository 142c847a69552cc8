// Calm-water manoeuvring and rudder forces.
#pragma once

#include <vector>

#include "shipsim/ship_state.hpp"

namespace shipsim::hull {

// Clarke, Gedling & Hine (1983) linear velocity derivatives, non-dimensional in the prime system
// (docs/references/ship_physics.md §3.4): Y'v, Y'r, N'v, N'r.
struct ClarkeDerivatives {
  double yv = 0, yr = 0, nv = 0, nr = 0;            // velocity derivatives
  double yvdot = 0, yrdot = 0, nvdot = 0, nrdot = 0;  // acceleration derivatives (for reference)
};
ClarkeDerivatives clarke_derivatives(double L, double B, double T, double cb);

// Sway force and yaw moment of the linear model at relative velocities (u_r, v_r, r):
// Y = (1/2) rho L^2 U (Y'v v + Y'r L r), N = (1/2) rho L^3 U (N'v v + N'r L r), U = |(u_r, v_r)|.
Vector6 clarke_force(const ClarkeDerivatives& d, double L, double ur, double vr, double r,
                     double rho);

// Cross-flow drag (Fossen 2011, sec. 6.4.3): each strip of local draft T(x) drags with C_D on its
// relative lateral velocity v + x r: Y = -(1/2) rho C_D int T (v + x r)|v + x r| dx, N likewise
// with lever x. It bounds the drift and yaw rates the linear derivatives leave undamped at large
// drift angles and low speed.
struct CrossFlow {
  std::vector<double> x;       // strip positions relative to G [m]
  std::vector<double> weight;  // C_D T(x) dx [m^2]
};
CrossFlow make_cross_flow(const std::vector<double>& x, const std::vector<double>& draft,
                          double cd);
Vector6 cross_flow_force(const CrossFlow& cf, double vr, double r, double rho);

struct Rudder {
  double area = 0, span = 0;  // [m^2], [m]
  double x = 0, z = 0;        // centre of pressure relative to G, body axes [m]
  // Normal-force slope of Fujii (1961): f_alpha = 6.13 L / (L + 2.25), aspect ratio span^2/area.
  double f_alpha() const {
    const double ar = span * span / area;
    return 6.13 * ar / (ar + 2.25);
  }
};

// Rudder force and moment about G for rudder angle delta (positive turns the ship to starboard:
// the rudder pushes the stern to port) at body relative velocities nu_r (docs/references/ship_physics.md §3.5):
// alpha_R = delta + atan2(v_R, u_R), F_N = (1/2) rho A U_R^2 f_alpha sin alpha_R,
// X = -F_N sin delta, Y = -F_N cos delta, applied at the rudder's centre of pressure.
Vector6 rudder_force(const Rudder& rudder, const Vector6& nu_r, double delta, double rho);
// The same with the axial inflow speed at the rudder given (e.g. wake and propeller slipstream,
// docs/references/capsize_physics.md §4.3) instead of nu_r(0).
Vector6 rudder_force(const Rudder& rudder, const Vector6& nu_r, double delta, double rho,
                     double axial_inflow);

}  // namespace shipsim::hull
