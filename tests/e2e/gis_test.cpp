// heron export through GDAL: GeoTIFF (CRS, geotransform, pixel values,
// nodata) and GeoJSON contours, read back with GDAL/OGR; the georeference
// helpers; the export command line; bad requests leave no file.
//
// The input is tests/e2e/make_footprint_fixture.py's small file (written with
// h5py to docs/OUTPUT-FORMAT.md), generated per test into the build tree, so
// these tests do not depend on heron's own HDF5 writer.

#include <gdal.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "heron/base/error.hpp"
#include "heron/export/export.hpp"
#include "cli/export_cli.hpp"
#include "heron/case/georeference.hpp"
#include "case/gis_module.hpp"
#include "case/utm_crs.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kFixtureScript =
    fs::path(HERON_SOURCE_DIR) / "tests" / "e2e" / "make_footprint_fixture.py";
// The fixture's georeference (make_footprint_fixture.py).
constexpr double kFalseEasting = 448262.0, kFalseNorthing = 5411932.0;

std::string Quote(const fs::path& path) {
  std::string quoted = "'";
  for (char c : path.string()) quoted += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// Reads a whole 2-D dataset, or plane `plane` of a 3-D one, as (y, x).
std::vector<double> ReadH5(const fs::path& file, const std::string& name, int plane = -1) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  hsize_t dims[3] = {0, 0, 0};
  const int rank = H5Sget_simple_extent_dims(space, dims, nullptr);
  std::vector<double> values;
  if (plane < 0) {
    hsize_t n = 1;
    for (int i = 0; i < rank; ++i) n *= dims[i];
    values.resize(n);
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  } else {
    const hsize_t start[3] = {static_cast<hsize_t>(plane), 0, 0};
    const hsize_t count[3] = {1, dims[1], dims[2]};
    H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr);
    const hid_t memory = H5Screate_simple(2, count + 1, nullptr);
    values.resize(dims[1] * dims[2]);
    H5Dread(d, H5T_NATIVE_DOUBLE, memory, space, H5P_DEFAULT, values.data());
    H5Sclose(memory);
  }
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  return values;
}

struct Tiff {
  int columns = 0, rows = 0;
  double gt[6] = {};
  std::vector<double> pixels;  // rows x columns
  int has_nodata = 0;
  double nodata = 0;
  std::string units, description, authority_name, authority_code, level_metadata;
  bool has_crs = false;
  // Map (or fixed-axes) coordinates of the centre of pixel (col, row).
  void Centre(int col, int row, double& e, double& n) const {
    e = gt[0] + (col + 0.5) * gt[1] + (row + 0.5) * gt[2];
    n = gt[3] + (col + 0.5) * gt[4] + (row + 0.5) * gt[5];
  }
};

Tiff ReadTiff(const fs::path& path) {
  Tiff tiff;
  GDALDatasetH ds = GDALOpen(path.c_str(), GA_ReadOnly);
  EXPECT_NE(ds, nullptr) << path;
  if (ds == nullptr) return tiff;
  tiff.columns = GDALGetRasterXSize(ds);
  tiff.rows = GDALGetRasterYSize(ds);
  GDALGetGeoTransform(ds, tiff.gt);
  OGRSpatialReferenceH srs = GDALGetSpatialRef(ds);
  tiff.has_crs = srs != nullptr;
  if (srs != nullptr) {
    const char* name = OSRGetAuthorityName(srs, nullptr);
    const char* code = OSRGetAuthorityCode(srs, nullptr);
    tiff.authority_name = name != nullptr ? name : "";
    tiff.authority_code = code != nullptr ? code : "";
  }
  GDALRasterBandH band = GDALGetRasterBand(ds, 1);
  tiff.nodata = GDALGetRasterNoDataValue(band, &tiff.has_nodata);
  tiff.units = GDALGetRasterUnitType(band);
  tiff.description = GDALGetDescription(band);
  const char* level = GDALGetMetadataItem(band, "level", nullptr);
  tiff.level_metadata = level != nullptr ? level : "";
  tiff.pixels.resize(static_cast<std::size_t>(tiff.columns) * tiff.rows);
  EXPECT_EQ(GDALRasterIO(band, GF_Read, 0, 0, tiff.columns, tiff.rows, tiff.pixels.data(),
                         tiff.columns, tiff.rows, GDT_Float64, 0, 0),
            CE_None);
  GDALClose(ds);
  return tiff;
}

struct Contours {
  std::size_t features = 0;
  std::set<double> levels;
  std::string authority_code;
  double min_x = 1e300, max_x = -1e300, min_y = 1e300, max_y = -1e300;
};

