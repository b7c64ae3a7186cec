#!/usr/bin/env bash
# Checks of the MPI build (called by tools/mpi-test.sh):
#   tests/mpi/run.sh SERIAL_HERON MPI_HERON WORKDIR
# 1. mpirun -np 2 heron run on a small grid case: every set group identical
#    (h5diff, value for value) to the serial build's file, root attributes
#    equal except history.
# 2. the same on the H-34 footprint (40,763 observers, several blocks per rank).
# 3. heron sweep (text list and TOML list) serially and with -np 2: each case
#    group identical to `heron run` of that case.
#    The near/far strips (tests/mpi/near-far.toml, heron1 mode: observers of
#    unequal cost) with --schedule static and dynamic: identical to serial.
# 4. failure paths: a bad case (every rank fails alike) and a run-time error
#    in a block only rank 1 evaluates: non-zero exit, exactly one message, no
#    output file, no temporary file, no hang (timeout).
# 5. --csv and --report under np 2 (both schedules): byte-identical to the
#    serial run (cmp); an unwritable CSV path: the serial run's exit status,
#    one message, nothing left.
# 6. A command-line error under np 2: printed once, the same exit status on
#    every rank.
# 7. SIGTERM during `heron sweep` (serial, and mpirun -np 2): no temporary
#    file or directory is left beside the target, which keeps its old bytes;
#    also when one rank is slow to clean up (mpirun's SIGKILL follows the
#    first rank to exit).
# 8. A flyover case: its HDF5 datasets and CSV identical to one process's
#    (both schedules); --report refused once, exit 2.
# 9. An operations file (RunOperations on every rank, each flight through
#    RunFlyover): its CSV byte-identical to one process's.
# 10. Broadband self-noise (blade rotors): a snapshot map of the trimmed
#    H-34 large enough for its far-field tables, and the certification
#    flyover (three microphones, EPNL): datasets and CSV identical to one
#    process's.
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
mpirun2 "$mpi" run "$root/configs/h34-footprint.toml" -o fp-static.h5 --threads 1 --schedule static 2> fp-static.log
label="np 2 H-34 footprint, --schedule static, identical to serial"; check same_file fp-serial.h5 fp-static.h5
label="np 2 --schedule static is reported"; check grep -q "schedule static" fp-static.log
label="np 2 default schedule is dynamic"; check grep -q "schedule dynamic" fp-mpi.log

# 2b. Observers of unequal cost (heron1 mode: the near ones need the limit
#     scan), both schedules.
"$serial" run "$here/near-far.toml" -o nf-serial.h5 -q --threads 2 --mode heron1
for schedule in static dynamic; do
  mpirun2 "$mpi" run "$here/near-far.toml" -o "nf-$schedule.h5" --threads 1 --mode heron1 --schedule "$schedule" \
    2> "nf-$schedule.log"
  label="np 2 near/far strips, --schedule $schedule, identical to serial"; check same_file nf-serial.h5 "nf-$schedule.h5"
