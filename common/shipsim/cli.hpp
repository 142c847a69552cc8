// The command line every shipsim process shares: --help, --scenario FILE (alias --config FILE, or
// the one positional argument), --set section.key=value,
// --lcm-url URL, --check (validate and exit), --list-keys. Errors are one line and exit status 2.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "shipsim/config.hpp"

namespace shipsim {

struct CommandLine {
  std::string config_file;
  std::vector<std::string> overrides;
  std::string lcm_url;
  // The force bus (docs/PROTOCOL.md, "Two buses"): FORCE_REQUEST/FORCE_REPLY travel here. Default:
  // $SHIPSIM_FORCE_LCM_URL, else force_bus_url(lcm_url). Only the integrator and the hull join it.
  std::string force_lcm_url;
  bool check_only = false;
  boost::program_options::variables_map vm;  // for the program's own options
  Config config;
};

// Parses argv. `extra` adds the program's own options. On --help/--list-keys prints and exits 0;
// on any error prints "<program>: <message>" and exits 2. With `needs_config` false the scenario is
// not loaded (tools that read logs). With `scenario_options` false the scenario options (--scenario,
// --config, --set, --check, --list-keys) are not offered at all. A scenario is named by --scenario
// FILE, its alias --config FILE, or one positional argument (two different ones: exit 2).
// `hidden_extra` options are parsed but not listed by --help. With `lcm_options` false (tools that
// use no LCM) --lcm-url and --force-lcm-url are not offered; given, they are refused in one line
// saying the tool uses no LCM (exit 2).
CommandLine parse_command_line(int argc, char** argv, const std::string& program,
                               const std::string& purpose,
                               const boost::program_options::options_description& extra = {},
                               bool needs_config = true, bool scenario_options = true,
                               const boost::program_options::options_description& hidden_extra = {},
                               bool lcm_options = true);

// The force bus's URL derived from the main bus's (docs/PROTOCOL.md, "Two buses"): a udpm URL with
// an explicit port P gets the same group and options on port P + 1 (LCM 1.3.1 separates traffic by
// port only, docs/references/lcm.md §1.11). Any other URL (empty = LCM's default, memq://, a udpm URL
// without a port, or port 65535) gives itself back: one bus carries everything.
std::string force_bus_url(const std::string& main_url);

// Runs `body`, turning a ConfigError into one line and exit 2, any other exception into one line and
// exit 1.
int guarded_main(const std::string& program, const std::function<int()>& body);

}  // namespace shipsim
