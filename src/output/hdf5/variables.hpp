// What both HDF5 writers (the snapshot sink, src/output/hdf5/sink.cpp; the flyover
// sink, src/flyover/sinks.cpp) write alike: the run's root attributes,
// chunked datasets with units and long_name, a set's coordinates and, for a
// georeferenced case, its CF map coordinates (docs/OUTPUT-FORMAT.md).
//
//   const GridScales scales = WriteGridScales(writer, group, set, rc.georeference);
//   if (rc.georeference) WriteMapCoordinates(writer, group, set, *rc.georeference, rc.georeference_origin, scales);
//   WriteDataCoordinates(checker, dataset, shape.grid, scales.map_axes, georeferenced, "x y z");
#pragma once

#include <hdf5.h>

#include <optional>
#include <string>
#include <vector>

#include "output/hdf5/handle.hpp"
#include "heron/case/case.hpp"
#include "heron/case/georeference.hpp"
#include "heron/case/observers.hpp"
#include "heron/case/model_options.hpp"
#include "heron/output/sinks.hpp"

namespace heron {

// The fill value of every data variable (netCDF's default for doubles;
// docs/OUTPUT-FORMAT.md): where a level is missing, and in _FillValue.
inline constexpr double kDataFillValue = 9.969209968386869e36;

// How a dataset is stored: chunks of at most 64 x 256 points of a grid (one
// harmonic of a map tile) or 16,384 observers, shuffled and deflated unless
// `compression` is 0.
struct DatasetLayout {
  int compression = kDefaultHdf5Compression;
  bool grid = true;                  // a 2-D dataset is (rows, columns), else (harmonic, observer)
  bool integer = false;              // int32, else doubles
  std::optional<double> fill;        // a fill value (and its _FillValue attribute) for doubles
};

// A dataset with units and long_name (a failure names `name`).
Hdf5Handle CreateDataset(const Hdf5Checker& check, hid_t loc, const std::string& name,
                         const std::vector<hsize_t>& dims, const char* units, const std::string& long_name,
                         const DatasetLayout& layout);

// The root attributes every HERON file opens with: CF-1.8, what wrote it
// and from which case.
void WriteRunAttributes(const Hdf5Checker& check, hid_t file, const Case& rotor_case, Mode mode,
                        const std::string& history);

// How a sink fills the small coordinate datasets: the snapshot sink's
// writes are collective under MPI and its 2-D ones go through its chunk
// writer; the flyover sink writes them at once.
class CoordinateWriter {
 public:
  virtual ~CoordinateWriter() = default;
  virtual const Hdf5Checker& checker() const = 0;
  // A dataset (no fill value) with units and long_name.
  virtual Hdf5Handle Create(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims, const char* units,
                            const std::string& long_name, bool integer = false) = 0;
  // The whole dataset's values (row-major over `dims`); 2-D ones may be
  // kept until Flush.
  virtual void Write(hid_t set, const std::vector<hsize_t>& dims, std::vector<double> values,
                     const std::string& name) = 0;
  virtual void Write(hid_t set, const std::vector<hsize_t>& dims, std::vector<int> values,
                     const std::string& name) = 0;
  // Writes what Write kept (before the datasets close or get scales).
  virtual void Flush() {}
};

// A CoordinateWriter that creates every dataset chunked and deflated with
// `compression`, without fill, and writes it whole at once (the flyover and
// operations sinks).
class DirectCoordinateWriter : public CoordinateWriter {
 public:
  DirectCoordinateWriter(const std::string& what, int compression) : check_(what, true), compression_(compression) {}
  const Hdf5Checker& checker() const override { return check_; }
  Hdf5Handle Create(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims, const char* units,
                    const std::string& long_name, bool integer = false) override;
  void Write(hid_t set, const std::vector<hsize_t>& dims, std::vector<double> values,
             const std::string& name) override;
  void Write(hid_t set, const std::vector<hsize_t>& dims, std::vector<int> values, const std::string& name) override;

 protected:
  Hdf5Checker check_;
  int compression_ = kDefaultHdf5Compression;
};

// A grid set's dimension scales. North-up georeferenced (+X east, +Y
// north): map easting (columns) and northing (rows), with x and y as
// auxiliary coordinates on them, so GIS readers place the grid; else x, y.
struct GridScales {
  Hdf5Handle columns, rows;
  bool map_axes = false;
};
GridScales WriteGridScales(CoordinateWriter& writer, hid_t group, const ObserverSet& set,
                           const std::optional<Georeference>& geo);

// A list's (or sphere's) dimension scale `observer` (1..n) and its x, y, z.
Hdf5Handle WriteObserverScale(CoordinateWriter& writer, hid_t group, const ObserverSet& set);

// The band dimension `band` (IEC 61260-1 band numbers n, -20 .. 13) and its
// coordinate variable `band_hz` (the nominal centres, Hz).
Hdf5Handle WriteBandScale(CoordinateWriter& writer, hid_t group);

// The set's grid mapping variable `crs` (CF-1.8 section 5.6, Appendix F;
// the WKT for GDAL; HERON's own origin and bearing) and, for a grid whose
// dimensions are not map axes (rotated), the 2-D easting, northing, lon and
// lat of every point on the grid's dimensions (GDAL's geolocation arrays).
void WriteMapCoordinates(CoordinateWriter& writer, hid_t group, const ObserverSet& set, const Georeference& geo,
                         const std::string& origin, const GridScales& scales);

// The CF attributes of a data variable on the set's dimensions: a list's
// `list_coordinates`; a georeferenced grid's grid_mapping and coordinates.
// Only a grid claims the grid mapping: a list's x, y, z are fixed-axes metres.
// A variable on the `band` dimension (`on_bands`) also names `band_hz`
// among its coordinates (CF auxiliary coordinate: the bands' nominal
// centres beside their numbers, which xarray then shows as a coordinate).
void WriteDataCoordinates(const Hdf5Checker& check, hid_t dataset, bool grid, bool map_axes, bool georeferenced,
                          const char* list_coordinates, bool on_bands = false);

}  // namespace heron
