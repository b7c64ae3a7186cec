"""heron's own HDF5 output lands in the right place when GDAL reads it
directly, says what the map is, and `heron export`, tools/plot_footprint.py
and tools/run-example.sh do what the README says.

    gis_placement_test.py HERON_EXECUTABLE SOURCE_DIR WORK_DIR

References independent of heron's code path: the UTM zone 31N definition
(central meridian 6 * 31 - 183 = 3 deg, scale 0.9996, false easting 500 km,
the WGS 84 ellipsoid), gdalinfo/gdaltransform (GDAL and PROJ as a user runs
them), the grid's own extent for band areas, pixel counting for each band.
"""
import json
import os
import pathlib
import re
import subprocess
import sys
import unittest

import h5py
import numpy as np
import xarray as xr

HERON = SOURCE = WORK = None
PYTHON = "/usr/bin/python3"
NX, NY, STEP = 21, 11, 50.0  # the north-up test grid: [-500, 500] x [-250, 250] at 50 m
ORIGIN_E, ORIGIN_N = 448000.0, 5411000.0  # configs/h34-footprint.toml's georeference


def run(*args, **kwargs):
    return subprocess.run([str(a) for a in args], capture_output=True, text=True, **kwargs)


def make_case(name, bearing=90.0, grid=((-500.0, 500.0), (-250.0, 250.0), STEP)):
    text = (SOURCE / "configs" / "h34-footprint.toml").read_text()
    (x0, x1), (y0, y1), step = grid
    text = text.replace("x = [-1000.0, 1000.0]", "x = [%r, %r]" % (x0, x1))
    text = text.replace("y = [-1000.0, 1000.0]", "y = [%r, %r]" % (y0, y1))
    text = text.replace("spacing = 10.0", "spacing = %r" % step)
    text = text.replace("x_axis_bearing = 90.0", "x_axis_bearing = %r" % bearing)
    return run_once(name, text)


def run_once(name, case_text):
    """WORK/<name>.h5 from `heron run` of `case_text` (once per test run)."""
    case = WORK / (name + ".toml")
    case.write_text(case_text)
    out = WORK / (name + ".h5")
    if not out.exists():
        result = run(HERON, "run", case, "-o", out, "-q")
        assert result.returncode == 0, result.stderr
    return out


def gdalinfo(target):
    result = run("gdalinfo", "-json", target)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


