// heron export: HDF5 grid set (docs/OUTPUT-FORMAT.md) -> GeoTIFF / GeoJSON
// contours, through GDAL. The HDF5 side uses the HDF5 C API only and reads
// nothing but what the layout document promises.

#include "heron/export.hpp"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal.h>
#include <gdal_alg.h>
#include <hdf5.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "heron/error.hpp"
#include "heron/georeference.hpp"
#include "heron/output_file.hpp"
#include "hdf5_handle.hpp"

namespace heron {
namespace {

// netCDF's default fill value for doubles, used when a variable has no
// _FillValue attribute (the layout requires one; older files may lack it).
constexpr double kNetcdfDefaultFill = 9.969209968386869e36;

std::string Quoted(const std::string& text) { return "\"" + text + "\""; }

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> items;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) {
    const auto first = item.find_first_not_of(" \t");
    const auto last = item.find_last_not_of(" \t");
    if (first != std::string::npos) items.push_back(item.substr(first, last - first + 1));
  }
  return items;
}

std::string JoinList(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + item;
  return text.empty() ? "none" : text;
}

// ---------------------------------------------------------------------------
// HDF5 reading

// Reads one results file; every message names the file and the object.
class ResultsFile {
 public:
  explicit ResultsFile(const std::string& path) : path_(path), check_(path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      throw std::runtime_error("cannot read " + path + ": no such file");
    }
    if (H5Fis_hdf5(path.c_str()) <= 0) {
      throw std::runtime_error("cannot read " + path + ": not an HDF5 file");
    }
    file_ = Hdf5Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!file_.valid()) throw std::runtime_error("cannot read " + path + ": H5Fopen failed");
  }

  const std::string& path() const { return path_; }
  hid_t root() const { return file_.get(); }

  bool IsGroup(hid_t parent, const std::string& name) const {
    if (name.empty() || name.find('/') != std::string::npos) return false;
    if (H5Lexists(parent, name.c_str(), H5P_DEFAULT) <= 0) return false;
    H5O_info_t info;
    if (H5Oget_info_by_name(parent, name.c_str(), &info, H5P_DEFAULT) < 0) return false;
    return info.type == H5O_TYPE_GROUP;
  }
  bool IsDataset(hid_t parent, const std::string& name) const {
    if (name.empty() || name.find('/') != std::string::npos) return false;
    if (H5Lexists(parent, name.c_str(), H5P_DEFAULT) <= 0) return false;
    H5O_info_t info;
    if (H5Oget_info_by_name(parent, name.c_str(), &info, H5P_DEFAULT) < 0) return false;
    return info.type == H5O_TYPE_DATASET;
  }

  Hdf5Handle OpenGroup(const std::string& name) const {
    Hdf5Handle group(H5Gopen2(file_.get(), name.c_str(), H5P_DEFAULT), H5Gclose);
    if (!group.valid()) Fail("/" + name, "cannot open the group");
    return group;
  }
  Hdf5Handle OpenDataset(hid_t group, const std::string& where, const std::string& name) const {
    Hdf5Handle dataset(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!dataset.valid()) Fail(where + "/" + name, "cannot open the dataset");
    return dataset;
  }

  // Names of the groups directly under the root, in storage order.
  std::vector<std::string> RootGroups() const {
    std::vector<std::string> names;
    H5Literate(
        file_.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr,
        [](hid_t parent, const char* name, const H5L_info_t*, void* data) -> herr_t {
          H5O_info_t info;
          if (H5Oget_info_by_name(parent, name, &info, H5P_DEFAULT) >= 0 &&
              info.type == H5O_TYPE_GROUP) {
            static_cast<std::vector<std::string>*>(data)->push_back(name);
          }
          return 0;
        },
        &names);
    return names;
  }

  // A string attribute, or a numeric one holding one number; nullopt when
  // absent. `where` names the object in messages.
  std::optional<std::string> StringAttribute(hid_t object, const std::string& where,
                                             const std::string& name) const {
    return check_.ReadStringAttribute(object, where, name);
  }
  std::optional<double> ScalarAttribute(hid_t object, const std::string& where,
                                        const std::string& name) const {
    return check_.ReadScalarAttribute(object, where, name);
  }

  std::vector<hsize_t> Shape(hid_t dataset) const {
    Hdf5Handle space(H5Dget_space(dataset), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
    if (rank > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
    return dims;
  }

  // A whole 1-D dataset as doubles.
  std::vector<double> Read1D(hid_t group, const std::string& where,
                             const std::string& name) const {
    Hdf5Handle dataset = OpenDataset(group, where, name);
    const auto dims = Shape(dataset.get());
    if (dims.size() != 1) Fail(where + "/" + name, "expected a 1-D coordinate variable");
    std::vector<double> values(dims[0]);
    if (!values.empty() && H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL,
                                   H5P_DEFAULT, values.data()) < 0) {
      Fail(where + "/" + name, "cannot read it");
    }
    return values;
  }

  // The (y, x) plane `plane` of a (harmonic, y, x) dataset, or a whole
  // (y, x) dataset (plane < 0), row-major (y, x).
  std::vector<double> ReadPlane(hid_t dataset, const std::string& where, int plane,
                                hsize_t ny, hsize_t nx) const {
    std::vector<double> values(ny * nx);
    Hdf5Handle file_space(H5Dget_space(dataset), H5Sclose);
    Hdf5Handle memory_space;
    hid_t select = H5S_ALL;
    if (plane >= 0) {
      const hsize_t start[3] = {static_cast<hsize_t>(plane), 0, 0};
      const hsize_t count[3] = {1, ny, nx};
      H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
      const hsize_t memory_dims[2] = {ny, nx};
      memory_space = Hdf5Handle(H5Screate_simple(2, memory_dims, nullptr), H5Sclose);
      select = memory_space.get();
    }
    if (H5Dread(dataset, H5T_NATIVE_DOUBLE, select, plane >= 0 ? file_space.get() : H5S_ALL,
                H5P_DEFAULT, values.data()) < 0) {
      Fail(where, "cannot read it");
    }
    return values;
  }

  // "<file>: <object>: <why>"
  [[noreturn]] void Fail(const std::string& object, const std::string& why) const {
    check_.Fail(object + ": " + why);
  }

 private:
  std::string path_;
  Hdf5Checker check_;
  Hdf5Handle file_;
};

