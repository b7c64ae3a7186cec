"""HERON from Python: runs as xarray Datasets, metrics as NumPy functions.

    import heron
    sets = heron.run("configs/h34-footprint.toml", harmonics=10)
    sets["ground"].oaspl_rotor1          # the map, dB re 20 uPa
    heron.metrics.a_weighting([100.0, 1000.0])
    heron.trim("configs/h34-trimmed.toml")["legs"][0]["rotors"][0]["collective_deg"]

heron.run(case, **options) returns one xarray.Dataset per observer set,
identical (names, dimensions, coordinates, values, attributes) to
xarray.open_dataset(file, group=set) of the file `heron run case -o file`
writes: the run writes that file through the same writer into a temporary
directory, the Datasets are read from it into memory, and the directory is
removed, whether the run ends, fails or is interrupted (Ctrl-C).
"""

import datetime as _datetime
import json as _json
import os as _os
import shutil as _shutil
import tempfile as _tempfile
import warnings as _warnings

from . import _heron
from . import metrics

__version__ = _heron.__version__
__all__ = ["run", "trim", "case_to_toml", "metrics", "ConvergenceWarning", "__version__"]


class ConvergenceWarning(UserWarning):
    """The run's convergence criterion failed at some observers (the command
    line's exit status 3): the results are returned, the message names them."""


def case_to_toml(case):
    """The TOML text a case given as a dict is read as (its messages' line:column refer to it)."""
    return _heron.case_to_toml(case)


