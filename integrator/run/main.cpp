// shipsim-run: the same libraries as the process network, in one process (no LCM network). Writes
// the same messages to DIR/run.lcmlog and the same DIR/summary.json as shipsim-launch, so every
// tool reads both and the trajectories are bit-identical.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "hull_properties_message.hpp"
#include "shipsim/hull_geometry_message.hpp"
#include "message_recorder.hpp"
#include "shipsim/autopilot.hpp"
#include "shipsim/cli.hpp"
#include "shipsim/hull_model.hpp"
#include "shipsim/log_reader.hpp"
#include "shipsim/wave_message.hpp"
#include "inprocess.hpp"

using namespace shipsim;

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  namespace fs = std::filesystem;
  const std::string prog = "shipsim-run";
  std::string out_dir, method;
  po::options_description own("shipsim-run options");
  own.add_options()
      ("out", po::value<std::string>(&out_dir), "output directory (run.lcmlog, summary.json)")
      ("method", po::value<std::string>(&method), "integration method (integrator.method)");
  auto cl = parse_command_line(argc, argv, prog,
                               "Runs a scenario in one process and writes the same log.", own);
  return guarded_main(prog, [&]() -> int {
    Config config = cl.config;
    if (!method.empty()) {
      auto sets = cl.overrides;
      sets.push_back("integrator.method=" + method);
      config = Config::load(cl.config_file, sets);
    }
    // Everything is validated before anything is written.
    const RunSettings settings = RunSettings::from_config(config);
    hull::HullModel model(config);
    auto law = autopilot::make_law(config);
    const wave::WaveField sea = wave::from_config(config);
    if (cl.check_only) return 0;
    if (out_dir.empty()) throw ConfigError("--out DIR is required");

    // The sea and the ship go through their messages, exactly as over LCM.
    const auto wave_msg = wave::to_message(sea, 0, 0);
    wave::WaveField field;
    wave::from_message(wave_msg, field);
    model.set_wave_field(field);
    const auto props_msg = to_message(model.properties(), 0);
    HullProperties props;
    from_message(props_msg, props);

    fs::create_directories(out_dir);
    const fs::path log_path = fs::path(out_dir) / "run.lcmlog";
    const fs::path tmp_path = fs::path(out_dir) / ".run.lcmlog.partial";
    RunResult r;
    {
      logs::LogWriter log(tmp_path.string());
      MessageRecorder rec(
          [&](const std::string& ch, const std::vector<std::uint8_t>& b) { log.write(ch, b); },
          "inproc", config.integer("run.seed"));
      rec.set_method(settings.method);
      rec.emit(channel::kWaveField, wave_msg);
      rec.emit(channel::kHullProperties, props_msg);
      rec.emit(channel::kHullGeometry, hull::geometry_message(model, config));
      InProcessForces forces(model);
      InProcessRudder rudder(*law, &rec);
      r = run_simulation(settings, config, props, forces, rudder, rec);
    }
    fs::rename(tmp_path, log_path);
    {
      std::ofstream js(fs::path(out_dir) / "summary.json");
      logs::write_json(logs::summarize(log_path.string()), js);
    }
    if (r.exit_code != 0) {
      std::cerr << prog << ": error: " << r.error << "\n";
    } else if (r.capsized) {
      std::cout << prog << ": capsized at t = " << r.capsize_time << " s; " << log_path.string() << "\n";
    } else {
      std::cout << prog << ": reached t = " << r.t_final << " s; " << log_path.string() << "\n";
    }
    return r.exit_code;
  });
}
