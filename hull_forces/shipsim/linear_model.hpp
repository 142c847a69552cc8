// The paper's linear model (Yeak & Maimun, eqs. 16-17): constant coefficients,
//   sum_k (M_RB + A)_jk x''_k + sum_k b_jk x'_k + sum_k c_jk x_k = F_j,
// with x the deviation of (x, y, z, phi, theta, psi) from the calm equilibrium and F the wave
// excitation (the incident-wave pressure on the mean wetted hull, plus the diffraction force) and
// the manoeuvring, rudder and propulsion forces. (Eq. 20 as printed multiplies velocities by
// displacements; eq. 17 is the consistent form and is what is integrated.)
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "shipsim/config.hpp"
#include "shipsim/hull_mesh.hpp"
#include "shipsim/ship_state.hpp"
#include "shipsim/wave_field.hpp"

namespace shipsim::hull {

// A 6x6 matrix from a scenario value: empty (nullopt), 6 numbers (the diagonal) or 36 numbers
// (row by row), separated by commas and/or spaces. "" when `text` is acceptable, else what is.
std::string check_matrix_text(const std::string& text);
std::optional<Matrix6> parse_matrix(const std::string& text);

// Froude-Krylov force of the incident wave on the mean (calm-equilibrium) wetted hull: linear in
// the wave amplitude. The mean wetted surface is the part of the mesh below z = 0 at the
// equilibrium heave and trim, cut into triangles and integrated with one centroid point each
// (the pressure varies little over a triangle); the hull's horizontal position and heading follow
// the state. Not optimised (cost: triangles x components cosines).
class LinearFroudeKrylov {
 public:
  LinearFroudeKrylov() = default;
  LinearFroudeKrylov(const HullMesh& mesh, double z_eq, double theta_eq);
  void set_wave_field(const wave::WaveField& field);
  Vector6 force(double t, const StateVector& y) const;

 private:
  struct Panel {
    Eigen::Vector3d area;    // outward area vector, body axes [m^2]
    Eigen::Vector3d moment;  // centroid (about G) x area [m^3]
    double ex = 0, ey = 0;   // centroid's horizontal offset from G at zero heading [m]
    double depth = 0;        // below the calm surface [m]
  };
  std::vector<Panel> panels_;
  wave::WaveField field_;
  std::vector<double> decay_;  // panel-major, per component
};

}  // namespace shipsim::hull