class NorthUpGridInGdal(unittest.TestCase):
    def setUp(self):
        self.h5 = make_case("north-up")

    def test_gdal_reads_epsg_32631_and_the_corners_heron_export_writes(self):
        info = gdalinfo('NETCDF:"%s":/ground/oaspl' % self.h5)
        wkt = info["coordinateSystem"]["wkt"]
        self.assertIn('ID["EPSG",32631]', wkt, "GDAL must take the CRS from crs_wkt/spatial_ref")
        tif = WORK / "north-up.tif"
        result = run(HERON, "export", self.h5, "--geotiff", tif)
        self.assertEqual(result.returncode, 0, result.stderr)
        exported = gdalinfo(tif)
        half = STEP / 2
        for corner in ("upperLeft", "lowerRight", "center"):
            got, want = info["cornerCoordinates"][corner], exported["cornerCoordinates"][corner]
            for g, w in zip(got, want):
                self.assertLessEqual(abs(g - w), half,
                                     "%s: GDAL on the HDF5 gives %s, heron export wrote %s; they must "
                                     "agree within half a cell" % (corner, got, want))
        # And both are the grid's own extent: pixel edges half a cell outside the points.
        self.assertEqual(info["cornerCoordinates"]["upperLeft"], [ORIGIN_E - 500 - half, ORIGIN_N + 250 + half])
        self.assertEqual(info["size"], [NX, NY])

    def test_dimensions_are_map_coordinates_and_x_y_stay_auxiliary(self):
        with xr.open_dataset(self.h5, group="ground") as ds:
            self.assertEqual(ds.oaspl.dims, ("northing", "easting"))
            self.assertEqual(ds.spl_rotor1.dims, ("harmonic", "northing", "easting"))
            np.testing.assert_array_equal(ds.easting.values, ORIGIN_E + ds.x.values)
            np.testing.assert_array_equal(ds.northing.values, ORIGIN_N + ds.y.values)
            np.testing.assert_array_equal(ds.x.values, np.arange(-500.0, 500.1, STEP))
            self.assertEqual(ds.x.dims, ("easting",))
            self.assertEqual(ds.easting.attrs["standard_name"], "projection_x_coordinate")
            self.assertEqual(ds.northing.attrs["standard_name"], "projection_y_coordinate")
            self.assertEqual(ds.easting.attrs["units"], "m")
            self.assertIn("x", ds.oaspl.coords)
            self.assertIn("y", ds.oaspl.coords)
        with h5py.File(self.h5, "r") as f:
            self.assertEqual(text(f["ground/oaspl"].attrs["grid_mapping"]), "crs")
            self.assertEqual(text(f["ground/oaspl"].attrs["coordinates"]), "x y")

    def test_crs_is_a_complete_cf_transverse_mercator(self):
        with h5py.File(self.h5, "r") as f:
            a = f["ground/crs"].attrs
            self.assertEqual(text(a["grid_mapping_name"]), "transverse_mercator")
            expected = {"longitude_of_central_meridian": 3.0, "latitude_of_projection_origin": 0.0,
                        "scale_factor_at_central_meridian": 0.9996, "false_easting": 500000.0,
                        "false_northing": 0.0, "semi_major_axis": 6378137.0,
                        "inverse_flattening": 298.257223563, "longitude_of_prime_meridian": 0.0}
            for name, value in expected.items():
                self.assertAlmostEqual(float(np.asarray(a[name]).reshape(-1)[0]), value, places=9, msg=name)
            self.assertIn("UTM zone 31N", text(a["projected_crs_name"]))
            self.assertEqual(text(a["crs_wkt"]), text(a["spatial_ref"]))

    def test_lists_and_spheres_claim_no_grid_mapping(self):
        with h5py.File(self.h5, "r") as f:
            for group in ("points", "hemisphere"):
                for name, ds in f[group].items():
                    self.assertNotIn("grid_mapping", ds.attrs,
                                     "/%s/%s: x, y, z of a %s are fixed-axes metres, not map "
                                     "coordinates" % (group, name, text(f[group].attrs["kind"])))

    def test_root_attributes_say_what_the_map_is(self):
        with h5py.File(self.h5, "r") as f:
            a = f.attrs
            self.assertEqual(text(a["observer_frame"]), "moving with the hub")
            self.assertEqual(text(a["noise_terms"]), "loading")
            self.assertEqual(text(a["harmonics"]), "1..10")
            scope = text(a["model_scope"])
            for needle in ("moving with the hub", "not the exposure of fixed ground points",
                           "loading noise only", "1..10", "free field"):
                self.assertIn(needle, scope)
            g = f["ground"].attrs
            self.assertAlmostEqual(float(g["hub_z_m"][0]), 200 * 0.3048, places=9)
            self.assertAlmostEqual(float(g["hub_speed_m_s"][0]), 67.5 * 0.3048, places=9)


def check_rotated_map_coordinates(test, h5, variable, bearing):
    """/ground of a grid with +X at `bearing`: easting, northing of every
    point by the rotation, lon, lat as gdaltransform gives them, and
    `variable` claims the mapping for the 2-D coordinates only."""
    with xr.open_dataset(h5, group="ground") as ds:
        b = np.radians(bearing)
        x, y = np.meshgrid(ds.x.values, ds.y.values)
        np.testing.assert_allclose(ds.easting.values, ORIGIN_E + x * np.sin(b) - y * np.cos(b), atol=1e-6)
        np.testing.assert_allclose(ds.northing.values, ORIGIN_N + x * np.cos(b) + y * np.sin(b), atol=1e-6)
        lon, lat = ds.lon.values.ravel(), ds.lat.values.ravel()
        points = "\n".join("%.6f %.6f" % p for p in zip(ds.easting.values.ravel(), ds.northing.values.ravel()))
    with h5py.File(h5, "r") as f:
        test.assertEqual(text(f["ground"][variable].attrs["grid_mapping"]), "crs: easting northing")
    result = run("gdaltransform", "-s_srs", "EPSG:32631", "-t_srs", "+proj=longlat +datum=WGS84",
                 input=points + "\n")
    test.assertEqual(result.returncode, 0, result.stderr)
    reference = np.array([[float(v) for v in line.split()[:2]] for line in result.stdout.split("\n") if line])
    # 1e-9 deg = 0.1 mm: the same PROJ through another path, to rounding.
    np.testing.assert_allclose(lon, reference[:, 0], atol=1e-9)
    np.testing.assert_allclose(lat, reference[:, 1], atol=1e-9)


