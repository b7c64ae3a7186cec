// The sense of rotation (Rotor::rotation, `rotation` in a TOML case): a
// counterclockwise rotor is the mirror image of a clockwise one in the plane
// of its shaft and the flight direction. Pinned three ways, independently of
// how the kinematics implement it: the blade's motion and position on the
// disc seen from above, the mirror symmetry of the levels (a rotor turning
// the other way, with its roll and heading mirrored, heard at the mirror
// image of each observer, gives the same levels, in both modes and with
// attitude rates), and a hover whose levels on the rotor axis do not depend
// on the sense.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "heron/run/run.hpp"
#include "heron/source/kinematics.hpp"
#include "test_cases.hpp"

namespace heron {
namespace {

using physics_test::ForwardFlightRotor;
using physics_test::HoverRotor;
using physics_test::MakeCase;
using physics_test::Series;

// Blade 0 at time t of a bare hovering rotor (hub at rest at the origin,
// shaft vertical): fixed axes X = x', Y = -y', Z = -z'.
SourceState BareBlade(RotationSense sense, double t, double F_N = 0.0, double F_T = 0.0) {
  Rotor rotor;
  rotor.omega = 20.0;
  rotor.radius = 5.0;
  rotor.num_blades = 2;
  rotor.rotation = sense;
  BladeStation st;
  st.r_over_R = 0.8;
  st.F_N = AzimuthSeries::Constant(F_N);
  st.F_T = AzimuthSeries::Constant(F_T);
  rotor.stations.push_back(st);
  const std::vector<StationModel> models = BuildStationModels(rotor);
  return EvaluateExactSource(rotor, models[0], rotor.psi0, t, Geometry::kCorrect);
}

TEST(RotationSense, SeenFromAboveTheBladesTurnClockwiseByDefaultAndCounterclockwiseWhenAsked) {
  for (double t : {0.0, 0.013, 0.05, 0.21}) {
    const SourceState cw = BareBlade(RotationSense::kClockwise, t);
    const SourceState ccw = BareBlade(RotationSense::kCounterclockwise, t);
    // Angular momentum about +Z (up, the thrust side): > 0 is counterclockwise seen from above.
    EXPECT_LT(cw.y[0] * cw.v[1] - cw.y[1] * cw.v[0], 0.0) << "t = " << t;
    EXPECT_GT(ccw.y[0] * ccw.v[1] - ccw.y[1] * ccw.v[0], 0.0) << "t = " << t;
  }
  // psi = 90 deg (Omega t = pi / 2): the advancing blade, moving forward (+X),
  // on the port side (+Y) for clockwise, starboard (-Y) for counterclockwise.
  const double quarter = 0.5 * kPi / 20.0;
  const SourceState cw = BareBlade(RotationSense::kClockwise, quarter);
  const SourceState ccw = BareBlade(RotationSense::kCounterclockwise, quarter);
  EXPECT_NEAR(cw.y[1], 4.0, 1e-12);
  EXPECT_NEAR(ccw.y[1], -4.0, 1e-12);
  EXPECT_NEAR(cw.v[0], 80.0, 1e-9);
  EXPECT_NEAR(ccw.v[0], 80.0, 1e-9);
  // psi = 0: both aft (-X).
  EXPECT_NEAR(BareBlade(RotationSense::kCounterclockwise, 0.0).y[0], -4.0, 1e-12);
}

TEST(RotationSense, TangentialForceActsAlongTheMotionInEitherSense) {
  // F_T > 0 is along the direction of rotation (F_T = -drag): the force on the
  // air, l = -F_blade, opposes the blade's motion; F_N > 0 (lift) pushes the
  // air down.
  for (RotationSense sense : {RotationSense::kClockwise, RotationSense::kCounterclockwise}) {
    for (double t : {0.0, 0.04, 0.11}) {
      const SourceState s = BareBlade(sense, t, 500.0, 30.0);
      const double l_dot_v = s.l[0] * s.v[0] + s.l[1] * s.v[1] + s.l[2] * s.v[2];
      const double speed = std::hypot(s.v[0], s.v[1]);
      EXPECT_NEAR(l_dot_v, -30.0 * speed, 1e-9 * speed) << "t = " << t;
      EXPECT_NEAR(s.l[2], -500.0, 1e-9);
    }
  }
}

// Blade 0 of a tail rotor (shaft_roll -90 deg, hub at the origin, at rest)
// at azimuth psi, with lift F_N.
SourceState TailBlade(RotationSense sense, double psi, double F_N) {
  Rotor rotor;
  rotor.omega = 100.0;
  rotor.radius = 1.5;
  rotor.num_blades = 4;
  rotor.rotation = sense;
  rotor.phi0 = -90.0 * kRadPerDeg;
  BladeStation st;
  st.r_over_R = 0.8;
  st.F_N = AzimuthSeries::Constant(F_N);
  rotor.stations.push_back(st);
  const std::vector<StationModel> models = BuildStationModels(rotor);
  return EvaluateExactSource(rotor, models[0], rotor.psi0, psi / rotor.omega, Geometry::kCorrect);
}

TEST(RotationSense, TailRotorRolledMinus90DegreesThrustsToPortWithItsSenseSeenFromPort) {
  // The TOML-FORMAT.md tail rotor: shaft_roll = -90 points the thrust to port
  // (+Y in fixed axes when the flight is along +X); the force on the air is
  // then along -Y.
  for (RotationSense sense : {RotationSense::kClockwise, RotationSense::kCounterclockwise}) {
    const SourceState s = TailBlade(sense, 0.4, 300.0);
    EXPECT_NEAR(s.l[1], -300.0, 1e-9);
    EXPECT_NEAR(s.l[0], 0.0, 1e-9);
    EXPECT_NEAR(s.l[2], 0.0, 1e-9);
  }
  // psi = 90 deg, the advancing blade (moving forward, +X): at the bottom
  // for clockwise ("top blade aft"), at the top for counterclockwise ("top
  // blade forward").
  const SourceState cw = TailBlade(RotationSense::kClockwise, 0.5 * kPi, 0.0);
  const SourceState ccw = TailBlade(RotationSense::kCounterclockwise, 0.5 * kPi, 0.0);
  EXPECT_NEAR(cw.y[2], -1.2, 1e-9);
  EXPECT_NEAR(ccw.y[2], 1.2, 1e-9);
  EXPECT_NEAR(cw.v[0], 120.0, 1e-6);
  EXPECT_NEAR(ccw.v[0], 120.0, 1e-6);
}

// Every harmonic level of rotor 1 at every observer.
std::vector<double> Levels(const Case& rc, Mode mode) {
  RunOptions options;
  options.mode = mode;
  options.harmonics = 8;
  const Footprint fp = EvaluateFootprint(rc, options);
  const RotorSpectra& spec = fp.rotors.at(0);
  std::vector<double> levels;
  for (std::size_t j = 0; j < spec.num_observers(); ++j)
    for (int k = 1; k <= spec.num_harmonics; ++k) levels.push_back(spec.SplDb(static_cast<int>(j), k));
  return levels;
}

Vec3 Mirror(const Vec3& p) { return {p[0], -p[1], p[2]}; }

TEST(RotationSense, CounterclockwiseRotorAtTheMirrorObserverGivesTheClockwiseLevels) {
  // Forward flight with every kinematic term (flap, lag, deflections,
  // harmonic loads, shaft pitch and roll, a heading); the mirror in the
  // vertical plane through X maps the clockwise rotor onto a counterclockwise
  // one with roll, roll rate, heading and hub Y reversed.
  const std::vector<Vec3> observers = {{-150.0, 90.0, 0.0}, {60.0, -120.0, 10.0}, {200.0, 35.0, 40.0},
                                       {15.0, -40.0, 0.0},   {-60.0, -200.0, 300.0}};
  for (const bool rates : {false, true}) {
    const Rotor cw = ForwardFlightRotor(false, rates);
    Rotor ccw = cw;
    ccw.rotation = RotationSense::kCounterclockwise;
    ccw.phi0 = -cw.phi0;
    ccw.phi_dot = -cw.phi_dot;
    ccw.hub_position = Mirror(cw.hub_position);
    ccw.hub_velocity = Mirror(cw.hub_velocity);
    std::vector<Vec3> mirrored;
    for (const Vec3& p : observers) mirrored.push_back(Mirror(p));
    for (const Mode mode : {Mode::kExact, Mode::kHeron1}) {
      if (mode == Mode::kHeron1 && rates) continue;  // the 1969 method: steady attitude only
      const std::vector<double> reference = Levels(MakeCase({cw}, observers), mode);
      const std::vector<double> mirror = Levels(MakeCase({ccw}, mirrored), mode);
      // The test means something: the clockwise rotor is not symmetric.
      const std::vector<double> same_side = Levels(MakeCase({cw}, mirrored), mode);
      ASSERT_EQ(reference.size(), mirror.size());
      double asymmetry = 0.0;
      for (std::size_t i = 0; i < reference.size(); ++i) {
        // Below the level floor (no level, -inf) on both sides, or the same level.
        if (std::isfinite(reference[i]) || std::isfinite(mirror[i])) {
          EXPECT_NEAR(mirror[i], reference[i], 1e-6) << "rates " << rates << ", level " << i;
        }
        if (std::isfinite(reference[i]) && std::isfinite(same_side[i]))
          asymmetry = std::max(asymmetry, std::abs(same_side[i] - reference[i]));
      }
      EXPECT_GT(asymmetry, 1.0) << "the clockwise rotor must sound different at the mirror observers";
    }
  }
}

TEST(RotationSense, HoverLevelsOnTheAxisDoNotDependOnTheSense) {
  // Loads with harmonics at multiples of B (heard on the axis) and others,
  // and flapping: not axisymmetric, yet the axis is its own mirror image.
  HoverRotor h;
  Rotor cw = h.Build();
  cw.stations[0].F_N = Series({5000.0, 300.0, 150.0, 80.0, 60.0}, {-200.0, 90.0, -40.0, 30.0});
  cw.stations[0].F_T = Series({-1100.0, 40.0, 25.0}, {-30.0, 12.0});
  cw.beta = Series({0.05, 0.01, 0.004}, {-0.008, 0.002});
  cw.hub_position = {0.0, 0.0, 80.0};
  Rotor ccw = cw;
  ccw.rotation = RotationSense::kCounterclockwise;
  const std::vector<Vec3> axis = {{0.0, 0.0, 0.0}, {0.0, 0.0, 20.0}, {0.0, 0.0, 200.0}, {0.0, 0.0, 500.0}};
  for (const Mode mode : {Mode::kExact, Mode::kHeron1}) {
    const std::vector<double> a = Levels(MakeCase({cw}, axis), mode), b = Levels(MakeCase({ccw}, axis), mode);
    ASSERT_EQ(a.size(), b.size());
    int heard = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (std::isfinite(a[i])) ++heard;
      if (std::isfinite(a[i]) || std::isfinite(b[i])) {
        EXPECT_NEAR(b[i], a[i], 1e-6) << "level " << i;
      }
    }
    EXPECT_GT(heard, 4) << "harmonics must be heard on the axis for the test to mean something";
  }
}

}  // namespace
}  // namespace heron
