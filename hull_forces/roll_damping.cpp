#include "shipsim/roll_damping.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace shipsim::hull {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;  // the method's gravity (its regressions were fitted with it)

double p2(double x) { return x * x; }
double p3(double x) { return x * x * x; }

// The wave component B^W0 at zero speed: Kawahara's regression in X1 = B/d, X2 = Cb, X3 = Cm,
// X4 = 1 - OG/d, X5 = omega^ (coefficients as published in the authors' Roll_Damping.for).
double wave_component(double X1, double X2, double X3, double X4, double X5) {
  const double A111 = -0.002222 * p3(X1) + 0.040871 * p2(X1) - 0.286866 * X1 + 0.599424;
  const double A112 = 0.010185 * p3(X1) - 0.161176 * p2(X1) + 0.904989 * X1 - 1.641389;
  const double A113 = -0.015422 * p3(X1) + 0.220371 * p2(X1) - 1.084987 * X1 + 1.834167;
  const double X1_4 = p2(p2(X1));
  const double A121 = -0.0628667 * X1_4 + 0.4989259 * p3(X1) + 0.52735 * p2(X1) -
                      10.7918672 * X1 + 16.616327;
  const double A122 = 0.1140667 * X1_4 - 0.8108963 * p3(X1) - 2.2186833 * p2(X1) +
                      25.1269741 * X1 - 37.7729778;
  const double A123 = -0.0589333 * X1_4 + 0.2639704 * p3(X1) + 3.1949667 * p2(X1) -
                      21.8126569 * X1 + 31.4113508;
  const double A124 = 0.0107667 * X1_4 + 0.0018704 * p3(X1) - 1.2494083 * p2(X1) +
                      6.9427931 * X1 - 10.2018992;
  const double A131 = 0.192207 * p3(X1) - 2.787462 * p2(X1) + 12.507855 * X1 - 14.764856;
  const double A132 = -0.350563 * p3(X1) + 5.222348 * p2(X1) - 23.974852 * X1 + 29.007851;
  const double A133 = 0.237096 * p3(X1) - 3.535062 * p2(X1) + 16.368376 * X1 - 20.539908;
  const double A134 = -0.067119 * p3(X1) + 0.966362 * p2(X1) - 4.407535 * X1 + 5.894703;
  const double A11 = A111 * p2(X2) + A112 * X2 + A113;
  const double A12 = A121 * p3(X2) + A122 * p2(X2) + A123 * X2 + A124;
  const double A13 = A131 * p3(X2) + A132 * p2(X2) + A133 * X2 + A134;

  const double AA111 = 17.945 * p3(X1) - 166.294 * p2(X1) + 489.799 * X1 - 493.142;
  const double AA112 = -25.507 * p3(X1) + 236.275 * p2(X1) - 698.683 * X1 + 701.494;
  const double AA113 = 9.077 * p3(X1) - 84.332 * p2(X1) + 249.983 * X1 - 250.787;
  const double AA121 = -16.872 * p3(X1) + 156.399 * p2(X1) - 460.689 * X1 + 463.848;
  const double AA122 = 24.015 * p3(X1) - 222.507 * p2(X1) + 658.027 * X1 - 660.665;
  const double AA123 = -8.56 * p3(X1) + 79.549 * p2(X1) - 235.827 * X1 + 236.579;
  const double AA11 = AA111 * p2(X2) + AA112 * X2 + AA113;
  const double AA12 = AA121 * p2(X2) + AA122 * X2 + AA123;
  const double AA1 = (AA11 * X3 + AA12) * (1 - X4) + 1.0;

  const double A1 = (A11 * p2(X4) + A12 * X4 + A13) * AA1;
  const double A2 = -1.402 * p3(X4) + 7.189 * p2(X4) - 10.993 * X4 + 9.45;

  // Sixth-degree polynomials in Cb, highest power first.
  auto poly6 = [X2](const double (&c)[7]) {
    double s = 0;
    for (double ci : c) s = s * X2 + ci;
    return s;
  };
  const double A31 = poly6({-7686.0287, 30131.5678, -49048.9664, 42480.7709, -20665.147,
                            5355.2035, -577.8827});
  const double A32 = poly6({61639.9103, -241201.0598, 392579.5937, -340629.4699, 166348.6917,
                            -43358.7938, 4714.7918});
  const double A33 = poly6({-130677.4903, 507996.2604, -826728.7127, 722677.104, -358360.7392,
                            95501.4948, -10682.8619});
  const double A34 = poly6({-110034.6584, 446051.22, -724186.4643, 599411.9264, -264294.7189,
                            58039.7328, -4774.6414});
  const double A35 = poly6({709672.0656, -2803850.2395, 4553780.5017, -3888378.9905,
                            1839829.259, -457313.6939, 46600.823});
  const double A36 = poly6({-822735.9289, 3238899.7308, -5256636.5472, 4500543.147,
                            -2143487.3508, 538548.1194, -55751.1528});
  const double A37 = poly6({299122.8727, -1175773.1606, 1907356.1357, -1634256.8172,
                            780020.9393, -196679.7143, 20467.0904});
  const double AA311 = (-17.102 * p3(X2) + 41.495 * p2(X2) - 33.234 * X2 + 8.8007) * X4 +
                       36.566 * p3(X2) - 89.203 * p2(X2) + 71.8 * X2 - 18.108;
  const double AA31 = (-0.3767 * p3(X1) + 3.39 * p2(X1) - 10.356 * X1 + 11.588) * AA311;
  const double AA32 = -0.0727 * p2(X1) + 0.7 * X1 - 1.2818;
  const double XX4 = X4 - AA32;
  // Ninth-degree polynomial in XX4, highest power first.
  const double c9[10] = {-1.05584, 12.688, -63.70534, 172.84571, -274.05701,
                         257.68705, -141.40915, 44.13177, -7.1654, 0.0};
  double q = 0;
  for (double ci : c9) q = q * XX4 + ci;
  const double AA3 = AA31 * (q - 0.0495 * p2(X1) + 0.4518 * X1 - 0.61655);
  const double A3 = A31 * std::pow(X4, 6) + A32 * std::pow(X4, 5) + A33 * std::pow(X4, 4) +
                    A34 * p3(X4) + A35 * p2(X4) + A36 * X4 + A37 + AA3;
  return A1 / X5 * std::exp(-A2 * p2(std::log(X5) - A3) / 1.44);
}

