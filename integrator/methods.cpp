#include "shipsim/explicit_rk.hpp"
#include "shipsim/integrator.hpp"

namespace shipsim::ode {

const std::vector<std::string>& method_names() {
  static const std::vector<std::string> names = {"rk4", "merson", "higham-hall", "dopri5"};
  return names;
}

std::unique_ptr<Integrator> make_integrator(const std::string& name) {
  const ButcherTableau* t = find_tableau(name);
  if (t && t->explicit_method() && t->method == name) {
    return std::make_unique<ExplicitRungeKutta>(*t);
  }
  return nullptr;
}

}  // namespace shipsim::ode