// ---------------------------------------------------------------------------
// The field to export

struct Field {
  std::string set;        // group name
  std::string variable;   // "/ground/oaspl"
  std::string long_name;  // the variable's long_name (may be empty)
  std::string units;      // "dB" or "dB(A)"
  std::string source;     // "total" or a source tag
  int harmonic = 0;       // 0 for oaspl/dba
  std::vector<double> x, y;    // grid coordinates, m (fixed axes)
  std::vector<double> values;  // (y, x) row-major; undefined points hold fill
  double fill = kNetcdfDefaultFill;
  std::string title;           // the root `title`
  bool georeferenced = false;
  Georeference georeference;   // valid when georeferenced
  std::string crs_wkt;         // valid when georeferenced
};

std::string ChooseSet(const ResultsFile& file, const std::string& requested) {
  std::vector<std::string> sets;
  if (auto listed = file.StringAttribute(file.root(), "/", "observer_sets")) {
    sets = SplitList(*listed);
  } else {
    sets = file.RootGroups();
  }
  std::vector<std::string> grids;
  for (const auto& name : sets) {
    if (!file.IsGroup(file.root(), name)) continue;
    Hdf5Handle group = file.OpenGroup(name);
    if (file.StringAttribute(group.get(), "/" + name, "kind").value_or("") == "grid") {
      grids.push_back(name);
    }
  }
  if (requested.empty()) {
    if (grids.empty()) {
      ThrowInputError(file.path(), "observer sets", "at least one grid set (kind = \"grid\")",
                      "none among: " + JoinList(sets));
    }
    return grids.front();
  }
  if (!file.IsGroup(file.root(), requested)) {
    ThrowInputError(file.path(), "--set " + requested, "the name of a grid set in the file",
                    "no group /" + requested + " (grid sets: " + JoinList(grids) + ")");
  }
  Hdf5Handle group = file.OpenGroup(requested);
  const std::string kind =
      file.StringAttribute(group.get(), "/" + requested, "kind").value_or("(no kind attribute)");
  if (kind != "grid") {
    ThrowInputError(file.path(), "/" + requested,
                    "a grid set (kind = \"grid\"; rasters and contours need a grid)",
                    "kind = " + Quoted(kind) + " (grid sets: " + JoinList(grids) + ")");
  }
  return requested;
}