// Ikeda's forward-speed factor of the wave damping, B_W / B_W0 (section 3.3).
double wave_speed_factor(double omega, double speed, double draft) {
  const double tau = omega * speed / kG;
  const double zd = omega * omega * draft / kG;
  const double A1 = 1 + std::pow(zd, -1.2) * std::exp(-2 * zd);
  const double A2 = 0.5 + std::exp(-2 * zd) / zd;
  return 0.5 * ((A2 + 1) + (A2 - 1) * std::tanh(20 * tau - 6) +
                (2 * A1 - A2 - 1) * std::exp(-150 * p2(tau - 0.25)));
}
}  // namespace

std::string ikeda_outside_validity(const IkedaInput& in) {
  std::ostringstream out;
  auto check = [&](const char* name, double v, double lo, double hi) {
    if (v < lo - 1e-9 || v > hi + 1e-9) {
      out << (out.tellp() > 0 ? ", " : "") << name << " = " << v << " (valid " << lo << " to "
          << hi << ")";
    }
  };
  check("Cb", in.cb, 0.5, 0.85);
  check("B/d", in.beam / in.draft, 2.5, 4.5);
  check("OG/d", in.og / in.draft, -1.5, 0.2);
  check("Cm", in.cm, 0.9, 0.99);
  if (in.bk_length > 0) {
    check("b_BK/B", in.bk_breadth / in.beam, 0.01, 0.06);
    check("l_BK/L", in.bk_length / in.lpp, 0.05, 0.4);
  }
  check("omega^", in.omega * std::sqrt(in.beam / (2 * kG)), 0, 1.0);
  return out.str();
}

IkedaInput ikeda_clamped(const IkedaInput& in) {
  IkedaInput o = in;
  o.cb = std::clamp(in.cb, 0.5, 0.85);
  o.cm = std::clamp(in.cm, 0.9, 0.99);
  o.beam = std::clamp(in.beam, 2.5 * in.draft, 4.5 * in.draft);
  o.og = std::clamp(in.og, -1.5 * in.draft, 0.2 * in.draft);
  if (in.bk_length > 0) {
    o.bk_breadth = std::clamp(in.bk_breadth, 0.01 * o.beam, 0.06 * o.beam);
    o.bk_length = std::clamp(in.bk_length, 0.05 * in.lpp, 0.4 * in.lpp);
  }
  o.omega = std::min(in.omega, 1.0 / std::sqrt(o.beam / (2 * kG)));
  return o;
}

