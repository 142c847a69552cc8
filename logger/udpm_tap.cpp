#include "shipsim/udpm_tap.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace shipsim::logs {
namespace {

constexpr std::uint32_t kMagicShort = 0x4c433032;  // "LC02"
constexpr std::uint32_t kMagicLong = 0x4c433033;   // "LC03"
constexpr std::size_t kDatagram = 65536;
constexpr unsigned kBatch = 64;
constexpr std::uint32_t kMaxMessage = 256u << 20;  // LCM's own limit is far below

std::uint32_t be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}
std::uint16_t be16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>((p[0] << 8) | p[1]);
}

}  // namespace

bool UdpmTap::parse(const std::string& url, std::string& group, int& port, long& recv_buf) {
  // udpm://GROUP:PORT[?OPTIONS], GROUP of digits and dots; recv_buf_size=N among the options.
  // (By hand, not std::regex: GCC 12's <regex> trips -Wmaybe-uninitialized in the sanitizer build.)
  const std::string scheme = "udpm://";
  if (url.compare(0, scheme.size(), scheme) != 0) return false;
  const std::size_t colon = url.find(':', scheme.size());
  if (colon == std::string::npos || colon == scheme.size()) return false;
  group = url.substr(scheme.size(), colon - scheme.size());
  if (group.find_first_not_of("0123456789.") != std::string::npos) return false;
  const std::size_t query = url.find('?', colon + 1);
  const std::string digits = url.substr(colon + 1, query == std::string::npos ? std::string::npos
                                                                               : query - colon - 1);
  if (digits.empty() || digits.size() > 5 || digits.find_first_not_of("0123456789") != std::string::npos)
    return false;
  port = std::stoi(digits);
  if (port < 1 || port > 65535) return false;
  if (query == std::string::npos) return true;
  const std::string opts = url.substr(query + 1);
  for (std::size_t at = 0; at <= opts.size();) {
    const std::size_t amp = std::min(opts.find('&', at), opts.size());
    const std::string opt = opts.substr(at, amp - at);
    const std::string key = "recv_buf_size=";
    if (opt.compare(0, key.size(), key) == 0) {
      const std::string n = opt.substr(key.size());
      if (!n.empty() && n.size() <= 12 && n.find_first_not_of("0123456789") == std::string::npos)
        recv_buf = std::stol(n);
    }
    at = amp + 1;
  }
  return true;
}

UdpmTap::UdpmTap(const std::string& url, long recv_buf) {
  std::string group;
  int port = 0;
  if (!parse(url, group, port, recv_buf)) throw std::runtime_error(url + ": not a udpm://GROUP:PORT URL");
  auto fail = [&](const char* what) {
    const std::string e = std::strerror(errno);
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    throw std::runtime_error("cannot " + std::string(what) + " for " + url + ": " + e);
  };
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0) fail("open a UDP socket");
  const int one = 1;
  // Every process of the bus binds the same port (LCM sets SO_REUSEADDR too).
  if (::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one) != 0) fail("set SO_REUSEADDR");
  const int rcv = static_cast<int>(std::min<long>(recv_buf, 1L << 30));
  if (rcv > 0) ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &rcv, sizeof rcv);  // best effort, as LCM
  if (::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMP, &one, sizeof one) != 0) fail("set SO_TIMESTAMP");
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_ANY);
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) fail("bind the port");
  ip_mreq mreq{};
  if (::inet_pton(AF_INET, group.c_str(), &mreq.imr_multiaddr) != 1) {
    errno = EINVAL;
    fail("parse the multicast group");
  }
  mreq.imr_interface.s_addr = htonl(INADDR_ANY);
  if (::setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mreq, sizeof mreq) != 0) fail("join the group");
  bufs_.assign(kBatch, std::vector<std::uint8_t>(kDatagram));
}

UdpmTap::~UdpmTap() {
  if (fd_ >= 0) ::close(fd_);
}

