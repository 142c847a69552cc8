// Strip-theory radiation coefficients from Lewis sections (docs/references/ship_physics.md §3.2): the
// zero-frequency sway and infinite-frequency heave sectional added masses, integrated over the length
// into a 6x6 added-mass matrix about G.
#pragma once

#include "shipsim/hull_geometry.hpp"
#include "shipsim/ship_state.hpp"

namespace shipsim::hull {

struct LewisSection {
  double a1 = 0, a3 = 0, c1 = 0;  // mapping coefficients and the inverse's C1
  double m = 0;                   // scale M [m]
  double a22_zero = 0;            // sway added mass per length, omega -> 0 [kg/m]
  double a33_inf = 0;             // heave added mass per length, omega -> infinity [kg/m]
};

// Lewis coefficients for a section of waterline beam B, draft T and area A (below the waterline).
// Sections outside the Lewis-admissible band are clamped to its edge (documented in
// docs/CONVENTIONS.md).
LewisSection lewis_section(double beam, double draft, double area, double rho);

struct SectionAtDraft {
  double beam = 0, draft = 0, area = 0;  // waterline beam, local draft, immersed area
};
// Waterline beam, local draft and area of a section floating level at `draft` above the baseline.
SectionAtDraft section_at_draft(const Section& s, double draft);

// One strip's sway (a22) and heave (a33) added mass per metre times its length, at x forward of G and
// za below G (where its sway force acts), added to the upper triangle of A: the strip-theory
// couplings A24, A26, A44, A46, A66, A35, A55 (symmetrised by the caller).
inline void add_section_added_mass(Matrix6& A, double a22, double a33, double x, double za) {
  A(1, 1) += a22;
  A(1, 3) -= a22 * za;
  A(1, 5) += a22 * x;
  A(3, 3) += a22 * za * za;
  A(3, 5) -= a22 * za * x;
  A(5, 5) += a22 * x * x;
  A(2, 2) += a33;
  A(2, 4) -= a33 * x;
  A(4, 4) += a33 * x * x;
}

// Added mass about G (body axes) for the hull floating level at `draft` with G at (lcg, 0, kg)
// in hull coordinates, and ship mass `mass` (surge added mass: 5 % of it, a rule of thumb).
Matrix6 strip_added_mass(const HullGeometry& g, double draft, double lcg, double kg, double mass);

}  // namespace shipsim::hull