Contours ReadContours(const fs::path& path) {
  Contours out;
  GDALDatasetH ds = GDALOpenEx(path.c_str(), GDAL_OF_VECTOR, nullptr, nullptr, nullptr);
  EXPECT_NE(ds, nullptr) << path;
  if (ds == nullptr) return out;
  OGRLayerH layer = GDALDatasetGetLayer(ds, 0);
  OGRSpatialReferenceH srs = OGR_L_GetSpatialRef(layer);
  if (srs != nullptr && OSRGetAuthorityCode(srs, nullptr) != nullptr) {
    out.authority_code = OSRGetAuthorityCode(srs, nullptr);
  }
  const int field = OGR_FD_GetFieldIndex(OGR_L_GetLayerDefn(layer), "level_db");
  EXPECT_GE(field, 0) << "no level_db attribute";
  OGR_L_ResetReading(layer);
  while (OGRFeatureH feature = OGR_L_GetNextFeature(layer)) {
    ++out.features;
    if (field >= 0) out.levels.insert(OGR_F_GetFieldAsDouble(feature, field));
    OGREnvelope box;
    OGR_G_GetEnvelope(OGR_F_GetGeometryRef(feature), &box);
    out.min_x = std::min(out.min_x, box.MinX);
    out.max_x = std::max(out.max_x, box.MaxX);
    out.min_y = std::min(out.min_y, box.MinY);
    out.max_y = std::max(out.max_y, box.MaxY);
    OGR_F_Destroy(feature);
  }
  GDALClose(ds);
  return out;
}

class Gis : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { GDALAllRegister(); }
  void SetUp() override {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace_if(
        name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
    dir_ = fs::current_path() / "gis_test_work" / (name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  // Writes the fixture (with or without a georeference) and returns its path.
  fs::path Fixture(bool georeferenced = true) {
    const fs::path out = dir_ / (georeferenced ? "footprint-small.h5" : "footprint-local.h5");
    const std::string command = "/usr/bin/python3 " + Quote(kFixtureScript) + " " + Quote(out) +
                                (georeferenced ? "" : " --no-georeference");
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return out;
  }
  heron::ExportOptions Options(const fs::path& input) const {
    heron::ExportOptions options;
    options.input_h5 = input.string();
    return options;
  }
  // Every file in the work directory other than the fixtures.
  std::vector<std::string> Outputs() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("footprint-", 0) != 0) names.push_back(name);
    }
    return names;
  }
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
};

