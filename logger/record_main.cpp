// shipsim-record: records every message on an LCM URL into an .lcmlog without losing any on a busy
// machine. lcm-logger 1.3.1 subscribes with a 31-message queue that drops the newest message when
// full and writes on its receiving thread, so a few milliseconds of disk stall lose messages
// (docs/references/lcm.md §1.5; issue 14 measured 49 lost over 15 loaded runs). Here the subscription queue
// is unbounded (capacity 0, lcm.h), the socket buffer is as large as the kernel allows
// (recv_buf_size), and writing happens on a thread of its own (recorder.hpp).
#include <algorithm>
#include <chrono>
#include <memory>
#include <thread>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include <boost/program_options.hpp>
#include <lcm/lcm-cpp.hpp>

#include "lcm_node.hpp"
#include "shipsim/recorder.hpp"
#include "shipsim/udpm_tap.hpp"

namespace po = boost::program_options;

namespace {

const char* kProgram = "shipsim-record";

[[noreturn]] void usage_error(const std::string& msg) {
  std::cerr << kProgram << ": " << msg << " (see --help)\n";
  std::exit(2);
}

// The kernel grants SO_RCVBUF up to net.core.rmem_max; LCM warns when it gets less than asked.
long kernel_rmem_max() {
  std::ifstream f("/proc/sys/net/core/rmem_max");
  long v = 0;
  if (f >> v && v > 0) return v;
  return 212992;
}

// A udpm URL with recv_buf_size=bytes added unless it names one already.
std::string with_receive_buffer(std::string url, long bytes) {
  if (url.rfind("udpm://", 0) != 0 || url.find("recv_buf_size=") != std::string::npos) return url;
  url += (url.find('?') == std::string::npos) ? "?" : "&";
  return url + "recv_buf_size=" + std::to_string(bytes);
}

struct Recorder {
  shipsim::logs::ThreadedLogWriter* writer = nullptr;
};

// A plain function with the recorder as its context, as the nodes subscribe (LcmNode): LCM 1.3.1's
// method-handler template on a class in this file gave the callback a wrong user pointer under
// UBSan ("member access within misaligned address 0x1" in lcm-cpp-impl.hpp's cb_func).
void on_message(const lcm::ReceiveBuffer* rb, const std::string& channel, Recorder* rec) {
  rec->writer->push(channel, rb->data, rb->data_size, rb->recv_utime);
}

int finish(shipsim::logs::ThreadedLogWriter& writer, const std::string& out, bool json);
int record_udpm(const std::string& url, long recv_buf, const std::string& out, int flush_ms, bool json);

}  // namespace

