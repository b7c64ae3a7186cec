// The vectorised sample loops of Phase II, compiled once per instruction-set
// level (HERON_SIMD_LEVEL names the namespace; CMakeLists.txt sets it with
// the level's -m flags). See src/acoustics_simd.hpp for why every level
// gives the same bits, and why nothing here may have external linkage but
// the two entry points: only compiler builtins are called (no std::
// function or template, whose out-of-line copies the linker would share).

#include "acoustics_simd.hpp"

#include <cstdint>

#ifndef HERON_SIMD_LEVEL
#error "HERON_SIMD_LEVEL (sse2, avx2, avx512, native or generic) must be defined by the build"
#endif

namespace heron::simd::HERON_SIMD_LEVEL {
namespace {

constexpr double kPi = 3.14159265358979323846;

// One vector register of doubles at this level. GCC's generic vector types
// map onto SSE2, AVX2 or AVX-512 registers; no intrinsics, no library calls.
#if defined(__AVX512F__)
constexpr int kLanes = 8;
#elif defined(__AVX2__)
constexpr int kLanes = 4;
#else
constexpr int kLanes = 2;
#endif
static_assert(kLogicalLanes % kLanes == 0);
typedef double VecD __attribute__((vector_size(kLanes * sizeof(double))));
typedef std::int64_t VecMask __attribute__((vector_size(kLanes * sizeof(double))));
// The helpers pass VecD by value; they have internal linkage and are
// inlined, so the "ABI changes with AVX-512" note of -Wpsabi does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

inline VecD Load(const double* p) {
  VecD v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
inline void Store(double* p, VecD v) { __builtin_memcpy(p, &v, sizeof v); }
inline VecD Splat(double x) {
  VecD v;
  for (int l = 0; l < kLanes; ++l) v[l] = x;
  return v;
}
inline VecD Sqrt(VecD x) {
  VecD r;
  for (int l = 0; l < kLanes; ++l) r[l] = __builtin_sqrt(x[l]);
  return r;
}
inline VecD Min(VecD a, VecD b) { return a < b ? a : b; }
inline double Lowest(VecD v) {
  double m = v[0];
  for (int l = 1; l < kLanes; ++l) m = v[l] < m ? v[l] : m;
  return m;
}
inline int MinInt(int a, int b) { return a < b ? a : b; }

constexpr double kTwoOverPi = 0.636619772367581343076;
// pi/2 in three parts; the first two have 33 significant bits, so n times
// them is exact for |n| < 2^20.
constexpr double kPio2a = 1.57079632673412561417e+00;
constexpr double kPio2b = 6.07710050630396597660e-11;
constexpr double kPio2c = 2.02226624879595063154e-21;
constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer

// sin and cos by Cody-Waite reduction to |r| <= pi/4 and Taylor polynomials
// there (truncation below 1e-18), branch-free. The quadrant n mod 4 is taken
// in double arithmetic (q = n - 4 round(n / 4) in {-2, ..., 2}), so no 64-bit
// integer lane operation is needed and it vectorises at SSE2 too.
inline void SinCosVec(VecD x, VecD& s, VecD& c) {
  const VecD n = (x * kTwoOverPi + kRound) - kRound;
  const VecD r = ((x - n * kPio2a) - n * kPio2b) - n * kPio2c;
  const VecD r2 = r * r;
  const VecD sp = r * (1.0 + r2 * (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 +
                  r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800.0 + r2 * (-1.0 / 1307674368000.0 +
                  r2 * (1.0 / 355687428096000.0)))))))));
  const VecD cp = 1.0 + r2 * (-0.5 + r2 * (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 +
                  r2 * (-1.0 / 3628800 + r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200.0 +
                  r2 * (1.0 / 20922789888000.0))))))));
  const VecD q = n - 4.0 * ((n * 0.25 + kRound) - kRound);
  const VecMask swap = q * q == 1.0;  // q = 1 or 3 (mod 4)
  const VecD sv = swap ? cp : sp, cv = swap ? sp : cp;
  s = ((q > 1.5) | (q < -0.5)) ? -sv : sv;  // q = 2 or 3 (mod 4)
  c = ((q > 0.5) | (q < -1.5)) ? -cv : cv;  // q = 1 or 2 (mod 4)
}

}  // namespace

