// The fast pressure integration (vectorised vertex pass, per-vertex weights, only cut triangles
// clipped) against the straightforward reference evaluation kept in the library, on random poses
// in calm water, regular waves and irregular multi-component seas; plus determinism and no heap
// allocation inside integrate().
#include <gtest/gtest.h>

#include "allocation_counter.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>
#include <cstdio>
#include <random>

#include "shipsim/config.hpp"
#include "shipsim/froude_krylov.hpp"
#include "shipsim/hull_geometry.hpp"
#include "shipsim/hull_mesh.hpp"
#include "pressure_kernel.hpp"

#include <Eigen/Geometry>


using namespace shipsim;
using namespace shipsim::hull;

namespace {

struct Ship {
  HullMesh mesh;
  double draft = 0, length = 0, area = 0;
};

// The mesh about a point at the draft's waterline height above the keel, so z ~ 0 floats it.
Ship ship(const std::string& spec, int stations, int pps) {
  const HullGeometry g =
      load_hull(spec, std::string(SHIPSIM_SOURCE_DIR) + "/scenarios", stations, pps);
  Ship s;
  s.mesh = build_mesh(g);
  s.mesh.translate(Eigen::Vector3d(0.5 * g.lpp, 0.0, -g.design_draft));
  s.draft = g.design_draft;
  s.length = g.lpp;
  for (const auto& t : s.mesh.triangles) {
    const auto& a = s.mesh.vertices[static_cast<size_t>(t[0])];
    s.area += 0.5 * (s.mesh.vertices[static_cast<size_t>(t[1])] - a)
                        .cross(s.mesh.vertices[static_cast<size_t>(t[2])] - a)
                        .norm();
  }
  return s;
}

// A random sea of n components: frequencies 0.3-2 rad/s, significant amplitudes, any direction.
wave::WaveField random_sea(std::mt19937_64& rng, int n, double height, double depth = 0) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  wave::WaveField f;
  f.depth = depth;
  for (int i = 0; i < n; ++i) {
    wave::Component c;
    c.omega = 0.3 + 1.7 * u(rng);
    c.k = wave::wavenumber_from_omega(c.omega, depth);
    c.amplitude = 0.5 * height * (0.2 + u(rng)) / std::sqrt(static_cast<double>(n));
    c.direction = 2 * kPi * u(rng);
    c.phase = 2 * kPi * u(rng);
    f.components.push_back(c);
  }
  return f;
}

Pose random_pose(std::mt19937_64& rng, const Ship& s) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Pose p;
  p.position = Eigen::Vector3d(200 * u(rng), 200 * u(rng), 0.3 * s.draft * u(rng));
  p.phi = 0.7 * u(rng);
  p.theta = 0.1 * u(rng);
  p.psi = kPi * u(rng);
  return p;
}

// Largest difference of any force (moment) component relative to the force scale (times the
// ship length).
double disagreement(const PressureForce& a, const PressureForce& b, double length) {
  const double f = a.static_force.norm() + a.wave_force.norm();
  const double m = f * length;
  double e = 0;
  e = std::max(e, (a.static_force - b.static_force).lpNorm<Eigen::Infinity>() / f);
  e = std::max(e, (a.wave_force - b.wave_force).lpNorm<Eigen::Infinity>() / f);
  e = std::max(e, (a.static_moment - b.static_moment).lpNorm<Eigen::Infinity>() / m);
  e = std::max(e, (a.wave_moment - b.wave_moment).lpNorm<Eigen::Infinity>() / m);
  e = std::max(e, std::abs(a.wetted_area - b.wetted_area) / a.wetted_area);
  return e;
}

void expect_agreement(const Ship& s, const wave::WaveField& sea, int poses, std::uint64_t seed,
                      const std::string& what) {
  PressureIntegrator fast(s.mesh), ref(s.mesh);
  std::mt19937_64 rng(seed);
  double worst = 0;
  int clipped = 0;
  for (int i = 0; i < poses; ++i) {
    const Pose p = random_pose(rng, s);
    const double t = 300.0 * std::uniform_real_distribution<double>(0, 1)(rng);
    PressureForce a, b;
    ref.integrate_reference(sea, t, p, a);
    fast.integrate(sea, t, p, b);
    ASSERT_GT(a.wetted_area, 0) << what;
    clipped += a.wetted_area < 0.999 * s.area;  // the surface cuts the hull
    const double e = disagreement(a, b, s.length);
    worst = std::max(worst, e);
    EXPECT_LT(e, 1e-12) << what << ", pose " << i;
  }
  EXPECT_GT(clipped, 0);
  ::testing::Test::RecordProperty(what, std::to_string(worst));
  std::printf("%-28s worst disagreement %.2e\n", what.c_str(), worst);
}

}  // namespace

