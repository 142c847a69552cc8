// The wire check (common/lcm/wire_check.hpp) against lcm-gen's encoder and decoder, for every
// message type: a valid message passes and decodes; every truncation, padding and forged length is
// refused before decode() could allocate it; and over random corruptions, whatever the check
// passes decodes to exactly that many bytes (the layouts generated from lcmtypes/ match the types).
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <shipsim/event_t.hpp>
#include <shipsim/force_reply_t.hpp>
#include <shipsim/force_request_t.hpp>
#include <shipsim/hull_properties_t.hpp>
#include <shipsim/rudder_cmd_t.hpp>
#include <shipsim/run_info_t.hpp>
#include <shipsim/ship_state_t.hpp>
#include <shipsim/solver_stats_t.hpp>
#include <shipsim/wave_field_t.hpp>

#include "wire_check.hpp"

namespace {

using namespace shipsim;
using Bytes = std::vector<std::uint8_t>;
using wire::Verdict;

template <class Msg>
Bytes encode(const Msg& m) {
  Bytes b(static_cast<size_t>(m.getEncodedSize()));
  EXPECT_EQ(m.encode(b.data(), 0, static_cast<int>(b.size())), static_cast<int>(b.size()));
  return b;
}
void put_i32(Bytes& b, size_t at, std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  for (int i = 0; i < 4; ++i) b[at + static_cast<size_t>(i)] = static_cast<std::uint8_t>(u >> (24 - 8 * i));
}

force_request_t a_request() {
  force_request_t r{};
  r.request_id = 7;
  r.num_states = 3;
  r.t_s = {0.1, 0.2, 0.3};
  r.state.assign(3, std::vector<double>(14, 1.5));
  return r;
}
force_reply_t a_reply() {
  force_reply_t r{};
  r.error = "some error";
  r.num_states = 2;
  r.force.assign(2, std::vector<double>(6, -2.0));
  r.deck_water_rate_m3ps.assign(2, 0.5);
  r.num_terms = 3;
  r.term_names = {"a", "bb", ""};
  r.terms.assign(2, std::vector<std::vector<double>>(3, std::vector<double>(6, 0.25)));
  return r;
}
wave_field_t a_wave() {
  wave_field_t w{};
  w.description = "irregular";
  w.num_components = 4;
  w.amplitude_m = w.omega_radps = w.wavenumber_radpm = w.direction_rad = w.phase_rad = {1, 2, 3, 4};
  return w;
}
hull_properties_t some_props() {
  hull_properties_t p{};
  p.hull_name = "A-2";
  p.inertia_kgm2[1][2] = 3;
  return p;
}
rudder_cmd_t a_command() {
  rudder_cmd_t c{};
  c.autopilot = "shipsim-autopilot pd";
  return c;
}
event_t an_event() {
  event_t e{};
  e.node = "integrator";
  e.message = "reached t_end";
  return e;
}
run_info_t some_info() {
  run_info_t r{};
  r.scenario = "default";
  r.config_ini = "[wave]\nheight_m = 2\n";
  return r;
}
solver_stats_t some_stats() {
  solver_stats_t s{};
  s.method = "rk4";
  s.last_switch_test = "eigen";
  return s;
}

// Valid, every truncation, padding, another type, and random corruptions.
template <class Msg, class Other>
void exercise(const Msg& m, const Other& other) {
  const Bytes good = encode(m);
  ASSERT_EQ(wire::check<Msg>(good.data(), good.size()), Verdict::kOk);
  for (size_t n = 0; n < good.size(); ++n) {
    EXPECT_NE(wire::check<Msg>(good.data(), n), Verdict::kOk) << "truncated to " << n;
    Msg d;
    EXPECT_LT(d.decode(good.data(), 0, static_cast<int>(n)), 0) << "decode accepted " << n << " bytes";
  }
  Bytes padded = good;
  padded.push_back(0);
  EXPECT_EQ(wire::check<Msg>(padded.data(), padded.size()), Verdict::kTrailingBytes);
  const Bytes o = encode(other);
  EXPECT_EQ(wire::check<Msg>(o.data(), o.size()), Verdict::kWrongFingerprint);
  Bytes big(wire::kMaxMessageBytes + 1);
  std::memcpy(big.data(), good.data(), good.size());
  EXPECT_EQ(wire::check<Msg>(big.data(), big.size()), Verdict::kTooLarge);

  std::mt19937 rng(42);
  int passed = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    Bytes b = good;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int f = 0; f < flips; ++f) {
      // Past the fingerprint, so the layout (not the type test) is what is exercised.
      const size_t at = 8 + rng() % (b.size() - 8);
      b[at] = static_cast<std::uint8_t>(rng() % 3 == 0 ? 0xff : rng());
    }
    if (rng() % 4 == 0) b.resize(8 + rng() % (b.size() - 7));
    if (wire::check<Msg>(b.data(), b.size()) != Verdict::kOk) continue;
    ++passed;
    Msg d;
    ASSERT_EQ(d.decode(b.data(), 0, static_cast<int>(b.size())), static_cast<int>(b.size()))
        << "the check passed a buffer that does not decode to its size (trial " << trial << ")";
    EXPECT_EQ(d.getEncodedSize(), static_cast<int>(b.size()));
  }
  EXPECT_GT(passed, 0);
}

