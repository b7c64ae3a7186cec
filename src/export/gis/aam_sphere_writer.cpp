// The AAM pure-tone sphere (netCDF-3 classic). AAM 3.1 reads the variables by
// position, not by name, so the order below is the format: the scalars BB,
// NB, PT, DOPPLER_SHIFT_REMOVED, EMPTY_WEIGHT, FUEL_WEIGHT, LOAD_WEIGHT,
// RADIUS (ft), FLIGHT_PATH_ANGLE (deg), PYLON_ANGLE (deg), SPEED (kt), then
// XYZ, PHI, THETA, FREQUENCY, AMPLITUDE(PHI, THETA, FREQUENCY); what AAM does
// not read (PHASE, MASTTILT) comes after AMPLITUDE. Each scalar has a
// singleton dimension of its own name; scalar `unit`s are blank-padded to 20
// characters, array units are not; AMPLITUDE has no _FillValue and a
// missing level is -999.

#include "export/gis/aam_sphere_writer.hpp"

#include <netcdf.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "heron/output/sinks.hpp"
#include "heron/base/units.hpp"

namespace heron {
namespace {

constexpr float kMissingLevel = -999.0f;  // AAM's mask for "no level"

class NetcdfFile {
 public:
  NetcdfFile(const std::string& path, const std::string& target) : target_(target) {
    Check(nc_create(path.c_str(), NC_CLOBBER, &id_), "create");
  }
  NetcdfFile(const NetcdfFile&) = delete;
  NetcdfFile& operator=(const NetcdfFile&) = delete;
  ~NetcdfFile() {
    if (id_ >= 0) nc_close(id_);
  }
  int id() const { return id_; }
  void Check(int status, const std::string& what) const {
    if (status != NC_NOERR) {
      throw std::runtime_error("cannot write " + target_ + ": " + what + ": " + nc_strerror(status));
    }
  }
  void Close() {
    const int id = id_;
    id_ = -1;
    Check(nc_close(id), "close");
  }
  int Dimension(const std::string& name, std::size_t size) const {
    int dim = -1;
    Check(nc_def_dim(id_, name.c_str(), size, &dim), "dimension " + name);
    return dim;
  }
  int Variable(const std::string& name, const std::vector<int>& dims, const std::string& unit) const {
    int var = -1;
    Check(nc_def_var(id_, name.c_str(), NC_FLOAT, static_cast<int>(dims.size()), dims.data(), &var),
          "variable " + name);
    Text(var, "unit", unit);
    return var;
  }
  void Text(int var, const std::string& name, const std::string& value) const {
    Check(nc_put_att_text(id_, var, name.c_str(), value.size(), value.c_str()), "attribute " + name);
  }
  void Put(int var, const std::vector<float>& values, const std::string& name) const {
    Check(nc_put_var_float(id_, var, values.data()), "values of " + name);
  }

