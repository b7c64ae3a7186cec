#!/usr/bin/python3
"""The results layout (docs/OUTPUT-FORMAT.md) opens in the readers a user
has: xarray (netCDF4 engine), ncdump -h, and tools/plot_footprint.py.

    xarray_roundtrip.py [--work DIR]     (ctest: XarrayRoundTrip, label e2e)

The input is tests/e2e/make_footprint_fixture.py's small file, written into
DIR (default: a temporary directory), so this does not depend on heron's
own writer. Needs Debian's python3-xarray, python3-netcdf4, python3-h5py,
python3-matplotlib and netcdf-bin.
"""

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np
import xarray as xr

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
FIXTURE_SCRIPT = os.path.join(HERE, "make_footprint_fixture.py")
PLOT = os.path.join(SOURCE, "tools", "plot_footprint.py")
PYTHON = "/usr/bin/python3"
WORK = None  # set in main()


def fixture_path():
    path = os.path.join(WORK, "footprint-small.h5")
    if not os.path.exists(path):
        subprocess.run([PYTHON, FIXTURE_SCRIPT, path], check=True)
    return path


class XarrayRoundTrip(unittest.TestCase):
    def test_root_attributes(self):
        with xr.open_dataset(fixture_path()) as root:
            self.assertEqual(root.attrs["Conventions"], "CF-1.8")
            self.assertIn("title", root.attrs)
            self.assertTrue(root.attrs["source"].startswith("heron "))
            self.assertEqual(root.attrs["observer_sets"], "ground,ground_rotated,points")

    def test_grid_dimensions_coordinates_and_units(self):
        with xr.open_dataset(fixture_path(), group="ground") as ds:
            self.assertEqual(dict(ds.sizes), {"harmonic": 3, "y": 13, "x": 21})
            for name in ("x", "y", "harmonic"):
                self.assertIn(name, ds.coords)
            np.testing.assert_allclose(ds["x"].values, np.arange(-200.0, 200.1, 20.0))
            np.testing.assert_allclose(ds["y"].values, np.arange(-120.0, 120.1, 20.0))
            np.testing.assert_array_equal(ds["harmonic"].values, [1, 2, 3])
            self.assertEqual(ds["x"].attrs["units"], "m")
            self.assertEqual(ds["y"].attrs["units"], "m")
            self.assertEqual(ds["x"].attrs["axis"], "X")
            self.assertEqual(ds["harmonic"].attrs["units"], "1")
            for tag in ("rotor1", "rotor2"):
                for prefix, units in (("spl_", "dB"), ("p_cos_", "Pa"), ("p_sin_", "Pa"),
                                      ("frequency_", "Hz")):
                    var = ds[prefix + tag]
                    self.assertEqual(var.dims, ("harmonic", "y", "x"), prefix + tag)
                    self.assertEqual(var.attrs["units"], units, prefix + tag)
                    self.assertIn("long_name", var.attrs)
                self.assertEqual(ds["oaspl_" + tag].dims, ("y", "x"))
                self.assertEqual(ds["dba_" + tag].attrs["units"], "dB(A)")
            self.assertEqual(ds["oaspl"].dims, ("y", "x"))
            self.assertEqual(ds["oaspl"].attrs["units"], "dB")
            self.assertEqual(ds["dba"].attrs["units"], "dB(A)")
            # _FillValue decodes to NaN: the undefined corner, and rotor2's
            # harmonic 3, which it does not have.
            self.assertTrue(np.isnan(ds["oaspl"].values[0, 0]))
            self.assertTrue(np.all(np.isnan(ds["spl_rotor2"].sel(harmonic=3).values)))
            self.assertEqual(int(np.isnan(ds["oaspl"].values).sum()), 1)
            # Selection by coordinate value works.
            self.assertAlmostEqual(float(ds["oaspl"].sel(x=0.0, y=0.0)),
                                   float(ds["oaspl"].values[6, 10]))
            self.assertEqual(ds["crs"].attrs["epsg_code"], "EPSG:32631")
            self.assertIn('AUTHORITY["EPSG","32631"]', ds["crs"].attrs["crs_wkt"])

    def test_rotated_grid_has_map_coordinates(self):
        with xr.open_dataset(fixture_path(), group="ground_rotated") as ds:
            self.assertEqual(ds["oaspl"].dims, ("y", "x"))
            self.assertIn("easting", ds["oaspl"].coords)
            self.assertIn("northing", ds["oaspl"].coords)
            self.assertEqual(ds["easting"].dims, ("y", "x"))
            self.assertEqual(ds["easting"].attrs["units"], "m")

    def test_point_list_has_an_observer_dimension(self):
        with xr.open_dataset(fixture_path(), group="points") as ds:
            self.assertEqual(ds["spl_rotor1"].dims, ("harmonic", "observer"))
            self.assertEqual(ds["oaspl"].dims, ("observer",))
            np.testing.assert_array_equal(ds["observer"].values, [1, 2, 3])
            for name in ("x", "y", "z"):
                self.assertEqual(ds[name].dims, ("observer",))
                self.assertEqual(ds[name].attrs["units"], "m")

    def test_ncdump_lists_the_dimensions(self):
        ncdump = shutil.which("ncdump") or "/usr/bin/ncdump"
        result = subprocess.run([ncdump, "-h", fixture_path()], capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stderr)
        header = result.stdout
        for line in ("group: ground {", "harmonic = 3 ;", "x = 21 ;", "y = 13 ;",
                     "observer = 3 ;", "double spl_rotor1(harmonic, y, x) ;",
                     "double oaspl(y, x) ;", 'x:units = "m" ;', ':Conventions = "CF-1.8" ;'):
            self.assertIn(line, header)


class PlotFootprint(unittest.TestCase):
    def run_plot(self, *args):
        return subprocess.run([PYTHON, PLOT, fixture_path(), *args], capture_output=True,
                              text=True)

    def test_draws_a_png(self):
        for extra in ((), ("--level", "dba"), ("--level", "spl", "--harmonic", "2",
                                                "--source", "rotor2"),
                      ("--set", "ground_rotated")):
            out = os.path.join(WORK, "map-%d.png" % len(extra))
            result = self.run_plot(*extra, "-o", out)
            self.assertEqual(result.returncode, 0, result.stderr)
            with open(out, "rb") as png:
                self.assertEqual(png.read(8), b"\x89PNG\r\n\x1a\n")

    def test_missing_set_or_variable_exits_2(self):
        out = os.path.join(WORK, "never.png")
        for extra, needle in ((("--set", "nowhere"), "nowhere"),
                              (("--set", "points"), "not a grid set"),
                              (("--source", "rotor9"), "oaspl_rotor9"),
                              (("--level", "spl", "--harmonic", "7"), "harmonic 7"),
                              (("--level", "spl",), "--harmonic")):
            result = self.run_plot(*extra, "-o", out)
            self.assertEqual(result.returncode, 2, extra)
            self.assertIn(needle, result.stderr)
            self.assertFalse(os.path.exists(out))


def main():
    global WORK
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--work", help="directory for the fixture and pictures")
    args, rest = parser.parse_known_args()
    if args.work:
        shutil.rmtree(args.work, ignore_errors=True)
        os.makedirs(args.work)
        WORK = args.work
    else:
        WORK = tempfile.mkdtemp(prefix="heron_xarray_")
    program = unittest.main(argv=[sys.argv[0]] + rest, exit=False)
    ok = program.result.wasSuccessful()
    if ok:
        shutil.rmtree(WORK, ignore_errors=True)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
