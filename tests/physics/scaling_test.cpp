// Scaling laws of linear acoustics, exact mode.
//
// - The pressure is linear in the loads: doubling every F_N and F_T series
//   raises every harmonic by 20 log10 2 = 6.0206 dB. Tolerance 1e-9 dB:
//   a scaling by 2 is exact in binary floating point, so only rounding of
//   the logarithm remains.
// - Rotors with one blade-passage frequency add coherently: two identical
//   co-located rotors form the group "1+2", 6.0206 dB over one rotor
//   (1e-9 dB, same reason); rotors with different blade-passage
//   frequencies form no group.
// - Spherical spreading: in the far field of a hovering rotor the level falls
//   20 log10 2 per doubling of the distance; the correction is O((R / s)^p),
//   p >= 1 (the near-field and geometry terms). Tolerance 0.01 dB between
//   400 R and 800 R (an O(R / s) bound: 8.7 dB x R / (2 x 400 R) ~ 0.01 dB;
//   measured p = 2 and ~2e-5 dB), and the deviation must at least about
//   halve from the 200R->400R step to the 400R->800R step (factor <= 0.6;
//   first order gives 0.5, the measured second order 0.25).
#include <gtest/gtest.h>

#include <cmath>

#include "heron/input/deck_reader.hpp"
#include "heron/run/run.hpp"
#include "test_cases.hpp"

namespace heron::physics_test {
namespace {

const double kSixDb = 20.0 * std::log10(2.0);  // 6.0206 dB

Case H151() { return ReadDeck(DataPath("h151.deck")); }

TEST(Scaling, DoubledLoadsRaiseEveryHarmonicBySixDecibels) {
  const Case base = H151();
  Case doubled = base;
  for (BladeStation& s : doubled.rotors[0].stations) {
    s.F_N = s.F_N.Scaled(2.0);
    s.F_T = s.F_T.Scaled(2.0);
  }
  RunOptions options;
  options.harmonics = 10;
  const Footprint a = EvaluateFootprint(base, options);
  const Footprint b = EvaluateFootprint(doubled, options);
  for (std::size_t j = 0; j < base.observers.size(); ++j) {
    for (int k = 1; k <= options.harmonics; ++k) {
      const double diff = b.rotors[0].SplDb(static_cast<int>(j), k) - a.rotors[0].SplDb(static_cast<int>(j), k);
      EXPECT_NEAR(diff, kSixDb, 1e-9)
          << "observer " << j + 1 << ", k = " << k
          << ": the loading pressure is linear in the loads, so doubling F_N and F_T must add "
             "20 log10 2 = 6.0206 dB";
    }
  }
}

TEST(Scaling, IdenticalCoLocatedRotorsAddCoherently) {
  Case rc = H151();
  rc.rotors.push_back(rc.rotors[0]);
  RunOptions options;
  options.harmonics = 10;
  const Footprint fp = EvaluateFootprint(rc, options);
  ASSERT_EQ(fp.groups.size(), 1u)
      << "two rotors with the same blade-passage frequency must form one coherent group";
  const RotorSpectra& group = fp.groups[0];
  EXPECT_EQ(group.label, "1+2");
  EXPECT_EQ(group.members, (std::vector<int>{0, 1}));
  for (std::size_t j = 0; j < rc.observers.size(); ++j) {
    for (int k = 1; k <= options.harmonics; ++k) {
      const double one = fp.rotors[0].SplDb(static_cast<int>(j), k);
      EXPECT_NEAR(group.SplDb(static_cast<int>(j), k) - one, kSixDb, 1e-9)
          << "observer " << j + 1 << ", k = " << k
          << ": two identical co-located rotors are one rotor with doubled loads, +6.0206 dB";
      EXPECT_EQ(fp.rotors[1].SplDb(static_cast<int>(j), k), one)
          << "the two identical rotors must give identical spectra";
    }
  }
}

TEST(Scaling, RotorsWithDifferentBladePassageFrequencyFormNoGroup) {
  Case rc = H151();
  Rotor tail = rc.rotors[0];
  tail.omega *= 1.37;
  rc.rotors.push_back(tail);
  RunOptions options;
  options.harmonics = 4;
  const Footprint fp = EvaluateFootprint(rc, options);
  EXPECT_EQ(fp.rotors.size(), 2u);
  EXPECT_TRUE(fp.groups.empty())
      << "rotors with different blade-passage frequencies are incoherent and must not be summed";
}

TEST(Scaling, FarFieldFallsSixDecibelsPerDistanceDoubling) {
  HoverRotor h;
  h.blades = 4;
  const double R = h.radius;
  const double theta = 45.0 * kRadPerDeg;  // below the rotor: 135 deg from the thrust axis
  const double distances[] = {200 * R, 400 * R, 800 * R};
  std::vector<Vec3> observers;
  for (double s : distances) observers.push_back(Spherical(s, kPi - theta, 0.3));
  RunOptions options;
  options.harmonics = 3;
  const Footprint fp = EvaluateFootprint(MakeCase({h.Build()}, observers, h.c0), options);
  const RotorSpectra& spec = fp.rotors[0];
  for (int k = 1; k <= options.harmonics; ++k) {
    const double near_step = spec.SplDb(0, k) - spec.SplDb(1, k);  // 200 R -> 400 R
    const double far_step = spec.SplDb(1, k) - spec.SplDb(2, k);   // 400 R -> 800 R
    std::cout << "k = " << k << ": 200R->400R " << near_step << " dB, 400R->800R " << far_step
              << " dB (deviations " << near_step - kSixDb << ", " << far_step - kSixDb << ")\n";
    EXPECT_NEAR(far_step, kSixDb, 0.01)
        << "k = " << k << ": in the far field the level must fall 20 log10 2 = 6.0206 dB "
           "from 400 R to 800 R, to O(R / s)";
    EXPECT_LE(std::abs(far_step - kSixDb), 0.6 * std::abs(near_step - kSixDb))
        << "k = " << k << ": the deviation from spherical spreading is a near-field "
           "correction, O(R / s) or smaller, so it must at least about halve from the "
           "200R->400R step (" << near_step - kSixDb << " dB) to the 400R->800R step";
  }
}

}  // namespace
}  // namespace heron::physics_test
