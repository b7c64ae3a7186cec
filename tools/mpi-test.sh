#!/usr/bin/env bash
# The MPI variant: installs OpenMPI and parallel HDF5 if missing,
# builds build-mpi with -DHERON_MPI=ON and runs tests/mpi/run.sh (mpirun -np 2
# on a small grid, the H-34 footprint, the near/far strips with both
# schedules and sweeps, compared value for value with the serial build's
# files; --csv/--report byte for byte; the failure paths, a command-line
# error, a sweep killed by SIGTERM).
#
# Run it AFTER tools/test.sh: it uses the serial build/heron as the reference
# and never configures or builds build/ (when build/heron is missing or
# older than `heron sweep`, a separate build-mpi-reference/ is built).
# libhdf5-openmpi-dev installs beside libhdf5-dev without changing what the
# serial build finds: FindHDF5 asks h5cc (serial) unless HERON_MPI=ON, and
# the two libraries' symbols are versioned apart.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
start=$(date +%s)
# The MPI packages are installed here only, never by the README's commands.
bash tools/setup.sh openmpi-bin libopenmpi-dev libhdf5-openmpi-dev strace  # strace: the slow-rank SIGTERM test

# The serial reference: tools/test.sh's build/heron when it is current (has
# `heron sweep`); otherwise a separate build-mpi-reference/ (build/ is never
# configured or built here).
if [ -x build/heron ] && build/heron sweep --help 2>/dev/null | grep -q LIST; then
  serial=build/heron
else
  bash tools/setup.sh
  cmake -S . -B build-mpi-reference -DCMAKE_BUILD_TYPE=Release -DHERON_BUILD_TESTS=OFF >/dev/null
  cmake --build build-mpi-reference -j2 --target heron
  serial=build-mpi-reference/heron
fi

cmake -S . -B build-mpi -DCMAKE_BUILD_TYPE=Release -DHERON_MPI=ON -DHERON_BUILD_TESTS=OFF -DHERON_WERROR=ON >/dev/null
cmake --build build-mpi -j2 --target heron
bash tests/mpi/run.sh "$serial" build-mpi/heron build-mpi/mpi-test-work
echo "mpi-test: passed in $(( $(date +%s) - start )) s"
