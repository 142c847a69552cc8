// Hairer's starting step (dopri5.f HINIT; Hairer-Norsett-Wanner I, II.4) for a method of order p:
// one default that suits problems whose time scales differ by 1e15 (ROBER). Its two evaluations of
// f go straight to the problem and are not in any integrator's statistics.
#pragma once

#include "shipsim/ode_problem.hpp"

namespace shipsim::ode {

double initial_step(Problem& p, double t0, const Vec& y0, double t_end, int order, double rtol,
                    double atol);

}  // namespace shipsim::ode
