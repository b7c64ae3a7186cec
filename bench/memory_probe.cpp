// Peak resident memory of EvaluateFootprint on an nx x ny ground grid (H-34,
// 20 ft spacing, Z = 0), exact mode unless told otherwise:
//   memory_probe [nx ny [exact|heron1 [threads]]]      (default 1000 1000 exact 0)
// Prints one line of key=value pairs: VmHWM of this process (kB) before the
// run (the case and observer list built) and after it (the run's peak), the
// same from getrusage(ru_maxrss), and the wall time. Measures what
// EvaluateFootprint holds: the whole result in memory (no streaming).
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "bench_cases.hpp"
#include "heron/run/run.hpp"

namespace {

long VmHwmKb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::strtol(line.c_str() + 6, nullptr, 10);
  }
  return -1;
}

long MaxRssKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;  // kB on Linux
}

}  // namespace

int main(int argc, char** argv) {
  const int nx = argc > 1 ? std::atoi(argv[1]) : 1000;
  const int ny = argc > 2 ? std::atoi(argv[2]) : 1000;
  heron::RunOptions options;
  if (argc > 3 && !heron::FromString(argv[3], options.mode)) {
    std::fprintf(stderr, "memory_probe: mode must be exact or heron1, found \"%s\"\n", argv[3]);
    return 2;
  }
  options.threads = argc > 4 ? std::atoi(argv[4]) : 0;
  heron::Case rc = heron::bench::H34();
  heron::bench::SetGroundGrid(rc, nx, ny);
  const long before = VmHwmKb();
  const auto start = std::chrono::steady_clock::now();
  const heron::Footprint fp = heron::EvaluateFootprint(rc, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("observers=%zu mode=%s threads=%d vmhwm_before_kb=%ld vmhwm_kb=%ld maxrss_kb=%ld "
              "seconds=%.2f result_bytes=%zu\n",
              rc.observers.size(), heron::ToString(options.mode), fp.threads, before, VmHwmKb(),
              MaxRssKb(), seconds,
              (fp.rotors[0].p_cos_pa.size() * 3 + fp.rotors[0].retarded_hub.size() +
               fp.rotors[0].hub_mach.size()) * sizeof(double));
  return 0;
}
