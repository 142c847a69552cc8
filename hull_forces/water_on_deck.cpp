#include "shipsim/water_on_deck.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace shipsim::hull {

double weir_flow(double cd, double length, double head, double g) {
  if (!(head > 0)) return 0.0;
  return (2.0 / 3.0) * cd * length * std::sqrt(2 * g) * head * std::sqrt(head);
}

double orifice_flow(double cd, double area, double dh, double g) {
  constexpr double kBlend = 0.01;  // [m]
  const double h = std::abs(dh);
  // sqrt(h) at and above kBlend; below, sqrt(kBlend) s (1.5 - 0.5 s), s = h / kBlend: equal value
  // and slope at kBlend, slope 1.5 / sqrt(kBlend) at 0.
  const double s = h / kBlend;
  const double root = h >= kBlend ? std::sqrt(h) : std::sqrt(kBlend) * s * (1.5 - 0.5 * s);
  return std::copysign(cd * area * std::sqrt(2 * g) * root, dh);
}

WellWater well_water(double breadth, double length, double volume, double heel) {
  WellWater w;
  if (!(volume > 0) || !(breadth > 0) || !(length > 0)) return w;
  const double b = breadth;
  const double h0 = volume / (length * b);
  // Beyond 80 deg the heeled-deck picture has lost its meaning (the run ends at the capsize
  // limit); tan stays finite.
  const double limit = 80.0 * 3.14159265358979323846 / 180.0;
  const double t = std::tan(std::clamp(wrap_angle(heel), -limit, limit));
  if (std::abs(t) <= 2 * h0 / b) {
    // Trapezoid: depth h0 + y t across the well (6.3).
    w.y = b * b * t / (12 * h0);
    w.z = 0.5 * h0 + t * t * b * b / (24 * h0);
    w.depth_starboard = h0 + 0.5 * b * t;
    w.depth_port = h0 - 0.5 * b * t;
  } else {
    // Wedge against the low bulwark, width c (6.3).
    const double c = std::sqrt(2 * h0 * b / std::abs(t));
    const double side = t > 0 ? 1.0 : -1.0;
    w.y = side * (0.5 * b - c / 3);
    w.z = c * std::abs(t) / 3;
    (t > 0 ? w.depth_starboard : w.depth_port) = c * std::abs(t);
  }
  return w;
}

WaterOnDeck::WaterOnDeck(const HullGeometry& g, const Eigen::Vector3d& cg, double rho)
    : rho_(rho), cg_(cg) {
  const DeckFittings& d = g.deck;
  if (!d.has_bulwark() || g.sections.size() < 2) return;
  active_ = true;
  bulwark_ = d.bulwark_height;
  port_area_ = d.freeing_port_area;
  const double x_first = g.sections.front().x, x_last = g.sections.back().x;
  if (d.bulwark_x_fwd > d.bulwark_x_aft) {
    x0_ = d.bulwark_x_aft;
    x1_ = d.bulwark_x_fwd;
  } else {
    x0_ = x_first;
    x1_ = d.has_forecastle() ? x_last - d.forecastle_length : x_last;
  }
  length_ = x1_ - x0_;
  auto edge = [&](std::size_t i) {
    return i < g.deck_edge.size() ? g.deck_edge[i] : g.sections[i].points.back();
  };
  const double dx = length_ / kSamples;
  double sum_half = 0, sum_z = 0, sum_xh = 0;
  for (int k = 0; k < kSamples; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const double x = x0_ + (k + 0.5) * dx;
    std::size_t i = 1;
    while (i + 1 < g.sections.size() && g.sections[i].x < x) ++i;
    const double xa = g.sections[i - 1].x, xb = g.sections[i].x;
    const double f = std::clamp((x - xa) / (xb - xa), 0.0, 1.0);
    xs_[kk] = x;
    half_[kk] = std::lerp(edge(i - 1).y, edge(i).y, f);
    zs_[kk] = std::lerp(edge(i - 1).z, edge(i).z, f);
    sum_half += half_[kk];
    sum_z += zs_[kk];
    sum_xh += x * half_[kk];
  }
  breadth_ = 2 * sum_half / kSamples;
  deck_z_ = sum_z / kSamples;
  x_centre_ = sum_half > 0 ? sum_xh / sum_half : 0.5 * (x0_ + x1_);
}

