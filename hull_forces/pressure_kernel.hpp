// The vectorised passes of PressureIntegrator::integrate (internal to shipsim_hull). The vertex
// pass computes the earth position, wave elevation, depth below the local surface and incident
// pressure at every mesh vertex, and the per-vertex weighted sums that give the exact integral over
// every fully wet triangle; the cut pass replaces what those sums counted for each triangle the
// surface cuts (froude_krylov.cpp finds them) by the exact integral over its wet part.
//
// Vertices come in blocks of kLanes (arrays padded with zero-weight vertices). cos and exp are
// evaluated by polynomials in plain arithmetic (no libm, no relaxed-math flags), so a result
// depends only on the inputs and on the instruction set picked for this CPU (FMA or not; see
// table()), never on timing or threads: the in-process run and the LCM processes compute
// bit-identical forces.
#pragma once

#include <cstddef>
#include <cstdint>

namespace shipsim::hull::kernel {

constexpr int kLanes = 8;
// Components handled in one pass; larger seas are processed in chunks of this size (slower: the
// cosines are then computed twice instead of being kept for the pressure).
constexpr int kMaxComponents = 256;

// Per-call constants of up to kMaxComponents wave components. Phases are in turns (cycles):
// theta / (2 pi) = u0 + kx (x - x0) + ky (y - y0) about the pose origin (x0, y0).
struct Components {
  int n = 0;
  const double* u0 = nullptr;   // phase at the pose origin, reduced to [-1/2, 1/2] [turns]
  const double* kx = nullptr;   // k cos(chi) / 2 pi [turns/m]
  const double* ky = nullptr;   // k sin(chi) / 2 pi [turns/m]
  const double* amp = nullptr;  // amplitude [m]
  const double* kl = nullptr;   // -k log2(e): exp(-k d) = 2^(kl d)
  const double* inv = nullptr;  // finite depth: 1 / (1 + exp(-2 k h))
  double depth = 0;             // finite depth h [m] (used when !deep)
};

struct Frame {
  double R[9] = {};  // body to earth, row-major
  double z0 = 0;     // earth z of the mesh origin [m]
  double ramp = 1;   // start-up ramp factor
  double rho_g = 0;  // [Pa/m]
  bool deep = true;
};

// Constant per-vertex data (padded to whole blocks).
struct Vertices {
  std::size_t blocks = 0;
  const double* x = nullptr;  // body coordinates [m]
  const double* y = nullptr;
  const double* z = nullptr;
  // Integration weights: the force is -sum p w_f, the moment -sum p w_m and the wetted area
  // sum w_a over the wet vertices, for every triangle whose corners are all wet.
  const double* w[7] = {};  // w_f (x, y, z), w_m (x, y, z), w_a
};

// Per-vertex results (padded arrays) and the sums over the wet vertices.
struct Results {
  double* depth = nullptr;      // below the local surface (> 0: wet) [m]
  double* p_static = nullptr;   // rho g z_earth [Pa]
  double* p_wave = nullptr;     // rho g ramp sum a F(d) cos(theta), 0 where dry [Pa]
  std::uint8_t* wet = nullptr;  // 1 where depth > 0
  // sum p_static w_f (3), sum p_static w_m (3), sum p_wave w_f (3), sum p_wave w_m (3), sum w_a.
  double sums[13] = {};
};

// kLanes triangles the surface cuts, all with one wet corner or all with one dry corner, as
// kernel-order vertex indices rotated so that corner 0 is that odd corner. Unused lanes point at
// two dummy vertices past the padded arrays (depth 1 and -1, all else 0): corners (wet, dry, dry)
// or (dry, wet, wet), area 0, which contribute exactly nothing.
struct CutBlock {
  std::int32_t corner[3][kLanes];
  double area[kLanes];
  bool one_wet = true;  // corner 0 is the only wet corner (else the only dry one)
};
// The per-vertex arrays the cut correction reads (body coordinates and Results).
struct CutInputs {
  const double *x, *y, *z, *depth, *p_static, *p_wave;
};

// One implementation of the passes below per instruction set (pressure_kernel_impl.hpp).
struct Table {
  // The whole vertex pass for one chunk of components holding the entire sea. With c.n == 0 the
  // elevation sums and dynamic sums come from `zeta_in` / `dyn_in` (the chunked passes below).
  void (*vertex_pass)(const Vertices& v, const Frame& f, const Components& c,
                      const double* zeta_in, const double* dyn_in, Results& out);
  // Chunked seas: zeta += sum a cos(theta) (unramped) for one chunk ...
  void (*elevation_pass)(const Vertices& v, const Frame& f, const Components& c, double* zeta);
  // ... then dyn += sum a F(d) cos(theta) with d from the complete zeta.
  void (*dynamic_pass)(const Vertices& v, const Frame& f, const Components& c, const double* zeta,
                       double* dyn);
  // Adds to `lanes` (13 x kLanes, the layout of Results::sums per lane) the exact integral over
  // the wet part of each triangle of the block minus what the per-vertex weights counted for it
  // (its wet corners' pressures), the wet part split exactly as integrate_reference splits it.
  void (*cut_pass)(const CutInputs& in, const CutBlock& b, double* lanes);
  const char* name;  // "x86-64-v4", "x86-64-v3", "x86-64" or "generic"
};

// The best implementation this CPU runs, chosen once per process. The environment variable
// SHIPSIM_KERNEL_ISA (one of the names above) asks for a lower one, for tests and benchmarks;
// it is ignored if the CPU lacks it. Results differ between implementations by rounding only
// (FMA or not), so every process of a run must see the same setting.
const Table& table();

namespace x86_64_v4 { extern const Table table; }  // compiled with -march=x86-64-v4 (AVX-512)
namespace x86_64_v3 { extern const Table table; }  // -march=x86-64-v3 (AVX2, FMA)
namespace baseline { extern const Table table; }   // the build's default flags

}  // namespace shipsim::hull::kernel
