#!/usr/bin/python3
"""Write a small HERON results file (footprint-small.h5) laid out exactly as
docs/OUTPUT-FORMAT.md says, with h5py only, so that the export, xarray and
plot tests do not depend on heron's own HDF5 writer.

    make_footprint_fixture.py OUT.h5 [--no-georeference]

Contents (synthetic but plausible levels; every number is a closed formula
below, so tests may recompute them):
  /ground          grid set, x = -200..200 m step 20 (21), y = -120..120 m step
                   20 (13), z = 1.5 m; sources rotor1 (3 harmonics) and rotor2
                   (2 harmonics: harmonic 3 is _FillValue); the point
                   (iy, ix) = (0, 0) is undefined (_FillValue) in every variable.
  /ground_rotated  the same grid turned: x_axis_bearing_deg = 30, so it also
                   carries easting/northing (y, x); x = 0..150 step 50 (4),
                   y = 100..-100 step -50 (5, decreasing).
  /points          a list set of 3 observers (kind = "list").
With a georeference (default): EPSG:32631, origin at (448262.0, 5411932.0)
(WGS 84 / UTM 31N, near Toulouse); without (--no-georeference): no crs.
"""

import argparse
import sys

import h5py
import numpy as np

FILL = 9.969209968386869e36  # netCDF's default fill value for doubles
EPSG = 32631
FALSE_EASTING = 448262.0
FALSE_NORTHING = 5411932.0
HUB = (20.0, -10.0, 60.0)  # hub position at t = 0, m
FLIGHT = (1.0, 0.0)  # flight direction, unit vector in (X, Y)
BPF = {"rotor1": 11.0, "rotor2": 57.0}  # blade-passage frequency, Hz
NUM_HARMONICS = {"rotor1": 3, "rotor2": 2}
K_MAX = 3


def a_weighting_db(f):
    """IEC 61672-1 A-weighting (dB) at frequency f (Hz)."""
    f2 = np.asarray(f, dtype=float) ** 2
    ra = (12194.0**2 * f2**2) / (
        (f2 + 20.6**2) * np.sqrt((f2 + 107.7**2) * (f2 + 737.9**2)) * (f2 + 12194.0**2))
    return 20.0 * np.log10(ra) + 2.00


def spl_db(tag, k, x, y, z):
    """The fixture's SPL of harmonic k of a source at (x, y, z), dB."""
    r = np.sqrt((x - HUB[0]) ** 2 + (y - HUB[1]) ** 2 + (z - HUB[2]) ** 2)
    base = 118.0 if tag == "rotor1" else 104.0
    return base - 20.0 * np.log10(r) - 4.0 * (k - 1) + 2.0 * np.cos(np.arctan2(y - HUB[1], x - HUB[0]))


def energy_sum(levels):
    return 10.0 * np.log10(np.sum(10.0 ** (np.asarray(levels) / 10.0), axis=0))


def text(value):
    """A fixed-length ASCII string attribute (NC_CHAR for netCDF readers)."""
    return np.bytes_(value.encode("ascii"))


def set_attrs(obj, **attrs):
    for key, value in attrs.items():
        obj.attrs[key] = text(value) if isinstance(value, str) else value


def fill_dataset(group, name, data, dims, units, long_name, georef, coordinates=None, **extra):
    data = np.where(np.isfinite(data), data, FILL)
    chunks = (1,) + tuple(min(n, c) for n, c in zip(data.shape[1:], (64, 256))) \
        if data.ndim == 3 else tuple(min(n, c) for n, c in zip(data.shape, (64, 256)))
    ds = group.create_dataset(name, data=data, dtype="f8", chunks=chunks, compression="gzip",
                              compression_opts=4, shuffle=True, fillvalue=FILL)
    ds.attrs["_FillValue"] = np.float64(FILL)
    set_attrs(ds, units=units, long_name=long_name, **extra)
    if georef:
        set_attrs(ds, grid_mapping="crs")
    if coordinates:
        set_attrs(ds, coordinates=coordinates)
    for axis, dim in enumerate(dims):
        ds.dims[axis].attach_scale(group[dim])
    return ds


# EPSG:32631 as GDAL 3.6 writes it (OGRSpatialReference::exportToWkt, WKT 1).
CRS_WKT = (
    'PROJCS["WGS 84 / UTM zone 31N",GEOGCS["WGS 84",DATUM["WGS_1984",SPHEROID["WGS 84",'
    '6378137,298.257223563,AUTHORITY["EPSG","7030"]],AUTHORITY["EPSG","6326"]],PRIMEM['
    '"Greenwich",0,AUTHORITY["EPSG","8901"]],UNIT["degree",0.0174532925199433,AUTHORITY['
    '"EPSG","9122"]],AUTHORITY["EPSG","4326"]],PROJECTION["Transverse_Mercator"],PARAMETER['
    '"latitude_of_origin",0],PARAMETER["central_meridian",3],PARAMETER["scale_factor",0.9996],'
    'PARAMETER["false_easting",500000],PARAMETER["false_northing",0],UNIT["metre",1,AUTHORITY['
    '"EPSG","9001"]],AXIS["Easting",EAST],AXIS["Northing",NORTH],AUTHORITY["EPSG","32631"]]')


