#include "shipsim/rosenbrock.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <array>
#include <cmath>

#include "shipsim/method_registry.hpp"

namespace shipsim::ode {

RosenbrockTableau with_exact_order3_weights(RosenbrockTableau r) {
  const int s = r.stages;
  Mat C = Mat::Zero(s, s), a = Mat::Zero(s, s);
  for (int i = 0; i < s; ++i)
    for (int j = 0; j < i; ++j) {
      C(i, j) = r.C(i, j);
      a(i, j) = r.A(i, j);
    }
  // Classical form (docs/references/integrators.md §1): Gamma^-1 = diag(1/gamma) - C, alpha = a Gamma, b = Gamma^T m.
  Mat gamma_inv = -C;
  gamma_inv.diagonal().array() += 1.0 / r.gamma;
  const Mat G = gamma_inv.inverse();
  const Mat alpha = a * G;
  Mat beta = alpha + G;  // strictly lower part used below
  beta.diagonal().setZero();
  for (int i = 0; i < s; ++i)
    for (int j = i + 1; j < s; ++j) beta(i, j) = 0;
  const Vec alpha_i = alpha.rowwise().sum(), beta_i = beta.rowwise().sum();
  // The conditions of orders 1 to 3 (Hairer-Wanner II, Table IV.7.1), linear in b.
  Mat M(4, s);
  Vec rhs(4);
  const double g = r.gamma;
  M.row(0).setOnes();
  rhs(0) = 1.0;
  M.row(1) = beta_i.transpose();
  rhs(1) = 0.5 - g;
  M.row(2) = alpha_i.array().square().matrix().transpose();
  rhs(2) = 1.0 / 3.0;
  M.row(3) = (beta * beta_i).transpose();
  rhs(3) = 1.0 / 6.0 - g + g * g;
  // They need not determine b (GRK4T's a4j = a3j make them rank 3): the smallest change of the
  // given weights that meets them.
  Vec b = G.transpose() * Eigen::Map<const Vec>(r.m.data(), s);
  b += M.completeOrthogonalDecomposition().solve(rhs - M * b);
  const Vec m = G.transpose().fullPivLu().solve(b);
  for (int i = 0; i < s; ++i) {
    r.m[static_cast<size_t>(i)] = m(i);
    r.alpha[static_cast<size_t>(i)] = alpha_i(i);
    r.d[static_cast<size_t>(i)] = G.row(i).sum();  // gamma_i = sum_{j<=i} gamma_ij
  }
  return r;
}

namespace {

std::vector<RosenbrockTableau> build() {
  std::vector<RosenbrockTableau> t;
  {  // Kaps-Rentrop GRK4T (Hairer-Wanner ROS4; docs/references/integrators.md §2.8.1): order 4(3), A(89.3 deg),
     // |R(inf)| = 0.454 -- the method the paper describes.
    RosenbrockTableau r{.method = "kaps-rentrop", .id = "GRK4T_4_4_3", .stages = 4, .order = 4,
                        .embedded_order = 3, .gamma = 0.231};
    const double a31 = 4.524708207373116, a32 = 4.163528788597648;
    r.a = {0, 0, 0, 0, 2.0, 0, 0, 0, a31, a32, 0, 0, a31, a32, 0, 0};
    r.c = {0, 0, 0, 0,
           -5.071675338776316, 0, 0, 0,
           6.020152728650786, 0.1597506846727117, 0, 0,
           -1.856343618686113, -8.505380858179826, -2.084075136023187, 0};
    r.m = {3.957503746640777, 4.624892388363313, 0.6174772638750108, 1.282612945269037};
    r.e = {2.302155402932996, 3.073634485392623, -0.8732808018045032, -1.282612945269037};
    r.alpha = {0, 0.462, 0.8802083333333334, 0.8802083333333334};
    r.d = {0.231, -0.03962966775244303, 0.5507789395789127, -0.05535098457052764};
    r.source = "Kaps & Rentrop 1979; Hairer & Wanner ros4.f GRK4T (docs/references/integrators.md §2.8.1)";
    t.push_back(r);
  }
  {  // The coefficients printed in the paper (eqs. 33-37). Internally consistent but third order:
     // the order-4 condition of tree [[t,t]] fails by -0.0145 (docs/references/integrators.md §3.2). No estimate.
    RosenbrockTableau r{.method = "kaps-rentrop-paper", .id = "YEAK_MAIMUN_KR_4_3_0", .stages = 4,
                        .order = 3, .embedded_order = 0, .gamma = 0.231};
    const double a31 = 6.345080376, a32 = 8.508038521;
    r.a = {0, 0, 0, 0, 2.0, 0, 0, 0, a31, a32, 0, 0, a31, a32, 0, 0};
    r.c = {0, 0, 0, 0,
           -5.071675325, 0, 0, 0,
           -0.1468358363, -16.17294805, 0, 0,
           -2.537290077, -32.42414949, -4.80617153, 0};
    r.m = {4.78507293, 7.506159769, 0.543508635, 0.489547912};
    r.alpha = {0.0, 0.462, 1.128542758, 1.128542758};
    const double g = 0.231;
    r.d = {g, -0.270629667 + g, 1.003223868 - 0.863004681 + g,
           0.777813216 - 0.772055131 - 0.256462119 + g};
    r.source = "Yeak & Maimun, eqs. 33-37 (docs/references/integrators.md §3.2); m, alpha_i, gamma_i re-solved to "
               "16 digits from the printed a, c";
    // The 10 printed digits leave the conditions of orders 1-3 unmet by up to 2e-8, a floor of
    // ~3e-10 in the global error (Prothero-Robinson, T = 10). Re-solved from the printed a and c
    // the weights change by ~1e-8 and the method is exactly third order.
    t.push_back(with_exact_order3_weights(r));
  }
  return t;
}

}  // namespace

const std::vector<RosenbrockTableau>& rosenbrock_tableaux() {
  static const std::vector<RosenbrockTableau> t = build();
  return t;
}

const RosenbrockTableau* find_rosenbrock(const std::string& method) {
  for (const auto& r : rosenbrock_tableaux())
    if (r.method == method || r.id == method) return &r;
  return nullptr;
}

void Rosenbrock::do_initialize(int n) {
  JacobianIntegrator::do_initialize(n);
  U_.setZero(n, tab_.stages);
  f0_.setZero(n);
  arg_.setZero(n);
  prev_arg_.setZero(n);
  fi_.setZero(n);
  rhs_.setZero(n);
  W_.setZero(n, n);
}

bool Rosenbrock::do_step(double t, const Vec& y, double h, Vec& y_new, Vec& err) {
  eval(1, &t, y, f0_);
  compute_jacobian(t, y, f0_, true);
  W_ = -J_;
  W_.diagonal().array() += 1.0 / (h * tab_.gamma);
  lu_.compute(W_);
  ++stats_.lu_decompositions;
  const int s = tab_.stages;
  for (int i = 0; i < s; ++i) {
    arg_ = y;
    for (int j = 0; j < i; ++j) {
      if (tab_.A(i, j) != 0.0) arg_.noalias() += tab_.A(i, j) * U_.col(j);
    }
    if (i == 0) {
      fi_ = f0_;
    } else if (!(i > 1 && arg_ == prev_arg_ &&
                 tab_.alpha[static_cast<size_t>(i)] == tab_.alpha[static_cast<size_t>(i - 1)])) {
      const double ti = t + tab_.alpha[static_cast<size_t>(i)] * h;
      eval(1, &ti, arg_, fi_);  // GRK4T: stage 4 shares stage 3's argument, so 3 evaluations
    }
    prev_arg_ = arg_;
    rhs_ = fi_ + (tab_.d[static_cast<size_t>(i)] * h) * ft_;
    for (int j = 0; j < i; ++j) {
      if (tab_.C(i, j) != 0.0) rhs_.noalias() += (tab_.C(i, j) / h) * U_.col(j);
    }
    U_.col(i) = lu_.solve(rhs_);
  }
  y_new = y;
  for (int i = 0; i < s; ++i) y_new.noalias() += tab_.m[static_cast<size_t>(i)] * U_.col(i);
  if (tab_.embedded_order > 0) {
    err.setZero();
    for (int i = 0; i < s; ++i) err.noalias() += tab_.e[static_cast<size_t>(i)] * U_.col(i);
  } else {
    report_no_error_estimate();
  }
  if (options().stiffness_detection) report_h_lambda(h * dominant_eigenvalue());
  return y_new.allFinite();
}

namespace {
// Scraton's y1 weights on z0..z3, repaired. The printed 10 digits leave R(z) - e^z = 5.7e-11 z +
// 3.4e-11 z^2 + ... (docs/references/integrators.md §3.3): a consistency defect, a floor of ~4e-11 in the global
// error. On y' = lambda y each z_i is a power series in z = h lambda that does not depend on the
// weights, so R(z) = 1 + sum w_i Z_i(z) is linear in w: the smallest change of the printed w that
// makes the z, z^2, z^3 terms exact (orders 1 and 2 have one tree each, so this makes them exact on
// every problem; the remaining order-3 tree's residual ~1e-10 enters only at O(h^3)).
std::array<double, 4> scraton_weights() {
  constexpr double g = 0.55;
  using S = std::array<double, 4>;  // coefficients of z^0..z^3
  auto add = [](const S& x, double a, const S& y) {
    S r{};
    for (size_t k = 0; k < 4; ++k) r[k] = x[k] + a * y[k];
    return r;
  };
  auto times_z = [](const S& x) { return S{0, x[0], x[1], x[2]}; };
  auto over_w = [](const S& x) {  // x / (1 - g z)
    S r{};
    for (size_t k = 0; k < 4; ++k)
      for (size_t j = 0; j <= k; ++j) r[k] += x[j] * std::pow(g, static_cast<double>(k - j));
    return r;
  };
  const S one{1, 0, 0, 0};
  const S z0 = over_w(times_z(one));
  const S z1 = over_w(z0);
  const S y2 = add(add(one, 1.0490950708, z0), -0.1857285894, z1);
  const S z2 = over_w(add(z1, -1.1601352857, times_z(y2)));
  const S y3 = add(add(add(one, 0.5286554427, z0), -0.1943049474, z1), -0.3114735159, z2);
  const S z3 = over_w(add(add(z2, 0.6876300395, times_z(y2)), 1.0701819460, times_z(y3)));
  Eigen::Matrix<double, 3, 4> P;
  for (int k = 1; k <= 3; ++k) {
    const auto K = static_cast<size_t>(k);
    P.row(k - 1) << z0[K], z1[K], z2[K], z3[K];
  }
  Eigen::Vector4d w(1.0460771164, -0.9233005966, -0.4975710601, 0.4991903534);
  const Eigen::Vector3d target(1.0, 0.5, 1.0 / 6.0);
  const Eigen::Vector3d defect = target - P * w;
  w += P.transpose() * (P * P.transpose()).inverse() * defect;
  return {w(0), w(1), w(2), w(3)};
}
}  // namespace

void Scraton::do_initialize(int n) {
  static const std::array<double, 4> weights = scraton_weights();
  w_ = weights;
  JacobianIntegrator::do_initialize(n);
  W_.setZero(n + 1, n + 1);
  for (Vec* v : {&x0_, &z0_, &z1_, &z2_, &z3_, &x2_, &x3_, &x1_, &f0_, &f2_, &f3_, &e_, &tmp_}) {
    v->setZero(n + 1);
  }
  fy_.setZero(n);
  ya_.setZero(n);
}

void Scraton::f_hat(const Vec& x, Vec& out) {
  const auto n = x.size() - 1;
  const double tx = x(n);
  ya_ = x.head(n);
  eval(1, &tx, ya_, fy_);
  out.head(n) = fy_;
  out(n) = 1.0;
}

bool Scraton::do_step(double t, const Vec& y, double h, Vec& y_new, Vec& err) {
  const auto n = y.size();
  x0_.head(n) = y;
  x0_(n) = t;
  f_hat(x0_, f0_);
  fy_ = f0_.head(n);  // a named vector: binding the block to const Vec& would allocate
  compute_jacobian(t, y, fy_, true);
  // W = I - 0.55 h K for the extended Jacobian K = [[J, df/dt], [0, 0]].
  W_.setZero();
  W_.topLeftCorner(n, n) = -0.55 * h * J_;
  W_.topRightCorner(n, 1) = -0.55 * h * ft_;
  W_.diagonal().array() += 1.0;
  lu_.compute(W_);
  ++stats_.lu_decompositions;
  // Paper eq. 31.
  tmp_ = h * f0_;
  z0_ = lu_.solve(tmp_);
  z1_ = lu_.solve(z0_);
  x2_ = x0_ + 1.0490950708 * z0_ - 0.1857285894 * z1_;
  f_hat(x2_, f2_);
  tmp_ = z1_ - 1.1601352857 * h * f2_;
  z2_ = lu_.solve(tmp_);
  x3_ = x0_ + 0.5286554427 * z0_ - 0.1943049474 * z1_ - 0.3114735159 * z2_;
  f_hat(x3_, f3_);
  tmp_ = z2_ + 0.6876300395 * h * f2_ + 1.0701819460 * h * f3_;
  z3_ = lu_.solve(tmp_);
  x1_ = x0_ + w_[0] * z0_ + w_[1] * z1_ + w_[2] * z2_ + w_[3] * z3_;  // repaired weights
  // Paper eq. 32, filtered.
  e_ = -0.1195847349 * (x1_ - x0_) + 0.0148758403 * h * f0_ + 0.0408237989 * h * f2_ +
       0.0638850956 * h * f3_;
  z0_ = lu_.solve(e_);
  y_new = x1_.head(n);  // the time component is t + h up to the 10-digit coefficients: use the grid
  err = z0_.head(n);
  if (options().stiffness_detection) report_h_lambda(h * dominant_eigenvalue());
  return y_new.allFinite();
}

void register_rosenbrock_methods(std::vector<MethodEntry>& out) {
  for (const auto& r : rosenbrock_tableaux()) {
    const RosenbrockTableau* p = &r;
    out.push_back({r.method, r.id + ": " + r.source, [p] { return std::make_unique<Rosenbrock>(*p); }});
  }
  out.push_back({"scraton", "SCRATON_A1_3_3: Scraton 1989, paper eqs. 31-32 (docs/references/integrators.md §2.7)",
                 [] { return std::make_unique<Scraton>(); }});
}

}  // namespace shipsim::ode
