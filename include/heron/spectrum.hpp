// Levels people use, from the harmonics of one rotor or group at one observer.
#pragma once

#include <span>

namespace heron {

// IEC 61672-1:2013 A-weighting (eq. E.6 with A_1000 = -2.000 dB), in dB, at f (Hz).
double AWeightingDb(double frequency_hz);

// Energy sum of levels (dB): 10 log10 sum 10^(L/10). Empty -> -infinity.
double EnergySumDb(std::span<const double> levels_db);

// Overall level of harmonics given as SPL (dB re 20 uPa): their energy sum.
double OverallLevelDb(std::span<const double> spl_db);

// A-weighted level: each harmonic weighted at its own (Doppler) frequency,
// then energy-summed. Both spans have one entry per harmonic.
double AWeightedLevelDb(std::span<const double> spl_db, std::span<const double> frequency_hz);

}  // namespace heron
