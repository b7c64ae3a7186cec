// The vectorised sample loops of Phase II, compiled once per instruction-set
// level (HERON_SIMD_LEVEL names the namespace; CMakeLists.txt sets it with
// the level's -m flags). See src/acoustics/simd/kernels.hpp for why every level
// gives the same bits, and why nothing here may have external linkage but
// the two entry points: only compiler builtins and the internal-linkage
// templates of compact_f1a.hpp are called (no std:: function or template,
// whose out-of-line copies the linker would share).

#include "acoustics/simd/kernels.hpp"

#include <cstdint>

#include "acoustics/simd/compact_f1a.hpp"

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
// Horizontal reductions in log2(kLanes) shuffle steps: lane l meets lane
// l ^ h for h = kLanes / 2, ..., 1 (min and max are exact, so the order is
// immaterial).
// The partner masks are literals: built in a loop, they cost as much as the
// reduction (measured).
template <typename V, typename F>
inline V Butterfly(V v, F combine) {
#if defined(__AVX512F__)
  v = combine(v, __builtin_shuffle(v, VecMask{4, 5, 6, 7, 0, 1, 2, 3}));
  v = combine(v, __builtin_shuffle(v, VecMask{2, 3, 0, 1, 6, 7, 4, 5}));
  return combine(v, __builtin_shuffle(v, VecMask{1, 0, 3, 2, 5, 4, 7, 6}));
#elif defined(__AVX2__)
  v = combine(v, __builtin_shuffle(v, VecMask{2, 3, 0, 1}));
  return combine(v, __builtin_shuffle(v, VecMask{1, 0, 3, 2}));
#else
  return combine(v, __builtin_shuffle(v, VecMask{1, 0}));
#endif
}
inline double Lowest(VecD v) { return Butterfly(v, [](VecD a, VecD b) { return a < b ? a : b; })[0]; }
inline double Highest(VecD v) { return Butterfly(v, [](VecD a, VecD b) { return a > b ? a : b; })[0]; }
inline bool Any(VecMask m) { return Butterfly(m, [](VecMask a, VecMask b) { return a | b; })[0] != 0; }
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
  // y = n + 1.5 * 2^52 holds n in its low mantissa bits: bit 0 says whether
  // sin and cos swap, bits 0 and 1 give their signs (quadrant n mod 4).
  const VecD y = x * kTwoOverPi + kRound;
  const VecD n = y - kRound;
  const VecD r = ((x - n * kPio2a) - n * kPio2b) - n * kPio2c;
  const VecD r2 = r * r;
  const VecD sp = r * (1.0 + r2 * (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 +
                  r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800.0 + r2 * (-1.0 / 1307674368000.0 +
                  r2 * (1.0 / 355687428096000.0)))))))));
  const VecD cp = 1.0 + r2 * (-0.5 + r2 * (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 +
                  r2 * (-1.0 / 3628800 + r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200.0 +
                  r2 * (1.0 / 20922789888000.0))))))));
  const VecMask bits = (VecMask)y;
  const VecMask swap = -(bits & 1);                // q = 1 or 3 (mod 4): all ones
  const VecMask sin_sign = (bits & 2) << 62;       // q = 2 or 3
  const VecMask cos_sign = ((bits + 1) & 2) << 62;  // q = 1 or 2
  const VecMask sv = (VecMask)sp, cv = (VecMask)cp;
  const VecMask sw = (sv & ~swap) | (cv & swap), cw = (cv & ~swap) | (sv & swap);
  const VecMask sr = sw ^ sin_sign, cr = cw ^ cos_sign;
  s = (VecD)sr;
  c = (VecD)cr;
}

