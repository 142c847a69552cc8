// shipsim-inject (test tool): publishes garbage into a running shipsim network and says how much
// each node should have rejected. Raw LCM, so it can send what no well-behaved node would:
//
//  1. blind garbage on every channel a node subscribes to: empty and short buffers, random bytes,
//     another type's message, truncated and padded messages, forged array and string lengths
//     (negative, 2^28 and 2^31 - 1 elements, a zero-length string), absurd batch sizes, and
//     decodable messages carrying NaN or infinite numbers;
//  2. spoofing: for the next --spoof force requests and states of the run it answers with forged
//     garbage carrying the very ids the integrator waits for (NaN and infinite forces, a batch of
//     65, a bad status, NaN rudder commands), and re-publishes NaN copies of the states and of the
//     requests (the latter with a request id far ahead, which must not move hull_forces' cache on).
//
// It waits for STATE seq >= --wait-seq first, and prints "expect CHANNEL N" for each channel
// (every message it sent there must be rejected by that channel's subscriber), then "done".
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <lcm/lcm-cpp.hpp>
#include <shipsim/event_t.hpp>
#include <shipsim/force_reply_t.hpp>
#include <shipsim/force_request_t.hpp>
#include <shipsim/hull_properties_t.hpp>
#include <shipsim/rudder_cmd_t.hpp>
#include <shipsim/ship_state_t.hpp>
#include <shipsim/wave_field_t.hpp>

#include "wire_check.hpp"
#include "shipsim/cli.hpp"

