#!/usr/bin/env bash
# Peak resident memory of a 1000 x 1000 ground grid (10 harmonics, exact
# mode): the H-34 footprint case with the grid refined to 2 m spacing.
# Prints the run's summary and the peak RSS (GNU time, or VmHWM if absent).
#   bash tools/measure_memory.sh [THREADS]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
cmake --build build -j2 --target heron >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed -e 's/^x = \[-1000.0, 1000.0\]/x = [-999.0, 999.0]/' \
    -e 's/^y = \[-1000.0, 1000.0\]/y = [-999.0, 999.0]/' \
    -e 's/^spacing = 10.0/spacing = 2.0/' configs/h34-footprint.toml > "$work/big.toml"
grep -q '^spacing = 2.0' "$work/big.toml"
if [ -x /usr/bin/time ]; then
  /usr/bin/time -v build/heron run "$work/big.toml" -o "$work/big.h5" -q --threads "${1:-0}" 2> "$work/log" || { cat "$work/log"; exit 1; }
  grep -E '^heron:|Maximum resident|Elapsed' "$work/log"
else
  build/heron run "$work/big.toml" -o "$work/big.h5" -q --threads "${1:-0}" &
  pid=$!; peak=0
  while kill -0 $pid 2>/dev/null; do
    v=$(awk '/VmHWM/ {print $2}' /proc/$pid/status 2>/dev/null || echo 0); [ "${v:-0}" -gt "$peak" ] && peak=$v; sleep 0.5
  done
  wait $pid
  echo "peak resident (VmHWM): $peak kB"
fi
ls -l "$work/big.h5" | awk '{print "output:", $5, "bytes"}'
