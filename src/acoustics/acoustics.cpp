#include "heron/acoustics/acoustics.hpp"

#include <algorithm>
#include <cstdint>
#include <atomic>
#include <cstring>
#include <iterator>
#include <stdexcept>
#include <string>

#include "acoustics/simd/compact_f1a.hpp"
#include "acoustics/simd/kernels.hpp"

namespace heron {

namespace {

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

double CompactLoadingPressure(const double r_vec[3], double r, const double v[3], const double a[3],
                              const double l[3], const double ld[3], double c0, double* doppler) {
  using f1a::Triple;
  const double inv_r = 1.0 / r, inv_c = 1.0 / c0;
  const Triple<double> n{r_vec[0] * inv_r, r_vec[1] * inv_r, r_vec[2] * inv_r};
  const Triple<double> vel{v[0], v[1], v[2]}, acc{a[0], a[1], a[2]};
  const Triple<double> load{l[0], l[1], l[2]}, load_rate{ld[0], ld[1], ld[2]};
  // This path's arrangements of M^2, 1 / D and the last factor
  // (src/acoustics/simd/compact_f1a.hpp).
  const double M2 = f1a::Dot(vel, vel) * inv_c * inv_c;
  const f1a::Projections<double> q = f1a::UnitProjections(n, vel, acc, load, load_rate, inv_c, M2);
  const double D = 1.0 - f1a::MachAlong(n, vel, inv_c), inv_D = 1.0 / D;
  *doppler = D;
  return f1a::LoadingSum(q, inv_r, inv_D, inv_c) * inv_D * inv_D / (4.0 * kPi);
}

double CompactThicknessPressure(const double r_vec[3], double r, const double v[3], const double a[3],
                                const double j[3], double displaced_mass, double c0) {
  using f1a::Triple;
  const double inv_r = 1.0 / r, inv_c = 1.0 / c0;
  const Triple<double> n{r_vec[0] * inv_r, r_vec[1] * inv_r, r_vec[2] * inv_r};
  const Triple<double> vel{v[0], v[1], v[2]}, acc{a[0], a[1], a[2]}, jerk{j[0], j[1], j[2]};
  const double M2 = f1a::Dot(vel, vel) * inv_c * inv_c;
  const f1a::ThicknessProjections<double> q = f1a::UnitThicknessProjections(n, vel, acc, jerk, inv_c, M2);
  const double D = 1.0 - q.M_r, inv_D = 1.0 / D;
  const double inv_D2 = inv_D * inv_D;
  return displaced_mass / (4.0 * kPi) * f1a::ThicknessSum(q, inv_r, D, inv_D, c0) * inv_D2 * inv_D2;
}

double HubEmissionDelay(const double xbar[3], const double V[3], double c0) {
  const double S2 = Dot(xbar, xbar);
  const double V2 = Dot(V, V);
  const double QQ = Dot(xbar, V);
  const double QT = c0 * c0 - V2;  // c^2 - V^2 (the listing's C*C+V*V is a typo)
  // Item 11, written as S^2 / (sqrt(.) + QQ) where QQ > 0 to avoid cancellation.
  const double root = std::sqrt(QQ * QQ + S2 * QT);
  return QQ > 0.0 ? S2 / (root + QQ) : (root - QQ) / QT;
}

HubRetardation RetardHub(const Rotor& rotor, const Vec3& observer, double c0) {
  const double* V = rotor.hub_velocity.data();
  double xbar[3];  // hub minus observer (list item 8)
  for (int i = 0; i < 3; ++i) xbar[i] = rotor.hub_position[i] - observer[i];
  HubRetardation h;
  h.tau0 = HubEmissionDelay(xbar, V, c0);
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

// The instruction-set levels the kernels were compiled for (CMakeLists.txt
// defines HERON_SIMD_HAVE_<LEVEL>), best last.
struct SimdLevel {
  const char* name;
  bool (*supported)();
  simd::SourceTimeFn source_time;
  simd::Heron1Fn heron1;
};
constexpr SimdLevel kLevels[] = {
#if defined(HERON_SIMD_HAVE_NATIVE)
    {"native", [] { return true; }, simd::native::SourceTimeAccumulate, simd::native::Heron1History},
#endif
#if defined(HERON_SIMD_HAVE_GENERIC)
    {"generic", [] { return true; }, simd::generic::SourceTimeAccumulate, simd::generic::Heron1History},
#endif
#if defined(HERON_SIMD_HAVE_SSE2)
    {"sse2", [] { return true; }, simd::sse2::SourceTimeAccumulate, simd::sse2::Heron1History},
#endif
#if defined(HERON_SIMD_HAVE_AVX2)
    {"avx2", [] { return __builtin_cpu_supports("avx2") != 0; }, simd::avx2::SourceTimeAccumulate,
     simd::avx2::Heron1History},
#endif
#if defined(HERON_SIMD_HAVE_AVX512)
    {"avx512", [] { return __builtin_cpu_supports("avx512f") != 0; }, simd::avx512::SourceTimeAccumulate,
     simd::avx512::Heron1History},
#endif
};
static_assert(std::size(kLevels) > 0, "no SIMD level compiled (CMakeLists.txt HERON_SIMD_LEVELS)");

const SimdLevel* BestLevel() {
  const SimdLevel* best = &kLevels[0];
  for (const SimdLevel& level : kLevels) {
    if (level.supported()) best = &level;
  }
  return best;
}

std::atomic<const SimdLevel*> g_level{nullptr};

const SimdLevel& ActiveLevel() {
  const SimdLevel* level = g_level.load(std::memory_order_acquire);
  if (level == nullptr) {
    level = BestLevel();
    g_level.store(level, std::memory_order_release);
  }
  return *level;
}

// The kernels' smallest 1 - M_r and distance per station, on the stack for
// the usual station counts (no allocation per observer).
class StationLimits {
 public:
  explicit StationLimits(int stations) : n_(stations) {
    if (n_ > kStack) heap_.resize(2 * static_cast<std::size_t>(n_));
  }
  double* doppler() { return heap_.empty() ? stack_ : heap_.data(); }
  double* distance() { return doppler() + (heap_.empty() ? kStack : n_); }
  void NoteInto(KernelDiagnostics& diagnostics) {
    for (int n = 0; n < n_; ++n) diagnostics.Note(n, doppler()[n], distance()[n]);
  }

 private:
  static constexpr int kStack = 64;
  int n_;
  double stack_[2 * kStack];
  std::vector<double> heap_;
};

}  // namespace

std::vector<std::string> SimdLevels() {
  std::vector<std::string> names;
  for (const SimdLevel& level : kLevels) {
    if (level.supported()) names.emplace_back(level.name);
  }
  return names;
}

std::string ActiveSimdLevel() { return ActiveLevel().name; }

void UseSimdLevel(std::string_view name) {
  std::string known;
  for (const SimdLevel& level : kLevels) {
    if (name == level.name && level.supported()) {
      g_level.store(&level, std::memory_order_release);
      return;
    }
    known += std::string(known.empty() ? "" : ", ") + level.name +
             (level.supported() ? "" : " (not supported by this CPU)");
  }
  if (name.empty() || name == "auto") {
    g_level.store(BestLevel(), std::memory_order_release);
    return;
  }
  throw std::invalid_argument("unknown or unsupported SIMD level '" + std::string(name) +
                              "': expected auto or one of " + known);
}

std::size_t SourceTimeScratchSize(int K) { return 2 * static_cast<std::size_t>(simd::kLogicalLanes) * K; }

void SourceTimeSpectrum(const Rotor& rotor, const SourceTable& table, double c0,
                        const Vec3& observer, int K, double* C, double* S, double* C_half,
                        double* S_half, std::span<double> scratch, KernelDiagnostics& diagnostics,
                        const SourceTerms& terms) {
  const int B = rotor.num_blades;
  const double T = 2.0 * kPi / (rotor.omega * B);
  simd::SourceTimeInputs in;
  in.yx = table.yx.data(); in.yy = table.yy.data(); in.yz = table.yz.data();
  in.vx = table.vx.data(); in.vy = table.vy.data(); in.vz = table.vz.data();
  in.ax = table.ax.data(); in.ay = table.ay.data(); in.az = table.az.data();
  in.lx = table.lx.data(); in.ly = table.ly.data(); in.lz = table.lz.data();
  in.ldx = table.ldx.data(); in.ldy = table.ldy.data(); in.ldz = table.ldz.data();
  if (terms.thickness()) {
    in.jx = table.jx.data(); in.jy = table.jy.data(); in.jz = table.jz.data();
    in.displaced_mass = terms.displaced_mass.data();
  }
  in.loading = terms.loading;
  in.num_stations = table.num_stations;
  in.num_samples = table.num_samples;
  in.dtau = table.dtau;
  in.c0 = c0;
  in.w = rotor.omega * B;  // 2 pi / T
  // Observer minus hub at source time tau, less the hub-relative source
  // position, does not depend on tau: X_0 - V T/2 - X_H0.
  for (int i = 0; i < 3; ++i) {
    in.V[i] = rotor.hub_velocity[i];
    in.b[i] = observer[i] - in.V[i] * 0.5 * T - rotor.hub_position[i];
  }
  // Phases are taken relative to a reference propagation time and rotated
  // back at the end, so the polynomial sincos sees small arguments.
  in.u_ref = std::sqrt(in.b[0] * in.b[0] + in.b[1] * in.b[1] + in.b[2] * in.b[2]) / c0;

  constexpr int L = simd::kLogicalLanes;
  double* acc_c = scratch.data();
  double* acc_s = scratch.data() + static_cast<std::size_t>(L) * K;
  std::fill(scratch.begin(), scratch.begin() + SourceTimeScratchSize(K), 0.0);
  StationLimits limits(table.num_stations);
  ActiveLevel().source_time(in, K, acc_c, acc_s, limits.doppler(), limits.distance());
  limits.NoteInto(diagnostics);
  // (2 / T) dtau = 2 B / N; the even logical lanes are the even samples (N
  // and the lane blocks are multiples of 8).
  const int N = table.num_samples;
  const double scale = 2.0 * B / N, scale_half = 2.0 * B / (N / 2);
  const double w = in.w, u_ref = in.u_ref;
  for (int k = 0; k < K; ++k) {
    double c = 0.0, s = 0.0, ch = 0.0, sh = 0.0;
    for (int l = 0; l < L; ++l) {
      c += acc_c[k * L + l];
      s += acc_s[k * L + l];
      if ((l & 1) == 0) { ch += acc_c[k * L + l]; sh += acc_s[k * L + l]; }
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
                          double* C, double* S, KernelDiagnostics& diagnostics,
                          const SourceTerms& terms) {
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
        double D = 1.0 - Dot(r_vec, s.v) / (r * c0);
        if (terms.loading) p += CompactLoadingPressure(r_vec, r, s.v, s.a, s.l, s.ldot, c0, &D);
        if (terms.thickness())
          p += CompactThicknessPressure(r_vec, r, s.v, s.a, s.j, terms.displaced_mass[n], c0);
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
    const Heron1FixedAxes& fx = coefficients.fixed;
    simd::Heron1Inputs in;
    in.position = fx.position.data();
    in.force = fx.force.data();
    in.position_rate = fx.position_rate.data();
    in.force_rate = fx.force_rate.data();
    in.num_stations = N;
    in.K = fx.K;
    in.KX = KX;
    in.KF = KF;
    in.blades = B;
    in.samples = samples;
    in.omega = rotor.omega;
    in.psi0 = rotor.psi0;
    in.dT = dT;
    for (int i = 0; i < 3; ++i) {
      in.V[i] = V[i];
      in.b[i] = observer[i] - rotor.hub_position[i] - V[i] * 0.5 * T;
    }
    in.c0 = c0;
    in.tau_hub = hub.tau0;
    StationLimits limits(N);
    int failed_station = -1;
    ActiveLevel().heron1(in, history.data(), limits.doppler(), limits.distance(), &failed_station);
    limits.NoteInto(diagnostics);
    if (failed_station >= 0) {
      diagnostics.emission_failed = true;
      diagnostics.emission_failed_station = failed_station;
    }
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
          // The iteration of Heron1History (src/acoustics/simd/kernels.cpp; statements 210-260).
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
