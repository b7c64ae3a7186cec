// Certification metrics: noy, PNL, the tone correction, PNLT, band sharing
// and EPNL (ICAO Annex 16 Vol I Appendix 2).
//
// Tone correction: the worked example of ICAO Doc 9501, Environmental
// Technical Manual, Volume I (2015), Table 3-7 (a turbofan engine's
// spectrum; the aeroplane procedure, from 80 Hz), every step band by band.
// The table prints 2 to 6 decimals: steps 1 to 8 agree within 1e-3 dB.
// Step 9 (C) agrees with the printed values within their rounding (0.006 dB)
// except at 160 Hz and 250 Hz, where the table prints 0.29 and 0.61 for F =
// 2.33 and 4: Table A2-2 of Annex 16 gives F/3 - 1/2 = 0.278 and F/6 =
// 0.667, which is what is checked there (the same two discrepancies are
// noted by other open implementations checked against this table). The
// numbers are transcribed from the table as published by the ETM (also
// transcribed in the validation data of the open SQAT toolbox).
//
// ISO 3891:1978 Annex C prints the same spectrum's background and excess in
// thirds of a decibel: checked exactly (to rounding).
//
// EPNL: the ETM's integrated-method example (Vol I Table 4-4: 31 records
// with durations, EPNL 92.619 EPNdB over records 4 to 28; tests/data/etm/,
// whose README gives the transcription), within the table's rounding, and
// hand cases whose sums are written out here (tolerance 1e-9: the same sums
// in closed form).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "heron/levels/epnl.hpp"
#include "heron/levels/mean_square.hpp"
#include "heron/levels/noy.hpp"
#include "heron/levels/tone_correction.hpp"
#include "levels/plain_ln_exp.hpp"