void ReadGeoreference(const ResultsFile& file, hid_t group, hid_t dataset, Field& field) {
  const std::string where = "/" + field.set;
  std::string mapping =
      file.StringAttribute(dataset, field.variable, "grid_mapping").value_or("");
  if (mapping.empty()) {
    if (!file.IsDataset(group, "crs")) return;  // no georeference
    mapping = "crs";
  }
  if (!file.IsDataset(group, mapping)) {
    file.Fail(field.variable, "grid_mapping names " + Quoted(mapping) + ", which is not in " + where);
  }
  Hdf5Handle crs = file.OpenDataset(group, where, mapping);
  const std::string crs_where = where + "/" + mapping;
  const auto require = [&](const std::string& name) {
    const auto value = file.ScalarAttribute(crs.get(), crs_where, name);
    if (!value || !std::isfinite(*value)) {
      file.Fail(crs_where, "expected the attribute " + name + " (a finite number)");
    }
    return *value;
  };
  field.georeference.easting = require("false_easting_m");
  field.georeference.northing = require("false_northing_m");
  field.georeference.x_axis_bearing_deg = require("x_axis_bearing_deg");
  const std::string code = file.StringAttribute(crs.get(), crs_where, "epsg_code").value_or("");
  if (code.rfind("EPSG:", 0) == 0) {
    int epsg = 0;
    const char* begin = code.data() + 5;
    const char* end = code.data() + code.size();
    if (std::from_chars(begin, end, epsg).ptr == end) field.georeference.epsg = epsg;
  }
  field.crs_wkt = file.StringAttribute(crs.get(), crs_where, "crs_wkt").value_or("");
  if (field.crs_wkt.empty()) {
    if (field.georeference.epsg <= 0) {
      file.Fail(crs_where, "expected crs_wkt or epsg_code = \"EPSG:<n>\"");
    }
    field.crs_wkt = CrsWkt(field.georeference.epsg, file.path() + ": " + crs_where);
  }
  field.georeferenced = true;
}

