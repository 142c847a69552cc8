#include "test_problems.hpp"

#include <cmath>
#include <stdexcept>

namespace shipsim::ode {
namespace {

// A problem defined one state at a time; rhs() loops over the batch.
class PointwiseProblem : public TestProblem {
 public:
  void rhs(int n, const double* t, const Eigen::Ref<const Mat>& Y, Eigen::Ref<Mat> F) override {
    for (int i = 0; i < n; ++i) f(t[i], Y.col(i), F.col(i));
  }
  // df/dt: zero for the autonomous problems; the non-autonomous ones override it (or, like
  // stiffness-pulse, say they have none, leaving it to the integrator's difference).
  bool has_time_derivative() const override { return true; }
  void time_derivative(double, const Eigen::Ref<const Vec>&, Eigen::Ref<Vec> ft) override {
    ft.setZero();
  }

 protected:
  virtual void f(double t, const Eigen::Ref<const Vec>& y, Eigen::Ref<Vec> dy) const = 0;
};

Vec vec(std::initializer_list<double> v) {
  Vec r(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) r(i++) = x;
  return r;
}

// y' = lambda y, y(0) = 1: y = exp(lambda t).
class Linear final : public PointwiseProblem {
 public:
  explicit Linear(double lambda) : lambda_(lambda) {}
  std::string name() const override { return "linear"; }
  int size() const override { return 1; }
  Vec initial_state() const override { return vec({1.0}); }
  double t_end() const override { return 1.0; }
  std::optional<Vec> reference(double t) const override { return vec({std::exp(lambda_ * t)}); }
  std::string reference_source() const override { return "exact: exp(lambda t)"; }
  void jacobian(double, const Eigen::Ref<const Vec>&, Eigen::Ref<Mat> J) override { J(0, 0) = lambda_; }

 protected:
  void f(double, const Eigen::Ref<const Vec>& y, Eigen::Ref<Vec> dy) const override {
    dy(0) = lambda_ * y(0);
  }

 private:
  double lambda_;
};

// Prothero-Robinson: y' = lambda (y - sin t) + cos t, y(0) = 0: y = sin t for every lambda; with
// lambda << 0 it exposes order reduction of stiff methods.
class ProtheroRobinson final : public PointwiseProblem {
 public:
  explicit ProtheroRobinson(double lambda) : lambda_(lambda) {}
  std::string name() const override { return "prothero-robinson"; }
  int size() const override { return 1; }
  Vec initial_state() const override { return vec({0.0}); }
  double t_end() const override { return 10.0; }
  std::optional<Vec> reference(double t) const override { return vec({std::sin(t)}); }
  std::string reference_source() const override { return "exact: sin t"; }
  void jacobian(double, const Eigen::Ref<const Vec>&, Eigen::Ref<Mat> J) override { J(0, 0) = lambda_; }

 protected:
  void f(double t, const Eigen::Ref<const Vec>& y, Eigen::Ref<Vec> dy) const override {
    dy(0) = lambda_ * (y(0) - std::sin(t)) + std::cos(t);
  }

 public:
  void time_derivative(double t, const Eigen::Ref<const Vec>&, Eigen::Ref<Vec> ft) override {
    ft(0) = -lambda_ * std::cos(t) - std::sin(t);
  }

 private:
  double lambda_;
};

// Van der Pol, mu form (Test Set VDPOLM for mu = 1000): y1' = y2, y2' = mu (1 - y1^2) y2 - y1.
class VanDerPol final : public PointwiseProblem {
 public:
  explicit VanDerPol(double mu) : mu_(mu) {}
  std::string name() const override { return "vdpol"; }
  int size() const override { return 2; }
  Vec initial_state() const override { return vec({2.0, 0.0}); }
  double t_end() const override { return 2000.0; }
  std::optional<Vec> reference(double t) const override {
    // VDPOLM, RADAU at tol 1.1e-18 (docs/references/integrators.md §5).
    if (mu_ == 1000.0 && t == 2000.0) return vec({0.1706167732170469e1, -0.8928097010248125e-3});
    return std::nullopt;
  }
  std::string reference_source() const override {
    return "Test Set VDPOLM (mu = 1000, t = 2000), docs/references/integrators.md §5";
  }
  void jacobian(double, const Eigen::Ref<const Vec>& y, Eigen::Ref<Mat> J) override {
    J << 0.0, 1.0, -2.0 * mu_ * y(0) * y(1) - 1.0, mu_ * (1.0 - y(0) * y(0));
  }

