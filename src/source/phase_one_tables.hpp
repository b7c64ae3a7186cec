// What Phase I prepares (include/heron/source/phase_one.hpp), as the evaluator reads
// it; immutable during Phase II.
#pragma once

#include <tbb/collaborative_call_once.h>

#include <memory>
#include <optional>
#include <vector>

#include "heron/source/coefficients.hpp"
#include "heron/source/kinematics.hpp"
#include "heron/case/model_options.hpp"
#include "heron/case/atmosphere.hpp"
#include "heron/source/source_table.hpp"

namespace heron {

// One level of exact mode's sample-count search: every stride-th sample of
// the finest table, built on first use. Most observers stop at the first
// level, so the finer tables (most of Phase I's time and memory) are built
// only when an observer needs them. The entries are those of the finest
// table (BuildSourceTable's stride), whichever levels exist and whichever
// thread asks first, so results do not depend on the thread count;
// collaborative_call_once lets threads that ask meanwhile join the build's
// parallel loop instead of blocking a worker.
class LazySourceTable {
 public:
  LazySourceTable(std::shared_ptr<const Rotor> rotor, int finest_samples, int stride, Geometry geometry, bool jerk)
      : rotor_(std::move(rotor)), finest_(finest_samples), stride_(stride), geometry_(geometry), jerk_(jerk) {}
  const SourceTable& Get() const {
    tbb::collaborative_call_once(
        once_, [this] { table_ = BuildSourceTable(*rotor_, finest_, geometry_, stride_, jerk_); });
    return table_;
  }

 private:
  std::shared_ptr<const Rotor> rotor_;
  int finest_, stride_;
  Geometry geometry_;
  bool jerk_;  // the thickness term's columns too
  mutable tbb::collaborative_once_flag once_;
  mutable SourceTable table_;
};

struct RotorPhaseOne {
  bool periodic = true;
  int num_harmonics = 0;
  std::vector<StationModel> stations;  // exact model
  // Exact mode, periodic rotors: samples per revolution doubling level by level.
  std::vector<std::unique_ptr<LazySourceTable>> levels;
  Heron1Coefficients coefficients;     // heron1 mode
  // heron1 mode samples the sources too sparsely (M / B times per period) to
  // see every close approach or Mach number peak; a table of the exact model
  // is scanned instead where a bound says the limits may be reached.
  SourceTable scan_table;
  // The terms evaluated (exact mode): the loading term unless `loading` is
  // false, the thickness term when `displaced_mass` (rho0 V per station, kg)
  // is not empty; the source tables then hold the jerk.
  bool loading = true;
  std::vector<double> displaced_mass;
  SourceTerms Terms() const { return {loading, displaced_mass}; }
  double max_speed = 0.0;   // m/s, over the scan table
  double max_extent = 0.0;  // largest source distance from the hub, m
  double load_bound_n = 0.0;  // LoadBoundN(rotor), N: the no-level floor's, once per run
};

struct PhaseOne {
  ModelOptions options;
  Geometry geometry = Geometry::kCorrect;
  std::vector<RotorPhaseOne> rotors;
  std::optional<Air> air;  // the case's air unless the run is free field: absorption applies
  std::optional<Ground> ground;  // the case's ground unless the run is free field: a reflected wave
};

}  // namespace heron
