// The ship of a scenario: its hull (a built-in, a hull file or an STL mesh in the frame of
// ship.mesh_x/mesh_z/mesh_scale), its loading (draft or mass, G, radii of gyration) and the
// coefficients a user may give instead of the computed ones. Each user key is an alternative to
// an older one; giving both forms of one thing is a ConfigError.
#pragma once

#include <memory>
#include <optional>

#include "shipsim/config.hpp"
#include "shipsim/hull_geometry.hpp"
#include "shipsim/hull_properties.hpp"
#include "shipsim/hydrostatics.hpp"
#include "shipsim/mesh_hull.hpp"
#include "shipsim/ship_state.hpp"

namespace shipsim::hull {

MeshFrame mesh_frame_from(const Config& c);
HullGeometry geometry_from(const Config& c);
LoadingCondition loading_from(const Config& c, const HullGeometry& g);
// Both at once (the STL read once, its repair warnings printed once to stderr).
std::unique_ptr<Hydrostatics> hydrostatics_from(const Config& c);

// The mesh's enclosed volume, bounding box (hull frame) and facet count into `props`.
void describe_mesh(const Hydrostatics& h, HullProperties& props);

struct UserCoefficients {
  std::optional<Vector6> added_mass;  // diagonal about G [kg, kg m^2]
  bool damping = false;               // ship.damping_linear or ship.damping_quadratic given
  Vector6 linear = Vector6::Zero(), quadratic = Vector6::Zero();
};
UserCoefficients coefficients_from(const Config& c);

// "a,b,c" of exactly n numbers (the schema has checked the text).
std::vector<double> number_list(const std::string& text);

}  // namespace shipsim::hull
