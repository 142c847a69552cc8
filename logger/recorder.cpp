#include "shipsim/recorder.hpp"

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include <pthread.h>
#include <sched.h>

#include <lcm/eventlog.h>

namespace shipsim::logs {

namespace {
lcm_eventlog_t* as_log(void* p) { return static_cast<lcm_eventlog_t*>(p); }
}  // namespace

ThreadedLogWriter::ThreadedLogWriter(const std::string& path, int flush_interval_ms)
    : flush_interval_ms_(flush_interval_ms) {
  log_ = lcm_eventlog_create(path.c_str(), "w");
  if (log_ == nullptr) throw std::runtime_error(path + ": cannot create the log file");
  writer_ = std::thread([this] { run(); });
}

ThreadedLogWriter::~ThreadedLogWriter() { close(); }

void ThreadedLogWriter::push(const std::string& channel, const void* data, std::size_t size,
                             std::int64_t recv_utime, bool wake) {
  Event e;
  e.channel = channel;
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  e.data.assign(bytes, bytes + size);
  e.utime = recv_utime;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(e));
    ++stats_.received;
    if (queue_.size() > stats_.max_backlog) stats_.max_backlog = queue_.size();
  }
  if (wake) wake_.notify_one();
}

void ThreadedLogWriter::run() {
  // The receiving thread may run at a real-time priority (the launcher starts the recorder under
  // chrt); the writer has no deadline, so it competes with the simulation's processes as an
  // ordinary thread.
  sched_param normal{};
  normal.sched_priority = 0;
  pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal);

  lcm_eventlog_t* log = as_log(log_);
  std::int64_t eventnum = 0;
  auto last_flush = std::chrono::steady_clock::now();
  std::deque<Event> batch;
  for (;;) {
    bool finishing = false;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_for(lock, std::chrono::milliseconds(flush_interval_ms_),
                     [this] { return closing_ || !queue_.empty(); });
      batch.swap(queue_);  // take everything at once: the receiving thread never waits for a write
      finishing = closing_ && batch.empty();
    }
    std::uint64_t written = 0;
    std::uint64_t errors = 0;
    for (Event& e : batch) {
      lcm_eventlog_event_t le{};
      le.eventnum = eventnum++;
      le.timestamp = e.utime;
      le.channellen = static_cast<int32_t>(e.channel.size());
      le.datalen = static_cast<int32_t>(e.data.size());
      le.channel = e.channel.data();
      le.data = e.data.data();
      if (lcm_eventlog_write_event(log, &le) == 0) {
        ++written;
      } else {
        ++errors;
      }
    }
    batch.clear();
    const auto now = std::chrono::steady_clock::now();
    if (finishing || now - last_flush >= std::chrono::milliseconds(flush_interval_ms_)) {
      std::fflush(log->f);
      last_flush = now;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stats_.written += written;
      stats_.write_errors += errors;
    }
    if (finishing) break;
  }
  lcm_eventlog_destroy(log);
}

void ThreadedLogWriter::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    closed_ = true;
    closing_ = true;
  }
  wake_.notify_one();
  if (writer_.joinable()) writer_.join();
  log_ = nullptr;
}

ThreadedLogWriter::Stats ThreadedLogWriter::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

}  // namespace shipsim::logs
