// The log library (logger/): the paper's Table 1 measure against hand-computed values, sequence
// gaps and repeats on a log written here, states read once per seq, the CSV of the rudder commands
// and the summary's record of who answered them; the summary of a real-time capsize and of a
// lock-step error, figure by figure; a truncated log and the exact CSV of states, whose last column
// is the water on deck.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <unistd.h>

#include <shipsim/event_t.hpp>
#include <shipsim/force_request_t.hpp>
#include <shipsim/rudder_cmd_t.hpp>
#include <shipsim/solver_stats_t.hpp>

#include "shipsim/compare.hpp"
#include "shipsim/config.hpp"
#include "shipsim/log_reader.hpp"

using namespace shipsim;
using namespace shipsim::logs;

namespace {

template <class Msg>
std::vector<std::uint8_t> encode(const Msg& m) {
  std::vector<std::uint8_t> b(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

ship_state_t state(std::int64_t seq, double t, double roll) {
  ship_state_t s{};
  s.seq = seq;
  s.utime = static_cast<std::int64_t>(std::llround(t * 1e6));
  s.t_s = t;
  s.eta[3] = roll;
  return s;
}

std::string temp_log(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("shipsim-log-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace

TEST(Compare, LinearSignalsOnDifferentGrids) {
  // Reference r = 2t on [0, 10] every 0.1 s; compared a = 2t + 1 every 0.25 s from 0.5 to 12 s.
  // Linear interpolation is exact here: |a - r| = 1 everywhere; max |r| on the common interval
  // [0.5, 10] is 20, so D = 100 * 1 / 20 = 5 %, on the 96 reference samples 0.5, 0.6, ..., 10.
  TimeSeries r, a;
  for (int i = 0; i <= 100; ++i) {
    r.t.push_back(0.1 * i);
    r.v.push_back(2 * 0.1 * i);
  }
  for (int i = 2; i <= 48; ++i) {
    a.t.push_back(0.25 * i);
    a.v.push_back(2 * 0.25 * i + 1);
  }
  const Difference d = average_abs_difference(a, r);
  EXPECT_NEAR(d.percent, 5.0, 1e-9);
  EXPECT_NEAR(d.mean_abs, 1.0, 1e-12);
  EXPECT_NEAR(d.max_abs, 1.0, 1e-12);
  EXPECT_NEAR(d.ref_peak, 20.0, 1e-12);
  EXPECT_EQ(d.points, 96u);
  EXPECT_NEAR(d.t_first, 0.5, 1e-12);
  EXPECT_NEAR(d.t_last, 10.0, 1e-12);
  // A uniform grid of 0.5 s over [0.5, 10]: 20 points, the same answer.
  const Difference u = average_abs_difference(a, r, 0.5);
  EXPECT_EQ(u.points, 20u);
  EXPECT_NEAR(u.percent, 5.0, 1e-9);
}

TEST(Compare, MeanOfAbsoluteDifferencesOverThePeak) {
  // r = (1, -2, 4, -1), a = (1.5, -2, 3, 0): |a - r| = (0.5, 0, 1, 1), mean 0.625, peak 4:
  // D = 15.625 %.
  const TimeSeries r{{0, 1, 2, 3}, {1, -2, 4, -1}};
  const TimeSeries a{{0, 1, 2, 3}, {1.5, -2, 3, 0}};
  EXPECT_NEAR(average_abs_difference(a, r).percent, 15.625, 1e-12);
  // Swapping the roles changes the peak: 0.625 / 3 = 20.8333 %.
  EXPECT_NEAR(average_abs_difference(r, a).percent, 100 * 0.625 / 3, 1e-12);
}

TEST(Compare, HeadingsAreComparedAcrossTheWrap) {
  const TimeSeries r{{0, 1}, {kPi - 0.01, kPi - 0.01}};
  const TimeSeries a{{0, 1}, {-kPi + 0.01, -kPi + 0.01}};
  EXPECT_NEAR(average_abs_difference(a, r, 0, true).mean_abs, 0.02, 1e-12);
  EXPECT_NEAR(average_abs_difference(a, r, 0, false).mean_abs, 2 * kPi - 0.02, 1e-12);
}

TEST(Compare, RejectsWhatHasNoAnswer) {
  const TimeSeries r{{0, 1}, {1, 1}};
  EXPECT_THROW(average_abs_difference(TimeSeries{{2, 3}, {1, 1}}, r), std::invalid_argument);
  EXPECT_THROW(average_abs_difference(r, TimeSeries{{0, 1}, {0, 0}}), std::invalid_argument);
  EXPECT_THROW(average_abs_difference(TimeSeries{{1, 0}, {1, 1}}, r), std::invalid_argument);
  EXPECT_THROW(average_abs_difference(TimeSeries{}, r), std::invalid_argument);
}

TEST(LogReader, GapsRepeatsSignalsAndAutopilot) {
  const std::string path = temp_log("gaps.lcmlog");
  {
    LogWriter w(path);
    // States 0, 1, 2, 2 (re-sent), 4, 5, 9: missing 3 and 6-8, one repeat.
    const std::int64_t seqs[] = {0, 1, 2, 2, 4, 5, 9};
    for (std::int64_t s : seqs) w.write("SHIPSIM_STATE", encode(state(s, 0.1 * static_cast<double>(s), 0.01 * static_cast<double>(s))));
    // Force requests of two clients: client 7 sends 1, 2, 3; client 8 sends 1, 3.
    for (auto [client, id] : {std::pair{7, 1}, {7, 2}, {8, 1}, {7, 3}, {8, 3}}) {
      force_request_t rq{};
      rq.client_id = client;
      rq.request_id = id;
      w.write("SHIPSIM_FORCE_REQUEST", encode(rq));
    }
    rudder_cmd_t rc{};
    rc.seq = 0;
    rc.rudder_cmd_rad = 0.1;
    rc.autopilot = "lua \"example\", pd";
    w.write("SHIPSIM_RUDDER_CMD", encode(rc));
    w.write("NOT_OURS", {1, 2, 3, 4, 5, 6, 7, 8, 9});
  }
  const auto rep = sequence_report(path);
  const ChannelSeq& st = rep.at("SHIPSIM_STATE");
  EXPECT_EQ(st.messages, 7);
  EXPECT_EQ(st.repeats, 1);
  EXPECT_EQ(st.first, 0);
  EXPECT_EQ(st.last, 9);
  EXPECT_EQ(st.missing, 4);
  ASSERT_EQ(st.ranges.size(), 2u);
  EXPECT_EQ(st.ranges[0], (std::pair<std::int64_t, std::int64_t>{3, 3}));
  EXPECT_EQ(st.ranges[1], (std::pair<std::int64_t, std::int64_t>{6, 8}));
  EXPECT_EQ(rep.at("SHIPSIM_FORCE_REQUEST#7").missing, 0);
  EXPECT_EQ(rep.at("SHIPSIM_FORCE_REQUEST#8").missing, 1);
  EXPECT_FALSE(rep.at("NOT_OURS").numbered);
  EXPECT_EQ(rep.at("NOT_OURS").messages, 1);

  const TimeSeries roll = read_signal(path, "roll");
  ASSERT_EQ(roll.t.size(), 6u);  // the re-sent state once
  EXPECT_NEAR(roll.t.back(), 0.9, 1e-12);
  EXPECT_NEAR(roll.v.back(), 0.09, 1e-12);
  EXPECT_THROW(read_signal(path, "heel"), std::invalid_argument);

  const Summary s = summarize(path);
  EXPECT_EQ(s.autopilot, "lua \"example\", pd");
  EXPECT_EQ(s.seq_gaps.at("SHIPSIM_STATE"), 4);
  std::ostringstream csv;
  write_csv(path, "SHIPSIM_RUDDER_CMD", csv);
  EXPECT_EQ(csv.str(),
            "seq,t_s,rudder_cmd_rad,heading_ref_rad,autopilot\n"
            "0,0,0.1,0,\"lua \"\"example\"\", pd\"\n");
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

namespace {
solver_stats_t stats(std::int64_t seq, std::int64_t rudder_seq, double wall, std::int64_t calls,
                     double factor, std::int64_t overruns, double worst) {
  solver_stats_t s{};
  s.seq = seq;
  s.method = "rk4";
  s.rudder_seq = rudder_seq;
  s.wall_total_s = wall;
  s.force_calls = calls;
  s.realtime_factor = factor;
  s.overruns = overruns;
  s.worst_overrun_s = worst;
  s.last_switch_test = "";
  return s;
}
event_t event(std::int64_t seq, std::int8_t kind, bool ends, double t, const std::string& node,
              const std::string& message) {
  event_t e{};
  e.seq = seq;
  e.kind = kind;
  e.ends_run = ends ? 1 : 0;
  e.t_s = t;
  e.node = node;
  e.message = message;
  return e;
}
}  // namespace

// The summary of a capsize in real-time mode, every figure against the numbers written: the final
// state is the highest seq (a re-sent one not counted twice as final), the largest |roll| over all
// states, the capsize time from the CAPSIZE event, wall time and force calls from the last
// statistics, the real-time block from their cumulative counters, messages of no shipsim type and
// messages of a known type that fail to decode counted apart.
TEST(LogReader, SummaryOfACapsizeInRealTime) {
  const std::string path = temp_log("summary.lcmlog");
  {
    LogWriter w(path);
    const double roll[] = {0.1, -0.5, 0.3, 1.3};
    for (int i = 0; i < 4; ++i) w.write("SHIPSIM_STATE", encode(state(i, 0.1 * i, roll[i])));
    w.write("SHIPSIM_STATE", encode(state(2, 0.2, 0.3)));  // re-sent, after a later one
    // Command ages 0, 1, 1, 2 intervals; 2 overruns by the end, the worst 0.04 s.
    w.write("SHIPSIM_SOLVER_STATS", encode(stats(0, 0, 0.1, 4, 10, 0, 0)));
    w.write("SHIPSIM_SOLVER_STATS", encode(stats(1, 0, 0.2, 8, 10, 1, 0.04)));
    w.write("SHIPSIM_SOLVER_STATS", encode(stats(2, 1, 0.3, 12, 10, 1, 0.04)));
    w.write("SHIPSIM_SOLVER_STATS", encode(stats(3, 1, 0.5, 16, 10, 2, 0.04)));
    w.write("SHIPSIM_EVENT", encode(event(0, event_t::STIFFNESS, false, 0.1, "integrator", "switch")));
    w.write("SHIPSIM_EVENT", encode(event(1, event_t::CAPSIZE, true, 0.3, "integrator", "capsized")));
    w.write("OTHER", {0, 0, 0, 0, 0, 0, 0, 1, 2, 3});                 // no shipsim fingerprint
    std::vector<std::uint8_t> cut = encode(state(9, 0.9, 0));
    cut.resize(cut.size() - 8);                                        // a state cut short
    w.write("SHIPSIM_STATE", cut);
  }
  const Summary s = summarize(path);
  ASSERT_TRUE(s.final_state.has_value());
  EXPECT_EQ(s.final_state->seq, 3);
  EXPECT_EQ(s.states, 5);
  EXPECT_NEAR(s.max_abs_roll_deg, rad2deg(1.3), 1e-12);
  EXPECT_TRUE(s.capsized);
  ASSERT_TRUE(s.capsize_time_s.has_value());
  EXPECT_EQ(*s.capsize_time_s, 0.3);
  ASSERT_TRUE(s.final_event.has_value());
  EXPECT_EQ(s.final_event->message, "capsized");
  EXPECT_EQ(s.wall_s, 0.5);
  EXPECT_EQ(s.force_round_trips, 16);
  EXPECT_NEAR(s.realtime_factor, 0.3 / 0.5, 1e-15);
  ASSERT_TRUE(s.realtime.has_value());
  EXPECT_EQ(s.realtime->factor, 10);
  EXPECT_EQ(s.realtime->intervals, 4);
  EXPECT_EQ(s.realtime->overruns, 2);
  EXPECT_EQ(s.realtime->fraction_on_time, 0.5);
  EXPECT_EQ(s.realtime->worst_overrun_s, 0.04);
  EXPECT_EQ(s.realtime->mean_command_age, 1.0);
  EXPECT_EQ(s.unknown_messages, 1);
  EXPECT_EQ(s.bad_messages, 1);
  EXPECT_EQ(s.messages.at("SHIPSIM_STATE"), 6);
  EXPECT_EQ(s.seq_gaps.at("SHIPSIM_STATE"), 0);
  EXPECT_EQ(s.seq_gaps.at("SHIPSIM_SOLVER_STATS"), 0);
  std::ostringstream json;
  write_json(s, json);
  for (const char* key : {"\"capsized\":true", "\"force_round_trips\":16", "\"unknown_messages\":1",
                          "\"bad_messages\":1", "\"overruns\":2", "\"fraction_on_time\":0.5"}) {
    EXPECT_NE(json.str().find(key), std::string::npos) << key << " in " << json.str();
  }
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

// Lock-step: no real-time block; an error event is the final one and is no capsize.
TEST(LogReader, LockStepRunEndedByAnError) {
  const std::string path = temp_log("error.lcmlog");
  {
    LogWriter w(path);
    w.write("SHIPSIM_STATE", encode(state(0, 0, 0)));
    w.write("SHIPSIM_SOLVER_STATS", encode(stats(0, 0, 0.1, 4, 0, 0, 0)));
    w.write("SHIPSIM_EVENT", encode(event(0, event_t::ERROR, true, 0.1, "hull_forces", "silent")));
  }
  const Summary s = summarize(path);
  EXPECT_FALSE(s.realtime.has_value());
  EXPECT_FALSE(s.capsized);
  EXPECT_FALSE(s.capsize_time_s.has_value());
  ASSERT_TRUE(s.final_event.has_value());
  EXPECT_EQ(static_cast<int>(s.final_event->kind), static_cast<int>(event_t::ERROR));
  EXPECT_EQ(s.final_event->node, "hull_forces");
  std::ostringstream text;
  write_text(s, text);
  EXPECT_EQ(text.str().find("\nreal time "), std::string::npos) << text.str();  // no real-time line
  EXPECT_NE(text.str().find("hull_forces"), std::string::npos) << text.str();
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

// A log cut mid-event (a killed logger) reads up to its last complete event; the CSV of states
// prints 17 significant digits, so every double reads back exactly.
TEST(LogReader, TruncatedTailAndExactCsv) {
  const std::string path = temp_log("cut.lcmlog");
  const double roll = 0.1 + 1e-16 * 3;  // not a short decimal
  {
    LogWriter w(path);
    for (int i = 0; i < 5; ++i) w.write("SHIPSIM_STATE", encode(state(i, 0.1 * i, roll * i)));
  }
  const auto full = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, full - 10);
  int events = 0;
  for_each_event(path, [&](const RawEvent&) { ++events; });
  EXPECT_EQ(events, 4);
  std::ostringstream csv;
  write_csv(path, "SHIPSIM_STATE", csv);
  std::istringstream in(csv.str());
  std::string header, row;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("seq,t_s,", 0), 0u) << header;
  // the column of roll: phi_rad
  std::vector<std::string> names;
  {
    std::stringstream h(header);
    std::string n;
    while (std::getline(h, n, ',')) names.push_back(n);
  }
  const auto col = std::find(names.begin(), names.end(), "phi_rad") - names.begin();
  ASSERT_LT(static_cast<std::size_t>(col), names.size()) << header;
  int rows = 0;
  while (std::getline(in, row)) {
    std::stringstream r(row);
    std::string cell;
    for (std::ptrdiff_t i = 0; i <= col; ++i) std::getline(r, cell, ',');
    EXPECT_EQ(std::stod(cell), roll * rows) << row;
    ++rows;
  }
  EXPECT_EQ(rows, 4);
  EXPECT_THROW(write_csv(path, "SHIPSIM_NOPE", csv), std::invalid_argument);
  EXPECT_THROW(summarize(temp_log("missing.lcmlog")), std::runtime_error);
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

// The CSV of states carries the water on deck (the state's V_deck, idx::deck_water) as its LAST
// column, deck_water_m3, so the 17 columns before it keep their positions (readers by position:
// tests/integration/viewer_page.sh, viewer_live.sh). The values are the ones written into the
// messages here, read back exactly, and the column's maximum is the summary's
// max_deck_water_m3 (summarize() reads the messages itself, not the CSV).
TEST(LogReader, CsvOfStatesEndsWithTheDeckWater) {
  const std::string path = temp_log("deck_water.lcmlog");
  const double water[] = {0.0, 0.5, 2.25 + 1e-15, 1.0 / 3.0};
  {
    LogWriter w(path);
    for (int i = 0; i < 4; ++i) {
      ship_state_t s = state(i, 0.1 * i, 0.01 * i);
      s.deck_water_m3 = water[i];
      w.write("SHIPSIM_STATE", encode(s));
    }
  }
  std::ostringstream csv;
  write_csv(path, "SHIPSIM_STATE", csv);
  std::istringstream in(csv.str());
  std::string header, row;
  std::getline(in, header);
  EXPECT_EQ(header,
            "seq,t_s,x_m,y_m,z_m,phi_rad,theta_rad,psi_rad,u_mps,v_mps,w_mps,p_radps,q_radps,"
            "r_radps,rudder_rad,rudder_cmd_rad,wave_elevation_m,deck_water_m3");
  double max_column = -1;
  int rows = 0;
  while (std::getline(in, row)) {
    const auto comma = row.rfind(',');
    ASSERT_NE(comma, std::string::npos) << row;
    EXPECT_EQ(std::count(row.begin(), row.end(), ','), 17) << row;
    const double v = std::stod(row.substr(comma + 1));
    EXPECT_EQ(v, water[rows]) << row;
    max_column = std::max(max_column, v);
    ++rows;
  }
  EXPECT_EQ(rows, 4);
  EXPECT_EQ(max_column, summarize(path).max_deck_water_m3);
  EXPECT_EQ(max_column, 2.25 + 1e-15);
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}
