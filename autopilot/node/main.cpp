// shipsim-autopilot: answers every SHIPSIM_STATE with a SHIPSIM_RUDDER_CMD for the same seq, using
// the scenario's control law (--law overrides autopilot.law). Exits on the run's final event.
#include <iostream>

#include <shipsim/event_t.hpp>
#include <shipsim/rudder_cmd_t.hpp>
#include <shipsim/ship_state_t.hpp>

#include "lcm_node.hpp"
#include "shipsim/autopilot.hpp"
#include "shipsim/cli.hpp"

int main(int argc, char** argv) {
  using namespace shipsim;
  namespace po = boost::program_options;
  const std::string prog = "shipsim-autopilot";
  std::string law;
  po::options_description own("Autopilot options");
  own.add_options()("law", po::value<std::string>(&law), "control law (same as autopilot.law): pd");
  auto cl = parse_command_line(argc, argv, prog, "Answers SHIPSIM_STATE with SHIPSIM_RUDDER_CMD.",
                               own);
  return guarded_main(prog, [&] {
    Config config = cl.config;
    if (!law.empty()) {
      auto sets = cl.overrides;
      sets.push_back("autopilot.law=" + law);
      config = Config::load(cl.config_file, sets);
    }
    auto pilot = autopilot::make_law(config);
    if (cl.check_only) return 0;
    install_stop_handlers();
    LcmNode node(cl.lcm_url, "autopilot");
    bool done = false;
    node.subscribe<ship_state_t>(channel::kState, [&](const ship_state_t& s) {
      StateVector y;
      for (int i = 0; i < 6; ++i) {
        y(i) = s.eta[i];
        y(6 + i) = s.nu[i];
      }
      y(idx::delta) = s.rudder_rad;
      if (!y.allFinite()) {
        node.count_garbage();
        return;
      }
      rudder_cmd_t cmd{};
      cmd.utime = s.utime;
      cmd.seq = s.seq;
      cmd.rudder_cmd_rad = pilot->command(s.t_s, y);
      cmd.heading_ref_rad = pilot->heading_reference();
      cmd.autopilot = "shipsim-autopilot " + pilot->name();
      node.publish(channel::kRudderCmd, cmd);
    });
    node.subscribe<event_t>(channel::kEvent, [&](const event_t& e) { done |= e.final != 0; });
    node.wait_until([&] { return done; }, 1e9);
    if (node.garbage() > 0) {
      std::cerr << prog << ": warning: rejected " << node.garbage() << " malformed messages\n";
    }
    return 0;
  });
}
