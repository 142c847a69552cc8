// shipsim-hydrostatics: the hydrostatic particulars of a hull at a loading condition and its GZ
// curve (constant displacement, free sinkage, free trim if asked), in calm water or with a regular
// wave's crest or trough at midship, from the same pressure integration the simulation uses:
//   shipsim-hydrostatics --hull SPEC (--draft T | --displacement V) --kg KG [--heel 0,5,...,90]
//     [--free-trim] [--wave-height H --wave-length L --crest-at-midship|--trough-at-midship]
//     [--stations N] [--points-per-side N] [--json]
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "shipsim/cli.hpp"
#include "shipsim/hydrostatics.hpp"
#include "shipsim/json_writer.hpp"

namespace {

using namespace shipsim;

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// "0,5,10" or an arithmetic progression "0,5,...,90" [deg].
std::vector<double> parse_heels(const std::string& text) {
  const std::string allowed =
      ": expected heel angles in degrees from -180 to 180, comma-separated (\"0,10,30\") or as a "
      "progression \"0,5,...,90\"";
  std::vector<std::string> items;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) items.push_back(item);
  auto number = [&](const std::string& s) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v) || v < -180 || v > 180) {
      throw ConfigError("--heel " + text + allowed);
    }
    return v;
  };
  std::vector<double> out;
  if (items.size() == 4 && items[2] == "...") {
    const double a = number(items[0]), b = number(items[1]), c = number(items[3]);
    const double step = b - a;
    const double n = (c - a) / step;
    if (!(step != 0) || !(n >= 1) || std::abs(n - std::round(n)) > 1e-9 || n > 10000) {
      throw ConfigError("--heel " + text + ": a progression a,b,...,c needs c - a a whole number " +
                        "of steps b - a");
    }
    for (int i = 0; i <= static_cast<int>(std::round(n)); ++i) out.push_back(a + i * step);
    return out;
  }
  if (items.empty() || text.back() == ',') throw ConfigError("--heel " + text + allowed);
  for (const auto& s : items) out.push_back(number(s));
  return out;
}

