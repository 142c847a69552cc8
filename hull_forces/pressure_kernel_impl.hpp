// The kernels of pressure_kernel.hpp, written with GCC vector extensions of the native width W
// (SHIPSIM_KERNEL_WIDTH doubles: 8 for AVX-512, 4 for AVX2, 2 for SSE2; wider generic vectors are
// split badly). Included by one translation unit per instruction set (pressure_kernel_<isa>.cpp,
// compiled with its -march) inside namespace SHIPSIM_KERNEL_ISA; pressure_kernel.cpp picks one at
// run time. No libm, no library templates and no inline function shared with other translation
// units in here (one compiled with AVX-512 could be linked into the SSE2 code): cos and exp are the
// polynomials below, so no relaxed-math flag is needed and nothing depends on errno or rounding
// modes. Everything but the tables has internal linkage.
#include <cstdint>
#if defined(__AVX512F__)
#include <immintrin.h>  // gathers only; its inline functions are always inlined (gnu_inline)
#endif

#include "pressure_kernel.hpp"

#if defined(__GNUC__) && !defined(__clang__)
// Vector arguments of the always-inlined helpers never cross an ABI boundary.
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

#if !defined(SHIPSIM_KERNEL_ISA) || !defined(SHIPSIM_KERNEL_NAME) || !defined(SHIPSIM_KERNEL_WIDTH)
#error "define SHIPSIM_KERNEL_ISA, SHIPSIM_KERNEL_NAME and SHIPSIM_KERNEL_WIDTH before including"
#endif

