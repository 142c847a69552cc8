// What the browser view of a run is made of, as JSON pieces the page (viewer/page/view.js) reads:
// the run (title, hull mesh about G in body axes), the wave fields, the states and the events.
// The same pieces go into a self-contained HTML file (from a log) and over the WebSocket (live).
// No LCM transport here: the messages come decoded from a log or from the live tool.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <shipsim/event_t.hpp>
#include <shipsim/hull_geometry_t.hpp>
#include <shipsim/hull_properties_t.hpp>
#include <shipsim/run_info_t.hpp>
#include <shipsim/ship_state_t.hpp>
#include <shipsim/wave_field_t.hpp>

namespace shipsim::view {

// {"scenario":..,"hull":{"vertices":[..],"triangles":[..],..},..}: the mesh the run's forces used,
// about G in body axes: built from the logged SHIPSIM_HULL_GEOMETRY (the resampled sections and G)
// as the hull library builds it, or without one (older logs) rebuilt by the hull library from the
// RUN_INFO configuration and the hull file it names. Throws ConfigError when the configuration (or,
// without the geometry, the hull file) cannot be loaded.
std::string run_json(const run_info_t& info, const std::optional<hull_properties_t>& props,
                     const std::optional<hull_geometry_t>& geometry);
// {"t":..,"field_id":..,"ramp_s":..,"a":[..],"w":[..],"k":[..],"dir":[..],"ph":[..]}
std::string wave_json(const wave_field_t& w);
// [t, x, y, z, phi, theta, psi, rudder, wave_elevation]
std::string state_json(const ship_state_t& s);
// {"t":..,"kind":"capsize","node":..,"message":..}
std::string event_json(const event_t& e);

// Everything of a log: RUN_INFO (required), HULL_PROPERTIES, WAVE_FIELD changes, the states (a
// re-sent seq counts once) and the events, as one JSON document for the page.
struct LogView {
  std::string json;
  std::size_t states = 0;
  std::size_t wave_components = 0;
};
// Throws std::runtime_error naming the log when it cannot be read or has no RUN_INFO or no state.
LogView read_log_view(const std::string& log_path);

// The page with `data_json` in its data slot ('<' escaped so no text can close the script element).
std::string page_with_data(std::string_view page, const std::string& data_json);

}  // namespace shipsim::view