class RotatedGridInGdal(unittest.TestCase):
    BEARING = 60.0

    def setUp(self):
        self.h5 = make_case("rotated", self.BEARING, ((-300.0, 300.0), (-200.0, 200.0), 100.0))

    def test_lon_lat_are_geolocation_arrays_and_no_local_geotransform(self):
        info = gdalinfo('NETCDF:"%s":/ground/oaspl' % self.h5)
        geolocation = info["metadata"].get("GEOLOCATION", {})
        self.assertIn("/ground/lon", geolocation.get("X_DATASET", ""), "lon as GDAL's geolocation X")
        self.assertIn("/ground/lat", geolocation.get("Y_DATASET", ""), "lat as GDAL's geolocation Y")
        # No CRS on the local axes: x, y of a rotated grid are not map coordinates.
        self.assertNotIn("coordinateSystem", info)

    def test_lon_lat_and_map_coordinates_of_every_point(self):
        check_rotated_map_coordinates(self, self.h5, "oaspl", self.BEARING)

    def test_gdalwarp_with_the_geolocation_places_the_grid(self):
        out = WORK / "rotated-warped.tif"
        result = run("gdalwarp", "-q", "-overwrite", "-geoloc", "-t_srs", "EPSG:32631", "-tr", "100", "100",
                     'NETCDF:"%s":/ground/oaspl' % self.h5, out)
        self.assertEqual(result.returncode, 0, result.stderr)
        centre = gdalinfo(out)["cornerCoordinates"]["center"]
        # The grid is centred on the fixed-axes origin; a warp snaps its
        # bounding box to whole 100 m pixels: within one pixel.
        self.assertLessEqual(abs(centre[0] - ORIGIN_E), 100.0, centre)
        self.assertLessEqual(abs(centre[1] - ORIGIN_N), 100.0, centre)

    def test_heron_export_still_reads_the_extended_grid_mapping(self):
        tif = WORK / "rotated.tif"
        result = run(HERON, "export", self.h5, "--geotiff", tif)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("EPSG:32631", result.stderr)


def make_flyover(name, bearing):
    """tests/data/flyover/h34-flyover-small.toml (a 17 x 13 grid at 50 m over
    [-400, 400] x [-300, 300] and three points) with +X at `bearing`."""
    text_ = (SOURCE / "tests" / "data" / "flyover" / "h34-flyover-small.toml").read_text()
    return run_once(name, text_.replace("x_axis_bearing = 90.0", "x_axis_bearing = %r" % bearing))


