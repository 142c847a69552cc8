// Every integration method by its stable name. Each family of steppers registers its methods in
// its own translation unit (explicit_rk.cpp, implicit_rk.cpp, rosenbrock.cpp, sundials.cpp, ...);
// make_integrator() and method_names() (shipsim/integrator.hpp) read this one list.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "shipsim/integrator.hpp"

namespace shipsim::ode {

struct MethodEntry {
  std::string name;         // stable kebab-case name, e.g. "radau-iia-3"
  std::string description;  // one line for --help and the docs
  std::function<std::unique_ptr<Integrator>()> make;
};

// A family of names under a prefix, e.g. "arkode:" + an ARKODE table name.
struct MethodPrefix {
  std::string prefix;
  std::string description;
  std::function<std::unique_ptr<Integrator>(const std::string& rest)> make;  // nullptr if unknown
  std::string placeholder;  // what follows the prefix, for listings: "<TABLE>"
};

// One registration function per family (defined next to its steppers).
void register_explicit_methods(std::vector<MethodEntry>& out);
void register_implicit_methods(std::vector<MethodEntry>& out);
void register_rosenbrock_methods(std::vector<MethodEntry>& out);
void register_sundials_methods(std::vector<MethodEntry>& out, std::vector<MethodPrefix>& prefixes);
void register_auto_methods(std::vector<MethodEntry>& out, std::vector<MethodPrefix>& prefixes);

const std::vector<MethodEntry>& method_registry();
const std::vector<MethodPrefix>& method_prefixes();

}  // namespace shipsim::ode
