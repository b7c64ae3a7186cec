#include "heron/acoustics.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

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

namespace {

// Samples processed together: one vector register of doubles. The kernels are
// written with GCC's generic vector types (one VecD = kLanes doubles), which
// the compiler maps onto the target's registers: SSE2 at the x86-64 baseline,
// AVX or AVX-512 with -march=native. No intrinsics, no library calls. Wider
// blocks than the registers only spill (measured: BENCHMARKS.md).
#if defined(__AVX512F__)
constexpr int kLanes = 8;
#elif defined(__AVX__)
constexpr int kLanes = 4;
#else
constexpr int kLanes = 2;
#endif
typedef double VecD __attribute__((vector_size(kLanes * sizeof(double))));
typedef std::int64_t VecMask __attribute__((vector_size(kLanes * sizeof(double))));
// The helpers below pass VecD by value; they have internal linkage and are
// inlined, so the "ABI changes with AVX-512" note of -Wpsabi does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

inline VecD Load(const double* p) {
  VecD v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void Store(double* p, VecD v) { std::memcpy(p, &v, sizeof v); }
inline VecD Splat(double x) {
  VecD v;
  for (int l = 0; l < kLanes; ++l) v[l] = x;
  return v;
}
inline VecD Sqrt(VecD x) {
  VecD r;
  for (int l = 0; l < kLanes; ++l) r[l] = std::sqrt(x[l]);
  return r;
}
inline VecD Min(VecD a, VecD b) { return a < b ? a : b; }

constexpr double kTwoOverPi = 0.636619772367581343076;
// pi/2 in three parts; the first two have 33 significant bits, so n times
// them is exact for |n| < 2^20.
constexpr double kPio2a = 1.57079632673412561417e+00;
constexpr double kPio2b = 6.07710050630396597660e-11;
constexpr double kPio2c = 2.02226624879595063154e-21;
constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer

// Taylor polynomials of sin (odd) and cos (even) on |r| <= pi/4 (truncation
// below 1e-18 there).
template <typename T>
inline void SinCosPolynomials(T r, T& sp, T& cp) {
  const T r2 = r * r;
  sp = r * (1.0 + r2 * (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 +
       r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800.0 + r2 * (-1.0 / 1307674368000.0 +
       r2 * (1.0 / 355687428096000.0)))))))));
  cp = 1.0 + r2 * (-0.5 + r2 * (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 +
       r2 * (-1.0 / 3628800 + r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200.0 +
       r2 * (1.0 / 20922789888000.0))))))));
}

// sin and cos by Cody-Waite reduction to |r| <= pi/4, branch-free. The
// quadrant n mod 4 is taken in double arithmetic (q = n - 4 round(n / 4) in
// {-2, ..., 2}), so no 64-bit integer lane operation is needed and the
// vector form vectorises at the SSE2 baseline too.
inline void SinCosInline(double x, double& s, double& c) {
  const double n = (x * kTwoOverPi + kRound) - kRound;
  const double r = ((x - n * kPio2a) - n * kPio2b) - n * kPio2c;
  double sp, cp;
  SinCosPolynomials(r, sp, cp);
  const double q = n - 4.0 * ((n * 0.25 + kRound) - kRound);
  const bool swap = q * q == 1.0;               // q = 1 or 3 (mod 4)
  const double sv = swap ? cp : sp, cv = swap ? sp : cp;
  s = (q > 1.5 || q < -0.5) ? -sv : sv;         // q = 2 or 3 (mod 4)
  c = (q > 0.5 || q < -1.5) ? -cv : cv;         // q = 1 or 2 (mod 4)
}

inline void SinCosVec(VecD x, VecD& s, VecD& c) {
  const VecD n = (x * kTwoOverPi + kRound) - kRound;
  const VecD r = ((x - n * kPio2a) - n * kPio2b) - n * kPio2c;
  VecD sp, cp;
  SinCosPolynomials(r, sp, cp);
  const VecD q = n - 4.0 * ((n * 0.25 + kRound) - kRound);
  const VecMask swap = q * q == 1.0;
  const VecD sv = swap ? cp : sp, cv = swap ? sp : cp;
  s = ((q > 1.5) | (q < -0.5)) ? -sv : sv;
  c = ((q > 0.5) | (q < -1.5)) ? -cv : cv;
}

}  // namespace