// The kernel these tests exercise: the highest the CPU runs, or the one SHIPSIM_KERNEL_ISA names
// (ctest runs the binary once per level). pressure_kernel.cpp falls back to a lower kernel when the
// CPU lacks the one asked for; testing that one again under the asked name would claim a test of a
// kernel that never ran, so each test is skipped instead, with the reason.
class PressureKernel : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* asked = std::getenv("SHIPSIM_KERNEL_ISA");
    const char* running = kernel::table().name;
    if (asked != nullptr && std::strcmp(asked, running) != 0) {
      GTEST_SKIP() << "SHIPSIM_KERNEL_ISA=" << asked << " asks for a kernel this CPU cannot run "
                   << "(it lacks the instructions: " << running << " would run instead)";
    }
    std::printf("pressure kernel: %s\n", running);
  }
};

TEST_F(PressureKernel, AgreesWithReferenceInCalmWaterAndRegularWaves) {
  const Ship fv = ship("../hulls/fishing_vessel.hull", 41, 16);
  expect_agreement(fv, wave::WaveField{}, 40, 1, "calm");
  expect_agreement(fv, wave::regular_wave(2.0, 9.0, 0.5 * kPi, 0.3, 0, 0, 0, 0), 40, 2, "regular");
  expect_agreement(fv, wave::regular_wave(4.0, 5.0, 0.2, 0.0, 0, 0, 0, 20.0), 40, 3,
                   "steep regular with ramp");
}

TEST_F(PressureKernel, AgreesWithReferenceInIrregularSeas) {
  const Ship fv = ship("../hulls/fishing_vessel.hull", 41, 16);
  std::mt19937_64 rng(7);
  expect_agreement(fv, random_sea(rng, 50, 3.0), 25, 4, "50 components");
  expect_agreement(fv, random_sea(rng, 200, 3.0), 10, 5, "200 components");
  // More components than one kernel chunk: the chunked passes.
  expect_agreement(fv, random_sea(rng, 600, 3.0), 5, 6, "600 components");
  expect_agreement(fv, random_sea(rng, 20, 2.0, 15.0), 20, 8, "finite depth 15 m");
}

TEST_F(PressureKernel, AgreesWithReferenceOnBuiltInHullsAndUnstructuredMeshes) {
  std::mt19937_64 rng(11);
  const Ship box = ship("box:L=40,B=8,D=4,T=2", 21, 12);
  expect_agreement(box, random_sea(rng, 30, 2.0), 20, 12, "box");
  const Ship wigley = ship("wigley:L=3,B=0.3,T=0.1875,D=0.25", 31, 16);
  expect_agreement(wigley, random_sea(rng, 10, 0.1), 20, 13, "wigley");
  // Shuffled triangles: not the ring layout build_mesh makes, so every triangle is classified.
  Ship shuffled = ship("../hulls/fishing_vessel.hull", 21, 10);
  std::shuffle(shuffled.mesh.triangles.begin(), shuffled.mesh.triangles.end(), rng);
  expect_agreement(shuffled, random_sea(rng, 30, 3.0), 20, 14, "unstructured");
}

TEST_F(PressureKernel, LargeHeelAndCapsizedPosesAgree) {
  const Ship fv = ship("../hulls/fishing_vessel.hull", 41, 16);
  std::mt19937_64 rng(21);
  const wave::WaveField sea = random_sea(rng, 40, 3.0);
  PressureIntegrator fast(fv.mesh);
  for (double phi : {1.2, 1.6, 2.5, kPi}) {
    Pose p;
    p.position.z() = -0.5;
    p.phi = phi;
    PressureForce a, b;
    fast.integrate_reference(sea, 17.0, p, a);
    fast.integrate(sea, 17.0, p, b);
    EXPECT_LT(disagreement(a, b, fv.length), 1e-12) << phi;
  }
}