done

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
# 4a'. An output that is a leg's case file: refused on every rank before
#      anything is computed, the leg's case untouched.
cp "$here/../../configs/h34-approach-legs.toml" legs.toml
cp "$here/../../configs/h151.deck" h151.deck
set +e; mpirun2 "$mpi" run legs.toml --csv ./h151.deck 2> legs.log; rc=$?; set -e
label="output that is a leg's case: exit 2 ($rc)"; check [ "$rc" -eq 2 ]
label="output that is a leg's case: one message naming the leg"; check grep -q "found the case file of flight.leg\[1\]" legs.log
label="output that is a leg's case: the case untouched"; check cmp -s h151.deck "$here/../../configs/h151.deck"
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
set +e; mpirun2 "$mpi" run near.toml -o near.h5 --threads 1 --schedule static 2> near-static.log; rc=$?; set -e
label="run-time error, --schedule static: exit 2 ($rc)"; check [ "$rc" -eq 2 ]
label="run-time error, --schedule static: one message"; check one_error near-static.log
label="run-time error, --schedule static: names observer 701"; check grep -q "point 701" near-static.log
label="run-time error, --schedule static: no output file"; check no_output near.h5
# 4c. A sweep with the bad case: one message, no file.
printf 'h34-40kt.toml\n%s\n' "$work/near.toml" > "$work/bad-sweep.txt"
cp "$here/sweep/h34-40kt.toml" "$work/"
set +e; mpirun2 "$mpi" sweep bad-sweep.txt -o bad-sweep.h5 -q 2> bad-sweep.log; rc=$?; set -e
label="bad sweep: exit 2 ($rc)"; check [ "$rc" -eq 2 ]
label="bad sweep: one message"; check one_error bad-sweep.log
label="bad sweep: no output file"; check no_output bad-sweep.h5

# 5. --csv and --report under np 2: byte for byte the serial run's.
"$serial" run "$here/small-grid.toml" --csv small-serial.csv --report -q --threads 2 > small-serial.report
for schedule in static dynamic; do
  mpirun2 "$mpi" run "$here/small-grid.toml" -o "small-$schedule.h5" --csv "small-$schedule.csv" --report \
    --threads 1 --schedule "$schedule" > "small-$schedule.report" 2> "small-csv-$schedule.log"
  label="np 2 --csv, --schedule $schedule: byte-identical to serial"; check cmp small-serial.csv "small-$schedule.csv"
  label="np 2 --report, --schedule $schedule: identical to serial"; check cmp small-serial.report "small-$schedule.report"
  label="np 2 --csv with -o, --schedule $schedule: HDF5 identical to serial"; check same_file small-serial.h5 "small-$schedule.h5"
done
# Several blocks (the ground grid is two serial blocks), --csv alone.
"$serial" run "$root/configs/h34-footprint.toml" --csv fp-serial.csv -q --threads 2
mpirun2 "$mpi" run "$root/configs/h34-footprint.toml" --csv fp-mpi.csv --threads 1 2> fp-csv.log
label="np 2 H-34 footprint --csv: byte-identical to serial"; check cmp fp-serial.csv fp-mpi.csv
label="np 2 --csv alone writes no HDF5 file (as serially)"; check no_output h34-footprint.h5
rm -f fp-serial.csv fp-mpi.csv
# 5b. An unwritable CSV path: the serial run's status, one message, nothing left.
set +e; "$serial" run "$here/small-grid.toml" -o csv-bad-serial.h5 --csv "$work/no-such-dir/x.csv" -q 2> /dev/null
serial_rc=$?
mpirun2 "$mpi" run "$here/small-grid.toml" -o csv-bad.h5 --csv "$work/no-such-dir/x.csv" 2> csv-bad.log; rc=$?; set -e
label="unwritable CSV under np 2: exit $rc, as serially ($serial_rc), non-zero"; check [ "$rc" -eq "$serial_rc" -a "$rc" -ne 0 ]
label="unwritable CSV under np 2: one message"; check one_error csv-bad.log
label="unwritable CSV under np 2: the message names the CSV"; check grep -q "cannot write $work/no-such-dir/x.csv" csv-bad.log
label="unwritable CSV under np 2: no HDF5 file or temporary"; check no_output csv-bad.h5
# 5c. The disk fills while rank 0 writes the CSV (a 64 KiB tmpfs; root
#     only): every rank stops, one message, nothing left on either disk.
mkdir -p full
if mount -t tmpfs -o size=64k tmpfs full 2>/dev/null; then
  set +e; mpirun2 "$mpi" run "$root/configs/h34-footprint.toml" -o full-disk.h5 --csv full/x.csv --threads 1 \
    2> full.log; rc=$?; set -e
  label="full disk under the CSV, np 2: exit 1 ($rc)"; check [ "$rc" -eq 1 ]
  label="full disk under the CSV, np 2: one message naming the CSV"; check grep -q "cannot write full/x.csv" full.log
  label="full disk under the CSV, np 2: only one message"; check one_error full.log
  label="full disk under the CSV, np 2: no CSV or temporary left"; check [ -z "$(ls -A full)" ]
  label="full disk under the CSV, np 2: no HDF5 file or temporary left"; check no_output full-disk.h5
  umount full
