// forces.added_mass_form: the mass-matrix form solves (M_RB + A) nu' = tau; lagged-rhs (the
// paper's eq. 17 read literally) divides by the diagonal and takes the coupled accelerations from
// the previous evaluation. Evaluated again and again at one state it is a Jacobi iteration: it
// must start at diag(M)^-1 tau, converge to the mass-matrix answer where the spectral radius of
// diag(M)^-1 offdiag(M) is below 1, and diverge where it is above.
#include <gtest/gtest.h>

#include <cmath>

#include "constant_forces.hpp"
#include "shipsim/ship_dynamics.hpp"

using namespace shipsim;

namespace {

using test_forces::ConstantForces;

// A ship at rest (no Coriolis terms), heave-pitch coupled by a_35 = a_53 = c sqrt(M33 M55):
// the Jacobi matrix of the (heave, pitch) block has eigenvalues +-c.
HullProperties coupled_ship(double c) {
  HullProperties p;
  p.mass = 1e6;
  p.inertia = Eigen::Vector3d(1e8, 5e9, 5e9).asDiagonal();
  p.added_mass = Matrix6::Zero();
  p.added_mass(2, 2) = 1e6;  // M33 = 2e6
  p.added_mass(4, 4) = 3e9;  // M55 = 8e9
  p.added_mass(2, 4) = p.added_mass(4, 2) = c * std::sqrt(2e6 * 8e9);
  return p;
}

// |nu'_lagged - nu'_mass| after k evaluations at one state.
double lagged_gap_after(double c, int k, Vector6* first = nullptr) {
  ConstantForces f;
  f.tau << 0, 0, 1e6, 0, 2e8, 0;
  const HullProperties props = coupled_ship(c);
  ShipDynamics exact(props, f), lagged(props, f);
  lagged.set_added_mass_form(ShipDynamics::AddedMassForm::kLaggedRhs);
  ode::Mat y = ode::Mat::Zero(kStateSize, 1), fe(kStateSize, 1), fl(kStateSize, 1);
  const double t = 0;
  exact.rhs(1, &t, y, fe);
  for (int i = 0; i < k; ++i) {
    lagged.rhs(1, &t, y, fl);
    if (i == 0 && first) *first = fl.col(0).segment<6>(idx::nu);
  }
  return (fl.col(0).segment<6>(idx::nu) - fe.col(0).segment<6>(idx::nu)).norm();
}

}  // namespace

TEST(AddedMassForm, LaggedRhsStartsFromTheDiagonal) {
  Vector6 first;
  lagged_gap_after(0.5, 1, &first);
  EXPECT_DOUBLE_EQ(first(2), 1e6 / 2e6);  // tau_3 / M33: no coupled acceleration known yet
  EXPECT_DOUBLE_EQ(first(4), 2e8 / 8e9);
}

TEST(AddedMassForm, LaggedRhsConvergesToTheMassMatrixBelowSpectralRadiusOne) {
  ConstantForces f;
  ShipDynamics d(coupled_ship(0.5), f);
  EXPECT_NEAR(d.lagged_spectral_radius(), 0.5, 1e-12);
  // Error factor 0.5 per evaluation: after 60, 0.5^60 ~ 1e-18 of the first gap (~0.3).
  EXPECT_LT(lagged_gap_after(0.5, 60), 1e-15);
  EXPECT_GT(lagged_gap_after(0.5, 5), 1e-3) << "five evaluations are not yet the answer";
}

TEST(AddedMassForm, LaggedRhsDivergesAboveSpectralRadiusOne) {
  ConstantForces f;
  ShipDynamics d(coupled_ship(1.4), f);
  EXPECT_NEAR(d.lagged_spectral_radius(), 1.4, 1e-12);
  EXPECT_GT(lagged_gap_after(1.4, 40), 1e4 * lagged_gap_after(1.4, 10));  // 1.4^30 = 2.4e4
}
