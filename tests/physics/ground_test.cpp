// Rigid ground: the reflected wave from the observer's mirror image.
//
// - On the ground plane the image is the observer itself: every harmonic is
//   exactly twice the free-field pressure, +20 log10 2 = 6.0206 dB.
//   Tolerance 1e-9 dB: doubling is exact in binary, only the logarithm's
//   rounding remains.
// - A hovering rotor far away (300 R) at 45 degrees below the disc, over
//   receiver heights 0..5 m: the level over free field must be the two-path
//   interference 20 log10 |1 + (G2 / G1) e^{i k (R2 - R1)}|, k = 2 pi f / c,
//   R1, R2 the direct and image path lengths and G1, G2 Gutin's far-field
//   pressure (with its sign) along each path: the paths leave the rotor at
//   angles up to 0.3 degree apart, which for harmonic 6 (Bessel order 12)
//   changes the amplitude by several per cent. Tolerance 0.05 dB, as for
//   Gutin's formula itself, where the two paths do not nearly cancel (the
//   interference factor at least 0.7 of its maximum 2: near a null a small
//   amplitude difference is a large level difference).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <utility>
#include <vector>

#include "heron/input/config_reader.hpp"
#include "heron/run/run.hpp"
#include "test_cases.hpp"

namespace heron::physics_test {
namespace {

const double kSixDb = 20.0 * std::log10(2.0);

// Harmonics 1..6 of `rotor` at `observers`, free field and over `ground`.
std::pair<RotorSpectra, RotorSpectra> FreeAndOverGround(const Rotor& rotor, const std::vector<Vec3>& observers,
                                                        const Ground& ground) {
  const Case free = MakeCase({rotor}, observers);
  Case over = free;
  over.ground = ground;
  RunOptions options;
  options.harmonics = 6;
  options.threads = 1;
  return {EvaluateFootprint(free, options).rotors[0], EvaluateFootprint(over, options).rotors[0]};
}

TEST(RigidGround, ObserverOnTheGroundHearsEveryHarmonicSixDecibelsLouder) {
  const HoverRotor hover;
  Rotor rotor = hover.Build();
  rotor.hub_position = {0.0, 0.0, 60.0};
  const std::vector<Vec3> observers = {{300.0, 0.0, 0.0}, {-150.0, 90.0, 0.0}, {40.0, -500.0, 0.0}};
  const auto [a, b] = FreeAndOverGround(rotor, observers, Ground{0.0});
  for (std::size_t j = 0; j < observers.size(); ++j) {
    for (int k = 1; k <= 6; ++k) {
      const int jj = static_cast<int>(j);
      EXPECT_NEAR(b.SplDb(jj, k) - a.SplDb(jj, k), kSixDb, 1e-9)
          << "observer " << j + 1 << ", harmonic " << k << ": on rigid ground the image is the observer";
    }
  }
}

TEST(RigidGround, FarFieldLevelsFollowTheTwoPathInterference) {
  const HoverRotor hover;
  Rotor rotor = hover.Build();
  const double distance = 300.0 * hover.radius;
  const double hub_height = distance / std::sqrt(2.0);  // 45 degrees below the disc
  rotor.hub_position = {0.0, 0.0, hub_height};
  std::vector<Vec3> observers;
  for (double h = 0.0; h <= 5.0 + 1e-9; h += 0.25) observers.push_back({hub_height, 0.0, h});
  const auto [a, b] = FreeAndOverGround(rotor, observers, Ground{0.0});
  const double bpf = hover.blades * hover.omega() / (2.0 * kPi);
  int checked = 0;
  double worst = 0.0;
  for (std::size_t j = 0; j < observers.size(); ++j) {
    const double hr = observers[j][2];
    const double r1 = std::hypot(hub_height, hub_height - hr), r2 = std::hypot(hub_height, hub_height + hr);
    // Angles from the thrust axis (+Z) of the two paths, both below the disc.
    const double theta1 = kPi - std::atan2(hub_height, hub_height - hr);
    const double theta2 = kPi - std::atan2(hub_height, hub_height + hr);
    for (int k = 1; k <= 6; ++k) {
      const double wavenumber = 2.0 * kPi * k * bpf / 340.0;
      const double ratio = GutinPressure(hover, k, r2, theta2) / GutinPressure(hover, k, r1, theta1);
      const double factor = std::abs(1.0 + ratio * std::polar(1.0, wavenumber * (r2 - r1)));
      if (factor < 0.7) continue;  // near a null
      const int jj = static_cast<int>(j);
      const double change = b.SplDb(jj, k) - a.SplDb(jj, k);
      EXPECT_NEAR(change, 20.0 * std::log10(factor), 0.05)
          << "receiver at " << hr << " m, harmonic " << k << ": expected the two-path interference";
      worst = std::max(worst, std::abs(change - 20.0 * std::log10(factor)));
      ++checked;
    }
  }
  EXPECT_GT(checked, 60) << "most (receiver, harmonic) pairs should be away from the nulls";
  RecordProperty("worst_db", std::to_string(worst));
  std::printf("two-path interference: worst %.4f dB over %d pairs\n", worst, checked);
}

TEST(ImpedanceGround, AVeryHardGroundIsWithinAHundredthOfADecibelOfRigid) {
  // 1e6 kPa s/m^2 (ten times asphalt): Delany-Bazley's admittance is small,
  // Q within 0.01 dB of 1 at every harmonic and receiver.
  const HoverRotor hover;
  Rotor rotor = hover.Build();
  rotor.hub_position = {0.0, 0.0, 80.0};
  const std::vector<Vec3> observers = {{200.0, 0.0, 1.2}, {-90.0, 300.0, 1.2}, {40.0, -50.0, 4.0}};
  const RotorSpectra rigid = FreeAndOverGround(rotor, observers, Ground{0.0}).second;
  const RotorSpectra hard = FreeAndOverGround(rotor, observers, Ground{0.0, 1e6}).second;
  for (std::size_t j = 0; j < observers.size(); ++j) {
    for (int k = 1; k <= 6; ++k) {
      const int jj = static_cast<int>(j);
      EXPECT_NEAR(hard.SplDb(jj, k), rigid.SplDb(jj, k), 0.01)
          << "observer " << j + 1 << ", harmonic " << k << ": a very hard ground should reflect like a rigid one";
    }
  }
}

TEST(ImpedanceGround, GrassAbsorbsPartOfTheReflection) {
  // An observer on grass (200 kPa s/m^2) at 1.2 m: the reflection is weaker
  // than over rigid ground at the harmonics above the first interference
  // null, so the summed level is not the rigid one (not vacuous), and never
  // more than 6.02 dB over free field (|Q| <= 1 for passive ground, here).
  const HoverRotor hover;
  Rotor rotor = hover.Build();
  rotor.hub_position = {0.0, 0.0, 80.0};
  const std::vector<Vec3> observers = {{200.0, 0.0, 1.2}};
  const auto [free, rigid] = FreeAndOverGround(rotor, observers, Ground{0.0});
  const RotorSpectra grass = FreeAndOverGround(rotor, observers, Ground{0.0, 200.0}).second;
  double largest_difference = 0.0;
  for (int k = 1; k <= 6; ++k) {
    EXPECT_LE(grass.SplDb(0, k) - free.SplDb(0, k), kSixDb + 1e-9) << "harmonic " << k;
    largest_difference = std::max(largest_difference, std::abs(grass.SplDb(0, k) - rigid.SplDb(0, k)));
  }
  EXPECT_GT(largest_difference, 0.05) << "grass should differ from rigid ground somewhere";
}

TEST(ImpedanceGround, MikiAndDelanyBazleyDifferAtRotorHarmonicsOverGrass) {
  // The same grass (200 kPa s/m^2) and observers as above, at the rotor's
  // harmonics (10.8-65 Hz): f / sigma 0.05-0.3 Hz per kPa s/m^2, 30 to 200
  // times below both models' fitted range (10-1000), where their admittances
  // part (Miki's |beta| 1.7 to 2 times Delany-Bazley's). The choice must reach the
  // evaluation: the levels differ by more than 0.1 dB at some harmonic.
  const HoverRotor hover;
  Rotor rotor = hover.Build();
  rotor.hub_position = {0.0, 0.0, 80.0};
  const std::vector<Vec3> observers = {{200.0, 0.0, 1.2}, {40.0, -50.0, 4.0}};
  const RotorSpectra delany = FreeAndOverGround(rotor, observers, Ground{0.0, 200.0}).second;
  const RotorSpectra miki =
      FreeAndOverGround(rotor, observers, Ground{0.0, 200.0, ImpedanceModel::kMiki}).second;
  double largest = 0.0;
  for (std::size_t j = 0; j < observers.size(); ++j) {
    for (int k = 1; k <= 6; ++k) {
      const int jj = static_cast<int>(j);
      largest = std::max(largest, std::abs(miki.SplDb(jj, k) - delany.SplDb(jj, k)));
    }
  }
  std::printf("Miki vs Delany-Bazley over grass: largest difference %.3f dB\n", largest);
  EXPECT_GT(largest, 0.1) << "impedance_model = \"miki\" should change the levels at low f / sigma";
}

TEST(ImpedanceGround, ACaseThatChoosesMikiIsHeardDifferentlyOverGrass) {
  // The key read from a case file reaches the evaluation: a hovering
  // 4-blade rotor at 217 rpm (blade passage 14.5 Hz, f / sigma = 0.07 over
  // grass) with and without impedance_model = "miki".
  const std::string text = R"(units = "si"
observers = [[200.0, 0.0, 1.2], [60.0, 30.0, 1.2]]
[atmosphere]
speed_of_sound = 340.0
[[rotor]]
rpm = 217.0
radius = 8.5
blades = 4
hub_position = [0.0, 0.0, 80.0]
[[rotor.station]]
r_over_R = 0.75
normal_force = { cos = [3000.0, 300.0], sin = [150.0] }
[ground]
surface = "grass"
)";
  RunOptions options;
  options.harmonics = 6;
  options.threads = 1;
  const RotorSpectra delany = EvaluateFootprint(ParseConfig(text, "grass.toml"), options).rotors[0];
  const RotorSpectra miki =
      EvaluateFootprint(ParseConfig(text + "impedance_model = \"miki\"\n", "grass-miki.toml"), options).rotors[0];
  double largest = 0.0;
  for (int j = 0; j < 2; ++j) {
    for (int k = 1; k <= 6; ++k) largest = std::max(largest, std::abs(miki.SplDb(j, k) - delany.SplDb(j, k)));
  }
  std::printf("a case with impedance_model = \"miki\": largest difference %.3f dB\n", largest);
  EXPECT_GT(largest, 0.1) << "impedance_model = \"miki\" should change the levels at low f / sigma";
}

}  // namespace
}  // namespace heron::physics_test
