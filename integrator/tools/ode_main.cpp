// shipsim-ode: integrates one standard test problem (test_problems.hpp) with one method of the
// registry, through the Integrator API only, and prints the end state, the statistics and the error
// against the exact or reference end value:
//   shipsim-ode --problem P --method M (--h H | --rtol R [--atol A]) [--t-end T] [--json]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

#include "shipsim/cli.hpp"
#include "shipsim/initial_step.hpp"
#include "shipsim/integrator.hpp"
#include "shipsim/json_writer.hpp"
#include "shipsim/method_registry.hpp"
#include "shipsim/sundials_integrator.hpp"
#include "test_problems.hpp"

namespace {

using namespace shipsim;
using namespace shipsim::ode;

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::string allowed_methods() {
  std::string s = joined(method_names());
  for (const auto& p : method_prefixes()) s += ", " + p.prefix + p.placeholder;
  return s;
}


std::optional<double> opt(const boost::program_options::variables_map& vm, const char* key) {
  if (!vm.count(key)) return std::nullopt;
  return vm[key].as<double>();
}

}  // namespace

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  const std::string prog = "shipsim-ode";
  std::string problem_name, method;
  po::options_description own("shipsim-ode options");
  own.add_options()
      ("problem", po::value<std::string>(&problem_name), ("test problem: " + joined(problem_names())).c_str())
      ("method", po::value<std::string>(&method), ("integration method: " + allowed_methods()).c_str())
      ("h", po::value<double>(), "fixed step size [s] (exclusive with --rtol)")
      ("rtol", po::value<double>(), "adaptive: relative tolerance (exclusive with --h)")
      ("atol", po::value<double>(), "adaptive: absolute tolerance (default: = rtol)")
      ("h0", po::value<double>(), "adaptive: initial step (default: Hairer's estimate for the method's order)")
      ("t-end", po::value<double>(), "end time (default: the problem's standard one)")
      ("lambda", po::value<double>(), "linear, prothero-robinson, stiffness-pulse: lambda (default -1, -1000; the stiff plateau, -1e4)")
      ("mu", po::value<double>(), "vdpol: mu (default 1000)")
      ("roll-m0", po::value<double>(), "ship-roll: excitation moment amplitude [N m]")
      ("roll-omega", po::value<double>(), "ship-roll: excitation frequency [rad/s] (default: natural)")
      ("roll-phi0", po::value<double>(), "ship-roll: initial heel [rad]")
      ("roll-p0", po::value<double>(), "ship-roll: initial roll rate [rad/s]")
      ("roll-phi-v", po::value<double>(), "ship-roll: angle of vanishing stability [rad] (default 1.2)")
      ("roll-zeta", po::value<double>(), "ship-roll: linear damping ratio (default 0.03)")
      ("roll-b2", po::value<double>(), "ship-roll: quadratic damping [N m s^2] (default 1e6)")
      ("stiffness-test", po::value<std::string>()->default_value("paper"),
       "eigenvalue test: paper (the stage quotient, eq. 43) or robust (confirmed by a directional derivative)")
      ("json", "print JSON");
  const std::string purpose =
      "Integrates a standard ODE test problem and reports accuracy and cost.\n"
      "ARKODE tables for --method arkode:<table>: " + joined(arkode_table_names());
  auto cl = parse_command_line(argc, argv, prog, purpose, own, false, true, {}, false);
  const auto& vm = cl.vm;
  return guarded_main(prog, [&]() -> int {
    // Every mistake is one line naming the option and what is allowed (exit 2).
    if (problem_name.empty()) throw ConfigError("--problem is required (allowed: " + joined(problem_names()) + ")");
    if (method.empty()) throw ConfigError("--method is required (allowed: " + allowed_methods() + ")");
    ProblemOptions popts;
    popts.lambda = opt(vm, "lambda");
    popts.mu = opt(vm, "mu");
    popts.roll_m0 = opt(vm, "roll-m0");
    popts.roll_omega = opt(vm, "roll-omega");
    popts.roll_phi0 = opt(vm, "roll-phi0");
    popts.roll_p0 = opt(vm, "roll-p0");
    popts.roll_phi_v = opt(vm, "roll-phi-v");
    popts.roll_zeta = opt(vm, "roll-zeta");
    popts.roll_b2 = opt(vm, "roll-b2");
    std::unique_ptr<TestProblem> problem;
    try {
      problem = make_problem(problem_name, popts);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(e.what());
    }
    if (!problem) {
      throw ConfigError("--problem '" + problem_name + "': unknown problem (allowed: " +
                        joined(problem_names()) + ")");
    }
    auto integ = make_integrator(method);
    if (!integ) {
      throw ConfigError("--method '" + method + "': unknown method (allowed: " + allowed_methods() + ")");
    }
    const std::string test = vm["stiffness-test"].as<std::string>();
    if (test != "paper" && test != "robust") {
      throw ConfigError("--stiffness-test '" + test + "': allowed paper, robust");
    }
    SolverOptions solver;
    solver.stiffness_test = test == "robust" ? SolverOptions::StiffnessTest::kRobust
                                             : SolverOptions::StiffnessTest::kPaper;
    integ->set_options(solver);
    const bool fixed = vm.count("h") > 0, adaptive = vm.count("rtol") > 0;
    if (fixed == adaptive) {
      throw ConfigError(std::string(fixed ? "--h and --rtol were both given" : "neither --h nor --rtol was given") +
                        ": give --h H (fixed step) or --rtol R [--atol A] (adaptive)");
    }
    if (vm.count("atol") && !adaptive) throw ConfigError("--atol needs --rtol (adaptive mode)");
    if (vm.count("h0") && !adaptive) throw ConfigError("--h0 needs --rtol (adaptive mode)");
    const double t0 = problem->t0();
    const double t_end = vm.count("t-end") ? vm["t-end"].as<double>() : problem->t_end();
    if (!(t_end > t0) || !std::isfinite(t_end)) {
      throw ConfigError("--t-end = " + num(t_end) + ": expected a time > " + num(t0));
    }
    if (fixed) {
      const double h = vm["h"].as<double>();
      if (!(h > 0) || !std::isfinite(h)) throw ConfigError("--h = " + num(h) + ": expected a step size > 0");
      if (!integ->supports_fixed_step()) {
        throw ConfigError("--h: " + method + " chooses its own steps (adaptive only: use --rtol)");
      }
      const double steps = (t_end - t0) / h;
      if (std::abs(steps - std::round(steps)) > 1e-6 * std::max(1.0, steps)) {
        throw ConfigError("--h = " + num(h) + ": the interval " + num(t_end - t0) +
                          " is not a whole number of steps");
      }
      integ->set_fixed_step(h);
    } else {
      const double rtol = vm["rtol"].as<double>();
      const double atol = vm.count("atol") ? vm["atol"].as<double>() : rtol;
      const double h0 = vm.count("h0") ? vm["h0"].as<double>()
                                       : initial_step(*problem, t0, problem->initial_state(), t_end,
                                                      integ->order(), rtol, atol);
      if (!(rtol > 0) || !std::isfinite(rtol)) {
        throw ConfigError("--rtol = " + num(rtol) + ": expected a relative tolerance > 0");
      }
      if (!(atol > 0) || !std::isfinite(atol)) {
        throw ConfigError("--atol = " + num(atol) + ": expected an absolute tolerance > 0");
      }
      if (!(h0 > 0) || !std::isfinite(h0)) throw ConfigError("--h0 = " + num(h0) + ": expected a step > 0");
      if (!integ->supports_error_estimation()) {
        throw ConfigError("--rtol: " + method + " has no error estimate (fixed step only: use --h)");
      }
      integ->set_adaptive(rtol, atol, h0);
    }
    if (cl.check_only) return 0;

    const auto start = std::chrono::steady_clock::now();
    integ->initialize(*problem, t0, problem->initial_state());
    integ->advance_to(t_end);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    const Vec& y = integ->state();
    const auto ref = problem->reference(t_end);
    const double error = ref ? (y - *ref).cwiseAbs().maxCoeff() : std::nan("");
    const Statistics& s = integ->stats();
    // Stiffness: test (a), the dominant-eigenvalue estimate, counts flagged steps; test (b), the
    // second error estimate, has its own detection flag.
    const bool stiff = s.stiff_eigen_steps > 0 || s.stiff_beta_detected;
    double stiff_t = s.stiff_eigen_steps > 0 ? s.stiff_eigen_first_t : std::nan("");
    if (s.stiff_beta_detected && !(stiff_t <= s.stiff_beta_first_t)) stiff_t = s.stiff_beta_first_t;
    const double rate = s.mean_convergence_rate();

    if (vm.count("json")) {
      JsonWriter j(std::cout);
      j.begin_object();
      j.key("problem").value(problem->name());
      j.key("method").value(integ->name());
      j.key("mode").value(fixed ? "fixed" : "adaptive");
      j.key("t").value(integ->time());
      j.key("y").array(y.data(), static_cast<size_t>(y.size()));
      j.key("stats").begin_object();
      j.key("steps").value(s.steps);
      j.key("rejected_steps").value(s.rejected_steps);
      j.key("f_evals").value(s.f_evals);
      j.key("rhs_calls").value(s.rhs_calls);
      j.key("jacobian_evals").value(s.jacobian_evals);
      j.key("lu_decompositions").value(s.lu_decompositions);
      j.key("newton_iterations").value(s.newton_iterations);
      j.key("stiff_detected").value(stiff);
      j.key("stiff_first_t");
      if (stiff && std::isfinite(stiff_t)) j.value(stiff_t); else j.null();
      j.key("eigen_steps").value(s.stiff_eigen_steps);
      j.key("eigen_unconfirmed").value(s.stiff_eigen_unconfirmed);
      j.key("confirmation_f_evals").value(s.confirmation_f_evals);
      j.key("max_h_lambda");
      if (s.last_h_lambda >= 0) j.value(s.max_h_lambda); else j.null();  // null: no estimate made
      j.key("mean_convergence_rate");
      if (rate >= 0) j.value(rate); else j.null();
      j.key("wall_s").value(wall);
      if (s.active_method >= 0) {
        // Method auto: every switch (time, direction, the test that triggered it).
        j.key("implicit_steps").value(s.implicit_steps);
        j.key("switches").value(s.switches);
        j.key("switch_log").begin_array();
        for (const auto& w : s.switch_log) {
          j.begin_object();
          j.key("t").value(w.t);
          j.key("to").value(w.to_implicit ? "implicit" : "explicit");
          j.key("test").value(to_string(w.reason));
          j.key("h_lambda").value(w.h_lambda);
          j.end_object();
        }
        j.end_array();
      }
      j.end_object();
      j.key("error");
      if (ref) j.value(error); else j.null();
      j.key("reference");
      if (ref) j.value(problem->reference_source()); else j.null();
      j.end_object();
      std::cout << "\n";
    } else {
      std::cout << problem->name() << " with " << integ->name() << " to t = " << integ->time() << "\n";
      std::cout.precision(17);
      std::cout << "y =";
      for (Eigen::Index i = 0; i < y.size(); ++i) std::cout << " " << y(i);
      std::cout.precision(6);
      std::cout << "\nsteps " << s.steps << ", rejected " << s.rejected_steps << ", f evaluations "
                << s.f_evals << ", Jacobians " << s.jacobian_evals << ", LU " << s.lu_decompositions
                << ", Newton iterations " << s.newton_iterations << ", " << wall << " s\n";
      if (ref) std::cout << "max |error| = " << error << " (" << problem->reference_source() << ")\n";
      if (s.active_method >= 0) {
        std::cout << s.switches << " switches, " << s.implicit_steps << " of " << s.steps
                  << " steps implicit\n";
        for (const auto& w : s.switch_log) {
          std::cout << "  t = " << w.t << ": to " << (w.to_implicit ? "implicit" : "explicit") << " ("
                    << to_string(w.reason) << ", h|lambda| = " << w.h_lambda << ")\n";
        }
      }
    }
    return 0;
  });
}
