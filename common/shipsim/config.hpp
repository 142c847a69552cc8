// Scenario configuration shared by every process: one schema, INI sections, `--set section.key=value`
// overrides. Every value is validated when loaded, so a mistake is one line naming the file (and line)
// or the override, the key and what is allowed, before any work starts.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace shipsim {

// A user's mistake in a scenario, hull file or option. what() is the whole one-line message.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One key of the schema. `check` returns an empty string when the text is acceptable, else what
// would be allowed ("a number > 0", "one of: rk4, merson").
struct KeySpec {
  std::string key;            // "section.name"
  std::string default_value;  // text; "" may mean "not set" for optional keys
  std::string help;
  std::function<std::string(const std::string&)> check;
  bool is_path = false;       // resolved against the file that set it (unless it names a built-in)
};

class Config {
 public:
  // The whole schema, sorted by key.
  static const std::vector<KeySpec>& schema();

  // Reads `file` ("" = defaults only) and applies `overrides` ("section.key=value"; later ones win).
  // Throws ConfigError.
  static Config load(const std::string& file, const std::vector<std::string>& overrides);
  // Parses INI text (e.g. a log's RUN_INFO); `origin` names it in messages.
  static Config from_ini_text(const std::string& text, const std::string& origin);

  std::string str(const std::string& key) const;
  double number(const std::string& key) const;
  std::optional<double> optional_number(const std::string& key) const;  // "" -> nullopt
  std::int64_t integer(const std::string& key) const;
  bool is_set(const std::string& key) const;  // not at its default

  // Resolve a path-valued key relative to the directory of the file that set it.
  std::filesystem::path path(const std::string& key) const;

  // Where a key's value came from: "FILE:LINE", "--set", or "default".
  std::string origin(const std::string& key) const;
  // A ConfigError for `key` in the standard form: "<origin>: <key> = <value>: <problem>".
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

  // Every key with its resolved value, grouped in sections: a scenario file that reruns this case.
  std::string to_ini() const;
  const std::string& file() const { return file_; }

 private:
  struct Value {
    std::string text;
    std::string origin;
    std::filesystem::path base_dir;
    bool is_default = true;
  };
  void apply(const std::string& key, const std::string& text, const std::string& origin,
             const std::filesystem::path& base_dir);
  void parse_ini(const std::string& text, const std::string& origin_name,
                 const std::filesystem::path& base_dir);
  const Value& value(const std::string& key) const;

  std::string file_;
  std::map<std::string, Value> values_;
};

// The directory of the default scenario (default.ini) and the reference against which default
// paths resolve when no scenario file is given: $SHIPSIM_DATA_DIR/scenarios, else
// BIN/../share/shipsim/scenarios (installed), else BIN/../../scenarios (build/bin of a checkout),
// else the source tree's scenarios/ the library was built from; the working directory last.
std::filesystem::path default_scenario_dir();

// Converts degrees at the edges; everything inside is SI radians.
constexpr double kPi = 3.14159265358979323846;
constexpr double deg2rad(double d) { return d * kPi / 180.0; }
constexpr double rad2deg(double r) { return r * 180.0 / kPi; }

}  // namespace shipsim
