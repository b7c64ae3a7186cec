// Kernel throughput, one thread (so "per second" is per core).
//
// BM_SourceTimeKernel/<K>: exact mode's SourceTimeSpectrum on the H-34
//   source table (7 stations, N samples per revolution; N = 512 unless the
//   second argument says otherwise) at the observers of the 100 x 100 ground
//   grid in turn. One evaluation = one blade station sample at one observer;
//   counter `evals` is evaluations per second (kIsRate).
// BM_Heron1Kernel: heron1 mode's Heron1Spectrum per observer (`observers`/s).
// BM_Heron1Baseline: the same with the C++ re-implementation of the 1969
//   algorithm (bench/heron1_1969_baseline, not the library; the compiled
//   1969 listing itself is measured by bench/heron1-baseline.sh).
#include <benchmark/benchmark.h>

#include <vector>

#include "bench_cases.hpp"
#include "heron/acoustics/acoustics.hpp"
#include "heron/source/coefficients.hpp"
#include "heron/source/source_table.hpp"
#include "heron1_1969_baseline.hpp"

namespace heron::bench {
namespace {

void BM_SourceTimeKernel(benchmark::State& state) {
  const int K = static_cast<int>(state.range(0));
  const int N = static_cast<int>(state.range(1));
  Case rc = H34();
  SetGroundGrid(rc, 100, 100);
  const Rotor& rotor = rc.rotors[0];
  const SourceTable table = BuildSourceTable(rotor, N, Geometry::kCorrect);
  std::vector<double> C(K), S(K), C2(K), S2(K), scratch(SourceTimeScratchSize(K));
  std::size_t j = 0;
  for (auto _ : state) {
    KernelDiagnostics d;
    SourceTimeSpectrum(rotor, table, rc.c0, rc.observers[j].position, K, C.data(), S.data(),
                       C2.data(), S2.data(), scratch, d);
    benchmark::DoNotOptimize(C.data());
    benchmark::ClobberMemory();
    j = (j + 97) % rc.observers.size();
  }
  const double evals = static_cast<double>(table.num_stations) * table.num_samples;
  state.counters["evals"] = benchmark::Counter(evals * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["ns_per_eval"] = benchmark::Counter(
      evals * state.iterations(), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SourceTimeKernel)
    ->ArgNames({"K", "N"})
    ->Args({10, 512})
    ->Args({1, 512})->Args({2, 512})->Args({5, 512})->Args({20, 512})->Args({40, 512})
    ->Args({10, 256})->Args({10, 1024})->Args({10, 2048})->Args({10, 4096});

void BM_Heron1Kernel(benchmark::State& state) {
  Case rc = H34();
  SetGroundGrid(rc, 100, 100);
  const Rotor& rotor = rc.rotors[0];
  const Heron1Coefficients co = ComputeHeron1Coefficients(rotor, Geometry::kCorrect);
  const int K = Heron1HarmonicCount(rotor.heron1.M, rotor.num_blades);
  std::vector<double> C(K), S(K), history(rotor.heron1.M);
  std::size_t j = 0;
  for (auto _ : state) {
    KernelDiagnostics d;
    Heron1Spectrum(rotor, co, rc.c0, rc.observers[j].position, history, C.data(), S.data(), d);
    benchmark::DoNotOptimize(C.data());
    benchmark::ClobberMemory();
    j = (j + 97) % rc.observers.size();
  }
  state.counters["observers"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                   benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Heron1Kernel);

void BM_Heron1Baseline(benchmark::State& state) {
  Case rc = H34();
  SetGroundGrid(rc, 100, 100);
  const Rotor& rotor = rc.rotors[0];
  const Heron1Coefficients co = Heron1BaselinePhaseOne(rotor);
  const int K = Heron1HarmonicCount(rotor.heron1.M, rotor.num_blades);
  std::vector<double> C(K), S(K);
  std::size_t j = 0;
  for (auto _ : state) {
    Heron1BaselineObserver(rotor, co, rc.c0, rc.observers[j].position, C.data(), S.data());
    benchmark::DoNotOptimize(C.data());
    benchmark::ClobberMemory();
    j = (j + 97) % rc.observers.size();
  }
  state.counters["observers"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                   benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Heron1Baseline)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace heron::bench
