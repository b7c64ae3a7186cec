// The direct time-domain flyover: the acoustic pressure history p(t) at a
// fixed ground observer while the case's rotors fly a path of straight
// segments, from every blade station's point load at its own emission time.
//
// Test-only: an independent reference for flyover exposure metrics. It
// shares with HERON the case readers and the blade kinematics and loads at
// an azimuth (EvaluateExactSource: position, velocity, acceleration, force
// and force rate of a station from the case's Fourier series; checked
// against finite differences and geometry in kinematics_test.cpp). It does
// not use HERON's acoustic kernels, emission-time solvers, harmonic
// analysis, ground reflection or levels: the emission time, the compact
// loading pressure, the image observer and every metric are computed here.
//
// Flight semantics:
// - The hub of rotor 1 moves along straight segments between waypoints at
//   constant speed, leaving the first waypoint at emission time tau = 0.
// - On each segment the hub velocity is the segment's direction times the
//   speed, so the rotors' flight-path axes follow the segment's heading (and
//   climb) exactly as in a case with that hub velocity.
// - Other rotors keep their offsets from rotor 1 in rotor 1's flight-path
//   axes (the offsets of the case's hub positions at t = 0, expressed in the
//   axes of the case's own hub velocity of rotor 1).
// - Blade azimuth runs on continuously: blade b is at
//   psi0 + 2 pi b / B + Omega tau throughout.
// - Sound emitted before the first waypoint or after the last is not
//   received.
// - Observers are fixed in the ground frame.
// A heading change at a waypoint is instantaneous (the blades jump with the
// rotor's axes), which makes a click at observers near the corner.
#pragma once

#include <string>
#include <vector>

#include "heron/case/case.hpp"

namespace heron::reference {

// A path in SI (m, m/s, fixed axes).
struct FlightPath {
  std::vector<Vec3> waypoints;  // rotor 1's hub, >= 2 points, no two consecutive equal
  double speed = 0.0;           // > 0
  // 0 (default): the sources start and stop abruptly, as stated above. > 0:
  // each source's pressure is weighted by its emission time's raised cosine
  // 0.5 (1 - cos(pi e / fade_s)), e = the time from the nearer end of the
  // path, where e < fade_s: no click from the ends, for comparisons with a
  // method that has none (a corner still clicks).
  double fade_s = 0.0;
  // > 0 (instead of fade_s): the energy-keeping fade. The end segments'
  // straight lines are flown on for crossfade_s / 2 beyond each end, and
  // each source's pressure is weighted by w(e) = sin(pi / 2 (e / crossfade_s
  // + 1 / 2)) where |e| < crossfade_s / 2, e = the signed emission time from
  // the nearer end (positive on the path). w(e)^2 + w(-e)^2 = 1, so a
  // received intensity linear in emission time over the fade gets exactly
  // the abrupt path's exposure, while the steady field ramps on and off
  // instead of stepping (no click): the comparison for exposure with a
  // method that cuts the path at its ends exactly.
  double crossfade_s = 0.0;
};

// The sampled pressure at one observer: p[n] at reception time
// t0 + n dt (s from the start of emission at the first waypoint).
struct PressureHistory {
  double t0 = 0.0;
  double dt = 0.0;
  std::vector<double> p;  // Pa
};

// Silence kept before the first arrival and after the last, so that the
// metrics' filters start and end at rest and the S meter has decayed by
// more than 10 dB (4.34 dB/s) after the sound stops.
inline constexpr double kLeadSilenceS = 1.0;
inline constexpr double kTrailSilenceS = 3.0;

// Checks what the direct computation supports: no pitch or roll rates, a
// rigid ground or none, no absorption (the time domain here has no
// frequency-dependent reflection coefficient or attenuation). Throws
// InputError naming the case's key.
void CheckSupported(const Case& rotor_case);

// Validates the path (InputError naming `where`: the option it came from).
void CheckPath(const FlightPath& path, const std::string& where);

// p(t) at `observer` (m), on the grid t_n = n dt covering every arrival
// plus the silences above. With a rigid ground, the image observer's
// pressure (Q = 1) is added. Throws InputError when a source comes closer
// than 0.5 R to the observer or moves toward it at Mach >= 0.95.
PressureHistory DirectPressure(const Case& rotor_case, const FlightPath& path, const Vec3& observer,
                               double dt, const std::string& observer_name);

// The case's length unit in metres: 0.3048 for a 1969 deck or a TOML case
// with units = "imperial", 1 otherwise.
double MetresPerCaseLength(const Case& rotor_case);

// "x,y,z;x,y,z;..." (case units) as points in m; InputError naming `where`.
std::vector<Vec3> ParsePoints(const std::string& text, double metres_per_unit, const std::string& where);

}  // namespace heron::reference
