// libFuzzer target: the STL reader (read_stl) and the mesh hull built from it (mesh_hull: frame,
// sections cut from the mesh). Any input must either load or throw ConfigError (one line naming the
// file and the problem); any other exception, a crash, a hang or undefined behaviour is a bug. A
// mesh that loads encloses a positive volume and has finite, non-negative half-breadths.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "shipsim/config.hpp"
#include "shipsim/mesh_hull.hpp"
#include "shipsim/stl_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const shipsim::hull::StlMesh m = shipsim::hull::read_stl(bytes, "fuzz.stl");
    if (!(m.volume > 0) || m.triangles.empty()) __builtin_trap();
    const shipsim::hull::HullGeometry g =
        shipsim::hull::mesh_hull(bytes, "fuzz.stl", shipsim::hull::MeshFrame{}, 7, 6);
    for (const auto& s : g.sections) {
      for (const auto& p : s.points) {
        if (!std::isfinite(p.y) || !std::isfinite(p.z) || p.y < 0) __builtin_trap();
      }
    }
  } catch (const shipsim::ConfigError&) {
  }
  return 0;
}
