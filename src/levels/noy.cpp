#include "heron/levels/noy.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "heron/levels/bands.hpp"
#include "heron/levels/mean_square.hpp"
#include "levels/plain_ln_exp.hpp"

namespace heron {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// ICAO Annex 16, Volume I, Appendix 2, Table A2-3 "Constants for
// mathematically formulated noy values" (identical to 14 CFR Part 36
// Table A36-3), bands 1 (50 Hz) to 24 (10 kHz): SPL(a), SPL(b), SPL(c),
// SPL(d), SPL(e) in dB, M(b), M(c), M(d), M(e). Where the table gives
// SPL(a) = infinity it gives no M(c); 0 stands for it here.
constexpr std::array<NoyConstants, kCertificationBands> kNoy = {{
    {91.0, 64, 52, 49, 55, 0.043478, 0.030103, 0.079520, 0.058098},  //    50 Hz
    {85.9, 60, 51, 44, 51, 0.040570, 0.030103, 0.068160, 0.058098},  //    63
    {87.3, 56, 49, 39, 46, 0.036831, 0.030103, 0.068160, 0.052288},  //    80
    {79.9, 53, 47, 34, 42, 0.036831, 0.030103, 0.059640, 0.047534},  //   100
    {79.8, 51, 46, 30, 39, 0.035336, 0.030103, 0.053013, 0.043573},  //   125
    {76.0, 48, 45, 27, 36, 0.033333, 0.030103, 0.053013, 0.043573},  //   160
    {74.0, 46, 43, 24, 33, 0.033333, 0.030103, 0.053013, 0.040221},  //   200
    {74.9, 44, 42, 21, 30, 0.032051, 0.030103, 0.053013, 0.037349},  //   250
    {94.6, 42, 41, 18, 27, 0.030675, 0.030103, 0.053013, 0.034859},  //   315
    {kInf, 40, 40, 16, 25, 0.030103, 0, 0.053013, 0.034859},         //   400
    {kInf, 40, 40, 16, 25, 0.030103, 0, 0.053013, 0.034859},         //   500
    {kInf, 40, 40, 16, 25, 0.030103, 0, 0.053013, 0.034859},         //   630
    {kInf, 40, 40, 16, 25, 0.030103, 0, 0.053013, 0.034859},         //   800
    {kInf, 40, 40, 16, 25, 0.030103, 0, 0.053013, 0.034859},         //  1000
    {kInf, 38, 38, 15, 23, 0.030103, 0, 0.059640, 0.034859},         //  1250
    {kInf, 34, 34, 12, 21, 0.029960, 0, 0.053013, 0.040221},         //  1600
    {kInf, 32, 32, 9, 18, 0.029960, 0, 0.053013, 0.037349},          //  2000
    {kInf, 30, 30, 5, 15, 0.029960, 0, 0.047712, 0.034859},          //  2500
    {kInf, 29, 29, 4, 14, 0.029960, 0, 0.047712, 0.034859},          //  3150
    {kInf, 29, 29, 5, 14, 0.029960, 0, 0.053013, 0.034859},          //  4000
    {kInf, 30, 30, 6, 15, 0.029960, 0, 0.053013, 0.034859},          //  5000
    {kInf, 31, 31, 10, 17, 0.029960, 0, 0.068160, 0.037349},         //  6300
    {44.3, 37, 34, 17, 23, 0.042285, 0.029960, 0.079520, 0.037349},  //  8000
    {50.7, 41, 37, 21, 29, 0.042285, 0.029960, 0.059640, 0.043573},  // 10000
}};

// 50 Hz is band n = -13 of the base-10 series.
constexpr int kFirstCertificationBand = -13 - kFirstBandNumber;

// Each band's thresholds SPL(a), SPL(b), SPL(e), SPL(d) as mean squares
// (Pa^2), and for each range n = k (ms / ms_x)^(10 M) = exp(10 M ln ms - q)
// its exponent 10 M and q = 10 M ln ms_x - ln k, made once, a band per
// element so that the loop over bands vectorises.
struct NoyRanges {
  std::array<double, kCertificationBands> ms_a, ms_b, ms_e, ms_d;
  std::array<double, kCertificationBands> exp_c, exp_b, exp_e, exp_d;
  std::array<double, kCertificationBands> q_c, q_b, q_e, q_d;
};
NoyRanges MakeNoyRanges() {
  NoyRanges t{};
  for (std::size_t i = 0; i < kCertificationBands; ++i) {
    const NoyConstants& c = kNoy[i];
    t.ms_a[i] = std::isfinite(c.spl_a) ? MeanSquareFromLevel(c.spl_a) : kInf;
    t.ms_b[i] = MeanSquareFromLevel(c.spl_b);
    t.ms_e[i] = MeanSquareFromLevel(c.spl_e);
    t.ms_d[i] = MeanSquareFromLevel(c.spl_d);
    t.exp_c[i] = 10.0 * c.m_c;
    t.exp_b[i] = 10.0 * c.m_b;
    t.exp_e[i] = 10.0 * c.m_e;
    t.exp_d[i] = 10.0 * c.m_d;
    t.q_c[i] = t.exp_c[i] * std::log(MeanSquareFromLevel(c.spl_c));
    t.q_b[i] = t.exp_b[i] * std::log(t.ms_b[i]);
    t.q_e[i] = t.exp_e[i] * std::log(t.ms_e[i]) - std::log(0.3);
    t.q_d[i] = t.exp_d[i] * std::log(t.ms_d[i]) - std::log(0.1);
  }
  return t;
}
const NoyRanges kNoyRanges = MakeNoyRanges();

// ln p0^2, and dB per neper of power: L = 10 lg(ms / p0^2) = (10 / ln 10) (ln ms - ln p0^2).
const double kLnP0Squared = std::log(kReferencePressurePa * kReferencePressurePa);
constexpr double kDbPerNeper = 4.34294481903251827651;  // 10 / ln 10

// The bands' noys n (and, where `spl_db` is given, their levels) from
// their mean squares: one PlainLn and one PlainExp a band, no branch, the
// ranges of Table A2-3 chosen by comparing mean squares (as Noy compares
// levels); 0 below SPL(d), for NaN too.
template <bool kLevels>
[[gnu::always_inline]] inline void BandNoysBody(const double* ms, double* noy, double* spl_db) {
  const NoyRanges& t = kNoyRanges;
  constexpr std::size_t nb = kCertificationBands;
  // Plain loops that vectorise (with -fno-trapping-math, CMakeLists.txt;
  // every value loaded before any selection among them: a selection among
  // loads stays a branch), compiled for each vector unit below: the same
  // IEEE operations on each band at every width (-ffp-contract=off), so the
  // same bits. PlainLn's domain is the positive normal numbers: zero, NaN
  // and the tiniest get their level and noy from the selections.
  std::array<double, nb> ln_ms, x;
  for (std::size_t i = 0; i < nb; ++i) {
    const double m = ms[i];
    ln_ms[i] = levels::PlainLn(m >= 0x1p-1022 ? m : 0x1p-1022);
  }
  if constexpr (kLevels) {
    const double ln_p0_squared = kLnP0Squared;
    for (std::size_t i = 0; i < nb; ++i) {
      const double m = ms[i];
      const double level = kDbPerNeper * (ln_ms[i] - ln_p0_squared);
      spl_db[i] = m > 0.0 ? level : -kInf;
    }
  }
  for (std::size_t i = 0; i < nb; ++i) {
    const double m = ms[i], ms_a = t.ms_a[i], ms_b = t.ms_b[i], ms_e = t.ms_e[i];
    const double exp_c = t.exp_c[i], exp_b = t.exp_b[i], exp_e = t.exp_e[i], exp_d = t.exp_d[i];
    const double q_c = t.q_c[i], q_b = t.q_b[i], q_e = t.q_e[i], q_d = t.q_d[i];
    double slope = m >= ms_e ? exp_e : exp_d, q = m >= ms_e ? q_e : q_d;
    slope = m >= ms_b ? exp_b : slope;
    q = m >= ms_b ? q_b : q;
    slope = m >= ms_a ? exp_c : slope;
    q = m >= ms_a ? q_c : q;
    x[i] = slope * ln_ms[i] - q;
  }
  for (std::size_t i = 0; i < nb; ++i) {
    const double m = ms[i], ms_d = t.ms_d[i];
    const double n = levels::PlainExp(x[i]);
    noy[i] = m >= ms_d ? n : 0.0;
  }
}

// The body for AVX-512F, AVX2 and the baseline, the widest the CPU has
// chosen once (at the first call; not GCC's target_clones: its load-time
// resolver runs before ThreadSanitizer's runtime and crashes it).
template <bool kLevels>
[[gnu::target("avx512f")]] void BandNoysAvx512(const double* ms, double* noy, double* spl_db) {
  BandNoysBody<kLevels>(ms, noy, spl_db);
}
template <bool kLevels>
[[gnu::target("avx2")]] void BandNoysAvx2(const double* ms, double* noy, double* spl_db) {
  BandNoysBody<kLevels>(ms, noy, spl_db);
}
template <bool kLevels>
void BandNoysBaseline(const double* ms, double* noy, double* spl_db) {
  BandNoysBody<kLevels>(ms, noy, spl_db);
}
template <bool kLevels>
void BandNoys(const double* ms, double* noy, double* spl_db) {
  using Fn = void (*)(const double*, double*, double*);
  static const Fn fn = [] {
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f")) return static_cast<Fn>(&BandNoysAvx512<kLevels>);
    if (__builtin_cpu_supports("avx2")) return static_cast<Fn>(&BandNoysAvx2<kLevels>);
    return static_cast<Fn>(&BandNoysBaseline<kLevels>);
  }();
  fn(ms, noy, spl_db);
}

// The bands' largest noy and their sum, in band order.
NoyParts PartsOfNoys(const double* noy) {
  NoyParts parts;
  for (std::size_t i = 0; i < kCertificationBands; ++i) {
    parts.sum += noy[i];
    parts.largest = std::max(parts.largest, noy[i]);
  }
  return parts;
}

// N = n_max + 0.15 (sum n - n_max) (Annex 16 App 2 §4.2.1, step 2).
double TotalOfNoys(const double* noy) {
  const NoyParts parts = PartsOfNoys(noy);
  return parts.largest + 0.15 * (parts.sum - parts.largest);
}

}  // namespace