Field ReadField(const ExportOptions& options) {
  QuietHdf5 quiet;
  const ResultsFile file(options.input_h5);
  Field field;
  if (options.level != "oaspl" && options.level != "dba" && options.level != "spl") {
    ThrowInputError("--level", "", "oaspl, dba or spl", Quoted(options.level));
  }
  const bool spl = options.level == "spl";
  if (!spl && options.harmonic != 0) {
    ThrowInputError("--harmonic", "", "no --harmonic with --level " + options.level +
                    " (it sums every harmonic; use --level spl for one)",
                    std::to_string(options.harmonic));
  }
  if (spl && options.harmonic <= 0) {
    ThrowInputError("--harmonic", "", "a harmonic number k >= 1 with --level spl",
                    options.harmonic == 0 ? "none" : std::to_string(options.harmonic));
  }
  field.title = file.StringAttribute(file.root(), "/", "title").value_or("");
  field.set = ChooseSet(file, options.set);
  const std::string where = "/" + field.set;
  Hdf5Handle group = file.OpenGroup(field.set);

  const std::vector<std::string> sources =
      SplitList(file.StringAttribute(group.get(), where, "sources").value_or(""));
  field.source = options.source;
  std::string name;
  if (spl) {
    if (field.source.empty()) {
      if (sources.empty()) file.Fail(where, "expected the attribute sources (source tags)");
      field.source = sources.front();
    }
    if (field.source == "total") {
      ThrowInputError(file.path(), "--source total",
                      "a source tag with --level spl (harmonics of different sources have "
                      "different frequencies, so spl has no total): one of " + JoinList(sources),
                      Quoted(field.source));
    }
    name = "spl_" + field.source;
  } else {
    if (field.source.empty()) field.source = "total";
    name = field.source == "total" ? options.level : options.level + "_" + field.source;
  }
  field.variable = where + "/" + name;
  if (field.source != "total" && std::find(sources.begin(), sources.end(), field.source) ==
                                     sources.end()) {
    ThrowInputError(file.path(), "--source " + field.source,
                    "a source tag of " + where + ": " + JoinList(sources) +
                        (spl ? "" : " or total"),
                    Quoted(field.source) + " (no variable " + field.variable + ")");
  }
  if (!file.IsDataset(group.get(), name)) {
    ThrowInputError(file.path(), field.variable, "the variable " + name + " in " + where,
                    "no such variable");
  }
  for (const char* axis : {"x", "y"}) {
    if (!file.IsDataset(group.get(), axis)) {
      ThrowInputError(file.path(), where + "/" + axis, "the grid's coordinate variable " +
                      std::string(axis), "no such variable");
    }
  }
  field.x = file.Read1D(group.get(), where, "x");
  field.y = file.Read1D(group.get(), where, "y");
  const hsize_t nx = field.x.size(), ny = field.y.size();
  if (nx == 0 || ny == 0) file.Fail(where, "empty grid");

  Hdf5Handle dataset = file.OpenDataset(group.get(), where, name);
  const auto shape = file.Shape(dataset.get());
  int plane = -1;
  if (spl) {
    if (shape.size() != 3 || shape[1] != ny || shape[2] != nx) {
      file.Fail(field.variable, "expected shape (harmonic, y, x) = (K, " + std::to_string(ny) +
                                ", " + std::to_string(nx) + ")");
    }
    if (!file.IsDataset(group.get(), "harmonic")) {
      ThrowInputError(file.path(), where + "/harmonic", "the coordinate variable harmonic",
                      "no such variable");
    }
    const std::vector<double> harmonics = file.Read1D(group.get(), where, "harmonic");
    if (harmonics.size() != shape[0]) {
      file.Fail(field.variable, "its harmonic dimension does not match " + where + "/harmonic");
    }
    for (std::size_t i = 0; i < harmonics.size(); ++i) {
      if (harmonics[i] == options.harmonic) plane = static_cast<int>(i);
    }
    std::string range = "none";
    if (!harmonics.empty()) {
      range = FormatNumber(*std::min_element(harmonics.begin(), harmonics.end())) + ".." +
              FormatNumber(*std::max_element(harmonics.begin(), harmonics.end()));
    }
    if (plane < 0) {
      ThrowInputError(file.path(), field.variable + ": --harmonic",
                      "a harmonic number in " + where + "/harmonic (" + range + ")",
                      std::to_string(options.harmonic) + " (out of range)");
    }
    const auto computed =
        file.ScalarAttribute(group.get(), where, field.source + "_num_harmonics");
    if (computed && options.harmonic > *computed) {
      ThrowInputError(file.path(), field.variable + ": --harmonic",
                      "a harmonic that " + field.source + " has (" + field.source +
                          "_num_harmonics = " + FormatNumber(*computed) + ")",
                      std::to_string(options.harmonic) + " (out of range)");
    }
    field.harmonic = options.harmonic;
  } else if (shape.size() != 2 || shape[0] != ny || shape[1] != nx) {
    file.Fail(field.variable, "expected shape (y, x) = (" + std::to_string(ny) + ", " +
                              std::to_string(nx) + ")");
  }
  field.values = file.ReadPlane(dataset.get(), field.variable, plane, ny, nx);
  if (auto fill = file.ScalarAttribute(dataset.get(), field.variable, "_FillValue")) {
    field.fill = *fill;
  }
  bool any = false;
  for (double& v : field.values) {
    if (!std::isfinite(v)) v = field.fill;  // never written, but a raster must not hold NaN
    any = any || v != field.fill;
  }
  if (!any) {
    ThrowInputError(file.path(), field.variable, "at least one defined value",
                    "_FillValue at every point");
  }
  field.units = file.StringAttribute(dataset.get(), field.variable, "units")
                    .value_or(options.level == "dba" ? "dB(A)" : "dB");
  field.long_name = file.StringAttribute(dataset.get(), field.variable, "long_name").value_or("");
  ReadGeoreference(file, group.get(), dataset.get(), field);
  return field;
}

// ---------------------------------------------------------------------------
// Raster layout

struct Raster {
  int columns = 0, rows = 0;
  double transform[6] = {0, 1, 0, 0, 0, 1};  // GDAL geotransform
  std::vector<double> pixels;                // rows x columns, row-major
};

