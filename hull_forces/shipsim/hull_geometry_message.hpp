// HullGeometry + G <-> SHIPSIM_HULL_GEOMETRY (header-only: the hull library itself has no messages).
#pragma once

#include <cmath>
#include <cstdint>

#include <Eigen/Core>
#include <shipsim/hull_geometry_t.hpp>

#include "shipsim/config.hpp"
#include "shipsim/hull_geometry.hpp"
#include "shipsim/hull_model.hpp"

namespace shipsim::hull {

// The sections must share one point count (they do after resample(), as the hull model uses them).
inline hull_geometry_t to_message(const HullGeometry& g, const Eigen::Vector3d& cg, double rudder_span,
                                  double rudder_area, std::int64_t seq) {
  hull_geometry_t m{};
  m.seq = seq;
  m.hull_name = g.name;
  for (int i = 0; i < 3; ++i) m.cg_m[i] = cg[i];
  m.rudder_x_m = g.rudder.x;
  m.rudder_z_m = g.rudder.z;
  m.rudder_span_m = rudder_span;
  m.rudder_area_m2 = rudder_area;
  m.num_sections = static_cast<std::int32_t>(g.sections.size());
  m.points_per_section = g.sections.empty() ? 0 : static_cast<std::int32_t>(g.sections[0].points.size());
  for (const Section& s : g.sections) {
    m.section_x_m.push_back(s.x);
    std::vector<double> y, z;
    for (const Offset& o : s.points) {
      y.push_back(o.y);
      z.push_back(o.z);
    }
    m.half_breadth_m.push_back(std::move(y));
    m.height_m.push_back(std::move(z));
  }
  return m;
}

// The message of a loaded ship (the rudder's size as the configuration sets it).
inline hull_geometry_t geometry_message(HullModel& model, const Config& c) {
  const HullGeometry& g = model.hydrostatics().geometry();
  return to_message(g, model.hydrostatics().cg(), c.optional_number("rudder.span_m").value_or(g.rudder.span),
                    c.optional_number("rudder.area_m2").value_or(g.rudder.area), 0);
}

// False for a message no mesh can be built from (fewer than 2 sections or 2 points, non-finite).
inline bool from_message(const hull_geometry_t& m, HullGeometry& g, Eigen::Vector3d& cg) {
  if (m.num_sections < 2 || m.points_per_section < 2) return false;
  HullGeometry out;
  out.name = m.hull_name;
  out.rudder.x = m.rudder_x_m;
  out.rudder.z = m.rudder_z_m;
  out.rudder.span = m.rudder_span_m;
  out.rudder.area = m.rudder_area_m2;
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(m.cg_m[i])) return false;
    cg[i] = m.cg_m[i];
  }
  for (std::size_t i = 0; i < static_cast<std::size_t>(m.num_sections); ++i) {
    Section s;
    s.x = m.section_x_m[i];
    if (!std::isfinite(s.x)) return false;
    for (std::size_t j = 0; j < static_cast<std::size_t>(m.points_per_section); ++j) {
      const Offset o{m.half_breadth_m[i][j], m.height_m[i][j]};
      if (!std::isfinite(o.y) || !std::isfinite(o.z)) return false;
      s.points.push_back(o);
    }
    out.sections.push_back(std::move(s));
  }
  g = std::move(out);
  return true;
}

}  // namespace shipsim::hull
