// The EPSG lookups of a georeference, through GDAL's OGRSpatialReference
// (the PROJ database): the CRS's WKT, its CF grid mapping and map points'
// longitude and latitude (georeference.hpp documents each).

#include "export/gis/crs.hpp"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace heron::gis {
namespace {

// Silences GDAL/PROJ's own error printing while a lookup runs: the failure
// is reported once, by the caller.
class QuietGdalErrors {
 public:
  QuietGdalErrors() { CPLPushErrorHandler(CPLQuietErrorHandler); }
  ~QuietGdalErrors() { CPLPopErrorHandler(); }
  QuietGdalErrors(const QuietGdalErrors&) = delete;
  QuietGdalErrors& operator=(const QuietGdalErrors&) = delete;
};

// EPSG:<epsg> from the PROJ database (the code was checked when the case was read).
OGRSpatialReference LoadEpsg(int epsg) {
  QuietGdalErrors quiet;
  OGRSpatialReference srs;
  if (srs.importFromEPSG(epsg) != OGRERR_NONE) {
    throw std::runtime_error("EPSG:" + std::to_string(epsg) + " is unknown to the PROJ database");
  }
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return srs;
}

}  // namespace

std::vector<CfAttribute> CfGridMapping(int epsg) {
  const OGRSpatialReference srs = LoadEpsg(epsg);
  std::vector<CfAttribute> out;
  const auto number = [&](const char* name, double value) { out.push_back({name, "", {value}}); };
  const auto parameter = [&](const char* cf, const char* wkt, double fallback = 0.0) {
    number(cf, srs.GetNormProjParm(wkt, fallback));
  };
  // CF-1.8 Appendix F; the WKT 1 projection names and parameters are GDAL's.
  const char* method = srs.GetAttrValue("PROJECTION");
  const std::string projection = method != nullptr ? method : "";
  if (projection == SRS_PT_TRANSVERSE_MERCATOR) {
    out.push_back({"grid_mapping_name", "transverse_mercator", {}});
    parameter("scale_factor_at_central_meridian", SRS_PP_SCALE_FACTOR, 1.0);
    parameter("longitude_of_central_meridian", SRS_PP_CENTRAL_MERIDIAN);
    parameter("latitude_of_projection_origin", SRS_PP_LATITUDE_OF_ORIGIN);
  } else if (projection == SRS_PT_LAMBERT_CONFORMAL_CONIC_2SP) {
    out.push_back({"grid_mapping_name", "lambert_conformal_conic", {}});
    out.push_back({"standard_parallel", "",
                   {srs.GetNormProjParm(SRS_PP_STANDARD_PARALLEL_1, 0.0),
                    srs.GetNormProjParm(SRS_PP_STANDARD_PARALLEL_2, 0.0)}});
    parameter("longitude_of_central_meridian", SRS_PP_CENTRAL_MERIDIAN);
    parameter("latitude_of_projection_origin", SRS_PP_LATITUDE_OF_ORIGIN);
  } else if (projection == SRS_PT_POLAR_STEREOGRAPHIC) {
    out.push_back({"grid_mapping_name", "polar_stereographic", {}});
    const double origin = srs.GetNormProjParm(SRS_PP_LATITUDE_OF_ORIGIN, 90.0);
    parameter("straight_vertical_longitude_from_pole", SRS_PP_CENTRAL_MERIDIAN);
    number("latitude_of_projection_origin", origin < 0 ? -90.0 : 90.0);
    if (std::abs(origin) == 90.0) {
      parameter("scale_factor_at_projection_origin", SRS_PP_SCALE_FACTOR, 1.0);
    } else {
      number("standard_parallel", origin);  // variant B: the latitude of true scale
    }
  } else if (projection == SRS_PT_MERCATOR_1SP || projection == SRS_PT_MERCATOR_2SP) {
    out.push_back({"grid_mapping_name", "mercator", {}});
    parameter("longitude_of_projection_origin", SRS_PP_CENTRAL_MERIDIAN);
    if (projection == SRS_PT_MERCATOR_1SP) {
      parameter("scale_factor_at_projection_origin", SRS_PP_SCALE_FACTOR, 1.0);
    } else {
      parameter("standard_parallel", SRS_PP_STANDARD_PARALLEL_1);
    }
  }
  if (!out.empty()) {
    parameter("false_easting", SRS_PP_FALSE_EASTING);
    parameter("false_northing", SRS_PP_FALSE_NORTHING);
  }
  OGRErr status = OGRERR_NONE;
  number("semi_major_axis", srs.GetSemiMajor(&status));
  number("inverse_flattening", srs.GetInvFlattening(&status));
  number("longitude_of_prime_meridian", srs.GetPrimeMeridian());
  const auto name = [&](const char* cf, const char* value) {
    if (value != nullptr) out.push_back({cf, value, {}});
  };
  name("projected_crs_name", srs.GetName());
  name("geographic_crs_name", srs.GetAttrValue("GEOGCS"));
  name("horizontal_datum_name", srs.GetAttrValue("DATUM"));
  name("reference_ellipsoid_name", srs.GetAttrValue("SPHEROID"));
  name("prime_meridian_name", srs.GetAttrValue("PRIMEM"));
  return out;
}