// Pixel centres at the grid points; rows and columns ordered as described in
// export.hpp; the geotransform in map (or fixed-axes) metres. `path` is the
// input file, for messages.
Raster LayOut(const Field& field, const std::string& path) {
  Raster raster;
  raster.columns = static_cast<int>(field.x.size());
  raster.rows = static_cast<int>(field.y.size());
  const auto spacing = [&](const std::vector<double>& c, const char* axis) {
    if (c.size() < 2) return 0.0;
    const double step = (c.back() - c.front()) / static_cast<double>(c.size() - 1);
    const std::string where = path + ": /" + field.set + "/" + axis;
    if (!std::isfinite(step) || step == 0.0) {
      throw std::runtime_error(where + ": expected distinct, evenly spaced coordinates");
    }
    for (std::size_t i = 1; i < c.size(); ++i) {
      const double d = c[i] - c[i - 1];
      if (std::abs(d - step) > 1e-6 * std::abs(step)) {
        throw std::runtime_error(where + ": expected evenly spaced coordinates (one pixel size), "
                                 "found steps of " + FormatNumber(step) + " and " +
                                 FormatNumber(d) + " m");
      }
    }
    return step;
  };
  double dx = spacing(field.x, "x");
  double dy = spacing(field.y, "y");
  if (dx == 0.0 && dy == 0.0) {
    ThrowInputError(path, "/" + field.set, "a grid of at least 2 points along x or y",
                    "a single point");
  }
  if (dx == 0.0) dx = std::abs(dy);  // one column: square pixels
  if (dy == 0.0) dy = std::abs(dx);  // one row

  const Georeference geo = field.georeferenced ? field.georeference : Georeference{};
  double s = 1.0, c = 0.0;
  BearingSinCos(geo.x_axis_bearing_deg, s, c);
  // Map steps of +i (x) and +j (y): dx (s, c) and dy (-c, s).
  const double tiny = 1e-12;
  const bool flip_rows = dy * s > tiny * std::abs(dy);          // rows would run northwards
  const bool flip_columns = dx * s < -tiny * std::abs(dx);      // columns would run westwards
  const double column_step = flip_columns ? -dx : dx;           // fixed-axes x per column
  const double row_step = flip_rows ? -dy : dy;                 // fixed-axes y per row
  const double x_corner = (flip_columns ? field.x.back() : field.x.front()) - column_step / 2;
  const double y_corner = (flip_rows ? field.y.back() : field.y.front()) - row_step / 2;
  const MapPoint corner = geo.ToMap(x_corner, y_corner);
  raster.transform[0] = corner.easting;
  raster.transform[1] = column_step * s;
  raster.transform[2] = -row_step * c;
  raster.transform[3] = corner.northing;
  raster.transform[4] = column_step * c;
  raster.transform[5] = row_step * s;

  const std::size_t nx = field.x.size(), ny = field.y.size();
  raster.pixels.resize(nx * ny);
  for (std::size_t r = 0; r < ny; ++r) {
    const std::size_t j = flip_rows ? ny - 1 - r : r;
    for (std::size_t col = 0; col < nx; ++col) {
      const std::size_t i = flip_columns ? nx - 1 - col : col;
      raster.pixels[r * nx + col] = field.values[j * nx + i];
    }
  }
  return raster;
}

// ---------------------------------------------------------------------------
// GDAL

void RegisterGdal() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

// Captures GDAL's errors (instead of printing them) for the exception text.
class GdalErrors {
 public:
  GdalErrors() { CPLPushErrorHandlerEx(&GdalErrors::Handler, this); }
  ~GdalErrors() { CPLPopErrorHandler(); }
  GdalErrors(const GdalErrors&) = delete;
  GdalErrors& operator=(const GdalErrors&) = delete;
  std::string Last() const { return last_.empty() ? "unknown GDAL error" : last_; }

 private:
  static void CPL_STDCALL Handler(CPLErr level, CPLErrorNum, const char* message) {
    auto* self = static_cast<GdalErrors*>(CPLGetErrorHandlerUserData());
    if (self != nullptr && level >= CE_Failure && message != nullptr) self->last_ = message;
  }
  std::string last_;
};

struct DatasetCloser {
  void operator()(void* dataset) const {
    if (dataset != nullptr) GDALClose(dataset);
  }
};
using Dataset = std::unique_ptr<void, DatasetCloser>;

struct SrsReleaser {
  void operator()(void* srs) const {
    if (srs != nullptr) OSRRelease(srs);
  }
};
using Srs = std::unique_ptr<void, SrsReleaser>;