int CertificationBandIndex(int i) { return kFirstCertificationBand + i; }
double CertificationBandHz(int i) { return NominalBandHz(CertificationBandIndex(i)); }
std::string CertificationBandColumn(int i) {
  char name[16];
  std::snprintf(name, sizeof name, "L_%g", CertificationBandHz(i));
  return name;
}
const NoyConstants& NoyTable(int i) { return kNoy[static_cast<std::size_t>(i)]; }

double Noy(int i, double spl) {
  const NoyConstants& c = NoyTable(i);
  // Annex 16 App 2 §4.7.1: the five ranges of the formulation.
  if (!(spl >= c.spl_d)) return 0.0;  // below SPL(d), -infinity, NaN
  if (spl >= c.spl_a) return std::pow(10.0, c.m_c * (spl - c.spl_c));
  if (spl >= c.spl_b) return std::pow(10.0, c.m_b * (spl - c.spl_b));
  if (spl >= c.spl_e) return 0.3 * std::pow(10.0, c.m_e * (spl - c.spl_e));
  return 0.1 * std::pow(10.0, c.m_d * (spl - c.spl_d));
}

double TotalNoy(std::span<const double, kCertificationBands> spl_db) {
  double sum = 0.0, n_max = 0.0;
  for (int i = 0; i < kCertificationBands; ++i) {
    const double n = Noy(i, spl_db[static_cast<std::size_t>(i)]);
    sum += n;
    n_max = std::max(n_max, n);
  }
  return n_max + 0.15 * (sum - n_max);
}

