// The ship as hull_forces owns it: geometry, loading, mass properties, added mass, damping,
// manoeuvring, rudder and propulsion, and the total external force on a batch of states.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "shipsim/config.hpp"
#include "shipsim/froude_krylov.hpp"
#include "shipsim/hull_properties.hpp"
#include "shipsim/hydrostatics.hpp"
#include "shipsim/manoeuvring.hpp"
#include "shipsim/ship_state.hpp"
#include "shipsim/wave_field.hpp"

namespace shipsim::hull {

enum Term { kHydrostatic = 0, kFroudeKrylov, kGravity, kDamping, kManoeuvring, kRudder,
            kPropulsion, kNumTerms };
const std::array<std::string, kNumTerms>& term_names();
using Breakdown = std::array<Vector6, kNumTerms>;

class HullModel {
 public:
  // Loads the ship of the scenario (throws ConfigError for a bad hull or loading condition).
  explicit HullModel(const Config& config);

  void set_wave_field(const wave::WaveField& field) { field_ = field; }
  const wave::WaveField& wave_field() const { return field_; }
  const HullProperties& properties() const { return props_; }
  Hydrostatics& hydrostatics() { return *hydro_; }

  // Total external force and moment (body axes, about G) at time t and state y; everything but
  // the rigid-body and added-mass inertia. `breakdown`, if given, receives each term.
  Vector6 force(double t, const StateVector& y, Breakdown* breakdown = nullptr);

 private:
  std::unique_ptr<Hydrostatics> hydro_;
  PressureIntegrator pressure_;
  wave::WaveField field_;
  HullProperties props_;
  ClarkeDerivatives clarke_;
  CrossFlow cross_flow_;
  Rudder rudder_;
  double b33_ = 0, b44_ = 0, b44q_ = 0, b55_ = 0;  // damping coefficients
  double resistance_factor_ = 0;  // (1/2) rho S C_T
  double thrust_ = 0;             // constant thrust that holds the service speed
};

}  // namespace shipsim::hull