// Expects RunExport to throw E with every `needle` in its message.
template <typename E>
void ExpectRejected(const heron::ExportOptions& options, const std::vector<std::string>& needles) {
  try {
    heron::RunExport(options);
    ADD_FAILURE() << "no exception";
  } catch (const E& e) {
    const std::string message = e.what();
    for (const auto& needle : needles) {
      EXPECT_NE(message.find(needle), std::string::npos) << message << "\nlacks: " << needle;
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

// --- GeoTIFF ---------------------------------------------------------------

TEST_F(Gis, GeoTiffHasCrsGeotransformUnitsNodataAndTheValues) {
  const fs::path input = Fixture();
  heron::ExportOptions options = Options(input);
  options.level = "oaspl";
  options.geotiff_path = (dir() / "oaspl.tif").string();
  const heron::ExportSummary summary = heron::RunExport(options);
  EXPECT_EQ(summary.variable, "/ground/oaspl");  // the first grid set, the total
  EXPECT_EQ(summary.epsg, 32631);
  EXPECT_TRUE(summary.warnings.empty());

  const Tiff tiff = ReadTiff(options.geotiff_path);
  ASSERT_EQ(tiff.columns, 21);
  ASSERT_EQ(tiff.rows, 13);
  EXPECT_TRUE(tiff.has_crs);
  EXPECT_EQ(tiff.authority_name, "EPSG");
  EXPECT_EQ(tiff.authority_code, "32631");
  // x = -200..200 step 20, y = -120..120 step 20 (increasing: rows flipped),
  // origin at the false easting/northing; edges half a pixel out.
  EXPECT_DOUBLE_EQ(tiff.gt[0], kFalseEasting - 200.0 - 10.0);
  EXPECT_DOUBLE_EQ(tiff.gt[1], 20.0);
  EXPECT_EQ(tiff.gt[2], 0.0);
  EXPECT_DOUBLE_EQ(tiff.gt[3], kFalseNorthing + 120.0 + 10.0);
  EXPECT_EQ(tiff.gt[4], 0.0);
  EXPECT_DOUBLE_EQ(tiff.gt[5], -20.0);
  EXPECT_EQ(tiff.has_nodata, 1);
  EXPECT_EQ(tiff.nodata, -9999.0) << "nodata: -9999, which GIS tools read exactly (not netCDF's 9.97e36)";
  EXPECT_EQ(tiff.units, "dB");
  EXPECT_EQ(tiff.level_metadata, "oaspl");
  EXPECT_NE(tiff.description.find("overall sound pressure level"), std::string::npos);

  // Pixel (col, row) holds oaspl[y index 12 - row, x index col].
  const std::vector<double> oaspl = ReadH5(input, "/ground/oaspl");
  for (int row = 0; row < 13; ++row) {
    for (int col = 0; col < 21; ++col) {
      const double stored = oaspl[(12 - row) * 21 + col];
      // The HDF5 _FillValue (no level) becomes the GeoTIFF's nodata.
      ASSERT_EQ(tiff.pixels[row * 21 + col], stored == 9.969209968386869e36 ? -9999.0 : stored)
          << col << "," << row;
    }
  }
  // (x, y) = (-200, -120), the fixture's undefined point: bottom-left, nodata.
  EXPECT_EQ(tiff.pixels[12 * 21 + 0], -9999.0);
  // x = 0, y = 0 (index 10, 6) sits at the false origin.
  double e = 0, n = 0;
  tiff.Centre(10, 6, e, n);
  EXPECT_DOUBLE_EQ(e, kFalseEasting);
  EXPECT_DOUBLE_EQ(n, kFalseNorthing);
  EXPECT_EQ(tiff.pixels[6 * 21 + 10], oaspl[6 * 21 + 10]);
  EXPECT_EQ(Outputs(), std::vector<std::string>{"oaspl.tif"});  // no temp or .aux.xml files
}

TEST_F(Gis, HarmonicSliceOfASourceInDbA) {
  const fs::path input = Fixture();
  heron::ExportOptions options = Options(input);
  options.level = "spl";
  options.harmonic = 2;
  options.source = "rotor2";
  options.geotiff_path = (dir() / "spl.tif").string();
  EXPECT_EQ(heron::RunExport(options).variable, "/ground/spl_rotor2");
  const Tiff tiff = ReadTiff(options.geotiff_path);
  const std::vector<double> spl = ReadH5(input, "/ground/spl_rotor2", 1);  // k = 2
  ASSERT_EQ(tiff.pixels.size(), spl.size());
  EXPECT_EQ(tiff.pixels[3 * 21 + 5], spl[(12 - 3) * 21 + 5]);
  EXPECT_EQ(tiff.units, "dB");

  heron::ExportOptions dba = Options(input);
  dba.level = "dba";
  dba.source = "rotor1";
  dba.geotiff_path = (dir() / "dba.tif").string();
  heron::RunExport(dba);
  const Tiff a = ReadTiff(dba.geotiff_path);
  EXPECT_EQ(a.units, "dB(A)");
  EXPECT_EQ(a.pixels[0], ReadH5(input, "/ground/dba_rotor1")[12 * 21]);
}

TEST_F(Gis, RotatedGeoreferenceGoesIntoTheRotationTerms) {
  const fs::path input = Fixture();
  heron::ExportOptions options = Options(input);
  options.set = "ground_rotated";  // bearing 30; x = 0..150 step 50, y = 100..-100 step -50
  options.geotiff_path = (dir() / "rotated.tif").string();
  heron::RunExport(options);
  const Tiff tiff = ReadTiff(options.geotiff_path);
  ASSERT_EQ(tiff.columns, 4);
  ASSERT_EQ(tiff.rows, 5);
  const double s = 0.5, c = std::sqrt(3.0) / 2.0;  // sin, cos 30 degrees
  // +X = (s, c) in (E, N), +Y = (-c, s); y decreases, so rows are not flipped.
  EXPECT_NEAR(tiff.gt[1], 50.0 * s, 1e-9);
  EXPECT_NEAR(tiff.gt[4], 50.0 * c, 1e-9);
  EXPECT_NEAR(tiff.gt[2], 50.0 * c, 1e-9);
  EXPECT_NEAR(tiff.gt[5], -50.0 * s, 1e-9);
  // Every pixel centre lands on the file's own easting/northing of its point,
  // and holds that point's value.
  const std::vector<double> easting = ReadH5(input, "/ground_rotated/easting");
  const std::vector<double> northing = ReadH5(input, "/ground_rotated/northing");
  const std::vector<double> oaspl = ReadH5(input, "/ground_rotated/oaspl");
  for (int row = 0; row < 5; ++row) {
    for (int col = 0; col < 4; ++col) {
      double e = 0, n = 0;
      tiff.Centre(col, row, e, n);
      EXPECT_NEAR(e, easting[row * 4 + col], 1e-6);
      EXPECT_NEAR(n, northing[row * 4 + col], 1e-6);
      EXPECT_EQ(tiff.pixels[row * 4 + col], oaspl[row * 4 + col]);
    }
  }
}

TEST_F(Gis, WithoutGeoreferenceNoCrsAWarningAndMetres) {
  const fs::path input = Fixture(false);
  heron::ExportOptions options = Options(input);
  options.geotiff_path = (dir() / "local.tif").string();
  const heron::ExportSummary summary = heron::RunExport(options);
  ASSERT_EQ(summary.warnings.size(), 1u);
  EXPECT_NE(summary.warnings[0].find("no georeference"), std::string::npos);
  EXPECT_EQ(summary.epsg, 0);
  const Tiff tiff = ReadTiff(options.geotiff_path);
  EXPECT_FALSE(tiff.has_crs);
  EXPECT_DOUBLE_EQ(tiff.gt[0], -210.0);
  EXPECT_DOUBLE_EQ(tiff.gt[1], 20.0);
  EXPECT_DOUBLE_EQ(tiff.gt[3], 130.0);
  EXPECT_DOUBLE_EQ(tiff.gt[5], -20.0);
}

// --- GeoJSON contours -------------------------------------------------------

TEST_F(Gis, ContoursCarryTheRequestedLevelsInMapCoordinates) {
  const fs::path input = Fixture();
  heron::ExportOptions options = Options(input);
  options.contours_path = (dir() / "oaspl.geojson").string();
  options.contour_levels = {65.0, 70.0, 75.0, 80.0};
  const heron::ExportSummary summary = heron::RunExport(options);
  const Contours contours = ReadContours(options.contours_path);
  EXPECT_GT(contours.features, 0u);
  EXPECT_EQ(summary.contour_lines, contours.features);
  for (double level : contours.levels) {
    EXPECT_TRUE(std::find(options.contour_levels.begin(), options.contour_levels.end(), level) !=
                options.contour_levels.end())
        << level;
  }
  EXPECT_TRUE(contours.levels.count(75.0) == 1);  // the field spans 75 dB
  EXPECT_EQ(contours.authority_code, "32631");
  // Inside the raster's extent, in UTM metres.
  EXPECT_GE(contours.min_x, kFalseEasting - 210.0 - 1e-6);
  EXPECT_LE(contours.max_x, kFalseEasting + 210.0 + 1e-6);
  EXPECT_GE(contours.min_y, kFalseNorthing - 130.0 - 1e-6);
  EXPECT_LE(contours.max_y, kFalseNorthing + 130.0 + 1e-6);
  EXPECT_EQ(Outputs(), std::vector<std::string>{"oaspl.geojson"});
}

TEST_F(Gis, GeoTiffAndContoursTogether) {
  const fs::path input = Fixture();
  heron::ExportOptions options = Options(input);
  options.geotiff_path = (dir() / "both.tif").string();
  options.contours_path = (dir() / "both.geojson").string();
  options.contour_levels = {70.0, 75.0};
  heron::RunExport(options);
  EXPECT_TRUE(fs::exists(options.geotiff_path));
  EXPECT_GT(ReadContours(options.contours_path).features, 0u);
}

// --- RFC 7946 GeoJSON --------------------------------------------------------

// The vertices of every feature of a GeoJSON file, one list per line string
// or polygon ring, with whether the ring is a polygon's exterior.
struct Ring {
  std::vector<std::pair<double, double>> points;
  bool exterior = false;
};

void CollectRings(OGRGeometryH geometry, std::vector<Ring>& rings) {
  const OGRwkbGeometryType type = wkbFlatten(OGR_G_GetGeometryType(geometry));
  if (type == wkbLineString || type == wkbLinearRing) {
    Ring ring;
    for (int i = 0; i < OGR_G_GetPointCount(geometry); ++i) {
      ring.points.emplace_back(OGR_G_GetX(geometry, i), OGR_G_GetY(geometry, i));
    }
    rings.push_back(std::move(ring));
  } else if (type == wkbPolygon) {
    for (int i = 0; i < OGR_G_GetGeometryCount(geometry); ++i) {
      CollectRings(OGR_G_GetGeometryRef(geometry, i), rings);
      rings.back().exterior = i == 0;
    }
  } else {
    ASSERT_TRUE(type == wkbMultiPolygon || type == wkbMultiLineString) << OGRGeometryTypeToName(type);
    for (int i = 0; i < OGR_G_GetGeometryCount(geometry); ++i) CollectRings(OGR_G_GetGeometryRef(geometry, i), rings);
  }
}

std::vector<Ring> ReadRings(const fs::path& path) {
  std::vector<Ring> rings;
  GDALDatasetH ds = GDALOpenEx(path.c_str(), GDAL_OF_VECTOR, nullptr, nullptr, nullptr);
  EXPECT_NE(ds, nullptr) << path;
  if (ds == nullptr) return rings;
  OGRLayerH layer = GDALDatasetGetLayer(ds, 0);
  OGR_L_ResetReading(layer);
  while (OGRFeatureH feature = OGR_L_GetNextFeature(layer)) {
    if (OGRGeometryH geometry = OGR_F_GetGeometryRef(feature)) CollectRings(geometry, rings);
    OGR_F_Destroy(feature);
  }
  GDALClose(ds);
  return rings;
}

// Twice the signed area (shoelace): positive for a counterclockwise ring.
double SignedArea2(const Ring& ring) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < ring.points.size(); ++i) {
    sum += ring.points[i].first * ring.points[i + 1].second - ring.points[i + 1].first * ring.points[i].second;
  }
  return sum;
}

std::string FileText(const fs::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  EXPECT_NE(f, nullptr) << path;
  std::string text;
  if (f == nullptr) return text;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
  std::fclose(f);
  return text;
}

TEST_F(Gis, Rfc7946GeoJsonIsLongitudeLatitudeWoundByTheRightHandRuleWithoutCrs) {
  const fs::path input = Fixture();
  for (const bool bands : {false, true}) {
    SCOPED_TRACE(bands ? "--bands" : "--contours");
    heron::ExportOptions projected = Options(input);
    projected.contour_levels = {65.0, 70.0, 75.0, 80.0};
    heron::ExportOptions rfc = projected;
    rfc.geojson_rfc7946 = true;
    std::string& projected_path = bands ? projected.bands_path : projected.contours_path;
    std::string& rfc_path = bands ? rfc.bands_path : rfc.contours_path;
    projected_path = (dir() / (bands ? "bands-map.geojson" : "contours-map.geojson")).string();
    rfc_path = (dir() / (bands ? "bands-web.geojson" : "contours-web.geojson")).string();
    const heron::ExportSummary map_summary = heron::RunExport(projected);
    const heron::ExportSummary web_summary = heron::RunExport(rfc);
    EXPECT_NE(web_summary.BriefReport().find("RFC 7946"), std::string::npos) << web_summary.BriefReport();
    EXPECT_EQ(map_summary.BriefReport().find("RFC 7946"), std::string::npos) << map_summary.BriefReport();
    EXPECT_EQ(map_summary.contour_lines, web_summary.contour_lines);
    // Band areas stay the map's square metres.
    ASSERT_EQ(map_summary.bands.size(), web_summary.bands.size());
    for (std::size_t i = 0; i < map_summary.bands.size(); ++i) {
      EXPECT_NEAR(web_summary.bands[i].area_m2, map_summary.bands[i].area_m2, 1e-6 * map_summary.bands[i].area_m2);
    }

    const std::string text = FileText(rfc_path);
    EXPECT_EQ(text.find("\"crs\""), std::string::npos) << "RFC 7946 has no crs member";
    EXPECT_NE(FileText(projected_path).find("\"crs\""), std::string::npos) << "the default keeps its crs member";

    // Every vertex is its map point's longitude, latitude, transformed
    // through the module's map_to_lon_lat, to the file's 7 decimals.
    const std::vector<Ring> map_rings = ReadRings(projected_path);
    const std::vector<Ring> web_rings = ReadRings(rfc_path);
    ASSERT_FALSE(map_rings.empty());
    ASSERT_EQ(map_rings.size(), web_rings.size());
    std::size_t exteriors = 0, interiors = 0;
    for (std::size_t r = 0; r < map_rings.size(); ++r) {
      const Ring& map = map_rings[r];
      const Ring& web = web_rings[r];
      ASSERT_EQ(map.points.size(), web.points.size()) << "ring " << r;
      std::vector<heron::MapPoint> points;
      for (const auto& [e, n] : map.points) points.push_back({e, n});
      const std::vector<double> lon_lat = heron::MapToLonLat(32631, points);
      // A ring the writer rewound is the map's ring backwards.
      const auto matches = [&](bool reversed) {
        const std::size_t n = web.points.size();
        for (std::size_t i = 0; i < n; ++i) {
          const auto& [lon, lat] = web.points[reversed ? n - 1 - i : i];
          if (std::abs(lon - lon_lat[2 * i]) > 1e-7 || std::abs(lat - lon_lat[2 * i + 1]) > 1e-7) return false;
        }
        return true;
      };
      EXPECT_TRUE(matches(false) || (bands && matches(true))) << "ring " << r << " starts at (" << web.points[0].first
                                                              << ", " << web.points[0].second << ")";
      for (const auto& [lon, lat] : web.points) {
        ASSERT_GE(lon, -180.0);
        ASSERT_LE(lon, 180.0);
        ASSERT_GE(lat, -90.0);
        ASSERT_LE(lat, 90.0);
        // 7 decimals at most.
        EXPECT_NEAR(lon * 1e7, std::round(lon * 1e7), 1e-3);
        EXPECT_NEAR(lat * 1e7, std::round(lat * 1e7), 1e-3);
      }
      if (bands) {
        // RFC 7946 section 3.1.6: exteriors counterclockwise, holes clockwise.
        if (web.exterior) {
          ++exteriors;
          EXPECT_GT(SignedArea2(web), 0.0) << "exterior ring " << r;
        } else {
          ++interiors;
          EXPECT_LT(SignedArea2(web), 0.0) << "interior ring " << r;
        }
      }
    }
    if (bands) {
      EXPECT_GT(exteriors, 0u);
      EXPECT_GT(interiors, 0u) << "the fixture's bands have holes: both windings are checked";
    }
  }
  EXPECT_EQ(Outputs().size(), 4u);
}

TEST_F(Gis, Rfc7946GeoJsonOfAFileWithoutGeoreferenceIsRefusedAndLeavesNoFile) {
  const fs::path input = Fixture(false);
  heron::ExportOptions options = Options(input);
  options.contours_path = (dir() / "web.geojson").string();
  options.bands_path = (dir() / "web-bands.geojson").string();
  options.geotiff_path = (dir() / "local.tif").string();
  options.contour_levels = {70.0};
  options.geojson_rfc7946 = true;
  ExpectRejected<heron::InputError>(options, {"--geojson rfc7946", input.string(), "/ground", "no georeference",
                                              "longitude, latitude"});
  options.contours_path.clear();
  options.bands_path.clear();
  ExpectRejected<heron::InputError>(options, {"--geojson rfc7946", "--contours"});
  EXPECT_TRUE(Outputs().empty());
}

// --- bad requests: a message naming the file and variable, no file ----------

TEST_F(Gis, BadRequestsThrowNamingTheVariableAndLeaveNoFile) {
  const fs::path input = Fixture();
  const std::string file = input.string();
  const auto with = [&](auto change) {
    heron::ExportOptions options = Options(input);
    options.geotiff_path = (dir() / "out.tif").string();
    options.contours_path = (dir() / "out.geojson").string();
    options.contour_levels = {70.0};
    change(options);
    return options;
  };
  ExpectRejected<heron::InputError>(
      with([](auto& o) { o.source = "rotor9"; }), {file, "rotor9", "/ground/oaspl_rotor9"});
  ExpectRejected<heron::InputError>(
      with([](auto& o) { o.level = "spl"; o.harmonic = 5; }),
      {file, "/ground/spl_rotor1", "--harmonic", "5", "1..3"});
  ExpectRejected<heron::InputError>(
      with([](auto& o) { o.level = "spl"; o.harmonic = 3; o.source = "rotor2"; }),
      {file, "/ground/spl_rotor2", "rotor2_num_harmonics = 2", "3"});
  ExpectRejected<heron::InputError>(with([](auto& o) { o.level = "spl"; }),
                                    {"--harmonic", "spl"});
  ExpectRejected<heron::InputError>(with([](auto& o) { o.harmonic = 2; }),
                                    {"--harmonic", "oaspl"});
  ExpectRejected<heron::InputError>(with([](auto& o) { o.set = "points"; }),
                                    {file, "/points", "grid", "list"});
  ExpectRejected<heron::InputError>(with([](auto& o) { o.set = "nowhere"; }),
                                    {file, "nowhere", "ground, ground_rotated"});
  ExpectRejected<heron::InputError>(with([](auto& o) { o.level = "lden"; }),
                                    {"--level", "lden"});
  ExpectRejected<heron::InputError>(with([](auto& o) { o.contour_levels = {70.0, 65.0}; }),
                                    {"--levels"});
  EXPECT_TRUE(Outputs().empty());

  // An unwritable target: the GeoTIFF's temporary file is removed too.
  ExpectRejected<std::runtime_error>(
      with([&](auto& o) { o.contours_path = (dir() / "missing" / "out.geojson").string(); }),
      {"missing/out.geojson"});
  EXPECT_TRUE(Outputs().empty());
  ExpectRejected<std::runtime_error>(
      with([&](auto& o) { o.input_h5 = (dir() / "absent.h5").string(); }), {"absent.h5"});
  EXPECT_TRUE(Outputs().empty());
}

TEST_F(Gis, AnExistingTargetSurvivesAFailedExport) {
  const fs::path input = Fixture();
  heron::ExportOptions options = Options(input);
  options.geotiff_path = (dir() / "keep.tif").string();
  heron::RunExport(options);
  const auto size = fs::file_size(options.geotiff_path);
  options.level = "spl";
  options.harmonic = 9;
  EXPECT_THROW(heron::RunExport(options), heron::InputError);
  EXPECT_EQ(fs::file_size(options.geotiff_path), size);
  EXPECT_EQ(Outputs(), std::vector<std::string>{"keep.tif"});
}

// --- georeference -------------------------------------------------------------

TEST(Georeference, BearingNinetyIsEastNorth) {
  const heron::Georeference geo{32631, 1000.0, 2000.0, 90.0};
  const heron::MapPoint p = geo.ToMap(30.0, -40.0);
  EXPECT_EQ(p.easting, 1030.0);
  EXPECT_EQ(p.northing, 1960.0);
}

TEST(Georeference, RightHandedWithZUp) {
  // +X north: +Y (90 degrees anticlockwise seen from above) is west.
  const heron::Georeference north{32631, 0.0, 0.0, 0.0};
  EXPECT_EQ(north.ToMap(10.0, 0.0).northing, 10.0);
  EXPECT_EQ(north.ToMap(0.0, 10.0).easting, -10.0);
  const heron::Georeference tilted{32631, 0.0, 0.0, 30.0};
  const heron::MapPoint p = tilted.ToMap(2.0, 0.0);
  EXPECT_NEAR(p.easting, 1.0, 1e-15);
  EXPECT_NEAR(p.northing, std::sqrt(3.0), 1e-15);
}

TEST(Georeference, CrsWktOfAProjectedCode) {
  const std::string wkt = heron::CrsWkt(32631);
  EXPECT_NE(wkt.find("UTM zone 31N"), std::string::npos);
  EXPECT_NE(wkt.find("AUTHORITY[\"EPSG\",\"32631\"]"), std::string::npos);
}

TEST(Georeference, CrsWktRejectsUnknownGeographicAndFootCodes) {
  for (const int code : {999999, 4326, 2227, -5}) {
    try {
      heron::CrsWkt(code, "case.toml");
      ADD_FAILURE() << code << " accepted";
    } catch (const heron::InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("case.toml: georeference.epsg"), std::string::npos) << message;
      EXPECT_NE(message.find(std::to_string(code)), std::string::npos) << message;
    }
  }
}