namespace shipsim::hull::kernel::SHIPSIM_KERNEL_ISA {
namespace {

constexpr int W = SHIPSIM_KERNEL_WIDTH;
static_assert(kLanes % W == 0);
using vd = double __attribute__((vector_size(8 * W)));
using vl = std::int64_t __attribute__((vector_size(8 * W)));
using vb = std::int8_t __attribute__((vector_size(W)));

// x + kRound - kRound rounds x to an integer (|x| < 2^51) in the default rounding mode.
constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52

[[gnu::always_inline]] inline vd load(const double* p) {
  vd v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
[[gnu::always_inline]] inline void store(double* p, vd v) { __builtin_memcpy(p, &v, sizeof v); }

// Polynomials: Horner's rule (fewest operations: for many components, where throughput counts) or
// Estrin's scheme (dependency chain of 4 instead of 10 steps: for a single component, where the
// latency of a block counts). The two round differently in the last bits only.
template <bool kEstrin>
[[gnu::always_inline]] inline vd polynomial10(vd x, const double (&c)[11]) {
  if constexpr (kEstrin) {
    const vd x2 = x * x, x4 = x2 * x2, x8 = x4 * x4;
    const vd f0 = (c[0] + c[1] * x) + (c[2] + c[3] * x) * x2;
    const vd f1 = (c[4] + c[5] * x) + (c[6] + c[7] * x) * x2;
    const vd f2 = (c[8] + c[9] * x) + c[10] * x2;
    return (f0 + f1 * x4) + f2 * x8;
  } else {
    vd p = c[10] * x + c[9];
    for (int i = 8; i >= 0; --i) p = p * x + c[i];
    return p;
  }
}

// cos(2 pi u): u is reduced exactly to w in [-1/2, 1/2], then an even polynomial of degree 20 in w
// (Chebyshev-economised in w^2 on [0, 1/4]; truncation 3e-17, rounding about 1e-15 absolute).
template <bool kEstrin>
[[gnu::always_inline]] inline vd cos_turns(vd u) {
  static constexpr double c[11] = {
      1.0, -1.97392088021786840e+01, 6.49393940226631514e+01, -8.54568172063725768e+01,
      6.02446413615834260e+01, -2.64262565908435256e+01, 7.90353412488166551e+00,
      -1.71437386070049858e+00, 2.81924624657987011e-01, -3.61380935268342945e-02,
      3.35975799332395662e-03};
  const vd w = u - ((u + kRound) - kRound);
  return polynomial10<kEstrin>(w * w, c);
}

// 2^x for |x| <= 1000 (clamped): x = n + f with f in [-1/2, 1/2], a degree-10 polynomial for 2^f
// (Chebyshev-economised; 2e-16 relative), and n added to the exponent bits.
template <bool kEstrin>
[[gnu::always_inline]] inline vd exp2_clamped(vd x) {
  static constexpr double c[11] = {
      1.0, 6.93147180559949949e-01, 2.40226506959101582e-01, 5.55041086644476808e-02,
      9.61812910758725291e-03, 1.33335582301706275e-03, 1.54035304637279824e-04,
      1.52526572571860414e-05, 1.32154325342541177e-06, 1.02086908359303703e-07,
      7.07419456261310491e-09};
  x = x > -1000.0 ? x : -1000.0;
  x = x < 1000.0 ? x : 1000.0;
  const vd t = x + kRound;
  const vd p = polynomial10<kEstrin>(x - (t - kRound), c);
  // The low bits of t hold n (two's complement), so t's bits shifted left by 52 are n << 52.
  return __builtin_bit_cast(vd, __builtin_bit_cast(vl, p) + (__builtin_bit_cast(vl, t) << 52));
}

// base[idx[l]] for the W lanes (the masked gathers: the unmasked ones trip GCC 12's
// -Wuninitialized inside the intrinsics header). At W = 4 scalar loads: the 18 AVX2 gathers of a
// cut block (vgatherdpd) cost the cut correction 30 % more than four loads and inserts each on
// the AMD Zen 3 this was measured on (perf, relative to the unchanged vertex pass); the values
// loaded, hence the results, are the same.
[[gnu::always_inline]] inline vd gather(const double* base, const std::int32_t* idx) {
#if SHIPSIM_KERNEL_WIDTH == 8 && defined(__AVX512F__)
  const __m256i i = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(idx));
  return __builtin_bit_cast(vd, _mm512_mask_i32gather_pd(_mm512_setzero_pd(), 0xff, i, base, 8));
#else
  double v[W];
  for (int l = 0; l < W; ++l) v[l] = base[idx[l]];
  return load(v);
#endif
}

// The lanes of a comparison as W bytes 0/1 (the first W bytes of the word); non-zero if any is set.
[[gnu::always_inline]] inline std::uint64_t lane_bytes(vl m) {
  const vb b = __builtin_convertvector(m, vb) & 1;
  std::uint64_t r = 0;
  __builtin_memcpy(&r, &b, sizeof b);
  return r;
}

struct Position {
  vd rx, ry;  // earth x, y relative to the mesh origin [m]
  vd z;       // earth z [m]
};

[[gnu::always_inline]] inline Position position(const Vertices& v, const Frame& f, std::size_t o) {
  const vd bx = load(v.x + o), by = load(v.y + o), bz = load(v.z + o);
  const double* R = f.R;
  return {R[0] * bx + R[1] * by + R[2] * bz, R[3] * bx + R[4] * by + R[5] * bz,
          f.z0 + (R[6] * bx + R[7] * by + R[8] * bz)};
}

// a_i cos(theta_i) for component i.
template <bool kEstrin = false>
[[gnu::always_inline]] inline vd wave_term(const Components& c, int i, const Position& p) {
  return c.amp[i] * cos_turns<kEstrin>(c.u0[i] + c.kx[i] * p.rx + c.ky[i] * p.ry);
}

// Vertical decay F_i(d): exp(-k d) in deep water, cosh(k (h - d)) / cosh(k h) written as
// exp(-k d) (1 + exp(-2 k (h - d))) / (1 + exp(-2 k h)) (no overflow for large k h).
template <bool kEstrin = false>
[[gnu::always_inline]] inline vd decay(const Components& c, int i, bool deep, vd d) {
  const vd e = exp2_clamped<kEstrin>(c.kl[i] * d);
  if (deep) return e;
  return e * (1.0 + exp2_clamped<kEstrin>((2.0 * c.kl[i]) * (c.depth - d))) * c.inv[i];
}

struct Vec3 {
  vd x, y, z;
};
[[gnu::always_inline]] inline Vec3 select(vl m, const Vec3& a, const Vec3& b) {
  return {m ? a.x : b.x, m ? a.y : b.y, m ? a.z : b.z};
}
[[gnu::always_inline]] inline Vec3 lerp(const Vec3& a, const Vec3& b, vd s) {
  return {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), a.z + s * (b.z - a.z)};
}
[[gnu::always_inline]] inline vd dist2(const Vec3& a, const Vec3& b) {
  const vd dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return dx * dx + dy * dy + dz * dz;
}

// A corner of a piece of a cut triangle: position, static and wave pressure.
struct Corner {
  Vec3 r;
  vd s, w;
};
[[gnu::always_inline]] inline Corner select(vl m, const Corner& a, const Corner& b) {
  return {select(m, a.r, b.r), m ? a.s : b.s, m ? a.w : b.w};
}

// Running sums over the pieces of cut triangles: alpha-weighted pressure sums (force =
// delta S / 3) and moment levers (moment = G / 12 x S), static and wave, and the wet fraction.
struct PieceSums {
  vd ds = {}, dw = {}, frac = {};
  Vec3 gs = {}, gw = {};
  [[gnu::always_inline]] void add(vd alpha, const Corner& a, const Corner& b, const Corner& c) {
    const vd P = a.s + b.s + c.s, Q = a.w + b.w + c.w;
    ds += alpha * P;
    dw += alpha * Q;
    frac += alpha;
    const vd sa = alpha * (P + a.s), sb = alpha * (P + b.s), sc = alpha * (P + c.s);
    const vd wa = alpha * (Q + a.w), wb = alpha * (Q + b.w), wc = alpha * (Q + c.w);
    gs.x += sa * a.r.x + sb * b.r.x + sc * c.r.x;
    gs.y += sa * a.r.y + sb * b.r.y + sc * c.r.y;
    gs.z += sa * a.r.z + sb * b.r.z + sc * c.r.z;
    gw.x += wa * a.r.x + wb * b.r.x + wc * c.r.x;
    gw.y += wa * a.r.y + wb * b.r.y + wc * c.r.y;
    gw.z += wa * a.r.z + wb * b.r.z + wc * c.r.z;
  }
};

// kSingle: exactly one component (a regular wave), with the short-chain polynomials; otherwise
// c.n components (0 with precomputed sums from the chunked passes).
template <bool kSingle>
void vertex_loop(const Vertices& v, const Frame& f, const Components& c, const double* zeta_in,
                 const double* dyn_in, Results& out) {
  vd cached[kSingle ? 1 : kMaxComponents];  // a_i cos(theta_i) of the block, kept for the pressure
  vd acc[13] = {};
  const double rg_ramp = f.rho_g * f.ramp;
  const int n = kSingle ? 1 : c.n;
  // Local copies of the array pointers, so that the stores below do not force reloading them.
  const double* const w[7] = {v.w[0], v.w[1], v.w[2], v.w[3], v.w[4], v.w[5], v.w[6]};
  double* const depth_out = out.depth;
  double* const pw_out = out.p_wave;
  double* const ps_out = out.p_static;
  std::uint8_t* const wet_out = out.wet;
  const std::size_t blocks = v.blocks * (kLanes / W);
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t o = b * W;
    const Position p = position(v, f, o);
    vd zeta = zeta_in ? load(zeta_in + o) : vd{};
    for (int i = 0; i < n; ++i) {
      const vd t = wave_term<kSingle>(c, i, p);
      cached[i] = t;
      zeta += t;
    }
    const vd d = p.z + f.ramp * zeta;
    const vl wet = d > 0.0;
    const std::uint64_t wet_bytes = lane_bytes(wet);
    __builtin_memcpy(wet_out + o, &wet_bytes, W);
    vd dyn = {};
    if (wet_bytes) {  // a dry block needs no pressure
      if (dyn_in) {
        dyn = load(dyn_in + o);
      } else if (f.deep) {
        for (int i = 0; i < n; ++i) dyn += decay<kSingle>(c, i, true, d) * cached[i];
      } else {
        for (int i = 0; i < n; ++i) dyn += decay<kSingle>(c, i, false, d) * cached[i];
      }
    }
    const vd ps = f.rho_g * p.z;
    const vd zero = {};
    const vd pw = wet ? rg_ramp * dyn : zero;
    const vd ps_wet = wet ? ps : zero;
    const vd one_wet = wet ? zero + 1.0 : zero;
    store(depth_out + o, d);
    store(ps_out + o, ps);
    store(pw_out + o, pw);
    if (!wet_bytes) continue;  // nothing to add
    for (int k = 0; k < 6; ++k) {
      const vd wk = load(w[k] + o);
      acc[k] += ps_wet * wk;
      acc[6 + k] += pw * wk;
    }
    acc[12] += one_wet * load(w[6] + o);
  }
  // Lanes summed in a fixed order: deterministic.
  for (int k = 0; k < 13; ++k) {
    double s = 0;
    for (int l = 0; l < W; ++l) s += acc[k][l];
    out.sums[k] = s;
  }
}

