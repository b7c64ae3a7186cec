#!/usr/bin/env bash
# Builds HERON with warnings as errors and runs every test (unit, physics,
# e2e). Works on a fresh Debian 12 machine: installs what it needs first.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash tools/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHERON_WERROR=ON
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2
