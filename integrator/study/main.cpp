// shipsim-study: runs one scenario with every method (the paper's section 6), in-process through
// shipsim-run and/or over the LCM network through shipsim-launch, then writes Tables 1 and 2, the
// time table, the figures and study.json from the runs' logs.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "shipsim/cli.hpp"
#include "shipsim/integrator.hpp"
#include "shipsim/simulation.hpp"
#include "shipsim/study.hpp"

using namespace shipsim;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, sep);)
    if (!item.empty()) out.push_back(item);
  return out;
}

fs::path own_directory() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

// Runs argv with stdout and stderr into `output`; returns the exit status (128 + signal if killed).
int run_child(const std::vector<std::string>& argv, const fs::path& output,
              const std::vector<std::pair<std::string, std::string>>& env) {
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    FILE* f = std::freopen(output.c_str(), "w", stdout);
    if (!f || dup2(fileno(stdout), STDERR_FILENO) < 0) _exit(127);
    for (const auto& [k, v] : env) setenv(k.c_str(), v.c_str(), 1);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    std::fprintf(stderr, "exec %s: %s\n", args[0], std::strerror(errno));
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string last_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

struct Runner {
  fs::path bin_dir, launcher, out_dir, scenario;
  std::vector<std::string> sets;
  mutable int runs = 0;  // every run made: references, repeats, refinements

  // One run; returns its log path, or throws with the run's last output line.
  std::string run(const std::string& label, const std::string& transport,
                  const std::vector<std::string>& extra_sets) const {
    const fs::path dir = out_dir / "runs" / (label + "." + transport);
    fs::create_directories(dir);
    std::vector<std::string> argv;
    std::vector<std::pair<std::string, std::string>> env;
    if (transport == "lcm") {
      argv = {"/bin/bash", launcher.string(), "--scenario", scenario.string(), "--out", dir.string()};
      env.emplace_back("SHIPSIM_BIN_DIR", bin_dir.string());
    } else {
      argv = {(bin_dir / "shipsim-run").string(), "--config", scenario.string(), "--out",
              dir.string()};
    }
    for (const auto& s : sets) argv.insert(argv.end(), {"--set", s});
    for (const auto& s : extra_sets) argv.insert(argv.end(), {"--set", s});
    const fs::path output = dir / "output.txt";
    ++runs;
    const int rc = run_child(argv, output, env);
    const fs::path log = dir / "run.lcmlog";
    if (rc != 0 || !fs::exists(log))
      throw std::runtime_error(label + " (" + transport + "): exit " + std::to_string(rc) + ": " +
                               last_line(output));
    return log.string();
  }
};

std::string fmt_h(double h, int precision = 17) {
  std::ostringstream o;
  o.precision(precision);
  o << h;
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  const std::string prog = "shipsim-study";
  std::string scenario, methods_arg = "all", transport_arg = "inproc", out_dir;
  double h = 0;
  int repeats = 3, ref_divisor = 8;
  bool adaptive = false, json = false, refine = false;
  po::options_description own("shipsim-study options");
  own.add_options()
      ("methods", po::value<std::string>(&methods_arg),
       "all, or a comma-separated list of integration methods (default all)")
      ("h", po::value<double>(&h), "fixed step [s] (default: the scenario's integrator.h)")
      ("adaptive", po::bool_switch(&adaptive), "adaptive mode at the scenario's rtol/atol")
      ("transport", po::value<std::string>(&transport_arg),
       "inproc, lcm, or inproc,lcm (accuracy from the first, time from each; default inproc)")
      ("repeats", po::value<int>(&repeats), "timed repeats per method, median reported (default 3)")
      ("refine", po::bool_switch(&refine), "also run every method at h/2 (capsize-time refinement)")
      ("reference-divisor", po::value<int>(&ref_divisor),
       "the radau-iia-3 reference runs at h / this (default 8)")
      ("out", po::value<std::string>(&out_dir), "output directory (required)")
      ("json", po::bool_switch(&json), "print study.json on stdout");
  auto cl = parse_command_line(argc, argv, prog,
                               "Runs a scenario with every integration method and compares them "
                               "(the paper's Tables 1 and 2, time consumption, figures).\n"
                               "Example: shipsim-study scenarios/capsize.ini --methods rk4,radau-iia-3 "
                               "--out out/study",
                               own, false);
  scenario = cl.config_file;  // --scenario, --config or the positional scenario
  return guarded_main(prog, [&]() -> int {
    // Everything is validated before anything runs or is written.
    if (scenario.empty()) throw ConfigError("--scenario FILE is required");
    if (out_dir.empty()) throw ConfigError("--out DIR is required");
    if (!fs::exists(scenario)) throw ConfigError(scenario + ": no such scenario file");
    if (repeats < 1 || repeats > 100) throw ConfigError("--repeats: allowed 1 to 100");
    if (ref_divisor < 1 || ref_divisor > 1024)
      throw ConfigError("--reference-divisor: allowed 1 to 1024");
    const Config config = Config::load(scenario, cl.overrides);
    const RunSettings settings = RunSettings::from_config(config);
    if (!cl.vm.count("h")) {
      h = settings.h;
    } else if (!(h > 0) || !std::isfinite(h)) {
      throw ConfigError("--h: allowed a number > 0");
    } else {
      // The step must suit the scenario's output grid (checked as each run would check it).
      auto sets = cl.overrides;
      sets.push_back("integrator.h=" + fmt_h(h));
      RunSettings::from_config(Config::load(scenario, sets));
    }
    std::vector<std::string> methods;
    if (methods_arg == "all") {
      methods = ode::method_names();
    } else {
      methods = split(methods_arg, ',');
    }
    for (const auto& m : methods)
      if (!ode::make_integrator(m))
        throw ConfigError("--methods: unknown method '" + m + "' (see shipsim-run --help for the list)");
    if (methods.empty()) throw ConfigError("--methods: no method given");
    const auto transports = split(transport_arg, ',');
    if (transports.empty()) throw ConfigError("--transport: allowed inproc, lcm or inproc,lcm");
    for (const auto& t : transports)
      if (t != "inproc" && t != "lcm")
        throw ConfigError("--transport: '" + t + "' is not allowed; allowed inproc, lcm or inproc,lcm");
    if (cl.check_only) return 0;

    Runner runner;
    runner.bin_dir = own_directory();
    const char* root = std::getenv("SHIPSIM_ROOT");
    runner.launcher = fs::path(root ? root : SHIPSIM_SOURCE_DIR) / "scripts" / "shipsim-launch";
    runner.out_dir = fs::absolute(out_dir);
    runner.scenario = fs::absolute(scenario);
    runner.sets = cl.overrides;
    fs::create_directories(runner.out_dir);

    study::Study st;
    st.scenario = config.str("scenario.name");
    // Paths in study.json are relative (to the working directory for the scenario, to DIR for the
    // logs), so the file says nothing about the machine it was made on.
    st.scenario_file = fs::path(scenario).is_absolute()
                           ? fs::relative(runner.scenario, fs::current_path()).string()
                           : fs::path(scenario).lexically_normal().string();
    st.h = h;
    st.adaptive = adaptive;
    st.rtol = settings.rtol;
    st.atol = settings.atol;
    const std::string mode = adaptive ? "integrator.mode=adaptive" : "integrator.mode=fixed";

    // The references: L-stable RadauIIA at a small fixed step (the paper's), and CVODE BDF tight.
    const double h_ref = h / ref_divisor;
    std::cerr << prog << ": reference radau-iia-3 at h = " << h_ref << " s\n";
    {
      const std::string log = runner.run("reference-radau-iia-3", "inproc",
                                         {"integrator.method=radau-iia-3", "integrator.mode=fixed",
                                          "integrator.h=" + fmt_h(h_ref)});
      st.reference = study::Reference{"radau-iia-3 h=" + fmt_h(h_ref, 6), log, study::read_trajectory(log)};
    }
    std::cerr << prog << ": reference cvode-bdf at rtol 1e-10\n";
    {
      const std::string log = runner.run("reference-cvode-bdf", "inproc",
                                         {"integrator.method=cvode-bdf", "integrator.mode=adaptive",
                                          "integrator.rtol=1e-10", "integrator.atol=1e-12"});
      st.cvode = study::Reference{"cvode-bdf rtol=1e-10 atol=1e-12", log, study::read_trajectory(log)};
    }

    for (const auto& transport : transports) {
      for (const auto& m : methods) {
        std::cerr << prog << ": " << m << " (" << transport << ")\n";
        // Methods that choose their own steps (CVODE) run adaptive at the scenario's tolerances.
        const bool own_steps = !ode::make_integrator(m)->supports_fixed_step();
        const std::vector<std::string> sets{"integrator.method=" + m,
                                            own_steps ? "integrator.mode=adaptive" : mode,
                                            "integrator.h=" + fmt_h(h)};
        study::MethodResult r;
        try {
          std::vector<double> walls;
          std::string log;
          for (int k = 0; k < repeats; ++k) {
            log = runner.run(m, transport, sets);
            const auto tr = study::read_trajectory(log);
            if (k == 0) {
              r = study::result_from(tr, m, transport, h, adaptive || own_steps);
              r.log_path = log;
              r.log_in_dir = fs::relative(log, runner.out_dir).string();
              if (transport == transports.front()) {
                for (int i = 0; i < study::kNumSignals; ++i) {
                  r.diff_reference[static_cast<std::size_t>(i)] =
                      study::mean_abs_difference_percent(tr, st.reference->trajectory, i);
                  r.diff_cvode[static_cast<std::size_t>(i)] =
                      study::mean_abs_difference_percent(tr, st.cvode->trajectory, i);
                }
              }
            }
            if (!tr.stats.empty()) walls.push_back(tr.stats.back().wall_total_s);
          }
          r.wall_s = walls;
          std::sort(walls.begin(), walls.end());
          if (!walls.empty()) {
            const std::size_t n = walls.size();
            r.wall_median_s = n % 2 ? walls[n / 2] : 0.5 * (walls[n / 2 - 1] + walls[n / 2]);
            r.realtime_factor = r.sim_time_s / r.wall_median_s;
            if (r.steps > 0)
              r.mean_step_wall_us = 1e6 * r.wall_median_s / static_cast<double>(r.steps);
          }
          if (refine && transport == transports.front() && !adaptive && !own_steps) {
            const std::string half = runner.run(m + "-half-h", "inproc",
                                                {"integrator.method=" + m, mode,
                                                 "integrator.h=" + fmt_h(h / 2)});
            const auto trh = study::read_trajectory(half);
            if (trh.summary.capsized) r.capsize_time_half_h_s = trh.summary.capsize_time_s;
          }
        } catch (const std::exception& e) {
          r.method = m;
          r.transport = transport;
          r.h = h;
          r.adaptive = adaptive;
          r.error = e.what();
          std::cerr << prog << ": " << e.what() << "\n";
        }
        st.methods.push_back(r);
      }
    }

    const fs::path fig_dir = runner.out_dir / "figures";
    const bool figures = study::write_figures(st, fig_dir.string());
    {
      std::ofstream js(runner.out_dir / "study.json");
      study::write_json(st, js);
    }
    {
      std::ofstream md(runner.out_dir / "study.md");
      study::write_markdown(st, md, figures ? "figures" : "");
    }
    if (!figures) std::cerr << prog << ": gnuplot not found: figure data and scripts only\n";
    if (json) {
      study::write_json(st, std::cout);
    } else {
      std::cout << prog << ": " << st.methods.size() << " methods, " << runner.runs
                << " runs (2 references, " << repeats << " timed repeats each"
                << (refine ? ", the h/2 refinements" : "") << "); "
                << (runner.out_dir / "study.md").string() << "\n";
    }
    const bool all_failed = std::all_of(st.methods.begin(), st.methods.end(),
                                        [](const auto& r) { return !r.error.empty(); });
    return all_failed ? 1 : 0;
  });
}
