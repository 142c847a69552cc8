// shipsim-log follow: a compact live table of a running network (or of a log replayed onto a URL
// by lcm-logplayer): one line every N-th state (by seq) with the motions, the rudder, the solver's step and
// stiffness flags and the wall time, then the run's events; it returns when the run ends.
#include "shipsim/follow.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include <shipsim/event_t.hpp>
#include <shipsim/run_info_t.hpp>
#include <shipsim/ship_state_t.hpp>
#include <shipsim/solver_stats_t.hpp>

#include "lcm_node.hpp"

namespace shipsim::logs {

namespace {
constexpr double kDeg = 180.0 / 3.14159265358979323846;
}

int follow(const std::string& url, int every, double silence_s, std::ostream& out, double every_s) {
  install_stop_handlers();
  // A viewer is best-effort UDP: every message on the port reaches its socket (force traffic
  // included), so ask for a large receive buffer (the kernel caps it at net.core.rmem_max).
  std::string listen = url;
  if (listen.rfind("udpm://", 0) == 0 && listen.find("recv_buf_size=") == std::string::npos)
    listen += (listen.find('?') == std::string::npos ? "?" : "&") + std::string("recv_buf_size=4194304");
  LcmNode node(listen, "shipsim-log follow");
  std::optional<solver_stats_t> stats;
  std::int64_t last_seq = -1;
  double next_t = -INFINITY;  // with every_s: the next multiple of it a row is due at
  bool ended = false;
  int exit_code = 0;
  auto last_heard = std::chrono::steady_clock::now();
  const auto heard = [&] { last_heard = std::chrono::steady_clock::now(); };
  char line[256];
  node.subscribe<run_info_t>(channel::kRunInfo, [&](const run_info_t& r) {
    heard();
    out << "run " << r.scenario << ": method " << r.method << ", transport " << r.transport
        << ", shipsim " << r.version << ", seed " << r.seed << "\n";
    out << "     t [s]  roll   pitch  yaw [deg]  u [m/s]  rudder [deg]    h [s]    steps  "
           "stiff  wall [s]\n";
    out.flush();
  });
  node.subscribe<solver_stats_t>(channel::kSolverStats, [&](const solver_stats_t& s) {
    heard();
    stats = s;
  });
  node.subscribe<ship_state_t>(channel::kState, [&](const ship_state_t& s) {
    heard();
    // By sequence number, so a re-sent state prints once and a lost one leaves its own row out.
    if (s.seq <= last_seq) return;
    if (every_s > 0) {
      if (s.t_s + 1e-9 * every_s < next_t) return;
      next_t = (std::floor(s.t_s / every_s + 1e-9) + 1) * every_s;
    } else if (s.seq % every != 0) {
      return;
    }
    last_seq = s.seq;
    const bool flag = stats && (stats->stiff_eigen || stats->stiff_beta);
    std::snprintf(line, sizeof line, "%10.2f %6.2f %6.2f %7.2f %10.3f %10.2f %12.4g %8lld %6s %9.3f\n",
                  s.t_s, s.eta[3] * kDeg, s.eta[4] * kDeg, s.eta[5] * kDeg, s.nu[0],
                  s.rudder_rad * kDeg, stats ? stats->h_s : NAN,
                  static_cast<long long>(stats ? stats->steps : 0),
                  !stats ? "-" : (flag ? (stats->stiff_eigen ? "eigen" : "beta") : "no"),
                  stats ? stats->wall_total_s : NAN);
    out << line;
    out.flush();
  });
  node.subscribe<event_t>(channel::kEvent, [&](const event_t& e) {
    heard();
    out << "event t = " << e.t_s << " s, " << e.node << ": " << e.message << "\n";
    out.flush();
    if (e.ends_run) {
      ended = true;
      exit_code = e.kind == event_t::ERROR ? 1 : 0;
    }
  });
  while (!ended && !stop_requested()) {
    node.wait_until([&] { return ended; }, 0.2);
    const double quiet =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - last_heard).count();
    if (!ended && quiet > silence_s) {
      out << "follow: nothing heard on " << url << " for " << silence_s << " s\n";
      return 3;
    }
  }
  node.report_rejected(std::cerr, "shipsim-log follow");
  return exit_code;
}

}  // namespace shipsim::logs
