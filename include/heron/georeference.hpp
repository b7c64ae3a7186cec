// Georeference of the fixed axes: where the origin X = Y = 0 lies on a map and
// which way +X points, in a projected CRS named by its EPSG code.
//
// Fixed axes are right-handed with Z up, so +Y points 90 degrees
// anticlockwise from +X seen from above: with a bearing of 90 (+X east),
// +Y is north and a fixed-axes point (X, Y) sits at
// (easting + X, northing + Y).
#pragma once

#include <string>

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
};

// sin and cos of a bearing in degrees, exact (0, +-1) at multiples of 90.
void BearingSinCos(double bearing_deg, double& sin_b, double& cos_b);

// The OGC WKT of the projected CRS EPSG:<epsg> (WKT 1 as GDAL writes it, with
// AUTHORITY["EPSG", ...] nodes; WKT 2 (2019) for a CRS that WKT 1 cannot
// express), from the PROJ database through GDAL's OGRSpatialReference.
// Throws heron::InputError naming the key `georeference.epsg` when the code
// is unknown, is not a projected CRS, or its linear unit is not the metre;
// `where` (the case file, say) prefixes the message when not empty:
//   "h34.toml: georeference.epsg: expected the EPSG code of a projected CRS
//    in metres, found 4326 (WGS 84, a geographic CRS)"
std::string CrsWkt(int epsg, const std::string& where = "");

}  // namespace heron