 protected:
  void f(double, const Eigen::Ref<const Vec>& y, Eigen::Ref<Vec> dy) const override {
    dy(0) = y(1);
    dy(1) = mu_ * (1.0 - y(0) * y(0)) * y(1) - y(0);
  }

 private:
  double mu_;
};

// HIRES (Test Set hires.f): 8 species of a plant-physiology reaction scheme.
class Hires final : public PointwiseProblem {
 public:
  std::string name() const override { return "hires"; }
  int size() const override { return 8; }
  Vec initial_state() const override { return vec({1, 0, 0, 0, 0, 0, 0, 0.0057}); }
  double t_end() const override { return 321.8122; }
  std::optional<Vec> reference(double t) const override {
    if (t != 321.8122) return std::nullopt;
    return vec({0.7371312573325668e-3, 0.1442485726316185e-3, 0.5888729740967575e-4,
                0.1175651343283149e-2, 0.2386356198831331e-2, 0.6238968252742796e-2,
                0.2849998395185769e-2, 0.2850001604814231e-2});
  }
  std::string reference_source() const override {
    return "Test Set HIRES (RADAU5, tol 1.1e-18), docs/references/integrators.md §5";
  }
  void jacobian(double, const Eigen::Ref<const Vec>& y, Eigen::Ref<Mat> J) override {
    J.setZero();
    J(0, 0) = -1.71; J(0, 1) = 0.43; J(0, 2) = 8.32;
    J(1, 0) = 1.71; J(1, 1) = -8.75;
    J(2, 2) = -10.03; J(2, 3) = 0.43; J(2, 4) = 0.035;
    J(3, 1) = 8.32; J(3, 2) = 1.71; J(3, 3) = -1.12;
    J(4, 4) = -1.745; J(4, 5) = 0.43; J(4, 6) = 0.43;
    J(5, 3) = 0.69; J(5, 4) = 1.71; J(5, 5) = -280.0 * y(7) - 0.43; J(5, 6) = 0.69;
    J(5, 7) = -280.0 * y(5);
    J(6, 5) = 280.0 * y(7); J(6, 6) = -1.81; J(6, 7) = 280.0 * y(5);
    J.row(7) = -J.row(6);
  }

 protected:
  void f(double, const Eigen::Ref<const Vec>& y, Eigen::Ref<Vec> dy) const override {
    dy(0) = -1.71 * y(0) + 0.43 * y(1) + 8.32 * y(2) + 0.0007;
    dy(1) = 1.71 * y(0) - 8.75 * y(1);
    dy(2) = -10.03 * y(2) + 0.43 * y(3) + 0.035 * y(4);
    dy(3) = 8.32 * y(1) + 1.71 * y(2) - 1.12 * y(3);
    dy(4) = -1.745 * y(4) + 0.43 * (y(5) + y(6));
    dy(5) = -280.0 * y(5) * y(7) + 0.69 * y(3) + 1.71 * y(4) - 0.43 * y(5) + 0.69 * y(6);
    dy(6) = 280.0 * y(5) * y(7) - 1.81 * y(6);
    dy(7) = -dy(6);
  }
};

// OREGO (Test Set orego.f): the Oregonator, Belousov-Zhabotinskii reaction.
class Orego final : public PointwiseProblem {
 public:
  std::string name() const override { return "orego"; }
  int size() const override { return 3; }
  Vec initial_state() const override { return vec({1, 2, 3}); }
  double t_end() const override { return 360.0; }
  std::optional<Vec> reference(double t) const override {
    if (t != 360.0) return std::nullopt;
    return vec({0.1000814870318523e1, 0.1228178521549917e4, 0.1320554942846706e3});
  }
  std::string reference_source() const override {
    return "Test Set OREGO (RADAU, tol 1.1e-18), docs/references/integrators.md §5";
  }
  void jacobian(double, const Eigen::Ref<const Vec>& y, Eigen::Ref<Mat> J) override {
    J << s_ * (1.0 - 2.0 * q_ * y(0) - y(1)), s_ * (1.0 - y(0)), 0.0,
         -y(1) / s_, -(1.0 + y(0)) / s_, 1.0 / s_,
         w_, 0.0, -w_;
  }

