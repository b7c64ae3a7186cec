// Blade-element kinematics and loads in the fixed axes, with exact time
// derivatives. Derivatives are carried by a third-order forward-mode jet
// (value, d/dt, d2/dt2, d3/dt3), so no derivative formula of the report
// (eqs. 12-15, list items 21-22, 31) is coded by hand; those contain sign and
// term errors (EQUATIONS.md). The third derivative (the jerk of a position)
// is what the thickness term needs; it is carried beside the other three,
// whose arithmetic is the same as without it.
#pragma once

#include <cmath>

#include "heron/case/case.hpp"

namespace heron {

// A scalar function of source time tau with its first three derivatives.
struct Jet {
  double v = 0.0, d = 0.0, dd = 0.0, ddd = 0.0;
};

inline Jet Constant(double value) { return {value, 0.0, 0.0, 0.0}; }
inline Jet operator+(Jet a, Jet b) { return {a.v + b.v, a.d + b.d, a.dd + b.dd, a.ddd + b.ddd}; }
inline Jet operator-(Jet a, Jet b) { return {a.v - b.v, a.d - b.d, a.dd - b.dd, a.ddd - b.ddd}; }
inline Jet operator-(Jet a) { return {-a.v, -a.d, -a.dd, -a.ddd}; }
inline Jet operator*(double s, Jet a) { return {s * a.v, s * a.d, s * a.dd, s * a.ddd}; }
// Leibniz: (ab)''' = a'''b + 3 a''b' + 3 a'b'' + a b'''.
inline Jet operator*(Jet a, Jet b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2.0 * a.d * b.d + a.v * b.dd,
          a.ddd * b.v + 3.0 * (a.dd * b.d + a.d * b.dd) + a.v * b.ddd};
}
inline Jet operator+(Jet a, double s) { return {a.v + s, a.d, a.dd, a.ddd}; }
// f(u(t)) by Faa di Bruno to order three: f' u', f' u'' + f'' u'^2,
// f' u''' + 3 f'' u' u'' + f''' u'^3.
inline Jet Sin(Jet a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return {s, c * a.d, c * a.dd - s * a.d * a.d,
          c * a.ddd - 3.0 * s * a.d * a.dd - c * a.d * a.d * a.d};
}
inline Jet Cos(Jet a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return {c, -s * a.d, -s * a.dd - c * a.d * a.d,
          -s * a.ddd - 3.0 * c * a.d * a.dd + s * a.d * a.d * a.d};
}
// atan: f' = q, f'' = -2 u q^2, f''' = (6 u^2 - 2) q^3 with q = 1 / (1 + u^2).
inline Jet Atan(Jet a) {
  const double q = 1.0 / (1.0 + a.v * a.v);
  return {std::atan(a.v), q * a.d, q * a.dd - 2.0 * a.v * q * q * a.d * a.d,
          q * a.ddd - 6.0 * a.v * q * q * a.d * a.dd +
              (6.0 * a.v * a.v - 2.0) * q * q * q * a.d * a.d * a.d};
}
// tan: f' = sec^2, f'' = 2 t sec^2, f''' = (2 sec^2 + 4 t^2) sec^2.
inline Jet Tan(Jet a) {
  const double t = std::tan(a.v), sec2 = 1.0 + t * t;
  return {t, sec2 * a.d, sec2 * a.dd + 2.0 * t * sec2 * a.d * a.d,
          sec2 * a.ddd + 6.0 * t * sec2 * a.d * a.dd +
              (2.0 * sec2 + 4.0 * t * t) * sec2 * a.d * a.d * a.d};
}

// A series of azimuth evaluated along psi(tau) = psi_b + Omega tau, using
// harmonics 0..kmax only (kmax < 0: all).
Jet SeriesJet(const AzimuthSeries& series, double psi, double omega, int kmax = -1);

// Which flap-inboard geometry to use (EQUATIONS.md, "Blade geometry").
enum class Geometry {
  kCorrect,     // e_f + (e_l - e_f) cos(beta) inboard, (r - e_l) outboard
  kAsPrinted1969  // the equation list's e_f + e_l cos(beta) and (r + e_l)
};

// One blade station at one source time, fixed axes, SI.
struct SourceState {
  double y[3];     // position, m
  double v[3];     // velocity, m/s
  double a[3];     // acceleration, m/s^2
  double j[3];     // jerk (d a / d tau), m/s^3
  double l[3];     // force on the air (= -load on the blade), N
  double ldot[3];  // its rate, N/s
};

// Shaft-axes position (eq. 8a/8b with the corrections of EQUATIONS.md) and
// blade load (eq. 16) of a station at radius r (m), as jets in time.
struct ShaftState {
  Jet x[3];  // x', y', z', m
  Jet F[3];  // load on the blade F_x', F_y', F_z', N
};
struct BladeElementJets {
  Jet psi, beta, zeta, eta_N, eta_T, beta_prime, zeta_prime, F_N, F_T;
};
ShaftState ShaftAxes(const Rotor& rotor, double r, const BladeElementJets& e, Geometry geometry);

// Hub attitude and translation at source time tau: shaft axes -> flight path
// axes (eq. 4, phi' = atan(cos theta tan phi)) -> fixed axes (eq. 5); the
// force on the air is minus the blade load.
SourceState ShaftToFixed(const Rotor& rotor, double tau, const ShaftState& shaft);

// Heading of the flight-path x axis in the fixed axes:
// chi = atan2(Ydot_H, Xdot_H), 0 in hover.
double Heading(const Rotor& rotor);

// The exact model of one station: its input series and the radial slopes of
// the deflections (eq. 17; central differences inside, one-sided at the end
// stations, zero for a single station).
struct StationModel {
  double r = 0.0;  // m
  AzimuthSeries eta_N, eta_T, slope_N, slope_T, F_N, F_T;
};
std::vector<StationModel> BuildStationModels(const Rotor& rotor);

// Position, velocity, acceleration, jerk, force and force rate of station n of a
// blade whose azimuth offset is psi_b (psi0 + 2 pi b / B) at source time
// tau, from the input series without truncation.
SourceState EvaluateExactSource(const Rotor& rotor, const StationModel& station, double psi_b,
                                double tau, Geometry geometry);

}  // namespace heron
