// heron export: HDF5 grid set (docs/OUTPUT-FORMAT.md) -> GeoTIFF / GeoJSON
// contours, through GDAL: the options checked here, the field read by
// results_reader, laid out by raster and written by the GIS module
// (src/export/gis/gis_writer.cpp, loaded on first use).

#include "heron/export/export.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "case/gis_module.hpp"
#include "export/norah2_hemisphere_writer.hpp"
#include "heron/base/error.hpp"
#include "heron/base/output_file.hpp"
#include "export/raster.hpp"
#include "export/results_reader.hpp"

namespace heron {
namespace {

std::string Quoted(const std::string& text) { return "\"" + text + "\""; }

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
  if (!aam_sphere_path.empty() || !norah2_sphere_path.empty()) {
    out << " (" << rows << " phi x " << columns << " theta x " << frequencies << " harmonics) -> ";
    if (!aam_sphere_path.empty()) out << aam_sphere_path << " (AAM pure-tone sphere)";
    if (!norah2_sphere_path.empty()) {
      out << (aam_sphere_path.empty() ? "" : ", ") << norah2_sphere_path
          << " (NORAH2 hemisphere: 19 x 19 directions, 31 one-third octave bands at 60 m)";
    }
    return out.str();
  }
  if (harmonic > 0) out << " harmonic " << harmonic;
  out << " (" << columns << " x " << rows << ", " << units << ", "
      << (epsg > 0 ? "EPSG:" + std::to_string(epsg) : std::string("no CRS")) << ")";
  if (!geotiff_path.empty()) out << " -> " << geotiff_path;
  const char* rfc7946 = geojson_rfc7946 ? ", RFC 7946: WGS 84 longitude, latitude" : "";
  if (!contours_path.empty()) {
    out << (geotiff_path.empty() ? " -> " : ", ") << contours_path << " (" << contour_lines
        << " contour lines" << rfc7946 << ")";
  }
  if (!bands_path.empty()) {
    out << (geotiff_path.empty() && contours_path.empty() ? " -> " : ", ") << bands_path << " ("
        << bands.size() << " filled bands" << rfc7946 << ")";
  }
  // One line per band, lowest first, with the area at or above its lower level.
  double above = 0.0;
  for (const BandArea& b : bands) above += b.area_m2;
  const auto db = [](double level) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", level);
    return std::string(text);
  };
  const auto km2 = [](double m2) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", m2 / 1e6);  // 4 digits: the grid's resolution
    return std::string(text);
  };
  for (const BandArea& b : bands) {
    out << "\n  " << db(b.low_db) << ".." << db(b.high_db) << " " << units << ": "
        << km2(b.area_m2) << " km^2 (at or above " << db(b.low_db) << " " << units << ": "
        << km2(above) << " km^2)";
    above -= b.area_m2;
  }
  return out.str();
}

namespace {

ExportSummary ExportSourceSphere(const ExportOptions& options) {
  const std::string option = options.aam_sphere_path.empty() ? "--norah2-sphere " + options.norah2_sphere_path
                                                              : "--aam-sphere " + options.aam_sphere_path;
  if (!options.geotiff_path.empty() || !options.contours_path.empty() || !options.bands_path.empty() ||
      options.harmonic != 0 || (!options.level.empty() && options.level != "oaspl")) {
    ThrowInputError(option, "",
                    "--aam-sphere and --norah2-sphere alone (with --set and --source only: they write every harmonic)",
                    "--geotiff, --contours, --bands, --level or --harmonic beside them");
  }
  for (const std::string* path : {&options.aam_sphere_path, &options.norah2_sphere_path}) {
    if (!path->empty() && SameFile(*path, options.input_h5)) {
      ThrowInputError(option, "", "an output path other than the input", "the input file " + options.input_h5);
    }
  }
  if (!options.aam_sphere_path.empty() && SameFile(options.aam_sphere_path, options.norah2_sphere_path)) {
    ThrowInputError(option, "", "two different output paths", "--norah2-sphere the same file");
  }
  const SourceSphereField sphere = ReadSourceSphere(options);
  std::optional<AtomicOutputFile> aam, norah2;
  if (!options.aam_sphere_path.empty()) {
    aam.emplace(options.aam_sphere_path);
    gis::LoadModule().write_aam_sphere(aam->temp_path(), options.aam_sphere_path, sphere);
  }
  if (!options.norah2_sphere_path.empty()) {
    norah2.emplace(options.norah2_sphere_path);
    WriteNorah2Hemisphere(norah2->temp_path(), options.norah2_sphere_path, sphere);
  }
  if (aam) aam->Commit();
  if (norah2) norah2->Commit();
  ExportSummary summary;
  summary.input_h5 = options.input_h5;
  summary.variable = "/" + sphere.set + "/spl_ref_" + sphere.source;
  summary.units = "dB";
  summary.columns = sphere.theta_deg.size();
  summary.rows = sphere.phi_deg.size();
  summary.frequencies = sphere.frequency_hz.size();
  summary.aam_sphere_path = options.aam_sphere_path;
  summary.norah2_sphere_path = options.norah2_sphere_path;
  return summary;
}

}  // namespace

