// Reading an LCM udpm bus without being woken for every datagram (issue 14). LCM 1.3.1's udpm
// provider blocks a receive thread on the socket, so every message of the bus wakes the recorder
// twice (that thread, then the handling thread through its notify pipe); at real-time priority
// those wake-ups preempt the integrator or the hull inside the force round trip. A tap joins the
// group with a socket of its own that nobody sleeps on: the kernel queues datagrams in its (large)
// buffer without waking anyone, and the recorder drains it every few milliseconds. It reassembles
// LCM's wire format (LCM 1.3.1 lcm_udpm.c: "LC02" short messages, "LC03" fragments of longer ones)
// and takes each datagram's kernel receive time (SO_TIMESTAMP, as LCM's own recv_utime).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace shipsim::logs {

// LCM's udpm datagrams made whole again: "LC02" carries a message, "LC03" a fragment of one,
// the first fragment carrying the channel; fragments are collected per sender, a new first fragment
// replacing an unfinished message, as LCM 1.3.1 does.
class LcmDatagrams {
 public:
  // A whole message: channel, payload, receive time [µs since the epoch].
  using Sink = std::function<void(const std::string&, const std::uint8_t*, std::size_t, std::int64_t)>;
  // One datagram from `sender` (address and port) received at `utime`.
  void feed(std::uint64_t sender, const std::uint8_t* p, std::size_t n, std::int64_t utime,
            const Sink& sink);
  // Datagrams that were not LCM's (wrong magic, malformed or orphaned fragment): dropped, counted.
  std::int64_t foreign() const { return foreign_; }

 private:
  struct Partial {
    std::uint32_t seqno = 0;
    std::string channel;
    std::vector<std::uint8_t> data;
    int fragments = 0, received = 0;
  };
  std::map<std::uint64_t, Partial> partial_;
  std::int64_t foreign_ = 0;
};

class UdpmTap {
 public:
  using Sink = LcmDatagrams::Sink;
  // Parses "udpm://GROUP:PORT[?opts]" (recv_buf_size= is honoured); false if `url` is not one.
  static bool parse(const std::string& url, std::string& group, int& port, long& recv_buf);
  // Throws std::runtime_error naming the URL when the socket cannot be set up.
  UdpmTap(const std::string& url, long recv_buf);
  ~UdpmTap();
  UdpmTap(const UdpmTap&) = delete;
  UdpmTap& operator=(const UdpmTap&) = delete;

  // Hands every whole message queued so far to `sink`; returns the datagrams read.
  int drain(const Sink& sink);
  // Blocks until a datagram is queued or `timeout_ms` pass; true if one is queued.
  bool wait_readable(int timeout_ms) const;
  std::int64_t foreign() const { return datagrams_.foreign(); }

 private:
  int fd_ = -1;
  std::vector<std::vector<std::uint8_t>> bufs_;
  LcmDatagrams datagrams_;
};

}  // namespace shipsim::logs