 protected:
  void f(double, const Eigen::Ref<const Vec>& y, Eigen::Ref<Vec> dy) const override {
    dy(0) = s_ * (y(1) + y(0) * (1.0 - q_ * y(0) - y(1)));
    dy(1) = (y(2) - (1.0 + y(0)) * y(1)) / s_;
    dy(2) = w_ * (y(0) - y(2));
  }

 private:
  static constexpr double s_ = 77.27, q_ = 8.375e-6, w_ = 0.161;
};

// ROBER (Test Set rober.f): Robertson's autocatalytic reaction, stiff over 1e11 s.
class Rober final : public PointwiseProblem {
 public:
  std::string name() const override { return "rober"; }
  int size() const override { return 3; }
  Vec initial_state() const override { return vec({1, 0, 0}); }
  double t_end() const override { return 1e11; }
  std::optional<Vec> reference(double t) const override {
    if (t != 1e11) return std::nullopt;
    return vec({0.2083340149701255e-7, 0.8333360770334713e-13, 0.9999999791665050});
  }
  std::string reference_source() const override { return "Test Set ROBER (t = 1e11)"; }
  void jacobian(double, const Eigen::Ref<const Vec>& y, Eigen::Ref<Mat> J) override {
    J << -0.04, 1e4 * y(2), 1e4 * y(1),
         0.04, -1e4 * y(2) - 6e7 * y(1), -1e4 * y(1),
         0.0, 6e7 * y(1), 0.0;
  }

 protected:
  void f(double, const Eigen::Ref<const Vec>& y, Eigen::Ref<Vec> dy) const override {
    dy(0) = -0.04 * y(0) + 1e4 * y(1) * y(2);
    dy(2) = 3e7 * y(1) * y(1);
    dy(1) = -dy(0) - dy(2);
  }
};

// Brusselator, the 2-component form of Hairer-Norsett-Wanner I (A = 1, B = 3, y(0) = (1.5, 3),
// t in [0, 20]): a non-stiff limit cycle.
class Brusselator final : public PointwiseProblem {
 public:
  std::string name() const override { return "brusselator"; }
  int size() const override { return 2; }
  Vec initial_state() const override { return vec({1.5, 3.0}); }
  double t_end() const override { return 20.0; }
  std::optional<Vec> reference(double t) const override {
    // mpmath odefun (Taylor series, 30 digits, tol 1e-28), rounded to double.
    if (t == 2.0) return vec({0.7836527176641998021285, 2.263802701489876455746});
    if (t == 20.0) return vec({0.4986370712683478486499, 4.596780349452011183202});
    return std::nullopt;
  }
  std::string reference_source() const override {
    return "mpmath odefun at 30 digits (tol 1e-28), t = 2 and t = 20";
  }
  void jacobian(double, const Eigen::Ref<const Vec>& y, Eigen::Ref<Mat> J) override {
    J << 2.0 * y(0) * y(1) - 4.0, y(0) * y(0),
         3.0 - 2.0 * y(0) * y(1), -y(0) * y(0);
  }

