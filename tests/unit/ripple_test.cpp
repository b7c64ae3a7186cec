// The ripple of p_A^2 within a blade passage and its time-weighted peaks
// (heron/levels/ripple.hpp) against the definition: the A-weighted
// harmonics summed into a sampled periodic signal, squared, and run through
// the exponential time weighting sample by sample until it is periodic; and
// the complex A-weighting against the levels' magnitude and its known phase.

#include "heron/levels/ripple.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "heron/levels/exposure.hpp"
#include "heron/levels/levels.hpp"

namespace heron {
namespace {

constexpr double kPi = std::numbers::pi;

// |gain| is the A-weighting the levels apply; the phase is the analog
// filter's: 2 pi (four zeros at s = 0) less the poles' angles.
TEST(Ripple, ComplexAWeightingHasTheLevelsMagnitudeAndTheFilterPhase) {
  for (double f : {5.0, 14.47, 50.0, 100.0, 300.0, 1000.0, 4000.0}) {
    EXPECT_NEAR(20.0 * std::log10(AWeightingGainMagnitude(f)), AWeightingDb(f), 1e-10) << f << " Hz";
    const double poles = 2.0 * std::atan(f / 20.598997) + std::atan(f / 107.65265) + std::atan(f / 737.86223) +
                         2.0 * std::atan(f / 12194.217);
    const double expected = std::remainder(2.0 * kPi - poles, 2.0 * kPi);
    EXPECT_NEAR(std::remainder(AWeightingPhaseRad(f) - expected, 2.0 * kPi), 0.0, 1e-12) << f << " Hz";
  }
}

struct Peaks {
  double fast = 0.0, slow = 0.0, mean_square = 0.0;
};

// The definition: p_A(t) sampled at 2048 points per period, squared, each
// time weighting run over 40 tau (exact for a held sample, an error of
// O((w dt)^2) in amplitude and a shift of dt / 2 in time, which does not
// change a maximum), the maximum over the last period less the mean square.
Peaks Sampled(const std::vector<double>& c, const std::vector<double>& s, double f1) {
  const int per_period = 2048;
  const double period = 1.0 / f1, dt = period / per_period;
  std::vector<double> square(per_period);
  Peaks out;
  for (int m = 0; m < per_period; ++m) {
    const double t = m * dt;
    double p = 0.0;
    for (std::size_t k = 0; k < c.size(); ++k) {
      const double f = static_cast<double>(k + 1) * f1;
      const double g = std::pow(10.0, AWeightingDb(f) / 20.0), phi = AWeightingPhaseRad(f);
      const double w = 2.0 * kPi * f * t;
      // C cos + S sin = A cos(w t - delta); weighted: g A cos(w t - delta + phi).
      p += g * (c[k] * std::cos(w + phi) + s[k] * std::sin(w + phi));
    }
    square[m] = p * p;
    out.mean_square += p * p / per_period;
  }
  for (int which = 0; which < 2; ++which) {
    const double tau = which == 0 ? kTauFast : kTauSlow, a = std::exp(-dt / tau);
    const int periods = static_cast<int>(std::ceil(40.0 * tau / period));
    double y = out.mean_square, peak = 0.0;
    for (int q = 0; q < periods; ++q) {
      for (int m = 0; m < per_period; ++m) {
        y = a * y + (1.0 - a) * square[m];
        if (q == periods - 1) peak = std::max(peak, y);
      }
    }
    (which == 0 ? out.fast : out.slow) = peak - out.mean_square;
  }
  return out;
}

// Spectra like a rotor's (falling with k, at blade-passage frequencies of
// 10-20 Hz heard with and without Doppler), with pseudo-random phases, and a
// pure tone (no ripple below 2 f: p^2 = A^2 (1 + cos 2wt) / 2).
TEST(Ripple, PeaksAreTheTimeWeightedSquareOfTheSampledSignal) {
  RippleScratch scratch;
  unsigned state = 12345u;
  auto uniform = [&]() {
    state = state * 1103515245u + 12345u;
    return static_cast<double>((state >> 8) & 0xffffu) / 65536.0;
  };
  for (int trial = 0; trial < 6; ++trial) {
    const std::size_t K = trial == 0 ? 1 : (trial % 2 == 0 ? 10 : 20);
    const double f1 = trial == 5 ? 30.0 : 10.0 + 2.0 * trial;
    std::vector<double> c(K), s(K), f(K);
    for (std::size_t k = 0; k < K; ++k) {
      const double amplitude = std::pow(0.6, static_cast<double>(k)) * (0.5 + uniform());
      const double phase = 2.0 * kPi * uniform();
      c[k] = amplitude * std::cos(phase);
      s[k] = amplitude * std::sin(phase);
      f[k] = static_cast<double>(k + 1) * f1;
    }
    const RipplePeak got = RipplePeaks(c, s, f, scratch);
    const Peaks want = Sampled(c, s, f1);
    std::printf("trial %d: fast %.9g / %.9g slow %.9g / %.9g of ms %.6g\n", trial, got.fast, want.fast, got.slow,
                want.slow, want.mean_square);
    // The tail left out (1e-5 of the mean square) and the sampled
    // reference's discretisation (~1e-6): 2e-5 of the mean square.
    const double tolerance = 2e-5 * want.mean_square;
    EXPECT_NEAR(got.fast, want.fast, tolerance) << "trial " << trial << ", K " << K << ", f1 " << f1;
    EXPECT_NEAR(got.slow, want.slow, tolerance) << "trial " << trial;
    EXPECT_GT(got.fast, 10.0 * tolerance) << "a ripple worth measuring";
    if (trial == 0) {
      // A tone: 2w component of amplitude ms, passed as 1 / |1 + 2 i w tau|.
      const double x = 4.0 * kPi * f1 * kTauFast;
      EXPECT_NEAR(got.fast, want.mean_square / std::hypot(1.0, x), 1e-9 * want.mean_square);
    }
  }
}

TEST(Ripple, NoHarmonicsOrNoFundamentalIsNoRipple) {
  RippleScratch scratch;
  const std::vector<double> zero(4, 0.0), f{15.0, 30.0, 45.0, 60.0}, none(4, 0.0);
  const RipplePeak a = RipplePeaks(zero, zero, f, scratch);
  EXPECT_EQ(a.fast, 0.0);
  EXPECT_EQ(a.slow, 0.0);
  const std::vector<double> one{1.0, 0.5, 0.2, 0.1};
  const RipplePeak b = RipplePeaks(one, one, none, scratch);
  EXPECT_EQ(b.fast, 0.0);
}

}  // namespace
}  // namespace heron