void LcmDatagrams::feed(std::uint64_t sender, const std::uint8_t* p, std::size_t n, std::int64_t utime,
                   const Sink& sink) {
  if (n < 8) {
    ++foreign_;
    return;
  }
  const std::uint32_t magic = be32(p);
  if (magic == kMagicShort) {
    const auto* end = static_cast<const std::uint8_t*>(std::memchr(p + 8, 0, n - 8));
    if (!end) {
      ++foreign_;
      return;
    }
    const std::string channel(reinterpret_cast<const char*>(p + 8), static_cast<std::size_t>(end - (p + 8)));
    sink(channel, end + 1, n - static_cast<std::size_t>(end + 1 - p), utime);
    return;
  }
  if (magic != kMagicLong || n < 20) {
    ++foreign_;
    return;
  }
  const std::uint32_t seqno = be32(p + 4), size = be32(p + 8), offset = be32(p + 12);
  const int no = be16(p + 16), count = be16(p + 18);
  const std::uint8_t* body = p + 20;
  std::size_t len = n - 20;
  Partial& f = partial_[sender];
  if (no == 0) {
    // A new message from this sender replaces an unfinished one (LCM does the same).
    const auto* end = static_cast<const std::uint8_t*>(std::memchr(body, 0, len));
    if (!end || size > kMaxMessage || count < 1) {
      ++foreign_;
      partial_.erase(sender);
      return;
    }
    f = Partial{};
    f.seqno = seqno;
    f.channel.assign(reinterpret_cast<const char*>(body), static_cast<std::size_t>(end - body));
    f.data.assign(size, 0);
    f.fragments = count;
    len -= static_cast<std::size_t>(end + 1 - body);
    body = end + 1;
  } else if (f.fragments == 0 || f.seqno != seqno || count != f.fragments) {
    partial_.erase(sender);  // a fragment of a message whose start was not seen
    ++foreign_;
    return;
  }
  if (static_cast<std::uint64_t>(offset) + len > f.data.size()) {
    partial_.erase(sender);
    ++foreign_;
    return;
  }
  if (len > 0) std::memcpy(f.data.data() + offset, body, len);  // (never with an empty message's null)
  if (++f.received == f.fragments) {
    sink(f.channel, f.data.data(), f.data.size(), utime);
    partial_.erase(sender);
  }
}

bool UdpmTap::wait_readable(int timeout_ms) const {
  pollfd p{fd_, POLLIN, 0};
  for (;;) {
    const int r = ::poll(&p, 1, timeout_ms);
    if (r >= 0) return r > 0;
    if (errno != EINTR) return false;  // (a signal during the closing drain: look again)
  }
}

int UdpmTap::drain(const Sink& sink) {
  int total = 0;
  mmsghdr msgs[kBatch];
  iovec iov[kBatch];
  sockaddr_in from[kBatch];
  alignas(cmsghdr) char control[kBatch][CMSG_SPACE(sizeof(timeval))];
  while (true) {
    for (unsigned i = 0; i < kBatch; ++i) {
      iov[i] = {bufs_[i].data(), bufs_[i].size()};
      msgs[i] = {};
      msgs[i].msg_hdr.msg_iov = &iov[i];
      msgs[i].msg_hdr.msg_iovlen = 1;
      msgs[i].msg_hdr.msg_name = &from[i];
      msgs[i].msg_hdr.msg_namelen = sizeof from[i];
      msgs[i].msg_hdr.msg_control = control[i];
      msgs[i].msg_hdr.msg_controllen = sizeof control[i];
    }
    const int got = ::recvmmsg(fd_, msgs, kBatch, MSG_DONTWAIT, nullptr);
    if (got <= 0) {
      if (got < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
        throw std::runtime_error(std::string("receive failed: ") + std::strerror(errno));
      }
      return total;
    }
    for (int i = 0; i < got; ++i) {
      std::int64_t utime = 0;
      for (cmsghdr* c = CMSG_FIRSTHDR(&msgs[i].msg_hdr); c; c = CMSG_NXTHDR(&msgs[i].msg_hdr, c)) {
        if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMP) {
          timeval tv;
          std::memcpy(&tv, CMSG_DATA(c), sizeof tv);
          utime = std::int64_t{tv.tv_sec} * 1000000 + tv.tv_usec;
        }
      }
      if (utime == 0) {
        timeval tv;
        ::gettimeofday(&tv, nullptr);
        utime = std::int64_t{tv.tv_sec} * 1000000 + tv.tv_usec;
      }
      const std::uint64_t sender =
          (std::uint64_t{ntohl(from[i].sin_addr.s_addr)} << 16) | ntohs(from[i].sin_port);
      datagrams_.feed(sender, bufs_[static_cast<std::size_t>(i)].data(), msgs[i].msg_len, utime, sink);
    }
    total += got;
  }
}

}  // namespace shipsim::logs