void SourceTimeAccumulate(const SourceTimeInputs& in, int K, double* __restrict acc_c,
                          double* __restrict acc_s, double* min_doppler, double* min_distance) {
  const double Vx = in.V[0], Vy = in.V[1], Vz = in.V[2];
  const double bx = in.b[0], by = in.b[1], bz = in.b[2];
  const double c0 = in.c0, w = in.w, u_ref = in.u_ref, dtau = in.dtau;
  const double c2mV2 = c0 * c0 - (Vx * Vx + Vy * Vy + Vz * Vz), inv_c2mV2 = 1.0 / c2mV2;
  const double inv_c = 1.0 / c0, inv_4pi = 1.0 / (4.0 * kPi);
  VecD lane;
  for (int l = 0; l < kLanes; ++l) lane[l] = l;
  const int N = in.num_samples;
  // Vectors per group of 8 samples (one logical-lane row of the sums).
  constexpr int G = kLogicalLanes / kLanes;
  for (int n = 0; n < in.num_stations; ++n) {
    const long row = static_cast<long>(n) * N;
    const double* yx = in.yx + row;
    const double* yy = in.yy + row;
    const double* yz = in.yz + row;
    const double* vx = in.vx + row;
    const double* vy = in.vy + row;
    const double* vz = in.vz + row;
    const double* ax = in.ax + row;
    const double* ay = in.ay + row;
    const double* az = in.az + row;
    const double* lx = in.lx + row;
    const double* ly = in.ly + row;
    const double* lz = in.lz + row;
    const double* ldx = in.ldx + row;
    const double* ldy = in.ldy + row;
    const double* ldz = in.ldz + row;
    VecD min_d = Splat(__builtin_inf()), min_r = min_d;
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
        // Compact F1A, as CompactLoadingPressure (include/heron/acoustics.hpp).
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
        SinCosVec(w * ((q + lane) * dtau + (u - u_ref)), s1[b], c1[b]);
        min_d = Min(min_d, D);
        min_r = Min(min_r, r);
        wc[b] = weight * c1[b];
        ws[b] = weight * s1[b];
      }
      // weight cos(k theta), weight sin(k theta) by rotation in k (the
      // angle-addition recurrence applied to the weighted pair). Sample
      // q0 + 8 g + l goes to logical lane l, the groups g in order.
      for (int k = 0; k < K; ++k) {
        double* ac = acc_c + static_cast<long>(k) * kLogicalLanes;
        double* as = acc_s + static_cast<long>(k) * kLogicalLanes;
        for (int j = 0; j < G; ++j) {
          VecD sc = wc[j], ss = ws[j];
          for (int g = 1; g < U / G; ++g) { sc += wc[j + g * G]; ss += ws[j + g * G]; }
          Store(ac + j * kLanes, Load(ac + j * kLanes) + sc);
          Store(as + j * kLanes, Load(as + j * kLanes) + ss);
        }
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
    min_doppler[n] = Lowest(min_d);
    min_distance[n] = Lowest(min_r);
  }
}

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
void Heron1History(const Heron1Inputs& in, double* history, double* min_doppler,
                   double* min_distance, int* failed_station) {
  constexpr int kChainBlock = 64;  // chains per block (stack arrays); a multiple of 8
  const int B = in.blades, samples = in.samples, chains = samples * B;
  const double omega = in.omega, dT = in.dT;
  const double inv_c = 1.0 / in.c0, inv_c2 = inv_c * inv_c, inv_4pi = 1.0 / (4.0 * kPi);
  const double bx = in.b[0], by = in.b[1], bz = in.b[2];
  const double Vx = in.V[0], Vy = in.V[1], Vz = in.V[2];
  const int KX = in.KX, KF = in.KF, KM = in.K;
  const int N = in.num_stations;
  // The harmonic counts the listing admits, by level (change above 1e-3,
  // 1e-4, 5e-5, 1e-5 s, or below), never more than KX; chains are grouped by
  // their count (levels giving the same count share a group).
  int level_count[5], level_group[5], group_count[5], num_groups = 0;
  {
    const int wanted[5] = {1, 3, 10, 20, KX};
    for (int lv = 0; lv < 5; ++lv) {
      level_count[lv] = MinInt(wanted[lv], KX);
      if (num_groups == 0 || level_count[lv] != group_count[num_groups - 1]) {
        group_count[num_groups++] = level_count[lv];
      }
      level_group[lv] = num_groups - 1;
    }
  }
  const int kx_group = num_groups - 1;  // the group of KX harmonics
  for (int m = 0; m < samples; ++m) history[m] = 0.0;
  for (int n = 0; n < N; ++n) {
    min_doppler[n] = __builtin_inf();
    min_distance[n] = __builtin_inf();
  }
  *failed_station = -1;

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
    const int nc = MinInt(kChainBlock, chains - first);
    const int padded = (nc + kLanes - 1) / kLanes * kLanes;
    for (int i = 0; i < padded; ++i) {
      const int c = first + MinInt(i, nc - 1);  // padding lanes repeat the last chain
      const int m = c / B, b = c % B;
      const double t = m * dT;
      const double psi_b = in.psi0 + 2.0 * kPi * b / B;  // item 17
      psic[i] = psi_b + omega * t;
      tau[i] = in.tau_hub;  // the hub's propagation time starts the first station
      p[i] = 0.0;
      failed[i] = -1;
    }
    for (int n = 0; n < N; ++n) {
      const double* P = in.position + static_cast<long>(n) * (KM + 1) * 6;
      const double* F = in.force + static_cast<long>(n) * (KM + 1) * 6;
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
            const double er = __builtin_fabs(tau_new[i] - tau[i]);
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
      VecD min_d = Splat(__builtin_inf()), min_r = min_d;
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
      const double station_d = Lowest(min_d), station_r = Lowest(min_r);
      if (station_d < min_doppler[n]) min_doppler[n] = station_d;
      if (station_r < min_distance[n]) min_distance[n] = station_r;
    }
    for (int i = 0; i < nc; ++i) {
      history[(first + i) / B] += p[i];
      // The listing's order (sample, blade, station): the last failure named.
      if (failed[i] >= 0) *failed_station = failed[i];
    }
  }
}

}  // namespace heron::simd::HERON_SIMD_LEVEL