else
  echo "SKIP: full disk under the CSV (cannot mount a tmpfs here)"
fi

# 6. A command-line error: printed once; every rank exits with its code.
set +e; "$serial" run --schedule-typo "$here/small-grid.toml" > parse-serial.out 2>&1; serial_rc=$?
mpirun2 sh -c '"$0" "$@"; echo "heron exit $?"' "$mpi" run --schedule-typo "$here/small-grid.toml" > parse-mpi.out 2>&1
set -e
label="CLI error under np 2: one 'Run with --help' line"; check [ "$(grep -c 'Run with --help' parse-mpi.out)" -eq 1 ]
label="CLI error under np 2: the serial message, once"; check [ "$(grep -c -F -x -f <(grep -v '^$' parse-serial.out) parse-mpi.out)" -eq "$(grep -vc '^$' parse-serial.out)" ]
label="CLI error under np 2: both ranks exit $serial_rc"; check [ "$(grep -c "^heron exit $serial_rc\$" parse-mpi.out)" -eq 2 -a "$serial_rc" -ne 0 ]
set +e; mpirun2 "$mpi" run "$here/small-grid.toml" --schedule sideways > schedule-mpi.out 2>&1; set -e
label="--schedule sideways under np 2: one message naming the choices"; check [ "$(grep -c 'sideways not in {dynamic,static}' schedule-mpi.out)" -eq 1 ]

