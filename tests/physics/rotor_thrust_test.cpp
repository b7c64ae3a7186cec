// The mean vertical thrust of a rotor's loads (the weight a source sphere's
// AAM file declares), against closed forms:
//  - constant loads, no flap, no tilt: B sum_n F_n exactly;
//  - F_N = a + b cos psi at each station with flap beta = c cos psi: the mean
//    of (a + b cos psi) cos(c cos psi) is a J_0(c) (the b term is odd under
//    psi -> pi - psi and averages to zero; Abramowitz & Stegun 9.1.18), so
//    the thrust is B n a J_0(c), here with c = 0.2 rad;
//  - shaft pitch and roll multiply by cos theta0 cos phi0.
// Tolerance 1e-12 relative: the 720-sample mean of these series is exact to
// rounding (cos(c cos psi) has terms c^m / m! beyond the sampling's aliasing
// order, 720, which vanish far below 1e-12).
#include <gtest/gtest.h>

#include <cmath>

#include "source/rotor_thrust.hpp"

namespace heron::physics_test {
namespace {

Rotor ThreeStationRotor(double mean_load, double cos_load) {
  Rotor rotor;
  rotor.num_blades = 4;
  for (double r : {0.3, 0.6, 0.9}) {
    BladeStation station;
    station.r_over_R = r;
    station.F_N.cos = {mean_load, cos_load};
    station.F_N.sin = {0.0, 0.0};
    rotor.stations.push_back(station);
  }
  return rotor;
}

TEST(MeanVerticalThrust, ConstantLoadsWithoutFlapAreBladesTimesTheirSum) {
  const Rotor rotor = ThreeStationRotor(1000.0, 0.0);
  EXPECT_NEAR(MeanVerticalThrust(rotor), 4 * 3 * 1000.0, 1e-12 * 12000.0) << "B sum_n F_n for constant loads";
}

TEST(MeanVerticalThrust, CyclicFlapReducesItByTheBesselMean) {
  Rotor rotor = ThreeStationRotor(1000.0, 300.0);
  const double c = 0.2;
  rotor.beta.cos = {0.0, c};
  rotor.beta.sin = {0.0, 0.0};
  const double expected = 4 * 3 * 1000.0 * std::cyl_bessel_j(0.0, c);
  EXPECT_NEAR(MeanVerticalThrust(rotor), expected, 1e-12 * expected)
      << "mean of (a + b cos psi) cos(c cos psi) = a J0(c): the 1/rev load does not add to the mean";
}

TEST(MeanVerticalThrust, ShaftTiltTakesItsCosines) {
  Rotor rotor = ThreeStationRotor(1000.0, 0.0);
  rotor.theta0 = -0.1;
  rotor.phi0 = 0.05;
  const double expected = 12000.0 * std::cos(0.1) * std::cos(0.05);
  EXPECT_NEAR(MeanVerticalThrust(rotor), expected, 1e-12 * expected) << "the vertical component of the shaft thrust";
}

}  // namespace
}  // namespace heron::physics_test
