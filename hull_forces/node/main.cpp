// shipsim-hull: loads the ship, waits for the sea (SHIPSIM_WAVE_FIELD), publishes
// SHIPSIM_HULL_PROPERTIES (every 0.1 s until the first request, then every second) and answers
// batched SHIPSIM_FORCE_REQUESTs. Requests are idempotent: a repeated request id gets the cached
// reply; an older one is ignored. Malformed requests (a batch size outside 1..64, non-finite
// numbers) are answered with status 1, counted, and neither cached nor allowed to move a client's
// request id on, so a forged request cannot block the real client's next one.
#include <cmath>
#include <iostream>
#include <map>

#include <shipsim/event_t.hpp>
#include <shipsim/force_reply_t.hpp>
#include <shipsim/force_request_t.hpp>
#include <shipsim/wave_field_t.hpp>

#include "hull_properties_message.hpp"
#include "shipsim/hull_geometry_message.hpp"
#include "lcm_node.hpp"
#include "shipsim/cli.hpp"
#include "shipsim/hull_model.hpp"
#include "shipsim/wave_message.hpp"

namespace {

using namespace shipsim;

constexpr int kMaxBatch = 64;
// Clients whose last reply is cached (a run has one; forged client ids must not grow the cache).
constexpr std::size_t kMaxClients = 16;

struct Invalid {
  std::string reason;  // counted under this
  std::string detail;  // the reply's error text
};

Invalid validate(const force_request_t& r) {
  if (r.num_states < 1 || r.num_states > kMaxBatch) {
    return {"bad batch size", "num_states " + std::to_string(r.num_states) + " outside 1.." +
                                  std::to_string(kMaxBatch)};
  }
  if (r.t_s.size() != static_cast<size_t>(r.num_states) ||
      r.state.size() != static_cast<size_t>(r.num_states)) {
    return {"inconsistent sizes", "array sizes do not match num_states"};
  }
  for (int i = 0; i < r.num_states; ++i) {
    if (!std::isfinite(r.t_s[static_cast<size_t>(i)])) return {"non-finite", "non-finite time"};
    if (r.state[static_cast<size_t>(i)].size() != kStateSize) {
      return {"inconsistent sizes", "a state is not " + std::to_string(kStateSize) + " numbers"};
    }
    for (double v : r.state[static_cast<size_t>(i)]) {
      if (!std::isfinite(v)) return {"non-finite", "non-finite state"};
    }
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  const std::string prog = "shipsim-hull";
  auto cl = parse_command_line(argc, argv, prog,
                               "Owns the ship: hull properties and batched force evaluation.");
  return guarded_main(prog, [&] {
    hull::HullModel model(cl.config);
    if (cl.check_only) return 0;
    install_stop_handlers();
    const double startup = cl.config.number("run.startup_timeout_s");
    LcmNode node(cl.lcm_url, "hull_forces", cl.force_lcm_url);
    // The integrator's next request usually follows a reply within microseconds; spinning for it
    // is off, as in the integrator (kSpinUs there), unless $SHIPSIM_SPIN_US asks.
    node.set_spin(std::chrono::microseconds(0));

    std::int64_t field_id = -1;
    bool have_field = false;
    node.subscribe<wave_field_t>(channel::kWaveField, [&](const wave_field_t& m) {
      if (m.field_id == field_id) return;
      wave::WaveField f;
      if (!wave::from_message(m, f)) {
        node.reject(channel::kWaveField, "invalid wave field");
        return;
      }
      model.set_wave_field(f);
      field_id = m.field_id;
      have_field = true;
    });

    struct Cached {
      std::int64_t request_id = -1;
      std::int64_t last_use = 0;
      force_reply_t reply;
    };
    std::map<std::int32_t, Cached> cache;
    std::int64_t uses = 0;
    bool served = false, done = false;
    StateVector y;
    hull::Breakdown breakdown;
    force_reply_t bad{};
    std::vector<float>* t_compute = node.stages().stage("hull: evaluate forces");
    std::vector<float>* t_send = node.stages().stage("hull: encode and send reply");
    node.subscribe<force_request_t>(channel::kForceRequest, [&](const force_request_t& r) {
      if (const Invalid inv = validate(r); !inv.reason.empty()) {
        node.reject(channel::kForceRequest, inv.reason);
        bad = force_reply_t{};
        bad.utime = r.utime;
        bad.seq = r.seq;
        bad.request_id = r.request_id;
        bad.client_id = r.client_id;
        bad.status = 1;
        bad.error = inv.detail;
        node.publish(channel::kForceReply, bad);
        return;
      }
      if (cache.size() >= kMaxClients && !cache.count(r.client_id)) {
        auto oldest = cache.begin();
        for (auto it = cache.begin(); it != cache.end(); ++it) {
          if (it->second.last_use < oldest->second.last_use) oldest = it;
        }
        cache.erase(oldest);
      }
      Cached& c = cache[r.client_id];
      c.last_use = ++uses;
      if (r.request_id == c.request_id) {  // a retry: same answer
        node.publish(channel::kForceReply, c.reply);
        return;
      }
      if (r.request_id < c.request_id) return;  // stale
      served = true;
      const auto t0 = t_compute ? Clock::now() : Clock::time_point{};
      force_reply_t& rep = c.reply;
      rep = force_reply_t{};
      rep.utime = r.utime;
      rep.seq = r.seq;
      rep.request_id = r.request_id;
      rep.client_id = r.client_id;
      {
        const bool want = r.want_breakdown != 0;
        rep.num_states = r.num_states;
        rep.force.assign(static_cast<size_t>(r.num_states), std::vector<double>(6));
        rep.deck_water_rate_m3ps.assign(static_cast<size_t>(r.num_states), 0.0);
        if (want) {
          rep.num_terms = hull::kNumTerms;
          rep.term_names.assign(hull::term_names().begin(), hull::term_names().end());
          rep.terms.assign(static_cast<size_t>(r.num_states),
                           std::vector<std::vector<double>>(hull::kNumTerms,
                                                            std::vector<double>(6)));
        }
        // Each state's added mass when it follows the immersion (the integrator's mass matrix).
        const bool varies = model.added_mass_varies();
        if (varies) {
          rep.num_added_mass = kUpperTriangle6;
          rep.added_mass.assign(static_cast<size_t>(r.num_states),
                                std::vector<double>(kUpperTriangle6));
        }
        for (int i = 0; i < r.num_states; ++i) {
          const auto si = static_cast<size_t>(i);
          for (int j = 0; j < kStateSize; ++j) y(j) = r.state[si][static_cast<size_t>(j)];
          const Vector6 f = model.force(r.t_s[si], y, want ? &breakdown : nullptr);
          for (int j = 0; j < 6; ++j) rep.force[si][static_cast<size_t>(j)] = f(j);
          if (varies) pack_upper_triangle(model.added_mass(), rep.added_mass[si].data());
          rep.deck_water_rate_m3ps[si] = model.deck_water_rate(r.t_s[si], y);
          if (want) {
            for (int k = 0; k < hull::kNumTerms; ++k)
              for (int j = 0; j < 6; ++j)
                rep.terms[si][static_cast<size_t>(k)][static_cast<size_t>(j)] = breakdown[k](j);
          }
          if (!f.allFinite() || !std::isfinite(rep.deck_water_rate_m3ps[si])) {
            rep.status = 2;
            rep.error = "non-finite force at t = " + std::to_string(r.t_s[si]);
          }
        }
      }
      c.request_id = r.request_id;
      const auto t1 = t_compute ? Clock::now() : Clock::time_point{};
      node.publish(channel::kForceReply, rep);
      if (t_compute) {
        StageTimes::add(t_compute, t0, t1);
        StageTimes::add(t_send, t1, Clock::now());
      }
    });
    node.subscribe<event_t>(channel::kEvent, [&](const event_t& e) { done |= e.ends_run != 0; });

    if (!node.wait_until([&] { return have_field; }, startup)) {
      if (stop_requested()) return 0;
      throw std::runtime_error("no " + channel::kWaveField + " from wave_model (shipsim-wave) within " +
                               std::to_string(startup) + " s");
    }
    const auto props_msg = to_message(model.properties(), 0);
    // The sections (about 10 KB): with every HULL_PROPERTIES until the integrator is served, then
    // with every 10th, so a log (and a viewer that joins late) has them without doubling the traffic.
    const hull_geometry_t geometry_msg = hull::geometry_message(model, cl.config);
    std::int64_t seq = 0, geometry_seq = 0;
    auto last = Clock::now() - std::chrono::hours(1);
    while (!stop_requested() && !done) {
      if (seconds_since(last) >= (served ? 1.0 : 0.1)) {
        auto m = props_msg;
        m.seq = seq++;
        node.publish(channel::kHullProperties, m);
        if (!served || m.seq % 10 == 0) {
          auto gm = geometry_msg;
          gm.seq = geometry_seq++;  // numbered on its own, so the log shows no gap
          node.publish(channel::kHullGeometry, gm);
        }
        last = Clock::now();
      }
      node.spin_for(0.05);
    }
    node.report_rejected(std::cerr, prog);
    return 0;
  });
}