// The source-time loop with the loading term, the thickness term or both
// (kLoading, kThickness): one instantiation per choice, so the loading-only
// loop is the same code, and gives the same bits, as before the thickness
// term existed.
template <bool kLoading, bool kThickness>
void SourceTimeLoop(const SourceTimeInputs& in, int K, double* __restrict acc_c,
                    double* __restrict acc_s, double* min_doppler, double* min_distance) {
  const double Vx = in.V[0], Vy = in.V[1], Vz = in.V[2];
  const double bx = in.b[0], by = in.b[1], bz = in.b[2];
  const double c0 = in.c0, w = in.w, u_ref = in.u_ref, dtau = in.dtau;
  const double c2mV2 = c0 * c0 - (Vx * Vx + Vy * Vy + Vz * Vz), inv_c2mV2 = 1.0 / c2mV2;
  const double inv_c = 1.0 / c0, inv_c2 = inv_c * inv_c, inv_4pi = 1.0 / (4.0 * kPi);
  VecD lane;
  for (int l = 0; l < kLanes; ++l) lane[l] = l;
  const int N = in.num_samples;
  // Vectors per group of 8 samples (one logical-lane row of the sums), of 16, of 8.
  constexpr int G = kLogicalLanes / kLanes;
  constexpr int kWide = 16 / kLanes, kNarrow = 8 / kLanes;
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
    // The thickness term's jerk and displaced mass / 4 pi (unused otherwise).
    const double* jx = kThickness ? in.jx + row : nullptr;
    const double* jy = kThickness ? in.jy + row : nullptr;
    const double* jz = kThickness ? in.jz + row : nullptr;
    const double mass_4pi = kThickness ? in.displaced_mass[n] * inv_4pi : 0.0;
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
        const f1a::Triple<VecD> n{(wx + Vx * u) * inv_r, (wy + Vy * u) * inv_r, (wz + Vz * u) * inv_r};
        // Compact F1A along the unit n; this loop's M^2 and 1 / D
        // (compact_f1a.hpp).
        const f1a::Triple<VecD> sv{Load(vx + q), Load(vy + q), Load(vz + q)};
        const f1a::Triple<VecD> sa{Load(ax + q), Load(ay + q), Load(az + q)};
        f1a::Projections<VecD> pr{};
        if constexpr (kLoading) {
          const f1a::Triple<VecD> sl{Load(lx + q), Load(ly + q), Load(lz + q)};
          const f1a::Triple<VecD> sld{Load(ldx + q), Load(ldy + q), Load(ldz + q)};
          pr = f1a::UnitProjections(n, sv, sa, sl, sld, inv_c, f1a::Dot(sv, sv) * inv_c2);
        }
        // dt / dtau = (1 - M_r) / (1 - M_o,r), with M_o,r = n.V / c of the
        // observer, which moves with the hub; one division gives both inverses.
        const VecD D = 1.0 - f1a::MachAlong(n, sv, inv_c),
                   E = 1.0 - (n.x * Vx + n.y * Vy + n.z * Vz) * inv_c;
        const VecD inv_DE = 1.0 / (D * E), inv_D = E * inv_DE;
        // p dt / dtau, p = (far + near) / (4 pi D^2) for the loading and
        // p_T = (rho0 V / 4 pi) ThicknessSum / D^4 for the thickness term, so
        // p_T dt / dtau = (rho0 V / 4 pi) ThicknessSum / D^2 / (D E).
        VecD weight;
        if constexpr (kLoading) weight = f1a::LoadingSum(pr, inv_r, inv_D, inv_c) * inv_DE * inv_4pi;
        if constexpr (kThickness) {
          const f1a::Triple<VecD> sj{Load(jx + q), Load(jy + q), Load(jz + q)};
          const f1a::ThicknessProjections<VecD> tq =
              f1a::UnitThicknessProjections(n, sv, sa, sj, inv_c, f1a::Dot(sv, sv) * inv_c2);
          const VecD thickness = f1a::ThicknessSum(tq, inv_r, D, inv_D, c0) * inv_D * inv_D * inv_DE * mass_4pi;
          if constexpr (kLoading) {
            weight = weight + thickness;
          } else {
            weight = thickness;
          }
        }
        SinCosVec(w * ((q + lane) * dtau + (u - u_ref)), s1[b], c1[b]);
        min_d = Min(min_d, D);
        min_r = Min(min_r, r);
        wc[b] = weight * c1[b];
        ws[b] = weight * s1[b];
      }
      // weight cos(k theta), weight sin(k theta) by rotation in k (the
      // angle-addition recurrence applied to the weighted pair). Sample
      // q0 + 8 g + l goes to logical lane l, the groups g in order; a block
      // of 32 adds its two halves of 16 one after the other, as two blocks of
      // 16 would (the same sums at every level).
      constexpr int H = U < kWide ? U : kWide;  // vectors per sum added to the accumulators
      for (int k = 0; k < K; ++k) {
        double* ac = acc_c + static_cast<long>(k) * kLogicalLanes;
        double* as = acc_s + static_cast<long>(k) * kLogicalLanes;
        for (int h = 0; h < U; h += H) {
          for (int j = 0; j < G; ++j) {
            VecD sc = wc[h + j], ss = ws[h + j];
            for (int g = 1; g < H / G; ++g) { sc += wc[h + j + g * G]; ss += ws[h + j + g * G]; }
            Store(ac + j * kLanes, Load(ac + j * kLanes) + sc);
            Store(as + j * kLanes, Load(as + j * kLanes) + ss);
          }
        }
        for (int b = 0; b < U; ++b) {
          const VecD cn = wc[b] * c1[b] - ws[b] * s1[b];
          ws[b] = ws[b] * c1[b] + wc[b] * s1[b];
          wc[b] = cn;
        }
      }
    };
    // Groups of 32 samples with AVX-512 (its 32 registers hold four
    // vectors' chains: +8-12 %, BENCHMARKS.md; with AVX2's 16 registers the
    // same was slower), of 16, then one of 8 if N is an odd multiple of 8.
    int q0 = 0;
    if constexpr (kLanes == 8) {
      for (; q0 + 32 <= N; q0 += 32) block.template operator()<2 * kWide>(q0);
    }
    for (; q0 + 16 <= N; q0 += 16) block.template operator()<kWide>(q0);
    for (; q0 < N; q0 += 8) block.template operator()<kNarrow>(q0);
    min_doppler[n] = Lowest(min_d);
    min_distance[n] = Lowest(min_r);
  }
}

}  // namespace

