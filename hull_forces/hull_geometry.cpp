#include "shipsim/hull_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "shipsim/config.hpp"
#include "shipsim/mesh_hull.hpp"
#include "shipsim/stl_reader.hpp"

namespace shipsim::hull {
namespace {

std::map<std::string, double> parse_params(const std::string& spec, const std::string& kind,
                                           const std::vector<std::string>& required,
                                           const std::vector<std::string>& optional) {
  std::map<std::string, double> p;
  const std::string body = spec.substr(kind.size() + 1);
  std::stringstream ss(body);
  std::string item;
  std::string allowed;
  for (const auto& r : required) allowed += (allowed.empty() ? "" : ",") + r + "=..";
  for (const auto& o : optional) allowed += ",[" + o + "=..]";
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    const std::string key = item.substr(0, eq);
    const bool known = std::find(required.begin(), required.end(), key) != required.end() ||
                       std::find(optional.begin(), optional.end(), key) != optional.end();
    char* end = nullptr;
    const double v = eq == std::string::npos ? 0.0 : std::strtod(item.c_str() + eq + 1, &end);
    if (!known || eq == std::string::npos || end == item.c_str() + eq + 1 || *end != '\0' ||
        !(v > 0) || !std::isfinite(v)) {
      throw ConfigError("hull '" + spec + "': bad parameter '" + item + "' (expected " + kind +
                        ":" + allowed + " with positive lengths in m)");
    }
    p[key] = v;
  }
  for (const auto& r : required) {
    if (!p.count(r)) {
      throw ConfigError("hull '" + spec + "': missing " + r + " (expected " + kind + ":" + allowed +
                        ")");
    }
  }
  return p;
}

// Evenly spaced stations from AP (x = 0) to FP (x = L).
std::vector<double> station_positions(double L, int n) {
  std::vector<double> x(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) x[static_cast<size_t>(i)] = L * i / (n - 1);
  return x;
}

HullGeometry box_hull(const std::string& spec, int stations, int pps) {
  auto p = parse_params(spec, "box", {"L", "B", "D"}, {"T", "KG"});
  HullGeometry g;
  g.name = "box barge";
  g.source = spec;
  g.lpp = p["L"];
  g.beam = p["B"];
  g.depth = p["D"];
  g.design_draft = p.count("T") ? p["T"] : 0.5 * g.depth;
  g.kg = p.count("KG") ? p["KG"] : 0.5 * g.depth;
  g.rudder = {0.01 * g.lpp * g.design_draft, 0.8 * g.design_draft, 0.0, 0.5 * g.design_draft};
  // Bottom, bilge corner and side are sampled exactly (corners are vertices).
  const int nb = std::max(2, pps / 3), ns = std::max(2, pps - nb);
  for (double x : station_positions(g.lpp, stations)) {
    Section s;
    s.x = x;
    for (int i = 0; i < nb; ++i) s.points.push_back({0.5 * g.beam * i / nb, 0.0});
    for (int i = 0; i <= ns; ++i) s.points.push_back({0.5 * g.beam, g.depth * i / ns});
    g.sections.push_back(std::move(s));
  }
  return g;
}

// Wigley: y = (B/2)(1 - xi^2)(1 - zeta^2) below the waterline (docs/references/ship_physics.md §2.1), vertical sides
// above it up to a flat deck at D. `modified` adds the Journee/Kashiwagi terms.
HullGeometry wigley_hull(const std::string& spec, bool modified, int stations, int pps) {
  const std::string kind = modified ? "modified-wigley" : "wigley";
  auto p = parse_params(spec, kind, {"L", "B", "T"}, {"D", "KG"});
  HullGeometry g;
  g.name = modified ? "modified Wigley hull" : "Wigley hull";
  g.source = spec;
  g.lpp = p["L"];
  g.beam = p["B"];
  g.design_draft = p["T"];
  g.depth = p.count("D") ? p["D"] : 1.5 * p["T"];
  if (g.depth <= g.design_draft) throw ConfigError("hull '" + spec + "': D must exceed T");
  g.kg = p.count("KG") ? p["KG"] : g.design_draft;
  g.rudder = {0.01 * g.lpp * g.design_draft, 0.8 * g.design_draft, 0.0, 0.5 * g.design_draft};
  const double T = g.design_draft;
  const int nbelow = std::max(2, (pps * 3) / 4), nabove = std::max(1, pps - nbelow);
  for (double x : station_positions(g.lpp, stations)) {
    const double xi = 2.0 * x / g.lpp - 1.0;
    auto half = [&](double zeta) {  // zeta: depth below WL / T, in [0, 1]
      double f = (1 - zeta * zeta) * (1 - xi * xi);
      if (modified) {
        f = (1 - zeta * zeta) * (1 - xi * xi) * (1 + 0.2 * xi * xi) +
            zeta * zeta * (1 - std::pow(zeta, 8)) * std::pow(1 - xi * xi, 4);
      }
      return 0.5 * g.beam * f;
    };
    Section s;
    s.x = x;
    // The chords between offsets miss the area between them and the curve: for the parabolic
    // Wigley, h^3/6 of (1 - zeta^2) per interval of length h (f'' = -2). Moving the interior
    // offsets out by the same fraction delta of the local breadth gives every section its exact
    // area (keel and waterline offsets kept, so the waterplane is the curve's). Without it the
    // displacement was 0.35 % low at 41 stations and 16 points (issue 11).
    std::vector<double> zeta(static_cast<std::size_t>(nbelow) + 1);
    for (int i = 0; i <= nbelow; ++i) {
      // Cosine spacing clusters points near the keel and the waterline, where curvature is high.
      zeta[static_cast<std::size_t>(i)] = 0.5 * (1 + std::cos(kPi * i / nbelow));
    }
    double missing = 0, weight = 0;
    for (std::size_t i = 1; i < zeta.size(); ++i) {
      const double h = zeta[i - 1] - zeta[i];
      missing += h * h * h / 6;
      if (i + 1 < zeta.size()) weight += 0.5 * (zeta[i - 1] - zeta[i + 1]);
    }
    const double delta = modified ? 0.0 : missing / weight;
    for (int i = 0; i <= nbelow; ++i) {
      const double z = zeta[static_cast<std::size_t>(i)];
      const bool interior = i > 0 && i < nbelow;
      const double factor = interior ? 1 + delta / std::max(1 - z * z, 1e-300) : 1.0;
      s.points.push_back({half(z) * factor, T * (1 - z)});
    }
    for (int i = 1; i <= nabove; ++i) {
      s.points.push_back({half(0), T + (g.depth - T) * i / nabove});
    }
    g.sections.push_back(std::move(s));
  }
  return g;
}

double parse_number(std::istringstream& in, const std::string& where, const std::string& what) {
  double v;
  if (!(in >> v) || !std::isfinite(v)) throw ConfigError(where + ": expected " + what);
  return v;
}

void expect_end(std::istringstream& in, const std::string& where) {
  std::string rest;
  if (in >> rest) throw ConfigError(where + ": unexpected '" + rest + "'");
}

}  // namespace

