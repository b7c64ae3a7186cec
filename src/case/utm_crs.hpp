// The UTM zones of WGS 84 (EPSG:32601-32660 north, 32701-32760 south) and of
// ETRS89 (EPSG:25828-25837, zones 28N-37N, Europe's), the CRSs of most
// georeferenced cases, without the PROJ database: their WKT 1 and CF grid
// mapping exactly as the GIS module gives them (GDAL's OGRSpatialReference),
// built from the zone and the datum. Loading GDAL's ~110 shared libraries
// and querying PROJ's SQLite database cost a georeferenced run ~285 M
// instructions, more than a 3,000-observer footprint's HDF5 output; with
// these a north-up grid in a UTM zone never loads the module.
// tests/e2e/gis_test.cpp compares all 130 codes with the module's answers,
// character for character and bit for bit.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "heron/case/georeference.hpp"

namespace heron {

struct BuiltInCrs {
  std::string wkt;                        // as CrsWkt returns it
  std::vector<CfAttribute> grid_mapping;  // as CfGridMapping returns it, in its order
};

// The definition of EPSG:<epsg> when it is one of the UTM codes above, else nothing.
std::optional<BuiltInCrs> BuiltInUtm(int epsg);

}  // namespace heron
