// 64-bit FNV-1a: the hash of the campaign's seeds, fingerprints and row checksums and of the
// damping tables' cache files. Not cryptographic; the users compare the hashed bytes too where a
// collision would matter.
#pragma once

#include <cstdint>
#include <string_view>

namespace shipsim {

inline std::uint64_t fnv1a64(std::string_view s, std::uint64_t h = 1469598103934665603ULL) {
  for (const unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace shipsim
