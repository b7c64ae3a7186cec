#include "heron/source/level_floor.hpp"

#include <algorithm>
#include <cmath>

#include "heron/base/units.hpp"

namespace heron {
namespace {

// max over psi of |f(psi)| <= |a_0| + sum_k hypot(a_k, b_k).
double SeriesBound(const AzimuthSeries& f) {
  double bound = std::abs(f.cos[0]);
  for (std::size_t k = 1; k < f.cos.size(); ++k) bound += std::hypot(f.cos[k], k < f.sin.size() ? f.sin[k] : 0.0);
  return bound;
}

}  // namespace

double LoadBoundN(const Rotor& rotor) {
  double load = 0.0;
  for (const BladeStation& s : rotor.stations) load += std::hypot(SeriesBound(s.F_N), SeriesBound(s.F_T));
  return load;
}

double LoadingPressureScalePa(const Rotor& rotor, double load_bound_n, const Vec3& observer, double c0) {
  double d2 = 0.0;
  for (int i = 0; i < 3; ++i) d2 += (observer[i] - rotor.hub_position[i]) * (observer[i] - rotor.hub_position[i]);
  const double d = std::max(std::sqrt(d2), rotor.radius);
  return rotor.num_blades * load_bound_n / (4.0 * kPi) * (1.0 / (d * d) + rotor.omega / (c0 * d));
}

double LoadingPressureScalePa(const Rotor& rotor, const Vec3& observer, double c0) {
  return LoadingPressureScalePa(rotor, LoadBoundN(rotor), observer, c0);
}

double NoLevelFloorPa(const Rotor& rotor, double load_bound_n, const Vec3& observer, double c0) {
  return kNoLevelFraction * LoadingPressureScalePa(rotor, load_bound_n, observer, c0);
}

double NoLevelFloorPa(const Rotor& rotor, const Vec3& observer, double c0) {
  return NoLevelFloorPa(rotor, LoadBoundN(rotor), observer, c0);
}

}  // namespace heron
