// Atmospheric absorption applied to the harmonics (ISO 9613-1).
//
// A hovering rotor (no Doppler shift: harmonic k is heard at k B Omega / 2 pi,
// and the hub at emission is the hub) at observers 100 R to 400 R away: with
// the case's air, every harmonic's amplitude must be the free-field one
// times 10^(-alpha(f_k) d / 20), d the hub-observer distance, alpha from the
// coefficient that tests/unit/propagation_test.cpp checks against the
// standard's Table 1. The distance and frequency here are computed from the
// geometry, not read from the engine. Tolerance 1e-12 relative: the factor
// multiplies C and S once, so only rounding remains.
#include <gtest/gtest.h>

#include <cmath>

#include "heron/acoustics/propagation.hpp"
#include "heron/run/run.hpp"
#include "test_cases.hpp"

namespace heron::physics_test {
namespace {

TEST(Absorption, EveryHarmonicFallsByAlphaTimesTheHubDistance) {
  const HoverRotor hover;
  std::vector<Vec3> observers;
  for (double d : {100.0, 200.0, 400.0}) observers.push_back(Spherical(d * hover.radius, 1.2, 0.4));
  Case free = MakeCase({hover.Build()}, observers, 340.0);
  Case humid = free;
  const Air air{288.15, 70.0, 101.325};
  humid.air = air;
  RunOptions options;
  options.harmonics = 8;
  options.threads = 1;
  const Footprint a = EvaluateFootprint(free, options);
  const Footprint b = EvaluateFootprint(humid, options);
  const RotorSpectra& fa = a.rotors[0];
  const RotorSpectra& fb = b.rotors[0];
  const double bpf = hover.blades * hover.omega() / (2.0 * kPi);
  double smallest = 1.0;
  for (std::size_t j = 0; j < observers.size(); ++j) {
    const Vec3& x = observers[j];
    const double d = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);  // hub at the origin
    for (int k = 1; k <= options.harmonics; ++k) {
      const double expected = std::pow(10.0, -AbsorptionDbPerM(k * bpf, air) * d / 20.0);
      const double ratio = fb.Amplitude(static_cast<int>(j), k) / fa.Amplitude(static_cast<int>(j), k);
      EXPECT_NEAR(ratio, expected, 1e-12) << "observer at " << d << " m, harmonic " << k
                                           << ": expected the free-field amplitude times 10^(-alpha d / 20)";
      smallest = std::min(smallest, ratio);
    }
  }
  // Not a vacuous check: the farthest, highest harmonic loses a measurable
  // part (about 0.5 dB/km at 150 Hz, 2 km).
  EXPECT_LT(smallest, 0.99) << "absorption should be visible at 2 km";
}

TEST(Absorption, FreeFieldOptionIgnoresTheCasesAir) {
  const HoverRotor hover;
  const std::vector<Vec3> observers = {Spherical(100.0 * hover.radius, 1.0, 0.0)};
  Case free = MakeCase({hover.Build()}, observers, 340.0);
  Case humid = free;
  humid.air = Air{288.15, 70.0, 101.325};
  RunOptions options;
  options.threads = 1;
  const Footprint a = EvaluateFootprint(free, options);
  options.free_field = true;
  const Footprint b = EvaluateFootprint(humid, options);
  EXPECT_EQ(a.rotors[0].p_cos_pa, b.rotors[0].p_cos_pa) << "--free-field must give the free-field bits";
  EXPECT_EQ(a.rotors[0].p_sin_pa, b.rotors[0].p_sin_pa) << "--free-field must give the free-field bits";
}

}  // namespace
}  // namespace heron::physics_test
