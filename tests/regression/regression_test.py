"""The shipped cases give the same bytes as the stored reference run.

    regression_test.py HERON_EXECUTABLE SOURCE_DIR WORK_DIR [--generate]

Runs `heron run` on every shipped snapshot case (configs/*.toml,
configs/h151.deck in exact, heron1 and heron1 --as-printed, the MPI test
cases) with -o, --csv and --report, on three small flyovers (the
certification example, with its bands, broadband and certification set;
the small flyover map, also with --aeroplane) with -o and --csv (a
flyover has no report), and `heron sweep` on a list of two cases, then
`heron export` of
the source sphere case as an AAM sphere and a NORAH2 hemisphere, and compares against
tests/data/regression/digests.json:
  - the CSV file and the report (stdout), byte for byte (SHA-256);
  - every HDF5 dataset: its type, shape and raw values (SHA-256), and its
    attributes other than dimension-scale references;
  - the NORAH2 file byte for byte, and every netCDF variable of the AAM
    sphere (values and attributes; the global `source` names the program);
  - the HDF5 root and group attributes other than those that name the run
    (history, source, version, date) and the echo of the input file's text
    (case_text: its comments are not results).
The cases are run from SOURCE_DIR with relative paths, so that the file
names recorded in the outputs do not depend on where the tree is.
A refactor must leave all of these unchanged. --generate rewrites the
digests from the given executable; do that only for a deliberate change of
the outputs and say why in the commit.
"""
import hashlib
import json
import pathlib
import subprocess
import sys

import h5py
import numpy as np

# Attributes that name the program run, not the results.
VOLATILE = {"history", "source", "version", "date_created", "case_text"}
# Object references: their bytes are file addresses.
REFERENCES = {"DIMENSION_LIST", "REFERENCE_LIST"}

CASES = [
    # name, arguments after `heron run CASE` (case relative to the source tree)
    ("h34-footprint", "configs/h34-footprint.toml", []),
    ("h34-level-flight", "configs/h34-level-flight.toml", []),
    ("h151-exact", "configs/h151.deck", ["--mode", "exact"]),
    ("h151-heron1", "configs/h151.deck", ["--mode", "heron1"]),
    ("h151-as-printed", "configs/h151.deck", ["--mode", "heron1", "--as-printed"]),
    ("small-grid", "tests/mpi/small-grid.toml", []),
    ("near-far", "tests/mpi/near-far.toml", ["--harmonics", "20"]),
    ("h34-sphere", "configs/h34-sphere.toml", []),
]
# Flyovers (no --report): the cheap ones, under a second each.
FLYOVERS = [
    ("h34-certification", "configs/h34-certification.toml", []),
    ("h34-flyover-small", "tests/data/flyover/h34-flyover-small.toml", ["--harmonics", "10"]),
    ("h34-flyover-small-aeroplane", "tests/data/flyover/h34-flyover-small.toml", ["--harmonics", "10", "--aeroplane"]),
]


def digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def value_bytes(value) -> bytes:
    if isinstance(value, bytes):
        return value
    if isinstance(value, str):
        return value.encode()
    array = np.asarray(value)
    if array.dtype.kind == "O":
        return repr([v.decode() if isinstance(v, bytes) else v for v in array.ravel()]).encode()
    return array.dtype.str.encode() + repr(array.shape).encode() + array.tobytes()


def attributes(obj) -> dict:
    out = {}
    for key in sorted(obj.attrs.keys()):
        if key in VOLATILE or key in REFERENCES:
            continue
        out[key] = digest(value_bytes(obj.attrs[key]))
    return out


def hdf5_digests(path: pathlib.Path) -> dict:
    result = {}
    with h5py.File(path, "r") as f:
        result["/"] = {"attributes": attributes(f)}

        def visit(name, obj):
            entry = {"attributes": attributes(obj)}
            if isinstance(obj, h5py.Dataset):
                data = obj[()]
                entry["type"] = str(obj.dtype)
                entry["shape"] = list(obj.shape)
                entry["values"] = digest(value_bytes(data))
            result["/" + name] = entry

        f.visititems(visit)
    return result


