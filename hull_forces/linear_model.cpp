#include "shipsim/linear_model.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include <Eigen/Geometry>

namespace shipsim::hull {
namespace {
bool split_numbers(const std::string& text, std::vector<double>& out) {
  out.clear();
  size_t i = 0;
  while (i < text.size()) {
    if (text[i] == ',' || text[i] == ' ' || text[i] == '\t') {
      ++i;
      continue;
    }
    size_t j = i;
    while (j < text.size() && text[j] != ',' && text[j] != ' ' && text[j] != '\t') ++j;
    const std::string tok = text.substr(i, j - i);
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(tok.c_str(), &end);
    if (errno != 0 || end != tok.c_str() + tok.size() || !std::isfinite(v)) return false;
    out.push_back(v);
    i = j;
  }
  return true;
}
}  // namespace

std::optional<Matrix6> parse_matrix(const std::string& text) {
  std::vector<double> v;
  if (!split_numbers(text, v) || v.empty()) return std::nullopt;
  Matrix6 m = Matrix6::Zero();
  if (v.size() == 6) {
    for (int i = 0; i < 6; ++i) m(i, i) = v[i];
  } else if (v.size() == 36) {
    for (int i = 0; i < 6; ++i)
      for (int k = 0; k < 6; ++k) m(i, k) = v[6 * i + k];
  } else {
    return std::nullopt;
  }
  return m;
}

LinearFroudeKrylov::LinearFroudeKrylov(const HullMesh& mesh, double z_eq, double theta_eq) {
  const Eigen::Matrix3d R = body_to_earth(0, theta_eq, 0);
  const Eigen::Vector3d origin(0, 0, z_eq);
  for (const auto& t : mesh.triangles) {
    // The triangle clipped to z_earth >= 0 (below the calm surface), as a polygon in body axes.
    std::array<Eigen::Vector3d, 3> vb = {mesh.vertices[t[0]], mesh.vertices[t[1]],
                                         mesh.vertices[t[2]]};
    std::array<double, 3> d;
    for (int i = 0; i < 3; ++i) d[i] = (R * vb[i] + origin).z();
    std::vector<Eigen::Vector3d> poly;
    for (int i = 0; i < 3; ++i) {
      const int n = (i + 1) % 3;
      if (d[i] >= 0) poly.push_back(vb[i]);
      if ((d[i] >= 0) != (d[n] >= 0)) {
        const double s = d[i] / (d[i] - d[n]);
        poly.push_back(vb[i] + s * (vb[n] - vb[i]));
      }
    }
    for (size_t i = 1; i + 1 < poly.size(); ++i) {
      Panel p;
      const Eigen::Vector3d c = (poly[0] + poly[i] + poly[i + 1]) / 3.0;
      p.area = 0.5 * (poly[i] - poly[0]).cross(poly[i + 1] - poly[0]);
      if (p.area.norm() == 0) continue;
      p.moment = c.cross(p.area);
      const Eigen::Vector3d e = R * c + origin;
      p.ex = e.x();
      p.ey = e.y();
      p.depth = std::max(e.z(), 0.0);
      panels_.push_back(p);
    }
  }
}

void LinearFroudeKrylov::set_wave_field(const wave::WaveField& field) {
  field_ = field;
  const size_t nc = field.components.size();
  decay_.assign(panels_.size() * nc, 0.0);
  for (size_t i = 0; i < panels_.size(); ++i) {
    for (size_t c = 0; c < nc; ++c) {
      const double k = field.components[c].k, d = panels_[i].depth, h = field.depth;
      // cosh(k(h - d))/cosh(k h) in a form that cannot overflow (exp(-k d) in deep water).
      decay_[i * nc + c] = h <= 0 ? std::exp(-k * d)
                                  : std::exp(-k * d) * (1 + std::exp(-2 * k * (h - d))) /
                                        (1 + std::exp(-2 * k * h));
    }
  }
}

Vector6 LinearFroudeKrylov::force(double t, const StateVector& y) const {
  Vector6 out = Vector6::Zero();
  const size_t nc = field_.components.size();
  if (nc == 0) return out;
  const double r = field_.ramp(t);
  const double cp = std::cos(y(idx::psi)), sp = std::sin(y(idx::psi));
  const double rho_g = wave::kWaterDensity * wave::kGravity;
  for (size_t i = 0; i < panels_.size(); ++i) {
    const Panel& p = panels_[i];
    const double X = y(idx::x) + cp * p.ex - sp * p.ey;
    const double Y = y(idx::y) + sp * p.ex + cp * p.ey;
    double dyn = 0;
    for (size_t c = 0; c < nc; ++c) {
      const auto& w = field_.components[c];
      dyn += w.amplitude * decay_[i * nc + c] *
             std::cos(w.k * (X * std::cos(w.direction) + Y * std::sin(w.direction)) -
                      w.omega * t + w.phase);
    }
    const double pr = rho_g * r * dyn;
    out.head<3>() -= pr * p.area;
    out.tail<3>() -= pr * p.moment;
  }
  return out;
}

}  // namespace shipsim::hull
