// shipsim-view --live: the page over HTTP on localhost and the run's messages over a WebSocket
// (Boost.Beast), while a launch or lcm-logplayer runs on the LCM URL.
#pragma once

#include <ostream>
#include <string>

namespace shipsim::view {

// Serves until SIGINT/SIGTERM; prints "shipsim-view: serving http://127.0.0.1:PORT/ ..." on `out`
// once listening (port 0: any free port). Throws ConfigError when it cannot listen on the port.
int serve_live(const std::string& lcm_url, unsigned short port, std::ostream& out);

}  // namespace shipsim::view
