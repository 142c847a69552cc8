// shipsim-log follow: watches a live network on an LCM URL (the only part of logger/ that listens
// to LCM rather than reading a log file).
#pragma once

#include <ostream>
#include <string>

namespace shipsim::logs {

// Prints the run-info line, a header, then every `every`-th state (by seq) as one table row with the
// latest solver statistics, and every event. With `every_s` > 0 a row instead every `every_s`
// seconds of simulated time (the first state at or past each multiple of it). Returns 0 when the
// run ends (1 if an error ended it), 3 after `silence_s` seconds without any message; 0 on
// SIGINT/SIGTERM (the user stopped it).
int follow(const std::string& url, int every, double silence_s, std::ostream& out,
           double every_s = 0);

}  // namespace shipsim::logs
