// The GIS module's EPSG lookups (GDAL/PROJ); georeference.hpp documents
// CfGridMapping and MapToLonLat, module.hpp CrsLookup.
#pragma once

#include <vector>

#include "heron/case/georeference.hpp"
#include "case/gis_module.hpp"

namespace heron::gis {

CrsLookup CrsWkt(int epsg);
std::vector<CfAttribute> CfGridMapping(int epsg);
std::vector<double> MapToLonLat(int epsg, const std::vector<MapPoint>& points);

}  // namespace heron::gis
