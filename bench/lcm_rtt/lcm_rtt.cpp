// shipsim-lcm-rtt: the bare LCM round trip between two processes. Forks a pong process that echoes
// every message on a private URL (a free port, ttl=0, unless --lcm-url is given), then times
// publish -> matching echo for --count messages of --size bytes after --warmup ones.
#include <sys/socket.h>
#include <sys/wait.h>
#include <netinet/in.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <iostream>
#include <numeric>
#include <vector>

#include "lcm_node.hpp"
#include "shipsim/cli.hpp"
#include "shipsim/json_writer.hpp"

namespace {

using namespace shipsim;

int free_udp_port() {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_ANY);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  if (fd < 0 || bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    throw std::runtime_error("cannot find a free UDP port");
  }
  close(fd);
  return ntohs(a.sin_port);
}

std::int64_t seq_of(const std::uint8_t* d, std::size_t n) {
  std::int64_t s = -2;
  if (n >= sizeof s) std::memcpy(&s, d, sizeof s);
  return s;
}

int pong(const std::string& url) {
  LcmNode node(url, "pong");
  bool stop = false;
  node.subscribe_raw("SHIPSIM_RTT_PING", [&](const std::uint8_t* d, std::size_t n) {
    if (seq_of(d, n) == -1) stop = true;
    node.publish_raw("SHIPSIM_RTT_PONG", std::vector<std::uint8_t>(d, d + n));
  });
  node.wait_until([&] { return stop; }, 600.0);
  return 0;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double pos = p * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<size_t>(pos);
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  const std::string prog = "shipsim-lcm-rtt";
  int size = 200, count = 2000, warmup = 100;
  po::options_description own("Round-trip options");
  own.add_options()
      ("size", po::value<int>(&size), "message size [bytes] (>= 8)")
      ("count", po::value<int>(&count), "timed round trips")
      ("warmup", po::value<int>(&warmup), "untimed round trips first")
      ("json", "print JSON");
  auto cl = parse_command_line(argc, argv, prog, "Times the LCM round trip ping -> pong -> ping.",
                               own, false);
  return guarded_main(prog, [&]() -> int {
    if (size < 8 || size > 1 << 20) throw ConfigError("--size must be 8..1048576 bytes");
    if (count < 1 || warmup < 0) throw ConfigError("--count must be >= 1 and --warmup >= 0");
    std::string url = cl.lcm_url;
    if (url.empty()) url = "udpm://239.255.76.67:" + std::to_string(free_udp_port()) + "?ttl=0";
    const pid_t child = fork();
    if (child == 0) _exit(pong(url));
    LcmNode node(url, "ping");
    std::int64_t got = -3;
    node.subscribe_raw("SHIPSIM_RTT_PONG",
                       [&](const std::uint8_t* d, std::size_t n) { got = seq_of(d, n); });
    std::vector<std::uint8_t> msg(static_cast<size_t>(size), 0x5a);
    std::vector<double> rtt;
    int lost = 0;
    // Wait until the pong answers at all (its LCM self-test and subscription take a moment).
    for (int i = 0; i < 100 && got != 0; ++i) {
      std::int64_t s = 0;
      std::memcpy(msg.data(), &s, sizeof s);
      node.publish_raw("SHIPSIM_RTT_PING", msg);
      node.wait_until([&] { return got == 0; }, 0.1);
    }
    if (got != 0) throw std::runtime_error("the pong process did not answer on " + url);
    for (std::int64_t s = 1; s <= warmup + count; ++s) {
      std::memcpy(msg.data(), &s, sizeof s);
      const auto t0 = Clock::now();
      node.publish_raw("SHIPSIM_RTT_PING", msg);
      if (!node.wait_until([&] { return got == s; }, 1.0)) {
        ++lost;
        continue;
      }
      if (s > warmup) rtt.push_back(seconds_since(t0) * 1e6);
    }
    std::int64_t stop = -1;
    std::memcpy(msg.data(), &stop, sizeof stop);
    node.publish_raw("SHIPSIM_RTT_PING", msg);
    int status = 0;
    waitpid(child, &status, 0);
    if (rtt.empty()) throw std::runtime_error("every round trip was lost");
    const double mean = std::accumulate(rtt.begin(), rtt.end(), 0.0) / static_cast<double>(rtt.size());
    if (cl.vm.count("json")) {
      JsonWriter j(std::cout);
      j.begin_object();
      j.key("url").value(url);
      j.key("size_bytes").value(size);
      j.key("count").value(count);
      j.key("lost").value(lost);
      j.key("median_us").value(percentile(rtt, 0.5));
      j.key("p99_us").value(percentile(rtt, 0.99));
      j.key("min_us").value(*std::min_element(rtt.begin(), rtt.end()));
      j.key("max_us").value(*std::max_element(rtt.begin(), rtt.end()));
      j.key("mean_us").value(mean);
      j.end_object();
      std::cout << "\n";
    } else {
      std::printf("%d B: median %.1f us, p99 %.1f us, lost %d of %d (%s)\n", size,
                  percentile(rtt, 0.5), percentile(rtt, 0.99), lost, count, url.c_str());
    }
    return 0;
  });
}