def write_crs(group, bearing):
    crs = group.create_dataset("crs", data=np.int32(0))
    set_attrs(crs, epsg_code="EPSG:%d" % EPSG, crs_wkt=CRS_WKT,
              false_easting_m=np.float64(FALSE_EASTING),
              false_northing_m=np.float64(FALSE_NORTHING),
              x_axis_bearing_deg=np.float64(bearing))
    set_attrs(crs, long_name="map projection of the fixed axes")


def to_map(x, y, bearing):
    b = np.radians(bearing)
    return (FALSE_EASTING + x * np.sin(b) - y * np.cos(b),
            FALSE_NORTHING + x * np.cos(b) + y * np.sin(b))


def write_source_attrs(group):
    group.attrs["sources"] = text("rotor1,rotor2")
    for number, tag in enumerate(("rotor1", "rotor2"), start=1):
        set_attrs(group, **{tag + "_label": str(number)})
        group.attrs[tag + "_members"] = np.array([number], dtype=np.int32)
        group.attrs[tag + "_blade_passage_frequency_hz"] = np.float64(BPF[tag])
        group.attrs[tag + "_num_harmonics"] = np.int32(NUM_HARMONICS[tag])


def levels_at(x, y, z):
    """Per source: spl (K, ...), frequency (K, ...); then oaspl/dba per source
    and totals. Harmonics a source lacks are NaN (written as _FillValue)."""
    out = {}
    for tag in ("rotor1", "rotor2"):
        spl = np.stack([spl_db(tag, k, x, y, z) for k in range(1, K_MAX + 1)])
        freq = np.stack([np.full(np.shape(x), k * BPF[tag]) * (1.0 + 0.01 * np.tanh(x / 100.0))
                         for k in range(1, K_MAX + 1)])
        spl[NUM_HARMONICS[tag]:] = np.nan
        freq[NUM_HARMONICS[tag]:] = np.nan
        n = NUM_HARMONICS[tag]
        oaspl = energy_sum(spl[:n])
        dba = energy_sum(spl[:n] + a_weighting_db(freq[:n]))
        # Amplitudes whose rms level is the SPL: |C - iS| / sqrt(2) = p_rms.
        p_rms = 2e-5 * 10.0 ** (spl / 20.0)
        phase = 0.3 * np.arange(1, K_MAX + 1).reshape((-1,) + (1,) * np.ndim(x))
        out[tag] = dict(spl=spl, freq=freq, oaspl=oaspl, dba=dba,
                        p_cos=np.sqrt(2.0) * p_rms * np.cos(phase),
                        p_sin=np.sqrt(2.0) * p_rms * np.sin(phase))
    out["oaspl"] = energy_sum([out[t]["oaspl"] for t in ("rotor1", "rotor2")])
    out["dba"] = energy_sum([out[t]["dba"] for t in ("rotor1", "rotor2")])
    return out


def write_data_variables(group, lv, dims3, dims2, georef, coordinates=None, undefined=None):
    def hole(a):
        a = np.array(a, dtype=float)
        if undefined is not None:
            a[(Ellipsis,) + undefined] = np.nan
        return a

    for tag in ("rotor1", "rotor2"):
        v = lv[tag]
        label = "rotor " + tag[len("rotor"):]
        fill_dataset(group, "spl_" + tag, hole(v["spl"]), dims3, "dB",
                     "sound pressure level of harmonic k, " + label, georef, coordinates,
                     reference_pressure_pa=np.float64(2e-5))
        fill_dataset(group, "p_cos_" + tag, hole(v["p_cos"]), dims3, "Pa",
                     "cosine amplitude C_k, " + label, georef, coordinates)
        fill_dataset(group, "p_sin_" + tag, hole(v["p_sin"]), dims3, "Pa",
                     "sine amplitude S_k, " + label, georef, coordinates)
        fill_dataset(group, "frequency_" + tag, hole(v["freq"]), dims3, "Hz",
                     "Doppler-shifted frequency of harmonic k, " + label, georef, coordinates)
        fill_dataset(group, "oaspl_" + tag, hole(v["oaspl"]), dims2, "dB",
                     "overall sound pressure level, " + label, georef, coordinates,
                     reference_pressure_pa=np.float64(2e-5))
        fill_dataset(group, "dba_" + tag, hole(v["dba"]), dims2, "dB(A)",
                     "A-weighted sound level (IEC 61672-1), " + label, georef, coordinates)
    fill_dataset(group, "oaspl", hole(lv["oaspl"]), dims2, "dB",
                 "overall sound pressure level, all sources (energy sum)", georef, coordinates,
                 reference_pressure_pa=np.float64(2e-5))
    fill_dataset(group, "dba", hole(lv["dba"]), dims2, "dB(A)",
                 "A-weighted sound level, all sources (energy sum)", georef, coordinates)