 protected:
  void f(double, const Eigen::Ref<const Vec>& y, Eigen::Ref<Vec> dy) const override {
    dy(0) = 1.0 + y(0) * y(0) * y(1) - 4.0 * y(0);
    dy(1) = 3.0 * y(0) - y(0) * y(0) * y(1);
  }
};

// Arenstorf orbit of the restricted three-body problem (Hairer-Norsett-Wanner I, II.0): state
// (x, y, x', y'); it returns to its initial point after one period T, so y(T) = y(0).
class Arenstorf final : public PointwiseProblem {
 public:
  std::string name() const override { return "arenstorf"; }
  int size() const override { return 4; }
  Vec initial_state() const override { return vec({0.994, 0.0, 0.0, -2.00158510637908252240537862224}); }
  double t_end() const override { return 17.0652165601579625588917206249; }
  std::optional<Vec> reference(double t) const override {
    if (t != t_end()) return std::nullopt;
    return initial_state();
  }
  std::string reference_source() const override { return "periodic: y(T) = y(0)"; }
  void jacobian(double, const Eigen::Ref<const Vec>& y, Eigen::Ref<Mat> J) override {
    const double a1 = y(0) + mu_, a2 = y(0) - mu1_;
    const double r1 = std::hypot(a1, y(1)), r2 = std::hypot(a2, y(1));
    const double r13 = r1 * r1 * r1, r23 = r2 * r2 * r2, r15 = r13 * r1 * r1, r25 = r23 * r2 * r2;
    J.setZero();
    J(0, 2) = 1.0;
    J(1, 3) = 1.0;
    J(2, 0) = 1.0 - mu1_ * (1.0 / r13 - 3.0 * a1 * a1 / r15) - mu_ * (1.0 / r23 - 3.0 * a2 * a2 / r25);
    J(2, 1) = 3.0 * y(1) * (mu1_ * a1 / r15 + mu_ * a2 / r25);
    J(2, 3) = 2.0;
    J(3, 0) = J(2, 1);
    J(3, 1) = 1.0 - mu1_ * (1.0 / r13 - 3.0 * y(1) * y(1) / r15) -
              mu_ * (1.0 / r23 - 3.0 * y(1) * y(1) / r25);
    J(3, 2) = -2.0;
  }

 protected:
  void f(double, const Eigen::Ref<const Vec>& y, Eigen::Ref<Vec> dy) const override {
    const double a1 = y(0) + mu_, a2 = y(0) - mu1_;
    const double d1 = std::pow(a1 * a1 + y(1) * y(1), 1.5), d2 = std::pow(a2 * a2 + y(1) * y(1), 1.5);
    dy(0) = y(2);
    dy(1) = y(3);
    dy(2) = y(0) + 2.0 * y(3) - mu1_ * a1 / d1 - mu_ * a2 / d2;
    dy(3) = y(1) - 2.0 * y(2) - mu1_ * y(1) / d1 - mu_ * y(1) / d2;
  }

 private:
  static constexpr double mu_ = 0.012277471, mu1_ = 1.0 - mu_;
};

// 1-DOF nonlinear roll in beam seas, state (phi, p = phi'):
//   (I44 + A44) phi'' + B1 phi' + B2 phi'|phi'| + Delta GZ(phi) = M0 cos(omega t),
//   GZ(phi) = GM phi (1 - (phi/phi_v)^2)   (cubic: vanishes at +-phi_v, maximum at phi_v/sqrt 3).
// Vessel: the ITTC A-2 fishing vessel's particulars (docs/references/ship_physics.md §2.2: Lpp 34.5 m, B 7.60 m,
// T 2.65 m, Cb 0.597, GM 1.00 m, roll period 7.4 s), so Delta = rho g Cb L B T = 4.171e6 N and
// I44 + A44 = Delta GM (T_phi / 2 pi)^2 = 5.786e6 kg m^2 (the added inertia is inside the measured
// period). Damping: B1 from a linear damping ratio zeta (default 0.03), B2 = 1e6 N m s^2 (as much
// again at 20 deg amplitude, typical of a hull with bilge keels). Default excitation: resonant,
// omega = omega_n = 0.849 rad/s, M0 = Delta GM * 0.03 rad (a beam wave of slope amplitude 0.03),
// which gives a steady roll of about 16 deg (0.28 rad); M0 = 0 with phi0 != 0 is a roll-decay test. Beyond
// phi_v the restoring moment changes sign and grows: the vessel capsizes, and phi reaches infinity
// in finite time (stop the run at, say, |phi| > pi/2).
class ShipRoll final : public PointwiseProblem {
 public:
  explicit ShipRoll(const ProblemOptions& o) {
    m0_ = o.roll_m0.value_or(kDelta * kGM * 0.03);
    omega_ = o.roll_omega.value_or(omega_n());
    phi0_ = o.roll_phi0.value_or(0.0);
    p0_ = o.roll_p0.value_or(0.0);
    phi_v_ = o.roll_phi_v.value_or(1.2);
    const double zeta = o.roll_zeta.value_or(0.03);
    b2_ = o.roll_b2.value_or(1.0e6);
    if (!(phi_v_ > 0)) throw std::invalid_argument("--roll-phi-v must be > 0 rad");
    if (!(zeta >= 0) || !(b2_ >= 0)) throw std::invalid_argument("--roll-zeta and --roll-b2 must be >= 0");
    if (!(omega_ >= 0)) throw std::invalid_argument("--roll-omega must be >= 0 rad/s");
    b1_ = 2.0 * zeta * std::sqrt(kInertia * kDelta * kGM);
  }
  static constexpr double kDelta = 1025.0 * 9.81 * 0.597 * 34.5 * 7.60 * 2.65;  // [N]
  static constexpr double kGM = 1.0;                                              // [m]
  static constexpr double kPeriod = 7.4;                                          // [s]
  static constexpr double kPi = 3.14159265358979323846;
  static constexpr double kInertia = kDelta * kGM * (kPeriod / (2 * kPi)) * (kPeriod / (2 * kPi));
  static double omega_n() { return 2 * kPi / kPeriod; }

