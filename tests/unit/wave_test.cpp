#include <gtest/gtest.h>

#include <cmath>

#include "shipsim/wave_field.hpp"
#include "shipsim/wave_message.hpp"

using namespace shipsim;
using namespace shipsim::wave;

TEST(Waves, DispersionRelation) {
  for (double h : {5.0, 20.0, 100.0}) {
    for (double T : {4.0, 8.0, 14.0}) {
      const double w = 2 * kPi / T;
      const double k = wavenumber_from_omega(w, h);
      EXPECT_NEAR(kGravity * k * std::tanh(k * h), w * w, 1e-12 * w * w) << h << " " << T;
      EXPECT_NEAR(omega_from_wavenumber(k, h), w, 1e-12);
    }
  }
  EXPECT_DOUBLE_EQ(wavenumber_from_omega(1.0, 0.0), 1.0 / kGravity);
}

TEST(Waves, RegularWaveElevationAndPhase) {
  const WaveField f = regular_wave(2.0, 8.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
  const Kinematics kin(f);
  EXPECT_NEAR(kin.elevation(0, 0, 0), 1.0, 1e-15);  // crest at the origin at t = 0
  const double lambda = 2 * kPi / f.components[0].k;
  EXPECT_NEAR(kin.elevation(lambda / 2, 0, 0), -1.0, 1e-12);  // trough half a length on
  EXPECT_NEAR(kin.elevation(0, 0, 2.0), 0.0, 1e-12);          // a quarter period later
  // Direction: travelling north (x), so the crest moves to +x.
  EXPECT_NEAR(kin.elevation(lambda / 4, 0, 2.0), 1.0, 1e-12);
}

TEST(Waves, PressureVanishesOnTheSurfaceAndDecaysWithSmithExponent) {
  const WaveField f = regular_wave(3.0, 7.0, 0.4, 0.3, 0.0, 0.0, 0.0, 0.0);
  const Kinematics kin(f);
  const double k = f.components[0].k;
  for (double t : {0.0, 1.3, 2.9}) {
    const double zeta = kin.elevation(10, 5, t);
    EXPECT_NEAR(kin.pressure(10, 5, -zeta, t), 0.0, 1e-8);
  }
  // Below the surface the dynamic pressure decays as exp(-k d), d the depth below the surface.
  const double t = 0.0;
  const double zeta = kin.elevation(0, 0, t);
  const double rg = kWaterDensity * kGravity;
  for (double d : {1.0, 4.0, 10.0}) {
    const double z = d - zeta;
    const double dyn = kin.pressure(0, 0, z, t) / rg - z;
    EXPECT_NEAR(dyn, zeta * std::exp(-k * d), 1e-12);
  }
}

TEST(Waves, RampStartsSmoothly) {
  WaveField f = regular_wave(2.0, 8.0, 0.0, 0.0, 0.0, 0.0, 0.0, 10.0);
  EXPECT_DOUBLE_EQ(f.ramp(0.0), 0.0);
  EXPECT_NEAR(f.ramp(5.0), 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(f.ramp(10.0), 1.0);
}

TEST(Waves, CurrentDopplerShift) {
  // Waves travelling with a following current of 1 m/s: omega_abs = omega_0 + k U.
  const WaveField f = regular_wave(1.0, 8.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0);
  const double w0 = 2 * kPi / 8.0;
  EXPECT_NEAR(f.components[0].omega, w0 + f.components[0].k * 1.0, 1e-14);
}

TEST(Waves, MessageRoundTripIsExactAndRejectsGarbage) {
  const WaveField f = regular_wave(2.5, 9.0, 1.1, 0.2, 30.0, 0.5, 2.0, 4.0);
  WaveField g;
  ASSERT_TRUE(from_message(to_message(f, 0, 0), g));
  EXPECT_EQ(g.components[0].k, f.components[0].k);
  EXPECT_EQ(g.components[0].omega, f.components[0].omega);
  auto m = to_message(f, 0, 0);
  m.amplitude_m[0] = std::nan("");
  EXPECT_FALSE(from_message(m, g));
  m = to_message(f, 0, 0);
  m.num_components = 3;  // arrays do not match
  EXPECT_FALSE(from_message(m, g));
}

TEST(Waves, HugeFiniteDepthIsDeepWaterWithoutOverflow) {
  // k h far beyond cosh's overflow (~710): the finite-depth forms must give the deep-water values.
  for (double depth : {1e4, 1e7}) {
    const WaveField deep = regular_wave(2.0, 6.0, 0.5, 0.2, 0.0, 0.0, 0.0, 0.0);
    const WaveField finite = regular_wave(2.0, 6.0, 0.5, 0.2, depth, 0.0, 0.0, 0.0);
    ASSERT_GT(finite.components[0].k * depth, 1000.0);
    const Kinematics kd(deep), kf(finite);
    for (double z : {-0.5, 0.0, 3.0, 20.0}) {
      const double pd = kd.pressure(3, 4, z, 1.1), pf = kf.pressure(3, 4, z, 1.1);
      ASSERT_TRUE(std::isfinite(pf)) << depth << " " << z;
      EXPECT_NEAR(pf, pd, 1e-9 * std::max(1.0, std::abs(pd)));
      double vd[3], vf[3];
      kd.velocity(3, 4, z, 1.1, vd);
      kf.velocity(3, 4, z, 1.1, vf);
      for (int i = 0; i < 3; ++i) {
        ASSERT_TRUE(std::isfinite(vf[i]));
        EXPECT_NEAR(vf[i], vd[i], 1e-12);
      }
    }
  }
  // And a moderate depth still equals the textbook cosh/sinh ratios.
  const double h = 30.0;
  const WaveField f = regular_wave(2.0, 8.0, 0.0, 0.0, h, 0.0, 0.0, 0.0);
  const Kinematics kin(f);
  const double k = f.components[0].k;
  const double zeta = kin.elevation(0, 0, 0);
  const double d = 5.0;
  const double dyn = kin.pressure(0, 0, d - zeta, 0) / (kWaterDensity * kGravity) - (d - zeta);
  EXPECT_NEAR(dyn, zeta * std::cosh(k * (h - d)) / std::cosh(k * h), 1e-12);
}
