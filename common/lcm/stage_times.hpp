// Per-stage timing of the force round trip (issue 14's profile), off unless the environment names
// a directory: SHIPSIM_STAGE_TIMES=DIR makes every node that records stages write
// DIR/stages_<node>.json at exit, {"stage": {"count": N, "median_us": M, "mean_us": A}, ...}, so the
// transport bench can say where a round trip's time goes. Off, a stage costs one branch; on, one
// steady_clock read per boundary and a float appended to a reserved vector (no allocation per sample
// until 2^20 samples, then amortised).
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace shipsim {

class StageTimes {
 public:
  using Clock = std::chrono::steady_clock;
  explicit StageTimes(std::string node) : node_(std::move(node)) {
    if (const char* d = std::getenv("SHIPSIM_STAGE_TIMES"); d && *d) dir_ = d;
  }
  ~StageTimes() { write(); }
  StageTimes(const StageTimes&) = delete;
  StageTimes& operator=(const StageTimes&) = delete;

  bool on() const { return !dir_.empty(); }
  // A stage's samples, by name (look it up once, outside the hot path).
  std::vector<float>* stage(const std::string& name) {
    if (!on()) return nullptr;
    auto& v = stages_[name];
    if (v.capacity() == 0) v.reserve(1u << 20);
    return &v;
  }
  static void add(std::vector<float>* s, Clock::time_point a, Clock::time_point b) {
    if (s) s->push_back(std::chrono::duration<float, std::micro>(b - a).count());
  }

 private:
  void write() {
    if (!on()) return;
    std::ofstream out(dir_ + "/stages_" + node_ + ".json");
    out << "{";
    const char* sep = "";
    for (auto& [name, v] : stages_) {
      if (v.empty()) continue;
      double sum = 0;
      for (float x : v) sum += x;
      std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
      out << sep << "\"" << name << "\":{\"count\":" << v.size()
          << ",\"median_us\":" << v[v.size() / 2] << ",\"mean_us\":" << sum / static_cast<double>(v.size())
          << "}";
      sep = ",";
    }
    out << "}\n";
  }
  std::string node_, dir_;
  std::map<std::string, std::vector<float>> stages_;
};

}  // namespace shipsim