class FlyoverNorthUpMapInGdal(unittest.TestCase):
    """A flyover file's exposure maps carry the snapshot file's map coordinates."""

    def setUp(self):
        self.h5 = make_flyover("flyover-north-up", 90.0)

    def test_gdal_places_sel_a_on_the_grid_extent_in_epsg_32631(self):
        info = gdalinfo('NETCDF:"%s":/ground/sel_a' % self.h5)
        self.assertIn('ID["EPSG",32631]', info["coordinateSystem"]["wkt"],
                      "GDAL must take the CRS from the crs variable's crs_wkt/spatial_ref")
        half = 25.0
        self.assertEqual(info["size"], [17, 13])
        # Pixel edges half a cell outside the points, +X east, +Y north.
        self.assertEqual(info["cornerCoordinates"]["upperLeft"], [ORIGIN_E - 400 - half, ORIGIN_N + 300 + half])
        self.assertEqual(info["cornerCoordinates"]["lowerRight"], [ORIGIN_E + 400 + half, ORIGIN_N - 300 - half])

    def test_gdal_reads_each_points_exposure_at_its_map_position(self):
        # An asymmetric point (the track runs along y = 0): a grid flipped or
        # transposed by the reader would give another point's value.
        with h5py.File(self.h5, "r") as f:
            x, y = f["ground/x"][()], f["ground/y"][()]
            expected = f["ground/sel_a"][int(np.argmin(abs(y + 200))), int(np.argmin(abs(x - 100)))]
        result = run("gdallocationinfo", "-valonly", "-geoloc", 'NETCDF:"%s":/ground/sel_a' % self.h5,
                     ORIGIN_E + 100, ORIGIN_N - 200)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertAlmostEqual(float(result.stdout.split()[0]), float(expected), places=9,
                               msg="sel_a at (x 100, y -200) read by GDAL at its easting, northing")

    def test_dimensions_are_map_coordinates_and_the_crs_is_cf(self):
        with xr.open_dataset(self.h5, group="ground") as ds:
            self.assertEqual(ds.sel_a.dims, ("northing", "easting"))
            np.testing.assert_array_equal(ds.easting.values, ORIGIN_E + ds.x.values)
            np.testing.assert_array_equal(ds.northing.values, ORIGIN_N + ds.y.values)
        with h5py.File(self.h5, "r") as f:
            for name in ("sel_a", "sel_z", "lasmax", "lafmax", "t_lasmax", "duration_10db"):
                self.assertEqual(text(f["ground"][name].attrs["grid_mapping"]), "crs", name)
                self.assertEqual(text(f["ground"][name].attrs["coordinates"]), "x y", name)
            self.assertEqual(text(f["ground/crs"].attrs["grid_mapping_name"]), "transverse_mercator")
            for name, ds in f["points"].items():
                self.assertNotIn("grid_mapping", ds.attrs, "/points/%s: a list's x, y, z are fixed-axes metres" % name)

    def test_heron_export_agrees_with_gdal(self):
        tif = WORK / "flyover-north-up.tif"
        result = run(HERON, "export", self.h5, "--level", "sel_a", "--geotiff", tif)
        self.assertEqual(result.returncode, 0, result.stderr)
        got = gdalinfo('NETCDF:"%s":/ground/sel_a' % self.h5)["cornerCoordinates"]
        want = gdalinfo(tif)["cornerCoordinates"]
        for corner in ("upperLeft", "lowerRight"):
            for g, w in zip(got[corner], want[corner]):
                self.assertLessEqual(abs(g - w), 25.0, "%s: GDAL %s, heron export %s" % (corner, got, want))


class FlyoverRotatedMapInGdal(unittest.TestCase):
    BEARING = 60.0

    def setUp(self):
        self.h5 = make_flyover("flyover-rotated", self.BEARING)

    def test_lon_lat_are_geolocation_arrays_of_every_point(self):
        info = gdalinfo('NETCDF:"%s":/ground/sel_a' % self.h5)
        geolocation = info["metadata"].get("GEOLOCATION", {})
        self.assertIn("/ground/lon", geolocation.get("X_DATASET", ""), "lon as GDAL's geolocation X")
        self.assertIn("/ground/lat", geolocation.get("Y_DATASET", ""), "lat as GDAL's geolocation Y")
        check_rotated_map_coordinates(self, self.h5, "sel_a", self.BEARING)


