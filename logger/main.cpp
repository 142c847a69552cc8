// shipsim-log: reads any shipsim log (by message fingerprint).
//   shipsim-log summary LOG [--json]     run info, times, final state, max |roll|, capsize, counts, gaps
//   shipsim-log csv LOG --channel NAME    one channel as CSV with a header of names and units
#include <iostream>

#include "shipsim/cli.hpp"
#include "shipsim/log_reader.hpp"

int main(int argc, char** argv) {
  using namespace shipsim;
  namespace po = boost::program_options;
  const std::string prog = "shipsim-log";
  std::string command, log, ch;
  po::options_description own("shipsim-log options");
  own.add_options()
      ("command", po::value<std::string>(&command), "summary | csv")
      ("log", po::value<std::string>(&log), "the .lcmlog file")
      ("json", "summary as JSON")
      ("channel", po::value<std::string>(&ch), "csv: the channel to tabulate");
  if (argc >= 3 && argv[1][0] != '-') {
    // Positional form: shipsim-log COMMAND LOG [options]
    std::vector<std::string> args = {argv[0], std::string("--command=") + argv[1],
                                     std::string("--log=") + argv[2]};
    for (int i = 3; i < argc; ++i) args.emplace_back(argv[i]);
    std::vector<char*> ptrs;
    for (auto& a : args) ptrs.push_back(a.data());
    auto cl = parse_command_line(static_cast<int>(ptrs.size()), ptrs.data(), prog,
                                 "Usage: shipsim-log summary|csv LOG [--json] [--channel NAME]",
                                 own, false);
    return guarded_main(prog, [&]() -> int {
      if (command == "summary") {
        const auto s = logs::summarize(log);
        if (cl.vm.count("json")) logs::write_json(s, std::cout); else logs::write_text(s, std::cout);
        return 0;
      }
      if (command == "csv") {
        if (ch.empty()) throw ConfigError("csv: --channel NAME is required");
        try {
          logs::write_csv(log, ch, std::cout);
        } catch (const std::invalid_argument& e) {
          throw ConfigError(log + ": " + e.what());
        }
        return 0;
      }
      throw ConfigError("unknown command '" + command + "' (allowed: summary, csv)");
    });
  }
  parse_command_line(argc, argv, prog, "Usage: shipsim-log summary|csv LOG [--json] [--channel NAME]",
                     own, false);
  std::cerr << prog << ": expected a command and a log: shipsim-log summary|csv LOG\n";
  return 2;
}