HullGeometry parse_hull_file(const std::string& text, const std::string& origin) {
  HullGeometry g;
  g.source = origin;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  bool header = false;
  Section* current = nullptr;
  std::map<std::string, double*> scalars = {
      {"lpp", &g.lpp},           {"beam", &g.beam},
      {"depth", &g.depth},       {"draft", &g.design_draft},
      {"kg", &g.kg},             {"kxx_over_b", &g.kxx_over_b},
      {"kyy_over_l", &g.kyy_over_l}, {"kzz_over_l", &g.kzz_over_l},
      {"rudder_area", &g.rudder.area}, {"rudder_span", &g.rudder.span},
      {"rudder_x", &g.rudder.x}, {"rudder_z", &g.rudder.z},
      {"bilge_keel_breadth", &g.bilge_keel_breadth}, {"bilge_keel_length", &g.bilge_keel_length}};
  std::map<std::string, bool> seen;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string where = origin + ":" + std::to_string(lineno);
    const auto hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    std::istringstream ls(line);
    std::string word;
    if (!(ls >> word)) continue;
    if (!header) {
      int version = 0;
      if (word != "shipsim-hull" || !(ls >> version) || version != 1) {
        throw ConfigError(where + ": expected the header 'shipsim-hull 1'");
      }
      header = true;
      continue;
    }
    if (word == "name") {
      std::getline(ls, g.name);
      g.name.erase(0, g.name.find_first_not_of(" \t"));
    } else if (scalars.count(word)) {
      *scalars[word] = parse_number(ls, where, "a number after '" + word + "'");
      seen[word] = true;
    } else if (word == "bulwark") {
      // bulwark HEIGHT FREEING_PORT_AREA [X_AFT X_FWD]
      const std::string what = "'bulwark HEIGHT FREEING_PORT_AREA_PER_SIDE [X_AFT X_FWD]' [m, m^2, m]";
      g.deck.bulwark_height = parse_number(ls, where, what);
      g.deck.freeing_port_area = parse_number(ls, where, what);
      std::string rest;
      if (ls >> rest) {
        std::istringstream ext(rest + " " + std::string(std::istreambuf_iterator<char>(ls), {}));
        const double x0 = parse_number(ext, where, what);
        const double x1 = parse_number(ext, where, what);
        if (!(x1 > x0)) throw ConfigError(where + ": expected " + what + " with X_FWD > X_AFT");
        g.deck.bulwark_x_aft = x0;
        g.deck.bulwark_x_fwd = x1;
        expect_end(ext, where);
      }
      if (!(g.deck.bulwark_height > 0) || g.deck.freeing_port_area < 0) {
        throw ConfigError(where + ": expected " + what + " with HEIGHT > 0 and AREA >= 0");
      }
      expect_end(ls, where);
    } else if (word == "forecastle") {
      const std::string what = "'forecastle LENGTH HEIGHT' (length aft from the bow, height above deck) [m]";
      g.deck.forecastle_length = parse_number(ls, where, what);
      g.deck.forecastle_height = parse_number(ls, where, what);
      if (!(g.deck.forecastle_length > 0) || !(g.deck.forecastle_height > 0)) {
        throw ConfigError(where + ": expected " + what + " with positive numbers");
      }
      expect_end(ls, where);
    } else if (word == "deckhouse") {
      const std::string what = "'deckhouse X_AFT X_FWD BREADTH HEIGHT' [m]";
      g.deck.deckhouse_x_aft = parse_number(ls, where, what);
      g.deck.deckhouse_x_fwd = parse_number(ls, where, what);
      g.deck.deckhouse_breadth = parse_number(ls, where, what);
      g.deck.deckhouse_height = parse_number(ls, where, what);
      if (!(g.deck.deckhouse_x_fwd > g.deck.deckhouse_x_aft) || !(g.deck.deckhouse_breadth > 0) ||
          !(g.deck.deckhouse_height > 0)) {
        throw ConfigError(where + ": expected " + what + " with X_FWD > X_AFT and positive sizes");
      }
      expect_end(ls, where);
    } else if (word == "station") {
      Section s;
      s.x = parse_number(ls, where, "the station position 'station X' [m forward of AP]");
      if (!g.sections.empty() && s.x <= g.sections.back().x) {
        throw ConfigError(where + ": stations must be in increasing x");
      }
      g.sections.push_back(s);
      current = &g.sections.back();
    } else if (current) {
      std::istringstream ps(line);
      const double y = parse_number(ps, where, "an offset 'Y Z' (half-breadth, height above base)");
      const double z = parse_number(ps, where, "an offset 'Y Z' (half-breadth, height above base)");
      std::string rest;
      if (ps >> rest) throw ConfigError(where + ": unexpected '" + rest + "' after an offset");
      if (y < 0) throw ConfigError(where + ": half-breadth must be >= 0");
      if (!current->points.empty() && z < current->points.back().z) {
        throw ConfigError(where + ": offsets must go from keel to deck (z non-decreasing)");
      }
      current->points.push_back({y, z});
    } else {
      throw ConfigError(where + ": unknown keyword '" + word +
                        "' (allowed: name, lpp, beam, depth, draft, kg, kxx_over_b, kyy_over_l, "
                        "kzz_over_l, rudder_area, rudder_span, rudder_x, rudder_z, bilge_keel_breadth, "
                        "bilge_keel_length, bulwark, forecastle, deckhouse, station)");
    }
  }
  if (!header) throw ConfigError(origin + ": empty hull file (expected 'shipsim-hull 1')");
  for (const char* k : {"lpp", "beam", "depth", "draft", "kg"}) {
    if (!seen[k] || *scalars[k] <= 0) {
      throw ConfigError(origin + ": missing or non-positive '" + std::string(k) + "'");
    }
  }
  if (g.sections.size() < 3) throw ConfigError(origin + ": at least 3 stations are needed");
  for (const auto& s : g.sections) {
    if (s.points.size() < 2) {
      throw ConfigError(origin + ": station at x = " + std::to_string(s.x) +
                        " needs at least 2 offsets");
    }
  }
  if (g.name.empty()) g.name = origin;
  const double x_end = g.sections.back().x, x_start = g.sections.front().x;
  if (g.deck.has_deckhouse() &&
      (g.deck.deckhouse_breadth >= g.beam || g.deck.deckhouse_x_aft < x_start ||
       g.deck.deckhouse_x_fwd > x_end)) {
    throw ConfigError(origin + ": the deckhouse must lie within the stations and be narrower than "
                      "the beam");
  }
  if (g.deck.has_forecastle() && g.deck.forecastle_length >= x_end - x_start) {
    throw ConfigError(origin + ": the forecastle must be shorter than the hull");
  }
  if (g.deck.has_bulwark() && g.deck.bulwark_x_fwd > 0 &&
      (g.deck.bulwark_x_aft < x_start || g.deck.bulwark_x_fwd > x_end)) {
    throw ConfigError(origin + ": the bulwark's X_AFT X_FWD must lie within the stations");
  }
  return g;
}

