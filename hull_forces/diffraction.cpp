#include "shipsim/diffraction.hpp"

#include <algorithm>
#include <cmath>

#include "shipsim/strip_theory.hpp"

namespace shipsim::hull {
namespace {
// Target clones for the two loops along the hull: the same arithmetic in the same order for
// every ISA (this file is compiled without FMA contraction), so results do not depend on the CPU.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SHIPSIM_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define SHIPSIM_CLONES
#endif

// C_m += g_m cos(theta), S_m += g_m sin(theta) for one station, every component (inlined into
// each clone of its callers); the accumulators are separate restrict parameters so the loop
// vectorises.
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline void accumulate8(int nc, const double* __restrict g1, const double* __restrict g2,
                        const double* __restrict g3, const double* __restrict g4,
                        const double* __restrict er, const double* __restrict ei,
                        double* __restrict c1, double* __restrict c2, double* __restrict c3,
                        double* __restrict c4, double* __restrict s1, double* __restrict s2,
                        double* __restrict s3, double* __restrict s4) {
  for (int c = 0; c < nc; ++c) {
    c1[c] += g1[c] * er[c];
    c2[c] += g2[c] * er[c];
    c3[c] += g3[c] * er[c];
    c4[c] += g4[c] * er[c];
    s1[c] += g1[c] * ei[c];
    s2[c] += g2[c] * ei[c];
    s3[c] += g3[c] * ei[c];
    s4[c] += g4[c] * ei[c];
  }
}
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline void accumulate(int nc, const double* g1, const double* g2, const double* g3,
                       const double* g4, const double* er, const double* ei, double* C) {
  accumulate8(nc, g1, g2, g3, g4, er, ei, C, C + nc, C + 2 * nc, C + 3 * nc, C + 4 * nc,
              C + 5 * nc, C + 6 * nc, C + 7 * nc);
}

SHIPSIM_CLONES void accumulate_station(int nc, const double* g1, const double* g2,
                                       const double* g3, const double* g4, const double* er,
                                       const double* ei, double* C) {
  accumulate(nc, g1, g2, g3, g4, er, ei, C);
}

// Every station of an evenly spaced hull: accumulate, then advance each component's phase by
// beta dx (a complex rotation); leaves the bow station's phase in er, ei.
SHIPSIM_CLONES void along_hull(int ns, int nc, const double* __restrict g1,
                               const double* __restrict g2, const double* __restrict g3,
                               const double* __restrict g4, const double* __restrict dr,
                               const double* __restrict di, double* __restrict er,
                               double* __restrict ei, double* __restrict C) {
  for (int j = 0; j < ns; ++j) {
    const size_t base = static_cast<size_t>(j) * nc;
    accumulate(nc, g1 + base, g2 + base, g3 + base, g4 + base, er, ei, C);
    if (j == ns - 1) break;
    for (int c = 0; c < nc; ++c) {
      const double nr = er[c] * dr[c] - ei[c] * di[c];
      ei[c] = er[c] * di[c] + ei[c] * dr[c];
      er[c] = nr;
    }
  }
}

// cosh(k(h - d))/cosh(k h) (or exp(-k d) in deep water) in a form that cannot overflow.
double decay(double k, double d, double depth) {
  if (depth <= 0) return std::exp(-k * d);
  return std::exp(-k * d) * (1.0 + std::exp(-2.0 * k * (depth - d))) /
         (1.0 + std::exp(-2.0 * k * depth));
}
}  // namespace

Diffraction::Diffraction(const HullGeometry& g, double draft, double lcg, double kg) {
  const auto& secs = g.sections;
  for (size_t j = 0; j < secs.size(); ++j) {
    DiffractionStation s;
    if (j > 0) s.weight += 0.5 * (secs[j].x - secs[j - 1].x);
    if (j + 1 < secs.size()) s.weight += 0.5 * (secs[j + 1].x - secs[j].x);
    s.x = secs[j].x - lcg;
    const SectionAtDraft sd = section_at_draft(secs[j], draft);
    s.m_y = lewis_section(sd.beam, sd.draft, sd.area, wave::kWaterDensity).a22_zero;
    // As in strip_added_mass: the sway added-mass force of a section acts at its mid-draft.
    s.z_a = kg - (draft + secs[j].points.front().z) / 2;
    s.depth = 0.5 * sd.draft;
    st_.push_back(s);
  }
  prepare_stations();
}

Diffraction::Diffraction(std::vector<DiffractionStation> stations) : st_(std::move(stations)) {
  prepare_stations();
}

void Diffraction::prepare_stations() {
  ns_ = static_cast<int>(st_.size());
  even_ = ns_ >= 2;
  if (ns_ >= 2) {
    dx_ = (st_.back().x - st_.front().x) / (ns_ - 1);
    for (int j = 1; j < ns_; ++j) {
      if (std::abs(st_[j].x - st_[j - 1].x - dx_) > 1e-9 * std::abs(st_.back().x - st_[0].x)) {
        even_ = false;
      }
    }
  }
}

void Diffraction::set_wave_field(const wave::WaveField& field) {
  nc_ = static_cast<int>(field.components.size());
  ramp_s_ = field.ramp_s;
  k_.resize(nc_);
  om_.resize(nc_);
  cd_.resize(nc_);
  sd_.resize(nc_);
  ph_.resize(nc_);
  amp_.resize(nc_);
  for (int c = 0; c < nc_; ++c) {
    const auto& w = field.components[c];
    k_[c] = w.k;
    om_[c] = w.omega;
    cd_[c] = std::cos(w.direction);
    sd_[c] = std::sin(w.direction);
    ph_[c] = w.phase;
    amp_[c] = w.amplitude * wave::omega_from_wavenumber(w.k, field.depth);  // intrinsic
  }
  const size_t n = static_cast<size_t>(nc_) * ns_;
  g1_.assign(n, 0.0);
  g2_.assign(n, 0.0);
  g3_.assign(n, 0.0);
  g4_.assign(n, 0.0);
  decay_ap_.assign(nc_, 0.0);
  decay_fp_.assign(nc_, 0.0);
  for (int j = 0; j < ns_; ++j) {
    const DiffractionStation& s = st_[j];
    // dz_a/dx by differences (one-sided at the ends), for the roll moment's convective part.
    double dz = 0;
    if (ns_ >= 2) {
      const int a = std::max(j - 1, 0), b = std::min(j + 1, ns_ - 1);
      dz = (st_[b].z_a - st_[a].z_a) / (st_[b].x - st_[a].x);
    }
    for (int c = 0; c < nc_; ++c) {
      const double f = decay(k_[c], s.depth, field.depth);
      const size_t i = static_cast<size_t>(j) * nc_ + c;
      const double wm = s.weight * s.m_y * f;
      g1_[i] = wm;
      g2_[i] = wm * s.x;
      g3_[i] = wm * s.z_a;
      g4_[i] = wm * dz;
      if (j == 0) decay_ap_[c] = f;
      if (j == ns_ - 1) decay_fp_[c] = f;
    }
  }
  er_.assign(nc_, 0.0);
  ei_.assign(nc_, 0.0);
  dr_.assign(nc_, 0.0);
  di_.assign(nc_, 0.0);
  acc_.assign(8 * static_cast<size_t>(nc_), 0.0);
}

Vector6 Diffraction::force(double t, const StateVector& y, double u_r) {
  Vector6 out = Vector6::Zero();
  if (nc_ == 0 || ns_ == 0) return out;
  // Start-up ramp r(t) = (1 - cos(pi t/T))/2 and its rate (wave_field.hpp).
  double r = 1, r_dot = 0;
  if (ramp_s_ > 0 && t < ramp_s_) {
    if (t <= 0) return out;
    r = 0.5 * (1.0 - std::cos(kPi * t / ramp_s_));
    r_dot = 0.5 * kPi / ramp_s_ * std::sin(kPi * t / ramp_s_);
  }
  const Eigen::Matrix3d R = body_to_earth(y(idx::phi), y(idx::theta), y(idx::psi));
  const Eigen::Vector3d v_ground = R * y.segment<3>(idx::u);
  const double X = y(idx::x), Y = y(idx::y);
  const double x0 = st_.front().x;
  // Body y axis in earth axes: the lateral projection of the particle velocity.
  const double s_v = R(2, 1);  // of the downward (NED z) component

  // C1..C4, S1..S4 (structure of arrays, so the loops along the hull vectorise): acc_[m nc + c].
  double* __restrict C = acc_.data();
  const int nc = nc_;
  double v_ap = 0, v_fp = 0;  // lateral particle velocity at the end stations
  std::fill(acc_.begin(), acc_.end(), 0.0);
  for (int c = 0; c < nc_; ++c) {
    // Phase at station x: alpha + beta x (stations lie on the body x axis).
    const double alpha = k_[c] * (X * cd_[c] + Y * sd_[c]) - om_[c] * t + ph_[c];
    const double beta = k_[c] * (R(0, 0) * cd_[c] + R(1, 0) * sd_[c]);
    const double th0 = alpha + beta * x0;
    er_[c] = std::cos(th0);
    ei_[c] = std::sin(th0);
    const double s_h = R(0, 1) * cd_[c] + R(1, 1) * sd_[c];
    v_ap += r * amp_[c] * decay_ap_[c] * (s_h * er_[c] - s_v * ei_[c]);
    if (even_) {
      dr_[c] = std::cos(beta * dx_);
      di_[c] = std::sin(beta * dx_);
    } else {
      dr_[c] = beta;  // the fallback below evaluates each station's phase directly
      di_[c] = alpha;
    }
  }
  // Encounter-frequency sums along the hull: C_m = sum_j g_m cos(theta_j), S_m = sum_j g_m sin.
  if (even_) {
    along_hull(ns_, nc, g1_.data(), g2_.data(), g3_.data(), g4_.data(), dr_.data(), di_.data(),
               er_.data(), ei_.data(), C);
  } else {
    for (int j = 0; j < ns_; ++j) {
      const size_t base = static_cast<size_t>(j) * nc_;
      if (j > 0) {
        for (int c = 0; c < nc_; ++c) {
          const double th = di_[c] + dr_[c] * st_[j].x;
          er_[c] = std::cos(th);
          ei_[c] = std::sin(th);
        }
      }
      accumulate_station(nc, g1_.data() + base, g2_.data() + base, g3_.data() + base,
                         g4_.data() + base, er_.data(), ei_.data(), C);
    }
  }

  const DiffractionStation& ap = st_.front();
  const DiffractionStation& fp = st_.back();
  double y_d = 0, n_d = 0, k_d = 0;
  for (int c = 0; c < nc_; ++c) {
    const double s_h = R(0, 1) * cd_[c] + R(1, 1) * sd_[c];
    const double omega_e = om_[c] - k_[c] * (v_ground.x() * cd_[c] + v_ground.y() * sd_[c]);
    const double A = amp_[c];
    double a[8];
    for (int m = 0; m < 8; ++m) a[m] = C[m * nc + c];
    // v_y = A F (s_h cos th - s_v sin th); at a body-fixed station d th/dt = -omega_e, so
    // dv_y/dt = A F omega_e (s_h sin th + s_v cos th) (times the ramp, plus the ramp's rate).
    auto dv = [&](int m) {
      return A * (r * omega_e * (s_h * a[4 + m] + s_v * a[m]) +
                  r_dot * (s_h * a[m] - s_v * a[4 + m]));
    };
    auto v = [&](int m) { return r * A * (s_h * a[m] - s_v * a[4 + m]); };
    y_d += dv(0);
    n_d += dv(1) + u_r * v(0);
    k_d -= dv(2) + u_r * v(3);
    // The bow station's phase is left in er_/ei_ by the loop along the hull.
    v_fp += r * A * decay_fp_[c] * (s_h * er_[c] - s_v * ei_[c]);
  }
  // The convective end terms -U [q m_y v_w]_AP^FP (q = 1, x, z_a).
  const double mv_fp = fp.m_y * v_fp, mv_ap = ap.m_y * v_ap;
  y_d -= u_r * (mv_fp - mv_ap);
  n_d -= u_r * (fp.x * mv_fp - ap.x * mv_ap);
  k_d += u_r * (fp.z_a * mv_fp - ap.z_a * mv_ap);
  out(1) = y_d;
  out(3) = k_d;
  out(5) = n_d;
  return out;
}

}  // namespace shipsim::hull
