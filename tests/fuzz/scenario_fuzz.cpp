// libFuzzer target: the scenario parser (Config::from_ini_text, which Config::load uses for files).
// Any input must either parse or throw ConfigError (the one-line user error, exit status 2); any
// other exception, a crash or undefined behaviour is a bug. What parses must print back as a
// scenario (to_ini) that parses again to the same text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "shipsim/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string ini;
  try {
    ini = shipsim::Config::from_ini_text(text, "fuzz.ini").to_ini();
  } catch (const shipsim::ConfigError&) {
    return 0;
  }
  const std::string again = shipsim::Config::from_ini_text(ini, "again.ini").to_ini();
  if (again != ini) __builtin_trap();  // to_ini must be a fixed point
  return 0;
}
