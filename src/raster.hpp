// The raster of heron export: the field's grid as GDAL pixels, laid out as
// export.hpp describes (pixel centres at the grid points, as north-up as the
// grid allows, the geotransform in map or fixed-axes metres).
#pragma once

#include <string>
#include <vector>

#include "results_reader.hpp"

namespace heron {

struct Raster {
  int columns = 0, rows = 0;
  double transform[6] = {0, 1, 0, 0, 0, 1};  // GDAL geotransform
  std::vector<double> pixels;                // rows x columns, row-major
};

// Pixel centres at the grid points; rows and columns ordered as described in
// export.hpp; the geotransform in map (or fixed-axes) metres. `path` is the
// input file, for messages.
Raster LayOut(const Field& field, const std::string& path);

}  // namespace heron