void SinCos(double x, double* s, double* c) { SinCosInline(x, *s, *c); }

std::size_t SourceTimeScratchSize(int K) { return 2 * static_cast<std::size_t>(kLanes) * K; }

void SourceTimeSpectrum(const Rotor& rotor, const SourceTable& table, double c0,
                        const Vec3& observer, int K, double* C, double* S, double* C_half,
                        double* S_half, std::span<double> scratch, KernelDiagnostics& diagnostics) {
  const double Vx = rotor.hub_velocity[0], Vy = rotor.hub_velocity[1], Vz = rotor.hub_velocity[2];
  const int B = rotor.num_blades;
  const double T = 2.0 * kPi / (rotor.omega * B);
  const double w = rotor.omega * B;  // 2 pi / T
  const double c2mV2 = c0 * c0 - (Vx * Vx + Vy * Vy + Vz * Vz), inv_c2mV2 = 1.0 / c2mV2;
  const double inv_c = 1.0 / c0, inv_4pi = 1.0 / (4.0 * kPi);
  // Observer minus hub at source time tau, less the hub-relative source
  // position, does not depend on tau: X_0 - V T/2 - X_H0.
  const double bx = observer[0] - Vx * 0.5 * T - rotor.hub_position[0];
  const double by = observer[1] - Vy * 0.5 * T - rotor.hub_position[1];
  const double bz = observer[2] - Vz * 0.5 * T - rotor.hub_position[2];
  // Phases are taken relative to a reference propagation time and rotated
  // back at the end, so the polynomial sincos sees small arguments.
  const double u_ref = std::sqrt(bx * bx + by * by + bz * bz) * inv_c;

  double* __restrict acc_c = scratch.data();
  double* __restrict acc_s = scratch.data() + static_cast<std::size_t>(kLanes) * K;
  std::fill(scratch.begin(), scratch.begin() + SourceTimeScratchSize(K), 0.0);
  VecD lane;
  for (int l = 0; l < kLanes; ++l) lane[l] = l;
  const int N = table.num_samples;
  for (int n = 0; n < table.num_stations; ++n) {
    const std::size_t row = static_cast<std::size_t>(n) * N;
    const double* yx = table.yx.data() + row;
    const double* yy = table.yy.data() + row;
    const double* yz = table.yz.data() + row;
    const double* vx = table.vx.data() + row;
    const double* vy = table.vy.data() + row;
    const double* vz = table.vz.data() + row;
    const double* ax = table.ax.data() + row;
    const double* ay = table.ay.data() + row;
    const double* az = table.az.data() + row;
    const double* lx = table.lx.data() + row;
    const double* ly = table.ly.data() + row;
    const double* lz = table.lz.data() + row;
    const double* ldx = table.ldx.data() + row;
    const double* ldy = table.ldy.data() + row;
    const double* ldz = table.ldz.data() + row;
    VecD min_d = Splat(std::numeric_limits<double>::infinity()), min_r = min_d;
    // U vectors of samples at a time: U independent chains hide the latency
    // of the square root, the divisions and the recurrence in k.
    auto block = [&]<int U>(int q0) {
      VecD wc[U], ws[U], c1[U], s1[U];
#pragma GCC unroll 1
      for (int b = 0; b < U; ++b) {
        const int q = q0 + b * kLanes;
        const VecD wx = bx - Load(yx + q), wy = by - Load(yy + q), wz = bz - Load(yz + q);
        // (c^2 - V^2) u^2 - 2 (w.V) u - |w|^2 = 0 for the propagation time u;
        // the sum form loses at most one bit for V < c / 2.
        const VecD wV = wx * Vx + wy * Vy + wz * Vz, ww = wx * wx + wy * wy + wz * wz;
        const VecD u = (wV + Sqrt(wV * wV + ww * c2mV2)) * inv_c2mV2;
        const VecD r = c0 * u, inv_r = 1.0 / r;
        const VecD nx = (wx + Vx * u) * inv_r, ny = (wy + Vy * u) * inv_r, nz = (wz + Vz * u) * inv_r;
        // Compact F1A, as CompactLoadingPressure.
        const VecD svx = Load(vx + q), svy = Load(vy + q), svz = Load(vz + q);
        const VecD slx = Load(lx + q), sly = Load(ly + q), slz = Load(lz + q);
        const VecD Mr = (nx * svx + ny * svy + nz * svz) * inv_c;
        const VecD M2 = (svx * svx + svy * svy + svz * svz) * (inv_c * inv_c);
        const VecD Mdot_r = (nx * Load(ax + q) + ny * Load(ay + q) + nz * Load(az + q)) * inv_c;
        const VecD l_r = nx * slx + ny * sly + nz * slz;
        const VecD ldot_r = nx * Load(ldx + q) + ny * Load(ldy + q) + nz * Load(ldz + q);
        const VecD l_M = (slx * svx + sly * svy + slz * svz) * inv_c;
        // dt / dtau = (1 - M_r) / (1 - M_o,r), with M_o,r = n.V / c of the
        // observer, which moves with the hub; one division gives both inverses.
        const VecD D = 1.0 - Mr, E = 1.0 - (nx * Vx + ny * Vy + nz * Vz) * inv_c;
        const VecD inv_DE = 1.0 / (D * E), inv_D = E * inv_DE;
        const VecD far = (ldot_r + l_r * Mdot_r * inv_D) * inv_c * inv_r;
        const VecD near = (l_r * (1.0 - M2) * inv_D - l_M) * inv_r * inv_r;
        // p dt / dtau, p = (far + near) / (4 pi D^2).
        const VecD weight = (far + near) * inv_DE * inv_4pi;
        SinCosVec(w * ((q + lane) * table.dtau + (u - u_ref)), s1[b], c1[b]);
        min_d = Min(min_d, D);
        min_r = Min(min_r, r);
        wc[b] = weight * c1[b];
        ws[b] = weight * s1[b];
      }
      // weight cos(k theta), weight sin(k theta) by rotation in k (the
      // angle-addition recurrence applied to the weighted pair). Lane l of
      // every vector holds samples of the parity of l (kLanes is even).
      for (int k = 0; k < K; ++k) {
        double* ac = acc_c + static_cast<std::size_t>(k) * kLanes;
        double* as = acc_s + static_cast<std::size_t>(k) * kLanes;
        VecD sc = wc[0], ss = ws[0];
        for (int b = 1; b < U; ++b) { sc += wc[b]; ss += ws[b]; }
        Store(ac, Load(ac) + sc);
        Store(as, Load(as) + ss);
        for (int b = 0; b < U; ++b) {
          const VecD cn = wc[b] * c1[b] - ws[b] * s1[b];
          ws[b] = ws[b] * c1[b] + wc[b] * s1[b];
          wc[b] = cn;
        }
      }
    };
    // Groups of 16 samples, then one of 8 if N is an odd multiple of 8.
    constexpr int kWide = 16 / kLanes, kNarrow = 8 / kLanes;
    int q0 = 0;
    for (; q0 + 16 <= N; q0 += 16) block.template operator()<kWide>(q0);
    for (; q0 < N; q0 += 8) block.template operator()<kNarrow>(q0);
    double station_d = min_d[0], station_r = min_r[0];
    for (int l = 1; l < kLanes; ++l) {
      station_d = std::min(station_d, min_d[l]);
      station_r = std::min(station_r, min_r[l]);
    }
    diagnostics.Note(n, station_d, station_r);
  }
  // (2 / T) dtau = 2 B / N; even lanes are the even samples (N and the lane
  // blocks are multiples of kLanes).
  const double scale = 2.0 * B / N, scale_half = 2.0 * B / (N / 2);
  for (int k = 0; k < K; ++k) {
    double c = 0.0, s = 0.0, ch = 0.0, sh = 0.0;
    for (int l = 0; l < kLanes; ++l) {
      c += acc_c[k * kLanes + l];
      s += acc_s[k * kLanes + l];
      if ((l & 1) == 0) { ch += acc_c[k * kLanes + l]; sh += acc_s[k * kLanes + l]; }
    }
    // Undo the reference phase: sum w e^{i k theta} = e^{i k w u_ref} sum w e^{i k theta'}.
    const double rc = std::cos((k + 1) * w * u_ref), rs = std::sin((k + 1) * w * u_ref);
    C[k] = scale * (rc * c - rs * s);
    S[k] = scale * (rs * c + rc * s);
    C_half[k] = scale_half * (rc * ch - rs * sh);
    S_half[k] = scale_half * (rs * ch + rc * sh);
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

namespace {

// heron1 mode, periodic rotors: the 1969 iteration of every (sample, blade)
// chain, vectorised across chains. Chain c = m B + b (sample m, blade b)
// walks the stations in order, each station starting from the previous one's
// retarded time, exactly as the listing; the chains are independent, so for
// each station the chains still iterating are processed together, kLanes at
// a time, grouped by their current harmonic count kk so that every chain
// sums exactly its own kk harmonics (same kk sequence, same stopping rule as
// the listing; only rounding differs). The series are in fixed axes
// (Heron1FixedAxes, rotated in Phase I), and with the observer moving with
// the hub
//   x_o(t) - y(t - tau) = (X_0 - X_H0 - V T/2) + V tau - X(psi),
//   psi = psi_b + Omega t - Omega tau,
// so each iteration is one sincos, the recurrence in k and one square root.
constexpr int kChainBlock = 64;  // chains per block (stack arrays); a multiple of 8

void Heron1PeriodicHistory(const Rotor& rotor, const Heron1Coefficients& co, double c0,
                           const Vec3& observer, const HubRetardation& hub, double* history,
                           KernelDiagnostics& diagnostics) {
  const Heron1FixedAxes& fx = co.fixed;
  const double* V = rotor.hub_velocity.data();
  const int B = rotor.num_blades, M = rotor.heron1.M, samples = M / B, chains = samples * B;
  const double omega = rotor.omega;
  const double T = 2.0 * kPi / (omega * B), dT = 2.0 * kPi / (omega * M);
  const double inv_c = 1.0 / c0, inv_c2 = inv_c * inv_c, inv_4pi = 1.0 / (4.0 * kPi);
  const double bx = observer[0] - rotor.hub_position[0] - V[0] * 0.5 * T;
  const double by = observer[1] - rotor.hub_position[1] - V[1] * 0.5 * T;
  const double bz = observer[2] - rotor.hub_position[2] - V[2] * 0.5 * T;
  const double Vx = V[0], Vy = V[1], Vz = V[2];
  const int KX = co.KX, KF = co.KF, KM = fx.K;
  const int N = fx.num_stations;
  // The harmonic counts the listing admits, by level (change above 1e-3,
  // 1e-4, 5e-5, 1e-5 s, or below), never more than KX; chains are grouped by
  // their count (levels giving the same count share a group).
  int level_count[5], level_group[5], group_count[5], num_groups = 0;
  {
    const int wanted[5] = {1, 3, 10, 20, KX};
    for (int lv = 0; lv < 5; ++lv) {
      level_count[lv] = std::min(wanted[lv], KX);
      if (num_groups == 0 || level_count[lv] != group_count[num_groups - 1]) {
        group_count[num_groups++] = level_count[lv];
      }
      level_group[lv] = num_groups - 1;
    }
  }
  const int kx_group = num_groups - 1;  // the group of KX harmonics
  std::fill(history, history + samples, 0.0);

  alignas(64) double psic[kChainBlock], tau[kChainBlock], tau_new[kChainBlock], p[kChainBlock];
  alignas(64) double p_station[kChainBlock];
  int group[kChainBlock], iter[kChainBlock], failed[kChainBlock];
  constexpr int kUnroll = 4;  // vectors of chains interleaved in the iteration
  constexpr int kBucket = kChainBlock + kUnroll * kLanes;
  int bucket[2][5][kBucket], bucket_size[2][5];

  // One fixed-point step for U vectors of chains (lanes listed in `ids`), all
  // with kq harmonics: tau_new <- |x_o - y(t - tau)| / c.
  auto step = [&]<int U>(const double* P, const int* ids, int kq) {
    VecD t0[U], c1[U], s1[U], ck[U], sk[U], X[U], Y[U], Z[U];
    for (int u = 0; u < U; ++u) {
      alignas(64) double tl[kLanes], pl[kLanes];
      for (int l = 0; l < kLanes; ++l) {
        tl[l] = tau[ids[u * kLanes + l]];
        pl[l] = psic[ids[u * kLanes + l]];
      }
      t0[u] = Load(tl);
      const VecD pc = Load(pl);
      SinCosVec(pc - omega * t0[u], s1[u], c1[u]);
      ck[u] = c1[u];
      sk[u] = s1[u];
      X[u] = Splat(P[0]);
      Y[u] = Splat(P[1]);
      Z[u] = Splat(P[2]);
    }
    for (int k = 1; k <= kq; ++k) {
      const double* Pk = P + 6 * k;
      for (int u = 0; u < U; ++u) {
        X[u] += Pk[0] * ck[u] + Pk[3] * sk[u];
        Y[u] += Pk[1] * ck[u] + Pk[4] * sk[u];
        Z[u] += Pk[2] * ck[u] + Pk[5] * sk[u];
        const VecD cn = ck[u] * c1[u] - sk[u] * s1[u];
        sk[u] = sk[u] * c1[u] + ck[u] * s1[u];
        ck[u] = cn;
      }
    }
    for (int u = 0; u < U; ++u) {
      const VecD dx = (bx + Vx * t0[u]) - X[u], dy = (by + Vy * t0[u]) - Y[u],
                 dz = (bz + Vz * t0[u]) - Z[u];
      const VecD t1 = Sqrt(dx * dx + dy * dy + dz * dz) * inv_c;
      for (int l = 0; l < kLanes; ++l) tau_new[ids[u * kLanes + l]] = t1[l];
    }
  };

  for (int first = 0; first < chains; first += kChainBlock) {
    const int nc = std::min(kChainBlock, chains - first);
    const int padded = (nc + kLanes - 1) / kLanes * kLanes;
    for (int i = 0; i < padded; ++i) {
      const int c = first + std::min(i, nc - 1);  // padding lanes repeat the last chain
      const int m = c / B, b = c % B;
      const double t = m * dT;
      const double psi_b = rotor.psi0 + 2.0 * kPi * b / B;  // item 17
      psic[i] = psi_b + omega * t;
      tau[i] = hub.tau0;  // the hub's propagation time starts the first station
      p[i] = 0.0;
      failed[i] = -1;
    }
    for (int n = 0; n < N; ++n) {
      const double* P = fx.position.data() + static_cast<std::size_t>(n) * (KM + 1) * 6;
      const double* F = fx.force.data() + static_cast<std::size_t>(n) * (KM + 1) * 6;
      // Report 3.2.2 and the listing (statements 210-260): tau <- |x_o - y(t - tau)| / c,
      // with 1, 3, 10, 20 position harmonics admitted as the change falls
      // below 1e-3, 1e-4, 5e-5, 1e-5 s, never more than KX, ending when the
      // change is below 1e-5 s with all KX harmonics.
      int cur = 0;
      for (int g = 0; g < num_groups; ++g) bucket_size[cur][g] = 0;
      for (int i = 0; i < nc; ++i) {
        group[i] = level_group[0];
        iter[i] = 1;
        bucket[cur][group[i]][bucket_size[cur][group[i]]++] = i;
      }
      for (;;) {
        int remaining = 0;
        for (int g = 0; g < num_groups; ++g) {
          int size = bucket_size[cur][g];
          if (size == 0) continue;
          remaining += size;
          int* ids = bucket[cur][g];
          // Whole vectors: the last chain repeated (it computes the same value again).
          while (size % kLanes != 0) { ids[size] = ids[size - 1]; ++size; }
          const int kq = group_count[g];
          int q = 0;
          for (; q + kUnroll * kLanes <= size; q += kUnroll * kLanes) step.template operator()<kUnroll>(P, ids + q, kq);
          for (; q + 2 * kLanes <= size; q += 2 * kLanes) step.template operator()<2>(P, ids + q, kq);
          for (; q < size; q += kLanes) step.template operator()<1>(P, ids + q, kq);
        }
        if (remaining == 0) break;
        const int next = 1 - cur;
        for (int g = 0; g < num_groups; ++g) bucket_size[next][g] = 0;
        for (int g = 0; g < num_groups; ++g) {
          const int* ids = bucket[cur][g];
          for (int a = 0; a < bucket_size[cur][g]; ++a) {
            const int i = ids[a];
            const double er = std::abs(tau_new[i] - tau[i]);
            tau[i] = tau_new[i];
            // The level by the listing's thresholds (a NaN change counts as
            // converged there too).
            const int lv = !(er > 1e-3) + !(er > 1e-4) + !(er > 5e-5) + !(er > 1e-5);
            const bool failing = iter[i] > 50;
            const bool done = failing || (lv == 4 && g == kx_group);
            failed[i] = failing ? n : failed[i];
            group[i] = level_group[lv];
            ++iter[i];
            if (!done) bucket[next][group[i]][bucket_size[next][group[i]]++] = i;
          }
        }
        cur = next;
      }
      for (int i = nc; i < padded; ++i) tau[i] = tau[nc - 1];
      // The source at the emission time from the truncated model (positions
      // with KX harmonics and two exact derivatives, forces with KF and one),
      // then eq. (1) + (2).
      VecD min_d = Splat(std::numeric_limits<double>::infinity()), min_r = min_d;
      for (int q = 0; q < padded; q += kLanes) {
        const VecD t1 = Load(tau + q);
        VecD s1, c1;
        SinCosVec(Load(psic + q) - omega * t1, s1, c1);
        VecD X = Splat(P[0]), Y = Splat(P[1]), Z = Splat(P[2]);
        VecD vX = Splat(0.0), vY = vX, vZ = vX, aX = vX, aY = vX, aZ = vX;
        VecD lX = Splat(F[0]), lY = Splat(F[1]), lZ = Splat(F[2]);
        VecD dX = vX, dY = vX, dZ = vX;
        VecD ck = c1, sk = s1;
        for (int k = 1; k <= KM; ++k) {
          const double kw = k * omega, k2w2 = kw * kw;
          if (k <= KX) {
            const double* Pk = P + 6 * k;
            const VecD ux = Pk[0] * ck + Pk[3] * sk, uy = Pk[1] * ck + Pk[4] * sk,
                       uz = Pk[2] * ck + Pk[5] * sk;
            X += ux; Y += uy; Z += uz;
            aX -= k2w2 * ux; aY -= k2w2 * uy; aZ -= k2w2 * uz;
            vX += kw * (Pk[3] * ck - Pk[0] * sk);
            vY += kw * (Pk[4] * ck - Pk[1] * sk);
            vZ += kw * (Pk[5] * ck - Pk[2] * sk);
          }
          if (k <= KF) {
            const double* Fk = F + 6 * k;
            lX += Fk[0] * ck + Fk[3] * sk;
            lY += Fk[1] * ck + Fk[4] * sk;
            lZ += Fk[2] * ck + Fk[5] * sk;
            dX += kw * (Fk[3] * ck - Fk[0] * sk);
            dY += kw * (Fk[4] * ck - Fk[1] * sk);
            dZ += kw * (Fk[5] * ck - Fk[2] * sk);
          }
          const VecD cn = ck * c1 - sk * s1;
          sk = sk * c1 + ck * s1;
          ck = cn;
        }
        vX += Vx; vY += Vy; vZ += Vz;
        const VecD rx = (bx + Vx * t1) - X, ry = (by + Vy * t1) - Y, rz = (bz + Vz * t1) - Z;
        const VecD r = Sqrt(rx * rx + ry * ry + rz * rz);
        // Compact F1A with unnormalised projections; r D = r - r.v / c, one
        // division gives 1 / r and 1 / D.
        const VecD rv = rx * vX + ry * vY + rz * vZ;
        const VecD ra = rx * aX + ry * aY + rz * aZ;
        const VecD rl = rx * lX + ry * lY + rz * lZ;
        const VecD rd = rx * dX + ry * dY + rz * dZ;
        const VecD M2 = (vX * vX + vY * vY + vZ * vZ) * inv_c2;
        const VecD l_M = (lX * vX + lY * vY + lZ * vZ) * inv_c;
        const VecD rD = r - rv * inv_c;
        const VecD q_inv = 1.0 / (r * rD);
        const VecD inv_r = rD * q_inv, inv_D = r * r * q_inv;
        const VecD l_r = rl * inv_r, ldot_r = rd * inv_r, Mdot_r = ra * inv_r * inv_c;
        const VecD far = (ldot_r + l_r * Mdot_r * inv_D) * inv_c * inv_r;
        const VecD near = (l_r * (1.0 - M2) * inv_D - l_M) * inv_r * inv_r;
        Store(p_station + q, (far + near) * inv_D * inv_D * inv_4pi);
        min_d = Min(min_d, rD * inv_r);
        min_r = Min(min_r, r);
      }
      for (int i = 0; i < nc; ++i) p[i] += p_station[i];
      double station_d = min_d[0], station_r = min_r[0];
      for (int l = 1; l < kLanes; ++l) {
        station_d = std::min(station_d, min_d[l]);
        station_r = std::min(station_r, min_r[l]);
      }
      diagnostics.Note(n, station_d, station_r);
    }
    for (int i = 0; i < nc; ++i) {
      history[(first + i) / B] += p[i];
      // The listing's order (sample, blade, station): the last failure named.
      if (failed[i] >= 0) {
        diagnostics.emission_failed = true;
        diagnostics.emission_failed_station = failed[i];
      }
    }
  }
}

}  // namespace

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

  if (IsPeriodic(rotor) && coefficients.fixed.num_stations == N && N > 0) {
    Heron1PeriodicHistory(rotor, coefficients, c0, observer, hub, history.data(), diagnostics);
  } else {
    // The general path: the attitude re-evaluated at every source time.
    for (int m = 0; m < samples; ++m) {
      const double t = m * dT;
      double xo[3];  // item 16
      for (int i = 0; i < 3; ++i) xo[i] = observer[i] + V[i] * (t - 0.5 * T);
      double p = 0.0;
      for (int b = 0; b < B; ++b) {
        const double psi_b = rotor.psi0 + 2.0 * kPi * b / B;  // item 17
        double tau1 = hub.tau0;  // the hub's propagation time starts the first station
        for (int n = 0; n < N; ++n) {
          // The iteration of Heron1PeriodicHistory (statements 210-260).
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
          const SourceState s = EvaluateHeron1Source(rotor, coefficients, n, psi_b, t - tau1, KX, KF);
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
  }
  // Item 38: C = (2B/M) sum_m p_m cos(m k 2 pi B / M), likewise S.
  // cos and sin of 2 pi i / (M / B) are tabulated once (i = m k mod M / B).
  const int kmax = Heron1HarmonicCount(M, B);
  constexpr int kTrigTable = 256;
  double cos_table[kTrigTable], sin_table[kTrigTable];
  const bool tabulate = samples <= kTrigTable;
  for (int i = 0; tabulate && i < samples; ++i) {
    const double arg = 2.0 * kPi * static_cast<double>(i) / samples;
    cos_table[i] = std::cos(arg);
    sin_table[i] = std::sin(arg);
  }
  for (int k = 1; k <= kmax; ++k) {
    double c = 0.0, s = 0.0;
    for (int m = 0; m < samples; ++m) {
      const long i = (static_cast<long>(m) * k) % samples;
      if (tabulate) {
        c += history[m] * cos_table[i];
        s += history[m] * sin_table[i];
      } else {
        const double arg = 2.0 * kPi * static_cast<double>(i) / samples;
        c += history[m] * std::cos(arg);
        s += history[m] * std::sin(arg);
      }
    }
    C[k - 1] = 2.0 * B / M * c;
    S[k - 1] = 2.0 * B / M * s;
    if (!std::isfinite(C[k - 1]) || !std::isfinite(S[k - 1])) diagnostics.non_finite = true;
  }
}

}  // namespace heron