WaterOnDeck::Result WaterOnDeck::evaluate(const wave::WaveField& sea, double t,
                                          const StateVector& y) const {
  Result r;
  if (!active_) return r;
  const Eigen::Vector3d pos = y.segment<3>(idx::x);
  const Eigen::Matrix3d R = body_to_earth(y(idx::phi), y(idx::theta), y(idx::psi));
  // The well holds at most its volume to the bulwark top: water beyond it is the sea over the
  // bulwark, which the pressure integration already counts on the deck. The inflow fades out over
  // the last 5 % (so the state cannot run past it) and the load uses the capped volume.
  const double capacity = length_ * breadth_ * bulwark_;
  const double volume = std::clamp(y(idx::deck_water), 0.0, capacity);
  const double room = std::clamp((capacity - y(idx::deck_water)) / (0.05 * capacity), 0.0, 1.0);
  // On a heeled deck the last water is a wedge whose depth grows as sqrt(V), so the ports' drain
  // would have an unbounded dV'/dV at V = 0 (a stiff mode for any explicit method and a Jacobian
  // that depends on the difference step). Below kDrainVolume the drain fades out smoothly
  // (s^2 (3 - 2 s), s = V / kDrainVolume: zero slope at V = 0, so the rate is C1 there), and
  // 0.1 m^3 (100 kg) left on deck weighs nothing that matters.
  const double s_drain = std::min(1.0, volume / kDrainVolume);
  const double drain = s_drain * s_drain * (3 - 2 * s_drain);
  const WellWater w = well_water(breadth_, length_, volume, y(idx::phi));
  const wave::Kinematics kin(sea);
  const double dx = length_ / kSamples;
  const double port_per_sample = port_area_ / kSamples;
  double v_sub = 0;
  Eigen::Vector3d moment_sub = Eigen::Vector3d::Zero();  // first moment of the submerged well
  for (int k = 0; k < kSamples; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    double sea_above[2] = {0, 0};  // starboard, port: sea surface over the deck edge [m]
    for (int s = 0; s < 2; ++s) {
      const double side = s == 0 ? 1.0 : -1.0;
      const Eigen::Vector3d body(xs_[kk] - cg_.x(), side * half_[kk], cg_.z() - zs_[kk]);
      const Eigen::Vector3d p = pos + R * body;
      const double above = kin.elevation(p.x(), p.y(), t) + p.z();  // NED z: up is -z
      const double inside = s == 0 ? w.depth_starboard : w.depth_port;
      // Over the bulwark top: in where the sea is above it, out where the water on deck is; both
      // at once (a submerged weir) is taken as the difference of the two free weirs.
      r.rate += room * weir_flow(kWeirCd, dx, above - bulwark_, g_) -
                weir_flow(kWeirCd, dx, inside - bulwark_, g_);
      // Freeing ports at deck level: an orifice between the water on deck and the sea outside
      // (a port partly out of the water is treated as submerged), with non-return flaps: out
      // only (6.2; the sea comes in over the bulwark top).
      r.rate += drain * std::min(0.0, orifice_flow(kOrificeCd, port_per_sample,
                                                   std::max(above, 0.0) - inside, g_));
      sea_above[s] = std::clamp(above, 0.0, bulwark_);
    }
    // The well's volume under the sea surface at this station (linear across the deck).
    const double b = 2 * half_[kk], a_s = sea_above[0], a_p = sea_above[1];
    const double mean = 0.5 * (a_s + a_p);
    if (mean > 0 && b > 0) {
      const double slope = (a_s - a_p) / b;
      const double vol = b * mean * dx;
      const double yc = slope * b * b / (12 * mean);
      const double zc = 0.5 * mean + slope * slope * b * b / (24 * mean);
      v_sub += vol;
      moment_sub += vol * Eigen::Vector3d(xs_[kk] - cg_.x(), yc, cg_.z() - (zs_[kk] + zc));
    }
  }
  const double rg = rho_ * g_;
  const Eigen::Vector3d down = R.transpose() * Eigen::Vector3d(0, 0, 1);  // earth down, body axes
  const Eigen::Vector3d centroid(x_centre_ - cg_.x(), w.y, cg_.z() - (deck_z_ + w.z));
  const Eigen::Vector3d weight = rg * volume * down;
  r.force.head<3>() = weight - rg * v_sub * down;
  r.force.tail<3>() = centroid.cross(weight) - moment_sub.cross(rg * down);
  return r;
}

}  // namespace shipsim::hull
