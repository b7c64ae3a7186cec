#!/usr/bin/env bash
# The worked example: builds heron, maps the H-34 case over the ground,
# draws the map, and prints the 1969-style report of the report's sample case.
#   bash tools/run-example.sh            -> h34-footprint.h5, h34-footprint.png, h34.csv, report
#   bash tools/run-example.sh CASE       -> CASE's stem .h5 and .csv, and the report
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash tools/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target heron
if [ $# -gt 0 ]; then
  stem="$(basename "${1%.*}")"
  build/heron run "$1" -o "$stem.h5" --csv "$stem.csv" --report
  exit 0
fi
# 2 km x 2 km at 10 m (40,401 points), a hemisphere and the report's two observers.
build/heron run configs/h34-footprint.toml -o h34-footprint.h5
/usr/bin/python3 tools/plot_footprint.py h34-footprint.h5 --set ground --level oaspl -o h34-footprint.png
build/heron export h34-footprint.h5 --geotiff h34-oaspl.tif --contours h34-oaspl.geojson \
  --level oaspl --levels 50,60,70,80,90
# The sample case of the 1969 report, in the report's own units.
build/heron run configs/h34-level-flight.toml --csv h34.csv --report