double PnlOfNoy(double total_noy) {
  if (!(total_noy > 0.0)) return -kInf;
  return 40.0 + 10.0 / std::log10(2.0) * std::log10(total_noy);
}

double PerceivedNoiseLevel(std::span<const double, kCertificationBands> spl_db) {
  return PnlOfNoy(TotalNoy(spl_db));
}

double NoyOfMeanSquare(int i, double ms) {
  std::array<double, kCertificationBands> one{}, noy{};
  one[static_cast<std::size_t>(i)] = ms;
  BandNoys<false>(one.data(), noy.data(), nullptr);
  return noy[static_cast<std::size_t>(i)];
}

double TotalNoyOfMeanSquares(std::span<const double, kCertificationBands> ms) {
  std::array<double, kCertificationBands> noy;
  BandNoys<false>(ms.data(), noy.data(), nullptr);
  return TotalOfNoys(noy.data());
}

NoyParts NoyPartsOfMeanSquares(std::span<const double, kCertificationBands> ms) {
  std::array<double, kCertificationBands> noy;
  BandNoys<false>(ms.data(), noy.data(), nullptr);
  return PartsOfNoys(noy.data());
}

double TotalNoyAndLevelsOfMeanSquares(std::span<const double, kCertificationBands> ms,
                                      std::span<double, kCertificationBands> spl_db) {
  std::array<double, kCertificationBands> noy;
  BandNoys<true>(ms.data(), noy.data(), spl_db.data());
  return TotalOfNoys(noy.data());
}

double PerceivedNoiseLevelOfMeanSquares(std::span<const double, kCertificationBands> ms) {
  return PnlOfNoy(TotalNoyOfMeanSquares(ms));
}

}  // namespace heron
