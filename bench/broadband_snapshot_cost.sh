#!/usr/bin/env bash
# Broadband self-noise in a snapshot map against the tonal map of the same
# grid: configs/h34-trimmed.toml (the trimmed H-34, 20 elements x 72 azimuth
# steps, hub 200 ft up) with a ground grid 4000 ft square under the hub
# (COUNT x COUNT receivers, default 41; the report's two observers kept),
# whole `heron run` processes writing HDF5 on THREADS threads (default 2),
# alternating the default terms (loading, thickness and broadband) and the
# tonal terms (`--terms loading,thickness`).
# With BASE set to another executable, its default-terms run is alternated
# with HERON's (an A/B of two builds). Prints each run's user CPU, wall and
# peak resident memory (GNU time).
#   bash bench/broadband_snapshot_cost.sh
#   COUNT=201 RUNS=3 BASE=/tmp/heron-before bash bench/broadband_snapshot_cost.sh
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
heron=${HERON:-build/heron}
base=${BASE:-}
runs=${RUNS:-3}
count=${COUNT:-41}
threads=${THREADS:-2}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
/usr/bin/python3 - "$tmp" "$count" <<'PY'
import sys
out, count = sys.argv[1], int(sys.argv[2])
s = open("configs/h34-trimmed.toml").read()
grid = f"""
[[observer_set]]
name = "ground"
type = "grid"
x = [-2000.0, 2000.0]
y = [-2000.0, 2000.0]
count = [{count}, {count}]
height = 0.0
"""
# The observer set goes before the first table that is not the root's.
at = s.index("\n[")
open(out + "/map.toml", "w").write(s[:at] + "\n" + grid + s[at:])
PY
one() {  # one LABEL EXECUTABLE ARGS... -> a line: label, user s, wall s, peak RSS
  local label=$1 exe=$2
  shift 2
  /usr/bin/time -f "%U %e %M" -o "$tmp/time" "$exe" run "$tmp/map.toml" -o "$tmp/out.h5" --threads "$threads" "$@" \
    2>"$tmp/err" >/dev/null || { cat "$tmp/err" >&2; exit 1; }
  read -r user wall rss <"$tmp/time"
  echo "$label user ${user} s wall ${wall} s maxrss ${rss} kB"
}
for _ in $(seq "$runs"); do
  one "default" "$heron"
  if [ -n "$base" ]; then
    one "base default" "$base"
  else
    one "tonal (--terms loading,thickness)" "$heron" --terms loading,thickness
  fi
done
