#include "heron/spectrum.hpp"

#include <cmath>
#include <limits>

namespace heron {

double AWeightingDb(double f) {
  // Pole frequencies of IEC 61672-1 Annex E (Hz).
  constexpr double f1 = 20.598997, f2 = 107.65265, f3 = 737.86223, f4 = 12194.217;
  constexpr double kA1000 = -2.000;  // normalises the weighting to 0 dB at 1 kHz
  const double f2_ = f * f;
  const double num = f4 * f4 * f2_ * f2_;
  const double den = (f2_ + f1 * f1) * std::sqrt((f2_ + f2 * f2) * (f2_ + f3 * f3)) * (f2_ + f4 * f4);
  return 20.0 * std::log10(num / den) - kA1000;
}

double EnergySumDb(std::span<const double> levels_db) {
  double sum = 0.0;
  for (double l : levels_db) sum += std::pow(10.0, l / 10.0);
  return sum > 0.0 ? 10.0 * std::log10(sum) : -std::numeric_limits<double>::infinity();
}

double OverallLevelDb(std::span<const double> spl_db) { return EnergySumDb(spl_db); }

double AWeightedLevelDb(std::span<const double> spl_db, std::span<const double> frequency_hz) {
  double sum = 0.0;
  for (std::size_t k = 0; k < spl_db.size(); ++k) {
    sum += std::pow(10.0, (spl_db[k] + AWeightingDb(frequency_hz[k])) / 10.0);
  }
  return sum > 0.0 ? 10.0 * std::log10(sum) : -std::numeric_limits<double>::infinity();
}

}  // namespace heron
