// libFuzzer target: the hull-file parser (parse_hull_file, which load_hull uses for files) and the
// resampling every loaded hull goes through. Any input must either load or throw ConfigError (the
// one-line user error naming the file and line); any other exception, a crash or undefined
// behaviour is a bug. A hull that loads has finite, non-negative half-breadths after resampling.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "shipsim/config.hpp"
#include "shipsim/hull_geometry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    shipsim::hull::HullGeometry g = shipsim::hull::parse_hull_file(text, "fuzz.hull");
    shipsim::hull::resample(g, 21, 12);
    for (const auto& s : g.sections) {
      for (const auto& p : s.points) {
        if (!std::isfinite(p.y) || !std::isfinite(p.z) || p.y < 0) __builtin_trap();
      }
    }
  } catch (const shipsim::ConfigError&) {
  }
  return 0;
}