void SourceTimeAccumulate(const SourceTimeInputs& in, int K, double* __restrict acc_c,
                          double* __restrict acc_s, double* min_doppler, double* min_distance) {
  if (in.displaced_mass == nullptr) {
    SourceTimeLoop<true, false>(in, K, acc_c, acc_s, min_doppler, min_distance);
  } else if (in.loading) {
    SourceTimeLoop<true, true>(in, K, acc_c, acc_s, min_doppler, min_distance);
  } else {
    SourceTimeLoop<false, true>(in, K, acc_c, acc_s, min_doppler, min_distance);
  }
}

// heron1 mode, periodic rotors: the 1969 iteration of every (sample, blade)
// chain, vectorised across chains. Chain (m, b) (sample m, blade b)
// walks the stations in order, each station starting from the previous one's
// retarded time, exactly as the listing. The chains are independent, so
// kLanes of them iterate in lock step, each lane with its own harmonic count
// kk and its own stopping rule (the listing's; a lane that has stopped keeps
// its values while the others go on), so every lane computes what the
// listing computes for its chain; only rounding differs. The series are in
// fixed axes (Heron1FixedAxes, rotated in Phase I), and with the observer
// moving with the hub
//   x_o(t) - y(t - tau) = (X_0 - X_H0 - V T/2) + V tau - X(psi),
//   psi = psi_b + Omega t - Omega tau,
// so each iteration is the recurrence in k and one square root. cos and sin
// of psi are carried along the chain: each new tau turns psi by
// -Omega (tau_new - tau), a small angle once the iteration has started,
// whose sine and cosine are short polynomials; a lane whose turn is large
// (the first steps) takes the full sincos instead.
namespace {

// The iteration's bookkeeping in doubles (small whole numbers, exact), so
// the lanes' decisions are vector compares at every level, SSE2 included.
struct Heron1Levels {
  double count[5];  // harmonics admitted at each level of the change (1, 3, 10, 20, KX)
  double kx;
};

// |delta| below which the turn's sine and cosine are the polynomials of
// Turn(): their truncation, |delta|^7/5040 and |delta|^8/40320, is below
// 2e-18 there.
constexpr double kSmallTurn = 1e-2;

// (c, s) turned by delta: c cos delta - s sin delta, s cos delta + c sin delta.
inline void Turn(VecD delta, VecD& c, VecD& s) {
  const VecD d2 = delta * delta;
  const VecD sd = delta * (1.0 + d2 * (-1.0 / 6 + d2 * (1.0 / 120)));
  const VecD cd = 1.0 + d2 * (-0.5 + d2 * (1.0 / 24 + d2 * (-1.0 / 720)));
  const VecD cn = c * cd - s * sd;
  s = s * cd + c * sd;
  c = cn;
}

// Statements 210-260 for U vectors of chains at one station (P: its
// position series): tau <- |x_o - y(t - tau)| / c with the lane's kk
// harmonics, kk from 1, 3, 10, 20 as the change falls below 1e-3, 1e-4,
// 5e-5, 1e-5 s, never more than KX, ending when the change is below 1e-5 s
// with all KX harmonics, or after 51 steps (`failing` lanes).
template <int U>
inline void IterateStation(const double* P, const Heron1Levels& lv, const double* psic, double* tau,
                           double* cpsi, double* spsi, double omega, double bx, double by,
                           double bz, double Vx, double Vy, double Vz, double inv_c,
                           VecMask* failing) {
  VecD t0[U], c[U], s[U], kk[U], iter[U];
  VecMask active[U];
  for (int u = 0; u < U; ++u) {
    t0[u] = Load(tau + u * kLanes);
    c[u] = Load(cpsi + u * kLanes);
    s[u] = Load(spsi + u * kLanes);
    kk[u] = Splat(lv.count[0]);
    iter[u] = Splat(1.0);
    active[u] = t0[u] == t0[u] || t0[u] != t0[u];  // all lanes
    failing[u] = active[u] != active[u];           // none
  }
  for (;;) {
    // The most harmonics any running lane needs (0 once all have stopped)
    // and the fewest: below kmin no lane needs the mask.
    VecD most = active[0] ? kk[0] : 0.0, fewest = active[0] ? kk[0] : 1e9;
    for (int u = 1; u < U; ++u) {
      most = active[u] && kk[u] > most ? kk[u] : most;
      fewest = active[u] && kk[u] < fewest ? kk[u] : fewest;
    }
    const int kmax = static_cast<int>(Highest(most));
    if (kmax == 0) break;
    const int kmin = static_cast<int>(Lowest(fewest));
    // The series summed in order up to kmax for every lane; a lane with
    // fewer harmonics takes the partial sum at its own kk (the same
    // additions in the same order as summing only its kk terms).
    VecD X[U], Y[U], Z[U], ck[U], sk[U], cp[U], sp[U], c2[U], Xs[U], Ys[U], Zs[U];
    for (int u = 0; u < U; ++u) {
      X[u] = Splat(P[0]);
      Y[u] = Splat(P[1]);
      Z[u] = Splat(P[2]);
      Xs[u] = X[u];
      Ys[u] = Y[u];
      Zs[u] = Z[u];
      ck[u] = c[u];
      sk[u] = s[u];
      cp[u] = Splat(1.0);
      sp[u] = Splat(0.0);
      c2[u] = c[u] + c[u];
    }
    // Harmonics k0 + 1 .. k1 added to every lane's sums.
    auto harmonics = [&](int k0, int k1) {
      for (int k = k0 + 1; k <= k1; ++k) {
        const double* Pk = P + 6 * k;
        for (int u = 0; u < U; ++u) {
          X[u] += Pk[0] * ck[u] + Pk[3] * sk[u];
          Y[u] += Pk[1] * ck[u] + Pk[4] * sk[u];
          Z[u] += Pk[2] * ck[u] + Pk[5] * sk[u];
          // cos and sin of (k + 1) psi by Chebyshev's recurrence
          // f_{k+1} = 2 cos psi f_k - f_{k-1} (two operations fewer than the
          // rotation; its rounding grows like k^2 ulp, 1e-13 at k = 20).
          const VecD cn = c2[u] * ck[u] - cp[u], sn = c2[u] * sk[u] - sp[u];
          cp[u] = ck[u];
          sp[u] = sk[u];
          ck[u] = cn;
          sk[u] = sn;
        }
      }
    };
    if (kmin == kmax) {
      harmonics(0, kmax);
    } else {
      // Up to each admitted count below kmax, then the lanes with that kk
      // take their partial sums (a few branches per step, not one per k).
      int done_k = 0;
      for (int level = 0; level < 5; ++level) {
        const int count = static_cast<int>(lv.count[level]);
        if (count <= done_k || count >= kmax) continue;
        harmonics(done_k, count);
        done_k = count;
        for (int u = 0; u < U; ++u) {
          const VecMask here = kk[u] == lv.count[level];
          Xs[u] = here ? X[u] : Xs[u];
          Ys[u] = here ? Y[u] : Ys[u];
          Zs[u] = here ? Z[u] : Zs[u];
        }
      }
      harmonics(done_k, kmax);
    }
    if (kmin < kmax) {
      for (int u = 0; u < U; ++u) {
        const VecMask below = kk[u] < static_cast<double>(kmax);
        X[u] = below ? Xs[u] : X[u];
        Y[u] = below ? Ys[u] : Y[u];
        Z[u] = below ? Zs[u] : Z[u];
      }
    }
    for (int u = 0; u < U; ++u) {
      const VecD dx = (bx + Vx * t0[u]) - X[u], dy = (by + Vy * t0[u]) - Y[u],
                 dz = (bz + Vz * t0[u]) - Z[u];
      const VecD t1 = Sqrt(dx * dx + dy * dy + dz * dz) * inv_c;
      const VecD er = t1 - t0[u];
      const VecD ae = er < 0.0 ? -er : er;
      // The next kk by the listing's thresholds (a NaN change counts as
      // converged there too: every compare is false).
      const VecMask settled = ~(ae > 1e-5);
      const VecMask over = iter[u] > 50.0;
      const VecMask done = over | (settled & (kk[u] == lv.kx));
      const VecD next_kk = ae > 1e-3 ? Splat(lv.count[0]) : ae > 1e-4 ? Splat(lv.count[1]) :
                           ae > 5e-5 ? Splat(lv.count[2]) : ae > 1e-5 ? Splat(lv.count[3]) :
                           Splat(lv.count[4]);
      // psi turns by -Omega (t1 - t0).
      const VecD delta = -omega * er;
      VecD cn = c[u], sn = s[u];
      Turn(delta, cn, sn);
      const VecMask large = (delta > kSmallTurn) | (delta < -kSmallTurn) | (delta != delta);
      if (Any(active[u] & large)) {
        VecD sf, cf;
        SinCosVec(Load(psic + u * kLanes) - omega * t1, sf, cf);
        cn = large ? cf : cn;
        sn = large ? sf : sn;
      }
      t0[u] = active[u] ? t1 : t0[u];
      c[u] = active[u] ? cn : c[u];
      s[u] = active[u] ? sn : s[u];
      kk[u] = active[u] ? next_kk : kk[u];
      failing[u] |= active[u] & over;
      iter[u] += 1.0;
      active[u] &= ~done;
    }
  }
  for (int u = 0; u < U; ++u) {
    Store(tau + u * kLanes, t0[u]);
    Store(cpsi + u * kLanes, c[u]);
    Store(spsi + u * kLanes, s[u]);
  }
}

}  // namespace

