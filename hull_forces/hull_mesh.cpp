#include "shipsim/hull_mesh.hpp"

#include <stdexcept>

#include <Eigen/Geometry>

#include "shipsim/mesh_hull.hpp"

namespace shipsim::hull {

void HullMesh::translate(const Eigen::Vector3d& origin) {
  for (auto& v : vertices) v -= origin;
}

double HullMesh::enclosed_volume() const {
  double vol = 0;
  for (const auto& t : triangles) {
    const auto& a = vertices[static_cast<size_t>(t[0])];
    const auto& b = vertices[static_cast<size_t>(t[1])];
    const auto& c = vertices[static_cast<size_t>(t[2])];
    vol += a.dot(b.cross(c)) / 6.0;
  }
  return vol;
}

HullMesh build_mesh(const HullGeometry& g) {
  if (g.surface) return g.surface->body;  // an STL hull: its own triangles
  HullMesh m;
  const size_t n = g.sections.front().points.size();
  bool need_keel_point = false;
  for (const auto& s : g.sections) {
    if (s.points.size() != n) throw std::logic_error("build_mesh: sections must share a point count");
    need_keel_point |= s.points.front().y > 1e-12;
  }
  // Ring: [keel centre], starboard keel..deck edge, deck centre, port deck edge..keel.
  for (const auto& s : g.sections) {
    const auto& p = s.points;
    if (need_keel_point) m.vertices.emplace_back(s.x, 0.0, -p.front().z);
    for (size_t i = 0; i < n; ++i) m.vertices.emplace_back(s.x, p[i].y, -p[i].z);
    m.vertices.emplace_back(s.x, 0.0, -p.back().z);
    for (size_t i = n; i-- > 0;) {
      if (i == 0 && !need_keel_point && p[0].y <= 1e-12) break;  // keel point shared
      m.vertices.emplace_back(s.x, -p[i].y, -p[i].z);
    }
  }
  const int nsec = static_cast<int>(g.sections.size());
  const int M = static_cast<int>(m.vertices.size()) / nsec;
  m.num_sections = nsec;
  m.ring_size = M;
  auto at = [M](int j, int k) { return j * M + (k % M); };
  // Index of the deck centre in the ring: edges before it are on starboard, after it on port.
  const int deck_centre = static_cast<int>(n) + (need_keel_point ? 1 : 0);
  for (int j = 0; j + 1 < nsec; ++j) {
    for (int k = 0; k < M; ++k) {
      // Split each quad (a_k, b_k, b_k+1, a_k+1) along mirrored diagonals on the two sides, so the
      // faceted hull stays exactly symmetric (no roll moment upright).
      if (k < deck_centre) {
        m.triangles.push_back({at(j, k), at(j + 1, k), at(j + 1, k + 1)});
        m.triangles.push_back({at(j, k), at(j + 1, k + 1), at(j, k + 1)});
      } else {
        m.triangles.push_back({at(j, k), at(j + 1, k), at(j, k + 1)});
        m.triangles.push_back({at(j + 1, k), at(j + 1, k + 1), at(j, k + 1)});
      }
    }
  }
  // End caps as fans, wound opposite to the adjoining side triangles so every edge is shared by two
  // triangles traversing it in opposite directions (a consistently oriented closed surface).
  for (int k = 1; k + 1 < M; ++k) {
    m.triangles.push_back({at(0, 0), at(0, k), at(0, k + 1)});
    m.triangles.push_back({at(nsec - 1, 0), at(nsec - 1, k + 1), at(nsec - 1, k)});
  }
  if (m.enclosed_volume() < 0) {
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
  }
  return m;
}

}  // namespace shipsim::hull
