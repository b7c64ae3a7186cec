#!/usr/bin/python3
"""The flyover run's quasi-steady exposure against the independent direct
time-domain reference (tests/reference/, heron_direct_flyover: every
station's emission time at fixed observers, the pressure summed, A-weighted
by filtering, exponential time weighting on the signal), computed live, on
the straight 600 m pass of tests/data/flyover/h34-flyover-small.toml, off to
both sides of the track and under it. The reference crossfades the path's
ends over 2 s (--crossfade 2, power-complementary about each end): no click
from switching the field on and off, which no quasi-steady method has, and
the abrupt path's exposure kept. (flyover_direct_test.cpp compares more
observers, a turning path and a grid with stored reference numbers.)

Tolerances: SEL_A, SEL_Z 0.1 dB; LASmax 0.2 dB; LAFmax 0.3 dB (the ripple of
p_A^2 within a blade passage that an F meter follows is added from each
step's harmonics: within 0.03 dB at these observers, 0.57-0.70 dB low
without it; tests/physics/README.md).

usage: flyover_direct_compare.py HERON HERON_DIRECT_FLYOVER SOURCE_DIR
"""
import csv, os, subprocess, sys, tempfile

heron, direct, source = sys.argv[1:4]
observers = [(0.0, 150.0, 0.0), (0.0, -150.0, 0.0), (-100.0, -80.0, 0.0)]
text = open(os.path.join(source, "tests/data/flyover/h34-flyover-small.toml")).read()
start, end = text.index("observers = "), text.index("\n", text.index("observers = "))
text = text[:start] + "observers = [%s]" % ", ".join("[%g, %g, %g]" % o for o in observers) + text[end:]
text = text[:text.index("[[observer_set]]")] + text[text.index("[[rotor]]"):]
with tempfile.TemporaryDirectory() as work:
    case = os.path.join(work, "case.toml")
    open(case, "w").write(text)
    subprocess.run([heron, "run", case, "--csv", os.path.join(work, "q.csv"), "-q"], check=True)
    out = subprocess.run([direct, case, "--waypoints", "-300,0,60.96;300,0,60.96", "--speed", "20.574",
                          "--observers", ";".join("%g,%g,%g" % o for o in observers), "--crossfade", "2"],
                         check=True, capture_output=True, text=True).stdout
    mine = list(csv.DictReader(open(os.path.join(work, "q.csv"))))
    ref = list(csv.DictReader(out.splitlines()))
failures = 0
checks = 0
for m, r in zip(mine, ref):
    d = {k: float(m[k]) - float(r[k]) for k in ("sel_a_db", "sel_z_db", "lasmax_db", "lafmax_db")}
    print("observer (%s, %s): SEL_A %+.3f, SEL_Z %+.3f, LASmax %+.3f, LAFmax %+.3f dB (quasi-steady - direct)"
          % (m["x_m"], m["y_m"], d["sel_a_db"], d["sel_z_db"], d["lasmax_db"], d["lafmax_db"]))
    for key, tolerance in (("sel_a_db", 0.1), ("sel_z_db", 0.1), ("lasmax_db", 0.2), ("lafmax_db", 0.3)):
        checks += 1
        if abs(d[key]) > tolerance:
            print("  FAIL: %s differs by more than %g dB" % (key, tolerance)); failures += 1
print("%d passed, %d failed" % (checks - failures, failures))
sys.exit(1 if failures or len(mine) != len(observers) else 0)
