// A closed, outward-oriented triangle mesh of the hull built from its sections (ring of section
// points per station, quads between stations, fans closing the ends), in body axes (x forward,
// y starboard, z down) relative to a reference point.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "shipsim/hull_geometry.hpp"

namespace shipsim::hull {

struct HullMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  int num_sections = 0;
  int ring_size = 0;

  // Moves the reference point: every vertex becomes r - origin.
  void translate(const Eigen::Vector3d& origin);
  // Enclosed volume (divergence theorem); positive for an outward-oriented closed mesh.
  double enclosed_volume() const;
};

// Body coordinates relative to (AP, centreline, baseline): (x, y, -z_hull).
HullMesh build_mesh(const HullGeometry& g);

}  // namespace shipsim::hull
