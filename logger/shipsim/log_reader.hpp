// Reading shipsim logs (.lcmlog, written by lcm-logger or by shipsim-run): every event is decoded by
// its type fingerprint, whatever the channel is called.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include <shipsim/event_t.hpp>
#include <shipsim/run_info_t.hpp>
#include <shipsim/ship_state_t.hpp>
#include <shipsim/solver_stats_t.hpp>

namespace shipsim::logs {

// The fingerprint an encoded message starts with (big-endian int64).
std::int64_t fingerprint(const void* data, std::size_t size);

struct RawEvent {
  std::int64_t timestamp = 0;  // µs, wall clock at receipt (or at writing, for shipsim-run)
  std::string channel;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

// Calls `visit` for every complete event; a truncated tail ends the reading cleanly.
// Throws std::runtime_error if the file cannot be opened.
void for_each_event(const std::string& path, const std::function<void(const RawEvent&)>& visit);

struct Summary {
  std::optional<run_info_t> run_info;
  std::string scenario, method, transport;
  double t_end_s = 0;
  std::optional<ship_state_t> final_state;
  double max_abs_roll_deg = 0;
  bool capsized = false;
  std::optional<double> capsize_time_s;
  std::optional<event_t> final_event;
  std::optional<solver_stats_t> last_stats;
  double wall_s = 0;
  double realtime_factor = 0;
  std::int64_t force_round_trips = 0;
  std::int64_t states = 0;
  std::map<std::string, std::int64_t> messages;   // per channel
  std::map<std::string, std::int64_t> seq_gaps;   // missing sequence numbers per channel
  std::int64_t unknown_messages = 0;              // fingerprint of no shipsim type
  std::int64_t bad_messages = 0;                  // known fingerprint, failed to decode
};

Summary summarize(const std::string& path);
void write_json(const Summary& s, std::ostream& out);
void write_text(const Summary& s, std::ostream& out);

// CSV of one channel (SHIPSIM_STATE or SHIPSIM_SOLVER_STATS so far): a header with names and
// units, then one row per message, doubles with 17 significant digits.
// Throws std::invalid_argument for a channel it cannot tabulate.
void write_csv(const std::string& path, const std::string& channel, std::ostream& out);

// Writes events to a log in the lcm-logger format (used by shipsim-run).
class LogWriter {
 public:
  explicit LogWriter(const std::string& path);
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;
  void write(const std::string& channel, const std::vector<std::uint8_t>& data);

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace shipsim::logs
