#!/usr/bin/env bash
# Builds the benchmarks (Release, HERON_BUILD_BENCH=ON), runs them, prints one
# table and rewrites BENCHMARKS.md (method, machine, table, ratios from this
# one run, cost growth sweeps, bench/scaling.png).
#   bash bench/run.sh            # the default build in build-bench/ (+ each SIMD level)
#   bash bench/run.sh --native   # also a -march=native build in build-native/
#   QUICK=1 bash bench/run.sh    # shorter runs, no 1000 x 1000 memory probe
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
native=0
[ "${1:-}" = "--native" ] && native=1
out=bench/results
mkdir -p "$out"
min_time=${MIN_TIME:-0.5}

build() {  # build DIR NATIVE
  cmake -S . -B "$1" -DCMAKE_BUILD_TYPE=Release -DHERON_BUILD_BENCH=ON -DHERON_BUILD_TESTS=OFF \
        -DHERON_NATIVE="$2" >/dev/null
  cmake --build "$1" -j2 --target kernel_bench footprint_bench memory_probe thread_ratio >/dev/null
}
run() {  # run DIR TAG
  "$1/bench/kernel_bench" --benchmark_min_time="$min_time" --benchmark_format=console \
      --benchmark_out="$out/kernel_$2.json" --benchmark_out_format=json >/dev/null
  "$1/bench/footprint_bench" --benchmark_min_time="$min_time" \
      --benchmark_out="$out/footprint_$2.json" --benchmark_out_format=json >/dev/null
}

build build-bench OFF
run build-bench baseline
# The kernels at each instruction-set level this CPU has (same build).
rm -f "$out"/kernel_simd_*.json
for level in sse2 avx2 avx512; do
  HERON_SIMD=$level build-bench/bench/kernel_bench --benchmark_min_time="$min_time" \
      --benchmark_filter='BM_SourceTimeKernel/K:10/N:512$|BM_Heron1' \
      --benchmark_out="$out/kernel_simd_$level.json" --benchmark_out_format=json >/dev/null 2>&1 ||
    echo "bench/run.sh: level $level not supported here, skipped" >&2
done
build-bench/bench/thread_ratio "${PAIRS:-25}" > "$out/thread_ratio.txt"
if [ "$native" = 1 ]; then build build-native ON; run build-native native; fi
if [ "${QUICK:-0}" != 1 ]; then
  build-bench/bench/memory_probe 1000 1000 exact > "$out/memory.txt"
else
  build-bench/bench/memory_probe 200 200 exact > "$out/memory.txt"
fi
{ lscpu | grep -E '^(Model name|CPU\(s\)|Thread|Core|L1d|L2|L3|Flags)' | sed 's/^Flags:.*avx512f.*/Flags: ... avx2 avx512f (AVX-512) .../';
  echo "Compiler: $(g++ --version | head -1)"; echo "Load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"; } > "$out/machine.txt"
/usr/bin/python3 bench/report.py "$out" BENCHMARKS.md bench/scaling.png