void Heron1History(const Heron1Inputs& in, double* history, double* min_doppler,
                   double* min_distance, int* failed_station) {
  constexpr int kChainBlock = 64;  // chains per block (stack arrays); a multiple of 8
  constexpr int kUnroll = 2;       // vectors of chains in lock step (measured: BENCHMARKS.md)
  const int B = in.blades, samples = in.samples, chains = samples * B;
  const double omega = in.omega, omega2 = omega * omega, dT = in.dT;
  const double inv_c = 1.0 / in.c0, inv_c2 = inv_c * inv_c, inv_4pi = 1.0 / (4.0 * kPi);
  const double bx = in.b[0], by = in.b[1], bz = in.b[2];
  const double Vx = in.V[0], Vy = in.V[1], Vz = in.V[2];
  const int KX = in.KX, KF = in.KF, KM = in.K;
  const int N = in.num_stations;
  Heron1Levels lv;
  {
    const int wanted[5] = {1, 3, 10, 20, KX};
    for (int l = 0; l < 5; ++l) lv.count[l] = MinInt(wanted[l], KX);
    lv.kx = KX;
  }
  for (int m = 0; m < samples; ++m) history[m] = 0.0;
  for (int n = 0; n < N; ++n) {
    min_doppler[n] = __builtin_inf();
    min_distance[n] = __builtin_inf();
  }
  *failed_station = -1;

  alignas(64) double psic[kChainBlock], tau[kChainBlock], cpsi[kChainBlock], spsi[kChainBlock];
  alignas(64) double p[kChainBlock], p_station[kChainBlock];
  int failed[kChainBlock];
  int last_failed_chain = -1;  // m B + b
  for (int first = 0; first < chains; first += kChainBlock) {
    const int nc = MinInt(kChainBlock, chains - first);
    const int padded = (nc + kLanes - 1) / kLanes * kLanes;
    for (int i = 0; i < padded; ++i) {
      // Lanes in azimuth order, lane g = b (M / B) + m for sample m, blade b
      // (neighbouring lanes see nearly the same geometry, so they tend to
      // stop together); padding lanes repeat the last chain.
      const int g = first + MinInt(i, nc - 1);
      const int m = g % samples, b = g / samples;
      const double t = m * dT;
      const double psi_b = in.psi0 + 2.0 * kPi * b / B;  // item 17
      psic[i] = psi_b + omega * t;
      tau[i] = in.tau_hub;  // the hub's propagation time starts the first station
      p[i] = 0.0;
      failed[i] = -1;
    }
    for (int q = 0; q < padded; q += kLanes) {
      VecD sv, cv;
      SinCosVec(Load(psic + q) - omega * Load(tau + q), sv, cv);
      Store(cpsi + q, cv);
      Store(spsi + q, sv);
    }
    for (int n = 0; n < N; ++n) {
      const double* P = in.position + static_cast<long>(n) * (KM + 1) * 6;
      const double* F = in.force + static_cast<long>(n) * (KM + 1) * 6;
      const double* Pr = in.position_rate + static_cast<long>(n) * (KM + 1) * 6;
      const double* Fr = in.force_rate + static_cast<long>(n) * (KM + 1) * 6;
      int q = 0;
      VecMask failing[kUnroll];
      auto note_failures = [&](int q0, int vectors) {
        for (int u = 0; u < vectors; ++u) {
          if (!Any(failing[u])) continue;
          for (int l = 0; l < kLanes; ++l) {
            if (failing[u][l] != 0) failed[q0 + u * kLanes + l] = n;
          }
        }
      };
      for (; q + kUnroll * kLanes <= padded; q += kUnroll * kLanes) {
        IterateStation<kUnroll>(P, lv, psic + q, tau + q, cpsi + q, spsi + q, omega, bx, by, bz, Vx,
                                Vy, Vz, inv_c, failing);
        note_failures(q, kUnroll);
      }
      for (; q < padded; q += kLanes) {
        IterateStation<1>(P, lv, psic + q, tau + q, cpsi + q, spsi + q, omega, bx, by, bz, Vx, Vy, Vz,
                          inv_c, failing);
        note_failures(q, 1);
      }
      // The source at the emission time from the truncated model (positions
      // with KX harmonics and two exact derivatives, forces with KF and one),
      // then eq. (1) + (2).
      VecD min_d = Splat(__builtin_inf()), min_r = min_d;
      for (int q = 0; q < padded; q += kLanes) {
        const VecD t1 = Load(tau + q);
        const VecD c1 = Load(cpsi + q), s1 = Load(spsi + q);
        VecD X = Splat(P[0]), Y = Splat(P[1]), Z = Splat(P[2]);
        VecD vX = Splat(0.0), vY = vX, vZ = vX, aX = vX, aY = vX, aZ = vX;
        VecD lX = Splat(F[0]), lY = Splat(F[1]), lZ = Splat(F[2]);
        VecD dX = vX, dY = vX, dZ = vX;
        // cos and sin of k psi by Chebyshev's recurrence, as in IterateStation.
        VecD ck = c1, sk = s1, cp = Splat(1.0), sp = Splat(0.0);
        const VecD c2 = c1 + c1;
        for (int k = 1; k <= KM; ++k) {
          if (k <= KX) {
            // Position, its psi rate and k^2 times it (the acceleration is
            // -Omega^2 sum k^2 u_k).
            const double* Pk = P + 6 * k;
            const double* Qk = Pr + 6 * k;
            const double k2 = static_cast<double>(k) * k;
            const VecD ux = Pk[0] * ck + Pk[3] * sk, uy = Pk[1] * ck + Pk[4] * sk,
                       uz = Pk[2] * ck + Pk[5] * sk;
            X += ux; Y += uy; Z += uz;
            aX += k2 * ux; aY += k2 * uy; aZ += k2 * uz;
            vX += Qk[0] * ck + Qk[3] * sk;
            vY += Qk[1] * ck + Qk[4] * sk;
            vZ += Qk[2] * ck + Qk[5] * sk;
          }
          if (k <= KF) {
            const double* Fk = F + 6 * k;
            const double* Gk = Fr + 6 * k;
            lX += Fk[0] * ck + Fk[3] * sk;
            lY += Fk[1] * ck + Fk[4] * sk;
            lZ += Fk[2] * ck + Fk[5] * sk;
            dX += Gk[0] * ck + Gk[3] * sk;
            dY += Gk[1] * ck + Gk[4] * sk;
            dZ += Gk[2] * ck + Gk[5] * sk;
          }
          const VecD cn = c2 * ck - cp, sn = c2 * sk - sp;
          cp = ck;
          sp = sk;
          ck = cn;
          sk = sn;
        }
        vX *= omega; vY *= omega; vZ *= omega;
        aX *= -omega2; aY *= -omega2; aZ *= -omega2;
        dX *= omega; dY *= omega; dZ *= omega;
        vX += Vx; vY += Vy; vZ += Vz;
        const VecD rx = (bx + Vx * t1) - X, ry = (by + Vy * t1) - Y, rz = (bz + Vz * t1) - Z;
        const VecD r = Sqrt(rx * rx + ry * ry + rz * rz);
        // Compact F1A with unnormalised projections; r D = r - r.v / c, one
        // division gives 1 / r and 1 / D (compact_f1a.hpp).
        const f1a::Triple<VecD> rvec{rx, ry, rz}, sv{vX, vY, vZ}, sa{aX, aY, aZ};
        const f1a::Triple<VecD> sl{lX, lY, lZ}, sld{dX, dY, dZ};
        const VecD rD = r - f1a::Dot(rvec, sv) * inv_c;
        const VecD q_inv = 1.0 / (r * rD);
        const VecD inv_r = rD * q_inv, inv_D = r * r * q_inv;
        const f1a::Projections<VecD> pr =
            f1a::ScaledProjections(rvec, inv_r, sv, sa, sl, sld, inv_c, f1a::Dot(sv, sv) * inv_c2);
        Store(p_station + q, f1a::LoadingSum(pr, inv_r, inv_D, inv_c) * inv_D * inv_D * inv_4pi);
        min_d = Min(min_d, rD * inv_r);
        min_r = Min(min_r, r);
      }
      for (int i = 0; i < nc; ++i) p[i] += p_station[i];
      const double station_d = Lowest(min_d), station_r = Lowest(min_r);
      if (station_d < min_doppler[n]) min_doppler[n] = station_d;
      if (station_r < min_distance[n]) min_distance[n] = station_r;
    }
    for (int i = 0; i < nc; ++i) {
      // For each sample the blades arrive in order, as in the listing's sum.
      const int g = first + i, m = g % samples, b = g / samples;
      history[m] += p[i];
      // The listing's order (sample, blade, station): the last failure named.
      if (failed[i] >= 0 && m * B + b >= last_failed_chain) {
        last_failed_chain = m * B + b;
        *failed_station = failed[i];
      }
    }
  }
}

}  // namespace heron::simd::HERON_SIMD_LEVEL
