// A level and what it stands for, written once: the mean square (Pa^2) of a
// level in dB re 20 uPa and back, and the dimensionless power ratio
// 10^(L/10) that energy sums of levels add. No energy is a level of
// -infinity (the outputs write it as missing); a non-finite level is no
// energy.
#pragma once

#include <cmath>
#include <limits>

#include "heron/base/units.hpp"

namespace heron {

inline double PowerRatio(double level_db) { return std::pow(10.0, level_db / 10.0); }

// 10 lg(sum), -infinity for no energy.
inline double LevelOfPowerRatio(double sum) {
  return sum > 0.0 ? 10.0 * std::log10(sum) : -std::numeric_limits<double>::infinity();
}

// p0^2 10^(L/10), p0 = 20 uPa; 0 for a non-finite level.
inline double MeanSquareFromLevel(double level_db) {
  const double p0 = kReferencePressurePa;
  return std::isfinite(level_db) ? p0 * p0 * PowerRatio(level_db) : 0.0;
}

// 10 lg(ms / p0^2), -infinity for no energy.
inline double LevelFromMeanSquare(double mean_square_pa2) {
  const double p0 = kReferencePressurePa;
  return mean_square_pa2 > 0.0 ? 10.0 * std::log10(mean_square_pa2 / (p0 * p0))
                               : -std::numeric_limits<double>::infinity();
}

}  // namespace heron