def write_grid(f, name, x, y, height, georef, bearing):
    g = f.create_group(name)
    set_attrs(g, kind="grid")
    g.attrs["height_m"] = np.float64(height)
    g.attrs["hub_ground_m"] = np.array(HUB[:2], dtype=np.float64)
    g.attrs["flight_direction"] = np.array(FLIGHT, dtype=np.float64)
    write_source_attrs(g)
    east = georef and bearing == 90.0
    for axis, values in (("x", x), ("y", y)):
        c = g.create_dataset(axis, data=np.asarray(values, dtype=np.float64))
        c.make_scale(axis)
        set_attrs(c, units="m", long_name="fixed-axes %s coordinate" % axis.upper(),
                  axis=axis.upper())
        if east:
            set_attrs(c, standard_name="projection_%s_coordinate" % axis)
    h = g.create_dataset("harmonic", data=np.arange(1, K_MAX + 1, dtype=np.int32))
    h.make_scale("harmonic")
    set_attrs(h, units="1", long_name="blade-passage harmonic number k")
    coordinates = None
    if georef:
        write_crs(g, bearing)
        if not east:
            xx, yy = np.meshgrid(x, y)
            e, n = to_map(xx, yy, bearing)
            for var, values, std in (("easting", e, "projection_x_coordinate"),
                                     ("northing", n, "projection_y_coordinate")):
                d = g.create_dataset(var, data=values)
                set_attrs(d, units="m", long_name="map " + var, standard_name=std)
                d.dims[0].attach_scale(g["y"])
                d.dims[1].attach_scale(g["x"])
            coordinates = "easting northing"
    xx, yy = np.meshgrid(x, y)
    lv = levels_at(xx, yy, np.full(xx.shape, height))
    write_data_variables(g, lv, ("harmonic", "y", "x"), ("y", "x"), georef, coordinates,
                         undefined=(0, 0) if name == "ground" else None)


def write_points(f, georef):
    g = f.create_group("points")
    set_attrs(g, kind="list")
    write_source_attrs(g)
    xs = np.array([-76.2, 0.0, 76.2])
    ys = np.array([76.2, 0.0, -76.2])
    zs = np.zeros(3)
    obs = g.create_dataset("observer", data=np.arange(1, 4, dtype=np.int32))
    obs.make_scale("observer")
    set_attrs(obs, units="1", long_name="observer number within the set")
    h = g.create_dataset("harmonic", data=np.arange(1, K_MAX + 1, dtype=np.int32))
    h.make_scale("harmonic")
    set_attrs(h, units="1", long_name="blade-passage harmonic number k")
    for axis, values in (("x", xs), ("y", ys), ("z", zs)):
        c = g.create_dataset(axis, data=values)
        set_attrs(c, units="m", long_name="fixed-axes %s coordinate" % axis.upper())
        c.dims[0].attach_scale(obs)
    if georef:
        write_crs(g, 90.0)
    lv = levels_at(xs, ys, zs)
    write_data_variables(g, lv, ("harmonic", "observer"), ("observer",), georef, "x y z")


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output")
    parser.add_argument("--no-georeference", action="store_true")
    args = parser.parse_args(argv)
    georef = not args.no_georeference
    with h5py.File(args.output, "w", track_order=True) as f:
        set_attrs(f, Conventions="CF-1.8", title="footprint-small: synthetic two-rotor fixture",
                  source="heron 0.1.0", history="2024-01-01T00:00:00Z make_footprint_fixture.py",
                  program="heron", version="0.1.0", mode="exact",
                  case_file="footprint-small.toml", case_format="toml",
                  case_text="# synthetic fixture, see tests/e2e/make_footprint_fixture.py\n",
                  convergence="fixture: no convergence loop",
                  combination="rotors whose blade-passage frequencies agree (relative 1e-9) add "
                              "coherently; oaspl and dba add independent sources by energy",
                  observer_sets="ground,ground_rotated,points")
        f.attrs["as_printed"] = np.int32(0)
        write_grid(f, "ground", np.arange(-200.0, 200.1, 20.0), np.arange(-120.0, 120.1, 20.0),
                   1.5, georef, 90.0)
        write_grid(f, "ground_rotated", np.arange(0.0, 150.1, 50.0),
                   np.arange(100.0, -100.1, -50.0), 0.0, georef, 30.0)
        write_points(f, georef)


if __name__ == "__main__":
    main(sys.argv[1:])