 private:
  std::string target_;
  int id_ = -1;
};

std::string Padded(const std::string& unit) { return unit + std::string(20 - unit.size(), ' '); }

std::vector<float> Floats(const std::vector<double>& values) { return {values.begin(), values.end()}; }

}  // namespace

void WriteAamSphere(const std::string& path, const std::string& target, const SourceSphereField& sphere) {
  NetcdfFile nc(path, target);
  const int id = nc.id();
  struct Scalar {
    const char* name;
    const char* unit;
    double value;
  };
  const Scalar scalars[] = {
      {"BB", "", 0.0},
      {"NB", "", 0.0},
      {"PT", "", 1.0},  // a pure-tone sphere
      // HERON's observers move with the hub: the harmonics are emitted at
      // k times the blade-passage frequency (no Doppler shift in them).
      {"DOPPLER_SHIFT_REMOVED", "", 1.0},
      // AAM reads only the sum of the three weights, the vehicle's gross
      // weight, which it scales the levels by (load factor). A HERON case has
      // no weight; in the steady level flight the sphere stands for, the
      // weight is what rotor 1's mean thrust carries, so that sum is it.
      {"EMPTY_WEIGHT", "POUNDS", sphere.mean_vertical_thrust_n / kNewtonPerPoundForce},
      {"FUEL_WEIGHT", "POUNDS", 0.0},
      {"LOAD_WEIGHT", "POUNDS", 0.0},
      {"RADIUS", "FEET", sphere.reference_radius_m / kMetrePerFoot},
      {"FLIGHT_PATH_ANGLE", "DEGREE", sphere.flight_path_angle_deg},
      {"PYLON_ANGLE", "DEGREE", 90.0},  // a helicopter: rotor shaft up
      {"SPEED", "KNOTS", sphere.speed_m_s / kMetrePerSecondPerKnot},
  };
  for (const Scalar& s : scalars) nc.Dimension(s.name, 1);
  const int xyz = nc.Dimension("XYZ", 3);
  const int dphi = nc.Dimension("PHI", sphere.phi_deg.size());
  const int dtheta = nc.Dimension("THETA", sphere.theta_deg.size());
  const int dfreq = nc.Dimension("FREQUENCY", sphere.frequency_hz.size());
  nc.Dimension("MASTTILT", 1);

  std::vector<int> scalar_vars;
  for (const Scalar& s : scalars) scalar_vars.push_back(nc.Variable(s.name, {}, Padded(s.unit)));
  const int vxyz = nc.Variable("XYZ", {xyz}, "FEET");
  const int vphi = nc.Variable("PHI", {dphi}, "DEGREE");
  nc.Text(vphi, "long_name", "roll angle from straight down, positive to starboard");
  const int vtheta = nc.Variable("THETA", {dtheta}, "DEGREE");
  nc.Text(vtheta, "long_name", "polar angle from the nose, 180 at the tail");
  const int vfreq = nc.Variable("FREQUENCY", {dfreq}, "HERTZ");
  nc.Text(vfreq, "long_name", "blade-passage harmonics k B Omega / 2 pi (emission frame)");
  const int vamp = nc.Variable("AMPLITUDE", {dphi, dtheta, dfreq}, "DECIBEL");
  nc.Text(vamp, "long_name", "tone level re 20 uPa (rms) at RADIUS by spherical spreading; -999: no tone");
  const int vphase = nc.Variable("PHASE", {dphi, dtheta, dfreq}, "DEGREE");
  nc.Text(vphase, "long_name",
          "phase of the tone: p(t) = sqrt(2) 20e-6 10^(AMPLITUDE/20) cos(2 pi FREQUENCY t + PHASE), "
          "t the observer time of the evaluating observer (HERON)");
  const int vtilt = nc.Variable("MASTTILT", {}, Padded("DEGREE"));
  nc.Text(vtilt, "long_name", "shaft pitch of rotor 1, nose up");
  nc.Text(NC_GLOBAL, "title", sphere.title);
  nc.Text(NC_GLOBAL, "source", std::string("heron ") + ProgramVersion() + ", /" + sphere.set + " source " + sphere.source);
  nc.Text(NC_GLOBAL, "content", "discrete frequency");
  nc.Text(NC_GLOBAL, "sphere_frame", "level");
  nc.Text(NC_GLOBAL, "azimuth_reference", "track");
  nc.Text(NC_GLOBAL, "speed_reference", "air");
  nc.Check(nc_enddef(id), "end of definitions");

  for (std::size_t i = 0; i < std::size(scalars); ++i) nc.Put(scalar_vars[i], {static_cast<float>(scalars[i].value)}, scalars[i].name);
  nc.Put(vxyz, {0.0f, 0.0f, 0.0f}, "XYZ");
  nc.Put(vphi, Floats(sphere.phi_deg), "PHI");
  nc.Put(vtheta, Floats(sphere.theta_deg), "THETA");
  nc.Put(vfreq, Floats(sphere.frequency_hz), "FREQUENCY");
  std::vector<float> amplitude(sphere.level_db.size()), phase(sphere.phase_deg.size());
  for (std::size_t i = 0; i < amplitude.size(); ++i) {
    const bool tone = std::isfinite(sphere.level_db[i]);
    amplitude[i] = tone ? static_cast<float>(sphere.level_db[i]) : kMissingLevel;
    phase[i] = tone ? static_cast<float>(sphere.phase_deg[i]) : 0.0f;
  }
  nc.Put(vamp, amplitude, "AMPLITUDE");
  nc.Put(vphase, phase, "PHASE");
  nc.Put(vtilt, {static_cast<float>(sphere.shaft_pitch_deg)}, "MASTTILT");
  nc.Close();
}

}  // namespace heron
