#!/usr/bin/env bash
# The per-level kernel objects (src/acoustics/simd/kernels.cpp compiled with -mavx2,
# -mavx512f, ...) may define no global symbol but their two entry points: an
# inline or template function defined there would be a weak symbol that the
# linker may keep for the whole program, so an AVX-512 copy of, say, a
# std:: helper could run on a CPU without AVX-512 and crash it
# (src/acoustics/simd/kernels.hpp).   usage: simd_objects_check.sh OBJECT...
set -euo pipefail
status=0
for object in "$@"; do
  # Defined symbols with external linkage: upper-case types and the GNU
  # unique/weak kinds (u, V, W, v, w when defined).
  extra=$(nm --defined-only -C "$object" | awk '$2 ~ /^[A-Zuvw]$/ { $1 = ""; $2 = ""; print }' |
          sed 's/^ *//' | grep -Ev '^heron::simd::[a-z0-9]+::(SourceTimeAccumulate|Heron1History)\(' || true)
  entries=$(nm --defined-only -C "$object" | grep -Ec ' T heron::simd::[a-z0-9]+::(SourceTimeAccumulate|Heron1History)\(' || true)
  if [ -n "$extra" ]; then
    echo "FAIL: $object defines global symbols besides its entry points (expected none):"
    echo "$extra" | sed 's/^/  /'
    status=1
  fi
  if [ "$entries" != 2 ]; then
    echo "FAIL: $object defines $entries of its 2 entry points (SourceTimeAccumulate, Heron1History)"
    status=1
  fi
done
[ "$status" = 0 ] && echo "ok: $# kernel object(s) define only their entry points"
exit "$status"
