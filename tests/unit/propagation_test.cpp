// ISO 9613-1 absorption against the standard's Table 1.

#include <gtest/gtest.h>

#include <cmath>

#include "heron/acoustics/propagation.hpp"

namespace heron {
namespace {

struct TableEntry {
  double celsius, humidity_pct, frequency_hz, db_per_km;
};

// ISO 9613-1:1993 Table 1 (101.325 kPa), at the exact mid-band frequencies
// 1000 * 10^(k/10) Hz that the table is computed at.
double MidBand(int k) { return 1000.0 * std::pow(10.0, k / 10.0); }

TEST(Absorption, MatchesTheStandardsTableWithinOnePercent) {
  const TableEntry table[] = {
      {20, 70, MidBand(0), 4.98},    {20, 80, MidBand(0), 5.15},    {20, 15, MidBand(8), 175},
      {20, 10, MidBand(6), 109},     {20, 80, MidBand(10), 105},    {20, 80, MidBand(-13), 0.0501},
      {15, 70, MidBand(6), 26.4},    {10, 70, MidBand(0), 3.66},    {0, 10, MidBand(0), 14.0},
      {-20, 10, MidBand(-13), 0.589}, {-20, 70, MidBand(0), 11.5},
  };
  for (const TableEntry& e : table) {
    const Air air{e.celsius + 273.15, e.humidity_pct, 101.325};
    const double db_per_km = 1000.0 * AbsorptionDbPerM(e.frequency_hz, air);
    // 1 %: the table's values are rounded to three significant figures.
    EXPECT_NEAR(db_per_km, e.db_per_km, 0.01 * e.db_per_km)
        << e.celsius << " C, " << e.humidity_pct << " %, " << e.frequency_hz
        << " Hz: expected ISO 9613-1 Table 1's value";
  }
}

TEST(Absorption, GrowsWithFrequencyAtRotorHarmonics) {
  // At 15 C, 70 %: 0.09 dB/km at 58 Hz, 1.4 dB/km at 300 Hz (the formula).
  const Air air{288.15, 70.0, 101.325};
  EXPECT_NEAR(1000.0 * AbsorptionDbPerM(58.0, air), 0.09, 0.01) << "main-rotor harmonic band";
  EXPECT_NEAR(1000.0 * AbsorptionDbPerM(300.0, air), 1.4, 0.1) << "tail-rotor harmonic band";
  EXPECT_LT(AbsorptionDbPerM(58.0, air), AbsorptionDbPerM(300.0, air));
}

}  // namespace
}  // namespace heron