class ExportNodataHarmonicAndBands(unittest.TestCase):
    def setUp(self):
        self.h5 = make_case("north-up")

    def test_oaspl_band_has_nodata_minus_9999_and_no_harmonic(self):
        tif = WORK / "oaspl.tif"
        self.assertEqual(run(HERON, "export", self.h5, "--geotiff", tif).returncode, 0)
        band = gdalinfo(tif)["bands"][0]
        self.assertEqual(band["noDataValue"], -9999.0)
        self.assertNotIn("harmonic", band.get("metadata", {}).get("", {}), "OASPL sums every harmonic")
        tif2 = WORK / "spl2.tif"
        result = run(HERON, "export", self.h5, "--geotiff", tif2, "--level", "spl", "--harmonic", "2")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(gdalinfo(tif2)["bands"][0]["metadata"][""]["harmonic"], "2")

    def test_band_areas_sum_to_the_grid_and_match_pixel_counts(self):
        levels = [60.0, 70.0, 80.0]
        bands, tif = WORK / "bands.geojson", WORK / "bands.tif"
        result = run(HERON, "export", self.h5, "--bands", bands, "--geotiff", tif,
                     "--levels", ",".join("%g" % v for v in levels))
        self.assertEqual(result.returncode, 0, result.stderr)
        rows = re.findall(r"^  (\S+)\.\.(\S+) dB: (\S+) km\^2 \(at or above \S+ dB: (\S+) km\^2\)$",
                          result.stderr, re.M)
        self.assertEqual(len(rows), len(levels) + 1, result.stderr)
        areas = np.array([float(r[2]) for r in rows]) * 1e6
        cell = STEP * STEP
        # The bands tile the raster: pixel edges half a cell outside the points.
        self.assertAlmostEqual(areas.sum() / (NX * NY * cell), 1.0, places=3)
        self.assertAlmostEqual(float(rows[0][3]) * 1e6 / (NX * NY * cell), 1.0, places=3)
        features = json.loads(bands.read_text())["features"]
        lows = sorted({f["properties"]["level_min_db"] for f in features})
        self.assertEqual(lows[1:], levels, "bands between the requested levels")
        # Pixel counting: a band's area differs from its pixels' area by at
        # most the cells on its boundary (the contour runs between centres).
        pixels = np.asarray(xr.open_dataset(self.h5, group="ground").oaspl.values)
        edges = [-np.inf] + levels + [np.inf]
        for i, area in enumerate(areas):
            inside = (pixels >= edges[i]) & (pixels < edges[i + 1])
            boundary = inside.copy()
            boundary[1:, :] ^= inside[:-1, :]
            boundary[:, 1:] |= inside[:, 1:] ^ inside[:, :-1]
            counted = inside.sum() * cell
            self.assertLessEqual(abs(area - counted), (boundary.sum() + 1) * cell,
                                 "band %s..%s: %g m^2 from the polygons, %g m^2 from %d pixels"
                                 % (rows[i][0], rows[i][1], area, counted, inside.sum()))


def geojson_rings(path):
    """Each line string or polygon ring of a GeoJSON file as an (n, 2) array,
    with whether it is a polygon's exterior (None for a line)."""
    rings = []
    for feature in json.loads(pathlib.Path(path).read_text())["features"]:
        geometry = feature["geometry"]
        kind, coordinates = geometry["type"], geometry["coordinates"]
        if kind == "LineString":
            rings.append((np.array(coordinates, dtype=float), None))
        elif kind == "MultiLineString":
            rings.extend((np.array(line, dtype=float), None) for line in coordinates)
        else:
            polygons = [coordinates] if kind == "Polygon" else coordinates
            for polygon in polygons:
                rings.extend((np.array(ring, dtype=float), i == 0) for i, ring in enumerate(polygon))
    return rings


def shoelace(ring):
    """Twice the signed area: positive for a counterclockwise ring."""
    x, y = ring[:, 0], ring[:, 1]
    return float(np.sum(x[:-1] * y[1:] - x[1:] * y[:-1]))