void add_superstructures(HullGeometry& g) {
  g.deck_edge.clear();
  const DeckFittings& d = g.deck;
  const double x_fc = g.sections.back().x - d.forecastle_length;
  for (auto& s : g.sections) {
    const Offset edge = s.points.back();
    g.deck_edge.push_back(edge);
    if (!d.has_forecastle() && !d.has_deckhouse()) continue;  // the sections as they were
    // Stations exactly at an end of a superstructure belong to it (half a spacing of error in
    // its length at most, as for any feature between stations).
    if (d.has_forecastle() && s.x >= x_fc - 1e-9) {
      s.points.push_back({edge.y, edge.z + 0.5 * d.forecastle_height});
      s.points.push_back({edge.y, edge.z + d.forecastle_height});
    } else if (d.has_deckhouse() && s.x >= d.deckhouse_x_aft - 1e-9 &&
               s.x <= d.deckhouse_x_fwd + 1e-9) {
      const double half = std::min(0.5 * d.deckhouse_breadth, edge.y);
      s.points.push_back({half, edge.z});
      s.points.push_back({half, edge.z + d.deckhouse_height});
    } else {
      s.points.push_back({edge.y * 2.0 / 3.0, edge.z});
      s.points.push_back({edge.y / 3.0, edge.z});
    }
  }
}

