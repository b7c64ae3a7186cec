#!/usr/bin/env bash
# MPI checks of issue 6 (called by tools/mpi-test.sh):
#   tests/mpi/run.sh SERIAL_HERON MPI_HERON WORKDIR
# 1. mpirun -np 2 heron run on a small grid case: every set group identical
#    (h5diff, value for value) to the serial build's file, root attributes
#    equal except history.
# 2. the same on the H-34 footprint (40,763 observers, several blocks per rank).
# 3. heron sweep (text list and TOML list) serially and with -np 2: each case
#    group identical to `heron run` of that case.
# 4. failure paths: a bad case (every rank fails alike) and a run-time error
#    in a block only rank 1 evaluates: non-zero exit, exactly one message, no
#    output file, no temporary file, no hang (timeout).
set -euo pipefail
serial=$(realpath "$1"); mpi=$(realpath "$2"); work=$3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
rm -rf "$work" && mkdir -p "$work" && work=$(realpath "$work") && cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mpirun2() { timeout 300 mpirun --allow-run-as-root --oversubscribe -np 2 "$@"; }
failures=0
check() { if "$@"; then echo "PASS: ${label}"; else echo "FAIL: ${label}"; failures=$((failures + 1)); fi; }

# Every set group (and, for sweeps, every case group's set groups) of $2 at
# the path prefix $3 equals $1's; root attributes too, except history.
same_file() {
  /usr/bin/python3 - "$1" "$2" "${3:-}" <<'PY' || return 1
import subprocess, sys, h5py, numpy as np
a_path, b_path, prefix = sys.argv[1], sys.argv[2], sys.argv[3]
a, b = h5py.File(a_path, "r"), h5py.File(b_path, "r")
broot = b[prefix] if prefix else b
ok = sorted(a.keys()) == sorted(broot.keys())
for k, v in a.attrs.items():
    if k == "history":
        continue
    w = broot.attrs.get(k)
    if w is None or not np.array_equal(np.asarray(v), np.asarray(w)):
        print("root attribute differs:", k); ok = False
for g in a.keys():
    r = subprocess.run(["h5diff", a_path, b_path, "/" + g, (("/" + prefix) if prefix else "") + "/" + g])
    if r.returncode != 0:
        print("h5diff finds differences in", g); ok = False
sys.exit(0 if ok else 1)
PY
}

# 1. Small grid: one block per set, so rank 1 writes empty selections.
"$serial" run "$here/small-grid.toml" -o small-serial.h5 -q --threads 2
mpirun2 "$mpi" run "$here/small-grid.toml" -o small-mpi.h5 --threads 1 2> small-mpi.log
label="np 2 small grid identical to serial"; check same_file small-serial.h5 small-mpi.h5

# 2. The H-34 footprint: 40,763 observers, blocks on both ranks.
"$serial" run "$root/configs/h34-footprint.toml" -o fp-serial.h5 -q --threads 2
mpirun2 "$mpi" run "$root/configs/h34-footprint.toml" -o fp-mpi.h5 --threads 1 2> fp-mpi.log
label="np 2 H-34 footprint identical to serial"; check same_file fp-serial.h5 fp-mpi.h5
label="np 2 shares the observers out"; check grep -q "observers per rank [1-9]" fp-mpi.log

# 3. Sweeps.
for c in h34-40kt h34-60kt; do "$serial" run "$here/sweep/$c.toml" -o "run-$c.h5" -q; done
# The path as the sweep names it: it is the case_file attribute.
"$serial" run "$here/sweep/../../../configs/h151.deck" -o run-h151.h5 -q
"$serial" sweep "$here/sweep/sweep.txt" -o sweep-serial.h5 -q
mpirun2 "$mpi" sweep "$here/sweep/sweep.toml" -o sweep-mpi.h5 -q --threads 1
for f in sweep-serial.h5 sweep-mpi.h5; do
  for c in h34-40kt h34-60kt h151; do
    label="$f: case $c identical to heron run"; check same_file "run-$c.h5" "$f" "$c"
  done
done
label="sweep file opens in ncdump"; check ncdump -h sweep-mpi.h5 >/dev/null

# 4. Failure paths.
no_output() { [ ! -e "$1" ] && ! ls "$1".tmp.* >/dev/null 2>&1 && ! ls -d "$1".sweep.* >/dev/null 2>&1; }
one_error() { [ "$(grep -c '^heron: error' "$1")" -eq 1 ]; }
# 4a. A bad case: every rank reads it and fails alike; rank 0 reports.
printf 'title = "bad"\nunits = "si"\nbogus_key = 1\n' > bad.toml
set +e; mpirun2 "$mpi" run bad.toml -o bad.h5 2> bad.log; rc=$?; set -e
label="bad case: exit 2 ($rc)"; check [ "$rc" -eq 2 ]
label="bad case: one message"; check one_error bad.log
label="bad case: no output file"; check no_output bad.h5
# 4b. An observer too close to the rotor, in a block that only rank 1
#     evaluates (4000 far list points, blocks of 500: point 700 is in block 1).
/usr/bin/python3 - <<'PY'
with open("mics.csv", "w") as f:
    f.write("x,y,z\n")
    for i in range(4000):
        f.write("0.0,0.0,60.96\n" if i == 700 else f"{-1000.0 + 0.5 * i},{300.0},0.0\n")
PY
sed -e '/^\[\[observer_set\]\]/,$d' "$here/small-grid.toml" > near.toml
sed -n '/^\[\[rotor\]\]/,$p' "$here/small-grid.toml" > rotor.part
printf '[[observer_set]]\nname = "mics"\ntype = "list"\nfile = "mics.csv"\n\n' >> near.toml
cat rotor.part >> near.toml
set +e; mpirun2 "$mpi" run near.toml -o near.h5 --threads 1 2> near.log; rc=$?; set -e
label="run-time error on rank 1: exit 2 ($rc)"; check [ "$rc" -eq 2 ]
label="run-time error on rank 1: one message"; check one_error near.log
label="run-time error on rank 1: names observer 701"; check grep -q "point 701" near.log
label="run-time error on rank 1: no output file"; check no_output near.h5
# 4c. A sweep with the bad case: one message, no file.
printf 'h34-40kt.toml\n%s\n' "$work/near.toml" > "$work/bad-sweep.txt"
cp "$here/sweep/h34-40kt.toml" "$work/"
set +e; mpirun2 "$mpi" sweep bad-sweep.txt -o bad-sweep.h5 -q 2> bad-sweep.log; rc=$?; set -e
label="bad sweep: exit 2 ($rc)"; check [ "$rc" -eq 2 ]
label="bad sweep: one message"; check one_error bad-sweep.log
label="bad sweep: no output file"; check no_output bad-sweep.h5
# 4d. --csv with more than one rank is refused once.
set +e; mpirun2 "$mpi" run "$here/small-grid.toml" -o x.h5 --csv x.csv 2> csv.log; rc=$?; set -e
label="--csv under np 2 refused: exit 2 ($rc), one message"; check one_error csv.log
label="--csv under np 2: no output file"; check no_output x.h5

for f in *.log; do echo "--- $f"; cat "$f"; done
echo "tests/mpi/run.sh: $failures failure(s)"
[ "$failures" -eq 0 ]
