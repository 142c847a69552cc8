// The frame conventions of docs/references/architecture.md §4: NED earth axes, body x forward, y starboard, z down,
// Euler ZYX; roll positive starboard down.
#include <gtest/gtest.h>

#include "shipsim/config.hpp"
#include <Eigen/LU>

#include "shipsim/ship_state.hpp"

using namespace shipsim;

TEST(Frames, PositiveRollPutsStarboardDown) {
  const Eigen::Vector3d starboard = body_to_earth(deg2rad(10), 0, 0) * Eigen::Vector3d(0, 1, 0);
  EXPECT_GT(starboard.z(), 0.0);  // NED z is down
}

TEST(Frames, PositivePitchPutsBowUp) {
  const Eigen::Vector3d bow = body_to_earth(0, deg2rad(5), 0) * Eigen::Vector3d(1, 0, 0);
  EXPECT_LT(bow.z(), 0.0);
}

TEST(Frames, PositiveYawTurnsBowToStarboard) {
  const Eigen::Vector3d bow = body_to_earth(0, 0, deg2rad(30)) * Eigen::Vector3d(1, 0, 0);
  EXPECT_GT(bow.y(), 0.0);  // toward east from north
}

TEST(Frames, RotationIsOrthonormalAndRatesMatch) {
  const double phi = 0.7, theta = -0.3, psi = 2.1;
  const Eigen::Matrix3d R = body_to_earth(phi, theta, psi);
  EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
  // A pure body roll rate p moves only phi when theta = 0.
  const Eigen::Vector3d rates = euler_rate_matrix(phi, 0.0) * Eigen::Vector3d(1, 0, 0);
  EXPECT_NEAR(rates.x(), 1.0, 1e-15);
  EXPECT_NEAR(rates.y(), 0.0, 1e-15);
  EXPECT_NEAR(rates.z(), 0.0, 1e-15);
}

TEST(Frames, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(-3 * kPi / 2), kPi / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(0.25), 0.25, 1e-15);
}
