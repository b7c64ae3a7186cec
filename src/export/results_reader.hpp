// The input of heron export: one level of one grid set of a results file
// (docs/OUTPUT-FORMAT.md), read with the HDF5 C API and nothing but what the
// layout document promises, with the set's georeference when it has one.
#pragma once

#include <string>
#include <vector>

#include "heron/export/export.hpp"
#include "heron/case/georeference.hpp"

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

// A source sphere of a results file (kind "source_sphere"), one source's
// harmonics at the reference radius, on the (phi, theta) grid.
struct SourceSphereField {
  std::string set;              // group name
  std::string source;           // source tag, e.g. "rotor1"
  std::string title;            // the root `title`
  std::vector<double> theta_deg, phi_deg;  // the grid's axes
  std::vector<double> frequency_hz;        // k * blade-passage frequency, k = 1..K (emission frame)
  // (phi, theta, harmonic) row-major: level at the reference radius (dB re
  // 20 uPa; NaN where the harmonic has no amplitude) and the phase of the
  // complex amplitude C_k - i S_k (deg, (-180, 180]).
  std::vector<double> level_db, phase_deg;
  double reference_radius_m = 0.0;
  double speed_m_s = 0.0;
  double flight_path_angle_deg = 0.0;
  double shaft_pitch_deg = 0.0;
  double mean_vertical_thrust_n = 0.0;  // rotor 1's (Rotor::MeanVerticalThrust)
};

// The source sphere `options.set` names (default: the file's first), source
// `options.source` (default: the set's first). Errors as for ReadField.
SourceSphereField ReadSourceSphere(const ExportOptions& options);

// The level `heron export` reads when --level is not given: sel_a for a
// flyover file (root attribute run = "flyover"), else oaspl.
std::string DefaultLevel(const std::string& input_h5);

// The field `options` name (input_h5, set, level, source, harmonic). Throws
// heron::InputError for what the file does not hold and std::runtime_error
// for an unreadable file or object, as RunExport documents (export.hpp).
Field ReadField(const ExportOptions& options);

}  // namespace heron
