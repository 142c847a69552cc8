// shipsim-view: a run in 3-D in the browser, from a log (one self-contained HTML file) or live.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <boost/program_options.hpp>

#include "live_server.hpp"
#include "shipsim/cli.hpp"
#include "shipsim/config.hpp"
#include "shipsim/json_writer.hpp"
#include "shipsim/page_html.hpp"
#include "shipsim/view_data.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace shipsim;

namespace {

const char* kUsage =
    "Usage: shipsim-view LOG --out FILE.html [--json]\n"
    "       shipsim-view --live --lcm-url URL [--port P]\n"
    "The run in 3-D in a browser: the hull on the logged sea, its six motions, the rudder and the\n"
    "events, with the roll, pitch, heave and rudder histories beside it.\n"
    "  LOG --out FILE     one self-contained HTML file (opens from file:// with no network); LOG\n"
    "                     is a log or a run's directory (its run.lcmlog), as shipsim-log takes\n"
    "  --json             print {\"out\", \"bytes\", \"states\", \"wave_components\"} on stdout\n"
    "  --live             serve the page on http://127.0.0.1:P/ and stream the run on URL to it\n"
    "  --lcm-url URL      the run's LCM URL (live; default $SHIPSIM_LCM_URL, then LCM's default)\n"
    "  --port P           HTTP port (live; default 8765, 0: any free port)\n"
    "  -h, --help         this help\n"
    "Examples:\n"
    "  shipsim-view out/default/run.lcmlog --out out/default/view.html\n"
    "  shipsim-view out/default --out out/default/view.html\n"
    "  shipsim-view --live --lcm-url udpm://239.255.76.67:7667?ttl=0 --port 8765\n";

// Writes next to the target and renames, so a failed run leaves nothing half-written.
void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".part";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw ConfigError(path + ": --out: cannot write here (a writable file path is needed)");
    f << text;
    if (!f.flush()) {
      std::remove(tmp.c_str());
      throw ConfigError(path + ": --out: writing failed");
    }
  }
  fs::rename(tmp, path);
}

}  // namespace

int main(int argc, char** argv) {
  return guarded_main("shipsim-view", [&]() -> int {
    po::options_description opts;
    opts.add_options()("help,h", "")("out", po::value<std::string>(), "")("json", "")("live", "")(
        "lcm-url", po::value<std::string>(), "")("port", po::value<int>()->default_value(8765), "")(
        "log", po::value<std::string>(), "");
    po::positional_options_description pos;
    pos.add("log", 1);
    po::variables_map vm;
    try {
      po::store(po::command_line_parser(argc, argv).options(opts).positional(pos).run(), vm);
      po::notify(vm);
    } catch (const po::error& e) {
      throw ConfigError(std::string(e.what()) + " (see --help)");
    }
    if (vm.count("help")) {
      std::cout << kUsage;
      return 0;
    }
    if (vm.count("live")) {
      if (vm.count("log") || vm.count("out")) throw ConfigError("--live takes no LOG and no --out (see --help)");
      const int port = vm["port"].as<int>();
      if (port < 0 || port > 65535) throw ConfigError("--port " + std::to_string(port) + ": a port 0..65535 is needed");
      std::string url;
      if (vm.count("lcm-url")) url = vm["lcm-url"].as<std::string>();
      else if (const char* u = std::getenv("SHIPSIM_LCM_URL")) url = u;
      return view::serve_live(url, static_cast<unsigned short>(port), std::cout);
    }
    if (!vm.count("log")) throw ConfigError("a LOG is needed: shipsim-view LOG --out FILE.html (see --help)");
    if (!vm.count("out")) throw ConfigError("--out FILE.html is needed (see --help)");
    std::string log = vm["log"].as<std::string>();
    const std::string out = vm["out"].as<std::string>();
    std::error_code ec;
    if (fs::is_directory(log, ec)) {  // a run directory, as shipsim-log takes it: its run.lcmlog
      const fs::path main_log = fs::path(log) / "run.lcmlog";
      if (!fs::is_regular_file(main_log, ec)) throw ConfigError(log + ": a directory without run.lcmlog");
      log = main_log.string();
    }
    if (!fs::is_regular_file(log, ec)) throw ConfigError(log + ": no such log file");
    view::LogView v;
    try {
      v = view::read_log_view(log);
    } catch (const ConfigError&) {
      throw;
    } catch (const std::runtime_error& e) {
      throw ConfigError(e.what());
    }
    const std::string page = view::page_with_data(view::page_html(), v.json);
    write_atomically(out, page);
    if (vm.count("json")) {
      JsonWriter j(std::cout);
      j.begin_object();
      j.key("out").value(out);
      j.key("bytes").value(static_cast<std::int64_t>(page.size()));
      j.key("states").value(static_cast<std::int64_t>(v.states));
      j.key("wave_components").value(static_cast<std::int64_t>(v.wave_components));
      j.end_object();
      std::cout << "\n";
    } else {
      std::cout << "shipsim-view: " << out << " (" << page.size() / 1024 << " KiB, " << v.states
                << " states); open it in a browser\n";
    }
    return 0;
  });
}