TEST(WireCheck, EveryTypeAgreesWithItsDecoder) {
  exercise(a_request(), an_event());
  exercise(a_reply(), an_event());
  exercise(a_wave(), an_event());
  exercise(some_props(), an_event());
  exercise(a_command(), an_event());
  exercise(an_event(), a_command());
  exercise(some_info(), an_event());
  exercise(some_stats(), an_event());
  exercise(ship_state_t{}, an_event());
}

TEST(WireCheck, ForgedLengthsAreRefusedBeforeDecoding) {
  // force_request_t.num_states sits at byte 37 (after the fingerprint, three int64, an int32 and
  // an int8): the values that would make decode() allocate 16 GB, overflow its size arithmetic,
  // or resize to a negative size.
  const Bytes good = encode(a_request());
  for (std::int32_t n : {std::numeric_limits<std::int32_t>::max(), 1 << 28, 1 << 20, -1,
                         std::numeric_limits<std::int32_t>::min()}) {
    Bytes b = good;
    put_i32(b, 37, n);
    EXPECT_EQ(wire::check<force_request_t>(b.data(), b.size()), Verdict::kBadLength) << n;
  }
  Bytes b = good;
  put_i32(b, 37, 4);  // one more state than the bytes hold
  EXPECT_EQ(wire::check<force_request_t>(b.data(), b.size()), Verdict::kTruncated);

  // A string length of 0 (std::string::assign(p, -1) throws) or negative.
  const Bytes cmd = encode(a_command());
  for (std::int32_t len : {0, -1, std::numeric_limits<std::int32_t>::min()}) {
    Bytes c = cmd;
    put_i32(c, 40, len);
    EXPECT_EQ(wire::check<rudder_cmd_t>(c.data(), c.size()), Verdict::kBadLength) << len;
  }
  // force_reply_t: terms[num_states][num_terms][6] with num_terms forged, and a batch so large
  // that only empty inner dimensions could back it.
  force_reply_t r = a_reply();
  const Bytes rep = encode(r);
  const size_t num_terms_at = 8 + 8 * 3 + 4 + 1 + 4 + r.error.size() + 1 + 4 + 2 * 48;
  Bytes t = rep;
  put_i32(t, num_terms_at, 1 << 30);
  EXPECT_EQ(wire::check<force_reply_t>(t.data(), t.size()), Verdict::kBadLength);
  force_reply_t empty{};
  empty.num_states = 0;
  empty.num_terms = 0;
  Bytes e = encode(empty);
  const size_t n_at = 8 + 8 * 3 + 4 + 1 + 4 + 1;
  put_i32(e, n_at, 1 << 24);
  EXPECT_NE(wire::check<force_reply_t>(e.data(), e.size()), Verdict::kOk);
}

}  // namespace