void vertex_pass(const Vertices& v, const Frame& f, const Components& c, const double* zeta_in,
                 const double* dyn_in, Results& out) {
  if (c.n == 1) {
    vertex_loop<true>(v, f, c, zeta_in, dyn_in, out);
  } else {
    vertex_loop<false>(v, f, c, zeta_in, dyn_in, out);
  }
}

void elevation_pass(const Vertices& v, const Frame& f, const Components& c, double* zeta) {
  const std::size_t blocks = v.blocks * (kLanes / W);
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t o = b * W;
    const Position p = position(v, f, o);
    vd s = load(zeta + o);
    for (int i = 0; i < c.n; ++i) s += wave_term(c, i, p);
    store(zeta + o, s);
  }
}

void dynamic_pass(const Vertices& v, const Frame& f, const Components& c, const double* zeta,
                  double* dyn) {
  const std::size_t blocks = v.blocks * (kLanes / W);
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t o = b * W;
    const Position p = position(v, f, o);
    const vd d = p.z + f.ramp * load(zeta + o);
    if (!lane_bytes(d > 0.0)) continue;
    vd s = load(dyn + o);
    for (int i = 0; i < c.n; ++i) s += decay(c, i, f.deep, d) * wave_term(c, i, p);
    store(dyn + o, s);
  }
}

