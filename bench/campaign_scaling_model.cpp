// The campaign scaling estimate of docs/results/campaign_scaling.md: a discrete-event model of
// shipsim-campaign's dynamic scheduling (one master that records every row and hands out work, N
// worker ranks) driven by measured inputs: per-case times (drawn with replacement from a file of
// measured case times), the master's cost per request and per recorded row, and the round trip a
// worker waits. Prints a Markdown table of cases per hour, efficiency and master utilisation
// against N for dispatch of single cases and of guided chunks (at most 16, shrinking to 1 at the end).
//   shipsim-campaign-model TIMES_FILE S_REQUEST S_ROW LATENCY CASES [SCALE]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <queue>
#include <random>
#include <vector>

namespace {

struct Result {
  double cases_per_hour = 0, efficiency = 0, master_busy = 0;
};

// One campaign of `m` cases on `n` workers with chunks of `chunk` cases.
Result simulate(const std::vector<double>& times, int n, long m, int chunk, double s_req,
                double s_row, double latency) {
  std::mt19937_64 rng(1);
  std::uniform_int_distribution<std::size_t> pick(0, times.size() - 1);
  // Each worker's next request: (arrival time at the master, rows it carries).
  using Req = std::pair<double, int>;
  std::priority_queue<Req, std::vector<Req>, std::greater<Req>> q;
  for (int i = 0; i < n; ++i) q.push({latency / 2, 0});
  long handed = 0;
  double master_free = 0, master_busy = 0, end = 0, work = 0;
  while (!q.empty()) {
    const auto [t, rows] = q.top();
    q.pop();
    const double start = std::max(t, master_free);
    // Single cases: one row written per request. Chunks: the chunk's rows go out in one write,
    // so the master pays the row cost once per request either way.
    const double service = s_req + (rows > 0 ? s_row : 0.0);
    master_free = start + service;
    master_busy += service;
    end = std::max(end, master_free);
    if (handed >= m) continue;  // told to stop
    // Guided chunks: at most `chunk`, and no more than the remaining cases over 2N, so the last
    // chunks are single cases and the ranks finish together.
    const long c = std::max<long>(1, std::min<long>({static_cast<long>(chunk), m - handed, (m - handed) / (2L * n)}));
    handed += c;
    double compute = 0;
    for (long k = 0; k < c; ++k) compute += times[pick(rng)];
    work += compute;
    q.push({master_free + latency + compute, static_cast<int>(c)});
  }
  Result r;
  r.cases_per_hour = 3600.0 * static_cast<double>(m) / end;
  r.efficiency = work / (n * end);
  r.master_busy = master_busy / end;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr, "usage: %s TIMES_FILE S_REQUEST S_ROW LATENCY CASES [SCALE]\n", argv[0]);
    return 2;
  }
  std::vector<double> times;
  std::ifstream f(argv[1]);
  const double scale = argc > 6 ? std::atof(argv[6]) : 1.0;
  for (double v; f >> v;) times.push_back(v * scale);
  if (times.empty()) {
    std::fprintf(stderr, "%s: no case times in %s\n", argv[0], argv[1]);
    return 2;
  }
  const double s_req = std::atof(argv[2]), s_row = std::atof(argv[3]), latency = std::atof(argv[4]);
  const long m = std::atol(argv[5]);
  double mean = 0;
  for (double v : times) mean += v;
  mean /= static_cast<double>(times.size());
  std::printf("mean case time %.4g s (%zu measured cases x %.3g); master %.3g s per request + %.3g s "
              "per row; worker round trip %.3g s; %ld cases per campaign. Single-case dispatch "
              "saturates the master near N = mean / (request + row) = %.0f ranks.\n\n",
              mean, times.size(), scale, s_req, s_row, latency, m, mean / (s_req + s_row));
  std::printf("| ranks | cases/h, 1 case per request | efficiency | master busy | cases/h, guided chunks <= 16 | "
              "efficiency | master busy |\n|---|---|---|---|---|---|---|\n");
  for (int n : {1, 2, 8, 32, 128, 256, 512, 1000}) {
    const Result a = simulate(times, n, m, 1, s_req, s_row, latency);
    const Result b = simulate(times, n, m, 16, s_req, s_row, latency);
    std::printf("| %d | %.3g | %.1f %% | %.1f %% | %.3g | %.1f %% | %.1f %% |\n", n, a.cases_per_hour,
                100 * a.efficiency, 100 * a.master_busy, b.cases_per_hour, 100 * b.efficiency,
                100 * b.master_busy);
  }
  return 0;
}
