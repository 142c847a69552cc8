#include "lcm_node.hpp"

#include <poll.h>
#include <sched.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <sstream>
#include <thread>

namespace shipsim {
namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop.store(true); }
}  // namespace

bool stop_requested() { return g_stop.load(); }

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

LcmNode::LcmNode(const std::string& url, std::string node_name, const std::string& force_url)
    : stages_(node_name), lcm_(url), name_(std::move(node_name)), url_(url.empty() ? "(LCM default)" : url) {
  if (!lcm_.good()) {
    throw std::runtime_error(
        "cannot start LCM on " + url_ +
        " (is there a multicast route? ip link set lo up; ip route add 224.0.0.0/4 dev lo)");
  }
  if (!force_url.empty() && force_url != url) {
    force_lcm_ = std::make_unique<lcm::LCM>(force_url);
    force_url_ = force_url;
    if (!force_lcm_->good()) {
      throw std::runtime_error("cannot start LCM on the force bus " + force_url +
                               " (is there a multicast route? ip link set lo up; ip route add "
                               "224.0.0.0/4 dev lo)");
    }
  }
  if (const char* us = std::getenv("SHIPSIM_SPIN_US"); us && *us) {
    // Benchmarks compare against no spinning (bench/transport_bench.sh); not for normal runs.
    char* end = nullptr;
    const long v = std::strtol(us, &end, 10);
    if (*end != '\0' || v < 0 || v > 100000) {
      throw std::runtime_error(std::string("SHIPSIM_SPIN_US: '") + us +
                               "' is not a number of microseconds 0..100000");
    }
    spin_override_ = std::chrono::microseconds(v);
  }
  if (const char* spec = std::getenv("SHIPSIM_TEST_DROP"); spec && *spec) {
    std::stringstream in(spec);
    std::string item;
    while (std::getline(in, item, ',')) {
      const auto colon = item.rfind(':');
      long long every = 0;
      try {
        every = colon == std::string::npos ? 0 : std::stoll(item.substr(colon + 1));
      } catch (const std::exception&) {
        every = 0;
      }
      if (every < 1) {
        throw std::runtime_error("SHIPSIM_TEST_DROP: '" + item +
                                 "' is not CHANNEL:N with N >= 1 (drop every N-th message)");
      }
      drop_[item.substr(0, colon)].every = every;
    }
  }
}

std::int64_t LcmNode::test_dropped() const {
  std::int64_t n = 0;
  for (const auto& d : drop_) n += d.second.dropped;
  return n;
}

LcmNode::~LcmNode() {
  for (auto& s : subs_) s->lcm->unsubscribe(s->sub);
}

void LcmNode::trampoline(const lcm::ReceiveBuffer* rb, const std::string&, Sub* s) {
  // Never let an exception cross LCM's C dispatch: keep the first one and rethrow after handle().
  if (s->node->pending_) return;
  try {
    s->decode_and_call(rb);
  } catch (...) {
    s->node->pending_ = std::current_exception();
  }
}

int LcmNode::handle_once(int timeout_ms) {
  // Wait on both buses (or the one), then dispatch one message from each that has one (force
  // first: it is the hot path). handle() does not block on a bus whose descriptor is readable.
  pollfd fds[2] = {{lcm_.getFileno(), POLLIN, 0}, {-1, POLLIN, 0}};
  lcm::LCM* bus[2] = {&lcm_, nullptr};
  nfds_t n = 1;
  if (force_lcm_) {
    fds[1] = fds[0];
    bus[1] = bus[0];
    fds[0] = {force_lcm_->getFileno(), POLLIN, 0};
    bus[0] = force_lcm_.get();
    n = 2;
  }
  int rc = 0;
  if (timeout_ms > 0 && spin_ > Clock::duration::zero()) {
    // Busy-poll briefly before sleeping: an answer due within the spin is picked up without the
    // scheduler's wake-up of this thread (docs/results/transport.md, "Where a network round trip's
    // time goes"). sched_yield lets LCM's receive thread, which must run first, have this core.
    const auto until = Clock::now() + spin_;
    while ((rc = ::poll(fds, n, 0)) == 0 && Clock::now() < until && !stop_requested()) {
      sched_yield();
    }
  }
  if (rc == 0) rc = ::poll(fds, n, timeout_ms);
  if (rc > 0) {
    rc = 0;
    for (nfds_t i = 0; i < n; ++i) {
      if ((fds[i].revents & POLLIN) != 0 && bus[i]->handle() == 0) ++rc;
    }
    for (nfds_t i = 0; i < n; ++i) {
      if (fds[i].revents & (POLLERR | POLLHUP | POLLNVAL)) rc = -1;
    }
  }
  // A signal interrupts the wait (EINTR); that is a stop, or a spurious wake-up, not a failure.
  if (rc < 0 && !stop_requested() && errno != EINTR) {
    throw std::runtime_error("LCM handle failed on " + url_);
  }
  if (pending_) {
    auto e = pending_;
    pending_ = nullptr;
    std::rethrow_exception(e);
  }
  return rc;
}

int LcmNode::poll() {
  int n = 0;
  while (!stop_requested() && handle_once(0) > 0) ++n;
  return n;
}

bool LcmNode::wait_until(const std::function<bool()>& done, double timeout_s) {
  const auto t0 = Clock::now();
  while (!done()) {
    if (stop_requested()) return false;
    const double left = timeout_s - seconds_since(t0);
    if (left <= 0) return false;
    handle_once(std::max(1, std::min(50, static_cast<int>(left * 1000.0) + 1)));
  }
  return true;
}

void LcmNode::report_rejected(std::ostream& os, const std::string& prog) const {
  // One write, so the lines of processes sharing a terminal do not interleave.
  std::ostringstream out;
  for (const auto& [ch, r] : drop_) {
    if (r.published == 0) continue;  // a channel another node publishes
    out << prog << ": test: dropped " << r.dropped << " of " << r.published << " messages on " << ch
        << " (SHIPSIM_TEST_DROP, every " << r.every << ")\n";
  }
  if (garbage_ > 0) {
    out << prog << ": warning: rejected " << garbage_ << " malformed messages:";
    const char* sep = " ";
    for (const auto& [ch, reasons] : rejected_) {
      std::int64_t n = 0;
      for (const auto& r : reasons) n += r.second;
      out << sep << ch << " " << n << " (";
      const char* rsep = "";
      for (const auto& [why, k] : reasons) {
        out << rsep << k << " " << why;
        rsep = ", ";
      }
      out << ")";
      sep = "; ";
    }
    out << "\n";
  }
  os << out.str() << std::flush;
}

void LcmNode::spin_for(double seconds) {
  const auto t0 = Clock::now();
  while (!stop_requested()) {
    const double left = seconds - seconds_since(t0);
    if (left <= 0) return;
    handle_once(std::max(1, std::min(50, static_cast<int>(left * 1000.0) + 1)));
  }
}

}  // namespace shipsim
