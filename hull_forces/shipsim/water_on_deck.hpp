// Water shipped on deck: a lumped well inside the bulwark (docs/references/capsize_physics.md
// §6; Vassalos et al. 1997 as used by Jankowski & Laskowski 2006). One well between the bulwark's
// ends, both sides; its volume V is a state variable (idx::deck_water) with
//   dV/dt = sum over the bulwark of weir flows (6.2) - orifice outflow through the freeing ports
//   (non-return flaps),
// and its free surface follows the heel quasi-statically (6.3, transverse only: the water's shift
// with trim is left out). The well holds at most l b h_bulwark (the sea above the bulwark top is
// the pressure integration's): the inflow fades out over the last 5 % of that. The water's weight acts at its centroid as a force and a moment about G.
//
// The sea column over the deck that the pressure integration already puts on the closed hull's
// deck (up to the bulwark top) is taken off again here: the force is rho g (V - V_sub) with V_sub
// the well's volume below the local sea surface, so a flooded well in a crest weighs nothing and
// a dry well pushed under is buoyant (its bulwark keeps the sea out). The water's mass is a point
// load only: it does not enter the mass matrix (its inertia in the ship's accelerations and its
// sloshing are left out). Everything in body axes about G.
#pragma once

#include <array>

#include "shipsim/hull_geometry.hpp"
#include "shipsim/ship_state.hpp"
#include "shipsim/wave_field.hpp"

namespace shipsim::hull {

// Sharp-crested weir (6.2): Q = (2/3) C_d b sqrt(2 g) h^{3/2} for h > 0, else 0 [m^3/s].
double weir_flow(double cd, double length, double head, double g);
// Orifice (6.2): Q = C_d A sqrt(2 g |dh|), signed like dh. Below 1 cm of head sqrt is replaced by
// a C1 cubic blend with a finite slope, so the rate has a bounded derivative at dh = 0 (implicit
// methods' Newton iterations; exact at and above 1 cm).
double orifice_flow(double cd, double area, double dh, double g);

// The water's centroid on a heeled rectangular well (6.3), deck frame: y across (positive toward
// the low side when heel > 0, i.e. starboard down), z above the deck; `depth_low`, `depth_high`:
// the water's depth at the two sides (the wedge leaves the high side dry).
struct WellWater {
  double y = 0, z = 0;
  double depth_starboard = 0, depth_port = 0;
};
WellWater well_water(double breadth, double length, double volume, double heel);

class WaterOnDeck {
 public:
  static constexpr double kWeirCd = 0.62;     // sharp-crested weir, 6.2 (0.60-0.62; Francis 0.623)
  static constexpr double kOrificeCd = 0.6;   // sharp-edged orifice, 6.2
  static constexpr int kSamples = 16;         // stations along each side of the well
  static constexpr double kDrainVolume = 0.1;  // [m^3] below it the ports' drain fades out

  WaterOnDeck() = default;
  // `cg`: G in hull coordinates (x fwd of AP, z above base). Inactive without a bulwark.
  WaterOnDeck(const HullGeometry& g, const Eigen::Vector3d& cg, double rho);

  bool active() const { return active_; }
  double length() const { return length_; }
  double breadth() const { return breadth_; }
  double deck_height() const { return deck_z_; }     // mean deck-edge height above base [m]
  double bulwark_height() const { return bulwark_; }
  double freeing_port_area() const { return port_area_; }
  double x_aft() const { return x0_; }
  double x_fwd() const { return x1_; }

  struct Result {
    Vector6 force = Vector6::Zero();  // body axes, about G
    double rate = 0;                  // dV/dt [m^3/s]
  };
  Result evaluate(const wave::WaveField& sea, double t, const StateVector& y) const;

 private:
  bool active_ = false;
  double rho_ = 1025, g_ = wave::kGravity;
  double x0_ = 0, x1_ = 0, length_ = 0, breadth_ = 0, deck_z_ = 0, x_centre_ = 0;
  double bulwark_ = 0, port_area_ = 0;
  Eigen::Vector3d cg_ = Eigen::Vector3d::Zero();
  std::array<double, kSamples> xs_{}, half_{}, zs_{};  // sample stations: x, deck half-breadth, deck z
};

}  // namespace shipsim::hull
