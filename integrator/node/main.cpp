// shipsim-integrator: the master clock of the process network. Waits for SHIPSIM_HULL_PROPERTIES,
// publishes SHIPSIM_RUN_INFO and SHIPSIM_STATE, and at every control instant waits for the
// autopilot's SHIPSIM_RUDDER_CMD; between instants it integrates the ship, calling hull_forces with
// batched SHIPSIM_FORCE_REQUEST / SHIPSIM_FORCE_REPLY as often as its method needs. A node silent
// longer than run.node_timeout_s ends the run with an error naming it.
#include <unistd.h>

#include <iostream>

#include <shipsim/force_reply_t.hpp>
#include <shipsim/force_request_t.hpp>
#include <shipsim/hull_properties_t.hpp>
#include <shipsim/rudder_cmd_t.hpp>

#include "hull_properties_message.hpp"
#include "message_recorder.hpp"
#include "shipsim/cli.hpp"

namespace {

using namespace shipsim;

struct Timing {
  double retry_s, timeout_s;
};

// ForceSource over LCM: request/reply with ids, retries and a deadline.
class LcmForceClient final : public ForceSource {
 public:
  LcmForceClient(LcmNode& node, Timing timing) : node_(node), timing_(timing) {
    node_.subscribe<force_reply_t>(channel::kForceReply, [this](const force_reply_t& r) {
      if (r.client_id != client_id_ || r.request_id != pending_) return;  // someone else's, or late
      reply_ = r;
      have_reply_ = true;
    });
    request_.client_id = client_id_;
  }
  void set_seq(std::int64_t seq) { seq_ = seq; }

  void forces(int n, const double* t, const Eigen::Ref<const ode::Mat>& Y,
              Eigen::Ref<ForceMatrix> F) override {
    for (int first = 0; first < n; first += kMaxBatch) {
      const int m = std::min(kMaxBatch, n - first);
      call(m, t + first, Y.middleCols(first, m), F.middleCols(first, m));
    }
  }

 private:
  static constexpr int kMaxBatch = 64;
  void call(int n, const double* t, const Eigen::Ref<const ode::Mat>& Y,
            Eigen::Ref<ForceMatrix> F) {
    ++calls_;
    request_.utime = to_utime(t[0]);
    request_.seq = seq_;
    request_.request_id = ++last_id_;
    request_.num_states = n;
    request_.t_s.assign(t, t + n);
    request_.state.resize(static_cast<size_t>(n), std::vector<double>(kStateSize));
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < kStateSize; ++j) {
        request_.state[static_cast<size_t>(i)][static_cast<size_t>(j)] = Y(j, i);
      }
    }
    pending_ = request_.request_id;
    have_reply_ = false;
    const auto t0 = Clock::now();
    while (true) {
      node_.publish(channel::kForceRequest, request_);
      if (node_.wait_until([this] { return have_reply_; }, timing_.retry_s)) break;
      if (stop_requested()) throw NodeError("integrator", "stopped by a signal");
      if (seconds_since(t0) >= timing_.timeout_s) {
        throw NodeError("hull_forces",
                        "hull_forces (shipsim-hull) silent for " +
                            std::to_string(seconds_since(t0)) + " s: no " + channel::kForceReply +
                            " to request " + std::to_string(pending_) + " (state seq " +
                            std::to_string(seq_) + ")");
      }
    }
    if (reply_.status != 0) {
      throw NodeError("hull_forces", "hull_forces rejected request " + std::to_string(pending_) +
                                         ": " + reply_.error);
    }
    bool shape_ok = reply_.num_states == n && reply_.force.size() == static_cast<size_t>(n);
    for (const auto& row : reply_.force) shape_ok = shape_ok && row.size() == 6;
    if (!shape_ok) {
      throw NodeError("hull_forces", "hull_forces answered request " + std::to_string(pending_) +
                                         " with the wrong batch size");
    }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < 6; ++j) F(j, i) = reply_.force[static_cast<size_t>(i)][static_cast<size_t>(j)];
  }

  LcmNode& node_;
  Timing timing_;
  const std::int32_t client_id_ = static_cast<std::int32_t>(getpid());
  force_request_t request_{};
  force_reply_t reply_{};
  std::int64_t last_id_ = 0, pending_ = -1, seq_ = 0;
  bool have_reply_ = false;
};