class ExportGeoJsonForWebMaps(unittest.TestCase):
    """--geojson rfc7946: WGS 84 longitude, latitude, right-hand-rule
    polygons, no crs member; the reference is the default (projected)
    export of the same levels transformed by gdaltransform (PROJ as a user
    runs it)."""

    LEVELS = "60,70,80"

    def setUp(self):
        self.h5 = make_case("north-up")

    def export(self, option, name, *extra):
        out = WORK / name
        result = run(HERON, "export", self.h5, option, out, "--levels", self.LEVELS, *extra)
        self.assertEqual(result.returncode, 0, result.stderr)
        return out, result.stderr

    def check(self, option):
        projected, _ = self.export(option, "map%s.geojson" % option)
        web, summary = self.export(option, "web%s.geojson" % option, "--geojson", "rfc7946")
        self.assertIn("RFC 7946", summary)
        document = json.loads(web.read_text())
        self.assertNotIn("crs", document, "RFC 7946 section 4: no crs member")
        self.assertIn("crs", json.loads(projected.read_text()), "the default keeps the 2008 crs member")
        map_rings, web_rings = geojson_rings(projected), geojson_rings(web)
        self.assertTrue(map_rings)
        self.assertEqual(len(map_rings), len(web_rings))
        points = np.concatenate([ring for ring, _ in map_rings])
        result = run("gdaltransform", "-s_srs", "EPSG:32631", "-t_srs", "+proj=longlat +datum=WGS84",
                     input="\n".join("%.3f %.3f" % tuple(p) for p in points) + "\n")
        self.assertEqual(result.returncode, 0, result.stderr)
        reference = np.array([[float(v) for v in line.split()[:2]] for line in result.stdout.split("\n") if line])
        self.assertEqual(len(reference), len(points))
        start = 0
        for (map_ring, _), (web_ring, exterior) in zip(map_rings, web_rings):
            expected = reference[start:start + len(map_ring)]
            start += len(map_ring)
            self.assertEqual(len(web_ring), len(map_ring))
            # Within the lon/lat ranges, and near the georeference (UTM 31N, 3 deg E).
            self.assertTrue(np.all(np.abs(web_ring[:, 0]) <= 180) and np.all(np.abs(web_ring[:, 1]) <= 90))
            np.testing.assert_allclose(web_ring[:, 0], 2.3, atol=0.1)
            np.testing.assert_allclose(web_ring[:, 1], 48.85, atol=0.1)
            # 7 decimals (11 mm or less), and a rewound ring is the map's backwards.
            same = np.abs(web_ring - expected).max() <= 1e-7
            if not same and exterior is not None:
                same = np.abs(web_ring[::-1] - expected).max() <= 1e-7
            self.assertTrue(same, "ring from %s: %s, PROJ gives %s" % (map_ring[0], web_ring[0], expected[0]))
            np.testing.assert_allclose(web_ring * 1e7, np.round(web_ring * 1e7), atol=1e-3)
            if exterior is not None:
                area = shoelace(web_ring)
                if exterior:
                    self.assertGreater(area, 0.0, "RFC 7946 section 3.1.6: exterior rings counterclockwise")
                else:
                    self.assertLess(area, 0.0, "RFC 7946 section 3.1.6: holes clockwise")
        return web_rings

    def test_contour_lines_in_longitude_latitude(self):
        self.check("--contours")

    def test_bands_in_longitude_latitude_wound_by_the_right_hand_rule(self):
        rings = self.check("--bands")
        self.assertTrue(any(exterior is False for _, exterior in rings), "some band has a hole")

    def test_ogr_reads_wgs_84(self):
        web, _ = self.export("--bands", "ogr.geojson", "--geojson", "rfc7946")
        result = run("ogrinfo", "-ro", "-so", "-al", web)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("WGS 84", result.stdout)
        self.assertNotIn("UTM", result.stdout)

    def test_a_file_without_georeference_is_refused(self):
        case = re.sub(r"^\[georeference\]\n(?:[^\[\n].*\n|\n)*", "",
                      (SOURCE / "configs" / "h34-footprint.toml").read_text(), flags=re.M)
        self.assertNotIn("epsg", case)
        h5 = run_once("no-georeference", case.replace("spacing = 10.0", "spacing = 250.0"))
        out = WORK / "refused.geojson"
        result = run(HERON, "export", h5, "--contours", out, "--levels", self.LEVELS, "--geojson", "rfc7946")
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn("--geojson rfc7946", result.stderr)
        self.assertIn("no georeference", result.stderr)
        self.assertFalse(out.exists())
        # Without a contour or band output the option is a mistake too.
        result = run(HERON, "export", self.h5, "--geotiff", WORK / "refused.tif", "--geojson", "rfc7946")
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn("--geojson", result.stderr)
        self.assertFalse((WORK / "refused.tif").exists())