Srs MakeSrs(const Field& field, const std::string& input) {
  if (!field.georeferenced) return nullptr;
  Srs srs(OSRNewSpatialReference(nullptr));
  char* wkt = const_cast<char*>(field.crs_wkt.c_str());  // GDAL < 3.x API: not modified
  if (OSRImportFromWkt(srs.get(), &wkt) != OGRERR_NONE) {
    throw std::runtime_error(input + ": /" + field.set + "/crs: crs_wkt is not a WKT that GDAL "
                             "reads");
  }
  OSRSetAxisMappingStrategy(srs.get(), OAMS_TRADITIONAL_GIS_ORDER);
  return srs;
}

std::string LevelDescription(const Field& field) {
  std::string text = field.long_name.empty() ? field.variable : field.long_name;
  if (field.harmonic > 0) text += ", harmonic " + std::to_string(field.harmonic);
  return text;
}

// Fills a one-band Float64 dataset with the raster and its metadata.
void FillDataset(GDALDatasetH dataset, const Raster& raster, const Field& field,
                 const ExportOptions& options, OGRSpatialReferenceH srs, GdalErrors& errors,
                 const std::string& target) {
  const auto check = [&](CPLErr status, const char* what) {
    if (status != CE_None) {
      throw std::runtime_error("cannot write " + target + ": " + what + ": " + errors.Last());
    }
  };
  double transform[6];
  std::copy(std::begin(raster.transform), std::end(raster.transform), transform);
  check(GDALSetGeoTransform(dataset, transform), "geotransform");
  if (srs != nullptr) check(GDALSetSpatialRef(dataset, srs), "CRS");
  GDALSetMetadataItem(dataset, "TIFFTAG_IMAGEDESCRIPTION",
                      (field.title.empty() ? field.variable : field.title).c_str(), nullptr);
  GDALSetMetadataItem(dataset, "TIFFTAG_SOFTWARE", "heron export", nullptr);
  GDALRasterBandH band = GDALGetRasterBand(dataset, 1);
  GDALSetDescription(band, LevelDescription(field).c_str());
  check(GDALSetRasterUnitType(band, field.units.c_str()), "units");
  check(GDALSetRasterNoDataValue(band, field.fill), "nodata");
  const std::pair<const char*, std::string> items[] = {
      {"level", options.level},
      {"source", field.source},
      {"harmonic", std::to_string(field.harmonic)},
      {"units", field.units},
      {"variable", field.variable},
      {"input", options.input_h5},
      {"crs_note", field.georeferenced ? "map coordinates of the georeference"
                                       : "no georeference: fixed-axes X, Y in metres"},
  };
  for (const auto& [key, value] : items) {
    GDALSetMetadataItem(band, key, value.c_str(), nullptr);
  }
  check(GDALRasterIO(band, GF_Write, 0, 0, raster.columns, raster.rows,
                     const_cast<double*>(raster.pixels.data()), raster.columns, raster.rows,
                     GDT_Float64, 0, 0),
        "pixels");
}

void WriteGeoTiff(const std::string& temp, const std::string& target, const Raster& raster,
                  const Field& field, const ExportOptions& options, OGRSpatialReferenceH srs) {
  GdalErrors errors;
  GDALDriverH driver = GDALGetDriverByName("GTiff");
  if (driver == nullptr) throw std::runtime_error("cannot write " + target + ": no GTiff driver");
  const char* creation[] = {"COMPRESS=DEFLATE", "PREDICTOR=3", nullptr};
  Dataset dataset(GDALCreate(driver, temp.c_str(), raster.columns, raster.rows, 1, GDT_Float64,
                             const_cast<char**>(creation)));
  if (dataset == nullptr) throw std::runtime_error("cannot write " + target + ": " + errors.Last());
  FillDataset(dataset.get(), raster, field, options, srs, errors, target);
  CPLErrorReset();
  dataset.reset();  // GDALClose writes the file
  if (CPLGetLastErrorType() >= CE_Failure) {
    throw std::runtime_error("cannot write " + target + ": " + errors.Last());
  }
}