namespace heron {
namespace {

using Spectrum = std::array<double, kCertificationBands>;
constexpr double kNone = -std::numeric_limits<double>::infinity();
constexpr double kInf = std::numeric_limits<double>::infinity();

Spectrum Flat(double level) {
  Spectrum s;
  s.fill(level);
  return s;
}
// Uniform in [0, 1), a fixed sequence from its seed.
struct Uniform {
  std::uint64_t state;
  double operator()() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  }
};
int Band(double hz) {
  for (int i = 0; i < kCertificationBands; ++i)
    if (CertificationBandHz(i) == hz) return i;
  return -1;
}

TEST(Noy, OneKilohertzBandAtFortyDecibelsIsFortyPndb) {
  Spectrum s = Flat(kNone);
  s[static_cast<std::size_t>(Band(1000))] = 40.0;
  EXPECT_NEAR(Noy(Band(1000), 40.0), 1.0, 1e-12);
  EXPECT_NEAR(PerceivedNoiseLevel(s), 40.0, 1e-12);
  // Loudness doubles per 10 dB at 1 kHz (M(b) = 0.030103 = lg 2 / 10).
  s[static_cast<std::size_t>(Band(1000))] = 50.0;
  EXPECT_NEAR(PerceivedNoiseLevel(s), 50.0, 1e-4);
}

TEST(Noy, TwoOneNoyBandsAddFifteenPercent) {
  Spectrum s = Flat(kNone);
  s[static_cast<std::size_t>(Band(500))] = 40.0;
  s[static_cast<std::size_t>(Band(1000))] = 40.0;
  EXPECT_NEAR(TotalNoy(s), 1.15, 1e-12);
  EXPECT_NEAR(PerceivedNoiseLevel(s), 40.0 + 10.0 / std::log10(2.0) * std::log10(1.15), 1e-12);
}

TEST(Noy, BelowSplDIsNoNoisiness) {
  EXPECT_EQ(Noy(Band(50), 48.9), 0.0);
  EXPECT_NEAR(Noy(Band(50), 49.0), 0.1, 1e-12);       // SPL(d): 0.1 noy
  EXPECT_NEAR(Noy(Band(50), 55.0), 0.3, 1e-12);       // SPL(e): 0.3 noy
  EXPECT_EQ(PerceivedNoiseLevel(Flat(kNone)), kNone);  // no noy at all
}

// The records' path (mean squares, one plain logarithm and exponential a
// band) against the standard's in levels (Noy's powers of ten), over
// random spectra and every band's range ends SPL(a), SPL(b), SPL(e),
// SPL(d) exactly and just below: the same range chosen at every end, N
// within 1e-13 relative (rounding), the levels LevelFromMeanSquare's
// within 1e-12 dB, and no energy (or NaN) no level and no noy.
TEST(Noy, MeanSquaresGiveTheLevelsNoysAndLevelsToRounding) {
  std::vector<Spectrum> spectra;
  Uniform next{777};
  for (int k = 0; k < 500; ++k) {
    Spectrum s;
    for (double& l : s) l = -10.0 + 160.0 * next();
    spectra.push_back(s);
  }
  for (double below : {0.0, 1e-9}) {
    Spectrum s;
    for (const auto end : {&NoyConstants::spl_a, &NoyConstants::spl_b, &NoyConstants::spl_e, &NoyConstants::spl_d}) {
      for (int i = 0; i < kCertificationBands; ++i) {
        const double at = NoyTable(i).*end;
        s[static_cast<std::size_t>(i)] = std::isfinite(at) ? at - below : 100.0;
      }
      spectra.push_back(s);
    }
  }
  Spectrum silent = Flat(70.0);
  silent[3] = kNone;
  silent[7] = std::numeric_limits<double>::quiet_NaN();
  spectra.push_back(silent);
  for (const Spectrum& s : spectra) {
    Spectrum ms, levels;
    for (std::size_t i = 0; i < ms.size(); ++i) ms[i] = std::isnan(s[i]) ? s[i] : MeanSquareFromLevel(s[i]);
    const double n = TotalNoyAndLevelsOfMeanSquares(ms, levels);
    EXPECT_EQ(n, TotalNoyOfMeanSquares(ms));
    Spectrum in_db;  // the levels as the dB path reads them: NaN is no level
    for (std::size_t i = 0; i < s.size(); ++i) in_db[i] = std::isnan(s[i]) ? kNone : s[i];
    const double want = TotalNoy(in_db);
    EXPECT_NEAR(n, want, 1e-13 * want);
    for (int i = 0; i < kCertificationBands; ++i) {
      const std::size_t u = static_cast<std::size_t>(i);
      EXPECT_NEAR(NoyOfMeanSquare(i, ms[u]), Noy(i, in_db[u]), 1e-13 * Noy(i, in_db[u])) << i << " " << s[u];
      if (ms[u] > 0.0)
        EXPECT_NEAR(levels[u], LevelFromMeanSquare(ms[u]), 1e-12) << i;
      else
        EXPECT_EQ(levels[u], kNone) << i;
    }
  }
}

// The records' noys are computed by the widest vector unit the CPU has
// (src/levels/noy.cpp): the same bits as one band at a time without
// vectors, written out here from Table A2-3 and the plain functions (this
// file is compiled for the baseline instruction set, without FMA).
TEST(Noy, MeanSquaresGiveTheSameBitsOnEveryInstructionSet) {
  Uniform next{4242};
  int compared = 0;
  for (int k = 0; k < 2000; ++k) {
    const int i = k % kCertificationBands;
    const NoyConstants& c = NoyTable(i);
    const double ms = MeanSquareFromLevel(10.0 + 140.0 * next());
    const double ln_ms = levels::PlainLn(ms);
    double slope = 10.0 * c.m_d, q = slope * std::log(MeanSquareFromLevel(c.spl_d)) - std::log(0.1);
    if (ms >= MeanSquareFromLevel(c.spl_e)) {
      slope = 10.0 * c.m_e;
      q = slope * std::log(MeanSquareFromLevel(c.spl_e)) - std::log(0.3);
    }
    if (ms >= MeanSquareFromLevel(c.spl_b)) {
      slope = 10.0 * c.m_b;
      q = slope * std::log(MeanSquareFromLevel(c.spl_b));
    }
    if (std::isfinite(c.spl_a) && ms >= MeanSquareFromLevel(c.spl_a)) {
      slope = 10.0 * c.m_c;
      q = slope * std::log(MeanSquareFromLevel(c.spl_c));
    }
    const double want = ms >= MeanSquareFromLevel(c.spl_d) ? levels::PlainExp(slope * ln_ms - q) : 0.0;
    EXPECT_EQ(NoyOfMeanSquare(i, ms), want) << i << " " << LevelFromMeanSquare(ms);
    compared += want > 0.0;
  }
  EXPECT_GT(compared, 1500);
}

// ETM Vol I Table 3-7: band, f (Hz), SPL, S, |dS|, SPL', S', S-bar, SPL'',
// F, C (dB; kInf where the table gives no value).
struct Row {
  double f, spl, s, ds, splp, sp, sb, splpp, F, C;
};
const Row kTable37[] = {
    {50, 0, kInf, kInf, kInf, kInf, kInf, kInf, 0, 0},
    {63, 0, kInf, kInf, kInf, kInf, kInf, kInf, 0, 0},
    {80, 70, kInf, kInf, 70, -8, -2.333333, 70, 0, 0},
    {100, 62, -8, kInf, 62, -8, 3.333333, 67.6667, 0, 0},
    {125, 70, 8, 16, 71, 9, 6.6667, 71, 0, 0},
    {160, 80, 10, 2, 80, 9, 2.6667, 77.6667, 2.333333, 0.29},
    {200, 82, 2, 8, 82, 2, -1.333333, 80.333333, 1.6667, 0.06},
    {250, 83, 1, 1, 79, -3, -1.333333, 79, 4, 0.61},
    {315, 76, -7, 8, 76, -3, 0.333333, 77.6667, 0, 0},
    {400, 80, 4, 11, 78, 2, 1, 78, 2, 0.17},
    {500, 80, 0, 4, 80, 2, 0, 79, 0, 0},
    {630, 79, -1, 1, 79, -1, 0, 79, 0, 0},
    {800, 78, -1, 0, 78, -1, -0.333333, 79, 0, 0},
    {1000, 80, 2, 3, 80, 2, -0.6667, 78.6667, 0, 0},
    {1250, 78, -2, 4, 78, -2, -0.333333, 78, 0, 0},
    {1600, 76, -2, 0, 76, -2, 0.333333, 77.6667, 0, 0},
    {2000, 79, 3, 5, 79, 3, 1, 78, 0, 0},
    {2500, 85, 6, 3, 79, 0, -0.333333, 79, 6, 2},
    {3150, 79, -6, 12, 79, 0, -2.6667, 78.6667, 0, 0},
    {4000, 78, -1, 5, 78, -1, -6.333333, 76, 2, 0.33},
    {5000, 71, -7, 6, 71, -7, -8, 69.6667, 0, 0},
    {6300, 60, -11, 4, 60, -11, -8.6667, 61.6667, 0, 0},
    {8000, 54, -6, 5, 54, -6, -8, 53, 0, 0},
    {10000, 45, -9, 3, 45, -9, kInf, 45, 0, 0},
};

TEST(ToneCorrection, ReproducesEveryStepOfEtmTable37) {
  Spectrum spl;
  for (int i = 0; i < kCertificationBands; ++i) {
    ASSERT_EQ(CertificationBandHz(i), kTable37[i].f);
    spl[static_cast<std::size_t>(i)] = kTable37[i].spl;
  }
  const ToneCorrectionSteps t = ToneCorrection(spl, Aircraft::kAeroplane);
  const auto near = [](double got, double want, const char* step, int i) {
    if (std::isinf(want)) return;
    EXPECT_NEAR(got, want, 1e-3) << step << " at " << kTable37[i].f << " Hz";
  };
  for (int i = 0; i < kCertificationBands; ++i) {
    const std::size_t u = static_cast<std::size_t>(i);
    near(t.s[u], kTable37[i].s, "step 1, S", i);
    near(t.delta_s[u], kTable37[i].ds, "step 2, |dS|", i);
    near(t.spl_prime[u], kTable37[i].splp, "step 4, SPL'", i);
    near(t.s_prime[u], kTable37[i].sp, "step 5, S'", i);
    near(t.s_bar[u], kTable37[i].sb, "step 6, S-bar", i);
    near(t.spl_bg[u], kTable37[i].splpp, "step 7, SPL''", i);
    near(t.f[u], kTable37[i].F, "step 8, F", i);
    const double f = kTable37[i].f;
    if (f == 160) {
      EXPECT_NEAR(t.c[u], 2.333333 / 3 - 0.5, 1e-6);
    } else if (f == 250) {
      EXPECT_NEAR(t.c[u], 4.0 / 6.0, 1e-12);
    } else {
      EXPECT_NEAR(t.c[u], kTable37[i].C, 0.006) << "step 9, C at " << f << " Hz";
    }
  }
  EXPECT_NEAR(t.c_max_db, 2.0, 1e-12);
  EXPECT_EQ(CertificationBandHz(t.c_max_band), 2500.0);
}

// ISO 3891:1978 Annex C, columns 7 (SPL'') and 8 (F, every positive excess)
// from 80 Hz, in thirds of a decibel as printed (tests/data/etm/README.md).
const int kIso3891BackgroundThirds[] = {210, 203, 213, 233, 241, 237, 233, 234, 237, 237, 237,
                                        236, 234, 233, 234, 237, 236, 228, 209, 185, 159, 135};
const int kIso3891ExcessThirds[] = {0, 0, 0, 7, 5, 12, 0, 6, 3, 0, 0, 4, 0, 0, 3, 18, 1, 6, 4, 0, 3, 0};

TEST(ToneCorrection, ReproducesTheBackgroundAndExcessOfIso3891AnnexC) {
  Spectrum spl;
  for (int i = 0; i < kCertificationBands; ++i) spl[static_cast<std::size_t>(i)] = kTable37[i].spl;
  const ToneCorrectionSteps t = ToneCorrection(spl, Aircraft::kAeroplane);
  const int start = ToneSearchStartBand(Aircraft::kAeroplane);
  ASSERT_EQ(CertificationBandHz(start), 80.0);
  int tones = 0;
  for (int i = start; i < kCertificationBands; ++i) {
    const std::size_t u = static_cast<std::size_t>(i);
    const int k = i - start;
    EXPECT_NEAR(3.0 * t.spl_bg[u], kIso3891BackgroundThirds[k], 1e-9) << CertificationBandHz(i) << " Hz";
    const double excess = spl[u] - t.spl_bg[u];
    EXPECT_NEAR(3.0 * std::max(excess, 0.0), kIso3891ExcessThirds[k], 1e-9) << CertificationBandHz(i) << " Hz";
    // Step 8 keeps F from 1.5 dB (Table A2-2 gives no correction below).
    EXPECT_EQ(t.f[u], excess >= 1.5 ? excess : 0.0) << CertificationBandHz(i) << " Hz";
    tones += t.f[u] > 0.0;
  }
  EXPECT_EQ(tones, 6);  // 160, 200, 250, 400, 2500 and 4000 Hz
  EXPECT_NEAR(t.c_max_db, 2.0, 1e-12);
}

TEST(ToneCorrection, SixtyThreeHertzToneIsCorrectedOnlyFromTheHelicopterStartBand) {
  Spectrum s = Flat(60.0);
  s[static_cast<std::size_t>(Band(63))] = 70.0;
  // By hand: S(63) = +10, S(80) = -10, |dS| = 20 > 5 with S(80) <= 0 and
  // S(63) > 0: SPL(63) encircled, SPL'(63) = 60; all S' = 0, SPL'' = 60, F =
  // 10 dB, C = F / 6 below 500 Hz.
  const ToneCorrectionSteps heli = ToneCorrection(s, Aircraft::kHelicopter);
  EXPECT_NEAR(heli.f[static_cast<std::size_t>(Band(63))], 10.0, 1e-12);
  EXPECT_NEAR(heli.c_max_db, 10.0 / 6.0, 1e-12);
  EXPECT_EQ(heli.c_max_band, Band(63));
  // Aeroplanes start at 80 Hz: the 63 Hz band is outside the search.
  const ToneCorrectionSteps plane = ToneCorrection(s, Aircraft::kAeroplane);
  EXPECT_EQ(plane.c_max_db, 0.0);
  EXPECT_EQ(plane.c_max_band, -1);
}

TEST(ToneCorrection, ToneBelowItsNoyThresholdIsMasked) {
  // A 3 dB tone over a flat 30 dB spectrum: F = 3 dB. At 1 kHz (SPL(d) =
  // 16 dB) C = F / 3 = 1 dB; at 100 Hz the 33 dB band is below SPL(d) = 34
  // dB, has no noisiness, and takes no correction.
  Spectrum s = Flat(30.0);
  s[static_cast<std::size_t>(Band(1000))] = 33.0;
  EXPECT_NEAR(ToneCorrection(s, Aircraft::kHelicopter).c_max_db, 1.0, 1e-12);
  s = Flat(30.0);
  s[static_cast<std::size_t>(Band(100))] = 33.0;
  const ToneCorrectionSteps t = ToneCorrection(s, Aircraft::kHelicopter);
  EXPECT_NEAR(t.f[static_cast<std::size_t>(Band(100))], 3.0, 1e-12);
  EXPECT_EQ(t.c_max_db, 0.0);
}

// ToneCorrectionMaxDb (the flyover's records) is the ten steps' C_max,
// bit for bit: ETM Table 3-7's spectrum and pseudo-random spectra (a
// fixed linear congruential sequence) with tones, silent bands (-infinity),
// levels straddling the noy thresholds, and the noisiness cut off above
// every band in turn (the lean steps stop two bands above the highest
// band with any noy), for both start bands.
TEST(ToneCorrection, MaxAloneIsTheTenStepsMaxBitForBit) {
  std::vector<Spectrum> spectra;
  Spectrum table;
  for (int i = 0; i < kCertificationBands; ++i) table[static_cast<std::size_t>(i)] = kTable37[i].spl;
  spectra.push_back(table);
  Uniform next{12345};
  for (int k = 0; k < 400; ++k) {
    Spectrum s;
    const double base = 10.0 + 80.0 * next(), tilt = -2.0 + 3.0 * next();
    for (int i = 0; i < kCertificationBands; ++i) {
      double l = base + tilt * i + 6.0 * next();
      if (next() < 0.15) l += 5.0 + 20.0 * next();  // a tone
      if (next() < 0.05) l = -kInf;                  // a silent band
      s[static_cast<std::size_t>(i)] = l;
    }
    const int cut = k % (kCertificationBands + 1);  // no noy above `cut`
    for (int i = cut; i < kCertificationBands && k % 2 == 1; ++i)
      s[static_cast<std::size_t>(i)] = std::min(s[static_cast<std::size_t>(i)], NoyTable(i).spl_d - 0.5 - 10.0 * next());
    spectra.push_back(s);
  }
  int corrected = 0;
  for (const Spectrum& s : spectra)
    for (Aircraft a : {Aircraft::kHelicopter, Aircraft::kAeroplane}) {
      const double full = ToneCorrection(s, a).c_max_db;
      EXPECT_EQ(ToneCorrectionMaxDb(s, a), full);
      corrected += full > 0.0;
    }
  EXPECT_GT(corrected, 200) << "the spectra should exercise the correction";
}

TEST(ToneCorrection, TableA22Ranges) {
  EXPECT_EQ(ToneCorrectionOfF(1.4, 1000), 0.0);
  EXPECT_NEAR(ToneCorrectionOfF(1.5, 100), 0.0, 1e-12);
  EXPECT_NEAR(ToneCorrectionOfF(1.5, 1000), 0.0, 1e-12);
  EXPECT_NEAR(ToneCorrectionOfF(3.0, 6300), 0.5, 1e-12);
  EXPECT_NEAR(ToneCorrectionOfF(19.0, 5000), 19.0 / 3.0, 1e-12);
  EXPECT_NEAR(ToneCorrectionOfF(25.0, 400), 10.0 / 3.0, 1e-12);
  EXPECT_NEAR(ToneCorrectionOfF(25.0, 500), 20.0 / 3.0, 1e-12);
}

double Integral(const std::vector<double>& pnlt, int first, int last, double dt) {
  double sum = 0.0;
  for (int k = first; k <= last; ++k) sum += dt * std::pow(10.0, pnlt[static_cast<std::size_t>(k)] / 10.0);
  return 10.0 * std::log10(sum / 10.0);
}

TEST(Epnl, ConstantLevelForTenSecondsIsItsLevel) {
  const std::vector<double> pnlt(20, 90.0), dt(20, 0.5);
  const Epnl e = EffectivePerceivedNoiseLevel(pnlt, dt, {});
  EXPECT_NEAR(e.epnl_db, 90.0, 1e-9);
  EXPECT_NEAR(e.duration_correction_db, 0.0, 1e-9);
  EXPECT_TRUE(e.clipped);  // the whole history is within 10 dB
}

TEST(Epnl, BandSharingAddsTheMeanCorrectionWithinOneSecond) {
  const std::vector<double> pnlt = {80, 85, 90, 95, 100, 95, 90, 85, 80}, dt(9, 0.5);
  const std::vector<double> c = {0, 0, 3, 3, 1, 3, 3, 0, 0};
  const Epnl e = EffectivePerceivedNoiseLevel(pnlt, dt, c);
  // Records 2..6 are within 1 s of the maximum (record 4): mean C 2.6, less
  // C = 1 at the maximum.
  EXPECT_NEAR(e.band_sharing_db, 1.6, 1e-12);
  EXPECT_NEAR(e.pnltm_db, 101.6, 1e-12);
  EXPECT_NEAR(e.tone_correction_db, 1.0, 1e-12);
  EXPECT_EQ(e.first_record, 2);
  EXPECT_EQ(e.last_record, 6);
  EXPECT_FALSE(e.clipped);
  EXPECT_NEAR(e.duration_correction_db, Integral(pnlt, 2, 6, 0.5) - 100.0, 1e-9);
  EXPECT_NEAR(e.epnl_db, Integral(pnlt, 2, 6, 0.5) + 1.6, 1e-9);
  // A larger C at the maximum than around it: no adjustment.
  const std::vector<double> c2 = {0, 0, 1, 1, 3, 1, 1, 0, 0};
  EXPECT_EQ(EffectivePerceivedNoiseLevel(pnlt, dt, c2).band_sharing_db, 0.0);
}

TEST(Epnl, WindowEndsMoveOutwardWhenCloserToTheTenDecibelDownPoint) {
  // PNLTM - 10 = 90: the first record at or above it is 91 (record 2);
  // record 1, 89.8, is closer to 90 and opens the window. The last is 91
  // (record 4); record 5, 88, is farther and stays out.
  const std::vector<double> pnlt = {80, 89.8, 91, 100, 91, 88, 80}, dt(7, 0.5);
  const Epnl e = EffectivePerceivedNoiseLevel(pnlt, dt, {});
  EXPECT_EQ(e.first_record, 1);
  EXPECT_EQ(e.last_record, 4);
  EXPECT_NEAR(e.epnl_db, Integral(pnlt, 1, 4, 0.5), 1e-9);
}

TEST(Epnl, DipsInsideTheWindowCount) {
  const std::vector<double> pnlt = {70, 95, 80, 100, 95, 70}, dt(6, 0.5);
  const Epnl e = EffectivePerceivedNoiseLevel(pnlt, dt, {});
  EXPECT_EQ(e.first_record, 1);
  EXPECT_EQ(e.last_record, 4);
  EXPECT_NEAR(e.epnl_db, Integral(pnlt, 1, 4, 0.5), 1e-9);
}

TEST(Epnl, IntegratedMethodWeighsRecordsByTheirDurations) {
  // Records of 1, 2 and 1 s at 90, 100, 90 TPNdB: 10 lg((10^9 + 2 * 10^10 +
  // 10^9) / 10) = 93.424 EPNdB.
  const std::vector<double> pnlt = {70, 90, 100, 90, 70}, dt = {1, 1, 2, 1, 1};
  const Epnl e = EffectivePerceivedNoiseLevel(pnlt, dt, {});
  EXPECT_NEAR(e.epnl_db, 10.0 * std::log10((1e9 + 2e10 + 1e9) / 10.0), 1e-9);
  EXPECT_NEAR(e.epnl_db, 93.424, 5e-4);
  EXPECT_NEAR(e.pnltm_db, 100.0, 1e-12);
}

// ETM Vol I Table 4-4 (tests/data/etm/table-4-4.csv): PNLTR to 0.01 TPNdB
// and durations to 0.0001 s; the table prints EPNL 92.619 and PNLTM 97.40,
// so the tolerances are half their last digits.
TEST(Epnl, EtmIntegratedExampleIsItsEpnlOverRecordsFourToTwentyEight) {
  std::ifstream in(std::string(HERON_SOURCE_DIR) + "/tests/data/etm/table-4-4.csv");
  ASSERT_TRUE(in.good());
  std::string line;
  std::getline(in, line);
  ASSERT_EQ(line, "pnlt_db,dt_s");
  std::vector<double> pnlt, dt;
  while (std::getline(in, line)) {
    const std::size_t comma = line.find(',');
    pnlt.push_back(std::stod(line.substr(0, comma)));
    dt.push_back(std::stod(line.substr(comma + 1)));
  }
  ASSERT_EQ(pnlt.size(), 31u);
  const Epnl e = EffectivePerceivedNoiseLevel(pnlt, dt, {});
  EXPECT_NEAR(e.pnltm_db, 97.40, 5e-3);
  EXPECT_EQ(e.first_record, 3);  // records 4 to 28, counted from 1
  EXPECT_EQ(e.last_record, 27);
  EXPECT_NEAR(e.epnl_db, 92.619, 5e-4);
  EXPECT_FALSE(e.clipped);
  EXPECT_EQ(e.band_sharing_db, 0.0);  // no tone corrections given
  EXPECT_NEAR(e.duration_correction_db, e.epnl_db - e.pnltm_db, 1e-12);
}

TEST(Epnl, PnltIsPnlPlusTheLargestToneCorrection) {
  Spectrum s = Flat(60.0);
  s[static_cast<std::size_t>(Band(63))] = 70.0;
  const PnltRecord r = PnltOfSpectrum(s, Aircraft::kHelicopter);
  EXPECT_NEAR(r.pnl_db, PerceivedNoiseLevel(s), 1e-12);
  EXPECT_NEAR(r.tone_correction_db, 10.0 / 6.0, 1e-12);
  EXPECT_NEAR(r.pnlt_db, r.pnl_db + 10.0 / 6.0, 1e-12);
}

TEST(BandRecords, StepsOfAnyLengthKeepTheirEnergyInHalfSecondRecords) {
  // Steps of 0.3 s and 0.7 s, unaligned with the records: every band's
  // energy (mean square times duration) is the same in the records.
  BandRecords records;
  std::vector<float> step(kCertificationBands);
  double energy = 0.0, t = 1.13;
  for (int k = 0; k < 20; ++k) {
    const double dt = k % 2 == 0 ? 0.3 : 0.7;
    t += dt;
    for (int i = 0; i < kCertificationBands; ++i) step[static_cast<std::size_t>(i)] = static_cast<float>(1e-3 * (1 + (k + i) % 5));
    energy += step[3] * dt;
    AddStepToBandRecords(t, dt, step, records);
  }
  double in_records = 0.0;
  for (std::size_t r = 0; r < records.size(); ++r) in_records += records.mean_square_pa2[r * kCertificationBands + 3] * kEpnlRecordS;
  EXPECT_NEAR(in_records / energy, 1.0, 1e-12);
  EXPECT_EQ(records.StartS(0), 1.0);  // the record holding t = 1.13 s
}

TEST(BandRecords, EpnlOfRecordsIsEveryRecordsPnltThroughTheWindow) {
  // A flyover-like history: a broad spectrum rising and falling 40 dB, with
  // a tone that moves through the bands, so that the tone correction (only
  // evaluated where it can matter) changes from record to record. The
  // result must be that of every record corrected (PnltOfSpectrum and
  // EffectivePerceivedNoiseLevel), to rounding.
  BandRecords records;
  std::vector<float> step(kCertificationBands);
  const int steps = 160;
  for (int k = 0; k < steps; ++k) {
    const double level = 85.0 - 40.0 * std::abs(k - 70) / 90.0;
    for (int i = 0; i < kCertificationBands; ++i) {
      double l = level - 0.8 * i + (i == (k / 7) % kCertificationBands ? 9.0 : 0.0);
      step[static_cast<std::size_t>(i)] = static_cast<float>(4e-10 * std::pow(10.0, l / 10.0));
    }
    AddStepToBandRecords(0.45 * (k + 1), 0.45, step, records);
  }
  EpnlScratch scratch;
  const HistoryEpnl fast = EpnlOfBandRecords(records, Aircraft::kHelicopter, scratch);
  std::vector<double> pnlt, c, dt;
  for (std::size_t r = 0; r < records.size(); ++r) {
    Spectrum spl;
    for (std::size_t i = 0; i < spl.size(); ++i)
      spl[i] = 10.0 * std::log10(records.mean_square_pa2[r * kCertificationBands + i] / 4e-10);
    const PnltRecord p = PnltOfSpectrum(spl, Aircraft::kHelicopter);
    pnlt.push_back(p.pnlt_db);
    c.push_back(p.tone_correction_db);
    dt.push_back(0.5);
  }
  const Epnl full = EffectivePerceivedNoiseLevel(pnlt, dt, c);
  EXPECT_NEAR(fast.epnl_db, full.epnl_db, 1e-9);
  EXPECT_NEAR(fast.pnltm_db, full.pnltm_db, 1e-9);
  EXPECT_NEAR(fast.t_pnltm_s, records.StartS(static_cast<std::size_t>(full.max_record)) + 0.25, 1e-12);
  EXPECT_EQ(fast.clipped, full.clipped);
  EXPECT_GT(full.band_sharing_db + full.tone_correction_db, 0.0) << "the case should exercise the tone correction";
}

// A flyover-like history of steps: levels rising 60 dB to a peak and
// falling again (so that the tails lie far below the window and their
// records are skipped by their bound), with a moving tone, steps of 0.45
// s and 0.3 s unaligned with the records, a gap of silence inside the
// window (a dip) and silent steps at the ends. EpnlOfBandSteps must give
// what AddStepToBandRecords and EpnlOfBandRecords (every record summed)
// give, bit for bit, and the spectrum at PNLTM must be that record's.
std::vector<std::vector<float>> HistorySteps(std::vector<double>& t_end, std::vector<double>& dt, double peak_db) {
  std::vector<std::vector<float>> bands;
  double t = 3.1;
  for (int k = 0; k < 240; ++k) {
    const double d = k % 3 == 0 ? 0.3 : 0.45;
    t += d;
    const double level = peak_db - 60.0 * std::abs(k - 120) / 120.0;
    const bool silent = (k > 125 && k < 128) || k < 3 || k > 236;
    std::vector<float> step(kCertificationBands, 0.0f);
    for (int i = 0; i < kCertificationBands && !silent; ++i) {
      const double l = level - 1.1 * i + (i == (k / 9) % 12 ? 8.0 : 0.0);
      step[static_cast<std::size_t>(i)] = static_cast<float>(4e-10 * std::pow(10.0, l / 10.0));
    }
    bands.push_back(step);
    t_end.push_back(t);
    dt.push_back(d);
  }
  return bands;
}

TEST(BandSteps, EpnlOfStepsIsThatOfEveryRecordSummedBitForBit) {
  for (double peak : {95.0, 60.0, 20.0}) {  // loud, near the noy thresholds, below them all
    std::vector<double> t_end, dt;
    const std::vector<std::vector<float>> bands = HistorySteps(t_end, dt, peak);
    BandRecords records;
    std::vector<BandStep> steps;
    for (std::size_t k = 0; k < bands.size(); ++k) {
      AddStepToBandRecords(t_end[k], dt[k], bands[k], records);
      steps.push_back({t_end[k], dt[k], bands[k].data(),
                       StepNoyBound(std::span<const float, kCertificationBands>(bands[k].data(), kCertificationBands))});
    }
    EpnlScratch a, b;
    const HistoryEpnl full = EpnlOfBandRecords(records, Aircraft::kHelicopter, a);
    std::vector<double> at_pnltm(kCertificationBands, std::numeric_limits<double>::quiet_NaN());
    const HistoryEpnl fast = EpnlOfBandSteps(steps, Aircraft::kHelicopter, b, at_pnltm);
    EXPECT_EQ(fast.epnl_db, full.epnl_db) << "peak " << peak;
    EXPECT_EQ(fast.pnltm_db, full.pnltm_db) << "peak " << peak;
    EXPECT_EQ(fast.clipped, full.clipped) << "peak " << peak;
    EXPECT_EQ(fast.max_record, full.max_record) << "peak " << peak;
    if (peak == 20.0) {
      EXPECT_EQ(full.epnl_db, kNone) << "below every noy threshold";
      EXPECT_TRUE(std::isnan(fast.t_pnltm_s));
      EXPECT_TRUE(std::isnan(at_pnltm[0])) << "left as it was";
      continue;
    }
    EXPECT_EQ(fast.t_pnltm_s, full.t_pnltm_s) << "peak " << peak;
    ASSERT_GE(full.max_record, 0);
    for (std::size_t i = 0; i < kCertificationBands; ++i) {
      const double ms = records.mean_square_pa2[static_cast<std::size_t>(full.max_record) * kCertificationBands + i];
      EXPECT_EQ(at_pnltm[i], LevelFromMeanSquare(ms)) << "band " << i;
    }
    if (peak == 95.0) {
      // The tails are far below the window: the bound skips their records.
      EXPECT_LT(std::count(b.summed.begin(), b.summed.end(), 1), static_cast<long>(records.size()) / 2)
          << "records summed, of " << records.size();
    }
  }
}

TEST(BandSteps, StepsOutOfTimeOrderGiveTheRecordsTheyAddUpTo) {
  // Steps given out of time order (the first still the earliest, so no
  // record is cut): each record sums its steps in the order given, as
  // AddStepToBandRecords does over the same sequence, bit for bit.
  std::vector<double> t_end, dt;
  const std::vector<std::vector<float>> bands = HistorySteps(t_end, dt, 95.0);
  std::vector<std::size_t> order(bands.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::reverse(order.begin() + 1, order.end());
  BandRecords records;
  std::vector<BandStep> steps;
  for (std::size_t k : order) {
    AddStepToBandRecords(t_end[k], dt[k], bands[k], records);
    steps.push_back({t_end[k], dt[k], bands[k].data(),
                     StepNoyBound(std::span<const float, kCertificationBands>(bands[k].data(), kCertificationBands))});
  }
  EpnlScratch a, b;
  const HistoryEpnl full = EpnlOfBandRecords(records, Aircraft::kHelicopter, a);
  std::vector<double> at_pnltm(kCertificationBands);
  const HistoryEpnl fast = EpnlOfBandSteps(steps, Aircraft::kHelicopter, b, at_pnltm);
  ASSERT_TRUE(std::isfinite(full.epnl_db));
  EXPECT_EQ(fast.epnl_db, full.epnl_db);
  EXPECT_EQ(fast.pnltm_db, full.pnltm_db);
  EXPECT_EQ(fast.t_pnltm_s, full.t_pnltm_s);
  EXPECT_EQ(fast.max_record, full.max_record);
  EXPECT_FALSE(b.sorted.empty()) << "the records' steps were sorted";
}

TEST(BandSteps, HistoriesCutNearTheWindowGiveTheStandardsWindowAndEpnl) {
  // Records of one step each (0.5 s, aligned), 1.5 dB apart about a peak,
  // the history cut a few records into either side of the 10 dB-down
  // window, its end record moved by up to 1.5 dB: so the window reaches the
  // history's end record, or stops one short of it and either stays there
  // or takes it as the closer to PNLTM - 10 (not clipped: Annex 16 App 2
  // §4.5.1 judges the window before that). EpnlOfBandSteps and
  // EpnlOfBandRecords must give the EPNL, PNLTM's record and clipping of
  // every record's PNLT through EffectivePerceivedNoiseLevel.
  const auto spectrum = [](double level) {
    std::vector<float> step(kCertificationBands);
    for (int i = 0; i < kCertificationBands; ++i)
      step[static_cast<std::size_t>(i)] = static_cast<float>(4e-10 * std::pow(10.0, (level - 1.1 * i) / 10.0));
    return step;
  };
  int moved_onto_end = 0, clipped = 0, cases = 0;
  for (int side = 0; side < 2; ++side)
    for (int keep = 4; keep <= 10; ++keep)
      for (int tenth = 0; tenth <= 15; ++tenth) {
        // Records -keep..keep about the peak on the kept side, 40 on the other.
        std::vector<std::vector<float>> bands;
        const int from = side == 0 ? -keep : -40, to = side == 0 ? 40 : keep;
        for (int k = from; k <= to; ++k) {
          const bool end = k == (side == 0 ? from : to);
          bands.push_back(spectrum(95.0 - 1.5 * std::abs(k) - (end ? 0.1 * tenth : 0.0)));
        }
        BandRecords records;
        std::vector<BandStep> steps;
        for (std::size_t k = 0; k < bands.size(); ++k) {
          const double t = 10.0 + 0.5 * static_cast<double>(k + 1);
          AddStepToBandRecords(t, 0.5, bands[k], records);
          steps.push_back({t, 0.5, bands[k].data(),
                           StepNoyBound(std::span<const float, kCertificationBands>(bands[k].data(), kCertificationBands))});
        }
        EpnlScratch a, b;
        const HistoryEpnl full = EpnlOfBandRecords(records, Aircraft::kHelicopter, a);
        std::vector<double> at_pnltm(kCertificationBands);
        const HistoryEpnl fast = EpnlOfBandSteps(steps, Aircraft::kHelicopter, b, at_pnltm);
        const std::string at = "side " + std::to_string(side) + ", keep " + std::to_string(keep) + ", tenth " +
                               std::to_string(tenth);
        ASSERT_TRUE(std::isfinite(full.epnl_db)) << at;
        EXPECT_EQ(fast.epnl_db, full.epnl_db) << at;
        EXPECT_EQ(fast.pnltm_db, full.pnltm_db) << at;
        EXPECT_EQ(fast.max_record, full.max_record) << at;
        EXPECT_EQ(fast.clipped, full.clipped) << at;
        // Every record's PNLT through the window, as the standard reads it
        // (the check independent of the records' bounds and ranges), which
        // also counts the cases covered.
        const std::size_t n = records.size();
        std::vector<double> pnlt(n), dt(n, kEpnlRecordS), c(n);
        for (std::size_t r = 0; r < n; ++r) {
          std::array<double, kCertificationBands> spl;
          for (std::size_t i = 0; i < kCertificationBands; ++i)
            spl[i] = LevelFromMeanSquare(records.mean_square_pa2[r * kCertificationBands + i]);
          const PnltRecord p = PnltOfSpectrum(spl, Aircraft::kHelicopter);
          pnlt[r] = p.pnlt_db;
          c[r] = p.tone_correction_db;
        }
        const Epnl e = EffectivePerceivedNoiseLevel(pnlt, dt, c);
        EXPECT_EQ(fast.clipped, e.clipped) << at;
        EXPECT_EQ(fast.max_record, e.max_record) << at;
        EXPECT_NEAR(fast.epnl_db, e.epnl_db, 1e-9) << at;  // the levels from the noys' logarithms: to rounding
        const bool onto_end = side == 0 ? e.first_record == 0 : e.last_record == static_cast<int>(n) - 1;
        moved_onto_end += onto_end && !e.clipped ? 1 : 0;
        clipped += e.clipped ? 1 : 0;
        ++cases;
      }
  EXPECT_GT(moved_onto_end, 2) << "of " << cases << ": the closer end record taken, not clipped";
  EXPECT_GT(clipped, 2) << "of " << cases;
  EXPECT_LT(clipped + moved_onto_end, cases - 2) << "and windows inside the history";
}

TEST(BandSteps, ARecordsBoundHoldsItsNoyAndIsBelowItsStepsTotalsSummed) {
  // Each record's bound (its steps' largest band noy and their sums of band
  // noys) is at least the record's own N, wherever the history lies against
  // the thresholds and however long its steps (stretched three times, most
  // records lie within one step, where the bound is that step's N), and
  // below the sum of its steps' N where two steps make it: N = 0.85 n_max +
  // 0.15 sum n counts n_max once, not once a step.
  for (auto [peak, stretch] : {std::pair{95.0, 1.0}, std::pair{60.0, 1.0}, std::pair{95.0, 3.0}}) {
    std::vector<double> t_end, dt;
    const std::vector<std::vector<float>> bands = HistorySteps(t_end, dt, peak);
    for (std::size_t k = 0; k < t_end.size(); ++k) {
      t_end[k] *= stretch;
      dt[k] *= stretch;
    }
    BandRecords records;
    std::vector<BandStep> steps;
    std::vector<double> step_total;
    for (std::size_t k = 0; k < bands.size(); ++k) {
      AddStepToBandRecords(t_end[k], dt[k], bands[k], records);
      const std::span<const float, kCertificationBands> b(bands[k].data(), kCertificationBands);
      steps.push_back({t_end[k], dt[k], bands[k].data(), StepNoyBound(b)});
      std::array<double, kCertificationBands> raised;
      for (std::size_t i = 0; i < raised.size(); ++i) raised[i] = static_cast<double>(b[i]) * (1.0 + 1e-9);
      step_total.push_back(TotalNoyOfMeanSquares(raised));
    }
    EpnlScratch scratch;
    std::vector<double> at_pnltm(kCertificationBands);
    EpnlOfBandSteps(steps, Aircraft::kHelicopter, scratch, at_pnltm);
    ASSERT_EQ(scratch.bound.size(), records.size());
    int shared = 0, tighter = 0;
    for (std::size_t r = 0; r < records.size(); ++r) {
      const double n = TotalNoyOfMeanSquares(std::span<const double, kCertificationBands>(
          records.mean_square_pa2.data() + r * kCertificationBands, kCertificationBands));
      EXPECT_GE(scratch.bound[r], n) << "record " << r << ", peak " << peak << ", stretch " << stretch;
      // The steps with noisiness in record r, and their N summed (the plain bound).
      const double lo = records.StartS(r), hi = lo + kEpnlRecordS;
      double totals = 0.0;
      int in = 0;
      for (std::size_t k = 0; k < steps.size(); ++k)
        if (t_end[k] > lo && t_end[k] - dt[k] < hi && step_total[k] > 0.0) {
          totals += step_total[k];
          ++in;
        }
      if (in < 2 || !(n > 0.0)) continue;
      ++shared;
      if (scratch.bound[r] < totals) ++tighter;
    }
    EXPECT_GT(shared, 100) << "peak " << peak << ", stretch " << stretch;
    EXPECT_EQ(tighter, shared) << "peak " << peak << ", stretch " << stretch;
  }
}

TEST(BandRecords, NoNoisinessAnywhereIsNoEpnl) {
  BandRecords records;
  std::vector<float> step(kCertificationBands, 1e-12f);  // far below every SPL(d)
  AddStepToBandRecords(0.5, 0.5, step, records);
  EpnlScratch scratch;
  const HistoryEpnl e = EpnlOfBandRecords(records, Aircraft::kHelicopter, scratch);
  EXPECT_EQ(e.epnl_db, kNone);
  EXPECT_TRUE(std::isnan(e.t_pnltm_s));
}

}  // namespace
}  // namespace heron
