#include "gis_writer.hpp"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal.h>
#include <gdal_alg.h>
#include <ogr_api.h>

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <mutex>
#include <stdexcept>
#include <utility>

namespace heron {
namespace {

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

}  // namespace

void RegisterGdal() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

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

}  // namespace heron
