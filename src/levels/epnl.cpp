#include "heron/levels/epnl.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "heron/levels/mean_square.hpp"
#include "heron/levels/noy.hpp"

namespace heron {
namespace {

// The 0.5 s records (numbered from t = 0) a step held over [t_start,
// t_end) touches: floor(t_start / 0.5) to ceil(t_end / 0.5) - 1, by
// truncation (exact below 2^52 records; std::floor and std::ceil are calls
// on the baseline instruction set, two per step of every history).
struct RecordSpan {
  long first = 0, last = -1;
};
RecordSpan RecordsOfStep(double t_start, double t_end) {
  const double a = t_start / kEpnlRecordS, b = t_end / kEpnlRecordS;
  long first = static_cast<long>(a), last = static_cast<long>(b);
  if (a < static_cast<double>(first)) --first;  // floor
  if (b > static_cast<double>(last)) ++last;    // ceil
  return {first, last - 1};
}
// The time (s) of [t_start, t_end) within record r.
double OverlapWithRecord(double t_start, double t_end, long r) {
  return std::min(t_end, kEpnlRecordS * static_cast<double>(r + 1)) -
         std::max(t_start, kEpnlRecordS * static_cast<double>(r));
}

}  // namespace

PnltRecord PnltOfSpectrum(std::span<const double, kCertificationBands> spl_db, Aircraft aircraft) {
  PnltRecord r;
  r.pnl_db = PerceivedNoiseLevel(spl_db);
  r.tone_correction_db = ToneCorrection(spl_db, aircraft).c_max_db;
  r.pnlt_db = r.pnl_db + r.tone_correction_db;  // Annex 16 App 2 §4.3, step 10
  return r;
}

Epnl EffectivePerceivedNoiseLevel(std::span<const double> pnlt, std::span<const double> dt,
                                  std::span<const double> c_max) {
  const int n = static_cast<int>(pnlt.size());
  if (dt.size() != pnlt.size() || (!c_max.empty() && c_max.size() != pnlt.size()))
    throw std::invalid_argument("EPNL: the records' PNLT, durations and tone corrections differ in number");
  const auto u = [](int i) { return static_cast<std::size_t>(i); };
  Epnl e;
  e.max_record = -1;
  for (int k = 0; k < n; ++k) {
    if (std::isfinite(pnlt[u(k)]) && (e.max_record < 0 || pnlt[u(k)] > pnlt[u(e.max_record)])) e.max_record = k;
  }
  if (e.max_record < 0) throw std::invalid_argument("EPNL: no record has a perceived noise level");
  const int km = e.max_record;
  const double pnlt_max = pnlt[u(km)];
  // Band sharing (Annex 16 App 2 §4.4.2): the mean C of the records within
  // +-1 s of the maximum, less C there, when positive.
  if (!c_max.empty()) {
    e.tone_correction_db = c_max[u(km)];
    // Each record's start (s) as the running sum of the durations before it,
    // the maximum's first, then every record's in order (no array: this
    // runs once per observer).
    double start_max = 0.0;
    for (int k = 0; k < km; ++k) start_max += dt[u(k)];
    double sum = 0.0, start = 0.0;
    int count = 0;
    for (int k = 0; k < n; start += dt[u(k)], ++k) {
      if (std::abs(start - start_max) > 1.0 + 1e-9) continue;
      sum += c_max[u(k)];
      ++count;
    }
    const double adjustment = sum / count - c_max[u(km)];
    if (adjustment > 0.0) e.band_sharing_db = adjustment;
  }
  e.pnltm_db = pnlt_max + e.band_sharing_db;
  // The 10 dB-down window (§4.5.1), from the records' own maximum.
  const double down = pnlt_max - 10.0;
  const auto above = [&](int k) { return std::isfinite(pnlt[u(k)]) && pnlt[u(k)] >= down; };
  int first = km, last = km;
  for (int k = 0; k < km; ++k)
    if (above(k)) {
      first = k;
      break;
    }
  for (int k = n - 1; k > km; --k)
    if (above(k)) {
      last = k;
      break;
    }
  e.clipped_at_first = first == 0;
  e.clipped_at_last = last == n - 1;
  e.clipped = e.clipped_at_first || e.clipped_at_last;
  const auto closer = [&](int outer, int inner) {
    return std::isfinite(pnlt[u(outer)]) && std::abs(pnlt[u(outer)] - down) < std::abs(pnlt[u(inner)] - down);
  };
  if (first > 0 && closer(first - 1, first)) --first;
  if (last < n - 1 && closer(last + 1, last)) ++last;
  e.first_record = first;
  e.last_record = last;
  // D = 10 lg(sum dt 10^(PNLT/10) / T0) - PNLTM (§4.5.2; §5.2 for records
  // of their own durations); EPNL = PNLTM + D.
  double energy = 0.0;
  for (int k = first; k <= last; ++k)
    if (std::isfinite(pnlt[u(k)])) energy += dt[u(k)] * PowerRatio(pnlt[u(k)]);
  // D is taken from the records' own maximum ("the maximum value of PNLT",
  // 14 CFR Part 36 App. A, A36.4.5.1), so that the band-sharing adjustment
  // raises EPNL as it raises PNLTM (from the adjusted PNLTM it would cancel).
  e.duration_correction_db = LevelOfPowerRatio(energy / kEpnlReferenceDurationS) - pnlt_max;
  e.epnl_db = e.pnltm_db + e.duration_correction_db;
  return e;
}

void AddStepToBandRecords(double t_end, double dt, std::span<const float> band_ms, BandRecords& records) {
  if (!(dt > 0.0)) return;
  const double t_start = t_end - dt;
  const RecordSpan span = RecordsOfStep(t_start, t_end);
  constexpr std::size_t nb = kCertificationBands;
  if (records.mean_square_pa2.empty()) records.first = span.first;
  for (long r = std::max(span.first, records.first); r <= span.last; ++r) {
    const double overlap = OverlapWithRecord(t_start, t_end, r);
    if (!(overlap > 0.0)) continue;
    const std::size_t at = static_cast<std::size_t>(r - records.first) * nb;
    if (records.mean_square_pa2.size() < at + nb) records.mean_square_pa2.resize(at + nb, 0.0);
    const double weight = overlap / kEpnlRecordS;
    for (std::size_t i = 0; i < nb; ++i) records.mean_square_pa2[at + i] += weight * band_ms[i];
  }
}

namespace {

// EPNL of `n` records (0.5 s each, the first numbered `first`): `fill(r, ms)`
// writes record r's band mean squares (Pa^2) into ms, `bound(r)` is at least
// its total noy N (+infinity: none known; 0: it has none). A record is filled only where it can
// matter (EpnlOfBandSteps says when), its tone correction only where that
// can change the result.
template <typename Fill, typename Bound>
HistoryEpnl EpnlOfRecords(std::size_t n, long first, Fill&& fill, Bound&& bound, Aircraft aircraft,
                          EpnlScratch& scratch, std::span<double> pnltm_band_spl_db) {
  HistoryEpnl out;
  if (n == 0) return out;
  constexpr std::size_t nb = kCertificationBands;
  std::vector<double>& noy = scratch.noy;
  std::vector<double>& pnl = scratch.pnl;
  std::vector<double>& pnlt = scratch.pnlt;
  std::vector<double>& c_max = scratch.c_max;
  std::vector<double>& spl = scratch.spl_db;
  std::vector<double>& ms = scratch.mean_square_pa2;
  std::vector<char>& exact = scratch.exact;
  std::vector<char>& summed = scratch.summed;
  // A summed record's total noy N; PNL and PNLT only where corrected
  // (-infinity elsewhere: EffectivePerceivedNoiseLevel reads those as
  // below the window, which they are, see below).
  noy.assign(n, 0.0);
  pnl.assign(n, -std::numeric_limits<double>::infinity());
  pnlt.assign(n, -std::numeric_limits<double>::infinity());
  c_max.assign(n, 0.0);
  spl.resize(n * nb);  // grown, not cleared: every record read is filled first
  ms.resize(n * nb);
  exact.assign(n, 0);
  summed.assign(n, 0);
  scratch.dt.assign(n, kEpnlRecordS);
  const auto sum = [&](std::size_t r) {
    if (summed[r]) return;
    summed[r] = 1;
    fill(r, ms.data() + r * nb);
    // The bands' levels (the tone correction's) from the noys' own logarithms.
    noy[r] = TotalNoyAndLevelsOfMeanSquares(std::span<const double, nb>(ms.data() + r * nb, nb),
                                            std::span<double, nb>(spl.data() + r * nb, nb));
  };
  // A record's PNL and its tone correction (Annex 16 App 2 §4.3), summed first.
  const auto correct = [&](std::size_t r) {
    if (exact[r]) return;
    sum(r);
    exact[r] = 1;
    pnl[r] = PnlOfNoy(noy[r]);
    if (std::isfinite(pnl[r]))
      c_max[r] = ToneCorrectionMaxDb(std::span<const double, nb>(spl.data() + r * nb, nb), aircraft);
    pnlt[r] = pnl[r] + c_max[r];
  };
  // PNL = 40 + (10 / lg 2) lg N is below `level` where N is below this (less
  // 1e-9 of it, far more than PnlOfNoy's rounding): records compared by
  // their N need no logarithm.
  const auto noy_below = [](double level) { return std::exp2((level - 40.0) / 10.0) * (1.0 - 1e-9); };
  // The largest PNL: the record of the largest bound first, corrected, then
  // every record whose bound reaches within 10 + 20/3 dB of its PNLT (2e-9:
  // the rounding of the bounds). PNLTM is at least that PNLT, so the others
  // are below PNLTM - 10 whatever their tone correction, and stay -infinity
  // (EffectivePerceivedNoiseLevel reads only records above PNLTM - 10, and
  // those the window's ends and band sharing read, which are summed below).
  std::size_t top = 0;
  for (std::size_t r = 1; r < n; ++r)
    if (bound(r) > bound(top)) top = r;
  if (!(bound(top) > 0.0)) return out;  // no record has any noy
  correct(top);
  // The reach as a total noy: PNL = 40 + (10 / lg 2) lg N, N = 2^((PNL - 40) / 10).
  const double reach = std::isfinite(pnlt[top]) ? std::exp2((pnlt[top] - 10.0 - 20.0 / 3.0 - 2e-9 - 40.0) / 10.0) : 0.0;
  // The records with any noy lie in [a, b]: every step below reads only
  // those (the others have N = 0 and PNLT -infinity, which no step below
  // selects), and those the window's ends and band sharing add.
  double noy_max = 0.0;
  std::size_t a = n, b = 0;
  for (std::size_t r = 0; r < n; ++r) {
    if (bound(r) > 0.0 && bound(r) >= reach) sum(r);
    if (noy[r] > 0.0) {
      a = std::min(a, r);
      b = r;
    }
    noy_max = std::max(noy_max, noy[r]);
  }
  if (!(noy_max > 0.0)) return out;
  // The tone correction (the costly step) only for the records
  // EffectivePerceivedNoiseLevel reads; C is at most 20/3 dB, so the others
  // keep PNLT = PNL there, and the result is that of every record corrected:
  // - PNLTM (the records' largest PNLT): the record of the largest PNL, then
  //   every record whose PNL + 20/3 could pass the largest PNLT so far;
  // - the window's ends: from either end toward PNLTM, the first record at
  //   or above PNLTM - 10 (a record with PNL there is; one within 20/3 below
  //   it is corrected to see);
  // - every record inside the window (its energy), beside its ends (which
  //   end is closer to PNLTM - 10) and within band sharing's +-1 s.
  // So every record left uncorrected is below PNLTM - 10 and outside the
  // records those steps read, whatever its exact PNLT.
  constexpr double kCMax = 20.0 / 3.0 + 1e-9;  // the largest tone correction, and rounding
  std::size_t top_pnl = a;
  for (std::size_t r = a; r <= b; ++r)
    if (noy[r] > noy[top_pnl]) top_pnl = r;
  correct(top_pnl);
  double pnlt_max = pnlt[top_pnl];
  double passes = noy_below(pnlt_max - kCMax);  // a record with less N cannot pass pnlt_max
  for (std::size_t r = a; r <= b; ++r) {
    if (noy[r] < passes) continue;
    correct(r);
    if (pnlt[r] > pnlt_max) {
      pnlt_max = pnlt[r];
      passes = noy_below(pnlt_max - kCMax);
    }
  }
  std::size_t km = a;
  for (std::size_t r = a; r <= b; ++r)
    if (pnlt[r] > pnlt[km]) km = r;
  const double down = pnlt_max - 10.0;
  const double may_reach = noy_below(down - kCMax);
  const auto reaches = [&](std::size_t k) {
    if (pnlt[k] >= down) return true;
    if (exact[k] || noy[k] < may_reach) return false;
    correct(k);
    return pnlt[k] >= down;
  };
  std::size_t first_k = km, last_k = km;
  for (std::size_t k = a; k < km; ++k)
    if (reaches(k)) {
      first_k = k;
      break;
    }
  for (std::size_t k = b; k > km; --k)
    if (reaches(k)) {
      last_k = k;
      break;
    }
  const long lo = std::min(static_cast<long>(first_k) - 1, static_cast<long>(km) - 2);
  const long hi = std::max(static_cast<long>(last_k) + 1, static_cast<long>(km) + 2);
  const std::size_t from = static_cast<std::size_t>(std::max(lo, 0L));
  const std::size_t to = static_cast<std::size_t>(std::min(hi, static_cast<long>(n) - 1));
  for (std::size_t r = from; r <= to; ++r) correct(r);
  // EffectivePerceivedNoiseLevel of the records that have a PNLT or that it
  // reads beside them: every record outside lies below the window, the same
  // result (the records' starts differ by whole records, exactly), with the
  // window's ends and PNLTM's record counted from `a`, and clipped only at
  // an end of the whole history.
  a = std::min(a, from);
  b = std::max(b, to);
  const std::size_t m = b - a + 1;
  const Epnl e = EffectivePerceivedNoiseLevel(std::span<const double>(pnlt).subspan(a, m),
                                              std::span<const double>(scratch.dt).subspan(a, m),
                                              std::span<const double>(c_max).subspan(a, m));
  const long max_record = static_cast<long>(a) + e.max_record;
  out.epnl_db = e.epnl_db;
  out.pnltm_db = e.pnltm_db;
  out.t_pnltm_s = kEpnlRecordS * static_cast<double>(first + max_record) + 0.5 * kEpnlRecordS;
  out.clipped = (a == 0 && e.clipped_at_first) || (b == n - 1 && e.clipped_at_last);
  out.max_record = max_record;
  const std::size_t at = static_cast<std::size_t>(max_record) * nb;
  for (std::size_t i = 0; i < pnltm_band_spl_db.size() && i < nb; ++i)
    pnltm_band_spl_db[i] = LevelFromMeanSquare(ms[at + i]);
  return out;
}

}  // namespace

HistoryEpnl EpnlOfBandRecords(const BandRecords& records, Aircraft aircraft, EpnlScratch& scratch) {
  constexpr std::size_t nb = kCertificationBands;
  return EpnlOfRecords(
      records.size(), records.first,
      [&](std::size_t r, double* ms) { std::copy_n(records.mean_square_pa2.data() + r * nb, nb, ms); },
      [](std::size_t) { return std::numeric_limits<double>::infinity(); }, aircraft, scratch, {});
}

NoyParts StepNoyBound(std::span<const float, kCertificationBands> band_ms) {
  std::array<double, kCertificationBands> raised;
  for (std::size_t i = 0; i < raised.size(); ++i) raised[i] = static_cast<double>(band_ms[i]) * (1.0 + 1e-9);
  return NoyPartsOfMeanSquares(raised);
}

HistoryEpnl EpnlOfBandSteps(std::span<const BandStep> steps, Aircraft aircraft, EpnlScratch& scratch,
                            std::span<double> pnltm_band_spl_db) {
  // No step with any noy: no record has any (each is a weighted mean of its steps).
  if (std::none_of(steps.begin(), steps.end(),
                   [](const BandStep& b) { return b.dt_s > 0.0 && b.noy_bound.sum > 0.0; }))
    return {};
  // One pass over the steps: the records each overlaps and its weight in
  // them, numbered as AddStepToBandRecords numbers them (from the first
  // step's first record), and the parts of each record's bound (StepNoyBound):
  // its steps' largest band noy, and the sum of their sums in step order.
  std::vector<EpnlScratch::StepInRecord>& pairs = scratch.pairs;
  std::vector<double>& largest = scratch.bound_largest;
  std::vector<double>& sums = scratch.bound_sum;
  pairs.clear();
  largest.clear();
  sums.clear();
  long first = 0;
  std::size_t n = 0;    // records (largest and sums grow ahead of it, by doubling)
  bool ordered = true;  // steps in time order give their records in order: no sort
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const double t_end = steps[s].t_end_s, dt = steps[s].dt_s;
    if (!(dt > 0.0)) continue;
    const double t_start = t_end - dt;
    const RecordSpan span = RecordsOfStep(t_start, t_end);
    if (pairs.empty() && n == 0) first = span.first;
    for (long r = std::max(span.first, first); r <= span.last; ++r) {
      const double overlap = OverlapWithRecord(t_start, t_end, r);
      if (!(overlap > 0.0)) continue;
      const std::size_t at = static_cast<std::size_t>(r - first);
      ordered = ordered && (pairs.empty() || at >= pairs.back().record);
      pairs.push_back({s, at, overlap / kEpnlRecordS});
      if (sums.size() <= at) {
        sums.resize(std::max(at + 1, 2 * sums.size()), 0.0);
        largest.resize(sums.size(), 0.0);
      }
      largest[at] = std::max(largest[at], steps[s].noy_bound.largest);
      sums[at] += steps[s].noy_bound.sum;
      n = std::max(n, at + 1);
    }
  }
  // Each record's pairs in time order: a run of `pairs` where the steps came
  // in order, else a counting sort (stable: a record's steps keep their order).
  std::vector<std::size_t>& start = scratch.start;
  start.assign(n + 1, 0);
  for (const EpnlScratch::StepInRecord& p : pairs) ++start[p.record + 1];
  for (std::size_t r = 0; r < n; ++r) start[r + 1] += start[r];
  const EpnlScratch::StepInRecord* by_record = pairs.data();
  if (!ordered) {
    std::vector<std::size_t>& next = scratch.next;
    std::vector<EpnlScratch::StepInRecord>& sorted = scratch.sorted;
    next.assign(start.begin(), start.end() - 1);
    sorted.resize(pairs.size());
    for (const EpnlScratch::StepInRecord& p : pairs) sorted[next[p.record]++] = p;
    by_record = sorted.data();
  }
  // Each record's bound of N = 0.85 n_max + 0.15 sum n (StepNoyBound).
  std::vector<double>& bounds = scratch.bound;
  bounds.resize(n);
  for (std::size_t r = 0; r < n; ++r) bounds[r] = 0.85 * largest[r] + 0.15 * sums[r];
  constexpr std::size_t nb = kCertificationBands;
  return EpnlOfRecords(
      n, first,
      [&](std::size_t r, double* ms) {
        std::fill_n(ms, nb, 0.0);
        for (std::size_t j = start[r]; j < start[r + 1]; ++j) {
          const float* band = steps[by_record[j].step].band_mean_square_pa2;
          const double w = by_record[j].weight;
          for (std::size_t i = 0; i < nb; ++i) ms[i] += w * band[i];
        }
      },
      [&](std::size_t r) { return bounds[r]; }, aircraft, scratch, pnltm_band_spl_db);
}

}  // namespace heron