  std::string name() const override { return "ship-roll"; }
  int size() const override { return 2; }
  Vec initial_state() const override { return vec({phi0_, p0_}); }
  double t_end() const override { return 300.0; }
  std::optional<Vec> reference(double) const override { return std::nullopt; }
  void jacobian(double, const Eigen::Ref<const Vec>& y, Eigen::Ref<Mat> J) override {
    const double r = y(0) / phi_v_;
    J << 0.0, 1.0,
         -kDelta * kGM * (1.0 - 3.0 * r * r) / kInertia, -(b1_ + 2.0 * b2_ * std::abs(y(1))) / kInertia;
  }

 protected:
  void f(double t, const Eigen::Ref<const Vec>& y, Eigen::Ref<Vec> dy) const override {
    const double r = y(0) / phi_v_;
    const double gz = kGM * y(0) * (1.0 - r * r);
    dy(0) = y(1);
    dy(1) = (m0_ * std::cos(omega_ * t) - b1_ * y(1) - b2_ * y(1) * std::abs(y(1)) - kDelta * gz) /
            kInertia;
  }

 public:
  void time_derivative(double t, const Eigen::Ref<const Vec>&, Eigen::Ref<Vec> ft) override {
    ft(0) = 0.0;
    ft(1) = -m0_ * omega_ * std::sin(omega_ * t) / kInertia;
  }

