#include "shipsim/froude_krylov.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "shipsim/ship_state.hpp"

namespace shipsim::hull {
namespace {

constexpr double kRhoG = wave::kWaterDensity * wave::kGravity;

// A point of a clipped triangle: body position and the two pressures there.
struct Node {
  Eigen::Vector3d r;
  double ps;  // static pressure
  double pt;  // total pressure
};

// Adds the exact integral of a linearly varying pressure over triangle (a, b, c):
// F = -n int p dA, M = -int r x p n dA, with int p dA = A (pa + pb + pc)/3 and
// int p r dA = A/12 [ (pa + pb + pc)(ra + rb + rc) + pa ra + pb rb + pc rc ].
inline void add_triangle(const Node& a, const Node& b, const Node& c, PressureForce& out) {
  const Eigen::Vector3d S = 0.5 * (b.r - a.r).cross(c.r - a.r);  // area vector, outward
  const double area = S.norm();
  if (area <= 0) return;
  out.wetted_area += area;
  const Eigen::Vector3d rsum = a.r + b.r + c.r;
  const double ps = a.ps + b.ps + c.ps;
  const double pt = a.pt + b.pt + c.pt;
  const Eigen::Vector3d prs = (ps * rsum + a.ps * a.r + b.ps * b.r + c.ps * c.r) / 12.0;
  const Eigen::Vector3d prt = (pt * rsum + a.pt * a.r + b.pt * b.r + c.pt * c.r) / 12.0;
  // With S = A n: F = -S p_mean, M = -(int p r dA) x n = -(prs x S).
  out.static_force -= S * (ps / 3.0);
  out.static_moment -= prs.cross(S);
  out.wave_force -= S * ((pt - ps) / 3.0);
  out.wave_moment -= (prt - prs).cross(S);
}

inline Node crossing(const Node& wet, double dw, const Node& dry, double dd) {
  const double s = dw / (dw - dd);  // depth is zero here; so is the total pressure
  return Node{wet.r + s * (dry.r - wet.r), wet.ps + s * (dry.ps - wet.ps), 0.0};
}

}  // namespace

PressureIntegrator::PressureIntegrator(const HullMesh& mesh)
    : mesh_(mesh),
      depth_(mesh.vertices.size()),
      p_static_(mesh.vertices.size()),
      p_total_(mesh.vertices.size()) {}

void PressureIntegrator::integrate(const wave::WaveField& field, double t, const Pose& pose,
                                   PressureForce& out) {
  out = PressureForce{};
  const Eigen::Matrix3d R = body_to_earth(pose.phi, pose.theta, pose.psi);
  const double ramp = field.ramp(t);
  const bool deep = field.deep();
  const size_t nv = mesh_.vertices.size();
  for (size_t i = 0; i < nv; ++i) {
    const Eigen::Vector3d e = pose.position + R * mesh_.vertices[i];
    double zeta = 0;
    for (const auto& c : field.components) {
      zeta += c.amplitude * std::cos(c.k * (e.x() * std::cos(c.direction) +
                                            e.y() * std::sin(c.direction)) -
                                     c.omega * t + c.phase);
    }
    zeta *= ramp;
    const double d = e.z() + zeta;
    depth_[i] = d;
    p_static_[i] = kRhoG * e.z();
    if (d <= 0) {
      p_total_[i] = 0;
      continue;
    }
    double dyn = 0;
    for (const auto& c : field.components) {
      const double decay = deep ? std::exp(-c.k * d)
                                : std::cosh(c.k * (field.depth - d)) / std::cosh(c.k * field.depth);
      dyn += c.amplitude * decay *
             std::cos(c.k * (e.x() * std::cos(c.direction) + e.y() * std::sin(c.direction)) -
                      c.omega * t + c.phase);
    }
    p_total_[i] = kRhoG * (e.z() + ramp * dyn);
  }
  for (const auto& tri : mesh_.triangles) {
    Node n[3];
    double d[3];
    int wet = 0;
    for (int k = 0; k < 3; ++k) {
      const auto v = static_cast<size_t>(tri[static_cast<size_t>(k)]);
      n[k] = Node{mesh_.vertices[v], p_static_[v], p_total_[v]};
      d[k] = depth_[v];
      wet += d[k] > 0;
    }
    if (wet == 0) continue;
    if (wet == 3) {
      add_triangle(n[0], n[1], n[2], out);
      continue;
    }
    // Rotate so the odd vertex (the single wet one, or the single dry one) comes first, keeping
    // the winding.
    int odd = 0;
    for (int k = 0; k < 3; ++k) {
      if ((d[k] > 0) == (wet == 1)) odd = k;
    }
    const Node& a = n[odd];
    const Node& b = n[(odd + 1) % 3];
    const Node& c = n[(odd + 2) % 3];
    const double da = d[odd], db = d[(odd + 1) % 3], dc = d[(odd + 2) % 3];
    if (wet == 1) {
      add_triangle(a, crossing(a, da, b, db), crossing(a, da, c, dc), out);
    } else {
      const Node ab = crossing(b, db, a, da);
      const Node ac = crossing(c, dc, a, da);
      // Split the wet quad (ab, b, c, ac) along its shorter diagonal: a choice that does not
      // depend on the vertex order, so mirror-image triangles give mirror-image integrals.
      if ((c.r - ab.r).squaredNorm() <= (ac.r - b.r).squaredNorm()) {
        add_triangle(ab, b, c, out);
        add_triangle(ab, c, ac, out);
      } else {
        add_triangle(ab, b, ac, out);
        add_triangle(b, c, ac, out);
      }
    }
  }
}

CalmVolume PressureIntegrator::calm_volume(const Pose& pose) const {
  // V = sum over the wetted surface of z n_z dA, z_B V = sum z^2/2 n_z dA, x_B V = sum x z n_z dA
  // (earth axes; the waterplane cap at z = 0 adds nothing to any of them).
  const Eigen::Matrix3d R = body_to_earth(pose.phi, pose.theta, pose.psi);
  CalmVolume cv;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  auto add = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector3d S = 0.5 * (b - a).cross(c - a);
    const double sz = a.z() + b.z() + c.z();
    // int f g dA = A/12 (sum f_i g_i + sum f_i sum g_i) for linear f, g; here with n_z A = S_z.
    auto bilinear = [&](double fa, double fb, double fc) {
      return S.z() * (fa * a.z() + fb * b.z() + fc * c.z() + (fa + fb + fc) * sz) / 12.0;
    };
    cv.volume += S.z() * sz / 3.0;
    moment.x() += bilinear(a.x(), b.x(), c.x());
    moment.y() += bilinear(a.y(), b.y(), c.y());
    moment.z() += 0.5 * bilinear(a.z(), b.z(), c.z());
  };
  for (const auto& tri : mesh_.triangles) {
    Eigen::Vector3d e[3];
    int wet = 0;
    for (int k = 0; k < 3; ++k) {
      e[k] = pose.position + R * mesh_.vertices[static_cast<size_t>(tri[static_cast<size_t>(k)])];
      wet += e[k].z() > 0;
    }
    if (wet == 0) continue;
    if (wet == 3) {
      add(e[0], e[1], e[2]);
      continue;
    }
    int odd = 0;
    for (int k = 0; k < 3; ++k) {
      if ((e[k].z() > 0) == (wet == 1)) odd = k;
    }
    const Eigen::Vector3d& a = e[odd];
    const Eigen::Vector3d& b = e[(odd + 1) % 3];
    const Eigen::Vector3d& c = e[(odd + 2) % 3];
    auto cross_at = [](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
      return Eigen::Vector3d(p + (p.z() / (p.z() - q.z())) * (q - p));
    };
    if (wet == 1) {
      add(a, cross_at(a, b), cross_at(a, c));
    } else {
      const Eigen::Vector3d ab = cross_at(b, a), ac = cross_at(c, a);
      add(ab, b, c);
      add(ab, c, ac);
    }
  }
  // div(z e_z) = 1: the bottom (z > 0, n_z > 0) contributes positively.
  if (cv.volume > 0) cv.centroid = moment / cv.volume;
  return cv;
}

}  // namespace shipsim::hull
