#include "shipsim/cli.hpp"

#include <cstdlib>
#include <iostream>

namespace shipsim {

namespace po = boost::program_options;

CommandLine parse_command_line(int argc, char** argv, const std::string& program,
                               const std::string& purpose, const po::options_description& extra,
                               bool needs_config) {
  CommandLine cl;
  po::options_description common("Common options");
  common.add_options()
      ("help,h", "print this help and exit")
      ("list-keys", "print every scenario key with its default and meaning, and exit")
      ("config", po::value<std::string>(&cl.config_file), "scenario file (INI)")
      ("set", po::value<std::vector<std::string>>(&cl.overrides)->composing(),
       "override a scenario key: --set section.key=value (repeatable)")
      ("lcm-url", po::value<std::string>(&cl.lcm_url),
       "LCM URL (default: $SHIPSIM_LCM_URL, then $LCM_DEFAULT_URL)")
      ("check", "validate the configuration, print nothing and exit");
  po::options_description all;
  all.add(common).add(extra);
  try {
    po::store(po::command_line_parser(argc, argv).options(all).run(), cl.vm);
    po::notify(cl.vm);
  } catch (const po::error& e) {
    std::cerr << program << ": " << e.what() << " (see --help)\n";
    std::exit(2);
  }
  if (cl.vm.count("help")) {
    std::cout << "Usage: " << program << " [options]\n" << purpose << "\n\n" << all << "\n";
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
  cl.check_only = cl.vm.count("check") > 0;
  if (needs_config) {
    try {
      cl.config = Config::load(cl.config_file, cl.overrides);
    } catch (const ConfigError& e) {
      std::cerr << program << ": " << e.what() << "\n";
      std::exit(2);
    }
  }
  return cl;
}

int guarded_main(const std::string& program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const ConfigError& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace shipsim