ExportSummary RunExport(const ExportOptions& given) {
  if (!given.aam_sphere_path.empty() || !given.norah2_sphere_path.empty()) return ExportSourceSphere(given);
  ExportOptions options = given;
  if (options.level.empty()) options.level = DefaultLevel(options.input_h5);
  if (options.geotiff_path.empty() && options.contours_path.empty() && options.bands_path.empty()) {
    ThrowInputError("heron export", "",
                    "--geotiff OUT.tif, --contours OUT.geojson, --bands OUT.geojson, --aam-sphere OUT.nc and/or "
                    "--norah2-sphere OUT.hem",
                    "none of them");
  }
  if (!options.contours_path.empty() || !options.bands_path.empty()) {
    if (options.contour_levels.empty()) {
      ThrowInputError("--levels", "", "the contour levels with --contours or --bands, e.g. 55,60,65", "none");
    }
    for (std::size_t i = 0; i < options.contour_levels.size(); ++i) {
      const double v = options.contour_levels[i];
      if (!std::isfinite(v) || (i > 0 && v <= options.contour_levels[i - 1])) {
        ThrowInputError("--levels", "", "finite, strictly increasing levels",
                        FormatNumber(v) + " at position " + std::to_string(i + 1));
      }
    }
  }
  const std::pair<const char*, const std::string*> outputs[] = {
      {"--geotiff", &options.geotiff_path}, {"--contours", &options.contours_path}, {"--bands", &options.bands_path}};
  for (const auto& [option, out] : outputs) {
    if (!out->empty() && SameFile(*out, options.input_h5)) {
      ThrowInputError(std::string(option) + " " + *out, "", "an output path other than the input",
                      "the input file " + options.input_h5);
    }
  }
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = i + 1; j < 3; ++j) {
      if (!outputs[i].second->empty() && SameFile(*outputs[i].second, *outputs[j].second)) {
        ThrowInputError(*outputs[i].second, "",
                        std::string("different paths for ") + outputs[i].first + " and " + outputs[j].first,
                        "the same path");
      }
    }
  }

  if (options.geojson_rfc7946 && options.contours_path.empty() && options.bands_path.empty()) {
    ThrowInputError("--geojson rfc7946", "", "--contours OUT.geojson and/or --bands OUT.geojson beside it",
                    "neither");
  }

  const Field field = ReadField(options);
  if (options.geojson_rfc7946 && !field.georeferenced) {
    ThrowInputError("--geojson rfc7946", "",
                    "a georeferenced results file (RFC 7946 GeoJSON is WGS 84 longitude, latitude: a case with "
                    "a [georeference] table)",
                    options.input_h5 + ": /" + field.set +
                        " has no georeference (no crs variable), only the fixed axes X, Y in metres");
  }
  const Raster raster = LayOut(field, options.input_h5);

  ExportSummary summary;
  summary.input_h5 = options.input_h5;
  summary.variable = field.variable;
  summary.units = field.units;
  summary.harmonic = field.harmonic;
  summary.columns = static_cast<std::size_t>(raster.columns);
  summary.rows = static_cast<std::size_t>(raster.rows);
  summary.epsg = field.georeferenced ? field.georeference.epsg : 0;
  summary.geojson_rfc7946 = options.geojson_rfc7946;
  if (!field.georeferenced) {
    summary.warnings.push_back(options.input_h5 + ": /" + field.set +
                               " has no georeference (no crs variable): the output has no CRS; "
                               "its coordinates are the fixed axes X, Y in metres");
  }

  const gis::Module& module = gis::LoadModule();
  const auto release = [&module](gis::SrsHandle handle) { module.release_srs(handle); };
  const std::unique_ptr<void, decltype(release)> srs(module.make_srs(field, options.input_h5), release);
  // Every output to a temporary file first; rename them all only once all
  // are complete.
  std::unique_ptr<AtomicOutputFile> tiff, contours, bands;
  if (!options.geotiff_path.empty()) {
    tiff = std::make_unique<AtomicOutputFile>(options.geotiff_path);
    module.write_geotiff(tiff->temp_path(), options.geotiff_path, raster, field, options, srs.get());
  }
  if (!options.contours_path.empty()) {
    contours = std::make_unique<AtomicOutputFile>(options.contours_path);
    summary.contour_lines = module.write_contours(contours->temp_path(), options.contours_path, raster,
                                                  field, options, srs.get());
    if (summary.contour_lines == 0) {
      summary.warnings.push_back(options.contours_path + ": no contour line: no level of " +
                                 field.variable + " is crossed inside the grid");
    }
  }
  if (!options.bands_path.empty()) {
    bands = std::make_unique<AtomicOutputFile>(options.bands_path);
    summary.bands = module.write_bands(bands->temp_path(), options.bands_path, raster, field, options, srs.get());
  }
  if (tiff) {
    tiff->Commit();
    summary.geotiff_path = options.geotiff_path;
  }
  if (contours) {
    contours->Commit();
    summary.contours_path = options.contours_path;
  }
  if (bands) {
    bands->Commit();
    summary.bands_path = options.bands_path;
  }
  return summary;
}

}  // namespace heron
