// The flyover run: what fixed observers hear while rotor 1's hub flies the
// case's [flight] path, as exposure metrics per observer (heron/levels/exposure.hpp).
//
// Quasi-steady method (README, "Flyover"): a ground observer at
// x_o hears at reception time t the field that HERON's evaluator gives for an
// observer moving with the hub at the hub-relative point xi = x_o - x_h(t)
// (the hub on the line of the leg whose time window holds the emission time
// tau_e, c (t - tau_e) = |x_o - x_h(tau_e)|; none: nothing arrives), at the
// Doppler-shifted frequencies a fixed observer hears; its mean square is the
// energy sum of the harmonics, A-weighted each at its received frequency.
// Every hub-relative point goes through RunCase (Phase I, the scheduler, the
// levels) as an observer of a case with the leg's rotor state.
//
//   heron::FlyoverHdf5Sink hdf5("out.h5", rotor_case, options, history);
//   heron::ExposureSink* sinks[] = {&hdf5};
//   heron::FlyoverSummary summary;
//   heron::RunFlyover(rotor_case, options, sinks, &summary);
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "heron/case/case.hpp"
#include "heron/levels/exposure.hpp"
#include "heron/case/flight.hpp"
#include "heron/flyover/history.hpp"
#include "heron/run/run.hpp"

