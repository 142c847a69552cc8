// Order conditions over rooted trees (Butcher), checked on every coefficient set of the registry:
// for a tree t, the elementary weight b^T Phi(t) must equal 1 / gamma(t) up to the method's order.
// Runge-Kutta: Phi(leaf) = 1, Phi([t1..tm]) = prod_k A Phi(t_k). Rosenbrock (classical form
// alpha, Gamma, b): beta = alpha + Gamma at vertices with one son, alpha at vertices with more
// (docs/references/integrators.md §1).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace shipsim::ode {

struct RootedTree {
  int order = 1;
  std::vector<int> children;  // indices into the tree list, non-decreasing
  double gamma = 1;           // density
  std::string name;           // "t", "[t]", "[t,[t]]", ...
};

// All rooted trees up to `max_order` (1, 1, 2, 4, 9, 20 of orders 1..6), ordered by order.
const std::vector<RootedTree>& rooted_trees(int max_order);

struct OrderReport {
  int order = 0;                 // largest p with every tree of order <= p satisfied
  double max_residual_ok = 0;    // worst residual among the trees of order <= p
  double max_residual_next = 0;  // worst residual at order p + 1 (0 if not computed)
  std::string worst_next_tree;
};

// Runge-Kutta tableau (A, b) with abscissae implied by the row sums.
OrderReport check_rk_order(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, int max_order,
                           double tol = 1e-12);
// Rosenbrock method in the u-form of the paper (a, C, m, gamma_ii = gamma): converted to the
// classical form (Gamma = (diag(1/gamma) - C)^-1, alpha = a Gamma, b = Gamma^T m).
OrderReport check_rosenbrock_order(const Eigen::MatrixXd& a, const Eigen::MatrixXd& C,
                                   const Eigen::VectorXd& m, double gamma, int max_order,
                                   double tol = 1e-12);

}  // namespace shipsim::ode