std::vector<double> MapToLonLat(int epsg, const std::vector<MapPoint>& points) {
  const OGRSpatialReference projected = LoadEpsg(epsg);
  std::unique_ptr<OGRSpatialReference> geographic(projected.CloneGeogCS());
  if (!geographic) throw std::runtime_error("EPSG:" + std::to_string(epsg) + " has no geographic CRS");
  geographic->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);  // longitude first
  QuietGdalErrors quiet;
  std::unique_ptr<OGRCoordinateTransformation> transform(
      OGRCreateCoordinateTransformation(&projected, geographic.get()));
  if (!transform) {
    throw std::runtime_error("PROJ cannot transform EPSG:" + std::to_string(epsg) + " to longitude, latitude");
  }
  std::vector<double> lon(points.size()), lat(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    lon[i] = points[i].easting;
    lat[i] = points[i].northing;
  }
  std::vector<int> ok(points.size(), 0);
  if (!points.empty() &&
      !transform->Transform(points.size(), lon.data(), lat.data(), nullptr, ok.data())) {
    throw std::runtime_error("PROJ cannot transform the map points of EPSG:" + std::to_string(epsg) +
                             " to longitude, latitude");
  }
  std::vector<double> out(2 * points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!ok[i] || !std::isfinite(lon[i]) || !std::isfinite(lat[i])) {
      throw std::runtime_error("PROJ cannot transform the map point (" + std::to_string(points[i].easting) + ", " +
                               std::to_string(points[i].northing) + ") of EPSG:" + std::to_string(epsg));
    }
    out[2 * i] = lon[i];
    out[2 * i + 1] = lat[i];
  }
  return out;
}

CrsLookup CrsWkt(int epsg) {
  QuietGdalErrors quiet;
  OGRSpatialReference srs;
  if (srs.importFromEPSG(epsg) != OGRERR_NONE) return {"", "unknown to the PROJ database"};
  const char* name = srs.GetName();
  const std::string label = name != nullptr ? name : "unnamed";
  if (!srs.IsProjected()) {
    return {"", label + (srs.IsGeographic() ? ", a geographic CRS" : ", not a projected CRS")};
  }
  const char* unit_name = nullptr;
  const double metres_per_unit = srs.GetLinearUnits(&unit_name);
  if (std::abs(metres_per_unit - 1.0) > 1e-12) {
    return {"", label + ", whose unit is " + (unit_name != nullptr ? unit_name : "not the metre")};
  }
  char* wkt = nullptr;
  const char* wkt1[] = {"FORMAT=WKT1_GDAL", nullptr};
  if (srs.exportToWkt(&wkt, wkt1) != OGRERR_NONE || wkt == nullptr) {
    CPLFree(wkt);
    wkt = nullptr;
    const char* wkt2[] = {"FORMAT=WKT2_2019", nullptr};
    if (srs.exportToWkt(&wkt, wkt2) != OGRERR_NONE || wkt == nullptr) {
      CPLFree(wkt);
      return {"", label + ", which GDAL cannot write as WKT"};
    }
  }
  CrsLookup found{wkt, ""};
  CPLFree(wkt);
  return found;
}

}  // namespace heron::gis