IkedaDamping simplified_ikeda(const IkedaInput& in) {
  IkedaDamping out;
  const double L = in.lpp, B = in.beam, d = in.draft, cb = in.cb, cm = in.cm;
  const double BD = B / d, OGD = in.og / d;
  const double phi = in.phi_deg;  // the regressions take degrees
  const double phi_rad = phi * kPi / 180;
  const double omega_hat = in.omega * std::sqrt(B / (2 * kG));
  const double Tw = 2 * kPi / in.omega;
  const double V = in.speed;
  const double rho = in.rho;

  // Friction (Kato, as simplified): the Fortran's 102 for rho is a misprint of 1025.
  const double RF = d * ((0.887 + 0.145 * cb) * (1.7 + cb * BD) - 2.0 * OGD) / kPi;
  const double SF = L * (1.75 * d + cb * B);
  const double CF = 1.328 * std::pow(3.22 * RF * RF * phi_rad * phi_rad / (Tw * in.nu), -0.5);
  const double BF = 4.0 / (3.0 * kPi) * rho * SF * std::pow(RF, 3) * phi_rad * in.omega * CF;
  out.friction = BF / (rho * L * std::pow(B, 3) * d * cb) * std::sqrt(B / (2 * kG));

  out.wave = wave_component(BD, cb, cm, 1 - OGD, omega_hat);

  // Eddy.
  const double FE1 = (-0.0182 * cb + 0.0155) * std::pow(BD - 1.8, 3);
  const double FE2 = -79.414 * std::pow(cb, 4) + 215.695 * p3(cb) - 215.883 * p2(cb) +
                     93.894 * cb - 14.848;
  const double BE1 = (3.98 * cb - 5.1525) * (-0.2 * BD + 1.6) * OGD *
                     ((0.9717 * cb * cb - 1.55 * cb + 0.723) * OGD + 0.04567 * cb + 0.9408);
  const double BE2 = (0.25 * OGD + 0.95) * OGD - 219.2 * p3(cb) + 443.7 * p2(cb) -
                     283.3 * cb + 59.6;
  const double BE3 = -15 * cb * BD + 46.5 * cb + 11.2 * BD - 28.6;
  const double CR = (FE1 + FE2) * std::exp(BE1 + BE2 * std::pow(cm, BE3));
  out.eddy = 4.0 * omega_hat * phi_rad / (3.0 * kPi * cb * p3(BD)) * CR;

  // Bilge keels.
  if (in.bk_length > 0 && in.bk_breadth > 0) {
    const double BBKB = in.bk_breadth / B, LBKL = in.bk_length / L;
    const double FBK1 = (-0.3651 * cb + 0.3907) * p2(BD - 2.83) - 2.21 * cb + 2.632;
    const double FBK2 = 0.00255 * phi * phi + 0.122 * phi + 0.4794;
    const double FBK3 = (-0.8913 * BBKB * BBKB - 0.0733 * BBKB) * LBKL * LBKL +
                        (5.2857 * BBKB * BBKB - 0.01185 * BBKB + 0.00189) * LBKL;
    const double BBK1 =
        (5.0 * BBKB + 0.3 * BD - 0.2 * LBKL + 0.00125 * phi * phi - 0.0425 * phi - 1.86) * OGD;
    const double BBK2 = -15.0 * BBKB + 1.2 * cb - 0.1 * BD - 0.0657 * OGD * OGD +
                        0.0586 * OGD + 1.6164;
    const double BBK3 = 2.5 * OGD + 15.75;
    out.bilge_keel = FBK1 * FBK2 * FBK3 * std::exp(BBK1 + BBK2 * std::pow(cm, BBK3)) * omega_hat;
  }

  const double volume = L * B * d * cb;
  const double to_hat = std::sqrt(B / (2 * kG)) / (rho * volume * B * B);
  if (V > 0) {
    // Ikeda's speed corrections (section 3.3).
    out.friction *= 1 + 4.1 * V / (in.omega * L);
    const double K = 0.04 * in.omega * L / V;
    out.eddy *= K * K / (1 + K * K);
    out.wave *= wave_speed_factor(in.omega, V, d);
    // Hull lift (Ikeda; Journee's fit of kappa); lever arms l0 = 0.3 d, l_R = 0.5 d below O.
    const double l0 = 0.3 * d, lR = 0.5 * d;
    const double kappa = 106 * p2(cm - 0.91) - 700 * p3(cm - 0.91);
    const double kN = 2 * kPi * d / L + kappa * (4.1 * B / L - 0.045);
    const double BL = 0.5 * rho * V * L * d * kN * l0 * lR *
                      (1 - 1.4 * in.og / lR + 0.7 * in.og * in.og / (l0 * lR));
    out.lift = BL * to_hat;
  }
  out.total = out.friction + out.wave + out.eddy + out.bilge_keel + out.lift;
  out.dimensional = out.total / to_hat;
  return out;
}

LinearQuadraticDamping ikeda_linear_quadratic(const IkedaInput& in) {
  // Least squares of B_eq(phi_a) = B1 + c phi_a B2, c = 8 omega / (3 pi), on 2, 4, ..., 20 deg.
  double s1 = 0, sx = 0, sxx = 0, sy = 0, sxy = 0;
  for (int i = 1; i <= 10; ++i) {
    IkedaInput at = in;
    at.phi_deg = 2.0 * i;
    const double x = 8.0 / (3.0 * kPi) * in.omega * at.phi_deg * kPi / 180;
    const double y = simplified_ikeda(at).dimensional;
    s1 += 1;
    sx += x;
    sxx += x * x;
    sy += y;
    sxy += x * y;
  }
  LinearQuadraticDamping out;
  const double det = s1 * sxx - sx * sx;
  out.b2 = (s1 * sxy - sx * sy) / det;
  out.b1 = (sy - out.b2 * sx) / s1;
  if (out.b2 < 0) {  // a falling B_eq is not representable: keep the mean as linear damping
    out.b2 = 0;
    out.b1 = sy / s1;
  }
  if (out.b1 < 0) {  // likewise a negative intercept: a pure quadratic through the data
    out.b1 = 0;
    out.b2 = sxy / sxx;
  }
  return out;
}

}  // namespace shipsim::hull
