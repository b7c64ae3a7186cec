#include "heron/source/kinematics.hpp"

#include <algorithm>

namespace heron {

Jet SeriesJet(const AzimuthSeries& series, double psi, double omega, int kmax) {
  const int K = kmax < 0 ? series.NumHarmonics() : std::min(kmax, series.NumHarmonics());
  double f = series.cos[0], df = 0.0, ddf = 0.0, dddf = 0.0;
  // cos(k psi), sin(k psi) by the angle-addition recurrence: one sincos per call.
  const double c1 = std::cos(psi), s1 = std::sin(psi);
  double ck = 1.0, sk = 0.0;
  for (int k = 1; k <= K; ++k) {
    const double cn = ck * c1 - sk * s1;
    sk = sk * c1 + ck * s1;
    ck = cn;
    const double a = series.cos[k], b = series.sin[k];
    const double value = a * ck + b * sk, slope = b * ck - a * sk;
    f += value;
    df += k * slope;
    ddf -= static_cast<double>(k) * k * value;
    dddf -= static_cast<double>(k) * k * k * slope;
  }
  // psi = psi_b + Omega tau: d/dtau = Omega d/dpsi.
  return {f, omega * df, omega * omega * ddf, omega * omega * omega * dddf};
}

ShaftState ShaftAxes(const Rotor& rotor, double r, const BladeElementJets& e, Geometry geometry) {
  const double ef = rotor.flap_hinge, el = rotor.lag_hinge;
  const Jet cpsi = Cos(e.psi), spsi = Sin(e.psi);
  const Jet A = e.psi + e.zeta;
  const Jet cA = Cos(A), sA = Sin(A);
  const Jet cb = Cos(e.beta), sb = Sin(e.beta);

  // Inboard hinge term along e_r(psi) and outboard length along e_r(psi + zeta),
  // both projected on the x'y' plane.
  Jet inboard, outboard;
  if (ef > el) {
    // Lag hinge inboard (eq. 8a): lag hinge at e_l, flap hinge (e_f - e_l) further out.
    inboard = Constant(el);
    outboard = (r - ef) * cb + (ef - el);
  } else if (geometry == Geometry::kCorrect) {
    // Flap hinge inboard (eq. 8b corrected): (e_l - e_f) of flapped blade to the lag hinge.
    inboard = (el - ef) * cb + ef;
    outboard = (r - el) * cb;
  } else {
    // The 1969 equation list, item 2: e_f + e_l cos(beta) and (r + e_l) cos(beta).
    inboard = el * cb + ef;
    outboard = (r + el) * cb;
  }

  ShaftState s;
  // Rigid blade axis, then eta_T along e_psi(psi + zeta) and eta_N along the
  // upward blade normal n = (sin b cos A, sin b sin A, -cos b).
  s.x[0] = -(inboard * cpsi) - outboard * cA + e.eta_T * sA + e.eta_N * sb * cA;
  s.x[1] = -(inboard * spsi) - outboard * sA - e.eta_T * cA + e.eta_N * sb * sA;
  s.x[2] = -((r - ef) * sb) - e.eta_N * cb;

  // Eq. (16) with beta' and zeta' of eq. (17).
  const Jet Ap = e.psi + e.zeta_prime;
  const Jet cAp = Cos(Ap), sAp = Sin(Ap);
  const Jet sbp = Sin(e.beta_prime), cbp = Cos(e.beta_prime);
  s.F[0] = e.F_T * sAp + e.F_N * sbp * cAp;
  s.F[1] = -(e.F_T * cAp) + e.F_N * sbp * sAp;
  s.F[2] = -(e.F_N * cbp);
  // Counterclockwise: the mirror image in the x'-z' plane. psi still runs
  // from -x' in the sense of rotation, now e_r(a) = (-cos a, sin a, 0) and
  // e_psi(a) = (sin a, cos a, 0), so the loads' harmonics in psi, F_T along
  // the motion and the advancing side at psi = 90 deg (starboard) mean what
  // they mean for a clockwise rotor.
  if (rotor.rotation == RotationSense::kCounterclockwise) {
    s.x[1] = -s.x[1];
    s.F[1] = -s.F[1];
  }
  return s;
}

double Heading(const Rotor& rotor) {
  const double xd = rotor.hub_velocity[0], yd = rotor.hub_velocity[1];
  return (xd == 0.0 && yd == 0.0) ? 0.0 : std::atan2(yd, xd);
}

SourceState ShaftToFixed(const Rotor& rotor, double tau, const ShaftState& shaft) {
  const Jet theta{rotor.theta0 + rotor.theta_dot * tau, rotor.theta_dot, 0.0, 0.0};
  const Jet phi{rotor.phi0 + rotor.phi_dot * tau, rotor.phi_dot, 0.0, 0.0};
  // phi' is the Euler roll; the card's phi is the inclination seen in y-z.
  const Jet phip = Atan(Cos(theta) * Tan(phi));
  const Jet ct = Cos(theta), st = Sin(theta), cp = Cos(phip), sp = Sin(phip);

  auto rotate = [&](const Jet w[3], Jet out[3]) {
    // Eq. (4), x = Ry(theta) Rx(phi') x'.
    out[0] = w[0] * ct + w[1] * sp * st + w[2] * cp * st;
    out[1] = w[1] * cp - w[2] * sp;
    out[2] = -(w[0] * st) + w[1] * sp * ct + w[2] * cp * ct;
  };
  Jet xf[3], Ff[3];
  rotate(shaft.x, xf);
  rotate(shaft.F, Ff);

  const double chi = Heading(rotor);
  const double cc = std::cos(chi), sc = std::sin(chi);
  // Eq. (5): X = X_H + x cos chi + y sin chi, Y = Y_H + x sin chi - y cos chi, Z = Z_H - z.
  const Jet X = cc * xf[0] + sc * xf[1];
  const Jet Y = sc * xf[0] - cc * xf[1];
  const Jet Z = -xf[2];
  const Jet FX = cc * Ff[0] + sc * Ff[1];
  const Jet FY = sc * Ff[0] - cc * Ff[1];
  const Jet FZ = -Ff[2];

  SourceState s;
  const Jet* pos[3] = {&X, &Y, &Z};
  const Jet* force[3] = {&FX, &FY, &FZ};
  for (int i = 0; i < 3; ++i) {
    s.y[i] = rotor.hub_position[i] + rotor.hub_velocity[i] * tau + pos[i]->v;
    s.v[i] = rotor.hub_velocity[i] + pos[i]->d;
    s.a[i] = pos[i]->dd;
    s.j[i] = pos[i]->ddd;
    s.l[i] = -force[i]->v;
    s.ldot[i] = -force[i]->d;
  }
  return s;
}

namespace {

// a - b over dr, as a series (the slopes of eq. 17 are linear in eta).
AzimuthSeries Difference(const AzimuthSeries& a, const AzimuthSeries& b, double dr) {
  const std::size_t n = std::max(a.cos.size(), b.cos.size());
  AzimuthSeries out;
  out.cos.assign(n, 0.0);
  out.sin.assign(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double ac = k < a.cos.size() ? a.cos[k] : 0.0, bc = k < b.cos.size() ? b.cos[k] : 0.0;
    const double as = k < a.sin.size() ? a.sin[k] : 0.0, bs = k < b.sin.size() ? b.sin[k] : 0.0;
    out.cos[k] = (ac - bc) / dr;
    out.sin[k] = (as - bs) / dr;
  }
  return out;
}

}  // namespace

std::vector<StationModel> BuildStationModels(const Rotor& rotor) {
  const int N = static_cast<int>(rotor.stations.size());
  std::vector<StationModel> models(N);
  for (int n = 0; n < N; ++n) {
    const BladeStation& st = rotor.stations[n];
    StationModel& m = models[n];
    m.r = rotor.StationRadius(n);
    m.eta_N = st.eta_N;
    m.eta_T = st.eta_T;
    m.F_N = st.F_N;
    m.F_T = st.F_T;
    if (N == 1) {
      m.slope_N = AzimuthSeries::Constant(0.0);
      m.slope_T = AzimuthSeries::Constant(0.0);
      continue;
    }
    // List items 3a-3f: central inside, one-sided at both ends.
    const int lo = (n == 0) ? 0 : n - 1;
    const int hi = (n == N - 1) ? N - 1 : n + 1;
    const double dr = rotor.StationRadius(hi) - rotor.StationRadius(lo);
    m.slope_N = Difference(rotor.stations[hi].eta_N, rotor.stations[lo].eta_N, dr);
    m.slope_T = Difference(rotor.stations[hi].eta_T, rotor.stations[lo].eta_T, dr);
  }
  return models;
}

SourceState EvaluateExactSource(const Rotor& rotor, const StationModel& station, double psi_b,
                                double tau, Geometry geometry) {
  const double omega = rotor.omega;
  const double psi = psi_b + omega * tau;
  BladeElementJets e;
  e.psi = {psi, omega, 0.0, 0.0};
  e.beta = SeriesJet(rotor.beta, psi, omega);
  e.zeta = SeriesJet(rotor.zeta, psi, omega);
  e.eta_N = SeriesJet(station.eta_N, psi, omega);
  e.eta_T = SeriesJet(station.eta_T, psi, omega);
  e.beta_prime = e.beta + Atan(SeriesJet(station.slope_N, psi, omega));
  e.zeta_prime = e.zeta + Atan(SeriesJet(station.slope_T, psi, omega));
  e.F_N = SeriesJet(station.F_N, psi, omega);
  e.F_T = SeriesJet(station.F_T, psi, omega);
  return ShaftToFixed(rotor, tau, ShaftAxes(rotor, station.r, e, geometry));
}

}  // namespace heron
