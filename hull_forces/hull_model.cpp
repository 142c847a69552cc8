#include "shipsim/hull_model.hpp"

#include <cmath>

#include "shipsim/strip_theory.hpp"

namespace shipsim::hull {
namespace {
constexpr double kRho = wave::kWaterDensity;

HullGeometry geometry_from(const Config& c) {
  return load_hull(c.str("ship.hull"), c.path("ship.hull").parent_path(),
                   static_cast<int>(c.integer("ship.stations")),
                   static_cast<int>(c.integer("ship.points_per_side")));
}

LoadingCondition loading_from(const Config& c, const HullGeometry& g) {
  LoadingCondition lc;
  lc.draft = c.optional_number("ship.draft_m").value_or(g.design_draft);
  lc.kg = c.optional_number("ship.kg_m").value_or(g.kg);
  lc.lcg = c.optional_number("ship.lcg_m");
  lc.kxx_over_b = c.optional_number("ship.kxx_over_b").value_or(g.kxx_over_b);
  lc.kyy_over_l = c.optional_number("ship.kyy_over_l").value_or(g.kyy_over_l);
  lc.kzz_over_l = c.optional_number("ship.kzz_over_l").value_or(g.kzz_over_l);
  if (lc.draft >= g.depth) c.fail("ship.draft_m", "must be below the depth " +
                                  std::to_string(g.depth) + " m of " + g.source);
  return lc;
}
}  // namespace

const std::array<std::string, kNumTerms>& term_names() {
  static const std::array<std::string, kNumTerms> n = {
      "hydrostatic", "froude_krylov", "gravity", "damping", "manoeuvring", "rudder", "propulsion"};
  return n;
}

HullModel::HullModel(const Config& c)
    : hydro_(std::make_unique<Hydrostatics>(geometry_from(c), loading_from(c, geometry_from(c)))),
      pressure_(hydro_->mesh()) {
  const HullGeometry& g = hydro_->geometry();
  const LoadingCondition& lc = hydro_->loading();
  const Equilibrium eq = hydro_->equilibrium();
  const Particulars part = hydro_->particulars();
  if (part.gm_m <= 0) {
    c.fail("ship.kg_m", "the ship is unstable at this loading (GM = " +
                            std::to_string(part.gm_m) + " m); lower KG");
  }
  const double mass = hydro_->mass();
  const Eigen::Vector3d cg = hydro_->cg();

  props_.hull_name = g.name;
  props_.lpp = g.lpp;
  props_.beam = g.beam;
  props_.depth = g.depth;
  props_.draft = part.draft_m;
  props_.displacement = part.displacement_m3;
  props_.mass = mass;
  props_.gm = part.gm_m;
  props_.inertia = hydro_->inertia();
  props_.added_mass = strip_added_mass(g, lc.draft, cg.x(), cg.z(), mass);
  props_.equilibrium_z = eq.z;
  props_.equilibrium_theta = eq.theta;
  props_.service_speed = c.number("initial.speed_mps");
  props_.rudder_time_constant = c.number("rudder.time_constant_s");
  props_.rudder_max_angle = deg2rad(c.number("rudder.max_angle_deg"));
  props_.rudder_max_rate = deg2rad(c.number("rudder.max_rate_degps"));
  props_.num_sections = hydro_->mesh().num_sections;
  props_.num_panels = static_cast<int>(hydro_->mesh().triangles.size());

  // Linear damping as fractions of critical, from the restoring coefficients at equilibrium.
  const double g0 = wave::kGravity;
  const Matrix6 M = props_.rigid_body_mass() + props_.added_mass;
  const double c33 = kRho * g0 * part.waterplane_area_m2;
  const double c44 = mass * g0 * part.gm_m;
  const double c55 = mass * g0 * part.gml_m;
  b33_ = 2 * c.number("ship.heave_damping_ratio") * std::sqrt(M(2, 2) * c33);
  b44_ = 2 * c.number("ship.roll_damping_ratio") * std::sqrt(M(3, 3) * c44);
  b44q_ = c.number("ship.roll_damping_quadratic") * M(3, 3);
  b55_ = 2 * c.number("ship.pitch_damping_ratio") * std::sqrt(M(4, 4) * std::max(c55, 0.0));

  const double cb = part.displacement_m3 / (g.lpp * g.beam * part.draft_m);
  clarke_ = clarke_derivatives(g.lpp, g.beam, part.draft_m, cb);
  {
    std::vector<double> xs, ts;
    for (const auto& sec : g.sections) {
      xs.push_back(sec.x - cg.x());
      ts.push_back(section_at_draft(sec, lc.draft).draft);
    }
    cross_flow_ = make_cross_flow(xs, ts, c.number("ship.crossflow_drag_coefficient"));
  }

  rudder_.area = c.optional_number("rudder.area_m2").value_or(g.rudder.area);
  rudder_.span = c.optional_number("rudder.span_m").value_or(g.rudder.span);
  rudder_.x = g.rudder.x - cg.x();
  rudder_.z = cg.z() - g.rudder.z;
  if (rudder_.area > 0 && rudder_.span <= 0) c.fail("rudder.span_m", "must be > 0");

  // Propulsion: a constant thrust equal to the calm-water resistance at the service speed.
  PressureForce pf;
  Pose pose;
  pose.position = Eigen::Vector3d(0, 0, eq.z);
  pose.theta = eq.theta;
  static const wave::WaveField calm;
  pressure_.integrate(calm, 0.0, pose, pf);
  resistance_factor_ = 0.5 * kRho * pf.wetted_area * c.number("ship.resistance_coefficient");
  thrust_ = resistance_factor_ * props_.service_speed * props_.service_speed;
}

Vector6 HullModel::force(double t, const StateVector& y, Breakdown* breakdown) {
  Pose pose;
  pose.position = y.segment<3>(idx::x);
  pose.phi = y(idx::phi);
  pose.theta = y(idx::theta);
  pose.psi = y(idx::psi);
  PressureForce pf;
  pressure_.integrate(field_, t, pose, pf);
  const Eigen::Matrix3d R = body_to_earth(pose.phi, pose.theta, pose.psi);

  Breakdown b;
  b[kHydrostatic] << pf.static_force, pf.static_moment;
  b[kFroudeKrylov] << pf.wave_force, pf.wave_moment;
  b[kGravity] << R.transpose() * Eigen::Vector3d(0, 0, props_.mass * wave::kGravity),
      Eigen::Vector3d::Zero();

  // Relative velocity through the water (current in body axes).
  Vector6 nu_r = y.segment<6>(idx::nu);
  const Eigen::Vector3d current_earth(field_.current_speed * std::cos(field_.current_direction),
                                      field_.current_speed * std::sin(field_.current_direction),
                                      0.0);
  nu_r.head<3>() -= R.transpose() * current_earth;

  b[kDamping].setZero();
  b[kDamping](2) = -b33_ * nu_r(2);
  b[kDamping](3) = -b44_ * nu_r(3) - b44q_ * nu_r(3) * std::abs(nu_r(3));
  b[kDamping](4) = -b55_ * nu_r(4);
  b[kManoeuvring] = clarke_force(clarke_, props_.lpp, nu_r(0), nu_r(1), nu_r(5), kRho) +
                    cross_flow_force(cross_flow_, nu_r(1), nu_r(5), kRho);
  b[kRudder] = rudder_force(rudder_, nu_r, y(idx::delta), kRho);
  b[kPropulsion].setZero();
  b[kPropulsion](0) = thrust_ - resistance_factor_ * nu_r(0) * std::abs(nu_r(0));

  Vector6 total = Vector6::Zero();
  for (const auto& term : b) total += term;
  if (breakdown) *breakdown = b;
  return total;
}

}  // namespace shipsim::hull
