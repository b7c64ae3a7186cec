// The raster of heron export: the field's grid as GDAL pixels, laid out as
// export.hpp describes (pixel centres at the grid points, as north-up as the
// grid allows, the geotransform in map or fixed-axes metres).
#pragma once

#include <string>
#include <vector>

#include "export/results_reader.hpp"

namespace heron {

// The rasters' nodata value: far outside any level in dB, and exact in
// every reader (GIS tools mishandle netCDF's 9.97e36 fill).
constexpr double kRasterNoData = -9999.0;

struct Raster {
  int columns = 0, rows = 0;
  double transform[6] = {0, 1, 0, 0, 0, 1};  // GDAL geotransform
  std::vector<double> pixels;                // rows x columns, row-major; kRasterNoData: no level
};

// Pixel centres at the grid points; rows and columns ordered as described in
// export.hpp; the geotransform in map (or fixed-axes) metres. `path` is the
// input file, for messages.
Raster LayOut(const Field& field, const std::string& path);

}  // namespace heron
