#include "export/raster.hpp"

#include <cmath>
#include <cstddef>
#include <stdexcept>

#include "heron/base/error.hpp"
#include "heron/case/georeference.hpp"

namespace heron {

Raster LayOut(const Field& field, const std::string& path) {
  Raster raster;
  raster.columns = static_cast<int>(field.x.size());
  raster.rows = static_cast<int>(field.y.size());
  const auto spacing = [&](const std::vector<double>& c, const char* axis) {
    if (c.size() < 2) return 0.0;
    const double step = (c.back() - c.front()) / static_cast<double>(c.size() - 1);
    const std::string where = path + ": /" + field.set + "/" + axis;
    if (!std::isfinite(step) || step == 0.0) {
      throw std::runtime_error(where + ": expected distinct, evenly spaced coordinates");
    }
    for (std::size_t i = 1; i < c.size(); ++i) {
      const double d = c[i] - c[i - 1];
      if (std::abs(d - step) > 1e-6 * std::abs(step)) {
        throw std::runtime_error(where + ": expected evenly spaced coordinates (one pixel size), "
                                 "found steps of " + FormatNumber(step) + " and " +
                                 FormatNumber(d) + " m");
      }
    }
    return step;
  };
  double dx = spacing(field.x, "x");
  double dy = spacing(field.y, "y");
  if (dx == 0.0 && dy == 0.0) {
    ThrowInputError(path, "/" + field.set, "a grid of at least 2 points along x or y",
                    "a single point");
  }
  if (dx == 0.0) dx = std::abs(dy);  // one column: square pixels
  if (dy == 0.0) dy = std::abs(dx);  // one row

  const Georeference geo = field.georeferenced ? field.georeference : Georeference{};
  double s = 1.0, c = 0.0;
  BearingSinCos(geo.x_axis_bearing_deg, s, c);
  // Map steps of +i (x) and +j (y): dx (s, c) and dy (-c, s).
  const double tiny = 1e-12;
  const bool flip_rows = dy * s > tiny * std::abs(dy);          // rows would run northwards
  const bool flip_columns = dx * s < -tiny * std::abs(dx);      // columns would run westwards
  const double column_step = flip_columns ? -dx : dx;           // fixed-axes x per column
  const double row_step = flip_rows ? -dy : dy;                 // fixed-axes y per row
  const double x_corner = (flip_columns ? field.x.back() : field.x.front()) - column_step / 2;
  const double y_corner = (flip_rows ? field.y.back() : field.y.front()) - row_step / 2;
  const MapPoint corner = geo.ToMap(x_corner, y_corner);
  raster.transform[0] = corner.easting;
  raster.transform[1] = column_step * s;
  raster.transform[2] = -row_step * c;
  raster.transform[3] = corner.northing;
  raster.transform[4] = column_step * c;
  raster.transform[5] = row_step * s;

  const std::size_t nx = field.x.size(), ny = field.y.size();
  raster.pixels.resize(nx * ny);
  for (std::size_t r = 0; r < ny; ++r) {
    const std::size_t j = flip_rows ? ny - 1 - r : r;
    for (std::size_t col = 0; col < nx; ++col) {
      const std::size_t i = flip_columns ? nx - 1 - col : col;
      const double v = field.values[j * nx + i];
      raster.pixels[r * nx + col] = v == field.fill ? kRasterNoData : v;
    }
  }
  return raster;
}

}  // namespace heron
