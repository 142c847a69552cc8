#include "shipsim/mesh_hull.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "shipsim/config.hpp"
#include "shipsim/stl_reader.hpp"

namespace shipsim::hull {
namespace {

Eigen::Vector3d oriented(const MeshFrame& f, const Eigen::Vector3d& p) {
  // The file's frame is right-handed: with +x along sx * forward and +z along sz * up, its +y
  // is sx * sz * port; hull y is starboard.
  const double sx = f.x_aft ? -1 : 1, sz = f.z_down ? -1 : 1;
  return f.scale * Eigen::Vector3d(sx * p.x(), -sx * sz * p.y(), sz * p.z());
}

// Half-breadths of the cut of the hull (hull coordinates) by the plane x = xs, at `pps` + 1
// heights from its lowest to its highest point (cosine-spaced: the keel and the deck edge, where
// sections turn most, get the most points). The larger of the two sides' breadths is used: the
// strip-theory parts take symmetric sections.
Section cut(const std::vector<Eigen::Vector3d>& v, const std::vector<std::array<int, 3>>& tris,
            double xs, int pps, double depth) {
  struct Seg {
    Eigen::Vector2d a, b;  // (y, z)
  };
  std::vector<Seg> segs;
  for (const auto& t : tris) {
    Eigen::Vector2d pts[3];
    int n = 0;
    for (int k = 0; k < 3 && n < 3; ++k) {
      const auto& p = v[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])];
      const auto& q = v[static_cast<std::size_t>(t[static_cast<std::size_t>((k + 1) % 3)])];
      const double dp = p.x() - xs, dq = q.x() - xs;
      if ((dp < 0) != (dq < 0)) {
        const double s = dp / (dp - dq);
        pts[n++] = Eigen::Vector2d(p.y() + s * (q.y() - p.y()), p.z() + s * (q.z() - p.z()));
      }
    }
    if (n == 2) segs.push_back({pts[0], pts[1]});
  }
  Section s;
  s.x = xs;
  if (segs.empty()) {
    for (int i = 0; i <= pps; ++i) s.points.push_back({0.0, depth * i / pps});
    return s;
  }
  double zlo = segs[0].a.y(), zhi = zlo;
  for (const auto& g : segs) {
    zlo = std::min({zlo, g.a.y(), g.b.y()});
    zhi = std::max({zhi, g.a.y(), g.b.y()});
  }
  const double inset = 1e-9 * std::max(1.0, zhi - zlo);
  for (int i = 0; i <= pps; ++i) {
    double z = zlo + (zhi - zlo) * 0.5 * (1 - std::cos(kPi * i / pps));
    z = std::clamp(z, zlo + inset, zhi - inset);
    double y = 0;
    for (const auto& g : segs) {
      const double d = g.b.y() - g.a.y();
      if ((g.a.y() - z) * (g.b.y() - z) > 0 || d == 0) continue;
      const double u = (z - g.a.y()) / d;
      y = std::max(y, std::abs(g.a.x() + u * (g.b.x() - g.a.x())));
    }
    s.points.push_back({y, z});
  }
  return s;
}

}  // namespace

Eigen::Vector3d mesh_to_hull(const MeshSurface& s, const Eigen::Vector3d& p) {
  return oriented(s.frame, p) - s.shift;
}

Eigen::Vector3d hull_to_mesh(const MeshSurface& s, const Eigen::Vector3d& h) {
  // oriented() is its own inverse up to the scale.
  MeshFrame unit = s.frame;
  unit.scale = 1;
  return oriented(unit, h + s.shift) / s.frame.scale;
}

HullGeometry mesh_hull(const std::string& bytes, const std::string& origin, const MeshFrame& frame,
                       int stations, int pps) {
  const StlMesh stl = read_stl(bytes, origin);
  auto surf = std::make_shared<MeshSurface>();
  surf->frame = frame;
  surf->binary = stl.binary;
  surf->facets_in_file = stl.facets_in_file;
  surf->facets = static_cast<int>(stl.triangles.size());
  surf->warnings = stl.warnings;
  std::vector<Eigen::Vector3d> hv;
  hv.reserve(stl.vertices.size());
  for (const auto& p : stl.vertices) hv.push_back(oriented(frame, p));
  Eigen::Vector3d lo = hv.front(), hi = hv.front();
  for (const auto& p : hv) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  surf->shift = Eigen::Vector3d(lo.x(), 0.0, lo.z());
  for (auto& p : hv) p -= surf->shift;
  surf->min = lo - surf->shift;
  surf->max = hi - surf->shift;
  const double s3 = frame.scale * frame.scale * frame.scale;
  surf->volume_m3 = stl.volume * s3;
  surf->surface_m2 = stl.surface_area * frame.scale * frame.scale;

  HullGeometry g;
  g.name = std::filesystem::path(origin).filename().string();
  g.source = origin;
  g.lpp = surf->max.x();
  g.beam = 2 * std::max(std::abs(surf->min.y()), std::abs(surf->max.y()));
  g.depth = surf->max.z();
  g.design_draft = 0;  // a mesh carries no loading: the scenario gives it
  g.kg = 0;
  g.rudder = {};  // no rudder, no bilge keels unless the scenario sets them
  const double L = g.lpp;
  for (int k = 0; k < stations; ++k) {
    // Evenly spaced (the diffraction's station table needs it), the end stations just inside the
    // mesh, where the cut is still a curve.
    const double xs = L * (1e-4 + (1 - 2e-4) * k / (stations - 1));
    g.sections.push_back(cut(hv, stl.triangles, xs, pps, g.depth));
  }
  // Body axes (x, y, -z) like build_mesh. The file's frame is proper (determinant +1 composed
  // with the hull-to-body flip), so the outward winding is kept.
  HullMesh& m = surf->body;
  for (const auto& p : hv) m.vertices.emplace_back(p.x(), p.y(), -p.z());
  m.triangles = stl.triangles;
  if (m.enclosed_volume() < 0) {
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
  }
  g.surface = surf;
  return g;
}

void hull_surface(const HullGeometry& g, std::vector<Eigen::Vector3d>& v,
                  std::vector<std::array<int, 3>>& t) {
  const HullMesh m = build_mesh(g);
  v.clear();
  // Body (x forward, y starboard, z down) to the file's default frame (x forward, y port, z up):
  // a half turn about x, so the outward winding is kept.
  for (const auto& p : m.vertices) v.emplace_back(p.x(), -p.y(), -p.z());
  t = m.triangles;
}

}  // namespace shipsim::hull
