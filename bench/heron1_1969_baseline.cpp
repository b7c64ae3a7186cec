// BASELINE ONLY: the 1969 algorithm transcribed (see the header). Written for
// fidelity to the listing's structure, not for speed: do not optimise it.
#include "heron1_1969_baseline.hpp"

#include <cmath>

#include "heron/source/kinematics.hpp"
#include "heron/base/units.hpp"

namespace heron::bench {

namespace {

// Function SF of the listing: the value of a Fourier series of azimuth and
// its first two time derivatives at psi = psi_b + Omega tau, harmonics 0..kk,
// each cos(k psi), sin(k psi) evaluated afresh.
Jet SF(const AzimuthSeries& series, double psi, double omega, int kk) {
  const int K = std::min(kk, series.NumHarmonics());
  double f = series.cos[0], df = 0.0, ddf = 0.0;
  for (int k = 1; k <= K; ++k) {
    const double ck = std::cos(k * psi), sk = std::sin(k * psi);
    const double a = series.cos[k], b = series.sin[k];
    f += a * ck + b * sk;
    df += k * (b * ck - a * sk);
    ddf -= static_cast<double>(k) * k * (a * ck + b * sk);
  }
  return {f, omega * df, omega * omega * ddf};
}

// The main loop's body at one source time: every quantity synthesised
// (positions with kx harmonics, forces with kf), then shaft -> flight path
// (eq. 4, phi' = atan(cos theta tan phi)) -> fixed axes (eq. 5), with the
// corrected signs of docs/EQUATIONS.md. Returns position, velocity, acceleration,
// force on the air and its rate in the fixed axes.
struct State {
  double y[3], v[3], a[3], l[3], ld[3];
};
State Synthesise(const Rotor& rotor, const Heron1Station& st, double psi_b, double tau, int kx,
                 int kf) {
  const double psi = psi_b + rotor.omega * tau;
  Jet x[3], F[3];
  for (int i = 0; i < 3; ++i) {
    x[i] = SF(st.x[i], psi, rotor.omega, kx);
    F[i] = SF(st.F[i], psi, rotor.omega, kf);
  }
  const Jet theta{rotor.theta0 + rotor.theta_dot * tau, rotor.theta_dot, 0.0};
  const Jet phi{rotor.phi0 + rotor.phi_dot * tau, rotor.phi_dot, 0.0};
  const Jet phip = Atan(Cos(theta) * Tan(phi));
  const Jet ct = Cos(theta), sn = Sin(theta), cp = Cos(phip), sp = Sin(phip);
  Jet xf[3], Ff[3];
  const Jet* w[2] = {x, F};
  Jet* out[2] = {xf, Ff};
  for (int q = 0; q < 2; ++q) {
    out[q][0] = w[q][0] * ct + w[q][1] * sp * sn + w[q][2] * cp * sn;
    out[q][1] = w[q][1] * cp - w[q][2] * sp;
    out[q][2] = -(w[q][0] * sn) + w[q][1] * sp * ct + w[q][2] * cp * ct;
  }
  const double xd = rotor.hub_velocity[0], yd = rotor.hub_velocity[1];
  const double chi = (xd == 0.0 && yd == 0.0) ? 0.0 : std::atan2(yd, xd);
  const double cc = std::cos(chi), sc = std::sin(chi);
  const Jet X[3] = {cc * xf[0] + sc * xf[1], sc * xf[0] - cc * xf[1], -xf[2]};
  const Jet FF[3] = {cc * Ff[0] + sc * Ff[1], sc * Ff[0] - cc * Ff[1], -Ff[2]};
  State s;
  for (int i = 0; i < 3; ++i) {
    s.y[i] = rotor.hub_position[i] + rotor.hub_velocity[i] * tau + X[i].v;
    s.v[i] = rotor.hub_velocity[i] + X[i].d;
    s.a[i] = X[i].dd;
    s.l[i] = -FF[i].v;
    s.ld[i] = -FF[i].d;
  }
  return s;
}

double Dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Eq. (1) + (2), compact dipole (docs/EQUATIONS.md, "Acoustic pressure").
double Pressure(const double rv[3], double r, const State& s, double c) {
  const double n[3] = {rv[0] / r, rv[1] / r, rv[2] / r};
  const double Mr = Dot(n, s.v) / c, M2 = Dot(s.v, s.v) / (c * c);
  const double Mdot_r = Dot(n, s.a) / c;
  const double l_r = Dot(n, s.l), ldot_r = Dot(n, s.ld), l_M = Dot(s.l, s.v) / c;
  const double D = 1.0 - Mr;
  const double far = (ldot_r + l_r * Mdot_r / D) / (c * r);
  const double near = (l_r * (1.0 - M2) / D - l_M) / (r * r);
  return (far + near) / (D * D) / (4.0 * kPi);
}

// List items 8-11 with c^2 - V^2: the hub's propagation time to the nominal
// observer, and the physical M0 toward it (docs/EQUATIONS.md, "Doppler").
void RetardedHub(const Rotor& rotor, const Vec3& x0, double c, double& tau0, double& m0) {
  const double* V = rotor.hub_velocity.data();
  double xbar[3];
  for (int i = 0; i < 3; ++i) xbar[i] = rotor.hub_position[i] - x0[i];
  const double S2 = Dot(xbar, xbar), QQ = Dot(xbar, V), QT = c * c - Dot(V, V);
  const double root = std::sqrt(QQ * QQ + S2 * QT);
  tau0 = QQ > 0.0 ? S2 / (root + QQ) : (root - QQ) / QT;
  double toward[3];
  for (int i = 0; i < 3; ++i) toward[i] = x0[i] - (rotor.hub_position[i] - V[i] * tau0);
  const double dist = std::sqrt(Dot(toward, toward));
  m0 = dist > 0.0 ? Dot(V, toward) / (c * dist) : 0.0;
}

int Kmax(int M, int B) { return (M % (2 * B) == 0) ? M / (2 * B) - 1 : M / (2 * B); }

}  // namespace

Heron1Coefficients Heron1BaselinePhaseOne(const Rotor& rotor) {
  return ComputeHeron1Coefficients(rotor, Geometry::kCorrect);
}

void Heron1BaselineObserver(const Rotor& rotor, const Heron1Coefficients& coefficients, double c,
                            const Vec3& observer, double* C, double* S) {
  const double* V = rotor.hub_velocity.data();
  const int B = rotor.num_blades, M = rotor.heron1.M, samples = M / B;
  const double T = 2.0 * kPi / (rotor.omega * B);   // item 15a
  const double dT = 2.0 * kPi / (rotor.omega * M);  // item 15b
  const int KX = coefficients.KX, KF = coefficients.KF;
  double tau_hub, m0;
  RetardedHub(rotor, observer, c, tau_hub, m0);
  std::vector<double> history(samples);
  for (int m = 0; m < samples; ++m) {
    const double t = m * dT;
    double xo[3];  // item 16
    for (int i = 0; i < 3; ++i) xo[i] = observer[i] + V[i] * (t - 0.5 * T);
    double p = 0.0;
    for (int b = 0; b < B; ++b) {
      const double psi_b = rotor.psi0 + 2.0 * kPi * b / B;  // item 17
      double tau1 = tau_hub;
      for (std::size_t n = 0; n < coefficients.stations.size(); ++n) {
        const Heron1Station& st = coefficients.stations[n];
        // Statements 210-260: every quantity synthesised at every iteration.
        int kk = 1;
        for (int iter = 1; iter <= 51; ++iter) {
          const double tau0 = tau1;
          const State s = Synthesise(rotor, st, psi_b, t - tau0, kk, KF);
          const double d[3] = {xo[0] - s.y[0], xo[1] - s.y[1], xo[2] - s.y[2]};
          tau1 = std::sqrt(Dot(d, d)) / c;
          const double er = std::abs(tau1 - tau0);
          if (er > 1e-3) kk = 1;
          else if (er > 1e-4) kk = 3;
          else if (er > 5e-5) kk = 10;
          else if (er > 1e-5) kk = 20;
          else if (kk == KX) break;
          else kk = KX;
          kk = std::min(kk, KX);
        }
        const State s = Synthesise(rotor, st, psi_b, t - tau1, KX, KF);
        double rv[3];
        for (int i = 0; i < 3; ++i) rv[i] = xo[i] - s.y[i];
        p += Pressure(rv, std::sqrt(Dot(rv, rv)), s, c);
      }
    }
    history[m] = p;
  }
  // Item 38.
  for (int k = 1; k <= Kmax(M, B); ++k) {
    double cs = 0.0, sn = 0.0;
    for (int m = 0; m < samples; ++m) {
      const double arg = 2.0 * kPi * static_cast<double>((static_cast<long>(m) * k) % samples) / samples;
      cs += history[m] * std::cos(arg);
      sn += history[m] * std::sin(arg);
    }
    C[k - 1] = 2.0 * B / M * cs;
    S[k - 1] = 2.0 * B / M * sn;
  }
}

BaselineSpectra Heron1BaselineRun(const Case& rc, int h) {
  const Rotor& rotor = rc.rotors[h];
  const Heron1Coefficients coefficients = Heron1BaselinePhaseOne(rotor);
  BaselineSpectra out;
  const int K = Kmax(rotor.heron1.M, rotor.num_blades);
  out.num_harmonics = K;
  const std::size_t J = rc.observers.size();
  out.frequency_hz.resize(J * K);
  out.p_cos_pa.resize(J * K);
  out.p_sin_pa.resize(J * K);
  const double bpf = rotor.num_blades * rotor.omega / (2.0 * kPi);
  for (std::size_t j = 0; j < J; ++j) {
    Heron1BaselineObserver(rotor, coefficients, rc.c0, rc.observers[j].position,
                           &out.p_cos_pa[j * K], &out.p_sin_pa[j * K]);
    double tau0, m0;
    RetardedHub(rotor, rc.observers[j].position, rc.c0, tau0, m0);
    for (int k = 1; k <= K; ++k) out.frequency_hz[j * K + k - 1] = k * bpf / (1.0 - m0);
  }
  return out;
}

}  // namespace heron::bench
