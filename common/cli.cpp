#include "shipsim/cli.hpp"
#include "shipsim/printable.hpp"

#include <cstdlib>
#include <iostream>

namespace shipsim {

namespace po = boost::program_options;

CommandLine parse_command_line(int argc, char** argv, const std::string& program,
                               const std::string& purpose, const po::options_description& extra,
                               bool needs_config, bool scenario_options,
                               const po::options_description& hidden_extra, bool lcm_options) {
  CommandLine cl;
  if (!lcm_options) {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--") break;
      for (const char* name : {"--lcm-url", "--force-lcm-url"}) {
        const std::string opt = name;
        if (a == opt || a.rfind(opt + "=", 0) == 0) {
          std::cerr << program << ": unknown option " << opt << ": " << program
                    << " uses no LCM (it joins no bus); drop " << opt << "\n";
          std::exit(2);
        }
      }
    }
  }
  std::string scenario_opt, config_opt, positional;
  po::options_description common("Common options");
  common.add_options()("help,h", "print this help and exit");
  if (scenario_options) {
    common.add_options()
        ("scenario", po::value<std::string>(&scenario_opt),
         "scenario file (INI); may also be given as the one positional argument. Without one, "
         "the built-in defaults (scenarios/default.ini's values, the hull found beside the "
         "binaries)")
        ("config", po::value<std::string>(&config_opt), "the same as --scenario")
        ("set", po::value<std::vector<std::string>>(&cl.overrides)->composing(),
         "override a scenario key: --set section.key=value (repeatable)")
        ("list-keys", "print every scenario key with its default and meaning, and exit")
        ("check", "validate the configuration, print nothing and exit");
  }
  if (lcm_options) {
    common.add_options()("lcm-url", po::value<std::string>(&cl.lcm_url),
                         "LCM URL (default: $SHIPSIM_LCM_URL, then $LCM_DEFAULT_URL)")
        ("force-lcm-url", po::value<std::string>(&cl.force_lcm_url),
         "LCM URL of the force bus (default: $SHIPSIM_FORCE_LCM_URL, then the main URL's port + "
         "1)");
  }
  po::options_description all;
  all.add(common).add(extra);
  po::options_description hidden;
  hidden.add_options()("positional-scenario", po::value<std::string>(&positional));
  po::options_description parsed;
  parsed.add(all).add(hidden).add(hidden_extra);
  po::positional_options_description pos;
  if (scenario_options) pos.add("positional-scenario", 1);
  try {
    po::store(po::command_line_parser(argc, argv).options(parsed).positional(pos).run(), cl.vm);
    po::notify(cl.vm);
    // --scenario, --config and a positional scenario name one file: two different ones are a
    // mistake, not a silent choice.
    for (const std::string* named : {&scenario_opt, &config_opt, &positional}) {
      if (named->empty()) continue;
      if (!cl.config_file.empty() && cl.config_file != *named) {
        std::cerr << program << ": two scenarios given ('" << printable(cl.config_file, 200)
                  << "' and '" << printable(*named, 200)
                  << "'): give one, as --scenario FILE or as the positional argument\n";
        std::exit(2);
      }
      cl.config_file = *named;
    }
  } catch (const po::error& e) {
    std::cerr << program << ": " << printable(e.what()) << " (see --help)\n";
    std::exit(2);
  }
  if (cl.vm.count("help")) {
    // A purpose that starts with its own usage lines (several commands) replaces the generic one.
    if (purpose.rfind("Usage:", 0) != 0) {
      std::cout << "Usage: " << program << (scenario_options ? " [SCENARIO] [options]" : " [options]")
                << "\n";
    }
    std::cout << purpose << "\n\n" << all << "\n";
    std::exit(0);
  }
  if (cl.vm.count("list-keys")) {
    for (const auto& k : Config::schema()) {
      std::cout << k.key << " = " << k.default_value << "\n    " << k.help << "\n";
    }
    std::exit(0);
  }
  if (cl.lcm_url.empty()) {
    if (const char* u = std::getenv("SHIPSIM_LCM_URL")) cl.lcm_url = u;
  }
  if (cl.force_lcm_url.empty()) {
    if (const char* u = std::getenv("SHIPSIM_FORCE_LCM_URL"); u && *u) cl.force_lcm_url = u;
    else cl.force_lcm_url = force_bus_url(cl.lcm_url);
  }
  cl.check_only = cl.vm.count("check") > 0;
  if (needs_config) {
    try {
      cl.config = Config::load(cl.config_file, cl.overrides);
    } catch (const ConfigError& e) {
      std::cerr << program << ": " << printable(e.what()) << "\n";
      std::exit(2);
    }
  }
  return cl;
}

std::string force_bus_url(const std::string& main_url) {
  const std::string scheme = "udpm://";
  if (main_url.rfind(scheme, 0) != 0) return main_url;
  const auto end = main_url.find('?', scheme.size());
  const std::string host_port = main_url.substr(scheme.size(), end - scheme.size());
  const auto colon = host_port.rfind(':');
  if (colon == std::string::npos || colon + 1 >= host_port.size()) return main_url;
  const std::string port_text = host_port.substr(colon + 1);
  if (port_text.find_first_not_of("0123456789") != std::string::npos || port_text.size() > 5) {
    return main_url;
  }
  const long port = std::stol(port_text);
  if (port < 1 || port >= 65535) return main_url;
  return scheme + host_port.substr(0, colon + 1) + std::to_string(port + 1) +
         (end == std::string::npos ? "" : main_url.substr(end));
}

int guarded_main(const std::string& program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const ConfigError& e) {
    std::cerr << program << ": " << printable(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << program << ": error: " << printable(e.what()) << "\n";
    return 1;
  }
}

}  // namespace shipsim
