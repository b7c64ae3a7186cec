// Rotor cases for the physics tests, built programmatically in SI.
//
// Everything here is plain data: no file is read except the repository's own
// copy of the sample deck (tests/data/h151.deck), found through
// HERON_SOURCE_DIR, which the test CMake defines as the repository root.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "heron/case/case.hpp"
#include "heron/base/units.hpp"

#ifndef HERON_SOURCE_DIR
#error "HERON_SOURCE_DIR (the repository root, a string literal) must be defined by the build"
#endif

namespace heron::physics_test {

// Path of a file under tests/data of this repository.
inline std::string DataPath(const std::string& name) {
  return std::string(HERON_SOURCE_DIR) + "/tests/data/" + name;
}

// f(psi) = a0 + sum_k (a_k cos k psi + b_k sin k psi), with `a` holding
// a0..aK and `b` holding b1..bK (same K).
inline AzimuthSeries Series(std::vector<double> a, std::vector<double> b) {
  AzimuthSeries s;
  s.cos = std::move(a);
  s.sin.assign(1, 0.0);
  s.sin.insert(s.sin.end(), b.begin(), b.end());
  s.sin.resize(s.cos.size(), 0.0);
  return s;
}

// `count` ground observers (Z = 0) at x = x0 + dx j, y, named
// "ground line observer j+1" (metres).
inline std::vector<Observer> GroundLine(int count, double x0, double dx, double y) {
  std::vector<Observer> line(count);
  for (int j = 0; j < count; ++j) {
    line[j].position = {x0 + dx * j, y, 0.0};
    line[j].origin = "ground line observer " + std::to_string(j + 1);
  }
  return line;
}

inline Vec3 Spherical(double distance, double theta_from_z, double azimuth) {
  return {distance * std::sin(theta_from_z) * std::cos(azimuth),
          distance * std::sin(theta_from_z) * std::sin(azimuth),
          distance * std::cos(theta_from_z)};
}

// Gutin's case: a hovering rotor (hub at rest at the origin, shaft vertical,
// no flap, lag or deflection) with one station at radius r_e carrying the
// steady thrust per blade and the drag that makes the torque per blade.
struct HoverRotor {
  double radius = 5.0;        // R, m
  double r_over_R = 0.8;      // the effective radius Re = 4 m
  double c0 = 340.0;          // m/s
  double tip_mach = 0.5;      // Omega R / c0
  int blades = 2;             // B
  double thrust = 10000.0;    // T, whole rotor, N
  double torque = 4400.0;     // Q, whole rotor, N m

  double omega() const { return tip_mach * c0 / radius; }
  double re() const { return r_over_R * radius; }

