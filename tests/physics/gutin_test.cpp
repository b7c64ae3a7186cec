// Exact mode against Gutin's hover formula (Gutin 1936; e.g. Goldstein,
// Aeroacoustics, 1976, sec. 6.2):
//
//   p_rms,m = m B Omega / (2 sqrt 2 pi c s) |-T cos(theta) + Q c / (Omega Re^2)|
//             J_mB(m B Omega Re sin(theta) / c),
//
// the far field of B steady point forces (thrust T / B and drag (Q / B) / Re
// per blade) at radius Re, theta measured from the thrust axis (+Z: the
// blades are pushed up, so theta < 90 deg is above the rotor). It is the
// far-field limit of the compact-dipole formula HERON evaluates, valid for
// any tip Mach number, so the only differences are the near-field terms and
// the difference between the emission and the observer geometry, both
// O(R / s) in the pressure (measured: O((R / s)^2) in the level, these terms
// being in quadrature with the far field).
//
// Tolerance 0.05 dB for every harmonic m = 1..6 whose Gutin level is within
// 60 dB of the m = 1 level at that angle (deeper in the Bessel tail the
// relative O(R / s) corrections are amplified by J_{mB -+ 1} / J_mB). It is
// asserted at s = 300 R; at s = 100 R the same comparison is made with the
// same tolerance (see the README for the measured residuals), and the test
// also checks that the residual falls at least as R / s between the two
// (measured: as (R / s)^2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "heron/run/run.hpp"
#include "test_cases.hpp"

namespace heron::physics_test {
namespace {

constexpr int kHarmonics = 6;
constexpr double kToleranceDb = 0.05;
constexpr double kWindowDb = 60.0;  // below the m = 1 level, no comparison
const double kAnglesDeg[] = {30, 60, 80, 100, 120, 150};
const double kAzimuthsDeg[] = {0, 135};

double GutinRms(const HoverRotor& h, int m, double s, double theta) { return std::abs(GutinPressure(h, m, s, theta)); }

double Level(double p_rms) { return 20.0 * std::log10(p_rms / kReferencePressurePa); }

// Largest |HERON - Gutin| (dB) over all angles, azimuths and harmonics within
// the window, at distance s = distance_in_R * R; each comparison is
// also an EXPECT when `assert_tolerance`.
double WorstResidual(const HoverRotor& h, double distance_in_R, bool assert_tolerance) {
  const double s = distance_in_R * h.radius;
  std::vector<Vec3> observers;
  for (double az : kAzimuthsDeg)
    for (double th : kAnglesDeg) observers.push_back(Spherical(s, th * kRadPerDeg, az * kRadPerDeg));
  const Case rc = MakeCase({h.Build()}, observers, h.c0);
  RunOptions options;
  options.harmonics = kHarmonics;
  const Footprint fp = EvaluateFootprint(rc, options);
  const RotorSpectra& spec = fp.rotors.at(0);

  double worst = 0.0;
  std::size_t j = 0;
  for (double az : kAzimuthsDeg) {
    std::ostringstream row;
    for (double th : kAnglesDeg) {
      const double theta = th * kRadPerDeg;
      const double ref1 = Level(GutinRms(h, 1, s, theta));
      row << "  B=" << h.blades << " s=" << distance_in_R << "R az=" << az << " theta=" << th
          << ":";
      for (int m = 1; m <= kHarmonics; ++m) {
        const double gutin = Level(GutinRms(h, m, s, theta));
        const double heron = spec.SplDb(static_cast<int>(j), m);
        if (gutin < ref1 - kWindowDb) {
          row << " m" << m << " (below window)";
          continue;
        }
        const double err = heron - gutin;
        worst = std::max(worst, std::abs(err));
        char text[32];
        std::snprintf(text, sizeof text, " m%d %+.4f", m, err);
        row << text;
        if (assert_tolerance) {
          EXPECT_NEAR(heron, gutin, kToleranceDb)
              << "B = " << h.blades << ", s = " << distance_in_R << " R, theta = " << th
              << " deg from the thrust axis, observer azimuth " << az << " deg, harmonic m = " << m
              << ": Gutin's far-field formula gives " << gutin
              << " dB; exact mode must agree within " << kToleranceDb
              << " dB, since the O(R/s) near-field and geometry corrections are that small here";
        }
      }
      row << "\n";
      ++j;
    }
    std::cout << row.str();
  }
  return worst;
}

class GutinHover : public ::testing::TestWithParam<int> {};

TEST_P(GutinHover, HarmonicLevelsMatchGutinAt300R) {
  HoverRotor h;
  h.blades = GetParam();
  const double worst = WorstResidual(h, 300.0, /*assert_tolerance=*/true);
  RecordProperty("worst_residual_db_300R", std::to_string(worst));
  std::cout << "B = " << h.blades << ": worst |HERON - Gutin| at 300 R = " << worst << " dB\n";
}

TEST_P(GutinHover, HarmonicLevelsMatchGutinAt100R) {
  HoverRotor h;
  h.blades = GetParam();
  const double worst = WorstResidual(h, 100.0, /*assert_tolerance=*/true);
  RecordProperty("worst_residual_db_100R", std::to_string(worst));
  std::cout << "B = " << h.blades << ": worst |HERON - Gutin| at 100 R = " << worst << " dB\n";
}

// The residual is a far-field correction: it must fall at least like R / s
// when the distance triples (order p >= 1 in residual ~ (R / s)^p). The
// measured order is 2 (the first-order near-field and geometry terms are in
// quadrature with the far field, so they change the amplitude only at second
// order); a residual that did not fall would be an error of the formulation.
TEST_P(GutinHover, ResidualFallsWithDistance) {
  HoverRotor h;
  h.blades = GetParam();
  const double at100 = WorstResidual(h, 100.0, false);
  const double at300 = WorstResidual(h, 300.0, false);
  const double order = std::log(at100 / at300) / std::log(3.0);
  RecordProperty("residual_order", std::to_string(order));
  std::cout << "B = " << h.blades << ": worst residual " << at100 << " dB at 100 R, " << at300
            << " dB at 300 R, order " << order << "\n";
  EXPECT_GE(order, 1.0)
      << "the difference from Gutin's far-field formula must fall at least like R / s "
         "(a factor 3 from 100 R to 300 R); found "
      << at100 << " dB at 100 R and " << at300 << " dB at 300 R";
}

INSTANTIATE_TEST_SUITE_P(Blades, GutinHover, ::testing::Values(2, 4),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return "B" + std::to_string(info.param);
                         });

}  // namespace
}  // namespace heron::physics_test