# 7. SIGTERM in the middle of a sweep (serially, and mpirun -np 2): no
#    temporary file or directory left, the old target untouched. Nothing
#    races the program: HERON_TEST_HOLD=evaluation:2 (src/base/test_hold.hpp)
#    makes every process hold before its second case, with its first case's
#    file in the scratch directory, and say so; the signal is sent once
#    every process holds, and the checks run once every process has ended.
for i in 1 2 3 4 5 6; do cp "$root/configs/h34-footprint.toml" "kill$i.toml"; done
printf 'kill%s.toml\n' 1 2 3 4 5 6 > kill.txt
alive() { [ -e "/proc/$1" ] && ! grep -q '^State:[[:space:]]*Z' "/proc/$1/status" 2>/dev/null; }
# 0 until the log exists (the background command may not have opened it yet).
holding() { local n; n=$(grep -c '^heron: holding at evaluation 2 ' kill.log 2>/dev/null) || true; echo "${n:-0}"; }
killed_sweep() {  # $1: label, $2: processes (ranks), then the command line
  local what=$1 processes=$2; shift 2
  rm -rf killed.h5.sweep.* killed.h5.tmp.*
  echo "old bytes" > killed.h5 && cp killed.h5 killed.old
  HERON_TEST_HOLD=evaluation:2 "$@" kill.txt -o killed.h5 -q > kill.log 2>&1 & local pid=$!
  ( sleep 600; kill -KILL $pid 2>/dev/null ) & local watchdog=$!  # a hang fails, never blocks CI
  while [ "$(holding)" -lt "$processes" ] && alive $pid; do sleep 0.05; done
  label="$what: every process holds before its second case ($(holding) of $processes)"
  check [ "$(holding)" -eq "$processes" ]
  label="$what: the sweep was under way (its first cases' files in its scratch directory)"
  check ls killed.h5.sweep.*/0.h5 >/dev/null
  local pids; pids=$(sed -n 's/^heron: holding at evaluation 2 (HERON_TEST_HOLD), pid \([0-9]*\)$/\1/p' kill.log)
  kill -TERM $pid
  set +e; wait $pid; local rc=$?; set -e
  # Every heron process has ended (mpirun may return before its ranks do);
  # one still running after 600 s is a failure, not a wait.
  local p deadline=$((SECONDS + 600)) running=
  for p in $pids; do while alive "$p" && [ $SECONDS -lt $deadline ]; do sleep 0.05; done; done
  for p in $pids; do if alive "$p"; then running="$running $p"; kill -KILL "$p"; fi; done
  kill $watchdog $(pgrep -P $watchdog) 2>/dev/null; wait $watchdog 2>/dev/null || true
  label="$what: every heron process ended (still running:${running:- none})"; check [ -z "$running" ]
  label="$what: killed, non-zero exit ($rc)"; check [ "$rc" -ne 0 -a "$rc" -ne 137 ]
  label="$what: no scratch directory or temporary file left"
  check [ -z "$(ls -d killed.h5.sweep.* killed.h5.tmp.* 2>/dev/null)" ]
  label="$what: the target keeps its old bytes"; check cmp killed.old killed.h5
  label="$what: the handler says what it removed"; check grep -q "interrupted by signal 15; removed [1-9]" kill.log
  cat kill.log >> kill-all.log
}
killed_sweep "SIGTERM during a serial sweep" 1 "$serial" sweep
killed_sweep "SIGTERM during an np 2 sweep" 2 mpirun --allow-run-as-root --oversubscribe -np 2 "$mpi" sweep --threads 1
# 7b. One rank slow to clean up. mpirun sends SIGTERM to every rank and
#     then SIGKILL to every rank as soon as the first one has exited: a rank
#     whose handler has not finished by then dies with its files in place
#     unless the others wait for it. strace delays the first unlink of one
#     held rank's handler by 0.3 s (skipped without a usable strace).
slow_rank_sweep() {
  local what="SIGTERM during an np 2 sweep, one rank slow to clean up"
  if ! strace -o /dev/null -e inject=unlink:delay_enter=1 true 2>/dev/null; then
    echo "SKIP: $what (no strace with fault injection)"; return
  fi
  rm -rf killed.h5.sweep.* killed.h5.tmp.* && : > kill.log
  echo "old bytes" > killed.h5 && cp killed.h5 killed.old
  HERON_TEST_HOLD=evaluation:2 mpirun --allow-run-as-root --oversubscribe -np 2 "$mpi" sweep --threads 1 kill.txt \
    -o killed.h5 -q > kill.log 2>&1 & local pid=$!
  ( sleep 600; kill -KILL $pid 2>/dev/null ) & local watchdog=$!
  while [ "$(holding)" -lt 2 ] && alive $pid; do sleep 0.05; done
  local pids; pids=$(sed -n 's/^heron: holding at evaluation 2 (HERON_TEST_HOLD), pid \([0-9]*\)$/\1/p' kill.log)
  local slow=${pids##*[^0-9]}
  strace -p "$slow" -f -o strace-slow.log -e trace=unlink -e inject=unlink:delay_enter=300000:when=1 & local tracer=$!
  until grep -q '^TracerPid:[[:space:]]*[1-9]' "/proc/$slow/status" 2>/dev/null || ! alive "$slow"; do sleep 0.05; done
  kill -TERM $pid
  set +e; wait $pid; local rc=$?; set -e
  local p running= deadline=$((SECONDS + 600))
  for p in $pids; do while alive "$p" && [ $SECONDS -lt $deadline ]; do sleep 0.05; done; done
  for p in $pids; do if alive "$p"; then running="$running $p"; kill -KILL "$p"; fi; done
  wait $tracer 2>/dev/null || true
  kill $watchdog $(pgrep -P $watchdog) 2>/dev/null; wait $watchdog 2>/dev/null || true
  label="$what: every heron process ended (still running:${running:- none})"; check [ -z "$running" ]
  label="$what: killed, non-zero exit ($rc)"; check [ "$rc" -ne 0 -a "$rc" -ne 137 ]
  local left; left=$(ls -d killed.h5.sweep.* killed.h5.sweep.*/* killed.h5.tmp.* 2>/dev/null | tr '\n' ' ' || true)
  label="$what: no scratch directory or temporary file left (${left:-none})"; check [ -z "$left" ]
  label="$what: the target keeps its old bytes"; check cmp killed.old killed.h5
  cat kill.log >> kill-all.log
}
slow_rank_sweep

# 8. A flyover ([flight]): the same RunFlyover, its hub-relative points
#    shared out among the ranks; the files compared with one process's
#    value for value (tools/compare_runs.py, no tolerance), the CSV byte for
#    byte. The small case has a mapped grid (a leg along x) and a list
#    evaluated per observer and time, georeferenced (map coordinates).
fly="$root/tests/data/flyover/h34-flyover-small.toml"
mkdir -p fly-serial
"$serial" run "$fly" -o fly-serial/flyover.h5 --csv fly-serial/flyover.csv -q --threads 2
for schedule in static dynamic; do
  mkdir -p "fly-$schedule"
  mpirun2 "$mpi" run "$fly" -o "fly-$schedule/flyover.h5" --csv "fly-$schedule/flyover.csv" --threads 1 \
    --schedule "$schedule" 2> "fly-$schedule.log"
  label="np 2 flyover, --schedule $schedule: datasets identical to one process (compare_runs.py)"
  check /usr/bin/python3 "$root/tools/compare_runs.py" fly-serial "fly-$schedule"
  label="np 2 flyover, --schedule $schedule: groups and root attributes identical (h5diff)"
  check same_file fly-serial/flyover.h5 "fly-$schedule/flyover.h5"
  label="np 2 flyover --csv, --schedule $schedule: byte-identical to one process"
  check cmp fly-serial/flyover.csv "fly-$schedule/flyover.csv"
  label="np 2 flyover, --schedule $schedule: both ranks evaluate hub-relative points"
  check grep -q "hub-relative points per rank [1-9]" "fly-$schedule.log"
done
# Two legs, the second diagonal: every observer and time on its own there.
sed -e 's/^waypoints = .*/waypoints = [[-300.0, 0.0, 60.96], [0.0, 0.0, 60.96], [200.0, 200.0, 60.96]]/' "$fly" > fly-turn.toml
mkdir -p turn-serial turn-mpi
"$serial" run fly-turn.toml -o turn-serial/turn.h5 --csv turn-serial/turn.csv -q --threads 2
mpirun2 "$mpi" run fly-turn.toml -o turn-mpi/turn.h5 --csv turn-mpi/turn.csv --threads 1 2> fly-turn.log
label="np 2 flyover with a turn: datasets and CSV identical to one process (compare_runs.py)"
check /usr/bin/python3 "$root/tools/compare_runs.py" turn-serial turn-mpi
label="np 2 flyover with a turn: CSV byte-identical"; check cmp turn-serial/turn.csv turn-mpi/turn.csv
set +e; mpirun2 "$mpi" run "$fly" --report 2> fly-report.log; rc=$?; set -e
label="np 2 flyover --report: exit 2 ($rc)"; check [ "$rc" -eq 2 ]
label="np 2 flyover --report: one message"; check one_error fly-report.log
label="np 2 flyover --report: no output file"; check no_output h34-flyover-small.h5

# 9. An operations file: two cases, one dispersed over two sub-tracks.
cp "$fly" ops-fly.toml
cat > ops-day.toml <<'OPS'
title = "np 2 operations"
units = "si"
observers = [[0.0, 0.0, 0.0], [100.0, 150.0, 0.0], [-250.0, -80.0, 0.0]]

[metrics]
na = [40]
ta = [40]

[[operation]]
name = "pass"
case = "ops-fly.toml"
time = "08:00"
count = 3
offsets = [[-20.0, 0.5], [20.0, 0.5]]

[[operation]]
name = "turn"
case = "fly-turn.toml"
time = "23:00"
count = 1
OPS
"$serial" run ops-day.toml --csv ops-serial.csv --per-operation -q --threads 2
mpirun2 "$mpi" run ops-day.toml --csv ops-mpi.csv --per-operation --threads 1 2> ops-mpi.log
label="np 2 operations file: CSV byte-identical to one process"; check cmp ops-serial.csv ops-mpi.csv
label="np 2 operations file: both ranks evaluate hub-relative points"
check grep -q "hub-relative points per rank [1-9]" ops-mpi.log
cp ops-fly.toml ops-fly.orig
set +e; mpirun2 "$mpi" run ops-day.toml --csv ./ops-fly.toml 2> ops-refused.log; rc=$?; set -e
label="np 2 operations file, an output that is an operation's case: exit 2 ($rc)"; check [ "$rc" -eq 2 ]
label="np 2 operations file, an output that is an operation's case: named"
check grep -q "found the case of operation pass" ops-refused.log
label="np 2 operations file, an output that is an operation's case: untouched"; check cmp -s ops-fly.toml ops-fly.orig

# 10. Broadband: the trimmed H-34 with a 41 x 41 ground grid 4000 ft square
#    (the far-field tables read most of it, the direct sum the rest), and
#    configs/h34-certification.toml.
/usr/bin/python3 - "$root/configs/h34-trimmed.toml" bb-map.toml <<'PY'
import sys
s = open(sys.argv[1]).read()
grid = '''
[[observer_set]]
name = "ground"
type = "grid"
x = [-2000.0, 2000.0]
y = [-2000.0, 2000.0]
count = [41, 41]
height = 0.0
'''
at = s.index("\n[")
open(sys.argv[2], "w").write(s[:at] + "\n" + grid + s[at:])
PY
mkdir -p bb-serial bb-mpi cert-serial cert-mpi
"$serial" run bb-map.toml -o bb-serial/map.h5 --csv bb-serial/map.csv -q --threads 2
mpirun2 "$mpi" run bb-map.toml -o bb-mpi/map.h5 --csv bb-mpi/map.csv --threads 1 2> bb-map.log
label="np 2 broadband map: datasets identical to one process (compare_runs.py)"
check /usr/bin/python3 "$root/tools/compare_runs.py" bb-serial bb-mpi
label="np 2 broadband map: groups and root attributes identical (h5diff)"; check same_file bb-serial/map.h5 bb-mpi/map.h5
label="np 2 broadband map --csv: byte-identical to one process"; check cmp bb-serial/map.csv bb-mpi/map.csv
label="np 2 broadband map: broadband in the terms"; check grep -q "terms loading, thickness, broadband" bb-map.log
cert="$root/configs/h34-certification.toml"
"$serial" run "$cert" -o cert-serial/cert.h5 --csv cert-serial/cert.csv -q --threads 2
mpirun2 "$mpi" run "$cert" -o cert-mpi/cert.h5 --csv cert-mpi/cert.csv --threads 1 2> cert-mpi.log
label="np 2 certification flyover: datasets identical to one process (compare_runs.py)"
check /usr/bin/python3 "$root/tools/compare_runs.py" cert-serial cert-mpi
label="np 2 certification flyover --csv: byte-identical to one process"; check cmp cert-serial/cert.csv cert-mpi/cert.csv
label="np 2 certification flyover: the certification level printed once"
check [ "$(grep -c "certification level" cert-mpi.log)" -eq 1 ]

for f in *.log; do echo "--- $f"; cat "$f"; done
echo "tests/mpi/run.sh: $failures failure(s)"
[ "$failures" -eq 0 ]
