// Levels people use: A-weighting against the IEC 61672-1 table, and the
// energy sums of OASPL and dB(A).

#include "heron/levels/levels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

// IEC 61672-1:2013 Table 3 lists A-weightings to 0.1 dB at the nominal
// frequencies; the formula is evaluated at the exact base-10 frequencies
// 1000 * 10^(n/10), so the table value is the formula rounded to 0.1 dB:
// agreement within 0.05 dB is the table's own precision.
TEST(AWeighting, MatchesTheIec61672Table) {
  struct Row {
    int n;          // 1000 * 10^(n/10) Hz
    double table;   // dB
  };
  const Row rows[] = {{-15, -39.4}, {-10, -19.1}, {-5, -6.6}, {0, 0.0}, {3, 1.2}, {10, -2.5}};
  for (const Row& r : rows) {
    const double f = 1000.0 * std::pow(10.0, r.n / 10.0);
    EXPECT_NEAR(heron::AWeightingDb(f), r.table, 0.05)
        << "A-weighting at " << f << " Hz must match IEC 61672-1 Table 3 to its 0.1 dB rounding";
  }
}

TEST(AWeighting, IsZeroAtOneKilohertzByNormalisation) {
  // The standard's A_1000 = -2.000 dB is itself rounded: 0.0003 dB remains.
  EXPECT_NEAR(heron::AWeightingDb(1000.0), 0.0, 0.001);
}

TEST(Levels, OverallIsTheEnergySum) {
  const std::vector<double> two_equal = {80.0, 80.0};
  EXPECT_NEAR(heron::OverallLevelDb(two_equal), 80.0 + 10.0 * std::log10(2.0), 1e-12)
      << "two equal harmonics add 3.0103 dB";
  const std::vector<double> levels = {90.0, 80.0, 70.0};
  const double expected = 10.0 * std::log10(1e9 + 1e8 + 1e7);
  EXPECT_NEAR(heron::OverallLevelDb(levels), expected, 1e-12);
  EXPECT_TRUE(std::isinf(heron::OverallLevelDb({})));
}

TEST(Levels, AWeightedAppliesEachHarmonicsOwnFrequency) {
  const std::vector<double> spl = {80.0, 70.0};
  const std::vector<double> f = {100.0, 1000.0};
  const double expected = 10.0 * std::log10(std::pow(10.0, (80.0 + heron::AWeightingDb(100.0)) / 10.0) +
                                            std::pow(10.0, (70.0 + heron::AWeightingDb(1000.0)) / 10.0));
  EXPECT_NEAR(heron::AWeightedLevelDb(spl, f), expected, 1e-12);
  // 80 dB at 100 Hz is about 60.9 dB(A): below the 70 dB at 1 kHz.
  EXPECT_LT(heron::AWeightedLevelDb(spl, f), 71.0);
}

}  // namespace
