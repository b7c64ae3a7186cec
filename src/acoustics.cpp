#include "heron/acoustics.hpp"

#include <algorithm>

namespace heron {

namespace {

double Dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// cos and sin of k theta, k = 1..K, by the angle-addition recurrence,
// accumulated with weight w into (C, S).
inline void AccumulateHarmonics(double theta, double w, int K, double* C, double* S) {
  const double c1 = std::cos(theta), s1 = std::sin(theta);
  double ck = c1, sk = s1;
  for (int k = 0; k < K; ++k) {
    C[k] += w * ck;
    S[k] += w * sk;
    const double cn = ck * c1 - sk * s1;
    sk = sk * c1 + ck * s1;
    ck = cn;
  }
}

}  // namespace

HubRetardation RetardHub(const Rotor& rotor, const Vec3& observer, double c0) {
  const double* V = rotor.hub_velocity.data();
  double xbar[3];  // hub minus observer (list item 8)
  for (int i = 0; i < 3; ++i) xbar[i] = rotor.hub_position[i] - observer[i];
  const double S2 = Dot(xbar, xbar);
  const double V2 = Dot(V, V);
  const double QQ = Dot(xbar, V);
  const double QT = c0 * c0 - V2;  // c^2 - V^2 (the listing's C*C+V*V is a typo)
  HubRetardation h;
  // Item 11, written as S^2 / (sqrt(.) + QQ) where QQ > 0 to avoid cancellation.
  const double root = std::sqrt(QQ * QQ + S2 * QT);
  h.tau0 = QQ > 0.0 ? S2 / (root + QQ) : (root - QQ) / QT;
  double toward[3];
  for (int i = 0; i < 3; ++i) {
    h.retarded_hub[i] = rotor.hub_position[i] - V[i] * h.tau0;  // item 14
    toward[i] = observer[i] - h.retarded_hub[i];
  }
  const double dist = std::sqrt(Dot(toward, toward));
  h.mach = dist > 0.0 ? Dot(V, toward) / (c0 * dist) : 0.0;
  // Items 12-13 as programmed: xbar'_H = xbar_H + V tau0, M0 = V.xbar'_H / (c^2 tau0).
  double xbarp[3];
  for (int i = 0; i < 3; ++i) xbarp[i] = xbar[i] + V[i] * h.tau0;
  h.mach_1969 = h.tau0 > 0.0 ? Dot(V, xbarp) / (c0 * c0 * h.tau0) : 0.0;
  return h;
}

void SourceTimeSpectrum(const Rotor& rotor, const SourceTable& table, double c0,
                        const Vec3& observer, int stride, int K, double* C, double* S,
                        double* C_half, double* S_half, KernelDiagnostics& diagnostics) {
  const double* V = rotor.hub_velocity.data();
  const int B = rotor.num_blades;
  const double T = 2.0 * kPi / (rotor.omega * B);
  const double w = rotor.omega * B;  // 2 pi / T
  const double c2mV2 = c0 * c0 - Dot(V, V);
  // Observer minus hub at source time tau, less the hub-relative source
  // position, is independent of tau: X_0 - V T/2 - X_H0.
  double base[3];
  for (int i = 0; i < 3; ++i) base[i] = observer[i] - V[i] * 0.5 * T - rotor.hub_position[i];

  std::fill(C, C + K, 0.0);
  std::fill(S, S + K, 0.0);
  std::fill(C_half, C_half + K, 0.0);
  std::fill(S_half, S_half + K, 0.0);
  const int N = table.num_samples;
  const int used = N / stride;
  for (int n = 0; n < table.num_stations; ++n) {
    const std::size_t row = static_cast<std::size_t>(n) * N;
    for (int q = 0; q < used; ++q) {
      const std::size_t i = row + static_cast<std::size_t>(q) * stride;
      const double tau = static_cast<double>(q) * stride * table.dtau;
      const double wv[3] = {base[0] - table.yx[i], base[1] - table.yy[i], base[2] - table.yz[i]};
      // (c^2 - V^2) u^2 - 2 (w.V) u - |w|^2 = 0 for the propagation time u,
      // positive root in the form without cancellation for V < c / sqrt(2).
      const double wV = Dot(wv, V), ww = Dot(wv, wv);
      const double u = ww / (std::sqrt(wV * wV + c2mV2 * ww) - wV);
      const double r_vec[3] = {wv[0] + V[0] * u, wv[1] + V[1] * u, wv[2] + V[2] * u};
      const double r = c0 * u;
      const double v[3] = {table.vx[i], table.vy[i], table.vz[i]};
      const double a[3] = {table.ax[i], table.ay[i], table.az[i]};
      const double l[3] = {table.lx[i], table.ly[i], table.lz[i]};
      const double ld[3] = {table.ldx[i], table.ldy[i], table.ldz[i]};
      double D;
      const double p = CompactLoadingPressure(r_vec, r, v, a, l, ld, c0, &D);
      diagnostics.Note(n, D, r);
      const double weight = p * D;  // dt / dtau = 1 - M_r
      const double theta = w * (tau + u);
      AccumulateHarmonics(theta, weight, K, C, S);
      if ((q & 1) == 0) AccumulateHarmonics(theta, weight, K, C_half, S_half);
    }
  }
  // (2 / T) dtau_used = 2 B / used.
  const double scale = 2.0 * B / used, scale_half = 2.0 * B / (used / 2);
  for (int k = 0; k < K; ++k) {
    C[k] *= scale;
    S[k] *= scale;
    C_half[k] *= scale_half;
    S_half[k] *= scale_half;
    if (!std::isfinite(C[k]) || !std::isfinite(S[k])) diagnostics.non_finite = true;
  }
}

void RetardedTimeSpectrum(const Rotor& rotor, const std::vector<StationModel>& stations,
                          Geometry geometry, double c0, const Vec3& observer,
                          std::span<const double> nodes, std::span<const double> weights, int K,
                          double* C, double* S, KernelDiagnostics& diagnostics) {
  const double* V = rotor.hub_velocity.data();
  const int B = rotor.num_blades;
  const double T = 2.0 * kPi / (rotor.omega * B);
  const double w = 2.0 * kPi / T;
  std::fill(C, C + K, 0.0);
  std::fill(S, S + K, 0.0);
  const HubRetardation hub = RetardHub(rotor, observer, c0);
  for (std::size_t it = 0; it < nodes.size(); ++it) {
    const double t = nodes[it];
    double xo[3];
    for (int i = 0; i < 3; ++i) xo[i] = observer[i] + V[i] * (t - 0.5 * T);
    double p = 0.0;
    for (int b = 0; b < B; ++b) {
      const double psi_b = rotor.psi0 + 2.0 * kPi * b / B;
      double tau = t - hub.tau0;  // warm start: the hub, then the previous station
      for (int n = 0; n < static_cast<int>(stations.size()); ++n) {
        SourceState s{};
        double r_vec[3] = {0, 0, 0}, r = 0.0;
        bool converged = false;
        for (int iter = 0; iter < 60 && !converged; ++iter) {
          s = EvaluateExactSource(rotor, stations[n], psi_b, tau, geometry);
          for (int i = 0; i < 3; ++i) r_vec[i] = xo[i] - s.y[i];
          r = std::sqrt(Dot(r_vec, r_vec));
          // g(tau) = c (t - tau) - |x_o - y(tau)|, g' = -c (1 - M_r).
          const double g = c0 * (t - tau) - r;
          const double dg = -c0 + Dot(r_vec, s.v) / r;
          const double step = g / dg;
          tau -= step;
          converged = std::abs(step) <= 1e-13 * std::max(t - tau, 1e-6);
        }
        if (!converged) {
          diagnostics.emission_failed = true;
          diagnostics.emission_failed_station = n;
          continue;
        }
        s = EvaluateExactSource(rotor, stations[n], psi_b, tau, geometry);
        for (int i = 0; i < 3; ++i) r_vec[i] = xo[i] - s.y[i];
        r = std::sqrt(Dot(r_vec, r_vec));
        double D;
        p += CompactLoadingPressure(r_vec, r, s.v, s.a, s.l, s.ldot, c0, &D);
        diagnostics.Note(n, D, r);
      }
    }
    AccumulateHarmonics(w * t, p * weights[it], K, C, S);
  }
  for (int k = 0; k < K; ++k) {
    C[k] *= 2.0 / T;
    S[k] *= 2.0 / T;
    if (!std::isfinite(C[k]) || !std::isfinite(S[k])) diagnostics.non_finite = true;
  }
}

void UniformNodes(double T, int count, std::vector<double>& nodes, std::vector<double>& weights) {
  nodes.resize(count);
  weights.assign(count, T / count);
  for (int i = 0; i < count; ++i) nodes[i] = T * i / count;
}

void GaussLegendreNodes(double T, int count, std::vector<double>& nodes,
                        std::vector<double>& weights) {
  nodes.resize(count);
  weights.resize(count);
  for (int i = 0; i < count; ++i) {
    // Newton on P_n from the Chebyshev-like initial guess.
    double x = std::cos(kPi * (i + 0.75) / (count + 0.5));
    double dp = 1.0;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= count; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = count * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    nodes[i] = 0.5 * T * (1.0 - x);
    weights[i] = T / ((1.0 - x * x) * dp * dp);
  }
}

int Heron1HarmonicCount(int M, int B) {
  // Table II: the integral part of M/2B, or M/2B - 1 when M/2B is whole.
  return (M % (2 * B) == 0) ? M / (2 * B) - 1 : M / (2 * B);
}

void Heron1Spectrum(const Rotor& rotor, const Heron1Coefficients& coefficients, double c0,
                    const Vec3& observer, std::span<double> history, double* C, double* S,
                    KernelDiagnostics& diagnostics) {
  const double* V = rotor.hub_velocity.data();
  const int B = rotor.num_blades;
  const int M = rotor.heron1.M;
  const int samples = M / B;
  const double T = 2.0 * kPi / (rotor.omega * B);  // item 15a
  const double dT = 2.0 * kPi / (rotor.omega * M);  // item 15b
  const int KX = coefficients.KX, KF = coefficients.KF;
  const HubRetardation hub = RetardHub(rotor, observer, c0);
  const int N = static_cast<int>(coefficients.stations.size());

  for (int m = 0; m < samples; ++m) {
    const double t = m * dT;
    double xo[3];  // item 16
    for (int i = 0; i < 3; ++i) xo[i] = observer[i] + V[i] * (t - 0.5 * T);
    double p = 0.0;
    for (int b = 0; b < B; ++b) {
      const double psi_b = rotor.psi0 + 2.0 * kPi * b / B;  // item 17
      double tau1 = hub.tau0;  // the hub's propagation time starts the first station
      for (int n = 0; n < N; ++n) {
        // Report 3.2.2 and the listing (statements 210-260): tau <- |x_o - y(t - tau)| / c,
        // with 1, 3, 10, 20 position harmonics admitted as the change falls
        // below 1e-3, 1e-4, 5e-5, 1e-5 s, never more than KX, ending when the
        // change is below 1e-5 s with all KX harmonics.
        int kk = 1;
        bool done = false;
        for (int iter = 1; !done; ++iter) {
          const double tau0 = tau1;
          double y[3];
          Heron1Position(rotor, coefficients, n, psi_b, t - tau0, kk, y);
          const double d[3] = {xo[0] - y[0], xo[1] - y[1], xo[2] - y[2]};
          tau1 = std::sqrt(Dot(d, d)) / c0;
          if (iter > 50) {
            diagnostics.emission_failed = true;
            diagnostics.emission_failed_station = n;
            break;
          }
          const double er = std::abs(tau1 - tau0);
          if (er > 1e-3) kk = 1;
          else if (er > 1e-4) kk = 3;
          else if (er > 5e-5) kk = 10;
          else if (er > 1e-5) kk = 20;
          else if (kk == KX) done = true;
          else kk = KX;
          kk = std::min(kk, KX);
        }
        const double tp = t - tau1;
        const SourceState s = EvaluateHeron1Source(rotor, coefficients, n, psi_b, tp, KX, KF);
        double r_vec[3];
        for (int i = 0; i < 3; ++i) r_vec[i] = xo[i] - s.y[i];
        const double r = std::sqrt(Dot(r_vec, r_vec));
        double D;
        p += CompactLoadingPressure(r_vec, r, s.v, s.a, s.l, s.ldot, c0, &D);
        diagnostics.Note(n, D, r);
      }
    }
    history[m] = p;
  }
  // Item 38: C = (2B/M) sum_m p_m cos(m k 2 pi B / M), likewise S.
  const int kmax = Heron1HarmonicCount(M, B);
  for (int k = 1; k <= kmax; ++k) {
    double c = 0.0, s = 0.0;
    for (int m = 0; m < samples; ++m) {
      const double arg = 2.0 * kPi * static_cast<double>((static_cast<long>(m) * k) % samples) / samples;
      c += history[m] * std::cos(arg);
      s += history[m] * std::sin(arg);
    }
    C[k - 1] = 2.0 * B / M * c;
    S[k - 1] = 2.0 * B / M * s;
    if (!std::isfinite(C[k - 1]) || !std::isfinite(S[k - 1])) diagnostics.non_finite = true;
  }
}

}  // namespace heron
