// The recording half of shipsim-record: events handed over by the receiving thread are written to
// an .lcmlog (LCM's own event-log format, lcm_eventlog_*, readable by lcm-logplayer and every LCM
// tool) by a writer thread of its own, so a slow or stalled disk never delays reception. The
// hand-over queue is unbounded: on a busy machine it grows instead of dropping (lcm-logger 1.3.1
// drops the newest message once its 31-message subscription queue is full, docs/references/lcm.md §1.5).
// No network here: the tool (record_main.cpp) feeds it from an LCM subscription.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace shipsim::logs {

class ThreadedLogWriter {
 public:
  struct Stats {
    std::uint64_t received = 0;      // events handed to push()
    std::uint64_t written = 0;       // events the event log accepted
    std::uint64_t write_errors = 0;  // events lcm_eventlog_write_event refused
    std::size_t max_backlog = 0;     // the longest the queue grew (events)
  };

  // Opens (truncates) `path`; throws std::runtime_error naming it when it cannot. The writer flushes
  // the file at least every `flush_interval_ms` while events arrive.
  ThreadedLogWriter(const std::string& path, int flush_interval_ms);
  ~ThreadedLogWriter();  // close()
  ThreadedLogWriter(const ThreadedLogWriter&) = delete;
  ThreadedLogWriter& operator=(const ThreadedLogWriter&) = delete;

  // Called by the receiving thread: copies the event and returns at once. With wake = false
  // the writer is not told (a tap queues a whole drain, then calls wake() once: the writer wakes
  // once per drain, not once per message).
  void push(const std::string& channel, const void* data, std::size_t size, std::int64_t recv_utime,
            bool wake = true);
  void wake() { wake_.notify_one(); }
  // Writes everything queued, flushes, closes the file and joins the writer. Idempotent.
  void close();
  Stats stats() const;

 private:
  struct Event {
    std::string channel;
    std::vector<std::uint8_t> data;
    std::int64_t utime = 0;
  };
  void run();

  void* log_ = nullptr;  // lcm_eventlog_t*, owned by the writer thread once started
  int flush_interval_ms_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Event> queue_;
  bool closing_ = false;
  bool closed_ = false;
  Stats stats_;
  std::thread writer_;
};

}  // namespace shipsim::logs
