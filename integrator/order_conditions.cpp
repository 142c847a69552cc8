#include "shipsim/order_conditions.hpp"

#include <cmath>
#include <functional>

#include <Eigen/LU>

namespace shipsim::ode {

const std::vector<RootedTree>& rooted_trees(int max_order) {
  static std::vector<RootedTree> trees;
  static int built = 0;
  if (built >= max_order) return trees;
  if (trees.empty()) trees.push_back({1, {}, 1.0, "t"});
  for (int n = 2; n <= max_order; ++n) {
    if (n <= built) continue;
    const size_t known = trees.size();
    // Every multiset (non-decreasing index list) of existing trees with total order n - 1.
    std::vector<int> pick;
    std::function<void(size_t, int)> extend = [&](size_t from, int left) {
      if (left == 0) {
        RootedTree t;
        t.order = n;
        t.children = pick;
        t.gamma = n;
        t.name.assign(1, '[');
        for (size_t k = 0; k < pick.size(); ++k) {
          const auto& c = trees[static_cast<size_t>(pick[k])];
          t.gamma *= c.gamma;
          if (k) t.name.push_back(',');
          t.name.append(c.name);
        }
        t.name.push_back(']');
        trees.push_back(t);
        return;
      }
      for (size_t i = from; i < known; ++i) {
        if (trees[i].order > left) continue;
        pick.push_back(static_cast<int>(i));
        extend(i, left - trees[i].order);
        pick.pop_back();
      }
    };
    extend(0, n - 1);
  }
  built = std::max(built, max_order);
  return trees;
}

namespace {

// Phi for every tree, by the vertex rule `combine` (children values -> vertex value).
OrderReport check(const std::function<Eigen::VectorXd(const RootedTree&,
                                                      const std::vector<Eigen::VectorXd>&)>& phi_of,
                  const Eigen::VectorXd& b, int max_order, double tol) {
  const auto& trees = rooted_trees(max_order);
  std::vector<Eigen::VectorXd> phi;
  OrderReport r;
  r.order = max_order;
  std::vector<double> worst(static_cast<size_t>(max_order + 1), 0.0);
  std::vector<std::string> worst_name(static_cast<size_t>(max_order + 1));
  for (const auto& t : trees) {
    if (t.order > max_order) break;
    phi.push_back(phi_of(t, phi));
    const double res = std::abs(b.dot(phi.back()) - 1.0 / t.gamma);
    auto& w = worst[static_cast<size_t>(t.order)];
    if (res > w) {
      w = res;
      worst_name[static_cast<size_t>(t.order)] = t.name;
    }
  }
  for (int p = 1; p <= max_order; ++p) {
    if (worst[static_cast<size_t>(p)] > tol) {
      r.order = p - 1;
      break;
    }
  }
  for (int p = 1; p <= r.order; ++p) r.max_residual_ok = std::max(r.max_residual_ok, worst[static_cast<size_t>(p)]);
  if (r.order < max_order) {
    r.max_residual_next = worst[static_cast<size_t>(r.order + 1)];
    r.worst_next_tree = worst_name[static_cast<size_t>(r.order + 1)];
  }
  return r;
}

}  // namespace

OrderReport check_rk_order(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, int max_order,
                           double tol) {
  const auto s = b.size();
  return check(
      [&](const RootedTree& t, const std::vector<Eigen::VectorXd>& phi) {
        Eigen::VectorXd v = Eigen::VectorXd::Ones(s);
        for (int c : t.children) v = v.cwiseProduct(A * phi[static_cast<size_t>(c)]);
        return v;
      },
      b, max_order, tol);
}

OrderReport check_rosenbrock_order(const Eigen::MatrixXd& a, const Eigen::MatrixXd& C,
                                   const Eigen::VectorXd& m, double gamma, int max_order,
                                   double tol) {
  const auto s = m.size();
  Eigen::MatrixXd Ginv = -C;
  Ginv.diagonal().array() += 1.0 / gamma;
  const Eigen::MatrixXd G = Ginv.inverse();
  const Eigen::MatrixXd alpha = a * G;
  const Eigen::MatrixXd beta = alpha + G;
  const Eigen::VectorXd b = G.transpose() * m;
  return check(
      [&](const RootedTree& t, const std::vector<Eigen::VectorXd>& phi) {
        Eigen::VectorXd v = Eigen::VectorXd::Ones(s);
        if (t.children.size() == 1) return Eigen::VectorXd(beta * phi[static_cast<size_t>(t.children[0])]);
        for (int c : t.children) v = v.cwiseProduct(alpha * phi[static_cast<size_t>(c)]);
        return v;
      },
      b, max_order, tol);
}

}  // namespace shipsim::ode