// RudderSource over LCM: the STATE just published is answered by RUDDER_CMD with its seq; on
// silence the STATE is published again.
class LcmRudderClient final : public RudderSource {
 public:
  LcmRudderClient(LcmNode& node, Timing timing, LcmForceClient& forces)
      : node_(node), timing_(timing), forces_(forces) {
    node_.subscribe<rudder_cmd_t>(channel::kRudderCmd, [this](const rudder_cmd_t& c) {
      if (c.seq != waiting_for_ || !std::isfinite(c.rudder_cmd_rad)) return;
      cmd_ = c.rudder_cmd_rad;
      answered_ = true;
    });
  }
  double command(const StateSample& s) override {
    forces_.set_seq(s.seq);
    waiting_for_ = s.seq;
    answered_ = false;
    const auto t0 = Clock::now();
    const auto msg = to_message(s);
    while (!node_.wait_until([this] { return answered_; }, timing_.retry_s)) {
      if (stop_requested()) throw NodeError("integrator", "stopped by a signal");
      if (seconds_since(t0) >= timing_.timeout_s) {
        throw NodeError("autopilot", "autopilot silent for " + std::to_string(seconds_since(t0)) +
                                         " s: no " + channel::kRudderCmd + " for state seq " +
                                         std::to_string(s.seq));
      }
      node_.publish(channel::kState, msg);
    }
    return cmd_;
  }

 private:
  LcmNode& node_;
  Timing timing_;
  LcmForceClient& forces_;
  std::int64_t waiting_for_ = -1;
  double cmd_ = 0;
  bool answered_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  const std::string prog = "shipsim-integrator";
  auto cl = parse_command_line(argc, argv, prog,
                               "The master clock: integrates the ship over LCM (lock-step).");
  return guarded_main(prog, [&]() -> int {
    const RunSettings settings = RunSettings::from_config(cl.config);
    if (cl.check_only) return 0;
    install_stop_handlers();
    const Timing timing{cl.config.number("run.rpc_retry_s"), cl.config.number("run.node_timeout_s")};
    const double startup = cl.config.number("run.startup_timeout_s");
    LcmNode node(cl.lcm_url, "integrator");

    HullProperties props;
    bool have_props = false;
    node.subscribe<hull_properties_t>(channel::kHullProperties, [&](const hull_properties_t& m) {
      if (have_props) return;
      if (!from_message(m, props)) {
        node.count_garbage();
        return;
      }
      have_props = true;
    });
    if (!node.wait_until([&] { return have_props; }, startup)) {
      if (stop_requested()) return 1;
      std::cerr << prog << ": error: no " << channel::kHullProperties
                << " from hull_forces (shipsim-hull) within " << startup << " s\n";
      return 1;
    }
    LcmForceClient forces(node, timing);
    LcmRudderClient rudder(node, timing, forces);
    MessageRecorder recorder(
        [&](const std::string& ch, const std::vector<std::uint8_t>& bytes) {
          node.publish_raw(ch, bytes);
        },
        "lcm", cl.config.integer("run.seed"));
    recorder.set_method(settings.method);
    const RunResult r = run_simulation(settings, cl.config, props, forces, rudder, recorder);
    if (r.exit_code != 0) {
      std::cerr << prog << ": error: " << r.error << "\n";
    } else if (r.capsized) {
      std::cout << prog << ": capsized at t = " << r.capsize_time << " s\n";
    } else {
      std::cout << prog << ": reached t = " << r.t_final << " s\n";
    }
    return r.exit_code;
  });
}
