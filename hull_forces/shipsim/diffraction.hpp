// Wave diffraction force by the low-encounter-frequency slender-body model (Ohkusu 1986; Umeda
// 1999; docs/references/ship_physics.md §3.7): the lateral force per unit length is the
// momentum of the zero-frequency sway added mass m_y(x) carried by the incident lateral particle
// velocity v_w at the section's mean depth, followed along the flow past the section,
//   f_y(x, t) = (d/dt - U d/dx) [ m_y(x) v_w(x, t) ],
// integrated over the length into sway, yaw and roll:
//   Y_D = int m_y dv_w/dt dx - U [m_y v_w]_AP^FP
//   N_D = int x m_y dv_w/dt dx - U [x m_y v_w]_AP^FP + U int m_y v_w dx
//   K_D = -int z_a f_y dx   (z_a: body z of the section's mid-draft, where its sway added mass acts)
// Only the scattered part: the incident-wave (Froude-Krylov) pressure is integrated over the
// wetted hull elsewhere (froude_krylov.hpp), so nothing is counted twice. d/dt is taken at a
// body-fixed station, so each component enters at its encounter frequency
// omega_e = omega - k . V_G (V_G over ground; with a current omega is Doppler-shifted, so only the
// speed through the water counts). Linear in the wave amplitude.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "shipsim/hull_geometry.hpp"
#include "shipsim/ship_state.hpp"
#include "shipsim/wave_field.hpp"

namespace shipsim::hull {

struct DiffractionStation {
  double x = 0;       // forward of G [m]
  double weight = 0;  // trapezoidal length weight [m]
  double m_y = 0;     // zero-frequency sway added mass per length (Lewis, section 3.2) [kg/m]
  double z_a = 0;     // body z (down) of the mid-draft point below G [m]
  double depth = 0;   // mean depth of the section below the calm surface, half its draft [m]
};

class Diffraction {
 public:
  Diffraction() = default;
  // Stations of a hull floating level at `draft` (above the baseline) with G at (lcg, 0, kg) in
  // hull coordinates.
  Diffraction(const HullGeometry& g, double draft, double lcg, double kg);
  explicit Diffraction(std::vector<DiffractionStation> stations);

  // Precomputes the per-component, per-station tables (allocates; not in the force path).
  void set_wave_field(const wave::WaveField& field);

  // Sway, yaw and roll diffraction (body axes, about G) at time t for the state y; `u_r` is the
  // forward speed through the water. Entries 0, 2 and 4 are zero. No allocation.
  Vector6 force(double t, const StateVector& y, double u_r);

  const std::vector<DiffractionStation>& stations() const { return st_; }

 private:
  void prepare_stations();

  std::vector<DiffractionStation> st_;
  bool even_ = false;  // stations evenly spaced: the phase along the hull by recurrence
  double dx_ = 0;
  int nc_ = 0, ns_ = 0;
  double ramp_s_ = 0;
  // Per component c: wave number, absolute frequency, direction cosines, phase, and the orbital
  // velocity amplitude at the surface a_c omega0_c [m/s].
  std::vector<double> k_, om_, cd_, sd_, ph_, amp_;
  // Per station j and component c (index j * nc + c): weight * m_y * decay_c(depth_j), times
  // 1, x_j, z_a,j and dz_a/dx (g1 .. g4); and decay_c at the two end stations.
  std::vector<double> g1_, g2_, g3_, g4_, decay_ap_, decay_fp_;
  // Scratch (sized in set_wave_field, so force() does not allocate).
  std::vector<double> er_, ei_, dr_, di_, acc_;
};

}  // namespace shipsim::hull
