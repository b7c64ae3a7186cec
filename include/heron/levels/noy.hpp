// Perceived noisiness (noy) and the perceived noise level PNL of a
// one-third-octave spectrum: ICAO Annex 16 Vol I Appendix 2 §4.2 and its
// Table A2-3 (the mathematical formulation of the noy tables; the same as
// 14 CFR Part 36 Appendix A, A36.4.2 and Table A36-3).
#pragma once

#include <array>
#include <span>
#include <string>

namespace heron {

// The 24 certification bands: nominal 50 Hz .. 10 kHz.
inline constexpr int kCertificationBands = 24;
// Nominal centre of certification band i (0 = 50 Hz .. 23 = 10 kHz), Hz.
double CertificationBandHz(int i);
// Index of certification band i in the bands of heron/levels/bands.hpp.
int CertificationBandIndex(int i);
// The column of band i in the band histories' CSV (`heron metrics`,
// `--band-history`): "L_50" .. "L_10000".
std::string CertificationBandColumn(int i);

// The noy table's constants of one band (Annex 16 Table A2-3): SPL(a..e), dB,
// and the slopes M(b..e), 1/dB (M(c) is unused where SPL(a) is infinite).
struct NoyConstants {
  double spl_a, spl_b, spl_c, spl_d, spl_e;
  double m_b, m_c, m_d, m_e;
};
const NoyConstants& NoyTable(int i);

// Perceived noisiness n (noy) of certification band i at level `spl_db`
// (dB re 20 uPa; 0 below SPL(d), for -infinity and NaN too).
double Noy(int i, double spl_db);

// Total perceived noisiness N = n_max + 0.15 (sum n - n_max) (Annex 16 App 2
// eq. 4.2.1 step 2) and PNL = 40 + (10 / lg 2) lg N, PNdB (step 3). A
// spectrum with no noy at all (N = 0) has PNL -infinity.
double TotalNoy(std::span<const double, kCertificationBands> spl_db);
double PerceivedNoiseLevel(std::span<const double, kCertificationBands> spl_db);
double PnlOfNoy(double total_noy);

// The same from band mean squares (Pa^2) instead of levels: n = k (ms /
// ms_x)^(10 M) = exp(10 M ln ms - q), ms_x = p0^2 10^(SPL_x / 10), one
// logarithm and one exponential per band in plain arithmetic that
// vectorises (the flyover's records; src/levels/plain_ln_exp.hpp); equal
// to Noy of the level to rounding (about 1e-15 relative).
double NoyOfMeanSquare(int i, double mean_square_pa2);
double TotalNoyOfMeanSquares(std::span<const double, kCertificationBands> mean_square_pa2);
// The bands' largest noy and their sum, the two parts of N = n_max + 0.15
// (sum n - n_max), from the same noys as TotalNoyOfMeanSquares.
struct NoyParts {
  double largest = 0.0;
  double sum = 0.0;
};
NoyParts NoyPartsOfMeanSquares(std::span<const double, kCertificationBands> mean_square_pa2);
double PerceivedNoiseLevelOfMeanSquares(std::span<const double, kCertificationBands> mean_square_pa2);
// N as TotalNoyOfMeanSquares, bit for bit, and the bands' levels 10 lg(ms /
// p0^2) in `spl_db` from the same logarithms (-infinity for no energy;
// LevelFromMeanSquare's to rounding): what a record's PNL and its tone
// correction read, at one logarithm a band.
double TotalNoyAndLevelsOfMeanSquares(std::span<const double, kCertificationBands> mean_square_pa2,
                                      std::span<double, kCertificationBands> spl_db);

}  // namespace heron
