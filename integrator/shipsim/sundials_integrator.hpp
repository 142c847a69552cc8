// Integrators that wrap SUNDIALS 6.4 (CVODE and ARKODE), behind the same Integrator API as ours so
// they can serve as oracles and as production alternatives. make_integrator() knows "cvode-bdf",
// "cvode-adams" and "arkode:<ARKODE table name>"; the functions here are for tests and tools.
// SUNDIALS headers stay inside sundials.cpp.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "shipsim/butcher_tableau.hpp"
#include "shipsim/integrator.hpp"

namespace shipsim::ode {

// CVODE (variable order, variable step), BDF or Adams-Moulton, both with a Newton iteration on a
// dense matrix. Adaptive only.
std::unique_ptr<Integrator> make_cvode_integrator(bool bdf);

// ARKODE with one of its built-in tables by its ARKODE name, e.g. "ARKODE_DORMAND_PRINCE_7_4_5"
// (explicit: ERKStep) or "ARKODE_SDIRK_5_3_4" (diagonally implicit: ARKStep, dense Newton).
// nullptr if the name is unknown.
std::unique_ptr<Integrator> make_arkode_integrator(const std::string& table_name);
// Every built-in table name the installed ARKODE knows, explicit first; or only the explicit
// (ERKStep) or diagonally implicit (ARKStep) ones.
const std::vector<std::string>& arkode_table_names();
std::vector<std::string> arkode_table_names(bool implicit);

// ARKODE run with one of OUR tableaux (ERKStep if explicit, ARKStep if diagonally implicit; a fully
// implicit tableau throws std::invalid_argument). Named "arkode[<method>]". The tableau must
// outlive the integrator.
std::unique_ptr<Integrator> make_arkode_integrator(const ButcherTableau& tableau);
// Convenience for oracle tests: integrates p from (t0, y0) to t_end with that ARKODE stepper in
// fixed steps of h and returns the end state.
Vec arkode_fixed_step_solution(const ButcherTableau& tableau, Problem& p, double t0, const Vec& y0,
                               double h, double t_end);

}  // namespace shipsim::ode