template <bool kOneWet>
void cut_block(const CutInputs& in, const CutBlock& b, double* lanes) {
  double sums[13][kLanes];
  for (int o = 0; o < kLanes; o += W) {
    Corner c[3];
    vd d[3];
    for (int k = 0; k < 3; ++k) {
      const std::int32_t* i = b.corner[k] + o;
      c[k] = {{gather(in.x, i), gather(in.y, i), gather(in.z, i)}, gather(in.p_static, i),
              gather(in.p_wave, i)};
      d[k] = gather(in.depth, i);
    }
    // The crossings on the edges from corner 0, each wet + s (dry - wet) with
    // s = d_wet / (d_wet - d_dry) (the reference's `crossing`), with zero total pressure there:
    // wave pressure = -static.
    Corner q[2];
    vd s[2];
    for (int e = 0; e < 2; ++e) {
      const Corner& wet = kOneWet ? c[0] : c[e + 1];
      const Corner& dry = kOneWet ? c[e + 1] : c[0];
      const vd dw = kOneWet ? d[0] : d[e + 1], dd = kOneWet ? d[e + 1] : d[0];
      s[e] = dw / (dw - dd);
      const vd p = wet.s + s[e] * (dry.s - wet.s);
      q[e] = {lerp(wet.r, dry.r, s[e]), p, -p};
    }
    // Minus what the weights counted: the wet corners' pressures (P static, Q wave, per corner
    // k the factor of r_k), the wave pressure being 0 where dry.
    PieceSums sum;
    vd P, Q, ks[3], kw[3];
    if constexpr (kOneWet) {
      // The piece (0, q0, q1).
      sum.add(s[0] * s[1], c[0], q[0], q[1]);
      P = c[0].s;
      Q = c[0].w;
      ks[0] = 2.0 * P, ks[1] = ks[2] = P;
      kw[0] = 2.0 * Q, kw[1] = kw[2] = Q;
    } else {
      // The quad (q0, 1, 2, q1) split along its shorter diagonal, as (q0, 1, 2) + (q0, 2, q1) or
      // as (q0, 1, q1) + (1, 2, q1).
      const vl short_q0 = dist2(c[2].r, q[0].r) <= dist2(q[1].r, c[1].r);
      sum.add(short_q0 ? s[0] : s[0] * (1.0 - s[1]), q[0], c[1], select(short_q0, c[2], q[1]));
      sum.add(short_q0 ? (1.0 - s[0]) * s[1] : s[1], select(short_q0, q[0], c[1]), c[2], q[1]);
      P = c[1].s + c[2].s;
      Q = c[1].w + c[2].w;
      ks[0] = P, ks[1] = P + c[1].s, ks[2] = P + c[2].s;
      kw[0] = Q, kw[1] = Q + c[1].w, kw[2] = Q + c[2].w;
    }
    sum.ds -= P;
    sum.dw -= Q;
    for (int k = 0; k < 3; ++k) {
      sum.gs.x -= ks[k] * c[k].r.x;
      sum.gs.y -= ks[k] * c[k].r.y;
      sum.gs.z -= ks[k] * c[k].r.z;
      sum.gw.x -= kw[k] * c[k].r.x;
      sum.gw.y -= kw[k] * c[k].r.y;
      sum.gw.z -= kw[k] * c[k].r.z;
    }
    // Area vector of the parent, S = (r1 - r0) x (r2 - r0) / 2.
    const vd ax = c[1].r.x - c[0].r.x, ay = c[1].r.y - c[0].r.y, az = c[1].r.z - c[0].r.z;
    const vd bx = c[2].r.x - c[0].r.x, by = c[2].r.y - c[0].r.y, bz = c[2].r.z - c[0].r.z;
    const vd Sx = 0.5 * (ay * bz - az * by), Sy = 0.5 * (az * bx - ax * bz),
             Sz = 0.5 * (ax * by - ay * bx);
    // (Multiplications by 1/3 and 1/12, not divisions: those would dominate the block.)
    constexpr double third = 1.0 / 3.0, twelfth = 1.0 / 12.0;
    const vd fs = sum.ds * third, fw = sum.dw * third;
    const Vec3 gs = {sum.gs.x * twelfth, sum.gs.y * twelfth, sum.gs.z * twelfth};
    const Vec3 gw = {sum.gw.x * twelfth, sum.gw.y * twelfth, sum.gw.z * twelfth};
    const vd add[13] = {fs * Sx, fs * Sy, fs * Sz,
                        gs.y * Sz - gs.z * Sy, gs.z * Sx - gs.x * Sz, gs.x * Sy - gs.y * Sx,
                        fw * Sx, fw * Sy, fw * Sz,
                        gw.y * Sz - gw.z * Sy, gw.z * Sx - gw.x * Sz, gw.x * Sy - gw.y * Sx,
                        (sum.frac - (kOneWet ? third : 2.0 * third)) * load(b.area + o)};
    for (int k = 0; k < 13; ++k) store(sums[k] + o, add[k]);
  }
  // (Accumulated here rather than in the loop above: GCC 12 -O3 miscompiles that at W = 2.)
  for (int k = 0; k < 13; ++k) {
    for (int l = 0; l < kLanes; ++l) lanes[k * kLanes + l] += sums[k][l];
  }
}

void cut_pass(const CutInputs& in, const CutBlock& b, double* lanes) {
  if (b.one_wet) {
    cut_block<true>(in, b, lanes);
  } else {
    cut_block<false>(in, b, lanes);
  }
}

}  // namespace

extern const Table table = {&vertex_pass, &elevation_pass, &dynamic_pass, &cut_pass,
                            SHIPSIM_KERNEL_NAME};

}  // namespace shipsim::hull::kernel::SHIPSIM_KERNEL_ISA
