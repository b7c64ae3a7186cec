#include "direct_flyover.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include <toml++/toml.h>

#include "heron/base/error.hpp"
#include "heron/source/kinematics.hpp"
#include "heron/base/units.hpp"

namespace heron::reference {
namespace {

double Dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double Norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

// The emission-time residual's tolerance: the root is accepted when the next
// Newton step is below it. 1e-12 s is 1e-9 of a cycle at 150 Hz.
constexpr double kEmissionToleranceS = 1e-12;
// Beyond this source Mach number toward the observer the compact formula's
// Doppler factor 1/(1 - M_r)^3 is out of the model (the product refuses it too).
constexpr double kMaxMachTowardObserver = 0.95;

// One rotor on one segment: a copy of the case's rotor whose hub position
// and velocity give its hub on that segment at global emission time tau, and
// the window of emission times the segment holds.
struct SegmentRotor {
  Rotor rotor;
  double tau_begin = 0.0, tau_end = 0.0;
  bool last = false;  // the last segment's window is closed at its end
};

// The compact loading pressure of a point force in arbitrary motion
// (Farassat's Formulation 1A for a compact source, Brentner and Farassat,
// AIAA J. 36(8), 1998, eq. 7 with the surface integral collapsed to a point):
//   4 pi p = ldot_r / (c r D^2) + (l_r - l_M) / (r^2 D^2)
//          + l_r (r Mdot_r + c (M_r - M^2)) / (c r^2 D^3),   D = 1 - M_r,
// every quantity at the emission time: r = x - y, rhat = r / |r|,
// M = v / c, M_r = rhat.M, Mdot_r = rhat.(a / c), l_r = rhat.l, ldot_r =
// rhat.ldot, l_M = l.M; l is the force on the air.
double CompactLoadingPressure(const SourceState& s, const double* rhat, double r, double c) {
  const double M[3] = {s.v[0] / c, s.v[1] / c, s.v[2] / c};
  const double Mr = Dot(rhat, M), M2 = Dot(M, M);
  const double Mdot_r = Dot(rhat, s.a) / c;
  const double lr = Dot(rhat, s.l), ldot_r = Dot(rhat, s.ldot), lM = Dot(s.l, M);
  const double D = 1.0 - Mr;
  const double far = ldot_r / (c * r * D * D);
  const double near = (lr - lM) / (r * r * D * D);
  const double acceleration_and_mach = lr * (r * Mdot_r + c * (Mr - M2)) / (c * r * r * D * D * D);
  return (far + near + acceleration_and_mach) / (4.0 * kPi);
}

// The source of one station of one blade, with what a message needs.
struct StationSource {
  const SegmentRotor* segment;
  const StationModel* station;
  double psi_b;
  const Rotor* case_rotor;
};

struct Emission {
  double tau = 0.0;
  SourceState state{};
  double rhat[3] = {0, 0, 0};
  double r = 0.0;
  double D = 1.0;
};

// The state at tau and its geometry seen from x. Throws for a source out of
// the model (too near, or too fast toward the observer).
Emission Evaluate(const StationSource& src, double tau, const Vec3& x, const std::string& observer_name) {
  Emission e;
  e.tau = tau;
  e.state = EvaluateExactSource(src.segment->rotor, *src.station, src.psi_b, tau, Geometry::kCorrect);
  double rv[3];
  for (int i = 0; i < 3; ++i) rv[i] = x[i] - e.state.y[i];
  e.r = std::sqrt(Dot(rv, rv));
  const double min_distance = 0.5 * src.case_rotor->radius;
  if (!(e.r >= min_distance)) {
    throw InputError(observer_name + ": a blade station of " + src.case_rotor->origin + " passes " +
                     FormatDouble(e.r, "%.4g") + " m from it at emission time " + FormatDouble(tau, "%.6g") +
                     " s; the direct reference needs at least 0.5 R = " + FormatDouble(min_distance, "%.4g") +
                     " m");
  }
  for (int i = 0; i < 3; ++i) e.rhat[i] = rv[i] / e.r;
  return e;
}

double MachToward(const Emission& e, double c) { return Dot(e.rhat, e.state.v) / c; }

// Solves c (t - tau) = |x - y(tau)| for tau by Newton's method from `guess`,
// with bisection as the fallback. g(tau) = c (t - tau) - |x - y(tau)| has
// g' = -c (1 - M_r) < 0 for a source slower than sound toward x, so the root
// is unique on the segment's (extended) motion and Newton converges from a
// guess one step away; the guess comes from the previous sample.
Emission SolveEmission(const StationSource& src, const Vec3& x, double c, double t, double guess,
                       const std::string& observer_name) {
  auto check_mach = [&](const Emission& e) {
    const double mr = MachToward(e, c);
    if (mr >= kMaxMachTowardObserver) {
      throw InputError(observer_name + ": a blade station of " + src.case_rotor->origin +
                       " moves toward it at Mach " + FormatDouble(mr, "%.4g") + " at emission time " +
                       FormatDouble(e.tau, "%.6g") + " s; the direct reference needs below " +
                       FormatDouble(kMaxMachTowardObserver, "%.2g"));
    }
    return 1.0 - mr;
  };
  double tau = guess;
  for (int iter = 0; iter < 30; ++iter) {
    Emission e = Evaluate(src, tau, x, observer_name);
    e.D = check_mach(e);
    const double step = (c * (t - tau) - e.r) / (c * e.D);
    if (std::abs(step) < kEmissionToleranceS) return e;
    tau += step;
  }
  // Bisection on a bracket: g(t) = -|x - y(t)| < 0; below, widen until g > 0.
  double hi = t, lo = t - Evaluate(src, t, x, observer_name).r / c;
  for (int widen = 0; widen < 60; ++widen) {
    const Emission e = Evaluate(src, lo, x, observer_name);
    if (c * (t - lo) - e.r > 0.0) break;
    lo -= (t - lo);
  }
  while (hi - lo > kEmissionToleranceS) {
    const double mid = 0.5 * (lo + hi);
    const Emission e = Evaluate(src, mid, x, observer_name);
    (c * (t - mid) - e.r > 0.0 ? lo : hi) = mid;
  }
  Emission e = Evaluate(src, 0.5 * (lo + hi), x, observer_name);
  e.D = check_mach(e);
  return e;
}

// Reception time of emission time tau.
double ReceptionTime(const StationSource& src, double tau, const Vec3& x, double c, const std::string& name) {
  return tau + Evaluate(src, tau, x, name).r / c;
}

std::vector<SegmentRotor> BuildSegments(const Case& rc, const FlightPath& path) {
  const Rotor& lead = rc.rotors[0];
  // Rotor 1's flight-path axes in the case (eq. 5): X = x cos chi + y sin chi,
  // Y = x sin chi - y cos chi, Z = -z. The matrix is its own inverse.
  const double chi0 = Heading(lead);
  std::vector<SegmentRotor> out;
  double tau = 0.0;
  const int segments = static_cast<int>(path.waypoints.size()) - 1;
  for (int s = 0; s < segments; ++s) {
    const Vec3& a = path.waypoints[s];
    const Vec3& b = path.waypoints[s + 1];
    const Vec3 d{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double length = Norm(d);
    const double duration = length / path.speed;
    const Vec3 v{d[0] / length * path.speed, d[1] / length * path.speed, d[2] / length * path.speed};
    for (const Rotor& r : rc.rotors) {
      SegmentRotor sr;
      sr.rotor = r;
      sr.rotor.hub_velocity = v;
      const double chi = Heading(sr.rotor);
      const double dX = r.hub_position[0] - lead.hub_position[0];
      const double dY = r.hub_position[1] - lead.hub_position[1];
      const double dZ = r.hub_position[2] - lead.hub_position[2];
      const double x = dX * std::cos(chi0) + dY * std::sin(chi0);
      const double y = dX * std::sin(chi0) - dY * std::cos(chi0);
      const double z = -dZ;
      const Vec3 offset{x * std::cos(chi) + y * std::sin(chi), x * std::sin(chi) - y * std::cos(chi), -z};
      // Hub at tau: a + offset + v (tau - tau_begin).
      for (int i = 0; i < 3; ++i) sr.rotor.hub_position[i] = a[i] + offset[i] - v[i] * tau;
      sr.tau_begin = tau;
      sr.tau_end = tau + duration;
      sr.last = (s == segments - 1);
      out.push_back(std::move(sr));
    }
    tau += duration;
  }
  // The energy-keeping fade flies the end segments on beyond the path.
  const double extend = 0.5 * path.crossfade_s;
  for (std::size_t i = 0; i < rc.rotors.size(); ++i) {
    out[i].tau_begin -= extend;
    out[out.size() - 1 - i].tau_end += extend;
  }
  return out;
}

// Calls f(source, segment index) for every station of every blade of every
// rotor on every segment (segments hold one entry per rotor, rotor-minor).
template <typename F>
void ForEachSource(const Case& rc, const std::vector<SegmentRotor>& segments,
                   const std::vector<std::vector<StationModel>>& models, F&& f) {
  const std::size_t num_rotors = rc.rotors.size();
  for (std::size_t si = 0; si < segments.size(); ++si) {
    const std::size_t h = si % num_rotors;
    const Rotor& rotor = rc.rotors[h];
    for (int b = 0; b < rotor.num_blades; ++b) {
      const double psi_b = rotor.psi0 + 2.0 * kPi * b / rotor.num_blades;
      for (const StationModel& station : models[h]) f(StationSource{&segments[si], &station, psi_b, &rotor}, si);
    }
  }
}

// The emission weight of FlightPath::fade_s (1 inside, a raised cosine from
// 0 over the first and the last fade_s seconds of the path) or of
// FlightPath::crossfade_s (centred on the ends, power-complementary).
double FadeWeight(double tau, double duration, const FlightPath& path) {
  const double edge = std::min(tau, duration - tau);
  if (path.crossfade_s > 0.0) {
    const double half = 0.5 * path.crossfade_s;
    return edge >= half ? 1.0 : std::sin(0.5 * kPi * (std::max(edge, -half) / path.crossfade_s + 0.5));
  }
  if (path.fade_s <= 0.0) return 1.0;
  return edge >= path.fade_s ? 1.0 : 0.5 * (1.0 - std::cos(kPi * std::max(edge, 0.0) / path.fade_s));
}

// Adds the pressure at `x` of every source into `p` (sample n at (n0 + n) dt).
void AddPressure(const Case& rc, const std::vector<SegmentRotor>& segments,
                 const std::vector<std::vector<StationModel>>& models, const FlightPath& path, const Vec3& x,
                 double dt, long n0, std::vector<double>& p, const std::string& name) {
  const double c = rc.c0;
  const double duration = segments.back().tau_end - 0.5 * path.crossfade_s;  // the path's own
  ForEachSource(rc, segments, models, [&](const StationSource& src, std::size_t) {
    const SegmentRotor& seg = *src.segment;
    // tau(t) is increasing, so the segment's window [tau_begin, tau_end) is
    // heard during [t_a, t_b).
    const double t_a = ReceptionTime(src, seg.tau_begin, x, c, name);
    const double t_b = ReceptionTime(src, seg.tau_end, x, c, name);
    long n = static_cast<long>(std::ceil(t_a / dt));
    const Emission first = Evaluate(src, seg.tau_begin, x, name);
    double slope = 1.0 / (1.0 - MachToward(first, c));  // dtau/dt
    double guess = seg.tau_begin + (n * dt - t_a) * slope;
    double previous_slope = slope;
    for (; n * dt < t_b || (seg.last && n * dt == t_b); ++n) {
      const double t = n * dt;
      const Emission e = SolveEmission(src, x, c, t, guess, name);
      const bool inside = e.tau >= seg.tau_begin && (e.tau < seg.tau_end || (seg.last && e.tau <= seg.tau_end));
      if (inside) {
        p[n - n0] += FadeWeight(e.tau, duration, path) * CompactLoadingPressure(e.state, e.rhat, e.r, c);
      }
      // Next guess: second-order Adams-Bashforth on dtau/dt = 1 / (1 - M_r).
      slope = 1.0 / e.D;
      guess = e.tau + dt * (1.5 * slope - 0.5 * previous_slope);
      previous_slope = slope;
    }
  });
}

// The earliest and latest reception times of the path's sound at x.
void ArrivalWindow(const Case& rc, const std::vector<SegmentRotor>& segments,
                   const std::vector<std::vector<StationModel>>& models, const Vec3& x, const std::string& name,
                   double& first, double& last) {
  const std::size_t num_rotors = rc.rotors.size();
  ForEachSource(rc, segments, models, [&](const StationSource& src, std::size_t si) {
    if (si < num_rotors) first = std::min(first, ReceptionTime(src, src.segment->tau_begin, x, rc.c0, name));
    if (src.segment->last) last = std::max(last, ReceptionTime(src, src.segment->tau_end, x, rc.c0, name));
  });
}

}  // namespace

void CheckSupported(const Case& rc) {
  ErrorList errors;
  for (const Rotor& r : rc.rotors) {
    if (r.theta_dot != 0.0 || r.phi_dot != 0.0) {
      errors.Add(r.origin, "pitch and roll rates", "0 (the direct flyover holds each rotor's attitude)",
                 FormatNumber(r.theta_dot) + " and " + FormatNumber(r.phi_dot) + " rad/s");
    }
  }
  if (rc.ground && !rc.ground->rigid()) {
    errors.Add(rc.ground_origin, "ground", "rigid or none (the direct time-domain reference has no frequency-dependent reflection coefficient)",
               "an impedance ground of flow resistivity " + FormatNumber(rc.ground->flow_resistivity_kpa_s_m2) +
                   " kPa s/m^2");
  }
  if (rc.air) {
    errors.Add(rc.air_origin, "atmospheric absorption", "none (the direct time-domain reference has no frequency-dependent attenuation; give no relative humidity)",
               FormatNumber(rc.air->relative_humidity_pct) + " % relative humidity");
  }
  errors.ThrowIfAny();
}

void CheckPath(const FlightPath& path, const std::string& where) {
  if (path.waypoints.size() < 2) {
    ThrowInputError(where, "waypoints", "at least 2 points", std::to_string(path.waypoints.size()));
  }
  for (std::size_t i = 0; i + 1 < path.waypoints.size(); ++i) {
    if (path.waypoints[i] == path.waypoints[i + 1]) {
      ThrowInputError(where, "waypoints " + std::to_string(i + 1) + " and " + std::to_string(i + 2),
                      "distinct consecutive points", "the same point twice");
    }
  }
  if (!(path.speed > 0.0) || !std::isfinite(path.speed)) {
    ThrowInputError(where, "speed", "a positive finite number", FormatNumber(path.speed));
  }
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < path.waypoints.size(); ++i) {
    const Vec3& a = path.waypoints[i];
    const Vec3& b = path.waypoints[i + 1];
    length += Norm({b[0] - a[0], b[1] - a[1], b[2] - a[2]});
  }
  if (!(path.fade_s >= 0.0) || !(2.0 * path.fade_s <= length / path.speed)) {
    ThrowInputError(where, "fade", "between 0 and half the path's duration " + FormatNumber(length / path.speed / 2.0) + " s",
                    FormatNumber(path.fade_s) + " s");
  }
  if (!(path.crossfade_s >= 0.0) || !(path.crossfade_s <= length / path.speed) ||
      (path.crossfade_s > 0.0 && path.fade_s > 0.0)) {
    ThrowInputError(where, "crossfade",
                    "between 0 and the path's duration " + FormatNumber(length / path.speed) + " s, and no fade with it",
                    FormatNumber(path.crossfade_s) + " s (fade " + FormatNumber(path.fade_s) + " s)");
  }
}

PressureHistory DirectPressure(const Case& rc, const FlightPath& path, const Vec3& observer, double dt,
                               const std::string& name) {
  CheckSupported(rc);
  CheckPath(path, "flight path");
  const std::vector<SegmentRotor> segments = BuildSegments(rc, path);
  std::vector<std::vector<StationModel>> models;
  for (const Rotor& r : rc.rotors) models.push_back(BuildStationModels(r));

  std::vector<Vec3> receivers{observer};
  if (rc.ground) {
    if (observer[2] < rc.ground->height) {
      throw InputError(name + ": at Z = " + FormatNumber(observer[2]) + " m, below the ground plane Z = " +
                       FormatNumber(rc.ground->height) + " m (" + rc.ground_origin + ")");
    }
    // The reflected wave of a rigid plane (Q = 1): the direct field at the
    // observer's mirror image, with its own emission times.
    receivers.push_back({observer[0], observer[1], 2.0 * rc.ground->height - observer[2]});
  }
  double first = std::numeric_limits<double>::infinity(), last = -first;
  for (const Vec3& x : receivers) ArrivalWindow(rc, segments, models, x, name, first, last);

  PressureHistory history;
  history.dt = dt;
  const long n0 = static_cast<long>(std::floor((first - kLeadSilenceS) / dt));
  const long n1 = static_cast<long>(std::ceil((last + kTrailSilenceS) / dt));
  history.t0 = n0 * dt;
  history.p.assign(static_cast<std::size_t>(n1 - n0 + 1), 0.0);
  for (const Vec3& x : receivers) AddPressure(rc, segments, models, path, x, dt, n0, history.p, name);
  return history;
}

double MetresPerCaseLength(const Case& rc) {
  if (rc.source_format == "heron1-deck") return kMetrePerFoot;
  if (rc.source_format == "toml") {
    const toml::table root = toml::parse(rc.source_text, rc.source_name);
    if (root["units"].value_or(std::string("si")) == "imperial") return kMetrePerFoot;
  }
  return 1.0;
}

std::vector<Vec3> ParsePoints(const std::string& text, double metres_per_unit, const std::string& where) {
  std::vector<Vec3> points;
  std::size_t start = 0;
  int index = 1;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(';', start), text.size());
    const std::string item = text.substr(start, end - start);
    Vec3 point{};
    std::size_t pos = 0;
    int count = 0;
    bool ok = true;
    while (ok && count < 3) {
      const std::size_t comma = std::min(item.find(',', pos), item.size());
      const std::string field = item.substr(pos, comma - pos);
      char* stop = nullptr;
      const double value = std::strtod(field.c_str(), &stop);
      ok = !field.empty() && stop != field.c_str() && std::string(stop).find_first_not_of(" \t") == std::string::npos &&
           std::isfinite(value);
      point[count++] = value * metres_per_unit;
      pos = comma + 1;
      if (comma == item.size() && count < 3) ok = false;
    }
    if (!ok || pos <= item.size()) {
      ThrowInputError(where, "point " + std::to_string(index), "three finite numbers \"x,y,z\"",
                      "\"" + item + "\"");
    }
    points.push_back(point);
    ++index;
    start = end + 1;
  }
  return points;
}

}  // namespace heron::reference
