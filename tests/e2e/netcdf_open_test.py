"""heron's own HDF5 output opens as netCDF-4: xarray sees the grid's
dimensions, coordinates and units, and ncdump -h lists them.

    netcdf_open_test.py HERON_EXECUTABLE SOURCE_DIR WORK_DIR
"""
import pathlib
import subprocess
import sys

import xarray as xr

heron, source, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
work.mkdir(parents=True, exist_ok=True)
text = (source / "configs" / "h34-footprint.toml").read_text()
# The shipped footprint case with a small grid (7 x 5 points).
text = text.replace("x = [-1000.0, 1000.0]", "x = [-300.0, 300.0]")
text = text.replace("y = [-1000.0, 1000.0]", "y = [-200.0, 200.0]")
text = text.replace("spacing = 10.0", "spacing = 100.0")
(work / "small.toml").write_text(text)
out = work / "small.h5"
subprocess.run([heron, "run", str(work / "small.toml"), "-o", str(out), "-q"], check=True)

failures = []
def expect(ok, what):
    if not ok:
        failures.append(what)

ds = xr.open_dataset(out, group="ground")
# A georeferenced north-up grid: the dimensions are map easting and northing,
# the fixed-axes x, y auxiliary coordinates on them.
expect(dict(ds.sizes) == {"harmonic": 10, "band": 34, "northing": 5, "easting": 7}, f"grid dims: {dict(ds.sizes)}")
expect(list(ds.x.values) == [-300.0, -200.0, -100.0, 0.0, 100.0, 200.0, 300.0], f"x: {ds.x.values}")
expect(ds.x.attrs.get("units") == "m" and ds.y.attrs.get("units") == "m", "x, y in m")
expect(ds.spl_rotor1.dims == ("harmonic", "northing", "easting"), f"spl dims {ds.spl_rotor1.dims}")
expect(ds.band_spl.dims == ("band", "northing", "easting") and ds.band_spl.attrs.get("units") == "dB",
       f"band_spl dims {ds.band_spl.dims}")
expect(ds.band_hz.dims == ("band",) and float(ds.band_hz[7]) == 50.0, "band_hz: the bands' nominal centres")
# band_hz is an auxiliary coordinate of every variable on the bands, so a
# spectrum can be read by its nominal centre (and plotted against it).
for name in ("band_spl", "band_spl_rotor1"):
    expect("band_hz" in ds[name].coords, f"band_hz: a coordinate of {name} ({sorted(ds[name].coords)})")
expect("band_hz" not in ds.oaspl.coords, "oaspl is not on the bands")
spectrum = ds.band_spl.isel(northing=2, easting=3).swap_dims(band="band_hz")
loudest = int(spectrum.argmax())  # a band with energy (the others may hold the fill)
hz = float(ds.band_hz[loudest])
expect(float(spectrum.sel(band_hz=hz)) == float(ds.band_spl.values[loudest, 2, 3]) > 0.0,
       f"sel of a band by its centre ({hz} Hz)")
points = xr.open_dataset(out, group="points")
expect("band_hz" in points.band_spl.coords and "x" in points.band_spl.coords,
       f"a list's band_spl: x, y, z and band_hz ({sorted(points.band_spl.coords)})")
expect(ds.oaspl.dims == ("northing", "easting") and ds.oaspl.attrs.get("units") == "dB",
       "oaspl (northing, easting) in dB")
expect("x" in ds.oaspl.coords and "y" in ds.oaspl.coords, "x, y: auxiliary coordinates of oaspl")
expect(ds.dba.attrs.get("units") == "dB(A)", "dba in dB(A)")
expect(ds.frequency_rotor1.attrs.get("units") == "Hz", "frequency in Hz")
expect(bool((ds.oaspl > 0).all()), "finite positive levels everywhere")
expect(ds.easting.dims == ("easting",), "easting: the dimension coordinate")
expect(float(ds.easting[0]) == 448000.0 - 300.0, f"easting {float(ds.easting[0])}")
local = ds.swap_dims(easting="x", northing="y")  # back to the fixed axes, for sel(x=...)
expect(float(local.oaspl.sel(x=0.0, y=0.0)) == float(ds.oaspl.values[2, 3]), "sel on the fixed axes")
# A flyover's band spectrum at PNLTM (the certification example's three
# microphones) carries the same coordinate.
cert = work / "cert.h5"
subprocess.run([heron, "run", str(source / "configs" / "h34-certification.toml"), "-o", str(cert), "-q"], check=True)
mics = xr.open_dataset(cert, group="certification")
expect("band_hz" in mics.band_spl_at_pnltm.coords, f"band_spl_at_pnltm coords {sorted(mics.band_spl_at_pnltm.coords)}")
expect(float(mics.band_spl_at_pnltm.isel(observer=0).swap_dims(band="band_hz").sel(band_hz=500.0)) > 0.0,
       "the centre microphone's 500 Hz band at PNLTM")
root = xr.open_dataset(out)
expect(root.attrs.get("Conventions") == "CF-1.8", "Conventions")
points = xr.open_dataset(out, group="points")
expect(points.sizes["observer"] == 2 and "x" in points.variables, "points set: 2 observers with x")
dump = subprocess.run(["ncdump", "-h", str(out)], capture_output=True, text=True)
expect(dump.returncode == 0, f"ncdump exit {dump.returncode}: {dump.stderr}")
expect("easting = 7 ;" in dump.stdout and "northing = 5 ;" in dump.stdout and "harmonic = 10 ;" in dump.stdout,
       "ncdump lists the grid dimensions")
if failures:
    print("FAILED: heron's HDF5 must open as netCDF-4 with CF coordinates and units:")
    for f in failures:
        print("  -", f)
    sys.exit(1)
print("netCDF open of heron output: all checks passed")
