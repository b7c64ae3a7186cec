// Georeference: fixed axes -> map coordinates, and the WKT of an EPSG code.

#include "heron/case/georeference.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "case/gis_module.hpp"
#include "heron/base/error.hpp"
#include "case/utm_crs.hpp"

namespace heron {
namespace {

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

bool Georeference::NorthUp() const {
  double s = 0.0, c = 0.0;
  BearingSinCos(x_axis_bearing_deg, s, c);
  return s == 1.0 && c == 0.0;
}

// The EPSG lookups are the GIS module's (GDAL/PROJ, loaded on first use),
// except for the UTM zones of WGS 84 and ETRS89, whose definitions are built
// in (utm_crs.hpp).

std::vector<CfAttribute> CfGridMapping(int epsg) {
  if (std::optional<BuiltInCrs> utm = BuiltInUtm(epsg)) return std::move(utm->grid_mapping);
  return gis::LoadModule().cf_grid_mapping(epsg);
}

std::vector<double> MapToLonLat(int epsg, const std::vector<MapPoint>& points) {
  return gis::LoadModule().map_to_lon_lat(epsg, points);
}

std::string CrsWkt(int epsg, const std::string& where) {
  if (epsg <= 0) Reject(where, epsg, "not an EPSG code");
  if (std::optional<BuiltInCrs> utm = BuiltInUtm(epsg)) return std::move(utm->wkt);
  gis::CrsLookup found = gis::LoadModule().crs_wkt(epsg);
  if (!found.problem.empty()) Reject(where, epsg, found.problem);
  return std::move(found.wkt);
}

}  // namespace heron
