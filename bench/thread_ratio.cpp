// 2 threads / 1 thread on the 100 x 100 grid (H-34, 20 ft), measured as
// alternating pairs: each pair runs EvaluateFootprint on 1 thread, then on 2,
// and the ratio of the two is taken; the median over the pairs is reported.
// Pairs taken seconds apart see the same machine, so the median resists
// the slow phases of a shared machine better than two separate benchmarks.
//   thread_ratio [PAIRS]   (default 25) -> one line per mode, JSON-free text
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench_cases.hpp"
#include "heron/base/memory.hpp"
#include "heron/run/run.hpp"

int main(int argc, char** argv) {
  heron::RetainFreedMemory();
  const int pairs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 25;
  heron::Case rc = heron::bench::H34();
  heron::bench::SetGroundGrid(rc, 100, 100);
  for (heron::Mode mode : {heron::Mode::kExact, heron::Mode::kHeron1}) {
    std::vector<double> ratio, one, two;
    for (int p = 0; p < pairs; ++p) {
      double ms[3] = {0, 0, 0};
      for (int threads : {1, 2}) {
        heron::RunOptions options;
        options.mode = mode;
        options.threads = threads;
        const auto start = std::chrono::steady_clock::now();
        const heron::Footprint footprint = heron::EvaluateFootprint(rc, options);
        ms[threads] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        if (footprint.rotors.empty()) return 1;  // keeps the call observable
      }
      one.push_back(ms[1]);
      two.push_back(ms[2]);
      ratio.push_back(ms[1] / ms[2]);
    }
    for (auto* v : {&ratio, &one, &two}) std::sort(v->begin(), v->end());
    const std::size_t mid = ratio.size() / 2;
    std::printf("mode %s: %d pairs, 1 thread median %.1f ms, 2 threads median %.1f ms, "
                "2 threads / 1 thread per pair: min %.2f median %.2f max %.2f\n",
                heron::ToString(mode), pairs, one[mid], two[mid], ratio.front(), ratio[mid], ratio.back());
  }
  return 0;
}