// --- the command line of heron export -----------------------------------------

struct ParsedCli {
  bool ok = false;
  std::string error;
  heron::ExportOptions options;
};

ParsedCli ParseExport(std::vector<std::string> args) {
  CLI::App app{"heron"};
  CLI::App* command = app.add_subcommand("export", "");
  ParsedCli parsed;
  heron::AddExportOptions(*command, parsed.options);
  args.insert(args.begin(), {"heron", "export", HERON_SOURCE_DIR "/CMakeLists.txt"});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
    parsed.ok = true;
  } catch (const CLI::ParseError& e) {
    parsed.error = e.what();
  }
  return parsed;
}

TEST(ExportCli, ParsesTheOptions) {
  const ParsedCli p = ParseExport({"--contours", "o.geojson", "--levels", "55, 60,65.5",
                                   "--level", "spl", "--harmonic", "2", "--source", "rotor1",
                                   "--set", "ground"});
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.options.contour_levels, (std::vector<double>{55.0, 60.0, 65.5}));
  EXPECT_EQ(p.options.harmonic, 2);
  EXPECT_EQ(p.options.level, "spl");
  EXPECT_EQ(p.options.source, "rotor1");
  EXPECT_EQ(p.options.set, "ground");
  EXPECT_EQ(ParseExport({"--geotiff", "o.tif"}).options.level, "") << "not given: by the file (RunExport)";
  EXPECT_FALSE(ParseExport({"--geotiff", "o.tif"}).options.geojson_rfc7946) << "the default: projected";
  const ParsedCli web = ParseExport({"--bands", "o.geojson", "--levels", "60", "--geojson", "rfc7946"});
  ASSERT_TRUE(web.ok) << web.error;
  EXPECT_TRUE(web.options.geojson_rfc7946);
  const ParsedCli map = ParseExport({"--contours", "o.geojson", "--levels", "60", "--geojson", "projected"});
  ASSERT_TRUE(map.ok) << map.error;
  EXPECT_FALSE(map.options.geojson_rfc7946);
}