std::size_t WriteContours(const std::string& temp, const std::string& target,
                          const Raster& raster, const Field& field,
                          const ExportOptions& options, OGRSpatialReferenceH srs) {
  GdalErrors errors;
  const auto fail = [&](const std::string& what) -> std::runtime_error {
    return std::runtime_error("cannot write " + target + ": " + what + ": " + errors.Last());
  };
  // The contour generator reads a raster band: an in-memory copy of the
  // same pixels and geotransform, so the lines come out in map coordinates.
  GDALDriverH memory_driver = GDALGetDriverByName("MEM");
  GDALDriverH json_driver = GDALGetDriverByName("GeoJSON");
  if (memory_driver == nullptr || json_driver == nullptr) throw fail("GDAL drivers missing");
  Dataset memory(GDALCreate(memory_driver, "", raster.columns, raster.rows, 1, GDT_Float64,
                            nullptr));
  if (memory == nullptr) throw fail("in-memory raster");
  FillDataset(memory.get(), raster, field, options, srs, errors, target);

  // The GeoJSON driver refuses to overwrite a file, even the empty one that
  // AtomicOutputFile created (exclusively, under a name unique to this
  // process): remove it and let the driver create it again.
  std::remove(temp.c_str());
  Dataset vector(GDALCreate(json_driver, temp.c_str(), 0, 0, 0, GDT_Unknown, nullptr));
  if (vector == nullptr) throw fail("GeoJSON");
  std::string layer_name = field.set + "_" + options.level;
  if (field.source != "total") layer_name += "_" + field.source;
  if (field.harmonic > 0) layer_name += "_k" + std::to_string(field.harmonic);
  // Millimetres are plenty for a noise contour; GDAL's default is 15 digits.
  const char* layer_options[] = {"COORDINATE_PRECISION=3", nullptr};
  OGRLayerH layer = GDALDatasetCreateLayer(vector.get(), layer_name.c_str(), srs, wkbLineString,
                                           const_cast<char**>(layer_options));
  if (layer == nullptr) throw fail("layer");
  for (const auto& [name, type] : {std::pair{"id", OFTInteger}, std::pair{"level_db", OFTReal}}) {
    OGRFieldDefnH definition = OGR_Fld_Create(name, type);
    const OGRErr status = OGR_L_CreateField(layer, definition, TRUE);
    OGR_Fld_Destroy(definition);
    if (status != OGRERR_NONE) throw fail(std::string("field ") + name);
  }
  const CPLErr status = GDALContourGenerate(
      GDALGetRasterBand(memory.get(), 1), 0.0, 0.0, static_cast<int>(options.contour_levels.size()),
      const_cast<double*>(options.contour_levels.data()), TRUE, field.fill, layer, 0, 1, nullptr,
      nullptr);
  if (status != CE_None) throw fail("contour generation");
  CPLErrorReset();
  vector.reset();  // GDALClose writes the file
  if (CPLGetLastErrorType() >= CE_Failure) throw fail("GeoJSON");
  // Read back: the count of lines, and proof that the file parses.
  const char* drivers[] = {"GeoJSON", nullptr};
  Dataset written(GDALOpenEx(temp.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, drivers, nullptr,
                             nullptr));
  if (written == nullptr || GDALDatasetGetLayerCount(written.get()) != 1) {
    throw fail("reading the GeoJSON file back");
  }
  const GIntBig count = OGR_L_GetFeatureCount(GDALDatasetGetLayer(written.get(), 0), TRUE);
  return static_cast<std::size_t>(std::max<GIntBig>(count, 0));
}

bool SameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (std::filesystem::equivalent(a, b, ec)) return true;
  return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

}  // namespace

