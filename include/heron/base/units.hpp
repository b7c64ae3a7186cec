// Units. HERON computes in SI (m, s, kg, N, Pa, rad) everywhere inside the
// library. The legacy HERON 1 card deck and TOML cases with
// `units = "imperial"` are in the report's units (ft, lb, slug/ft^3, s, rad;
// deg where a key or card says so); they are converted to SI exactly once, by
// the factors below, right after reading. Outputs are SI.
#pragma once

#include <numbers>

namespace heron {

inline constexpr double kPi = std::numbers::pi;

// Exact definitions (NIST SP 811).
inline constexpr double kMetrePerFoot = 0.3048;
inline constexpr double kNewtonPerPoundForce = 4.4482216152605;
inline constexpr double kPascalPerPsf = kNewtonPerPoundForce / (kMetrePerFoot * kMetrePerFoot);
inline constexpr double kKgPerM3PerSlugPerFt3 = 515.378818;
inline constexpr double kRadPerDeg = kPi / 180.0;
inline constexpr double kRadPerSecPerRpm = 2.0 * kPi / 60.0;
// The international knot, 1852 m per hour (the AAM sphere's SPEED).
inline constexpr double kMetrePerSecondPerKnot = 1852.0 / 3600.0;

// Reference pressure of sound pressure level: 20 uPa (= 0.0002 dyn/cm^2,
// the report's reference).
inline constexpr double kReferencePressurePa = 20e-6;

}  // namespace heron
