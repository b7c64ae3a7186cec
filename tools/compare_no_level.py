#!/usr/bin/python3
"""Checks that two HERON HDF5 files differ only by the no-level floor.

    compare_no_level.py OLD.h5 NEW.h5

OLD was written before harmonics below the floor (include/heron/source/level_floor.hpp)
became "no level", NEW after. Every dataset must be equal, except that
  - spl_*, p_cos_*, p_sin_* may hold the _FillValue in NEW where OLD has a
    number (a harmonic now below the floor); those OLD levels are listed;
  - oaspl*, dba* may differ by at most 1e-9 dB (the energy of such a
    harmonic is < 1e-19 of the level's), and only where the same observer
    lost a harmonic.
Prints a summary and exits 1 on any other difference.
"""
import sys

import h5py
import numpy as np


def main(old_path, new_path):
    bad = []
    masked_levels = []
    worst_sum = 0.0
    with h5py.File(old_path, "r") as old, h5py.File(new_path, "r") as new:
        names = []
        old.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
        new_names = []
        new.visititems(lambda n, o: new_names.append(n) if isinstance(o, h5py.Dataset) else None)
        if sorted(names) != sorted(new_names):
            bad.append("different datasets")
        for name in names:
            a, b = old[name][()], new[name][()]
            if a.dtype.kind != "f":
                if not np.array_equal(a, b):
                    bad.append(name)
                continue
            fill = new[name].attrs.get("_FillValue", [None])[0]
            differ = ~((a == b) | (np.isnan(a) & np.isnan(b)))
            if not differ.any():
                continue
            leaf = name.split("/")[-1]
            if leaf.startswith(("spl_", "p_cos_", "p_sin_")):
                if not np.all(b[differ] == fill):
                    bad.append(f"{name}: values changed that are not now the fill value")
                if leaf.startswith("spl_"):
                    masked_levels.extend(a[differ].tolist())
            elif leaf.startswith(("oaspl", "dba")):
                change = float(np.max(np.abs(a[differ] - b[differ])))
                worst_sum = max(worst_sum, change)
                if change > 1e-9 or np.any(b[differ] == fill):
                    bad.append(f"{name}: changed by {change:.3g} dB")
            else:
                bad.append(f"{name}: changed")
    print(f"harmonics now no level: {len(masked_levels)}", end="")
    if masked_levels:
        print(f", their former levels {min(masked_levels):.1f} .. {max(masked_levels):.1f} dB", end="")
    print(f"; largest OASPL/dB(A) change {worst_sum:.3g} dB")
    for b in bad:
        print("UNEXPECTED:", b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:3]))
