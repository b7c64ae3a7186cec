// Georeference of the fixed axes: where the origin X = Y = 0 lies on a map and
// which way +X points, in a projected CRS named by its EPSG code.
//
// Fixed axes are right-handed with Z up, so +Y points 90 degrees
// anticlockwise from +X seen from above: with a bearing of 90 (+X east),
// +Y is north and a fixed-axes point (X, Y) sits at
// (easting + X, northing + Y).
#pragma once

#include <string>
#include <vector>

namespace heron {

// Map coordinates in the CRS's own axes, m.
struct MapPoint {
  double easting = 0.0;   // m
  double northing = 0.0;  // m
};

struct Georeference {
  int epsg = 0;                     // EPSG code of a projected CRS in metres
  double easting = 0.0;             // map easting of the fixed-axes origin, m
  double northing = 0.0;            // map northing of the fixed-axes origin, m
  double x_axis_bearing_deg = 90.0; // map bearing of +X, degrees clockwise from grid north

  // Map coordinates of the fixed-axes ground point (x, y), m:
  //   E = easting  + x sin(b) - y cos(b)
  //   N = northing + x cos(b) + y sin(b),   b = x_axis_bearing_deg
  // Multiples of 90 degrees use exact sines and cosines (no 6e-17 terms).
  MapPoint ToMap(double x, double y) const;

  // True when +X points east and +Y north (bearing 90): then the grid's rows
  // and columns are lines of constant northing and easting, and its 1-D
  // coordinates can be map coordinates.
  bool NorthUp() const;
};

// One attribute of a CF grid mapping variable (CF-1.8 Appendix F): a text or
// a list of numbers.
struct CfAttribute {
  std::string name;
  std::string text;             // used when `numbers` is empty
  std::vector<double> numbers;  // degrees, metres or 1, as CF names them
};

// The CF grid mapping of EPSG:<epsg>: grid_mapping_name and the projection's
// CF parameters (transverse_mercator, lambert_conformal_conic with two
// standard parallels, polar_stereographic, mercator), the ellipsoid
// (semi_major_axis, inverse_flattening), the prime meridian and the CRS,
// datum and ellipsoid names, all read from the PROJ database through GDAL
// (the UTM zones of WGS 84 and ETRS89: the same, built in; src/case/utm_crs.hpp).
// A projection CF has no name for gives only the names and the ellipsoid (no
// grid_mapping_name); crs_wkt then carries the definition alone.
std::vector<CfAttribute> CfGridMapping(int epsg);

// Longitude and latitude (degrees east, north, on the CRS's own geographic
// CRS: WGS 84 for UTM) of map points of EPSG:<epsg>, by GDAL's
// OGRCoordinateTransformation (PROJ). Returns {lon_0, lat_0, lon_1, ...}.
// Throws std::runtime_error when PROJ cannot transform a point.
std::vector<double> MapToLonLat(int epsg, const std::vector<MapPoint>& points);

// sin and cos of a bearing in degrees, exact (0, +-1) at multiples of 90.
void BearingSinCos(double bearing_deg, double& sin_b, double& cos_b);

// The OGC WKT of the projected CRS EPSG:<epsg> (WKT 1 as GDAL writes it, with
// AUTHORITY["EPSG", ...] nodes; WKT 2 (2019) for a CRS that WKT 1 cannot
// express), from the PROJ database through GDAL's OGRSpatialReference
// (the UTM zones of WGS 84 and ETRS89: the same text, built in;
// src/case/utm_crs.hpp).
// Throws heron::InputError naming the key `georeference.epsg` when the code
// is unknown, is not a projected CRS, or its linear unit is not the metre;
// `where` (the case file, say) prefixes the message when not empty:
//   "h34.toml: georeference.epsg: expected the EPSG code of a projected CRS
//    in metres, found 4326 (WGS 84, a geographic CRS)"
std::string CrsWkt(int epsg, const std::string& where = "");

}  // namespace heron
