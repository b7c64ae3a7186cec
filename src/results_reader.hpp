// The input of heron export: one level of one grid set of a results file
// (docs/OUTPUT-FORMAT.md), read with the HDF5 C API and nothing but what the
// layout document promises, with the set's georeference when it has one.
#pragma once

#include <string>
#include <vector>

#include "heron/export.hpp"
#include "heron/georeference.hpp"

namespace heron {

// netCDF's default fill value for doubles, used when a variable has no
// _FillValue attribute (the layout requires one; older files may lack it).
inline constexpr double kNetcdfDefaultFill = 9.969209968386869e36;

// The field to export.
struct Field {
  std::string set;        // group name
  std::string variable;   // "/ground/oaspl"
  std::string long_name;  // the variable's long_name (may be empty)
  std::string units;      // "dB" or "dB(A)"
  std::string source;     // "total" or a source tag
  int harmonic = 0;       // 0 for oaspl/dba
  std::vector<double> x, y;    // grid coordinates, m (fixed axes)
  std::vector<double> values;  // (y, x) row-major; undefined points hold fill
  double fill = kNetcdfDefaultFill;
  std::string title;           // the root `title`
  bool georeferenced = false;
  Georeference georeference;   // valid when georeferenced
  std::string crs_wkt;         // valid when georeferenced
};

// The field `options` name (input_h5, set, level, source, harmonic). Throws
// heron::InputError for what the file does not hold and std::runtime_error
// for an unreadable file or object, as RunExport documents (export.hpp).
Field ReadField(const ExportOptions& options);

}  // namespace heron