void resample(HullGeometry& g, int stations, int pps) {
  bool same_count = true;
  for (const auto& s : g.sections) same_count &= s.points.size() == g.sections[0].points.size();
  if (!same_count) {
    for (auto& s : g.sections) {
      std::vector<double> arc(s.points.size(), 0.0);
      for (size_t i = 1; i < s.points.size(); ++i) {
        arc[i] = arc[i - 1] + std::hypot(s.points[i].y - s.points[i - 1].y,
                                         s.points[i].z - s.points[i - 1].z);
      }
      std::vector<Offset> out;
      for (int k = 0; k <= pps; ++k) {
        const double a = arc.back() * k / pps;
        size_t i = 1;
        while (i + 1 < arc.size() && arc[i] < a) ++i;
        const double span = arc[i] - arc[i - 1];
        const double t = span > 0 ? std::clamp((a - arc[i - 1]) / span, 0.0, 1.0) : 0.0;
        // std::lerp stays within the two points (y0 + t (y1 - y0) gave -4e-16 for a section
        // closing on the centreline: found by fuzz_hull).
        out.push_back({std::lerp(s.points[i - 1].y, s.points[i].y, t),
                       std::lerp(s.points[i - 1].z, s.points[i].z, t)});
      }
      s.points = std::move(out);
    }
  }
  if (static_cast<int>(g.sections.size()) == stations) return;
  std::vector<Section> out;
  const double x0 = g.sections.front().x, x1 = g.sections.back().x;
  for (int k = 0; k < stations; ++k) {
    const double x = x0 + (x1 - x0) * k / (stations - 1);
    size_t i = 1;
    while (i + 1 < g.sections.size() && g.sections[i].x < x) ++i;
    const Section& a = g.sections[i - 1];
    const Section& b = g.sections[i];
    const double t = std::clamp((x - a.x) / (b.x - a.x), 0.0, 1.0);
    Section s;
    s.x = x;
    for (size_t j = 0; j < a.points.size(); ++j) {
      s.points.push_back({std::lerp(a.points[j].y, b.points[j].y, t),
                          std::lerp(a.points[j].z, b.points[j].z, t)});
    }
    out.push_back(std::move(s));
  }
  g.sections = std::move(out);
}

HullGeometry load_hull(const std::string& spec, const std::filesystem::path& base_dir,
                       int stations, int pps, const MeshFrame* frame) {
  if (spec.rfind("box:", 0) == 0) return box_hull(spec, stations, pps);
  if (spec.rfind("wigley:", 0) == 0) return wigley_hull(spec, false, stations, pps);
  if (spec.rfind("modified-wigley:", 0) == 0) return wigley_hull(spec, true, stations, pps);
  if (spec.find(':') != std::string::npos && spec.find('/') == std::string::npos) {
    throw ConfigError("hull '" + spec +
                      "': unknown built-in (allowed: box:L=..,B=..,D=.., wigley:L=..,B=..,T=..,"
                      "D=.., modified-wigley:L=..,B=..,T=..,D=..; or a hull file)");
  }
  std::filesystem::path p(spec);
  if (p.is_relative()) p = base_dir / p;
  std::ifstream f(p, std::ios::binary);
  if (!f) throw ConfigError(p.string() + ": cannot open the hull file");
  std::stringstream ss;
  ss << f.rdbuf();
  if (looks_like_stl(ss.str())) {
    return mesh_hull(ss.str(), p.lexically_normal().string(), frame ? *frame : MeshFrame{},
                     stations, pps);
  }
  HullGeometry g = parse_hull_file(ss.str(), p.lexically_normal().string());
  resample(g, stations, pps);
  add_superstructures(g);
  return g;
}

}  // namespace shipsim::hull