namespace {

using Bytes = std::vector<std::uint8_t>;
using namespace shipsim;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const std::string kReq = "SHIPSIM_FORCE_REQUEST", kRep = "SHIPSIM_FORCE_REPLY",
                  kState = "SHIPSIM_STATE", kCmd = "SHIPSIM_RUDDER_CMD",
                  kWave = "SHIPSIM_WAVE_FIELD", kProps = "SHIPSIM_HULL_PROPERTIES",
                  kEvent = "SHIPSIM_EVENT";

template <class Msg>
Bytes encode(const Msg& m) {
  Bytes b(static_cast<size_t>(m.getEncodedSize()));
  if (m.encode(b.data(), 0, static_cast<int>(b.size())) != static_cast<int>(b.size())) {
    throw std::logic_error("encode failed");
  }
  return b;
}
void put_i32(Bytes& b, size_t at, std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  for (int i = 0; i < 4; ++i) b[at + static_cast<size_t>(i)] = static_cast<std::uint8_t>(u >> (24 - 8 * i));
}

force_request_t request(int n, std::int32_t client) {
  force_request_t r{};
  r.utime = 1000000;
  r.seq = 1;
  r.request_id = 1;
  r.client_id = client;
  r.num_states = n;
  r.t_s.assign(static_cast<size_t>(n), 1.0);
  r.state.assign(static_cast<size_t>(n), std::vector<double>(14, 0.0));
  return r;
}
force_reply_t reply(int n, std::int32_t client, std::int64_t id) {
  force_reply_t r{};
  r.client_id = client;
  r.request_id = id;
  r.num_states = n;
  r.force.assign(static_cast<size_t>(n), std::vector<double>(6, 1.0));
  r.deck_water_rate_m3ps.assign(static_cast<size_t>(n), 0.0);
  return r;
}
rudder_cmd_t command(double v, std::int64_t seq) {
  rudder_cmd_t c{};
  c.seq = seq;
  c.rudder_cmd_rad = v;
  c.autopilot = "shipsim-inject";
  return c;
}
wave_field_t wave(double amplitude) {
  wave_field_t w{};
  w.field_id = 987654321;
  w.description = "garbage";
  w.num_components = 1;
  w.amplitude_m = {amplitude};
  w.omega_radps = {0.7};
  w.wavenumber_radpm = {0.05};
  w.direction_rad = {0};
  w.phase_rad = {0};
  return w;
}
hull_properties_t props(double mass) {
  hull_properties_t p{};
  p.hull_name = "garbage";
  p.mass_kg = mass;
  for (int i = 0; i < 3; ++i) p.inertia_kgm2[i][i] = 1e6;
  p.rudder_time_constant_s = 1;
  p.rudder_max_rate_radps = 0.1;
  return p;
}

// The cases every subscriber must reject, whatever its type: `good` is a valid message of the
// channel's type, `other` one of another type.
std::vector<Bytes> wire_garbage(const Bytes& good, const Bytes& other, std::mt19937& rng) {
  std::vector<Bytes> out;
  out.push_back({});                                  // empty
  out.push_back(Bytes(good.begin(), good.begin() + 7));  // shorter than a fingerprint
  Bytes noise(200);
  for (auto& c : noise) c = static_cast<std::uint8_t>(rng());
  out.push_back(noise);                               // no type at all
  out.push_back(other);                               // another type
  out.push_back(Bytes(good.begin(), good.begin() + static_cast<long>(good.size() / 2)));  // truncated
  out.push_back(Bytes(good.begin(), good.end() - 1));  // one byte short
  Bytes padded = good;
  padded.insert(padded.end(), {1, 2, 3});
  out.push_back(padded);                              // trailing bytes
  return out;
}

// Progress of the run, and the spoofing hooks. (At namespace scope and called through
// subscribeFunction, the way the nodes subscribe: UBSan's vptr check rejects LCM's
// method-handler template instantiated on a class local to main.)
struct Hooks {
  lcm::LCM* lcm;
  lcm::LCM* force;  // the force bus (docs/PROTOCOL.md, "Two buses"); == lcm on one bus
  std::int32_t me;
  int spoof;
  std::int64_t seq = -1, utime = 0;
  int requests_spoofed = 0, states_spoofed = 0;
  bool spoofing = false;
  std::map<std::string, int>* sent;
  void pub(const std::string& ch, const Bytes& b) {
    (ch == kReq || ch == kRep ? force : lcm)->publish(ch, b.data(), static_cast<unsigned>(b.size()));
    ++(*sent)[ch];
  }
  void on_state(const lcm::ReceiveBuffer* rb, const std::string&) {
    ship_state_t s{};
    // The wire check first, as every node does: this process hears its own garbage too, and
    // lcm-gen's decoder trusts a forged length (a crash here ended the garbage test, rc 139).
    if (shipsim::wire::check<ship_state_t>(rb->data, rb->data_size) != shipsim::wire::Verdict::kOk) return;
    if (s.decode(rb->data, 0, static_cast<int>(rb->data_size)) < 0) return;
    bool finite = std::isfinite(s.t_s) && std::isfinite(s.rudder_rad);
    for (int i = 0; i < 6; ++i) finite = finite && std::isfinite(s.eta[i]) && std::isfinite(s.nu[i]);
    if (!finite) return;  // one of ours
    seq = std::max(seq, s.seq);
    utime = s.utime;
    if (!spoofing || states_spoofed >= spoof) return;
    const int k = states_spoofed++;
    pub(kCmd, encode(command(k % 2 ? kInf : kNaN, s.seq)));  // answers its very seq
    ship_state_t bad = s;
    (k % 3 == 0 ? bad.eta[3] : k % 3 == 1 ? bad.nu[5] : bad.rudder_rad) = k % 2 ? -kInf : kNaN;
    pub(kState, encode(bad));
  }
  void on_request(const lcm::ReceiveBuffer* rb, const std::string&) {
    force_request_t r{};
    if (!spoofing || requests_spoofed >= spoof) return;
    if (shipsim::wire::check<force_request_t>(rb->data, rb->data_size) != shipsim::wire::Verdict::kOk) return;
    if (r.decode(rb->data, 0, static_cast<int>(rb->data_size)) < 0 || r.client_id == me) return;
    if (r.num_states < 1 || r.num_states > 64) return;
    bool finite = true;
    for (const auto& row : r.state)
      for (double v : row) finite = finite && std::isfinite(v);
    if (!finite) return;  // one of ours
    const int k = requests_spoofed++;
    force_reply_t rep = reply(r.num_states, r.client_id, r.request_id);
    rep.utime = r.utime;
    rep.seq = r.seq;
    switch (k % 4) {
      case 0: rep.force[0][3] = kNaN; break;
      case 1: rep.force.back()[1] = -kInf; break;
      case 2: rep = reply(65, r.client_id, r.request_id); break;
      default: rep.status = 7; break;
    }
    pub(kRep, encode(rep));
    force_request_t ahead = r;
    ahead.request_id = r.request_id + 1000000000;
    ahead.state[0][k % 14] = kNaN;
    pub(kReq, encode(ahead));
  }
};
void on_state_cb(const lcm::ReceiveBuffer* rb, const std::string& ch, Hooks* h) {
  h->on_state(rb, ch);
}
void on_request_cb(const lcm::ReceiveBuffer* rb, const std::string& ch, Hooks* h) {
  h->on_request(rb, ch);
}

}  // namespace