std::vector<double> ParseContourLevels(const std::string& text) {
  const auto reject = [&](const std::string& why) {
    ThrowInputError("--levels", "", "a comma-separated list of finite, increasing levels, e.g. "
                    "55,60,65", Quoted(text) + " (" + why + ")");
  };
  std::vector<double> levels;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    std::string item = text.substr(start, comma == std::string::npos ? std::string::npos
                                                                     : comma - start);
    const auto first = item.find_first_not_of(" \t");
    const auto last = item.find_last_not_of(" \t");
    item = first == std::string::npos ? "" : item.substr(first, last - first + 1);
    if (item.empty()) reject(levels.empty() && comma == std::string::npos ? "no level" : "an empty item");
    double value = 0.0;
    const char* end = item.data() + item.size();
    const auto [ptr, ec] = std::from_chars(item.data(), end, value);
    if (ec != std::errc() || ptr != end) reject(Quoted(item) + " is not a number");
    if (!std::isfinite(value)) reject(Quoted(item) + " is not finite");
    if (!levels.empty() && value <= levels.back()) {
      reject(item + " does not exceed " + FormatNumber(levels.back()));
    }
    levels.push_back(value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return levels;
}

std::string ExportSummary::BriefReport() const {
  std::ostringstream out;
  out << "exported " << input_h5 << ":" << variable;
  if (harmonic > 0) out << " harmonic " << harmonic;
  out << " (" << columns << " x " << rows << ", " << units << ", "
      << (epsg > 0 ? "EPSG:" + std::to_string(epsg) : std::string("no CRS")) << ")";
  if (!geotiff_path.empty()) out << " -> " << geotiff_path;
  if (!contours_path.empty()) {
    out << (geotiff_path.empty() ? " -> " : ", ") << contours_path << " (" << contour_lines
        << " contour lines)";
  }
  return out.str();
}

ExportSummary RunExport(const ExportOptions& options) {
  if (options.geotiff_path.empty() && options.contours_path.empty()) {
    ThrowInputError("heron export", "", "--geotiff OUT.tif and/or --contours OUT.geojson",
                    "neither");
  }
  if (!options.contours_path.empty()) {
    if (options.contour_levels.empty()) {
      ThrowInputError("--levels", "", "the contour levels with --contours, e.g. 55,60,65", "none");
    }
    for (std::size_t i = 0; i < options.contour_levels.size(); ++i) {
      const double v = options.contour_levels[i];
      if (!std::isfinite(v) || (i > 0 && v <= options.contour_levels[i - 1])) {
        ThrowInputError("--levels", "", "finite, strictly increasing levels",
                        FormatNumber(v) + " at position " + std::to_string(i + 1));
      }
    }
  }
  for (const auto& [option, out] : {std::pair{"--geotiff", &options.geotiff_path},
                                     std::pair{"--contours", &options.contours_path}}) {
    if (!out->empty() && SameFile(*out, options.input_h5)) {
      ThrowInputError(std::string(option) + " " + *out, "", "an output path other than the input",
                      "the input file " + options.input_h5);
    }
  }
  if (!options.geotiff_path.empty() && options.geotiff_path == options.contours_path) {
    ThrowInputError(options.geotiff_path, "", "different paths for --geotiff and --contours",
                    "the same path");
  }

  const Field field = ReadField(options);
  const Raster raster = LayOut(field, options.input_h5);

  ExportSummary summary;
  summary.input_h5 = options.input_h5;
  summary.variable = field.variable;
  summary.units = field.units;
  summary.harmonic = field.harmonic;
  summary.columns = static_cast<std::size_t>(raster.columns);
  summary.rows = static_cast<std::size_t>(raster.rows);
  summary.epsg = field.georeferenced ? field.georeference.epsg : 0;
  if (!field.georeferenced) {
    summary.warnings.push_back(options.input_h5 + ": /" + field.set +
                               " has no georeference (no crs variable): the output has no CRS; "
                               "its coordinates are the fixed axes X, Y in metres");
  }

  RegisterGdal();
  const Srs srs = MakeSrs(field, options.input_h5);
  // Every output to a temporary file first; rename them all only once all
  // are complete.
  std::unique_ptr<AtomicOutputFile> tiff, contours;
  if (!options.geotiff_path.empty()) {
    tiff = std::make_unique<AtomicOutputFile>(options.geotiff_path);
    WriteGeoTiff(tiff->temp_path(), options.geotiff_path, raster, field, options, srs.get());
  }
  if (!options.contours_path.empty()) {
    contours = std::make_unique<AtomicOutputFile>(options.contours_path);
    summary.contour_lines = WriteContours(contours->temp_path(), options.contours_path, raster,
                                          field, options, srs.get());
    if (summary.contour_lines == 0) {
      summary.warnings.push_back(options.contours_path + ": no contour line: no level of " +
                                 field.variable + " is crossed inside the grid");
    }
  }
  if (tiff) {
    tiff->Commit();
    summary.geotiff_path = options.geotiff_path;
  }
  if (contours) {
    contours->Commit();
    summary.contours_path = options.contours_path;
  }
  return summary;
}

}  // namespace heron
