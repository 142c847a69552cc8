// Reads a hull surface from an STL file (ASCII or binary, told apart by content) into a closed,
// outward-oriented, welded triangle mesh, repairing what CAD exports commonly get wrong and
// rejecting what cannot be a hull. No LCM, no scenario: a pure function of the bytes.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace shipsim::hull {

struct StlMesh {
  std::vector<Eigen::Vector3d> vertices;     // welded (exactly equal coordinates are one vertex)
  std::vector<std::array<int, 3>> triangles;  // consistently wound, outward (positive volume)
  bool binary = false;
  int facets_in_file = 0;
  int degenerate_dropped = 0;  // zero-area facets
  int duplicates_dropped = 0;  // the same three vertices as an earlier facet
  int gaps_closed = 0;         // small boundary loops closed by fans
  double gap_area = 0;         // their total area [file units^2]
  bool deck_closed = false;    // the top opening was closed
  double deck_area = 0;        // [file units^2]
  bool flipped = false;        // the file's winding was inward
  double volume = 0;           // enclosed, after repair [file units^3]
  double surface_area = 0;     // after repair
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();  // bounding box
  std::vector<std::string> warnings;  // one line each, for the user
};

// True when `bytes` is an STL file by its content: a binary file whose size matches its facet
// count, or text that starts with "solid" and has facets; a binary-looking file that is not a
// hull file ("shipsim-hull 1") counts too, so its size mismatch is reported as such.
bool looks_like_stl(const std::string& bytes);

// Parses and repairs (see stl_reader.cpp). Throws ConfigError "<origin>: <what is wrong>".
// Gaps are closed when their total area is below `gap_fraction` of the surface area.
StlMesh read_stl(const std::string& bytes, const std::string& origin, double gap_fraction = 1e-3);

// ASCII STL text of a triangle mesh (normals from the winding).
std::string write_stl_ascii(const std::vector<Eigen::Vector3d>& vertices,
                            const std::vector<std::array<int, 3>>& triangles,
                            const std::string& name);
// Binary STL (float32, as the format has it).
std::string write_stl_binary(const std::vector<Eigen::Vector3d>& vertices,
                             const std::vector<std::array<int, 3>>& triangles,
                             const std::string& name);

}  // namespace shipsim::hull
