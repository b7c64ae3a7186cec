// The air between the rotor and the listener.
#pragma once

namespace heron {

// The state of the air that absorption depends on.
struct Air {
  double temperature_k = 288.15;         // K
  double relative_humidity_pct = 70.0;   // %, 0..100
  double pressure_kpa = 101.325;         // kPa
};

// A ground plane Z = height (fixed axes) that reflects the sound. Rigid:
// reflection coefficient 1.
struct Ground {
  double height = 0.0;  // m
};

inline constexpr double kZeroCelsiusK = 273.15;

// The speed of sound in air at T (K): 343.2 sqrt(T / 293.15 K) m/s
// (ISO 9613-1:1993, eq. A.5 with its reference temperature).
double SpeedOfSoundInAir(double temperature_k);

// ISO 9613-1:1993 pure-tone atmospheric absorption coefficient (eqs. 3-5 and
// annex B's saturation vapour pressure), dB per metre, at f (Hz).
double AbsorptionDbPerM(double frequency_hz, const Air& air);

}  // namespace heron
