// End to end (EvaluateFootprint: Phase I + Phase II), H-34 case.
//
// BM_Footprint/<mode>/<threads>: the 100 x 100 ground grid at 20 ft under
//   the hub, Z = 0; mode 0 = exact (10 harmonics, automatic samples), 1 =
//   heron1. UseRealTime (TBB works on other threads); `observers` is
//   observers per second of wall time.
// BM_Heron1BaselineGrid: the 1969-algorithm BASELINE (not the library) on
//   100 observers spread over the same grid, one thread.
// BM_PhaseOne/<mode>: what EvaluateFootprint's Phase I computes, alone.
// Sweeps, one thread, `observers`/s: BM_SweepObservers/<mode>/<J> (J x 1
//   strips of the grid rows), BM_SweepHarmonics/<K> (exact),
//   BM_SweepStations/<mode>/<n>, BM_SweepBlades/<mode>/<B>, the last three
//   on a 20 x 20 grid at 100 ft.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "bench_cases.hpp"
#include "heron/source/coefficients.hpp"
#include "heron/run/run.hpp"
#include "heron/source/source_table.hpp"
#include "heron1_1969_baseline.hpp"

namespace heron::bench {
namespace {

Mode ModeOf(std::int64_t arg) { return arg == 0 ? Mode::kExact : Mode::kHeron1; }

void Run(benchmark::State& state, const Case& rc, const RunOptions& options) {
  for (auto _ : state) {
    Footprint fp = EvaluateFootprint(rc, options);
    benchmark::DoNotOptimize(fp.rotors[0].p_cos_pa.data());
  }
  state.counters["observers"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * rc.observers.size(), benchmark::Counter::kIsRate);
}

void BM_Footprint(benchmark::State& state) {
  Case rc = H34();
  SetGroundGrid(rc, 100, 100);
  RunOptions options;
  options.mode = ModeOf(state.range(0));
  options.harmonics = 10;
  options.threads = static_cast<int>(state.range(1));
  Run(state, rc, options);
}
BENCHMARK(BM_Footprint)
    ->ArgNames({"mode", "threads"})
    ->Args({0, 1})->Args({0, 2})->Args({1, 1})->Args({1, 2})
    ->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_Heron1BaselineGrid(benchmark::State& state) {
  Case rc = H34();
  SetStridedGrid(rc, 100);
  for (auto _ : state) {
    BaselineSpectra b = Heron1BaselineRun(rc);
    benchmark::DoNotOptimize(b.p_cos_pa.data());
  }
  state.counters["observers"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * rc.observers.size(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Heron1BaselineGrid)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(1.0);

// The same Phase I calls as EvaluateFootprint (src/footprint.cpp) for the H-34
// rotor: exact mode's finest table (first << 4 samples) and its four
// subsampled levels; heron1 mode's coefficients and its 512-sample limit-scan table.
void BM_PhaseOne(benchmark::State& state) {
  const Case rc = H34();
  const Rotor& rotor = rc.rotors[0];
  const Mode mode = ModeOf(state.range(0));
  for (auto _ : state) {
    if (mode == Mode::kExact) {
      const int bandwidth = 10 * rotor.num_blades + HighestInputHarmonic(rotor) + 8;
      int first = 1;
      while (first < 4 * bandwidth) first *= 2;
      first = std::max(64, first);
      SourceTable finest = BuildSourceTable(rotor, first << 4, Geometry::kCorrect);
      for (int level = 0; level < 4; ++level) {
        SourceTable t = Subsample(finest, 1 << (4 - level));
        benchmark::DoNotOptimize(t.yx.data());
      }
      benchmark::DoNotOptimize(finest.yx.data());
    } else {
      Heron1Coefficients co = ComputeHeron1Coefficients(rotor, Geometry::kCorrect);
      SourceTable scan = BuildSourceTable(rotor, 512, Geometry::kCorrect);
      benchmark::DoNotOptimize(co.stations.data());
      benchmark::DoNotOptimize(scan.yx.data());
    }
  }
}
BENCHMARK(BM_PhaseOne)->ArgNames({"mode"})->Arg(0)->Arg(1)->UseRealTime()->Unit(benchmark::kMillisecond);

// EvaluateFootprint with a single observer: Phase I plus one observer.
void BM_FootprintOneObserver(benchmark::State& state) {
  Case rc = H34();
  SetGroundGrid(rc, 1, 1);
  RunOptions options;
  options.mode = ModeOf(state.range(0));
  options.threads = 1;
  Run(state, rc, options);
}
BENCHMARK(BM_FootprintOneObserver)->ArgNames({"mode"})->Arg(0)->Arg(1)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_SweepObservers(benchmark::State& state) {
  Case rc = H34();
  const int J = static_cast<int>(state.range(1));
  SetGroundGrid(rc, 100, 100);
  rc.observers.resize(J);
  RunOptions options;
  options.mode = ModeOf(state.range(0));
  options.threads = 1;
  Run(state, rc, options);
}
BENCHMARK(BM_SweepObservers)
    ->ArgNames({"mode", "J"})
    ->ArgsProduct({{0, 1}, {100, 300, 1000, 3000, 10000}})
    ->UseRealTime()->Unit(benchmark::kMillisecond);

Case SweepCase() {
  Case rc = H34();
  SetGroundGrid(rc, 20, 20, 100.0);
  return rc;
}

void BM_SweepHarmonics(benchmark::State& state) {
  const Case rc = SweepCase();
  RunOptions options;
  options.harmonics = static_cast<int>(state.range(0));
  options.threads = 1;
  Run(state, rc, options);
}
BENCHMARK(BM_SweepHarmonics)->ArgNames({"K"})->DenseRange(1, 9, 4)->Arg(10)->Arg(20)->Arg(30)->Arg(40)
    ->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_SweepStations(benchmark::State& state) {
  Case rc = SweepCase();
  SetStations(rc.rotors[0], static_cast<int>(state.range(1)));
  RunOptions options;
  options.mode = ModeOf(state.range(0));
  options.threads = 1;
  Run(state, rc, options);
}
BENCHMARK(BM_SweepStations)
    ->ArgNames({"mode", "stations"})
    ->ArgsProduct({{0, 1}, {1, 2, 4, 7, 14, 28}})
    ->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_SweepBlades(benchmark::State& state) {
  Case rc = SweepCase();
  SetBlades(rc.rotors[0], static_cast<int>(state.range(1)));
  RunOptions options;
  options.mode = ModeOf(state.range(0));
  options.threads = 1;
  Run(state, rc, options);
}
BENCHMARK(BM_SweepBlades)
    ->ArgNames({"mode", "blades"})
    ->ArgsProduct({{0, 1}, {2, 3, 4, 6, 8}})
    ->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace heron::bench