def _history(case, options):
    stamp = _datetime.datetime.now(_datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    given = "dict" if isinstance(case, dict) else _os.fspath(case)
    words = [f"{k}={v!r}" for k, v in options.items()]
    return f"{stamp} heron.run({', '.join([repr(given)] + words)})"


def _table(path):
    """A CSV the run wrote, as an xarray.Dataset on the dimension `row`: one
    variable per column, in order, the values read back exactly
    (pandas.read_csv(path, float_precision="round_trip"); an empty field,
    no level, is NaN)."""
    import pandas
    import xarray

    frame = pandas.read_csv(path, float_precision="round_trip")
    frame.index.name = "row"
    return xarray.Dataset.from_dataframe(frame)


def run(case, *, mode="exact", as_printed=False, harmonics=None, threads=0, samples=0, free_field=False,
        terms="default", aeroplane=False, per_operation=False, observers=None, history=False, band_history=False,
        root=False, progress=None):
    """Runs a case or an operations file; returns {name: xarray.Dataset}.

    case: a case file (*.toml or a HERON 1 card deck: str or os.PathLike), an
        operations file (a TOML with [[operation]] tables), or a dict
        mirroring either TOML (configs/TOML-FORMAT.md). Relative paths in a
        dict (airfoil tables, observer files, an operation's `case`) are
        relative to the current directory; in a file, to the file's
        directory, as the command line reads them.
    The options are `heron run`'s, with its defaults and checks:
        mode        "exact" or "heron1" (--mode)
        as_printed  heron1's two 1969 defects (--as-printed)
        harmonics   K, 1..1000 (--harmonics); None: 10, and a flyover raises K
                    until SEL_A settles within 0.01 dB, as the command line does
        threads     worker threads, 0 = all cores (--threads)
        samples     source samples per revolution, 0 = automatic (--samples)
        free_field  ignore the case's air and ground (--free-field)
        terms       "default", "loading", "thickness" or "loading,thickness", each optionally
                    with ",broadband" (--terms)
        aeroplane   flyovers: EPNL's tone correction from 80 Hz (aeroplanes), not 50 Hz
                    (helicopters) (--aeroplane)
        per_operation  operations files: each operation's SEL_A and LASmax too
                    (sel_a_NAME_db, lasmax_NAME_db; --per-operation)
        observers   flyovers: the observers of history and band_history, a
                    list of numbers 1..J through the run (--observer)
        history     flyovers: the key "/history", what `--history OUT.csv` writes
        band_history  flyovers: the key "/band_history", what `--band-history OUT.csv` writes
        root        the key "/" (the file's root group: its attributes, a
                    flyover's track) and a key per other group of the file
                    ("/trim", "/trim/leg_1", "/trim/leg_1/rotor_1": the trim
                    of a case with [rotor.blade] rotors)
        progress    None, or a function progress(done, total) called after every
                    block of observers (with the GIL held); of an operations
                    file, with the flights done and the distinct flights

    The keys, in this order: each observer set's name (its Dataset identical
    to xarray.open_dataset(file, group=name) of the file `heron run case -o
    file` writes); with root=True "/" and the other groups' paths, each
    identical to xarray.open_dataset(file, group=key), but for the root's
    `history` attribute, which records this call instead of a command line;
    "/history" and "/band_history", each the CSV the command line writes as
    a Dataset on the dimension `row` (one variable per column, the values
    exactly those of the CSV's text: pandas.read_csv(csv,
    float_precision="round_trip"), an empty field NaN).
    A case with [flight] returns each set's exposure metrics (sel_a, sel_z,
    lasmax, lafmax, t_lasmax, duration_10db, epnl, ...) as the flyover file
    holds them; an operations file each set's day-night metrics (dnl_db,
    lden_db, ...) as the operations file holds them. The sound of one
    observer (--wav) is a command-line output only.

    Raises ValueError with the command line's message for a rejected case or
    option (key path, rule), RuntimeError for any other failure, and
    KeyboardInterrupt on Ctrl-C; nothing is left behind in any of them. The
    case's warnings are issued as UserWarning, an unconverged run as
    ConvergenceWarning. The GIL is released while the run computes.
    """
    import xarray

    options = {"mode": mode, "as_printed": as_printed, "harmonics": harmonics, "threads": threads,
               "samples": samples, "free_field": free_field, "terms": terms, "aeroplane": aeroplane,
               "per_operation": per_operation,
               "observers": observers, "history": history, "band_history": band_history}
    given = {k: v for k, v in options.items()
             if k in ("mode", "harmonics") or v not in (False, 0, "default", None)}
    directory = _tempfile.mkdtemp(prefix="heron-run-")
    try:
        # Deflate 0: the values are those of any compression, and the file
        # is read once.
        result = _heron.run_to_files(case, directory, options, progress, _history(case, given), 0)
        for text in result.warnings:
            _warnings.warn(text, UserWarning, stacklevel=2)
        if result.convergence:
            _warnings.warn(result.convergence, ConvergenceWarning, stacklevel=2)
        path = _os.path.join(directory, "run.h5")
        datasets = {}
        for name in result.sets + (["/"] + result.groups if root else []):
            with xarray.open_dataset(path, group=name) as opened:
                datasets[name] = opened.load()
        if history:
            datasets["/history"] = _table(_os.path.join(directory, "history.csv"))
        if band_history:
            datasets["/band_history"] = _table(_os.path.join(directory, "band-history.csv"))
        return datasets
    finally:
        _shutil.rmtree(directory, ignore_errors=True)


def trim(case):
    """Trims a case's [rotor.blade] rotors on every leg; returns what
    `heron trim case --json` prints, as a dict (json.loads of that text):
    {"case", "legs": [{"leg", "velocity_m_s", "rotors": [...], "vehicle"}]},
    angles in deg, SI otherwise (README, "From a helicopter to a map").

    case: a case file (str or os.PathLike) or a dict mirroring the TOML, as
        heron.run takes; "case" in the result is the path as given
        (os.fspath), or "<case dict>".
    Raises ValueError with the command line's message for a rejected case
    (one without a [rotor.blade] rotor included), RuntimeError for any other
    failure. The case's warnings are issued as UserWarning. The GIL is
    released while the case is read and trimmed.
    """
    result = _heron.trim(case)
    for text in result.warnings:
        _warnings.warn(text, UserWarning, stacklevel=2)
    return _json.loads(result.json)