TEST_F(PressureKernel, DeterministicAndAllocationFree) {
  const Ship fv = ship("../hulls/fishing_vessel.hull", 41, 16);
  std::mt19937_64 rng(31);
  const wave::WaveField small = random_sea(rng, 60, 3.0), large = random_sea(rng, 400, 3.0);
  PressureIntegrator a(fv.mesh), b(fv.mesh);
  const Pose p = random_pose(rng, fv);
  PressureForce fa, fb, fc;
  a.integrate(small, 5.0, p, fa);  // warm-up (first use of the direction cache)
  b.integrate(large, 5.0, p, fb);
  b.integrate(small, 5.0, p, fb);
  const long before = shipsim::testing::allocation_count();
  for (int i = 0; i < 3; ++i) {
    a.integrate(small, 5.0, p, fc);
    a.integrate(large, 5.0, p, fc);
    a.integrate(small, 5.0, p, fc);
  }
  EXPECT_EQ(shipsim::testing::allocation_count() - before, 0);
  // Bit-identical whatever ran before and on which integrator.
  EXPECT_EQ(fa.static_force, fb.static_force);
  EXPECT_EQ(fa.wave_force, fb.wave_force);
  EXPECT_EQ(fa.wave_moment, fc.wave_moment);
  EXPECT_EQ(fa.wetted_area, fc.wetted_area);
}

// The cut-triangle search by bit masks (the default) against the former scalar search: they must
// hand the same triangles to the correction in the same order, so the results are bit-identical
// (not merely close). Random poses with heavy heel, capsized and emerging or submerged hulls, on
// ring meshes of fewer and more than 64 sections (one and several 63-quad words per ring row),
// and an unstructured mesh (no rings: every triangle classified).
TEST_F(PressureKernel, MaskCutSearchIsBitIdenticalToScalarSearch) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Ship shuffled = ship("../hulls/fishing_vessel.hull", 21, 10);
  std::shuffle(shuffled.mesh.triangles.begin(), shuffled.mesh.triangles.end(), rng);
  const Ship ships[] = {ship("../hulls/fishing_vessel.hull", 41, 16),
                        ship("../hulls/fishing_vessel.hull", 81, 16),
                        ship("../hulls/fishing_vessel.hull", 130, 8),
                        ship("box:L=40,B=8,D=4,T=2", 21, 12), shuffled};
  const wave::WaveField seas[] = {wave::WaveField{},
                                  wave::regular_wave(2.0, 9.0, 0.5 * kPi, 0.3, 0, 0, 0, 0),
                                  random_sea(rng, 30, 4.0)};
  int compared = 0, cut = 0;
  for (const Ship& s : ships) {
    PressureIntegrator masks(s.mesh), scalar(s.mesh);
    scalar.set_cut_search(PressureIntegrator::CutSearch::scalar);
    for (const auto& sea : seas) {
      for (int i = 0; i < 30; ++i) {
        Pose p;
        p.position = Eigen::Vector3d(200 * u(rng), 200 * u(rng), 1.5 * s.draft * u(rng));
        p.phi = i % 3 == 0 ? kPi * u(rng) : 0.9 * u(rng);  // a third anywhere up to capsized
        p.theta = 0.15 * u(rng);
        p.psi = kPi * u(rng);
        const double t = 100.0 * (1.0 + u(rng));
        PressureForce a, b;
        masks.integrate(sea, t, p, a);
        scalar.integrate(sea, t, p, b);
        EXPECT_EQ(a.static_force, b.static_force) << i;
        EXPECT_EQ(a.static_moment, b.static_moment) << i;
        EXPECT_EQ(a.wave_force, b.wave_force) << i;
        EXPECT_EQ(a.wave_moment, b.wave_moment) << i;
        EXPECT_EQ(a.wetted_area, b.wetted_area) << i;
        ++compared;
        cut += a.wetted_area > 0 && a.wetted_area < 0.999 * s.area;
      }
    }
  }
  // Most poses cut the hull (the rest are dry or submerged: those must agree too).
  EXPECT_GT(cut, compared / 2);
}
