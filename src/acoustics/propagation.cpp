#include "heron/acoustics/propagation.hpp"

#include <cmath>

namespace heron {

double AbsorptionDbPerM(double f, const Air& air) {
  constexpr double kT0 = 293.15;     // reference temperature, K
  constexpr double kT01 = 273.16;    // triple-point isotherm, K
  constexpr double kPr = 101.325;    // reference pressure, kPa
  const double T = air.temperature_k;
  const double p = air.pressure_kpa / kPr;  // p_a / p_r
  const double t = T / kT0;
  // Molar concentration of water vapour, % (annex B: psat / p_r).
  const double psat = std::pow(10.0, -6.8346 * std::pow(kT01 / T, 1.261) + 4.6151);
  const double h = air.relative_humidity_pct * psat / p;
  // Relaxation frequencies of oxygen and nitrogen (eqs. 3 and 4), Hz.
  const double fr_o = p * (24.0 + 4.04e4 * h * (0.02 + h) / (0.391 + h));
  const double fr_n = p / std::sqrt(t) * (9.0 + 280.0 * h * std::exp(-4.170 * (std::cbrt(1.0 / t) - 1.0)));
  // Eq. 5: classical and rotational absorption, then the two vibrational
  // relaxations.
  const double f2 = f * f;
  return 8.686 * f2 *
         (1.84e-11 / p * std::sqrt(t) +
          std::pow(t, -2.5) * (0.01275 * std::exp(-2239.1 / T) / (fr_o + f2 / fr_o) +
                               0.1068 * std::exp(-3352.0 / T) / (fr_n + f2 / fr_n)));
}

}  // namespace heron