namespace heron {

// One source's own exposure at a fixed observer (the breakdown of a case of
// two or more rotors): what the flyover gives with the other rotors silent,
// from the same steps as the totals. -infinity where the source has no level
// at any step.
struct SourceExposure {
  double sel_a_db = 0.0;   // dB re (20 uPa)^2 1 s
  double sel_z_db = 0.0;   // dB re (20 uPa)^2 1 s
  double lasmax_db = 0.0;  // dB re 20 uPa
  double lafmax_db = 0.0;  // dB re 20 uPa
};

// The exposures of observers [first, first + positions.size()) of `set`;
// `run_first` counts the observers of the sets before it (CSV numbers them
// through the run). A set arrives in one or more blocks, in order, after
// BeginSet.
struct ExposureBlock {
  const ObserverSet& set;
  bool plain = false;
  std::size_t first = 0;
  std::size_t run_first = 0;
  std::span<const Vec3> positions;     // m, fixed axes
  std::span<const Exposure> exposures;
  // With FlyoverOptions::time_above_db (T thresholds): per observer the
  // seconds L_AS is at or above each, observer-major (positions.size() x T).
  std::span<const double> time_above;
  // A case of two or more rotors: every source's own exposure, observer-major
  // (positions.size() x sources.size()), the sources being FlyoverSources'
  // (the same in every block); both empty for one rotor.
  std::span<const std::string> sources;
  std::span<const SourceExposure> source_exposures;
  // Per observer the certification bands' levels (dB re 20 uPa, 50 Hz .. 10
  // kHz: kCertificationBands per observer, observer-major) of PNLTM's 0.5 s
  // record; -infinity for a band with no energy, NaN throughout where there
  // is no EPNL.
  std::span<const double> band_spl_at_pnltm_db;
};

// The sources a flyover of `rotor_case` breaks its totals down into, as the
// outputs name them (SourceTag, heron/acoustics/results.hpp): "rotor1",
// "rotor2", ..., then the coherent groups ("rotors1_2"); none for a case of
// one rotor (its one source is the totals).
std::vector<std::string> FlyoverSources(const Case& rotor_case);

class ExposureSink {
 public:
  virtual ~ExposureSink() = default;
  virtual void BeginSet(const ObserverSet& /*set*/, bool /*plain*/) {}
  virtual void WriteBlock(const ExposureBlock& block) = 0;
  // As Sink::Close (heron/output/sinks.hpp): all of Finish but the commit,
  // true when done (Finish then only commits); RunFlyover closes every
  // sink, history sinks included, before any commits.
  virtual bool Close(const ConvergenceSummary& /*convergence*/) { return false; }
  // Before Close, when the run chose K (FlyoverOptions::settle_sel_a): the
  // harmonics every output holds and how they were chosen
  // (FlyoverSummary::harmonics_criterion).
  virtual void UseHarmonics(int /*harmonics*/, const std::string& /*criterion*/) {}
  virtual void Finish(const ConvergenceSummary& convergence) = 0;
};

// A chunk of FlyoverOptions::chunk_points: kFlyoverChunkPoints / 4 by
// default, about 68 MB of mean squares, peaks, certification bands and
// their noy bounds (136 bytes a point), with the chunk's observers (at most
// a 1/8 as many).
inline constexpr std::size_t kFlyoverChunkPoints = std::size_t{1} << 21;

struct FlyoverOptions {
  // Largest reception time step, s. On a leg along a grid axis the step is
  // the time the hub takes for spacing / q, q the smallest whole number that
  // keeps it at most this; elsewhere it is this.
  double max_time_step_s = 0.5;
  // Evaluate every observer and time on its own even where one hub-relative
  // map would serve (for tests of the map).
  bool per_observer = false;
  // The set is streamed in chunks of whole grid rows whose hub-relative
  // points over every leg stay within about this many (0: the default,
  // kFlyoverChunkPoints), so memory is bounded however many observers the
  // set holds. The outputs do not depend on it.
  std::size_t chunk_points = 0;
  // Observers whose step-by-step histories go to history sinks
  // (heron/flyover/history.hpp); committed with the other outputs.
  HistoryRequest history;
  // Exact mode: instead of RunOptions::harmonics (K0), evaluate at K = 2 K0,
  // 4 K0, ... up to 160 until SEL_A at every fixed observer changes by less
  // than 0.01 dB when harmonics K/2+1..K are added; the outputs are those of
  // that K (src/flyover/harmonic_count.hpp). `heron run` sets it when
  // --harmonics is not given.
  bool settle_sel_a = false;
  // The largest K settle_sel_a evaluates (the cap; there is always one
  // evaluation, at 2 K0). The evaluation's cost grows about as K^2 (the
  // samples per revolution follow K, and so does the work per sample; the
  // H-34 grass flyover: 3.8x from K = 10 to 20, 2.7x from 20 to 40). For the
  // H-34's 14.5 Hz blade passage 160 harmonics reach 2.3 kHz, near the
  // A-weighting's maximum (2.5 kHz; above it the weighting only falls); a
  // rotor with a blade passage above 70 Hz passes 11.2 kHz, where it has
  // fallen by 4 dB.
  int settle_max_harmonics = 160;
  // Time-above thresholds, dB(A) re 20 uPa: each observer's time with L_AS
  // at or above each (TimeAbove, heron/levels/exposure.hpp), computed in the
  // exposure stage from the same history, into ExposureBlock::time_above.
  std::vector<double> time_above_db;
  // Broadband self-noise summed directly at every hub-relative point instead
  // of read from each leg's far-field table (for tests of the table; about
  // a millisecond a point for the H-34).
  bool broadband_direct = false;
  // A case of two or more rotors: every source's own exposure too
  // (ExposureBlock::sources, FlyoverSources), at some cost per observer
  // (BENCHMARKS.md, "Flyover breakdown per rotor"). FlyoverCsvSink and
  // FlyoverHdf5Sink write it and need it; an operations run, whose outputs
  // have no breakdown, turns it off.
  bool breakdown = true;
};

struct FlyoverSummary {
  Summary evaluation;            // the hub-relative evaluations, summed over legs and sets
  std::size_t observers = 0;     // fixed observers
  std::size_t sets = 0;
  std::size_t legs = 0;
  std::size_t mapped_legs = 0;   // (leg, set) pairs served by one hub-relative map
  std::size_t direct_legs = 0;   // (leg, set) pairs evaluated per observer and time
  std::size_t hub_relative_points = 0;
  double min_time_step_s = 0.0, max_time_step_s = 0.0;
  double exposure_s = 0.0;       // time weighting and sums
  double total_s = 0.0;
  int harmonics = 0;             // K of every output (harmonics 1..K)
  // With settle_sel_a: the K at which SEL_A settled (harmonics K+1..2K, all
  // in the outputs, add less than 0.01 dB at every observer); 0 when it did
  // not by the cap, or when K was given.
  int settled_harmonics = 0;
  // How K was chosen: "as given" (RunOptions::harmonics), or with
  // settle_sel_a "SEL_A settled at K = 10 (within 0.01 dB of K = 20: largest
  // change 0.0001 dB, at observer 5631; evaluated at K = 20)".
  std::string harmonics_criterion = "as given";
  double sel_a_change_db = 0.0;  // with settle_sel_a: that largest change, dB
  std::vector<std::string> warnings;  // e.g. SEL_A not settled by the largest K

