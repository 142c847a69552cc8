// A hull given as an STL mesh (shipsim/stl_reader.hpp): the mesh in the hull frame for pressure
// integration as it is, and sections cut from it for the strip-theory parts.
// Frame: the file's coordinates p are turned into hull coordinates (x forward, y starboard, z up)
// by the scenario's ship.mesh_x, ship.mesh_z and ship.mesh_scale, then shifted so that the aft end
// of the mesh is x = 0 (the hull's "AP") and its lowest point is z = 0 (the baseline); y = 0 stays
// the file's centre plane.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "shipsim/hull_geometry.hpp"
#include "shipsim/hull_mesh.hpp"

namespace shipsim::hull {

struct MeshFrame {
  bool x_aft = false;   // the file's +x points aft
  bool z_down = false;  // the file's +z points down
  double scale = 1;     // file units -> m
};

struct MeshSurface {
  HullMesh body;          // body axes (x, y, -z_hull) about (AP, centreline, baseline), as build_mesh
  MeshFrame frame;
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();  // hull = frame(p) - shift
  int facets_in_file = 0, facets = 0;
  double volume_m3 = 0, surface_m2 = 0;
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();  // hull frame [m]
  std::vector<std::string> warnings;
  bool binary = false;
};

// Hull coordinates of a point given in the file's coordinates (e.g. ship.cog_mesh_m).
Eigen::Vector3d mesh_to_hull(const MeshSurface& s, const Eigen::Vector3d& p_file);
// The file's coordinates of a hull point (the inverse).
Eigen::Vector3d hull_to_mesh(const MeshSurface& s, const Eigen::Vector3d& p_hull);

// Reads STL bytes into a hull: `stations` sections cut from the mesh with `points_per_side`
// offsets each (cosine-spaced from keel to deck). Throws ConfigError naming `origin`.
HullGeometry mesh_hull(const std::string& bytes, const std::string& origin, const MeshFrame& frame,
                       int stations, int points_per_side);

// The surface of a hull as the closed triangle mesh the simulation integrates over, in the
// default file frame (x forward of AP, y to port, z up from the baseline), for writing as STL.
void hull_surface(const HullGeometry& g, std::vector<Eigen::Vector3d>& vertices,
                  std::vector<std::array<int, 3>>& triangles);

}  // namespace shipsim::hull