class PlotSaysWhatTheMapIs(unittest.TestCase):
    def setUp(self):
        self.h5 = make_case("north-up")
        rc = WORK / "mplrc"
        rc.mkdir(exist_ok=True)
        (rc / "matplotlibrc").write_text("svg.fonttype: none\n")  # text stays text in the SVG
        self.env = dict(os.environ, MATPLOTLIBRC=str(rc))

    def plot(self, *extra, out="map.svg"):
        target = WORK / out
        result = run(PYTHON, SOURCE / "tools" / "plot_footprint.py", self.h5, *extra, "-o", target, env=self.env)
        self.assertEqual(result.returncode, 0, result.stderr)
        return target.read_text()

    def test_scope_flight_and_no_internal_path_on_the_figure(self):
        svg = self.plot()
        self.assertNotIn("/ground/oaspl", svg, "the title must not show the HDF5 path")
        for needle in ("moving with the hub", "loading noise only", "1..10", "free field",
                       "60.96 m above the grid", "40 kt"):
            self.assertIn(needle, svg)

    def test_default_range_is_the_60_db_below_the_maximum(self):
        spec = __import__("importlib.util").util.spec_from_file_location("plot", SOURCE / "tools" / "plot_footprint.py")
        plot = __import__("importlib.util").util.module_from_spec(spec)
        spec.loader.exec_module(plot)
        Args = type("Args", (), {"levels": None, "vmin": None, "vmax": None})
        levels = plot.colour_levels(Args(), -222.0, 92.7)
        self.assertGreaterEqual(levels[0], 92.7 - 60.0 - 10.0, "a round-off minimum must not stretch the scale")
        self.assertLessEqual(levels[0], 92.7 - 60.0)
        self.assertGreaterEqual(levels[-1], 92.7)
        args = Args()
        args.vmin, args.vmax = 40.0, 90.0
        levels = plot.colour_levels(args, -222.0, 92.7)
        self.assertEqual((levels[0], levels[-1]), (40.0, 90.0))
        args.levels = "50,60,70"
        np.testing.assert_array_equal(plot.colour_levels(args, 0.0, 100.0), [50.0, 60.0, 70.0])
        self.plot("--vmin", "40", "--vmax", "90", out="range.svg")
        self.plot("--levels", "50,60,70,80,90", out="levels.svg")

    def test_missing_module_is_named_with_its_debian_package(self):
        # -S: no site directories, so Debian's numpy is not importable.
        result = run(PYTHON, "-S", SOURCE / "tools" / "plot_footprint.py", self.h5, "-o", WORK / "never.png")
        self.assertEqual(result.returncode, 3, result.stderr)
        self.assertIn("numpy", result.stderr)
        self.assertIn("python3-numpy", result.stderr)
        self.assertIn("/usr/bin/python3", result.stderr)


class RunExampleFromAnyDirectory(unittest.TestCase):
    def test_relative_case_writes_beside_the_caller_with_a_map(self):
        caller = WORK / "caller"
        (caller / "cases").mkdir(parents=True, exist_ok=True)
        case = make_case("north-up")
        (caller / "cases" / "mine.toml").write_text((WORK / "north-up.toml").read_text())
        del case
        env = dict(os.environ, HERON=str(HERON))
        result = run("bash", SOURCE / "tools" / "run-example.sh", "cases/mine.toml", cwd=caller, env=env)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        for name in ("mine.h5", "mine.csv", "mine.png"):
            self.assertTrue((caller / name).is_file(), "%s beside the caller; found %s"
                            % (name, sorted(p.name for p in caller.iterdir())))
        self.assertFalse((SOURCE / "mine.h5").exists(), "nothing written into the repository")
        missing = run("bash", SOURCE / "tools" / "run-example.sh", "cases/none.toml", cwd=caller, env=env)
        self.assertEqual(missing.returncode, 2)
        self.assertIn("cases/none.toml", missing.stderr)


def main():
    global HERON, SOURCE, WORK
    HERON, SOURCE, WORK = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve(), \
        pathlib.Path(sys.argv[3]).resolve()
    WORK.mkdir(parents=True, exist_ok=True)
    for stale in WORK.glob("*.h5"):
        stale.unlink()
    program = unittest.main(argv=[sys.argv[0]] + sys.argv[4:], exit=False)
    sys.exit(0 if program.result.wasSuccessful() else 1)


if __name__ == "__main__":
    main()