def run_case(heron, source, work, name, case, extra, report=True):
    h5 = work / f"{name}.h5"
    csv = work / f"{name}.csv"
    proc = subprocess.run([heron, "run", case, "-o", str(h5), "--csv", str(csv), *(["--report"] if report else []),
                           "-q", *extra], capture_output=True, check=False, cwd=source)
    if proc.returncode != 0:
        raise SystemExit(f"{name}: heron run exited {proc.returncode}: {proc.stderr.decode()}")
    result = {"csv": digest(csv.read_bytes()), "hdf5": hdf5_digests(h5)}
    if report:
        result["report"] = digest(proc.stdout)
    return result


def sphere_exports(heron, source, work, name):
    """The source sphere of run `name` exported as an AAM sphere and a NORAH2 hemisphere."""
    from netCDF4 import Dataset
    h5, nc, hem = work / f"{name}.h5", work / f"{name}.nc", work / f"{name}.hem"
    proc = subprocess.run([heron, "export", str(h5), "--aam-sphere", str(nc), "--norah2-sphere", str(hem)],
                          capture_output=True, check=False, cwd=source)
    if proc.returncode != 0:
        raise SystemExit(f"{name}: heron export exited {proc.returncode}: {proc.stderr.decode()}")
    aam = {}
    with Dataset(nc) as ds:
        aam["/"] = {k: digest(value_bytes(ds.getncattr(k))) for k in ds.ncattrs() if k not in VOLATILE}
        for v in ds.variables.values():
            aam[v.name] = {"values": digest(value_bytes(v[...].data)),
                           "attributes": {k: digest(value_bytes(v.getncattr(k))) for k in v.ncattrs()}}
    return {"aam": aam, "norah2": digest(hem.read_bytes())}


def run_sweep(heron, source, work):
    h5 = work / "sweep.h5"
    proc = subprocess.run([heron, "sweep", "tests/mpi/sweep/sweep.txt", "-o", str(h5), "-q"],
                          capture_output=True, check=False, cwd=source)
    if proc.returncode != 0:
        raise SystemExit(f"sweep: heron sweep exited {proc.returncode}: {proc.stderr.decode()}")
    return {"hdf5": hdf5_digests(h5)}


def compare(expected, actual, where, failures):
    if isinstance(expected, dict) and isinstance(actual, dict):
        for key in sorted(set(expected) | set(actual)):
            if key not in actual:
                failures.append(f"{where}/{key}: expected as in the reference run, missing now")
            elif key not in expected:
                failures.append(f"{where}/{key}: new, not in the reference run")
            else:
                compare(expected[key], actual[key], f"{where}/{key}", failures)
    elif expected != actual:
        failures.append(f"{where}: expected {expected}, found {actual}")


def main():
    heron = str(pathlib.Path(sys.argv[1]).resolve())
    source, work = pathlib.Path(sys.argv[2]).resolve(), pathlib.Path(sys.argv[3]).resolve()
    generate = "--generate" in sys.argv[4:]
    work.mkdir(parents=True, exist_ok=True)
    actual = {name: run_case(heron, source, work, name, case, extra) for name, case, extra in CASES}
    actual.update({name: run_case(heron, source, work, name, case, extra, report=False)
                   for name, case, extra in FLYOVERS})
    actual["sweep"] = run_sweep(heron, source, work)
    actual["h34-sphere"]["exports"] = sphere_exports(heron, source, work, "h34-sphere")
    store = source / "tests" / "data" / "regression" / "digests.json"
    if generate:
        store.parent.mkdir(parents=True, exist_ok=True)
        store.write_text(json.dumps(actual, indent=1, sort_keys=True) + "\n")
        print(f"wrote {store}")
        return 0
    expected = json.loads(store.read_text())
    failures = []
    compare(expected, actual, "", failures)
    if failures:
        print("outputs differ from the reference run (tests/data/regression/digests.json):")
        for line in failures[:40]:
            print("  " + line)
        if len(failures) > 40:
            print(f"  ... and {len(failures) - 40} more")
        return 1
    print(f"{len(actual)} runs: CSV, report and every HDF5 dataset and attribute as in the reference run")
    return 0


if __name__ == "__main__":
    sys.exit(main())
