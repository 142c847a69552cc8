// Hull geometry as closed sections from keel to deck, and the loading defaults a hull file carries.
// Hull coordinates: x forward of the aft perpendicular (AP), y to starboard, z up from the baseline.
// Sections are symmetric: each lists half-breadths from the keel (or flat bottom) up to the deck edge;
// the deck closes the section at the deck-edge height.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace shipsim::hull {

struct Offset {
  double y = 0;  // half-breadth [m]
  double z = 0;  // height above the baseline [m]
};

struct Section {
  double x = 0;                // station, forward of AP [m]
  std::vector<Offset> points;  // keel (y = 0 or flat-bottom start) to deck edge, z non-decreasing
};

struct RudderGeometry {
  double area = 0;  // [m^2]
  double span = 0;  // [m]
  double x = 0;     // centre of pressure forward of AP (negative: aft of AP) [m]
  double z = 0;     // centre of pressure above the baseline [m]
};

// What stands on the deck (hull-file keywords `bulwark`, `forecastle`, `deckhouse`; hulls/README.md).
// The forecastle and the deckhouse are watertight: load_hull raises the sections under them, so the
// pressure integration, the hydrostatics and the GZ curve see their volume. The bulwark is not: it
// holds shipped water on the deck (water_on_deck.hpp); its plate adds no buoyancy (a few
// centimetres thick) and its outside takes no wave pressure.
struct DeckFittings {
  double bulwark_height = 0;     // above the deck at side [m]; 0: no bulwark
  double freeing_port_area = 0;  // per side [m^2]
  double bulwark_x_aft = 0, bulwark_x_fwd = 0;  // extent of the well [m fwd of AP]; both 0: the
                                                // aft end to the forecastle (or the bow)
  double forecastle_length = 0, forecastle_height = 0;  // from the forward end aft; above deck [m]
  double deckhouse_x_aft = 0, deckhouse_x_fwd = 0;      // [m fwd of AP]
  double deckhouse_breadth = 0, deckhouse_height = 0;   // [m]
  bool has_bulwark() const { return bulwark_height > 0; }
  bool has_forecastle() const { return forecastle_length > 0 && forecastle_height > 0; }
  bool has_deckhouse() const { return deckhouse_breadth > 0 && deckhouse_height > 0; }
};

struct MeshSurface;  // shipsim/mesh_hull.hpp
struct MeshFrame;

struct HullGeometry {
  std::string name;
  std::string source;   // file path or built-in spec
  double lpp = 0, beam = 0, depth = 0;
  double design_draft = 0;  // loading defaults; the scenario may override each
  double kg = 0;
  double kxx_over_b = 0.40, kyy_over_l = 0.25, kzz_over_l = 0.25;
  RudderGeometry rudder;
  double bilge_keel_breadth = 0, bilge_keel_length = 0;  // [m] (roll-damping estimates)
  std::vector<Section> sections;  // sorted by x
  DeckFittings deck;
  // The deck edge of each section (its last offset before the superstructures were added on top).
  std::vector<Offset> deck_edge;
  // An STL hull's own surface (build_mesh returns it as it is; the sections are cut from it).
  std::shared_ptr<const MeshSurface> surface;
};

// Loads a hull: a built-in spec ("box:L=40,B=8,D=4", "wigley:L=3,B=0.3,T=0.1875,D=0.25",
// "modified-wigley:L=2,B=0.3,T=0.125,D=0.2") or a hull file (docs: hulls/README.md), resolved
// against `base_dir`. Built-ins are sampled at `stations` stations with `points_per_side` points.
// Throws ConfigError naming the file and line (or the spec) and what is allowed.
// A file is an STL mesh or a hull file by its content (not its name); `frame` places an STL's
// coordinates (shipsim/mesh_hull.hpp).
HullGeometry load_hull(const std::string& spec, const std::filesystem::path& base_dir,
                       int stations, int points_per_side, const MeshFrame* frame = nullptr);

// Parses hull-file text; `origin` names it in messages.
HullGeometry parse_hull_file(const std::string& text, const std::string& origin);

// Resamples every section to `points_per_side` points by arc length (kept as is when all sections
// already share one point count) and interpolates to `stations` evenly spaced stations between the
// first and last (kept when the count already matches).
void resample(HullGeometry& g, int stations, int points_per_side);

// Raises the sections under the forecastle and the deckhouse and records each section's deck edge
// (g.deck_edge). With a forecastle or a deckhouse every section gets two more offsets, so they keep one point count: under the
// forecastle the side continues up to its top; under a deckhouse the deck runs in to the house's
// side, which rises to its top; elsewhere the two points lie on the deck (2/3 and 1/3 of the
// deck-edge half-breadth), adding nothing. The step between a raised and a plain station is a
// sloping bulkhead one station spacing long. A deckhouse on the forecastle is not modelled (the
// forecastle wins). Called by load_hull for hull files after resample.
void add_superstructures(HullGeometry& g);

}  // namespace shipsim::hull