TEST(ExportCli, RejectsBadCombinationsAndLevels) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{}, "--geotiff"},
      {{"--contours", "o.geojson"}, "--levels"},
      {{"--geotiff", "o.tif", "--levels", "55"}, "--contours"},
      {{"--geotiff", "o.tif", "--level", "spl"}, "--harmonic"},
      {{"--geotiff", "o.tif", "--harmonic", "2"}, "--level spl"},
      {{"--geotiff", "o.tif", "--level", "lden"}, "--level"},
      {{"--contours", "o.geojson", "--levels", "60,55"}, "55 does not exceed 60"},
      {{"--contours", "o.geojson", "--levels", "60,x"}, "\"x\" is not a number"},
      {{"--contours", "o.geojson", "--levels", "60,,65"}, "empty item"},
      {{"--contours", "o.geojson", "--levels", "nan"}, "not finite"},
      {{"--geotiff", "o.tif", "--geojson", "rfc7946"}, "--geojson"},
      {{"--contours", "o.geojson", "--levels", "60", "--geojson", "wgs84"}, "--geojson"},
      {{"--aam-sphere", "o.nc", "--geojson", "rfc7946"}, "--geojson"},
  };
  for (const auto& [args, needle] : cases) {
    const ParsedCli p = ParseExport(args);
    EXPECT_FALSE(p.ok) << needle;
    EXPECT_NE(p.error.find(needle), std::string::npos) << p.error << "\nlacks: " << needle;
  }
}

}  // namespace

