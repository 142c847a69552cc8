#include "shipsim/method_registry.hpp"

namespace shipsim::ode {
namespace {

struct Registry {
  std::vector<MethodEntry> methods;
  std::vector<MethodPrefix> prefixes;
  std::vector<std::string> names;
  Registry() {
    register_explicit_methods(methods);
    register_implicit_methods(methods);
    register_rosenbrock_methods(methods);
    register_sundials_methods(methods, prefixes);
    register_auto_methods(methods, prefixes);  // last: its pairs name methods registered above
    for (const auto& m : methods) names.push_back(m.name);
  }
};

const Registry& registry() {
  static const Registry r;
  return r;
}

}  // namespace

const std::vector<MethodEntry>& method_registry() { return registry().methods; }
const std::vector<MethodPrefix>& method_prefixes() { return registry().prefixes; }
const std::vector<std::string>& method_names() { return registry().names; }

std::unique_ptr<Integrator> make_integrator(const std::string& name) {
  for (const auto& m : registry().methods) {
    if (m.name == name) return m.make();
  }
  for (const auto& p : registry().prefixes) {
    if (name.rfind(p.prefix, 0) == 0) return p.make(name.substr(p.prefix.size()));
  }
  return nullptr;
}

}  // namespace shipsim::ode