  std::string BriefReport() const;
};

// The rotors whose state flies `leg`: its [[flight.leg]]'s case's, or the
// case's own.
const std::vector<Rotor>& LegRotors(const Case& rotor_case, const FlightLeg& leg);

// The case as flown on `leg` with LegRotors' state: every rotor's hub velocity is the leg's, rotor
// 1's hub at the leg's start at time 0 (leg time), the other rotors at their
// offsets from rotor 1 in rotor 1's flight-path axes turned to the leg's
// heading, blade azimuths advanced to the leg's start time; no flight, no
// observers.
Case LegCase(const Case& rotor_case, const FlightLeg& leg);

// The track for outputs: the waypoints (m) and the times the hub passes them (s).
std::vector<double> WaypointTimes(const Flight& flight);

// Runs a case with [flight]: throws InputError (the key path, the values)
// for a path or observer outside the model, before any sink commits.
// control.progress hears the observers done (their exposures handed to the
// sinks) of the run's, after every chunk.
void RunFlyover(const Case& rotor_case, const RunOptions& options, std::span<ExposureSink* const> sinks,
                FlyoverSummary* summary, const RunControl& control = {}, const FlyoverOptions& flyover = {});

// The outputs a flyover run writes: HDF5 and CSV. `report` (--report, the
// harmonics at observers moving with the hub) throws InputError naming the
// case's [flight].
void CheckFlyoverOutputs(const Case& rotor_case, bool report);

// --aeroplane (RunOptions::aircraft) starts EPNL's tone correction at 80 Hz,
// and only a flyover case has EPNL: InputError naming `source` for a case
// without [flight], or for an operations file (rotor_case null: its
// day-night metrics have no EPNL).
void CheckAircraftOption(const RunOptions& options, const std::string& source, const Case* rotor_case);

// CSV, one row per observer:
//   observer,x_m,y_m,z_m,sel_a_db,sel_z_db,lasmax_db,lafmax_db,t_lasmax_s,duration_10db_s,
//   epnl_db,pnltm_db,t_pnltm_s,epnl_clipped
// (the last four empty where no 0.5 s record has any perceived noisiness);
// a case of two or more rotors adds, per FlyoverSources tag,
// sel_a_<tag>_db,sel_z_<tag>_db,lasmax_<tag>_db,lafmax_<tag>_db (empty where
// the source has no level).
class FlyoverCsvSink final : public ExposureSink {
 public:
  FlyoverCsvSink(const std::string& path, const Case& rotor_case);
  ~FlyoverCsvSink() override;
  FlyoverCsvSink(const FlyoverCsvSink&) = delete;
  FlyoverCsvSink& operator=(const FlyoverCsvSink&) = delete;
  void WriteBlock(const ExposureBlock& block) override;
  bool Close(const ConvergenceSummary& convergence) override;
  void Finish(const ConvergenceSummary& convergence) override;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// HDF5 (docs/OUTPUT-FORMAT.md, "Flyover files"): per set sel_a, sel_z,
// lasmax, lafmax, t_lasmax, duration_10db, epnl, pnltm, t_pnltm and
// epnl_clipped on the set's dimensions (with two or more rotors also
// sel_a_<tag>, sel_z_<tag>, lasmax_<tag>, lafmax_<tag> per FlyoverSources
// tag), band_spl_at_pnltm on (band, ...); a certification set's placement
// as group attributes; the track in the root group.
class FlyoverHdf5Sink final : public ExposureSink {
 public:
  FlyoverHdf5Sink(const std::string& path, const Case& rotor_case, const RunOptions& options,
                  const std::string& history, int compression);
  ~FlyoverHdf5Sink() override;
  FlyoverHdf5Sink(const FlyoverHdf5Sink&) = delete;
  FlyoverHdf5Sink& operator=(const FlyoverHdf5Sink&) = delete;
  void BeginSet(const ObserverSet& set, bool plain) override;
  void WriteBlock(const ExposureBlock& block) override;
  bool Close(const ConvergenceSummary& convergence) override;
  void UseHarmonics(int harmonics, const std::string& criterion) override;
  void Finish(const ConvergenceSummary& convergence) override;

 private:
  struct State;
  static void CreateMetrics(State& s);
  std::unique_ptr<State> state_;
};

}  // namespace heron
