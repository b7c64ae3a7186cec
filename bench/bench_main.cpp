// The benchmarks' main: Google Benchmark's, after the process set-up of
// `heron run` (RetainFreedMemory, and the kernels' instruction-set level from
// HERON_SIMD, unset = the best this CPU supports, which the output's context
// records).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "heron/acoustics/acoustics.hpp"
#include "heron/base/memory.hpp"
#include "heron/run/run.hpp"

int main(int argc, char** argv) {
  // As `heron run` does: iterations reuse the pages of the previous one.
  heron::RetainFreedMemory();
  const char* level = std::getenv("HERON_SIMD");
  try {
    heron::UseSimdLevel(level != nullptr ? level : "auto");
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "HERON_SIMD: %s\n", e.what());
    return 2;
  }
  benchmark::AddCustomContext("heron_simd", heron::ActiveSimdLevel());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