namespace {

// The number (or text) of attribute `name` of a CF grid mapping; NaN / "" when absent.
double CfNumber(const std::vector<heron::CfAttribute>& m, const std::string& name, std::size_t i = 0) {
  for (const auto& a : m) {
    if (a.name == name && i < a.numbers.size()) return a.numbers[i];
  }
  return std::nan("");
}
std::string CfText(const std::vector<heron::CfAttribute>& m, const std::string& name) {
  for (const auto& a : m) {
    if (a.name == name) return a.text;
  }
  return "";
}

}  // namespace

// The published definitions of the CRSs (EPSG registry): UTM 31N, RGF93 /
// Lambert-93 and NSIDC's polar stereographic north, as CF-1.8 Appendix F
// names their parameters.
TEST(Georeference, CfGridMappingOfTransverseMercatorLambertAndPolarStereographic) {
  const auto utm = heron::CfGridMapping(32631);
  EXPECT_EQ(CfText(utm, "grid_mapping_name"), "transverse_mercator");
  EXPECT_EQ(CfNumber(utm, "longitude_of_central_meridian"), 3.0);
  EXPECT_EQ(CfNumber(utm, "scale_factor_at_central_meridian"), 0.9996);
  EXPECT_EQ(CfNumber(utm, "false_easting"), 500000.0);
  EXPECT_EQ(CfNumber(utm, "semi_major_axis"), 6378137.0);
  EXPECT_EQ(CfNumber(utm, "inverse_flattening"), 298.257223563);

  const auto lambert93 = heron::CfGridMapping(2154);
  EXPECT_EQ(CfText(lambert93, "grid_mapping_name"), "lambert_conformal_conic");
  EXPECT_EQ(CfNumber(lambert93, "standard_parallel", 0), 49.0);
  EXPECT_EQ(CfNumber(lambert93, "standard_parallel", 1), 44.0);
  EXPECT_EQ(CfNumber(lambert93, "latitude_of_projection_origin"), 46.5);
  EXPECT_EQ(CfNumber(lambert93, "longitude_of_central_meridian"), 3.0);
  EXPECT_EQ(CfNumber(lambert93, "false_easting"), 700000.0);
  EXPECT_EQ(CfNumber(lambert93, "false_northing"), 6600000.0);
  EXPECT_NEAR(CfNumber(lambert93, "inverse_flattening"), 298.257222101, 1e-9) << "GRS 1980";

  const auto polar = heron::CfGridMapping(3413);
  EXPECT_EQ(CfText(polar, "grid_mapping_name"), "polar_stereographic");
  EXPECT_EQ(CfNumber(polar, "straight_vertical_longitude_from_pole"), -45.0);
  EXPECT_EQ(CfNumber(polar, "latitude_of_projection_origin"), 90.0);
  EXPECT_EQ(CfNumber(polar, "standard_parallel"), 70.0);
}

