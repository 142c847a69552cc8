// shipsim-wave: turns the scenario's sea description into a component table and publishes it on
// SHIPSIM_WAVE_FIELD, latched: every 0.1 s during the first 3 s (so late subscribers get it at once),
// then every second, until stopped.
#include <iostream>

#include "lcm_node.hpp"
#include "shipsim/cli.hpp"
#include "shipsim/wave_message.hpp"

int main(int argc, char** argv) {
  using namespace shipsim;
  const std::string prog = "shipsim-wave";
  auto cl = parse_command_line(argc, argv, prog, "Publishes the sea realisation (latched).");
  return guarded_main(prog, [&] {
    const wave::WaveField field = wave::from_config(cl.config);
    if (cl.check_only) return 0;
    install_stop_handlers();
    LcmNode node(cl.lcm_url, "wave_model");
    std::int64_t seq = 0;
    const auto t0 = Clock::now();
    while (!stop_requested()) {
      node.publish(channel::kWaveField, wave::to_message(field, 0, seq++));
      node.spin_for(seconds_since(t0) < 3.0 ? 0.1 : 1.0);
    }
    return 0;
  });
}