  Rotor Build() const {
    Rotor rotor;
    rotor.origin = "hover rotor (test_cases.hpp)";
    rotor.omega = omega();
    rotor.radius = radius;
    rotor.num_blades = blades;
    BladeStation s;
    s.r_over_R = r_over_R;
    // F_N in the sense of lift; F_T in the direction of rotation, so the
    // drag that absorbs the torque is F_T = -(Q / B) / Re.
    s.F_N = AzimuthSeries::Constant(thrust / blades);
    s.F_T = AzimuthSeries::Constant(-(torque / blades) / re());
    rotor.stations.push_back(s);
    rotor.heron1.M = 12 * blades;
    return rotor;
  }
};

// Gutin's hover formula (gutin_test.cpp states it) with its sign: the rms
// pressure of harmonic m at distance s and angle theta from the thrust axis,
// negative where the bracket times the Bessel function is.
inline double GutinPressure(const HoverRotor& h, int m, double s, double theta) {
  const double B = h.blades, W = h.omega(), c = h.c0, Re = h.re();
  const double bracket = -h.thrust * std::cos(theta) + h.torque * c / (W * Re * Re);
  const double arg = m * B * W * Re * std::sin(theta) / c;
  return m * B * W / (2.0 * std::sqrt(2.0) * kPi * c * s) * bracket *
         std::cyl_bessel_j(static_cast<double>(m * h.blades), arg);
}

inline Case MakeCase(std::vector<Rotor> rotors, const std::vector<Vec3>& observers,
                          double c0 = 340.0) {
  Case rc;
  rc.title = "physics test case";
  rc.source_name = "physics-test";
  rc.source_format = "test";
  rc.c0 = c0;
  rc.rho0 = 1.225;
  rc.rotors = std::move(rotors);
  for (std::size_t j = 0; j < observers.size(); ++j) {
    Observer o;
    o.position = observers[j];
    o.origin = "observer " + std::to_string(j + 1);
    rc.observers.push_back(o);
  }
  Validate(rc);
  return rc;
}

// A forward-flight rotor that exercises every term of the kinematics: lag
// hinge inboard of the flap hinge (e_f > e_l) unless `flap_inboard`, flap
// and lag harmonics, elastic deflections that vary with r and psi (so the
// radial slopes of eq. 17 are not zero), harmonic loads, a hub velocity with
// a Y component (heading chi != 0), a steady shaft attitude, and, if asked,
// pitch and roll rates.
inline Rotor ForwardFlightRotor(bool flap_inboard = false, bool rates = false) {
  Rotor rotor;
  rotor.origin = "forward-flight rotor (test_cases.hpp)";
  rotor.radius = 7.0;
  rotor.omega = 0.6 * 340.0 / rotor.radius;  // tip Mach 0.6 in hover
  rotor.num_blades = 3;
  rotor.flap_hinge = flap_inboard ? 0.25 : 0.45;
  rotor.lag_hinge = flap_inboard ? 0.45 : 0.25;
  rotor.psi0 = 0.3;
  rotor.beta = Series({0.06, -0.02, 0.015, 0.004}, {0.025, -0.01, 0.003});
  rotor.zeta = Series({0.02, 0.008, -0.004}, {-0.006, 0.003});
  const double rR[] = {0.35, 0.55, 0.75, 0.9, 0.97};
  for (int n = 0; n < 5; ++n) {
    const double x = rR[n];
    BladeStation s;
    s.r_over_R = x;
    // Deflections grow towards the tip (non-zero, r-dependent slopes).
    s.eta_N = Series({0.05 * x * x, 0.02 * x, -0.01 * x * x}, {0.015 * x, 0.006 * x * x});
    s.eta_T = Series({-0.01 * x, 0.004 * x * x, 0.003 * x}, {-0.008 * x * x, 0.002 * x});
    s.F_N = Series({900.0 * x, 120.0 * x, -60.0 * x, 25.0, 10.0},
                   {-150.0 * x, 40.0, -20.0 * x, 8.0});
    s.F_T = Series({-90.0 * x, 15.0, 10.0 * x}, {12.0 * x, -6.0});
    rotor.stations.push_back(s);
  }
  rotor.hub_position = {15.0, -40.0, 120.0};
  rotor.hub_velocity = {40.0, -25.0, 3.0};
  rotor.theta0 = -0.06;
  rotor.phi0 = 0.035;
  if (rates) {
    rotor.theta_dot = 0.05;
    rotor.phi_dot = -0.04;
  }
  rotor.heron1.M = 36;
  return rotor;
}

// Gives every station of `rotor` a NACA 0012-like section of chord
// `chord` (area 0.685 t c with t = 0.12 c, m^2) and a strip centred on its
// radius whose half-width is the least of the half-distances to its
// neighbours and the distance to the tip (m), so the strips do not overlap.
inline void GiveVolumes(Rotor& rotor, double chord) {
  const int N = static_cast<int>(rotor.stations.size());
  for (int n = 0; n < N; ++n) {
    const double r = rotor.StationRadius(n);
    double half = rotor.radius - r;
    if (n > 0) half = std::min(half, 0.5 * (r - rotor.StationRadius(n - 1)));
    if (n + 1 < N) half = std::min(half, 0.5 * (rotor.StationRadius(n + 1) - r));
    rotor.stations[n].section_area = 0.685 * 0.12 * chord * chord;
    rotor.stations[n].span = 2.0 * half;
  }
}

}  // namespace heron::physics_test
