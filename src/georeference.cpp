// Georeference: fixed axes -> map coordinates, and the WKT of an EPSG code.

#include "heron/georeference.hpp"

#include <cpl_error.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <numbers>
#include <string>

#include "heron/error.hpp"

namespace heron {
namespace {

// Silences GDAL/PROJ's own error printing while a lookup runs: the failure
// is reported once, as an InputError.
class QuietGdalErrors {
 public:
  QuietGdalErrors() { CPLPushErrorHandler(CPLQuietErrorHandler); }
  ~QuietGdalErrors() { CPLPopErrorHandler(); }
  QuietGdalErrors(const QuietGdalErrors&) = delete;
  QuietGdalErrors& operator=(const QuietGdalErrors&) = delete;
};

[[noreturn]] void Reject(const std::string& where, int epsg, const std::string& why) {
  const std::string key = where.empty() ? "georeference.epsg" : where + ": georeference.epsg";
  ThrowInputError(key, "", "the EPSG code of a projected CRS in metres",
                  std::to_string(epsg) + " (" + why + ")");
}

}  // namespace

void BearingSinCos(double bearing_deg, double& sin_b, double& cos_b) {
  const double turns = bearing_deg / 90.0;
  if (std::isfinite(turns) && turns == std::round(turns)) {
    // A multiple of 90 degrees: exact values.
    const long quadrant = ((static_cast<long>(std::round(turns)) % 4) + 4) % 4;
    static constexpr double kSin[4] = {0.0, 1.0, 0.0, -1.0};
    static constexpr double kCos[4] = {1.0, 0.0, -1.0, 0.0};
    sin_b = kSin[quadrant];
    cos_b = kCos[quadrant];
    return;
  }
  const double b = bearing_deg * std::numbers::pi / 180.0;  // degrees -> rad here
  sin_b = std::sin(b);
  cos_b = std::cos(b);
}

MapPoint Georeference::ToMap(double x, double y) const {
  // Unit vectors in (E, N): +X = (sin b, cos b); +Y, 90 degrees anticlockwise
  // from +X (Z up), = (-cos b, sin b).
  double s = 0.0, c = 0.0;
  BearingSinCos(x_axis_bearing_deg, s, c);
  return MapPoint{easting + x * s - y * c, northing + x * c + y * s};
}

std::string CrsWkt(int epsg, const std::string& where) {
  if (epsg <= 0) Reject(where, epsg, "not an EPSG code");
  QuietGdalErrors quiet;
  OGRSpatialReference srs;
  if (srs.importFromEPSG(epsg) != OGRERR_NONE) Reject(where, epsg, "unknown to the PROJ database");
  const char* name = srs.GetName();
  const std::string label = name != nullptr ? name : "unnamed";
  if (!srs.IsProjected()) {
    Reject(where, epsg,
           label + (srs.IsGeographic() ? ", a geographic CRS" : ", not a projected CRS"));
  }
  const char* unit_name = nullptr;
  const double metres_per_unit = srs.GetLinearUnits(&unit_name);
  if (std::abs(metres_per_unit - 1.0) > 1e-12) {
    Reject(where, epsg,
           label + ", whose unit is " + (unit_name != nullptr ? unit_name : "not the metre"));
  }
  char* wkt = nullptr;
  const char* wkt1[] = {"FORMAT=WKT1_GDAL", nullptr};
  if (srs.exportToWkt(&wkt, wkt1) != OGRERR_NONE || wkt == nullptr) {
    CPLFree(wkt);
    wkt = nullptr;
    const char* wkt2[] = {"FORMAT=WKT2_2019", nullptr};
    if (srs.exportToWkt(&wkt, wkt2) != OGRERR_NONE || wkt == nullptr) {
      CPLFree(wkt);
      Reject(where, epsg, label + ", which GDAL cannot write as WKT");
    }
  }
  std::string text = wkt;
  CPLFree(wkt);
  return text;
}

}  // namespace heron
