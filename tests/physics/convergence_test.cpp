// Exact mode is converged in its sample count, and heron1 mode (the 1969
// discretisation) differs from it by the amount docs/EQUATIONS.md explains.
//
// Tolerances:
// - 0.001 dB between N = 256 and 2N = 512 source-time samples per
//   revolution for k = 1..10 on h151: the trapezoidal rule on a periodic,
//   smooth integrand converges spectrally; 0.001 dB is exact mode's own
//   convergence criterion (evaluator.cpp), so a fixed N = 256 must meet it.
// - heron1 vs exact below 1.5 dB for k = 1..4 at both sample observers:
//   docs/EQUATIONS.md, "The published sample and the 1969 discretisation": the
//   9-sample history (M / B = 36 / 4) aliases harmonics 3 and 4 by up to
//   about 1 dB; with KX = KF = 11 the Phase I truncation and the 1e-5 s
//   retarded-time tolerance are far smaller. For k = 1, 2 the bound is the
//   aliasing of the exact harmonics q = 9 -+ k, 18 -+ k onto k (computed
//   from exact mode's own amplitudes; ~0.01 dB) plus 0.05 dB for the
//   retarded-time tolerance and truncation. The measured table is printed
//   and recorded as test properties.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "heron/input/deck_reader.hpp"
#include "heron/run/run.hpp"
#include "test_cases.hpp"

namespace heron::physics_test {
namespace {

TEST(Convergence, ExactModeLevelsDoNotMoveWhenSamplesDouble) {
  const Case rc = ReadDeck(DataPath("h151.deck"));
  constexpr int N = 256, K = 10;
  RunOptions coarse, fine;
  coarse.harmonics = fine.harmonics = K;
  coarse.samples = N;
  fine.samples = 2 * N;
  const Footprint a = EvaluateFootprint(rc, coarse);
  const Footprint b = EvaluateFootprint(rc, fine);
  double worst = 0.0;
  for (std::size_t j = 0; j < rc.observers.size(); ++j) {
    for (int k = 1; k <= K; ++k) {
      const double la = a.rotors[0].SplDb(static_cast<int>(j), k);
      const double lb = b.rotors[0].SplDb(static_cast<int>(j), k);
      worst = std::max(worst, std::abs(la - lb));
      EXPECT_NEAR(la, lb, 0.001)
          << "h151 observer " << j + 1 << ", harmonic k = " << k << ": the level with " << N
          << " source-time samples per revolution must equal the level with " << 2 * N
          << " to 0.001 dB (spectral convergence of the periodic trapezoid rule)";
    }
  }
  std::cout << "largest level change 256 -> 512 samples, k = 1..10: " << worst << " dB\n";
  RecordProperty("max_change_db", std::to_string(worst));
}

TEST(Convergence, Heron1ModeDiffersFromExactByTheSampleAliasing) {
  const Case rc = ReadDeck(DataPath("h151.deck"));
  constexpr int kAliasHarmonics = 20;  // exact harmonics that can alias onto k = 1..4
  RunOptions exact;
  exact.harmonics = kAliasHarmonics;
  RunOptions heron1;
  heron1.mode = Mode::kHeron1;
  const Footprint e = EvaluateFootprint(rc, exact);
  const Footprint h = EvaluateFootprint(rc, heron1);
  const Rotor& rotor = rc.rotors[0];
  const int n = rotor.heron1.M / rotor.num_blades;  // history samples per period: 9
  ASSERT_EQ(n, 9);
  ASSERT_GE(h.rotors[0].num_harmonics, 4) << "the 1969 discretisation of h151 (M = 36, B = 4) "
                                             "gives KMAX = 4 harmonics";
  for (std::size_t j = 0; j < rc.observers.size(); ++j) {
    const int jj = static_cast<int>(j);
    for (int k = 1; k <= 4; ++k) {
      const double le = e.rotors[0].SplDb(jj, k);
      const double lh = h.rotors[0].SplDb(jj, k);
      // The n-sample DFT adds the harmonics q = k (mod n) and q = -k (mod n)
      // to harmonic k: |P_k,heron1 - P_k| <= sum of their amplitudes.
      double aliased = 0.0;
      for (int q = 1; q <= kAliasHarmonics; ++q)
        if (q != k && ((q - k) % n == 0 || (q + k) % n == 0)) aliased += e.rotors[0].Amplitude(jj, q);
      const double alias_db = 20.0 * std::log10(1.0 + aliased / e.rotors[0].Amplitude(jj, k));
      char line[200];
      std::snprintf(line, sizeof line,
                    "observer %zu k = %d: exact %.3f dB, heron1 %.3f dB, heron1 - exact %+.3f dB "
                    "(aliasing bound %.3f dB)",
                    j + 1, k, le, lh, lh - le, alias_db);
      std::cout << line << "\n";
      RecordProperty("heron1_minus_exact_obs" + std::to_string(j + 1) + "_k" + std::to_string(k),
                     std::to_string(lh - le));
      EXPECT_NEAR(lh, le, 1.5)
          << "h151 observer " << j + 1 << ", harmonic k = " << k
          << ": heron1 mode (9 samples per period) may differ from exact mode only by the "
             "aliasing EQUATIONS.md documents (up to ~1 dB at k = 3, 4)";
      if (k <= 2) {
        // Harmonics 7, 8, 10, 11 are 40-60 dB down: aliasing bounds k = 1, 2 to
        // about 0.01 dB; 0.05 dB more covers the 1e-5 s retarded-time tolerance
        // (a phase error k w 1e-5 s ~ 1e-3 rad) and the KX = KF = 11 truncation.
        EXPECT_LE(std::abs(lh - le), alias_db + 0.05)
            << "h151 observer " << j + 1 << ", harmonic k = " << k
            << ": the 9-sample aliasing of the weak harmonics q = 9 -+ k bounds the heron1 - "
               "exact difference to "
            << alias_db << " dB (+ 0.05 dB for the retarded-time tolerance and truncation); a "
                           "larger difference is an error of one of the two modes";
      }
    }
  }
}

}  // namespace
}  // namespace heron::physics_test