int main(int argc, char** argv) {
  std::string url, out;
  long recv_buf = 0;
  int flush_ms = 100;
  po::options_description opts("Options");
  opts.add_options()
      ("help,h", "this help")
      ("lcm-url", po::value<std::string>(&url),
       "LCM URL to record (default: $SHIPSIM_LCM_URL, else $LCM_DEFAULT_URL, else LCM's default)")
      ("out", po::value<std::string>(&out), "the .lcmlog to write (truncated); also the first positional argument")
      ("recv-buf-size", po::value<long>(&recv_buf),
       "socket receive buffer in bytes for a udpm URL without recv_buf_size (default: net.core.rmem_max)")
      ("flush-interval-ms", po::value<int>(&flush_ms), "flush the log at least this often (default 100)")
      ("json", "at exit, print what was recorded as one JSON line on stdout");
  po::positional_options_description pos;
  pos.add("out", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(opts).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    usage_error(e.what());
  }
  if (vm.count("help")) {
    std::cout << "Usage: " << kProgram << " [options] LOG\n"
              << "Records every message on an LCM URL into LOG (LCM's event-log format, as lcm-logger\n"
              << "writes it) and loses none: unbounded queue, large socket buffer, writes off the\n"
              << "receiving thread. Stops on SIGINT or SIGTERM after writing everything received.\n"
              << "Example: " << kProgram << " --lcm-url 'udpm://239.255.76.67:7667?ttl=0' out/run.lcmlog\n\n"
              << opts << "\n";
    return 0;
  }
  if (out.empty()) usage_error("expected the log file to write");
  if (flush_ms < 1 || flush_ms > 60000) usage_error("--flush-interval-ms: allowed 1 to 60000");
  if (vm.count("recv-buf-size") && recv_buf < 4096) usage_error("--recv-buf-size: allowed >= 4096 bytes");
  if (url.empty()) {
    if (const char* u = std::getenv("SHIPSIM_LCM_URL")) url = u;
    else if (const char* d = std::getenv("LCM_DEFAULT_URL")) url = d;
    else url = "udpm://239.255.76.67:7667?ttl=0";
  }
  if (recv_buf == 0) recv_buf = std::min(kernel_rmem_max(), 64L << 20);
  url = with_receive_buffer(url, recv_buf);

  shipsim::install_stop_handlers();
  {
    std::string group;
    int port = 0;
    long rb = recv_buf;
    if (shipsim::logs::UdpmTap::parse(url, group, port, rb)) return record_udpm(url, rb, out, flush_ms, vm.count("json") > 0);
  }
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::cerr << kProgram << ": cannot start LCM on " << url << "\n";
    return 1;
  }
  Recorder rec;
  lcm::Subscription* sub = lcm.subscribeFunction(".*", &on_message, &rec);
  sub->setQueueCapacity(0);  // 0 = no limit (lcm.h, lcm_subscription_set_queue_capacity)

  // The file appears only once the subscription exists: the launcher waits for it.
  shipsim::logs::ThreadedLogWriter writer(out, flush_ms);
  rec.writer = &writer;
  while (!shipsim::stop_requested()) lcm.handleTimeout(100);
  // Everything the kernel or LCM already holds is still written: drain until 50 ms of silence.
  while (lcm.handleTimeout(50) > 0) {
  }
  lcm.unsubscribe(sub);
  return finish(writer, out, vm.count("json") > 0);
}

namespace {

int finish(shipsim::logs::ThreadedLogWriter& writer, const std::string& out, bool json) {
  writer.close();
  const auto s = writer.stats();
  if (json) {
    std::cout << "{\"received\":" << s.received << ",\"written\":" << s.written
              << ",\"write_errors\":" << s.write_errors << ",\"max_backlog\":" << s.max_backlog << "}\n";
  }
  if (s.write_errors > 0) {
    std::cerr << kProgram << ": " << s.write_errors << " events could not be written to " << out << "\n";
    return 1;
  }
  return 0;
}

// A udpm bus through a tap (udpm_tap.hpp): drained every kDrainMs, never woken per message.
int record_udpm(const std::string& url, long recv_buf, const std::string& out, int flush_ms, bool json) {
  constexpr auto kDrain = std::chrono::milliseconds(5);
  std::unique_ptr<shipsim::logs::UdpmTap> tap;
  try {
    tap = std::make_unique<shipsim::logs::UdpmTap>(url, recv_buf);
  } catch (const std::exception& e) {
    std::cerr << kProgram << ": " << e.what() << "\n";
    return 1;
  }
  // The file appears only once the socket has joined the group: the launcher waits for it.
  shipsim::logs::ThreadedLogWriter writer(out, flush_ms);
  const shipsim::logs::UdpmTap::Sink sink = [&](const std::string& ch, const std::uint8_t* d,
                                                std::size_t n, std::int64_t utime) {
    writer.push(ch, d, n, utime, false);
  };
  // One wake-up of the writer per drain that found anything (tests/integration/record_tap.sh).
  const auto drain = [&] {
    const int n = tap->drain(sink);
    if (n > 0) writer.wake();
    return n;
  };
  try {
    while (!shipsim::stop_requested()) {
      drain();
      std::this_thread::sleep_for(kDrain);
    }
    // Everything the kernel already holds is still written: drain until 50 ms of silence,
    // waiting on the socket (one wake-up when the bus is quiet, as at the end of a run; the
    // launcher's teardown bound in tests/integration/lib.sh counts it so).
    do {
      drain();
    } while (tap->wait_readable(50));
  } catch (const std::exception& e) {
    std::cerr << kProgram << ": " << url << ": " << e.what() << "\n";
    finish(writer, out, json);
    return 1;
  }
  if (tap->foreign() > 0) {
    std::cerr << kProgram << ": warning: " << tap->foreign() << " datagrams on " << url
              << " were not LCM messages (dropped)\n";
  }
  return finish(writer, out, json);
}

}  // namespace