int main(int argc, char** argv) {
  std::string url, force_url;
  int wait_seq = 3, spoof = 20, gap_ms = 2;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "shipsim-inject: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--lcm-url") url = value();
    else if (a == "--force-lcm-url") force_url = value();
    else if (a == "--wait-seq") wait_seq = std::stoi(value());
    else if (a == "--spoof") spoof = std::stoi(value());
    else if (a == "--gap-ms") gap_ms = std::stoi(value());
    else {
      std::cerr << "usage: shipsim-inject --lcm-url URL [--force-lcm-url URL] [--wait-seq K] [--spoof N] [--gap-ms MS]\n";
      return 2;
    }
  }
  if (url.empty()) {
    std::cerr << "shipsim-inject: --lcm-url is required (never the default URL)\n";
    return 2;
  }
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::cerr << "shipsim-inject: cannot start LCM on " << url << "\n";
    return 1;
  }
  // The force bus: the launcher's rule unless given (force_bus_url, common/cli.cpp).
  if (force_url.empty()) force_url = force_bus_url(url);
  std::unique_ptr<lcm::LCM> force_bus;
  if (force_url != url) {
    force_bus = std::make_unique<lcm::LCM>(force_url);
    if (!force_bus->good()) {
      std::cerr << "shipsim-inject: cannot start LCM on " << force_url << "\n";
      return 1;
    }
  }
  lcm::LCM& force = force_bus ? *force_bus : lcm;
  // Handles one message of either bus, waiting up to timeout_ms; returns how many it handled.
  auto handle = [&](int timeout_ms) {
    if (!force_bus) return lcm.handleTimeout(timeout_ms) > 0 ? 1 : 0;
    pollfd fds[2] = {{force.getFileno(), POLLIN, 0}, {lcm.getFileno(), POLLIN, 0}};
    if (::poll(fds, 2, timeout_ms) <= 0) return 0;
    int n = 0;
    if ((fds[0].revents & POLLIN) != 0 && force.handle() == 0) ++n;
    if ((fds[1].revents & POLLIN) != 0 && lcm.handle() == 0) ++n;
    return n;
  };
  const auto me = static_cast<std::int32_t>(getpid());
  std::map<std::string, int> sent;
  auto publish = [&](const std::string& ch, const Bytes& b) {
    (ch == kReq || ch == kRep ? force : lcm).publish(ch, b.data(), static_cast<unsigned>(b.size()));
    ++sent[ch];
    std::this_thread::sleep_for(std::chrono::milliseconds(gap_ms));
  };

  Hooks hooks{&lcm, &force, me, spoof, -1, 0, 0, 0, false, &sent};
  lcm.subscribeFunction(kState, &on_state_cb, &hooks);
  force.subscribeFunction(kReq, &on_request_cb, &hooks);

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (hooks.seq < wait_seq) {
    if (std::chrono::steady_clock::now() > deadline) {
      std::cerr << "shipsim-inject: no SHIPSIM_STATE seq " << wait_seq << " within 30 s\n";
      return 1;
    }
    handle(50);
  }
  const std::int64_t seq = hooks.seq;
  hooks.spoofing = true;

  std::mt19937 rng(12345);
  std::vector<std::pair<std::string, Bytes>> cases;
  auto add_wire = [&](const std::string& ch, const Bytes& good, const Bytes& other) {
    for (auto& b : wire_garbage(good, other, rng)) cases.emplace_back(ch, b);
  };
  const Bytes an_event = encode(event_t{});
  // hull_forces: SHIPSIM_FORCE_REQUEST.
  {
    const Bytes good = encode(request(2, me));
    add_wire(kReq, good, an_event);
    for (std::int32_t n : {std::numeric_limits<std::int32_t>::max(), 1 << 28, -3}) {
      Bytes b = good;
      put_i32(b, 37, n);  // num_states: after hash, utime, seq, request_id, client_id, want_breakdown
      cases.emplace_back(kReq, b);
    }
    cases.emplace_back(kReq, encode(request(65, me)));  // beyond the batch limit, decodable
    cases.emplace_back(kReq, encode(request(0, me)));
    auto r = request(3, me);
    r.state[1][4] = kNaN;
    cases.emplace_back(kReq, encode(r));
    r = request(1, me);
    r.t_s[0] = kInf;
    cases.emplace_back(kReq, encode(r));
  }
  // integrator: SHIPSIM_FORCE_REPLY (sizes forged and non-finite forces; ids of nobody).
  {
    force_reply_t r = reply(2, me, 1);
    r.error = "x";
    const Bytes good = encode(r);
    add_wire(kRep, good, an_event);
    Bytes b = good;
    put_i32(b, 37, 0);  // the error string's length (it counts the NUL): 0 is impossible
    cases.emplace_back(kRep, b);
    b = good;
    put_i32(b, 37, -100);
    cases.emplace_back(kRep, b);
    b = good;
    put_i32(b, 43, std::numeric_limits<std::int32_t>::max());  // num_states, after "x\0"
    cases.emplace_back(kRep, b);
    b = good;
    put_i32(b, 47 + 2 * 48, 1 << 30);  // num_terms
    cases.emplace_back(kRep, b);
    cases.emplace_back(kRep, encode(reply(1000, me, 1)));  // a batch no request has
    r = reply(2, me, 1);
    r.force[1][5] = kNaN;
    cases.emplace_back(kRep, encode(r));
    r = reply(1, me, 1);
    r.num_terms = 1;
    r.term_names = {"t"};
    r.terms = {{{0, 0, kInf, 0, 0, 0}}};
    cases.emplace_back(kRep, encode(r));
    r = reply(1, me, 1);
    r.status = -4;
    cases.emplace_back(kRep, encode(r));
  }
  // autopilot: SHIPSIM_STATE (the run's current seq, non-finite numbers).
  {
    ship_state_t s{};
    s.seq = seq;
    s.utime = hooks.utime;
    add_wire(kState, encode(s), an_event);
    for (int k = 0; k < 4; ++k) {
      ship_state_t bad = s;
      (k == 0 ? bad.t_s : k == 1 ? bad.eta[0] : k == 2 ? bad.nu[2] : bad.rudder_rad) =
          k % 2 ? kInf : kNaN;
      cases.emplace_back(kState, encode(bad));
    }
  }
  // integrator: SHIPSIM_RUDDER_CMD.
  {
    const Bytes good = encode(command(0.1, seq + 1));
    add_wire(kCmd, good, an_event);
    Bytes b = good;
    put_i32(b, 40, 0);  // the autopilot name's length
    cases.emplace_back(kCmd, b);
    b = good;
    put_i32(b, 40, std::numeric_limits<std::int32_t>::min());
    cases.emplace_back(kCmd, b);
    for (double v : {kNaN, kInf, -kInf}) cases.emplace_back(kCmd, encode(command(v, seq + 1)));
  }
  // hull_forces: SHIPSIM_WAVE_FIELD.
  {
    const Bytes good = encode(wave(1.0));
    add_wire(kWave, good, an_event);
    Bytes b = good;
    put_i32(b, 40 + 4 + 8 + 32, 1 << 30);  // num_components, after "garbage\0" and 4 doubles
    cases.emplace_back(kWave, b);
    cases.emplace_back(kWave, encode(wave(kNaN)));
    cases.emplace_back(kWave, encode(wave(-1.0)));
  }
  // integrator: SHIPSIM_HULL_PROPERTIES.
  {
    const Bytes good = encode(props(1e6));
    add_wire(kProps, good, an_event);
    Bytes b = good;
    put_i32(b, 24, -1);  // hull_name's length
    cases.emplace_back(kProps, b);
    cases.emplace_back(kProps, encode(props(kNaN)));
    cases.emplace_back(kProps, encode(props(-5)));
  }
  // hull_forces and autopilot: SHIPSIM_EVENT (only undecodable ones: a decodable final event
  // would legitimately end the run).
  {
    event_t e{};
    e.node = "inject";
    e.message = "garbage";
    const Bytes good = encode(e);
    add_wire(kEvent, good, encode(command(0, 0)));
    Bytes b = good;
    put_i32(b, 34, 0);  // the node name's length
    cases.emplace_back(kEvent, b);
  }

  for (const auto& [ch, b] : cases) {
    publish(ch, b);
    while (handle(0) > 0) {
    }
  }
  // Let the spoofing run its course.
  const auto spoof_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while ((hooks.requests_spoofed < spoof || hooks.states_spoofed < spoof) &&
         std::chrono::steady_clock::now() < spoof_deadline) {
    handle(20);
  }
  if (hooks.requests_spoofed < spoof || hooks.states_spoofed < spoof) {
    std::cerr << "shipsim-inject: the run ended before " << spoof << " requests and states were spoofed ("
              << hooks.requests_spoofed << ", " << hooks.states_spoofed << ")\n";
    return 1;
  }
  for (const auto& [ch, n] : sent) std::cout << "expect " << ch << " " << n << "\n";
  std::cout << "done after state seq " << hooks.seq << "\n";
  return 0;
}
