// The datasets and attributes both HDF5 writers share (src/output/hdf5/variables.hpp).

#include "output/hdf5/variables.hpp"
#include "output/hdf5/trim_group.hpp"

#include <hdf5_hl.h>

#include "heron/levels/bands.hpp"

#include <algorithm>
#include <numeric>
#include <utility>

namespace heron {

Hdf5Handle CreateDataset(const Hdf5Checker& check, hid_t loc, const std::string& name,
                         const std::vector<hsize_t>& dims, const char* units, const std::string& long_name,
                         const DatasetLayout& layout) {
  const int rank = static_cast<int>(dims.size());
  const Hdf5Handle space(check.Check(H5Screate_simple(rank, dims.data(), nullptr), name), H5Sclose);
  const Hdf5Handle dcpl(check.Check(H5Pcreate(H5P_DATASET_CREATE), name), H5Pclose);
  // Chunks of at most 1 x 64 x 256: one harmonic of a map tile.
  std::vector<hsize_t> chunk(dims);
  if (rank >= 1) chunk[rank - 1] = std::min<hsize_t>(dims[rank - 1], rank == 1 ? 16384 : 256);
  if (rank >= 2) chunk[rank - 2] = std::min<hsize_t>(dims[rank - 2], kGridChunkRows);
  if (rank == 3) chunk[0] = 1;
  if (rank == 2 && !layout.grid) {
    chunk[0] = 1;
    chunk[1] = std::min<hsize_t>(dims[1], 16384);
  }
  bool empty = false;
  for (hsize_t d : dims) empty = empty || d == 0;
  if (!empty) {
    check.Check(H5Pset_chunk(dcpl, rank, chunk.data()), name);
    if (layout.compression > 0) {
      check.Check(H5Pset_shuffle(dcpl), name);
      check.Check(H5Pset_deflate(dcpl, static_cast<unsigned>(layout.compression)), name);
    }
  }
  const bool fill = layout.fill && !layout.integer;
  if (fill) check.Check(H5Pset_fill_value(dcpl, H5T_NATIVE_DOUBLE, &*layout.fill), name);
  Hdf5Handle set(check.Check(H5Dcreate2(loc, name.c_str(), layout.integer ? H5T_STD_I32LE : H5T_IEEE_F64LE, space,
                                        H5P_DEFAULT, dcpl, H5P_DEFAULT),
                             name),
                 H5Dclose);
  check.WriteStringAttribute(set, "units", units);
  check.WriteStringAttribute(set, "long_name", long_name);
  if (fill) check.WriteDoubleAttribute(set, "_FillValue", {*layout.fill});
  return set;
}

void WriteRunAttributes(const Hdf5Checker& c, hid_t file, const Case& rc, Mode mode, const std::string& history) {
  c.WriteStringAttribute(file, "Conventions", "CF-1.8");
  c.WriteStringAttribute(file, "title", rc.title.empty() ? rc.source_name : rc.title);
  c.WriteStringAttribute(file, "source", std::string("heron ") + ProgramVersion());
  c.WriteStringAttribute(file, "history", history);
  c.WriteStringAttribute(file, "program", "heron");
  c.WriteStringAttribute(file, "version", ProgramVersion());
  c.WriteStringAttribute(file, "mode", ToString(mode));
  c.WriteStringAttribute(file, "case_file", rc.source_name);
  c.WriteStringAttribute(file, "case_format", rc.source_format);
  c.WriteStringAttribute(file, "case_text", rc.source_text);
  WriteTrimGroup(c, file, rc);
}

namespace {

void Attach(const Hdf5Checker& c, hid_t set, hid_t scale, unsigned dim, const std::string& name) {
  c.Check(H5DSattach_scale(set, scale, dim), "dimension scale of " + name);
}

// A 1-D coordinate dataset made a dimension scale.
Hdf5Handle Scale(CoordinateWriter& w, hid_t group, const std::string& name, const std::vector<double>& values,
                 const char* units, const std::string& long_name) {
  Hdf5Handle h = w.Create(group, name, {values.size()}, units, long_name);
  w.Write(h, {values.size()}, values, name);
  w.checker().Check(H5DSset_scale(h, name.c_str()), name + " scale");
  return h;
}

// Map coordinates of every point of a grid, row-major (y, x). North-up the
// bearing's sine and cosine are exactly 1 and 0 (BearingSinCos), so a row's
// eastings are easting + x_i and a column's northings northing + y_j.
void GridToMap(const Georeference& geo, const ObserverSet& set, std::vector<double>& e, std::vector<double>& n) {
  const std::size_t nx = set.x.size(), ny = set.y.size();
  e.resize(nx * ny);
  n.resize(nx * ny);
  for (std::size_t iy = 0; iy < ny; ++iy)
    for (std::size_t ix = 0; ix < nx; ++ix) {
      const MapPoint m = geo.ToMap(set.x[ix], set.y[iy]);
      e[iy * nx + ix] = m.easting;
      n[iy * nx + ix] = m.northing;
    }
}

constexpr const char* kXName = "X, fixed axes (Z up)";
constexpr const char* kYName = "Y, fixed axes (90 degrees anticlockwise from X)";

}  // namespace

GridScales WriteGridScales(CoordinateWriter& w, hid_t group, const ObserverSet& set,
                           const std::optional<Georeference>& geo) {
  const Hdf5Checker& c = w.checker();
  GridScales scales;
  scales.map_axes = geo && geo->NorthUp();
  if (!scales.map_axes) {
    scales.columns = Scale(w, group, "x", set.x, "m", kXName);
    scales.rows = Scale(w, group, "y", set.y, "m", kYName);
    c.WriteStringAttribute(scales.columns, "axis", "X");
    c.WriteStringAttribute(scales.rows, "axis", "Y");
    return scales;
  }
  // +X east, +Y north: column i and row j are at (easting + x_i, northing +
  // y_j), 1-D, and these become the dimensions.
  const std::size_t nx = set.x.size(), ny = set.y.size();
  std::vector<double> e2, n2;
  GridToMap(*geo, set, e2, n2);
  std::vector<double> e(e2.begin(), e2.begin() + static_cast<std::ptrdiff_t>(nx)), n(ny);
  for (std::size_t j = 0; j < ny; ++j) n[j] = n2[j * nx];
  const std::string crs = " (EPSG:" + std::to_string(geo->epsg) + ")";
  scales.columns = w.Create(group, "easting", {nx}, "m", "map easting" + crs);
  w.Write(scales.columns, {nx}, e, "easting");
  scales.rows = w.Create(group, "northing", {ny}, "m", "map northing" + crs);
  w.Write(scales.rows, {ny}, n, "northing");
  c.WriteStringAttribute(scales.columns, "standard_name", "projection_x_coordinate");
  c.WriteStringAttribute(scales.rows, "standard_name", "projection_y_coordinate");
  c.WriteStringAttribute(scales.columns, "axis", "X");
  c.WriteStringAttribute(scales.rows, "axis", "Y");
  c.Check(H5DSset_scale(scales.columns, "easting"), "easting scale");
  c.Check(H5DSset_scale(scales.rows, "northing"), "northing scale");
  // The fixed axes stay, as auxiliary coordinates on the same dimensions.
  Hdf5Handle hx = w.Create(group, "x", {nx}, "m", kXName);
  w.Write(hx, {nx}, set.x, "x");
  Attach(c, hx, scales.columns, 0, "x");
  Hdf5Handle hy = w.Create(group, "y", {ny}, "m", kYName);
  w.Write(hy, {ny}, set.y, "y");
  Attach(c, hy, scales.rows, 0, "y");
  return scales;
}

Hdf5Handle WriteObserverScale(CoordinateWriter& w, hid_t group, const ObserverSet& set) {
  const Hdf5Checker& c = w.checker();
  const std::size_t n = set.size();
  std::vector<int> numbers(n);
  std::iota(numbers.begin(), numbers.end(), 1);
  Hdf5Handle scale = w.Create(group, "observer", {n}, "1", "observer number within the set", true);
  w.Write(scale, {n}, std::move(numbers), "observer");
  c.Check(H5DSset_scale(scale, "observer"), "observer scale");
  for (int i = 0; i < 3; ++i) {
    std::vector<double> column(n);
    for (std::size_t j = 0; j < n; ++j) column[j] = set.Position(j)[i];
    const std::string name(1, "xyz"[i]);
    Hdf5Handle h = w.Create(group, name, {n}, "m", std::string("observer ") + "XYZ"[i] + ", fixed axes (Z up)");
    w.Write(h, {n}, std::move(column), name);
    Attach(c, h, scale, 0, name);
  }
  return scale;
}

Hdf5Handle WriteBandScale(CoordinateWriter& w, hid_t group) {
  const Hdf5Checker& c = w.checker();
  const hsize_t nb = static_cast<hsize_t>(kNumBands);
  std::vector<int> numbers(kNumBands);
  std::vector<double> nominal(kNumBands);
  for (int b = 0; b < kNumBands; ++b) {
    numbers[static_cast<std::size_t>(b)] = b + kFirstBandNumber;
    nominal[static_cast<std::size_t>(b)] = NominalBandHz(b);
  }
  Hdf5Handle scale = w.Create(group, "band", {nb}, "1",
                              "one-third-octave band number n (IEC 61260-1 base 10: centre 1000 * 10^(n/10) Hz, "
                              "edges centre * 10^(-+1/20))",
                              true);
  w.Write(scale, {nb}, std::move(numbers), "band");
  c.Check(H5DSset_scale(scale, "band"), "band scale");
  Hdf5Handle hz = w.Create(group, "band_hz", {nb}, "Hz", "nominal centre frequency of the one-third-octave band");
  w.Write(hz, {nb}, std::move(nominal), "band_hz");
  Attach(c, hz, scale, 0, "band_hz");
  return scale;
}

void WriteMapCoordinates(CoordinateWriter& w, hid_t group, const ObserverSet& set, const Georeference& geo,
                         const std::string& origin, const GridScales& scales) {
  const Hdf5Checker& c = w.checker();
  const int zero = 0;
  const Hdf5Handle space(c.Check(H5Screate(H5S_SCALAR), "crs"), H5Sclose);
  Hdf5Handle crs(
      c.Check(H5Dcreate2(group, "crs", H5T_STD_I32LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "crs"),
      H5Dclose);
  // Written by every rank alike under MPI: the same value everywhere.
  c.Check(H5Dwrite(crs, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, &zero), "crs");
  // CF grid mapping (CF-1.8 section 5.6, Appendix F); GDAL reads crs_wkt or
  // spatial_ref first, other CF readers the parameters.
  for (const CfAttribute& a : CfGridMapping(geo.epsg)) {
    if (a.numbers.empty()) {
      c.WriteStringAttribute(crs, a.name, a.text);
    } else {
      c.WriteDoubleAttribute(crs, a.name, a.numbers);
    }
  }
  c.WriteStringAttribute(crs, "epsg_code", "EPSG:" + std::to_string(geo.epsg));
  const std::string wkt = CrsWkt(geo.epsg, origin);
  c.WriteStringAttribute(crs, "crs_wkt", wkt);
  c.WriteStringAttribute(crs, "spatial_ref", wkt);
  // HERON's own (not CF's false_easting, the projection's): where the
  // fixed-axes origin lies on the map and which way +X points.
  c.WriteDoubleAttribute(crs, "false_easting_m", {geo.easting});
  c.WriteDoubleAttribute(crs, "false_northing_m", {geo.northing});
  c.WriteDoubleAttribute(crs, "x_axis_bearing_deg", {geo.x_axis_bearing_deg});
  if (set.kind != ObserverSetKind::kGrid || scales.map_axes) return;
  // A rotated grid: x, y are fixed-axes metres, map coordinates only up to
  // the origin offset and the bearing, and there are no 1-D map
  // coordinates: easting, northing, longitude and latitude of every point,
  // which GDAL offers as geolocation arrays.
  const std::size_t nx = set.x.size(), ny = set.y.size();
  std::vector<double> e, n;
  GridToMap(geo, set, e, n);
  std::vector<MapPoint> points(nx * ny);
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = MapPoint{e[i], n[i]};
  const std::vector<hsize_t> dims{ny, nx};
  const auto coordinate = [&](const char* name, const char* units, const char* long_name, const char* standard_name,
                              std::vector<double> values) {
    Hdf5Handle h = w.Create(group, name, dims, units, long_name);
    c.WriteStringAttribute(h, "standard_name", standard_name);
    w.Write(h, dims, std::move(values), name);
    return h;
  };
  Hdf5Handle he = coordinate("easting", "m", "map easting", "projection_x_coordinate", std::move(e));
  Hdf5Handle hn = coordinate("northing", "m", "map northing", "projection_y_coordinate", std::move(n));
  const std::vector<double> lon_lat = MapToLonLat(geo.epsg, points);
  std::vector<double> lon(points.size()), lat(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    lon[i] = lon_lat[2 * i];
    lat[i] = lon_lat[2 * i + 1];
  }
  Hdf5Handle hlon = coordinate("lon", "degrees_east", "longitude", "longitude", std::move(lon));
  Hdf5Handle hlat = coordinate("lat", "degrees_north", "latitude", "latitude", std::move(lat));
  w.Flush();  // before the handles close
  for (Hdf5Handle* h : {&he, &hn, &hlon, &hlat}) {
    Attach(c, *h, scales.rows, 0, "map coordinates");
    Attach(c, *h, scales.columns, 1, "map coordinates");
  }
}

void WriteDataCoordinates(const Hdf5Checker& c, hid_t set, bool grid, bool map_axes, bool georeferenced,
                          const char* list_coordinates, bool on_bands) {
  const auto coordinates = [&](std::string names) {
    if (on_bands) names += names.empty() ? "band_hz" : " band_hz";
    if (!names.empty()) c.WriteStringAttribute(set, "coordinates", names.c_str());
  };
  if (!grid) {
    coordinates(list_coordinates);
    return;
  }
  if (!georeferenced) {
    coordinates("");
    return;
  }
  if (map_axes) {
    c.WriteStringAttribute(set, "grid_mapping", "crs");
    coordinates("x y");
    return;
  }
  // A rotated grid: its dimensions are the fixed axes, not map axes, so the
  // mapping applies to the 2-D easting and northing only (CF-1.8 5.6's
  // extended form); GDAL then offers lon, lat as geolocation arrays.
  c.WriteStringAttribute(set, "grid_mapping", "crs: easting northing");
  coordinates("easting northing lon lat");
}

Hdf5Handle DirectCoordinateWriter::Create(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims,
                                          const char* units, const std::string& long_name, bool integer) {
  return CreateDataset(check_, loc, name, dims, units, long_name, DatasetLayout{compression_, true, integer, {}});
}

void DirectCoordinateWriter::Write(hid_t set, const std::vector<hsize_t>& /*dims*/, std::vector<double> values,
                                   const std::string& name) {
  if (!values.empty()) check_.Check(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), name);
}

void DirectCoordinateWriter::Write(hid_t set, const std::vector<hsize_t>& /*dims*/, std::vector<int> values,
                                   const std::string& name) {
  if (!values.empty()) check_.Check(H5Dwrite(set, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), name);
}

}  // namespace heron
