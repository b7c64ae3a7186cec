// The effective perceived noise level EPNL of a flyover from its records:
// ICAO Annex 16 Vol I Appendix 2 §4.4 (PNLTM and the band-sharing
// adjustment), §4.5 (the duration correction over the 10 dB-down window)
// and §4.1 (EPNL = PNLTM + D); records of 0.5 s, or the integrated method's
// records of given durations (Appendix 2 §5, Appendix 5 for helicopters).
#pragma once

#include <limits>
#include <span>
#include <vector>

#include "heron/levels/noy.hpp"
#include "heron/levels/tone_correction.hpp"

namespace heron {

// The reference duration of the duration correction, T0 = 10 s.
inline constexpr double kEpnlReferenceDurationS = 10.0;
// The record length of a band history, 0.5 s.
inline constexpr double kEpnlRecordS = 0.5;

// One record's PNL, tone correction C_max and PNLT = PNL + C_max.
struct PnltRecord {
  double pnl_db = 0;
  double tone_correction_db = 0;
  double pnlt_db = 0;
};
PnltRecord PnltOfSpectrum(std::span<const double, kCertificationBands> spl_db, Aircraft aircraft);

struct Epnl {
  double pnltm_db = 0;               // the largest PNLT, plus the band-sharing adjustment
  double epnl_db = 0;                // EPNdB
  double duration_correction_db = 0; // D, from the records' maximum PNLT
  int max_record = 0;                // 0-based record of the largest PNLT
  int first_record = 0;              // the 10 dB-down window, 0-based, inclusive
  int last_record = 0;
  double tone_correction_db = 0;     // C_max at the largest PNLT
  double band_sharing_db = 0;        // the adjustment added to PNLTM (>= 0)
  // The window reaches the first or the last record: the history may not
  // hold the whole 10 dB-down window, and EPNL may be low.
  bool clipped = false;
  bool clipped_at_first = false, clipped_at_last = false;  // which end (both: the whole history)
};

// EPNL of records with tone-corrected levels `pnlt_db` (TPNdB) and durations
// `dt_s` (s), and their tone corrections `c_max_db` for the band-sharing
// adjustment (empty: no adjustment, as for records given without their
// spectra). Band sharing averages C over the records within 1 s of the
// maximum (5 records of 0.5 s). Requires at least one record with a finite
// PNLT; records without one (no noy) carry no energy.
//
// Window: from the first to the last record with PNLT >= PNLTM - 10 (PNLTM
// without the band-sharing adjustment), each end moved one record outward
// when that record's PNLT is closer to PNLTM - 10; every record between
// (dips below PNLTM - 10 too) counts. D = 10 lg(sum dt 10^(PNLT/10) / T0) -
// PNLTM, with PNLTM the records' maximum (before band sharing), and EPNL =
// PNLTM + D with the adjusted PNLTM: band sharing raises EPNL by its
// adjustment.
Epnl EffectivePerceivedNoiseLevel(std::span<const double> pnlt_db, std::span<const double> dt_s,
                                  std::span<const double> c_max_db);

// A band history in 0.5 s records for EPNL (Annex 16 App 2 §3: band levels
// every 0.5 s): record r holds reception times [0.5 r, 0.5 (r + 1)) s, each
// certification band's mean square the linear average over the record of
// the steps that overlap it (silence where none does).
struct BandRecords {
  long first = 0;                        // the first record's number r
  std::vector<double> mean_square_pa2;   // [(r - first) * kCertificationBands + i], Pa^2
  std::size_t size() const { return mean_square_pa2.size() / kCertificationBands; }
  double StartS(std::size_t record) const { return kEpnlRecordS * static_cast<double>(first + static_cast<long>(record)); }
  void Clear() { mean_square_pa2.clear(); }
};
// Adds a step holding `band_mean_square_pa2` (one per certification band)
// over [t_end_s - dt_s, t_end_s) to the records. Steps come in time order.
void AddStepToBandRecords(double t_end_s, double dt_s, std::span<const float> band_mean_square_pa2,
                          BandRecords& records);

// EPNL of a band history's records, PNLTM's time (the record's centre, s)
// and the window's clipping; -infinity levels (and a NaN time) when no record
// has any perceived noisiness. The same as PnltOfSpectrum on every record
// and EffectivePerceivedNoiseLevel (helicopter or aeroplane tone
// correction); `scratch` is reused from call to call.
struct HistoryEpnl {
  double epnl_db = -std::numeric_limits<double>::infinity();
  double pnltm_db = -std::numeric_limits<double>::infinity();
  double t_pnltm_s = std::numeric_limits<double>::quiet_NaN();
  bool clipped = false;
  long max_record = -1;  // PNLTM's record, 0-based within `records` (-1: none): its spectrum is the band spectrum at PNLTM
};
struct EpnlScratch {
  // A step's part in a record (EpnlOfBandSteps): the step, the record, the
  // fraction of the record it holds.
  struct StepInRecord {
    std::size_t step = 0, record = 0;
    double weight = 0.0;
  };
  std::vector<double> noy, pnl, pnlt, c_max, dt, spl_db, mean_square_pa2, bound, bound_largest, bound_sum;
  std::vector<char> exact, summed;
  std::vector<std::size_t> start, next;
  std::vector<StepInRecord> pairs, sorted;
};
HistoryEpnl EpnlOfBandRecords(const BandRecords& records, Aircraft aircraft, EpnlScratch& scratch);

// One step of a history for EpnlOfBandSteps: its certification bands' mean
// squares (Pa^2) held over [t_end_s - dt_s, t_end_s), and the parts of its
// noys that bound the total noy N of any record it is averaged into
// (StepNoyBound).
struct BandStep {
  double t_end_s = 0.0;
  double dt_s = 0.0;
  const float* band_mean_square_pa2 = nullptr;  // kCertificationBands values
  NoyParts noy_bound;
};
// The largest band noy and the sum of the band noys of a step's bands, each
// band raised by 1e-9 (the rounding of a record's weights). A record is a
// weighted mean of its steps (weights summing to 1 at most), so each band's
// mean square is at most its steps' largest and its noy (increasing) at
// most theirs: the record's largest band noy is at most its steps' largest,
// its sum of noys at most the sum of its steps' sums, and its N = 0.85 n_max
// + 0.15 sum n at most 0.85 times the one plus 0.15 times the other.
NoyParts StepNoyBound(std::span<const float, kCertificationBands> band_mean_square_pa2);
// EPNL of the 0.5 s records the steps make (in time order), as
// AddStepToBandRecords over the steps and EpnlOfBandRecords give it, bit for
// bit; `pnltm_band_spl_db` (kCertificationBands) receives PNLTM's record's
// band levels (left as they are without EPNL). A record's bands are summed
// and its PNL found only where its bound (from its steps' noy_bound)
// could reach within 10 + 20/3 dB of the largest PNL, or where the window,
// its neighbours or band sharing read it: a record further down cannot be
// PNLTM, lie in the window or be read (the tone correction adds at most
// 20/3 dB), as EpnlOfBandRecords already skips its tone correction.
HistoryEpnl EpnlOfBandSteps(std::span<const BandStep> steps, Aircraft aircraft, EpnlScratch& scratch,
                            std::span<double> pnltm_band_spl_db);

}  // namespace heron