struct Wave {
  double height = 0, length = 0;
  bool crest = true;
};

}  // namespace

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  const std::string prog = "shipsim-hydrostatics";
  std::string hull_spec, heel_text = "0,5,...,90";
  int stations = 41, points = 16;
  po::options_description own("shipsim-hydrostatics options");
  own.add_options()
      ("hull", po::value<std::string>(&hull_spec),
       "hull file or built-in spec (box:L=..,B=..,D=.., wigley:L=..,B=..,T=..,D=.., "
       "modified-wigley:...)")
      ("draft", po::value<double>(), "level-keel draft [m] (exclusive with --displacement)")
      ("displacement", po::value<double>(), "displaced volume [m^3] (exclusive with --draft)")
      ("kg", po::value<double>(), "height of G above the keel [m]")
      ("heel", po::value<std::string>(&heel_text),
       "heel angles for GZ [deg]: \"0,10,30\" or \"0,5,...,90\" (default)")
      ("free-trim", "GZ with free trim as well as free sinkage (default: trim held at equilibrium)")
      ("wave-height", po::value<double>(),
       "GZ on a regular wave of this height [m] (with --wave-length)")
      ("wave-length", po::value<double>(), "wave length [m], deep water, along the ship")
      ("crest-at-midship", "the wave's crest at midship (Lpp/2)")
      ("trough-at-midship", "the wave's trough at midship")
      ("stations", po::value<int>(&stations), "sections of the hull mesh (3..401, default 41)")
      ("points-per-side", po::value<int>(&points),
       "contour points per half section (3..200, default 16)")
      ("json", "print JSON");
  const std::string purpose =
      "Hydrostatic particulars and the GZ curve (constant displacement, free sinkage) of a hull,\n"
      "in calm water or on a wave crest or trough (incident pressure with the Smith effect, as\n"
      "the simulation uses). With --scenario FILE the hull, draft, KG and stations are the\n"
      "scenario's (each option given overrides it).\n"
      "Example: shipsim-hydrostatics --scenario scenarios/capsize.ini --heel 0,10,...,80";
  auto cl = parse_command_line(argc, argv, prog, purpose, own, false);
  const auto& vm = cl.vm;
  return guarded_main(prog, [&]() -> int {
    // A scenario gives the hull, its draft, KG and stations; an explicit option overrides each.
    std::optional<double> scenario_draft, scenario_kg;
    if (!cl.config_file.empty() || !cl.overrides.empty()) {
      const Config c = Config::load(cl.config_file, cl.overrides);
      if (hull_spec.empty()) hull_spec = c.path("ship.hull").string();
      if (!vm.count("stations")) stations = static_cast<int>(c.integer("ship.stations"));
      scenario_draft = c.optional_number("ship.draft_m");
      scenario_kg = c.optional_number("ship.kg_m");
    }
    // Every mistake is one line naming the option and what is allowed (exit 2).
    if (hull_spec.empty()) {
      throw ConfigError("--hull is required (or --scenario FILE): a hull file or a built-in spec");
    }
    if (stations < 3 || stations > 401) {
      throw ConfigError("--stations " + std::to_string(stations) + ": expected 3..401");
    }
    if (points < 3 || points > 200) {
      throw ConfigError("--points-per-side " + std::to_string(points) + ": expected 3..200");
    }
    const bool from_scenario = !cl.config_file.empty() || !cl.overrides.empty();
    const bool by_volume = vm.count("displacement") > 0;
    const bool by_draft = vm.count("draft") > 0 || (from_scenario && !by_volume);
    if (by_draft == by_volume) {
      throw ConfigError(std::string(by_draft ? "--draft and --displacement were both given"
                                             : "neither --draft nor --displacement was given") +
                        ": give --draft T [m] or --displacement V [m^3]");
    }
    if (!vm.count("kg") && !from_scenario) {
      throw ConfigError("--kg is required: the height of G above the keel [m]");
    }
    const std::vector<double> heels = parse_heels(heel_text);
    const bool free_trim = vm.count("free-trim") > 0;
    std::optional<Wave> wave;
    const bool has_h = vm.count("wave-height") > 0, has_l = vm.count("wave-length") > 0;
    const bool crest = vm.count("crest-at-midship") > 0, trough = vm.count("trough-at-midship") > 0;
    if (has_h != has_l) {
      throw ConfigError(has_h ? "--wave-height needs --wave-length too"
                              : "--wave-length needs --wave-height too");
    }
    if (has_h) {
      Wave w;
      w.height = vm["wave-height"].as<double>();
      w.length = vm["wave-length"].as<double>();
      if (!(w.length > 0) || !std::isfinite(w.length)) {
        throw ConfigError("--wave-length " + num(w.length) + ": expected a length > 0 [m]");
      }
      if (!(w.height > 0) || !(w.height <= w.length / 7)) {
        throw ConfigError("--wave-height " + num(w.height) + ": expected a height > 0 and at " +
                          "most " + num(w.length / 7) +
                          " m (1/7 of the wave length, the breaking limit)");
      }
      if (crest == trough) {
        throw ConfigError("--wave-height: give --crest-at-midship or --trough-at-midship");
      }
      w.crest = crest;
      wave = w;
    } else if (crest || trough) {
      throw ConfigError(std::string(crest ? "--crest-at-midship" : "--trough-at-midship") +
                        " needs a wave: --wave-height H --wave-length L");
    }

    const hull::HullGeometry g = hull::load_hull(hull_spec, ".", stations, points);
    const double kg = vm.count("kg") ? vm["kg"].as<double>() : scenario_kg.value_or(g.kg);
    if (!(kg > 0) || !std::isfinite(kg)) {
      throw ConfigError("--kg " + num(kg) + ": expected a height > 0 [m]");
    }
    hull::LoadingCondition lc;
    lc.kg = kg;
    if (by_draft) {
      lc.draft = vm.count("draft") ? vm["draft"].as<double>() : scenario_draft.value_or(g.design_draft);
      if (!(lc.draft > 0) || !(lc.draft < g.depth)) {
        throw ConfigError("--draft " + num(lc.draft) + ": expected a draft > 0 and below the " +
                          "depth " + num(g.depth) + " m of " + g.source);
      }
    } else {
      const double v = vm["displacement"].as<double>();
      try {
        lc.draft = hull::draft_for_volume(g, v);
      } catch (const std::domain_error& e) {
        throw ConfigError("--displacement " + num(v) + ": " + e.what());
      }
    }
    if (cl.check_only) return 0;
    hull::Hydrostatics h(g, lc);
    const hull::Particulars p = h.particulars();

    wave::WaveField field;
    double x_g = 0;
    if (wave) {
      // Along the ship (travelling forward), the crest (phase 0) or trough (phase pi) at earth
      // x = 0 at t = 0, with midship there: G at x = LCG - Lpp/2.
      const double k = 2 * kPi / wave->length;
      const double period = 2 * kPi / wave::omega_from_wavenumber(k, 0.0);
      field = wave::regular_wave(wave->height, period, 0.0, wave->crest ? 0.0 : kPi, 0.0, 0.0,
                                 0.0, 0.0);
      x_g = h.cg().x() - 0.5 * g.lpp;
    }
    std::vector<double> gz;
    for (double deg : heels) {
      gz.push_back(wave ? h.gz_in_waves(deg2rad(deg), free_trim, field, 0.0, x_g, 0.0)
                        : h.gz(deg2rad(deg), free_trim));
    }

    const std::string condition = !wave ? "calm" : wave->crest ? "crest" : "trough";
    if (vm.count("json")) {
      JsonWriter j(std::cout);
      j.begin_object();
      j.key("hull").value(g.name);
      j.key("source").value(g.source);
      j.key("stations").value(stations);
      j.key("points_per_side").value(points);
      j.key("KG_m").value(kg);
      j.key("displacement_m3").value(p.displacement_m3);
      j.key("draft_m").value(p.draft_m);
      j.key("waterplane_area_m2").value(p.waterplane_area_m2);
      j.key("KB_m").value(p.kb_m);
      j.key("BM_m").value(p.bm_m);
      j.key("BML_m").value(p.bml_m);
      j.key("GM_m").value(p.gm_m);
      j.key("GML_m").value(p.gml_m);
      j.key("LCB_m").value(p.lcb_m);
      j.key("condition").value(condition);
      j.key("free_trim").value(free_trim);
      if (wave) {
        j.key("wave_height_m").value(wave->height);
        j.key("wave_length_m").value(wave->length);
      }
      j.key("gz").begin_array();
      for (size_t i = 0; i < heels.size(); ++i) {
        j.begin_object();
        j.key("heel_deg").value(heels[i]);
        j.key("gz_m").value(gz[i]);
        j.end_object();
      }
      j.end_array();
      j.end_object();
      std::cout << "\n";
      return 0;
    }
    std::printf("%s (%s), %d stations x %d points per side, KG %.4g m\n", g.name.c_str(),
                g.source.c_str(), stations, points, kg);
    std::printf("  displacement_m3     %12.4f\n", p.displacement_m3);
    std::printf("  draft_m             %12.4f\n", p.draft_m);
    std::printf("  waterplane_area_m2  %12.4f\n", p.waterplane_area_m2);
    std::printf("  KB_m                %12.4f\n", p.kb_m);
    std::printf("  BM_m                %12.4f\n", p.bm_m);
    std::printf("  BML_m               %12.4f\n", p.bml_m);
    std::printf("  GM_m                %12.4f\n", p.gm_m);
    std::printf("  GML_m               %12.4f\n", p.gml_m);
    std::printf("  LCB_m               %12.4f   (forward of AP)\n", p.lcb_m);
    if (wave) {
      std::printf("GZ on a wave H %.4g m, L %.4g m, %s at midship; constant displacement, free "
                  "sinkage%s\n", wave->height, wave->length, wave->crest ? "crest" : "trough",
                  free_trim ? " and trim" : ", fixed trim");
    } else {
      std::printf("GZ in calm water; constant displacement, free sinkage%s\n",
                  free_trim ? " and trim" : ", fixed trim");
    }
    std::printf("  heel_deg      gz_m\n");
    for (size_t i = 0; i < heels.size(); ++i) std::printf("  %8.2f  %8.4f\n", heels[i], gz[i]);
    return 0;
  });
}