// The built-in UTM definitions (WGS 84 north and south, ETRS89 28N-37N) are
// what GDAL and the PROJ database give, for every zone: the same WKT
// characters, the same CF attributes in the same order, the same bits.
// heron::CrsWkt and heron::CfGridMapping return the built-in ones, so these
// are compared with the GIS module's own functions.
TEST(Georeference, BuiltInUtmDefinitionsAreTheProjDatabases) {
  const heron::gis::Module& module = heron::gis::LoadModule();
  int compared = 0;
  for (const auto& [first, last] : {std::pair{32601, 32660}, std::pair{32701, 32760}, std::pair{25828, 25837}}) {
    for (int epsg = first; epsg <= last; ++epsg) {
      const std::optional<heron::BuiltInCrs> built_in = heron::BuiltInUtm(epsg);
      ASSERT_TRUE(built_in.has_value()) << "EPSG:" << epsg << " is a built-in UTM code";
      const heron::gis::CrsLookup proj = module.crs_wkt(epsg);
      ASSERT_EQ(proj.problem, "") << "EPSG:" << epsg;
      EXPECT_EQ(built_in->wkt, proj.wkt) << "EPSG:" << epsg << ": the WKT GDAL writes";
      EXPECT_EQ(heron::CrsWkt(epsg), proj.wkt) << "EPSG:" << epsg;
      const std::vector<heron::CfAttribute> mapping = module.cf_grid_mapping(epsg);
      ASSERT_EQ(built_in->grid_mapping.size(), mapping.size()) << "EPSG:" << epsg;
      for (std::size_t i = 0; i < mapping.size(); ++i) {
        const heron::CfAttribute &a = built_in->grid_mapping[i], &b = mapping[i];
        EXPECT_EQ(a.name, b.name) << "EPSG:" << epsg << " attribute " << i;
        EXPECT_EQ(a.text, b.text) << "EPSG:" << epsg << " " << b.name;
        EXPECT_EQ(a.numbers, b.numbers) << "EPSG:" << epsg << " " << b.name << ": bit for bit";
      }
      ++compared;
    }
  }
  EXPECT_EQ(compared, 130);
  // Neighbours that are not (or, 25838, no longer) built in go to PROJ.
  for (const int other : {32600, 32661, 32700, 32761, 25827, 25838, 4326, 2154}) {
    EXPECT_FALSE(heron::BuiltInUtm(other).has_value()) << "EPSG:" << other << " is not built in";
  }
}

// On the central meridian at the equator a UTM point is exactly (3 E, 0 N)
// for zone 31N; 1e-9 deg (0.1 mm) is PROJ's rounding.
TEST(Georeference, MapToLonLatOfUtmPointsOnTheCentralMeridian) {
  const std::vector<double> lon_lat =
      heron::MapToLonLat(32631, {heron::MapPoint{500000.0, 0.0}, heron::MapPoint{500000.0, 5000000.0}});
  ASSERT_EQ(lon_lat.size(), 4u);
  EXPECT_NEAR(lon_lat[0], 3.0, 1e-9);
  EXPECT_NEAR(lon_lat[1], 0.0, 1e-9);
  EXPECT_NEAR(lon_lat[2], 3.0, 1e-9) << "the central meridian maps to itself";
  EXPECT_GT(lon_lat[3], 45.0);  // 5000 km north of the equator: about 45.1 N
  EXPECT_LT(lon_lat[3], 45.3);
}