 private:
  double m0_, omega_, phi0_, p0_, phi_v_, b1_, b2_;
};

// Stiffness that comes and goes on a known schedule: y' = lambda(t) (y - cos t) - sin t, y(0) = 2,
// with lambda(t) = -1 + (lambda_s + 1) s(t): s = 0 up to t = 3, a sin^2 ramp to 1 over 0.5, 1 up to
// t = 6, a cos^2 ramp back to 0 over 0.5 (lambda is C^1). Exact: y = cos t + exp(L(t)) with
// L = integral of lambda = -t + (lambda_s + 1) S(t), S = integral of s, in closed form; the
// transient e^L dies in the stiff window. |lambda| = 1 outside [3, 6.5], |lambda_s| (default 1e4)
// on [3.5, 6]. For method `auto`: the switch to implicit and back has a place to be tested.
class StiffnessPulse final : public PointwiseProblem {
 public:
  explicit StiffnessPulse(double lambda_s) : ls_(lambda_s) {}
  std::string name() const override { return "stiffness-pulse"; }
  int size() const override { return 1; }
  Vec initial_state() const override { return vec({2.0}); }
  double t_end() const override { return 10.0; }
  std::optional<Vec> reference(double t) const override {
    return vec({std::cos(t) + std::exp(-t + (ls_ + 1) * S(t))});
  }
  std::string reference_source() const override { return "exact: cos t + exp(L(t))"; }
  void jacobian(double t, const Eigen::Ref<const Vec>&, Eigen::Ref<Mat> J) override {
    J(0, 0) = lambda(t);
  }
  static constexpr double kOn = 3.0, kOff = 6.0, kRamp = 0.5;
  static double s(double t) {
    constexpr double w = 3.14159265358979323846 / (2 * kRamp);
    if (t < kOn || t >= kOff + kRamp) return 0.0;
    if (t < kOn + kRamp) return std::pow(std::sin(w * (t - kOn)), 2);
    if (t < kOff) return 1.0;
    return std::pow(std::cos(w * (t - kOff)), 2);
  }
  static double S(double t) {
    constexpr double w = 3.14159265358979323846 / (2 * kRamp);
    if (t < kOn) return 0.0;
    if (t < kOn + kRamp) return (t - kOn) / 2 - std::sin(2 * w * (t - kOn)) / (4 * w);
    if (t < kOff) return kRamp / 2 + (t - kOn - kRamp);
    if (t < kOff + kRamp) {
      return kRamp / 2 + (kOff - kOn - kRamp) + (t - kOff) / 2 + std::sin(2 * w * (t - kOff)) / (4 * w);
    }
    return kOff - kOn;
  }
  double lambda(double t) const { return -1.0 + (ls_ + 1) * s(t); }
  bool has_time_derivative() const override { return false; }  // left to the difference

 protected:
  void f(double t, const Eigen::Ref<const Vec>& y, Eigen::Ref<Vec> dy) const override {
    dy(0) = lambda(t) * (y(0) - std::cos(t)) - std::sin(t);
  }

 private:
  double ls_;
};

void reject(bool set, const char* option, const std::string& problem, const char* takers) {
  if (set) {
    throw std::invalid_argument(std::string(option) + " does not apply to problem '" + problem +
                                "' (only to " + takers + ")");
  }
}

}  // namespace

const std::vector<std::string>& problem_names() {
  static const std::vector<std::string> names = {"linear", "prothero-robinson", "vdpol", "hires",
                                                 "orego", "rober", "brusselator", "arenstorf",
                                                 "ship-roll", "stiffness-pulse"};
  return names;
}

std::unique_ptr<TestProblem> make_problem(const std::string& name, const ProblemOptions& o) {
  bool known = false;
  for (const auto& n : problem_names()) known = known || n == name;
  if (!known) return nullptr;
  const bool roll = o.roll_m0 || o.roll_omega || o.roll_phi0 || o.roll_p0 || o.roll_phi_v ||
                    o.roll_zeta || o.roll_b2;
  if (name != "linear" && name != "prothero-robinson" && name != "stiffness-pulse") {
    reject(o.lambda.has_value(), "--lambda", name, "linear, prothero-robinson, stiffness-pulse");
  }
  if (name != "vdpol") reject(o.mu.has_value(), "--mu", name, "vdpol");
  if (name != "ship-roll") reject(roll, "the --roll-* options", name, "ship-roll");
  if (o.lambda && !std::isfinite(*o.lambda)) throw std::invalid_argument("--lambda must be finite");
  if (o.mu && !(*o.mu >= 0)) throw std::invalid_argument("--mu must be >= 0");

  if (name == "linear") return std::make_unique<Linear>(o.lambda.value_or(-1.0));
  if (name == "prothero-robinson") return std::make_unique<ProtheroRobinson>(o.lambda.value_or(-1e3));
  if (name == "vdpol") return std::make_unique<VanDerPol>(o.mu.value_or(1000.0));
  if (name == "hires") return std::make_unique<Hires>();
  if (name == "orego") return std::make_unique<Orego>();
  if (name == "rober") return std::make_unique<Rober>();
  if (name == "brusselator") return std::make_unique<Brusselator>();
  if (name == "arenstorf") return std::make_unique<Arenstorf>();
  if (name == "stiffness-pulse") return std::make_unique<StiffnessPulse>(o.lambda.value_or(-1e4));
  return std::make_unique<ShipRoll>(o);
}

}  // namespace shipsim::ode
