#!/usr/bin/env bash
# The main job: builds heron and runs the H-34 level-flight case, writing
# h34.h5 and h34.csv in the repository root and the report on stdout.
#   bash tools/run-example.sh [CASE]   e.g. CASE=configs/h151.deck -> h151.h5, h151.csv
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
case_file="${1:-configs/h34-level-flight.toml}"
if [ $# -eq 0 ]; then stem=h34; else stem="$(basename "${case_file%.*}")"; fi
bash tools/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target heron
build/heron run "$case_file" -o "$stem.h5" --csv "$stem.csv" --report
