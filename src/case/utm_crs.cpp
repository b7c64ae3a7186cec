#include "case/utm_crs.hpp"

#include <string>

namespace heron {
namespace {

// A geodetic datum as the EPSG registry names it (WKT 1 names, GDAL's).
struct Datum {
  const char* geographic_crs;  // GEOGCS
  const char* datum;           // DATUM
  const char* ellipsoid;       // SPHEROID
  const char* inverse_flattening_text;
  double inverse_flattening;
  const char* ellipsoid_code;
  const char* datum_code;
  const char* geographic_code;
};

constexpr Datum kWgs84{"WGS 84", "WGS_1984", "WGS 84", "298.257223563", 298.257223563, "7030", "6326", "4326"};
constexpr Datum kEtrs89{"ETRS89", "European_Terrestrial_Reference_System_1989", "GRS 1980", "298.257222101",
                        298.257222101, "7019", "6258", "4258"};

std::string Quoted(const std::string& text) { return "\"" + text + "\""; }
std::string Authority(const char* code) { return "AUTHORITY[\"EPSG\"," + Quoted(code) + "]"; }

}  // namespace

std::optional<BuiltInCrs> BuiltInUtm(int epsg) {
  const Datum* datum = nullptr;
  int zone = 0;
  bool north = true;
  if (epsg >= 32601 && epsg <= 32660) {
    datum = &kWgs84, zone = epsg - 32600;
  } else if (epsg >= 32701 && epsg <= 32760) {
    datum = &kWgs84, zone = epsg - 32700, north = false;
  } else if (epsg >= 25828 && epsg <= 25837) {  // 38N is deprecated in the registry: left to PROJ
    datum = &kEtrs89, zone = epsg - 25800;
  } else {
    return std::nullopt;
  }
  // EPSG's UTM method: central meridian 6 zone - 183 degrees, scale 0.9996,
  // false easting 500 km, false northing 10,000 km in the southern zones.
  const int meridian = 6 * zone - 183;
  const int false_northing = north ? 0 : 10000000;
  const std::string name =
      std::string(datum->geographic_crs) + " / UTM zone " + std::to_string(zone) + (north ? "N" : "S");
  const std::string geogcs =
      "GEOGCS[" + Quoted(datum->geographic_crs) + ",DATUM[" + Quoted(datum->datum) + ",SPHEROID[" +
      Quoted(datum->ellipsoid) + ",6378137," + datum->inverse_flattening_text + "," +
      Authority(datum->ellipsoid_code) + "]," + Authority(datum->datum_code) + "],PRIMEM[\"Greenwich\",0," +
      Authority("8901") + "],UNIT[\"degree\",0.0174532925199433," + Authority("9122") + "]," +
      Authority(datum->geographic_code) + "]";
  BuiltInCrs crs;
  crs.wkt = "PROJCS[" + Quoted(name) + "," + geogcs +
            ",PROJECTION[\"Transverse_Mercator\"],PARAMETER[\"latitude_of_origin\",0],"
            "PARAMETER[\"central_meridian\"," +
            std::to_string(meridian) +
            "],PARAMETER[\"scale_factor\",0.9996],PARAMETER[\"false_easting\",500000],"
            "PARAMETER[\"false_northing\"," +
            std::to_string(false_northing) + "],UNIT[\"metre\",1," + Authority("9001") +
            "],AXIS[\"Easting\",EAST],AXIS[\"Northing\",NORTH]," + Authority(std::to_string(epsg).c_str()) + "]";
  crs.grid_mapping = {
      {"grid_mapping_name", "transverse_mercator", {}},
      {"scale_factor_at_central_meridian", "", {0.9996}},
      {"longitude_of_central_meridian", "", {static_cast<double>(meridian)}},
      {"latitude_of_projection_origin", "", {0.0}},
      {"false_easting", "", {500000.0}},
      {"false_northing", "", {static_cast<double>(false_northing)}},
      {"semi_major_axis", "", {6378137.0}},
      {"inverse_flattening", "", {datum->inverse_flattening}},
      {"longitude_of_prime_meridian", "", {0.0}},
      {"projected_crs_name", name, {}},
      {"geographic_crs_name", datum->geographic_crs, {}},
      {"horizontal_datum_name", datum->datum, {}},
      {"reference_ellipsoid_name", datum->ellipsoid, {}},
      {"prime_meridian_name", "Greenwich", {}},
  };
  return crs;
}

}  // namespace heron
